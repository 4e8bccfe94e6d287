#pragma once
// Internal to the mesh readers (mesh_readers.h): the text scanning, number parsing and refusal helpers
// the four format readers share, and the readers themselves. Not for use outside core/io/mesh_*.cpp.
#include "io/mesh/mesh_readers.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace easel::meshread {

// Throws std::runtime_error "<source>: <where>: <problem>" (no "<where>: " when it is empty).
[[noreturn]] void fail(const std::string& source, const std::string& where, const std::string& problem);
std::string lineWhere(size_t line);
// A short, printable excerpt of a token for messages.
std::string excerpt(std::string_view s);
bool isSpace(char c);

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

std::vector<std::string_view> splitTokens(std::string_view line);
// Whole token as a number; a leading '+' is allowed. nullopt when it is not a number at all; a number that
// does not fit a float (1e999) or is NaN/Inf comes back as it is and the caller reports it as not finite.
std::optional<double> parseNumber(std::string_view tok);
std::optional<int64_t> parseInteger(std::string_view tok);
bool finiteFloat(double v);
// A coordinate-like value: a number that is a finite float, else a refusal naming `what`.
float needFloat(std::string_view tok, const std::string& source, const std::string& where, const char* what);
// Refuses a text format whose bytes hold a NUL (UTF-16 or binary), naming the line.
void refuseNulBytes(std::string_view text, const std::string& source, const char* format);
// Adds the polygon `v` (indices already checked) to the geometry, fanned; repeated corners are dropped and
// a face left with fewer than 3 vertices is skipped (both counted in `m`).
void addPolygon(MeshFileGeometry& m, std::vector<uint32_t>& v);
// "refers to vertex I, which does not exist (N vertices)".
std::string outOfRange(int64_t index, size_t count);

// The readers, one file each (mesh_obj.cpp, mesh_off.cpp, mesh_stl.cpp, mesh_ply.cpp).
MeshFileGeometry readObj(std::string_view text, const std::string& source, const std::string& baseDir);
MeshFileGeometry readOff(std::string_view text, const std::string& source);
MeshFileGeometry readStl(std::string_view bytes, const std::string& source);
MeshFileGeometry readPly(std::string_view bytes, const std::string& source);

} // namespace easel::meshread
