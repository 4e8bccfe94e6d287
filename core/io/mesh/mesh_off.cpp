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

// ---- OFF ---------------------------------------------------------------------------------------------

MeshFileGeometry readOff(std::string_view text, const std::string& source) {
    refuseNulBytes(text, source, "OFF");
    MeshFileGeometry m;
    SourceGeometry& g = m.g;
    Lines lines(text);
    std::string_view line;
    // Lines with content, comments removed.
    auto nextContent = [&](std::vector<std::string_view>& tok) {
        while (lines.next(line)) {
            size_t hash = line.find('#');
            if (hash != std::string_view::npos) line = line.substr(0, hash);
            tok = splitTokens(line);
            if (!tok.empty()) return true;
        }
        return false;
    };
    std::vector<std::string_view> tok;
    if (!nextContent(tok)) fail(source, "", "the file has no OFF header");
    std::string_view head = tok[0];
    // [ST][C][N][4][n]OFF
    bool hasTex = false, hasColor = false, hasNormal = false;
    std::string_view h = head;
    if (h.substr(0, 2) == "ST") hasTex = true, h.remove_prefix(2);
    if (h.substr(0, 1) == "C") hasColor = true, h.remove_prefix(1);
    if (h.substr(0, 1) == "N") hasNormal = true, h.remove_prefix(1);
    if (h.substr(0, 1) == "4" || h.substr(0, 1) == "n")
        fail(source, lineWhere(lines.number()),
             "OFF variant " + excerpt(head) + " (4D or n-dimensional) is not supported");
    if (h != "OFF")
        fail(source, lineWhere(lines.number()), "the first word is " + excerpt(head) + ", not OFF");
    tok.erase(tok.begin());
    if (!tok.empty() && tok[0] == "BINARY")
        fail(source, lineWhere(lines.number()), "binary OFF is not supported (save it as ASCII OFF)");
    if (tok.empty() && !nextContent(tok)) fail(source, "", "the file ends before the vertex and face counts");
    const std::string countWhere = lineWhere(lines.number());
    if (tok.size() < 2 || tok.size() > 3)
        fail(source, countWhere,
             "expected the counts 'vertices faces [edges]', found " + std::to_string(tok.size()) +
                 " value(s)");
    int64_t counts[2];
    for (int k = 0; k < 2; ++k) {
        std::optional<int64_t> c = parseInteger(tok[static_cast<size_t>(k)]);
        if (!c || *c < 0)
            fail(source, countWhere,
                 (k == 0 ? "vertex count " : "face count ") + excerpt(tok[static_cast<size_t>(k)]) +
                     " is not a count");
        counts[k] = *c;
    }
    // Every vertex needs at least 6 bytes ("0 0 0\n"), every face at least 2 ("0\n").
    const uint64_t left = text.size() - std::min(text.size(), lines.offset());
    if (static_cast<uint64_t>(counts[0]) > left / 6 + 1 || static_cast<uint64_t>(counts[1]) > left / 2 + 1 ||
        static_cast<uint64_t>(counts[0]) * 6 + static_cast<uint64_t>(counts[1]) * 2 > left + 2)
        fail(source, countWhere,
             "declares " + std::to_string(counts[0]) + " vertices and " + std::to_string(counts[1]) +
                 " faces, more than the " + std::to_string(left) + " bytes left in the file can hold");
    const size_t nv = static_cast<size_t>(counts[0]), nf = static_cast<size_t>(counts[1]);
    g.positions.reserve(nv);
    if (hasNormal) g.normals.reserve(nv);
    if (hasColor) g.colors.reserve(nv);
    if (hasTex) g.texcoords.reserve(nv);
    const size_t needed = 3 + (hasNormal ? 3 : 0) + (hasTex ? 2 : 0);
    for (size_t i = 0; i < nv; ++i) {
        if (!nextContent(tok))
            fail(source, "vertex " + std::to_string(i),
                 "the file ends after " + std::to_string(i) + " of " + std::to_string(nv) + " vertices");
        const std::string where = lineWhere(lines.number()) + ": vertex " + std::to_string(i);
        const size_t colorCount = tok.size() >= needed ? tok.size() - needed : 0;
        if (tok.size() < needed || (hasColor ? (colorCount != 3 && colorCount != 4) : tok.size() != needed))
            fail(source, where,
                 std::to_string(tok.size()) + " values, " + excerpt(head) + " vertices have " +
                     std::to_string(needed) + (hasColor ? " plus 3 or 4 colour values" : ""));
        size_t k = 0;
        glm::vec3 p;
        for (int c = 0; c < 3; ++c) p[c] = needFloat(tok[k++], source, where, "coordinate");
        g.positions.push_back(p);
        if (hasNormal) {
            glm::vec3 n;
            for (int c = 0; c < 3; ++c) n[c] = needFloat(tok[k++], source, where, "normal");
            g.normals.push_back(n);
        }
        if (hasColor) {
            glm::vec4 col(1.0f);
            bool integers = true;
            for (size_t c = 0; c < colorCount; ++c) {
                col[static_cast<int>(c)] = needFloat(tok[k + c], source, where, "colour");
                integers = integers && tok[k + c].find_first_of(".eE") == std::string_view::npos;
            }
            // Geomview: integer colours are 0..255, floating-point ones 0..1.
            if (integers) col = glm::vec4(glm::vec3(col) / 255.0f, colorCount == 4 ? col.a / 255.0f : 1.0f);
            g.colors.push_back(col);
            k += colorCount;
        }
        if (hasTex) {
            glm::vec2 uv;
            for (int c = 0; c < 2; ++c) uv[c] = needFloat(tok[k++], source, where, "texture coordinate");
            g.texcoords.push_back(uv);
        }
    }
    std::vector<uint32_t> poly;
    for (size_t f = 0; f < nf; ++f) {
        if (!nextContent(tok))
            fail(source, "face " + std::to_string(f),
                 "the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces");
        const std::string where = lineWhere(lines.number()) + ": face " + std::to_string(f);
        std::optional<int64_t> n = parseInteger(tok[0]);
        if (!n || *n < 0) fail(source, where, "vertex count " + excerpt(tok[0]) + " is not a count");
        if (static_cast<uint64_t>(*n) > tok.size() - 1)
            fail(source, where,
                 "declares " + std::to_string(*n) + " vertices but lists " + std::to_string(tok.size() - 1));
        // Up to 4 colour values may follow the indices.
        if (tok.size() - 1 - static_cast<size_t>(*n) > 4)
            fail(source, where,
                 std::to_string(tok.size() - 1 - static_cast<size_t>(*n)) +
                     " values after the vertex indices (at most a 4-value colour)");
        poly.clear();
        for (size_t k = 1; k <= static_cast<size_t>(*n); ++k) {
            std::optional<int64_t> v = parseInteger(tok[k]);
            if (!v) fail(source, where, "vertex index " + excerpt(tok[k]) + " is not an integer");
            if (*v < 0 || static_cast<uint64_t>(*v) >= nv) fail(source, where, outOfRange(*v, nv));
            poly.push_back(static_cast<uint32_t>(*v));
        }
        addPolygon(m, poly);
    }
    return m;
}

} // namespace easel::meshread
