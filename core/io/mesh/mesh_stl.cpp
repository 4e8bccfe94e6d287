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

} // namespace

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

} // namespace easel::meshread
