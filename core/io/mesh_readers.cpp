#include "io/mesh_readers.h"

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

namespace easel {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& where, const std::string& problem) {
    throw std::runtime_error(source + ": " + (where.empty() ? "" : where + ": ") + problem);
}

std::string lineWhere(size_t line) {
    return "line " + std::to_string(line);
}

// A short, printable excerpt of a token for messages.
std::string excerpt(std::string_view s) {
    std::string out = "'";
    for (char c : s.substr(0, 40)) out += (c >= 32 && c < 127) ? c : '?';
    if (s.size() > 40) out += "...";
    return out + "'";
}

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Lines of a text, without their terminators; counts lines from 1.
class Lines {
  public:
    explicit Lines(std::string_view text, size_t pos = 0, size_t firstLine = 1)
        : text_(text), pos_(pos), next_(firstLine) {}
    bool next(std::string_view& line) {
        if (pos_ >= text_.size()) return false;
        size_t end = text_.find('\n', pos_);
        if (end == std::string_view::npos) end = text_.size();
        line = text_.substr(pos_, end - pos_);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        pos_ = end + 1;
        number_ = next_++;
        return true;
    }
    size_t number() const { return number_; }
    size_t offset() const { return pos_; }

  private:
    std::string_view text_;
    size_t pos_;
    size_t next_;
    size_t number_ = 0;
};

// Whitespace-separated tokens of one line.
class Tokens {
  public:
    explicit Tokens(std::string_view line) : s_(line) {}
    bool next(std::string_view& tok) {
        while (pos_ < s_.size() && isSpace(s_[pos_])) ++pos_;
        if (pos_ >= s_.size()) return false;
        size_t start = pos_;
        while (pos_ < s_.size() && !isSpace(s_[pos_])) ++pos_;
        tok = s_.substr(start, pos_ - start);
        return true;
    }
    std::string_view rest() {
        while (pos_ < s_.size() && isSpace(s_[pos_])) ++pos_;
        return s_.substr(pos_);
    }

  private:
    std::string_view s_;
    size_t pos_ = 0;
};

std::vector<std::string_view> splitTokens(std::string_view line) {
    std::vector<std::string_view> out;
    Tokens t(line);
    std::string_view tok;
    while (t.next(tok)) out.push_back(tok);
    return out;
}

// Whole token as a number; a leading '+' is allowed. nullopt when it is not a number at all; a number that
// does not fit a float (1e999) or is NaN/Inf comes back as it is and the caller reports it as not finite.
std::optional<double> parseNumber(std::string_view tok) {
    if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
    if (tok.empty() || tok[0] == '+') return std::nullopt;
    double v = 0.0;
    auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (ptr != tok.data() + tok.size()) return std::nullopt;
    if (ec ==
        std::errc::result_out_of_range) // too large (Inf) or too small (0 or a denormal): strtod says which
        return std::strtod(std::string(tok).c_str(), nullptr);
    if (ec != std::errc()) return std::nullopt;
    return v;
}

std::optional<int64_t> parseInteger(std::string_view tok) {
    if (!tok.empty() && tok[0] == '+') tok.remove_prefix(1);
    int64_t v = 0;
    auto [ptr, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
    if (ec != std::errc() || ptr != tok.data() + tok.size()) return std::nullopt;
    return v;
}

bool finiteFloat(double v) {
    return std::isfinite(v) && std::fabs(v) <= static_cast<double>(std::numeric_limits<float>::max());
}

// A coordinate-like value: a number that is a finite float, else a refusal naming `what`.
float needFloat(std::string_view tok, const std::string& source, const std::string& where, const char* what) {
    std::optional<double> v = parseNumber(tok);
    if (!v) fail(source, where, std::string(what) + " " + excerpt(tok) + " is not a number");
    if (!finiteFloat(*v))
        fail(source, where, std::string(what) + " " + excerpt(tok) + " is not a finite number");
    return static_cast<float>(*v);
}

void refuseNulBytes(std::string_view text, const std::string& source, const char* format) {
    size_t nul = text.find('\0');
    if (nul == std::string_view::npos) return;
    size_t line =
        static_cast<size_t>(std::count(text.begin(), text.begin() + static_cast<long>(nul), '\n')) + 1;
    fail(source, lineWhere(line),
         std::string("byte ") + std::to_string(nul) + " is a NUL byte: not a text " + format +
             " file (UTF-16 or binary?)");
}

// Adds the polygon `v` (indices already checked) to the geometry, fanned. A corner that repeats a vertex
// of the same face is dropped (fanning it would make overlapping or degenerate triangles); a face left
// with fewer than 3 vertices is skipped.
void addPolygon(MeshFileGeometry& m, std::vector<uint32_t>& v) {
    const size_t before = v.size();
    for (size_t i = 1; i < v.size();) {
        if (std::find(v.begin(), v.begin() + static_cast<long>(i), v[i]) != v.begin() + static_cast<long>(i))
            v.erase(v.begin() + static_cast<long>(i));
        else
            ++i;
    }
    if (v.size() != before) ++m.repeatedCorners;
    if (v.size() < 3) {
        ++m.tooSmall;
        return;
    }
    ++m.faces;
    if (v.size() > 3) ++m.polygonsFanned;
    for (size_t i = 1; i + 1 < v.size(); ++i) m.g.triangles.push_back({v[0], v[i], v[i + 1]});
}

std::string outOfRange(int64_t index, size_t count) {
    return "refers to vertex " + std::to_string(index) + ", which does not exist (" + std::to_string(count) +
           " vertices)";
}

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

// ---- STL ---------------------------------------------------------------------------------------------

// STL repeats each corner per triangle: corners at the same position become one vertex.
struct VertexMerger {
    std::unordered_map<uint64_t, std::vector<uint32_t>> byHash;
    SourceGeometry& g;
    explicit VertexMerger(SourceGeometry& geometry) : g(geometry) {}
    uint32_t add(glm::vec3 p) {
        for (int k = 0; k < 3; ++k)
            if (p[k] == 0.0f) p[k] = 0.0f; // -0 and +0 are one position
        uint64_t h = 1469598103934665603ull;
        for (int k = 0; k < 3; ++k) h = (h ^ std::bit_cast<uint32_t>(p[k])) * 1099511628211ull;
        auto& bucket = byHash[h];
        for (uint32_t i : bucket)
            if (g.positions[i] == p) return i;
        g.positions.push_back(p);
        bucket.push_back(static_cast<uint32_t>(g.positions.size() - 1));
        return bucket.back();
    }
};

float readF32LE(const unsigned char* p) {
    uint32_t u = uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
    return std::bit_cast<float>(u);
}

MeshFileGeometry readBinaryStl(std::string_view bytes, const std::string& source) {
    MeshFileGeometry m;
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
    const uint64_t count =
        uint64_t(b[80]) | uint64_t(b[81]) << 8 | uint64_t(b[82]) << 16 | uint64_t(b[83]) << 24;
    const uint64_t needed = 84 + 50 * count;
    if (needed > bytes.size())
        fail(source, "",
             "binary STL declares " + std::to_string(count) + " triangles (" + std::to_string(needed) +
                 " bytes) but the file has " + std::to_string(bytes.size()) + " bytes");
    if (needed < bytes.size())
        m.warnings.push_back(std::to_string(bytes.size() - needed) + " byte(s) after the " +
                             std::to_string(count) + " declared triangles ignored");
    VertexMerger merge(m.g);
    m.g.triangles.reserve(count);
    for (uint64_t t = 0; t < count; ++t) {
        const unsigned char* tri = b + 84 + 50 * t + 12; // after the facet normal
        std::vector<uint32_t> idx(3);
        for (int c = 0; c < 3; ++c) {
            glm::vec3 p(readF32LE(tri + 12 * c), readF32LE(tri + 12 * c + 4), readF32LE(tri + 12 * c + 8));
            for (int k = 0; k < 3; ++k)
                if (!std::isfinite(p[k]))
                    fail(source, "triangle " + std::to_string(t),
                         "corner " + std::to_string(c) + " has a coordinate that is not finite (NaN or Inf)");
            idx[static_cast<size_t>(c)] = merge.add(p);
        }
        addPolygon(m, idx);
    }
    return m;
}

MeshFileGeometry readAsciiStl(std::string_view text, const std::string& source) {
    refuseNulBytes(text, source, "STL");
    MeshFileGeometry m;
    VertexMerger merge(m.g);
    enum class State { Outside, InSolid, InFacet, InLoop, AfterLoop };
    State state = State::Outside;
    std::vector<uint32_t> loop;
    size_t solids = 0;
    Lines lines(text);
    std::string_view line;
    while (lines.next(line)) {
        const std::string where = lineWhere(lines.number());
        Tokens t(line);
        std::string_view key;
        if (!t.next(key)) continue;
        std::vector<std::string_view> tok;
        auto expectNone = [&] {
            std::string_view extra;
            if (t.next(extra)) fail(source, where, excerpt(key) + " followed by " + excerpt(extra));
        };
        auto unexpected = [&]() -> void {
            static const char* expected[] = {"'solid'", "'facet' or 'endsolid'", "'outer loop'",
                                             "'vertex' or 'endloop'", "'endfacet'"};
            fail(source, where,
                 excerpt(key) + " where " + expected[static_cast<int>(state)] + " was expected");
        };
        if (key == "solid") {
            if (state != State::Outside) unexpected();
            state = State::InSolid;
            ++solids;
        } else if (key == "endsolid") {
            if (state != State::InSolid) unexpected();
            state = State::Outside;
        } else if (key == "facet") {
            if (state != State::InSolid) unexpected();
            std::string_view n;
            if (t.next(n)) {
                if (n != "normal")
                    fail(source, where, "'facet' followed by " + excerpt(n) + ", not 'normal'");
                for (int k = 0; k < 3; ++k) {
                    if (!t.next(n)) fail(source, where, "the facet normal has fewer than 3 values");
                    std::optional<double> v = parseNumber(n);
                    if (!v) fail(source, where, "facet normal value " + excerpt(n) + " is not a number");
                }
                expectNone();
            }
            state = State::InFacet;
        } else if (key == "outer") {
            if (state != State::InFacet) unexpected();
            std::string_view l;
            if (!t.next(l) || l != "loop") fail(source, where, "'outer' not followed by 'loop'");
            expectNone();
            loop.clear();
            state = State::InLoop;
        } else if (key == "vertex") {
            if (state != State::InLoop) unexpected();
            glm::vec3 p;
            for (int k = 0; k < 3; ++k) {
                std::string_view v;
                if (!t.next(v)) fail(source, where, "a vertex has fewer than 3 coordinates");
                p[k] = needFloat(v, source, where, "coordinate");
            }
            expectNone();
            loop.push_back(merge.add(p));
        } else if (key == "endloop") {
            if (state != State::InLoop) unexpected();
            if (loop.size() < 3)
                fail(source, where,
                     "a facet has " + std::to_string(loop.size()) + " vertices (3 or more needed)");
            addPolygon(m, loop);
            state = State::AfterLoop;
        } else if (key == "endfacet") {
            if (state != State::AfterLoop) unexpected();
            state = State::InSolid;
        } else {
            fail(source, where, "unknown keyword " + excerpt(key));
        }
    }
    if (state != State::Outside && !(state == State::InSolid && solids > 0))
        fail(source, lineWhere(lines.number()), "the file ends inside a facet");
    if (state == State::InSolid)
        m.warnings.push_back("the last solid has no 'endsolid' (the file may be truncated)");
    return m;
}

MeshFileGeometry readStl(std::string_view bytes, const std::string& source) {
    if (bytes.size() >= 84) {
        const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
        const uint64_t count =
            uint64_t(b[80]) | uint64_t(b[81]) << 8 | uint64_t(b[82]) << 16 | uint64_t(b[83]) << 24;
        if (84 + 50 * count == bytes.size()) return readBinaryStl(bytes, source);
    }
    size_t first = 0;
    while (first < bytes.size() && (isSpace(bytes[first]) || bytes[first] == '\n')) ++first;
    const bool startsSolid =
        bytes.substr(first, 5) == "solid" &&
        (first + 5 == bytes.size() || isSpace(bytes[first + 5]) || bytes[first + 5] == '\n');
    if (startsSolid && bytes.find('\0') == std::string_view::npos) return readAsciiStl(bytes, source);
    if (bytes.size() < 84)
        fail(source, "",
             "neither ASCII STL (no 'solid' at the start) nor binary STL (" + std::to_string(bytes.size()) +
                 " bytes, shorter than the 84-byte header)");
    return readBinaryStl(bytes, source);
}

// ---- PLY ---------------------------------------------------------------------------------------------

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<PlyType> plyType(std::string_view s) {
    if (s == "char" || s == "int8") return PlyType::Int8;
    if (s == "uchar" || s == "uint8") return PlyType::UInt8;
    if (s == "short" || s == "int16") return PlyType::Int16;
    if (s == "ushort" || s == "uint16") return PlyType::UInt16;
    if (s == "int" || s == "int32") return PlyType::Int32;
    if (s == "uint" || s == "uint32") return PlyType::UInt32;
    if (s == "float" || s == "float32") return PlyType::Float32;
    if (s == "double" || s == "float64") return PlyType::Float64;
    return std::nullopt;
}

size_t plySize(PlyType t) {
    switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8:
        return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
        return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
        return 4;
    case PlyType::Float64:
        return 8;
    }
    return 1;
}

bool plyIsInteger(PlyType t) {
    return t != PlyType::Float32 && t != PlyType::Float64;
}

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::Float32;
    bool isList = false;
    PlyType countType = PlyType::UInt8;
};

struct PlyElement {
    std::string name;
    uint64_t count = 0;
    size_t headerLine = 0;
    std::vector<PlyProperty> props;
};

enum class PlyFormat { Ascii, BinaryLE, BinaryBE };

// Reads one value of `type` from binary data at `pos` (bounds checked by the caller).
double plyBinaryValue(const unsigned char* p, PlyType type, bool bigEndian) {
    unsigned char buf[8];
    const size_t n = plySize(type);
    for (size_t i = 0; i < n; ++i) buf[i] = bigEndian ? p[n - 1 - i] : p[i];
    switch (type) {
    case PlyType::Int8:
        return static_cast<int8_t>(buf[0]);
    case PlyType::UInt8:
        return buf[0];
    case PlyType::Int16: {
        int16_t v;
        std::memcpy(&v, buf, 2);
        return v;
    }
    case PlyType::UInt16: {
        uint16_t v;
        std::memcpy(&v, buf, 2);
        return v;
    }
    case PlyType::Int32: {
        int32_t v;
        std::memcpy(&v, buf, 4);
        return v;
    }
    case PlyType::UInt32: {
        uint32_t v;
        std::memcpy(&v, buf, 4);
        return v;
    }
    case PlyType::Float32: {
        float v;
        std::memcpy(&v, buf, 4);
        return v;
    }
    case PlyType::Float64: {
        double v;
        std::memcpy(&v, buf, 8);
        return v;
    }
    }
    return 0.0;
}

// Where a vertex property goes.
enum class VSlot { None, X, Y, Z, NX, NY, NZ, R, G, B, A, U, V };

VSlot vertexSlot(const std::string& n) {
    if (n == "x") return VSlot::X;
    if (n == "y") return VSlot::Y;
    if (n == "z") return VSlot::Z;
    if (n == "nx") return VSlot::NX;
    if (n == "ny") return VSlot::NY;
    if (n == "nz") return VSlot::NZ;
    if (n == "red" || n == "diffuse_red" || n == "r") return VSlot::R;
    if (n == "green" || n == "diffuse_green" || n == "g") return VSlot::G;
    if (n == "blue" || n == "diffuse_blue" || n == "b") return VSlot::B;
    if (n == "alpha" || n == "diffuse_alpha" || n == "a") return VSlot::A;
    if (n == "u" || n == "s" || n == "texture_u" || n == "texture_s") return VSlot::U;
    if (n == "v" || n == "t" || n == "texture_v" || n == "texture_t") return VSlot::V;
    return VSlot::None;
}

MeshFileGeometry readPly(std::string_view bytes, const std::string& source) {
    MeshFileGeometry m;
    SourceGeometry& g = m.g;
    // ---- header
    const size_t headerEnd = [&] {
        size_t e = bytes.find("end_header");
        return e;
    }();
    if (bytes.substr(0, 3) != "ply" || (bytes.size() > 3 && bytes[3] != '\n' && bytes[3] != '\r'))
        fail(source, lineWhere(1), "the file does not start with 'ply'");
    if (headerEnd == std::string_view::npos) fail(source, "", "the header has no 'end_header'");
    Lines lines(bytes);
    std::string_view line;
    lines.next(line); // "ply"
    std::optional<PlyFormat> format;
    std::vector<PlyElement> elements;
    bool ended = false;
    while (!ended && lines.next(line)) {
        const std::string where = lineWhere(lines.number());
        if (line.find('\0') != std::string_view::npos) fail(source, where, "a NUL byte in the header");
        Tokens t(line);
        std::string_view key;
        if (!t.next(key)) continue;
        std::vector<std::string_view> tok;
        for (std::string_view s; t.next(s);) tok.push_back(s);
        if (key == "comment" || key == "obj_info") continue;
        if (key == "end_header") {
            if (!tok.empty()) fail(source, where, "'end_header' followed by " + excerpt(tok[0]));
            ended = true;
        } else if (key == "format") {
            if (format) fail(source, where, "a second 'format' line");
            if (!elements.empty()) fail(source, where, "'format' after the first element");
            if (tok.size() != 2)
                fail(source, where, "expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
            if (tok[0] == "ascii")
                format = PlyFormat::Ascii;
            else if (tok[0] == "binary_little_endian")
                format = PlyFormat::BinaryLE;
            else if (tok[0] == "binary_big_endian")
                format = PlyFormat::BinaryBE;
            else
                fail(source, where, "unknown format " + excerpt(tok[0]));
            if (tok[1] != "1.0" && tok[1] != "1")
                fail(source, where, "unsupported PLY version " + excerpt(tok[1]));
        } else if (key == "element") {
            if (tok.size() != 2) fail(source, where, "expected 'element <name> <count>'");
            std::optional<int64_t> c = parseInteger(tok[1]);
            if (!c || *c < 0)
                fail(source, where,
                     "element " + excerpt(tok[0]) + " count " + excerpt(tok[1]) + " is not a count");
            for (const PlyElement& e : elements)
                if (e.name == tok[0]) fail(source, where, "element " + excerpt(tok[0]) + " declared twice");
            elements.push_back({std::string(tok[0]), static_cast<uint64_t>(*c), lines.number(), {}});
        } else if (key == "property") {
            if (elements.empty()) fail(source, where, "a property before any element");
            PlyProperty p;
            if (!tok.empty() && tok[0] == "list") {
                if (tok.size() != 4)
                    fail(source, where, "expected 'property list <count type> <index type> <name>'");
                std::optional<PlyType> ct = plyType(tok[1]), it = plyType(tok[2]);
                if (!ct) fail(source, where, "unknown type " + excerpt(tok[1]));
                if (!it) fail(source, where, "unknown type " + excerpt(tok[2]));
                if (!plyIsInteger(*ct))
                    fail(source, where,
                         "a list count of type " + excerpt(tok[1]) + " (must be an integer type)");
                p.isList = true;
                p.countType = *ct;
                p.type = *it;
                p.name = tok[3];
            } else {
                if (tok.size() != 2) fail(source, where, "expected 'property <type> <name>'");
                std::optional<PlyType> ty = plyType(tok[0]);
                if (!ty) fail(source, where, "unknown type " + excerpt(tok[0]));
                p.type = *ty;
                p.name = tok[1];
            }
            for (const PlyProperty& q : elements.back().props)
                if (q.name == p.name) fail(source, where, "property " + excerpt(p.name) + " declared twice");
            elements.back().props.push_back(std::move(p));
        } else {
            // Some writers put free text in the header (Blender 2.4: "Created by ..."): ignored, with a
            // warning.
            m.warnings.push_back(where + ": header line with the unknown keyword " + excerpt(key) +
                                 " ignored");
        }
    }
    if (!ended) fail(source, "", "the header has no 'end_header'");
    if (!format) fail(source, "", "the header has no 'format' line");
    const size_t dataStart = std::min(lines.offset(), bytes.size());
    const uint64_t dataBytes = bytes.size() - dataStart;

    // ---- what the elements mean
    const PlyElement* vertexEl = nullptr;
    const PlyElement* faceEl = nullptr;
    for (const PlyElement& e : elements) {
        if (e.count > 0 && e.props.empty())
            fail(source, lineWhere(e.headerLine),
                 "element " + excerpt(e.name) + " has " + std::to_string(e.count) +
                     " entries but no properties");
        if (e.name == "vertex") vertexEl = &e;
        if (e.name == "face") faceEl = &e;
    }
    if (!vertexEl) fail(source, "", "the header declares no 'vertex' element");
    std::vector<VSlot> slots;
    bool seen[13] = {};
    for (const PlyProperty& p : vertexEl->props) {
        VSlot s = p.isList ? VSlot::None : vertexSlot(p.name);
        if (s != VSlot::None && seen[static_cast<int>(s)]) s = VSlot::None; // r and red both: the first wins
        seen[static_cast<int>(s)] = true;
        slots.push_back(s);
    }
    for (VSlot s : {VSlot::X, VSlot::Y, VSlot::Z})
        if (!seen[static_cast<int>(s)])
            fail(source, lineWhere(vertexEl->headerLine),
                 "the vertex element has no '" +
                     std::string(s == VSlot::X   ? "x"
                                 : s == VSlot::Y ? "y"
                                                 : "z") +
                     "' property");
    const bool hasNormal = seen[int(VSlot::NX)] && seen[int(VSlot::NY)] && seen[int(VSlot::NZ)];
    const bool hasColor = seen[int(VSlot::R)] && seen[int(VSlot::G)] && seen[int(VSlot::B)];
    const bool hasTex = seen[int(VSlot::U)] && seen[int(VSlot::V)];
    int faceList = -1;
    if (faceEl) {
        for (size_t i = 0; i < faceEl->props.size(); ++i)
            if (faceEl->props[i].isList &&
                (faceEl->props[i].name == "vertex_indices" || faceEl->props[i].name == "vertex_index"))
                faceList = static_cast<int>(i);
        if (faceList < 0 && faceEl->count > 0)
            fail(source, lineWhere(faceEl->headerLine), "the face element has no 'vertex_indices' list");
        if (faceList >= 0 && !plyIsInteger(faceEl->props[static_cast<size_t>(faceList)].type))
            fail(source, lineWhere(faceEl->headerLine), "face vertex indices of a floating-point type");
    }

    // ---- counts against the bytes: each entry needs at least this many bytes
    uint64_t minimum = 0;
    for (const PlyElement& e : elements) {
        uint64_t per = 0;
        for (const PlyProperty& p : e.props)
            per += *format == PlyFormat::Ascii ? 2 : (p.isList ? plySize(p.countType) : plySize(p.type));
        if (per > 0 && e.count > (dataBytes + 1) / per)
            fail(source, lineWhere(e.headerLine),
                 "element " + excerpt(e.name) + " declares " + std::to_string(e.count) +
                     " entries, more than the " + std::to_string(dataBytes) +
                     " bytes after the header can hold (truncated file or wrong count)");
        minimum += per * e.count;
        if (minimum > dataBytes + 1)
            fail(source, lineWhere(e.headerLine),
                 "the elements up to " + excerpt(e.name) + " need at least " + std::to_string(minimum) +
                     " bytes, the file has " + std::to_string(dataBytes) +
                     " after the header (truncated file or wrong count)");
    }

    const size_t nv = static_cast<size_t>(vertexEl->count);
    g.positions.reserve(nv);
    if (hasNormal) g.normals.reserve(nv);
    if (hasColor) g.colors.reserve(nv);
    if (hasTex) g.texcoords.reserve(nv);

    // ---- data
    size_t pos = dataStart;
    Lines asciiLines(bytes, dataStart, lines.number() + 1);
    std::vector<std::string_view> tok;
    size_t tokIndex = 0;
    std::string where;
    // The next value of an entry: from the current ASCII line or the binary data.
    auto value = [&](PlyType type, const char* what) -> double {
        if (*format == PlyFormat::Ascii) {
            if (tokIndex >= tok.size()) fail(source, where, std::string("the line ends before its ") + what);
            std::string_view s = tok[tokIndex++];
            if (plyIsInteger(type)) {
                std::optional<int64_t> i = parseInteger(s);
                if (!i) fail(source, where, std::string(what) + " " + excerpt(s) + " is not an integer");
                return static_cast<double>(*i);
            }
            std::optional<double> d = parseNumber(s);
            if (!d) fail(source, where, std::string(what) + " " + excerpt(s) + " is not a number");
            return *d;
        }
        const size_t n = plySize(type);
        if (pos + n > bytes.size()) fail(source, where, std::string("the file ends inside its ") + what);
        double v = plyBinaryValue(reinterpret_cast<const unsigned char*>(bytes.data()) + pos, type,
                                  *format == PlyFormat::BinaryBE);
        pos += n;
        return v;
    };
    auto beginEntry = [&](const PlyElement& e, uint64_t i) {
        if (*format == PlyFormat::Ascii) {
            std::string_view l;
            do {
                if (!asciiLines.next(l))
                    fail(source, "element " + excerpt(e.name) + " " + std::to_string(i),
                         "the file ends after " + std::to_string(i) + " of " + std::to_string(e.count) +
                             " entries");
                tok = splitTokens(l);
            } while (tok.empty());
            tokIndex = 0;
            where = lineWhere(asciiLines.number()) + ": " + e.name + " " + std::to_string(i);
        } else {
            where = e.name + " " + std::to_string(i) + " (byte " + std::to_string(pos) + ")";
        }
    };
    auto endEntry = [&]() {
        if (*format == PlyFormat::Ascii && tokIndex != tok.size())
            fail(source, where,
                 std::to_string(tok.size()) + " values where the header declares " +
                     std::to_string(tokIndex));
    };
    auto colorValue = [](double v, PlyType t) {
        switch (t) {
        case PlyType::UInt8:
        case PlyType::Int8:
            return static_cast<float>(v / 255.0);
        case PlyType::UInt16:
        case PlyType::Int16:
            return static_cast<float>(v / 65535.0);
        case PlyType::UInt32:
        case PlyType::Int32:
            return static_cast<float>(v / 4294967295.0);
        default:
            return static_cast<float>(v);
        }
    };
    std::vector<uint32_t> poly;
    for (const PlyElement& e : elements) {
        const bool isVertex = &e == vertexEl, isFace = &e == faceEl;
        for (uint64_t i = 0; i < e.count; ++i) {
            beginEntry(e, i);
            glm::vec3 p(0.0f), n(0.0f);
            glm::vec4 c(1.0f);
            glm::vec2 uv(0.0f);
            for (size_t k = 0; k < e.props.size(); ++k) {
                const PlyProperty& prop = e.props[k];
                if (prop.isList) {
                    double countValue = value(prop.countType, "list count");
                    if (countValue < 0) fail(source, where, prop.name + ": negative list count");
                    const uint64_t count = static_cast<uint64_t>(countValue);
                    if (*format != PlyFormat::Ascii && count * plySize(prop.type) > bytes.size() - pos)
                        fail(source, where,
                             prop.name + ": a list of " + std::to_string(count) +
                                 " values runs past the end of the file");
                    if (*format == PlyFormat::Ascii && count > tok.size() - tokIndex)
                        fail(source, where,
                             prop.name + ": a list of " + std::to_string(count) + " values, the line has " +
                                 std::to_string(tok.size() - tokIndex) + " left");
                    const bool indices = isFace && static_cast<int>(k) == faceList;
                    if (indices) poly.clear();
                    for (uint64_t j = 0; j < count; ++j) {
                        double v = value(prop.type, "list value");
                        if (indices) {
                            if (v < 0 || v >= static_cast<double>(nv))
                                fail(source, where, outOfRange(static_cast<int64_t>(v), nv));
                            poly.push_back(static_cast<uint32_t>(v));
                        }
                    }
                    if (indices) addPolygon(m, poly);
                    continue;
                }
                const double v = value(prop.type, prop.name.c_str());
                if (!isVertex) continue;
                const VSlot s = slots[k];
                if (s == VSlot::None) continue;
                if (!finiteFloat(v)) fail(source, where, prop.name + " is not a finite number");
                const float f = static_cast<float>(v);
                switch (s) {
                case VSlot::X:
                    p.x = f;
                    break;
                case VSlot::Y:
                    p.y = f;
                    break;
                case VSlot::Z:
                    p.z = f;
                    break;
                case VSlot::NX:
                    n.x = f;
                    break;
                case VSlot::NY:
                    n.y = f;
                    break;
                case VSlot::NZ:
                    n.z = f;
                    break;
                case VSlot::R:
                    c.r = colorValue(v, prop.type);
                    break;
                case VSlot::G:
                    c.g = colorValue(v, prop.type);
                    break;
                case VSlot::B:
                    c.b = colorValue(v, prop.type);
                    break;
                case VSlot::A:
                    c.a = colorValue(v, prop.type);
                    break;
                case VSlot::U:
                    uv.x = f;
                    break;
                case VSlot::V:
                    uv.y = f;
                    break;
                case VSlot::None:
                    break;
                }
            }
            endEntry();
            if (isVertex) {
                g.positions.push_back(p);
                if (hasNormal) g.normals.push_back(n);
                if (hasColor) g.colors.push_back(c);
                if (hasTex) g.texcoords.push_back(uv);
            }
        }
    }
    if (*format != PlyFormat::Ascii && pos < bytes.size())
        m.warnings.push_back(std::to_string(bytes.size() - pos) + " byte(s) after the last element ignored");
    return m;
}

} // namespace

MeshFileGeometry readMeshBytes(MeshFormat format, std::string_view bytes, const std::string& source,
                               const std::string& baseDir) {
    if (bytes.size() > kMaxMeshFileBytes)
        fail(source, "",
             "file is " + std::to_string(bytes.size()) + " bytes, more than the limit of " +
                 std::to_string(kMaxMeshFileBytes));
    switch (format) {
    case MeshFormat::Obj:
        return readObj(bytes, source, baseDir);
    case MeshFormat::Ply:
        return readPly(bytes, source);
    case MeshFormat::Off:
        return readOff(bytes, source);
    case MeshFormat::Stl:
        return readStl(bytes, source);
    }
    fail(source, "", "unknown mesh format");
}

} // namespace easel
