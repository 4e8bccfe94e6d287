#include "io/mesh/mesh_reader_support.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <unordered_map>

namespace easel::meshread {

namespace {

// ---- OBJ ---------------------------------------------------------------------------------------------

// A relative OBJ index (1-based; negative counts back from the last one defined) -> 0-based, or a refusal.
uint32_t objIndex(std::string_view tok, size_t count, const std::string& source, const std::string& where,
                  const char* what) {
    std::optional<int64_t> i = parseInteger(tok);
    if (!i) fail(source, where, std::string(what) + " index " + excerpt(tok) + " is not an integer");
    if (*i == 0) fail(source, where, std::string(what) + " index 0 (OBJ indices start at 1)");
    int64_t zeroBased = *i > 0 ? *i - 1 : static_cast<int64_t>(count) + *i;
    if (zeroBased < 0 || static_cast<uint64_t>(zeroBased) >= count)
        fail(source, where,
             std::string(what) + " index " + std::to_string(*i) + " refers to a " + what +
                 " that does not exist (" + std::to_string(count) + " defined so far)");
    return static_cast<uint32_t>(zeroBased);
}

void checkMtllib(std::string_view rest, const std::string& source, const std::string& where,
                 const std::string& baseDir) {
    namespace fs = std::filesystem;
    // Names may contain spaces (the whole rest of the line is one name when it names no other file).
    std::string name(rest);
    while (!name.empty() && isSpace(name.back())) name.pop_back();
    if (name.empty()) fail(source, where, "mtllib names no file");
    fs::path p(name);
    if (p.is_absolute())
        fail(source, where, "mtllib " + excerpt(name) + " is an absolute path (outside the scene's folder)");
    fs::path norm = p.lexically_normal();
    if (!norm.empty() && *norm.begin() == "..")
        fail(source, where, "mtllib " + excerpt(name) + " leaves the scene's folder");
    (void)baseDir; // The name is relative and stays below the folder; materials are not imported from it.
}

} // namespace

MeshFileGeometry readObj(std::string_view text, const std::string& source, const std::string& baseDir) {
    refuseNulBytes(text, source, "OBJ");
    MeshFileGeometry m;
    SourceGeometry& g = m.g;
    std::vector<glm::vec2> vts;
    std::vector<glm::vec3> vns;
    std::vector<uint8_t> vHasColor;
    std::vector<uint8_t> vHasTex, vHasNormal;
    size_t unknownLines = 0, firstUnknownLine = 0;
    std::string firstUnknown;
    Lines lines(text);
    std::string_view line;
    std::vector<std::string_view> tok;
    std::vector<uint32_t> poly;
    while (lines.next(line)) {
        const std::string where = lineWhere(lines.number());
        size_t hash = line.find('#');
        if (hash != std::string_view::npos) line = line.substr(0, hash);
        Tokens t(line);
        std::string_view key;
        if (!t.next(key)) continue;
        if (key == "mtllib") {
            checkMtllib(t.rest(), source, where, baseDir);
            continue;
        }
        tok.clear();
        for (std::string_view s; t.next(s);) tok.push_back(s);
        if (key == "v") {
            if (tok.size() != 3 && tok.size() != 4 && tok.size() != 6 && tok.size() != 7)
                fail(source, where,
                     "a vertex has " + std::to_string(tok.size()) +
                         " values (3 or 4 coordinates, optionally followed by r g b)");
            glm::vec3 p;
            for (int k = 0; k < 3; ++k)
                p[k] = needFloat(tok[static_cast<size_t>(k)], source, where, "coordinate");
            g.positions.push_back(p);
            glm::vec4 c(1.0f);
            const bool hasColor = tok.size() >= 6;
            if (hasColor) {
                const size_t first = tok.size() - 3;
                for (int k = 0; k < 3; ++k)
                    c[k] = needFloat(tok[first + static_cast<size_t>(k)], source, where, "colour");
            } else if (tok.size() == 4) {
                (void)needFloat(tok[3], source, where, "w coordinate");
            }
            g.colors.push_back(c);
            vHasColor.push_back(hasColor);
            g.normals.emplace_back(0.0f);
            g.texcoords.emplace_back(0.0f);
            vHasTex.push_back(0);
            vHasNormal.push_back(0);
        } else if (key == "vt") {
            if (tok.empty() || tok.size() > 3)
                fail(source, where,
                     "a texture coordinate has " + std::to_string(tok.size()) + " values (1 to 3)");
            glm::vec2 uv(0.0f);
            for (size_t k = 0; k < tok.size(); ++k) {
                float f = needFloat(tok[k], source, where, "texture coordinate");
                if (k < 2) uv[static_cast<int>(k)] = f;
            }
            vts.push_back(uv);
        } else if (key == "vn") {
            if (tok.size() != 3)
                fail(source, where, "a normal has " + std::to_string(tok.size()) + " values (3)");
            glm::vec3 n;
            for (int k = 0; k < 3; ++k)
                n[k] = needFloat(tok[static_cast<size_t>(k)], source, where, "normal");
            vns.push_back(n);
        } else if (key == "f") {
            poly.clear();
            for (std::string_view corner : tok) {
                // v, v/vt, v//vn or v/vt/vn
                std::array<std::string_view, 3> part{};
                size_t s1 = corner.find('/');
                part[0] = corner.substr(0, s1);
                if (s1 != std::string_view::npos) {
                    size_t s2 = corner.find('/', s1 + 1);
                    part[1] = corner.substr(s1 + 1, s2 == std::string_view::npos ? std::string_view::npos
                                                                                 : s2 - s1 - 1);
                    if (s2 != std::string_view::npos) {
                        part[2] = corner.substr(s2 + 1);
                        if (part[2].find('/') != std::string_view::npos)
                            fail(source, where,
                                 "face corner " + excerpt(corner) + " has more than three parts");
                    }
                }
                const uint32_t v = objIndex(part[0], g.positions.size(), source, where, "vertex");
                if (!part[1].empty()) {
                    const uint32_t vt = objIndex(part[1], vts.size(), source, where, "texture coordinate");
                    g.texcoords[v] = vts[vt];
                    vHasTex[v] = 1;
                }
                if (!part[2].empty()) {
                    const uint32_t vn = objIndex(part[2], vns.size(), source, where, "normal");
                    g.normals[v] = vns[vn];
                    vHasNormal[v] = 1;
                }
                poly.push_back(v);
            }
            addPolygon(m, poly);
        } else if (key == "vp" || key == "l" || key == "p" || key == "o" || key == "g" || key == "s" ||
                   key == "usemtl" || key == "usemap" || key == "maplib" || key == "mg" || key == "cstype" ||
                   key == "deg" || key == "curv" || key == "curv2" || key == "surf" || key == "parm" ||
                   key == "trim" || key == "hole" || key == "end" || key == "bevel" || key == "c_interp" ||
                   key == "d_interp" || key == "lod" || key == "shadow_obj" || key == "trace_obj") {
            // Grouping, materials, smoothing, lines, points and free-form geometry: not imported.
        } else {
            if (unknownLines++ == 0) {
                firstUnknownLine = lines.number();
                firstUnknown = excerpt(key);
            }
        }
    }
    auto all = [](const std::vector<uint8_t>& v) {
        return std::all_of(v.begin(), v.end(), [](uint8_t b) { return b != 0; });
    };
    if (!all(vHasColor)) g.colors.clear();
    if (!all(vHasTex)) g.texcoords.clear();
    if (!all(vHasNormal)) g.normals.clear();
    if (unknownLines)
        m.warnings.push_back(std::to_string(unknownLines) +
                             " line(s) with an unknown keyword ignored (first: " +
                             lineWhere(firstUnknownLine) + ", " + firstUnknown + ")");
    return m;
}

} // namespace easel::meshread
