#include "scene/message.h"

namespace easel {
namespace {

// Moves `at` back to the start of a UTF-8 sequence (continuation bytes are 10xxxxxx).
size_t sequenceStart(std::string_view s, size_t at) {
    while (at > 0 && at < s.size() && (static_cast<unsigned char>(s[at]) & 0xC0u) == 0x80u) --at;
    return at;
}

// Moves `at` forward to the start of a UTF-8 sequence.
size_t nextSequenceStart(std::string_view s, size_t at) {
    while (at < s.size() && (static_cast<unsigned char>(s[at]) & 0xC0u) == 0x80u) ++at;
    return at;
}

std::string oneLine(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) out += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? ' ' : c;
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

} // namespace

std::string boundedLine(std::string_view text, size_t maxChars) {
    // Only the parts that can be kept are copied: a message of 48 MB costs no more than one of 400 bytes.
    if (maxChars < 8) maxChars = 8;
    if (text.size() <= maxChars) return oneLine(text);
    const size_t keep = maxChars - 3, head = sequenceStart(text, keep * 2 / 5);
    const size_t tail = nextSequenceStart(text, text.size() - (keep - head));
    return oneLine(text.substr(0, head)) + "..." + oneLine(text.substr(tail));
}

std::string quoteExcerpt(std::string_view text, size_t maxChars) {
    if (maxChars < 4) maxChars = 4;
    if (text.size() <= maxChars) return oneLine(text);
    return oneLine(text.substr(0, sequenceStart(text, maxChars - 3))) + "...";
}

std::string plainJsonMessage(std::string_view what) {
    if (what.rfind("[json.exception.", 0) == 0)
        if (size_t close = what.find("] "); close != std::string_view::npos) what.remove_prefix(close + 2);
    return boundedLine(what);
}

} // namespace easel
