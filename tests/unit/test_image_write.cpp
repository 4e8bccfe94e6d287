// Image writing (io/image.h). PNG: every 8-bit value survives a round trip exactly, values are clamped and
// rounded to nearest, non-finite values become 0 (a byte has no NaN), and the file is compressed. EXR:
// values are written as computed, NaN and Inf included, so that a file shows what reached a target.
#include "io/image.h"

#include <OpenImageIO/imageio.h>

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

TEST(ImageWrite, ExrKeepsNonFiniteValuesAsComputed) {
    Image img;
    img.width = 4;
    img.height = 1;
    img.channels = 4;
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    img.pixels = {nan, inf, -inf, 0.5f, -2.0f, 3.0f, 0.25f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, nan, nan, nan, nan};
    const std::string path = (std::filesystem::temp_directory_path() / "easel_image_write_nan.exr").string();
    writeImage(path, img);
    // Read raw (readImage replaces non-finite values, so that none enters the renderer from a file).
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << OIIO::geterror();
    std::vector<float> back(16);
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, back.data()));
    in->close();
    EXPECT_TRUE(std::isnan(back[0]));
    EXPECT_EQ(back[1], inf);
    EXPECT_EQ(back[2], -inf);
    EXPECT_EQ(back[3], 0.5f);
    EXPECT_EQ(back[4], -2.0f); // signed values survive (control maps are signed)
    EXPECT_EQ(back[5], 3.0f);
    for (int c = 12; c < 16; ++c) EXPECT_TRUE(std::isnan(back[static_cast<size_t>(c)])) << c;
    int nonFinite = 0;
    for (float v : readImage(path).pixels) nonFinite += !std::isfinite(v);
    EXPECT_EQ(nonFinite, 0) << "readImage must not let a NaN into the renderer";
}
