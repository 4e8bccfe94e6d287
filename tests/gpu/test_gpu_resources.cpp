// gpu::Texture2D read-back: whole rows in bands (a float target of 8K at render scale 2 is more bytes than
// one GL call can take), the same values as one read, for every format.
#include "gpu/resources.h"
#include "gpu_fixture.h"

#include <cstdint>
#include <vector>

using namespace easel;

namespace {

class TextureReadTest : public easel::testing::GpuTest {};

// A 37x23 texture (odd sizes: the last band is short) whose texel (x, y) holds values made of x and y.
gpu::Texture2D pattern(gpu::Format format) {
    const int w = 37, h = 23;
    gpu::Texture2D t(w, h, format, false);
    if (format == gpu::Format::RGBA8) {
        std::vector<uint8_t> px(static_cast<size_t>(w) * h * 4);
        for (size_t i = 0; i < px.size(); ++i) px[i] = static_cast<uint8_t>((i * 7 + i / 148) % 251);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        t.upload(px.data(), GL_RGBA, GL_UNSIGNED_BYTE);
    } else if (format == gpu::Format::Depth32F) {
        std::vector<float> px(static_cast<size_t>(w) * h);
        for (size_t i = 0; i < px.size(); ++i) px[i] = static_cast<float>(i % 97) / 97.0f;
        t.upload(px.data(), GL_DEPTH_COMPONENT, GL_FLOAT);
    } else {
        std::vector<float> px(static_cast<size_t>(w) * h * 4);
        for (size_t i = 0; i < px.size(); ++i) px[i] = static_cast<float>(i) * 0.25f - 300.0f;
        t.upload(px.data(), GL_RGBA, GL_FLOAT);
    }
    return t;
}

} // namespace

TEST_F(TextureReadTest, BandsOfRowsReadTheSameValuesAsOneRead) {
    for (gpu::Format f : {gpu::Format::RGBA8, gpu::Format::RGBA32F, gpu::Format::Depth32F}) {
        const gpu::Texture2D t = pattern(f);
        const std::vector<float> whole = t.readRGBA();
        ASSERT_EQ(whole.size(), 37u * 23u * 4u);
        const size_t texel = f == gpu::Format::RGBA8 ? 4 : f == gpu::Format::Depth32F ? 4 : 16;
        // 5 rows a call (the last band 3 rows), one row a call, and less than a row (still a row a call).
        for (size_t limit : {texel * 37 * 5, texel * 37, size_t{1}}) {
            const std::vector<float> banded = t.readRGBA(limit);
            ASSERT_EQ(banded, whole) << gpu::formatName(f) << ", at most " << limit << " bytes a call";
        }
        if (f == gpu::Format::RGBA32F) {
            EXPECT_FLOAT_EQ(whole[0], -300.0f);
            EXPECT_FLOAT_EQ(whole.back(), static_cast<float>(whole.size() - 1) * 0.25f - 300.0f);
        }
    }
}
