#pragma once
// Messages for people: every error and warning Easel shows or prints is one line of bounded length. A file
// can hold a 48 MB string, and a message that quotes it must not.
#include <string>
#include <string_view>

namespace easel {

// The longest message printed (characters); a longer one keeps its start and its end around "...".
inline constexpr size_t kMaxMessageChars = 400;
// The longest quotation of a file's own text inside a message (a key, a value, a token).
inline constexpr size_t kMaxQuoteChars = 60;

// `text` on one line (line breaks, tabs and other control characters become spaces; trailing spaces go)
// and at most `maxChars` characters, cut in its middle with "..." so that both the file's name at the start
// and the problem at the end survive. Never splits a UTF-8 sequence.
std::string boundedLine(std::string_view text, size_t maxChars = kMaxMessageChars);
// A quotation of the file's own text for a message: boundedLine at kMaxQuoteChars, cut at its end.
std::string quoteExcerpt(std::string_view text, size_t maxChars = kMaxQuoteChars);

// A JSON library message in plain words: without nlohmann's "[json.exception.type_error.302] " prefix, on
// one bounded line ("type must be number, but is string").
std::string plainJsonMessage(std::string_view what);

} // namespace easel
