// PNG writing (io/image.h): every 8-bit value survives a round trip exactly, values are clamped and
// rounded to nearest, non-finite values become 0, and the file is compressed.
#include "io/image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

using namespace easel;

TEST(ImageWrite, PngRoundTripsEveryByteAndClampsTheRest) {
    Image img;
    img.width = 256;
    img.height = 3;
    img.channels = 3; // no alpha: reading associates colour with a zero alpha
    img.pixels.resize(static_cast<size_t>(img.width) * img.height * 3);
    for (int x = 0; x < 256; ++x)
        for (int c = 0; c < 3; ++c) {
            img.pixels[(static_cast<size_t>(x)) * 3 + c] = static_cast<float>(x) / 255.0f; // row 0: b / 255
            // Row 1: halfway below and just above each byte; row 2: out of range and non-finite.
            img.pixels[(256 + static_cast<size_t>(x)) * 3 + c] = (static_cast<float>(x) - 0.49f) / 255.0f;
            const float odd[] = {-1.0f, 7.0f, std::numeric_limits<float>::quiet_NaN(),
                                 std::numeric_limits<float>::infinity()};
            img.pixels[(512 + static_cast<size_t>(x)) * 3 + c] = odd[(x + c) % 4];
        }
    const std::string path = (std::filesystem::temp_directory_path() / "easel_image_write.png").string();
    writeImage(path, img);
    const Image back = readImage(path);
    ASSERT_EQ(back.width, 256);
    ASSERT_EQ(back.height, 3);
    ASSERT_EQ(back.channels, 3);
    for (int x = 0; x < 256; ++x)
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(std::lround(back.at(x, 0, c) * 255.0f), x) << "byte " << x;
            EXPECT_EQ(std::lround(back.at(x, 1, c) * 255.0f), std::max(x, 0)) << "rounding of " << x;
            const float expected[] = {0.0f, 1.0f, 0.0f, 0.0f}; // NaN and infinity become 0
            EXPECT_EQ(back.at(x, 2, c), expected[(x + c) % 4]) << x << " " << c;
        }
    // A flat image compresses to far less than its raw bytes.
    Image flat;
    flat.width = flat.height = 256;
    flat.channels = 3;
    flat.pixels.assign(256 * 256 * 3, 0.5f);
    writeImage(path, flat);
    EXPECT_LT(std::filesystem::file_size(path), flat.pixels.size() / 50);
}
