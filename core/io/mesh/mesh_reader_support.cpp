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
#include <unordered_set>

namespace easel::meshread {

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
    // Linear in the corners: a face of 400,000 corners is read as fast as 400,000 triangles. Small faces
    // (nearly all) compare with the corners before; larger ones keep a set of the vertices seen.
    size_t kept = 0;
    if (v.size() <= 16) {
        for (size_t i = 0; i < v.size(); ++i)
            if (std::find(v.begin(), v.begin() + static_cast<long>(kept), v[i]) ==
                v.begin() + static_cast<long>(kept))
                v[kept++] = v[i];
    } else {
        std::unordered_set<uint32_t> seen;
        seen.reserve(v.size());
        for (size_t i = 0; i < v.size(); ++i)
            if (seen.insert(v[i]).second) v[kept++] = v[i];
    }
    v.resize(kept);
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

} // namespace easel::meshread
