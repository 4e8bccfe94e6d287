// Messages are one line of bounded length (scene/message.h): a file can hold a 48 MB string, and a message
// quoting it keeps its start (the file's name) and its end (the problem).
#include "scene/message.h"

#include <gtest/gtest.h>

#include <chrono>

using namespace easel;

TEST(Message, ShortTextStaysAsItIs) {
    EXPECT_EQ(boundedLine("a.gltf: /nodes/3/mesh: mesh 9 does not exist"),
              "a.gltf: /nodes/3/mesh: mesh 9 does not exist");
}

TEST(Message, LineBreaksAndControlCharactersBecomeSpaces) {
    EXPECT_EQ(boundedLine("first\nsecond\tthird\r\n"), "first second third");
}

TEST(Message, HugeTextKeepsItsStartAndEndWithinTheLimit) {
    const std::string huge =
        "scene.gltf: /nodes/0/name: '" + std::string(48u << 20, 'x') + "' is not allowed";
    const auto start = std::chrono::steady_clock::now();
    const std::string m = boundedLine(huge);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(500));
    EXPECT_LE(m.size(), kMaxMessageChars);
    EXPECT_EQ(m.rfind("scene.gltf: /nodes/0/name: '", 0), 0u) << m;
    EXPECT_NE(m.find("..."), std::string::npos);
    EXPECT_EQ(m.substr(m.size() - 16), "' is not allowed");
}

TEST(Message, CutsNeverSplitAUtf8Sequence) {
    std::string text;
    for (int i = 0; i < 400; ++i) text += "\xc3\xa9"; // e acute, two bytes
    for (const std::string& m : {boundedLine(text, 101), quoteExcerpt(text, 31)}) {
        size_t continuation = 0;
        for (size_t i = 0; i < m.size(); ++i) {
            const unsigned char c = static_cast<unsigned char>(m[i]);
            if ((c & 0xC0u) == 0x80u) {
                ++continuation;
                ASSERT_GT(i, 0u);
                EXPECT_EQ(static_cast<unsigned char>(m[i - 1]), 0xc3u) << "a split sequence at " << i;
            }
        }
        EXPECT_GT(continuation, 0u);
    }
}

TEST(Message, QuotesAreCutAtTheirEnd) {
    EXPECT_EQ(quoteExcerpt("short"), "short");
    const std::string q = quoteExcerpt(std::string(1000, 'k'));
    EXPECT_EQ(q.size(), kMaxQuoteChars);
    EXPECT_EQ(q.substr(q.size() - 3), "...");
}

TEST(Message, JsonLibraryPrefixIsDropped) {
    EXPECT_EQ(plainJsonMessage("[json.exception.type_error.302] type must be number, but is string"),
              "type must be number, but is string");
    EXPECT_EQ(plainJsonMessage("plain"), "plain");
}
