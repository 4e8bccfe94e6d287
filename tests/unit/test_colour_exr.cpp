// The output colour transforms (io/colour.h) and the EXR writer (io/exr_file.h), without a GL context.
#include "io/colour.h"
#include "io/exr_file.h"
#include "io/image.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace easel;

namespace {

std::string tempPath(const std::string& name) {
    const auto d = fs::temp_directory_path() / ("easel_colour_exr_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return (d / name).string();
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

float srgbDecode(float v) {
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

} // namespace

TEST(Colour, TheBuiltInConfigDecodesSrgbToSceneLinearAndShowsSrgbAsIs) {
    const ColourConfig c = ColourConfig::builtIn();
    EXPECT_EQ(c.renderSpace(), "sRGB");
    EXPECT_EQ(c.sceneLinearSpace(), "Linear Rec.709 (sRGB)");
    const ColourTransform lin = c.toSpace(c.sceneLinearSpace());
    EXPECT_FALSE(lin.identity());
    std::vector<float> px;
    for (int i = 0; i <= 20; ++i) px.insert(px.end(), {i / 20.0f, i / 40.0f, 1.0f - i / 20.0f, 0.3f});
    std::vector<float> out = px;
    lin.apply(out.data(), out.size() / 4, 4);
    for (size_t i = 0; i < px.size(); ++i)
        EXPECT_NEAR(out[i], i % 4 == 3 ? px[i] : srgbDecode(px[i]), 1e-5f) << i;
    // The display transform of what Easel renders is the identity; so is naming the render space.
    EXPECT_TRUE(c.toDisplay().identity());
    EXPECT_TRUE(c.toSpace("srgb").identity());                                   // case-insensitive
    EXPECT_EQ(c.toSpace("scene_linear").destination(), "Linear Rec.709 (sRGB)"); // a role
}

TEST(Colour, AnUnknownSpaceOrConfigIsRefusedWithTheChoices) {
    const ColourConfig c = ColourConfig::builtIn();
    try {
        (void)c.toSpace("ACEScg");
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("no colour space or role 'ACEScg'"), std::string::npos) << m;
        EXPECT_NE(m.find("Linear Rec.709 (sRGB), sRGB, Raw"), std::string::npos) << m;
    }
    const std::string bad = tempPath("bad.ocio");
    std::ofstream(bad) << "ocio_profile_version: 2\ncolorspaces: [this is not a config\n";
    try {
        (void)ColourConfig::fromFile(bad);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(bad + ": not a usable OCIO config"), std::string::npos)
            << e.what();
    }
}

TEST(ExrFile, PartsChannelsTypesAndAttributesAreAsGivenAndRepeatable) {
    ExrPart a;
    a.name = "";
    a.width = 3, a.height = 2;
    a.channels = {"R", "G", "B", "A", "Z"};
    a.half = {true, true, true, true, false};
    for (int i = 0; i < 6; ++i) a.pixels.insert(a.pixels.end(), {0.25f, -0.5f, 1e5f, 1.0f, 123456.789f});
    ExrPart b;
    b.name = "edgeCtrl";
    b.width = 3, b.height = 2;
    b.channels = {"edgeCtrl.R"};
    b.half = {true};
    b.pixels = {0, 1, 2, 3, NAN, INFINITY};
    FileMetadata m;
    m.add("easel/style", std::string("oil"));
    m.add("easel/frame", 12.0);
    m.worldToCamera = glm::mat4(1.0f);
    m.worldToCamera->operator[](3) = glm::vec4(1, 2, 3, 1);
    m.framesPerSecond = 23.976;
    const std::string p1 = tempPath("one.exr"), p2 = tempPath("two.exr");
    writeExrParts(p1, {a, b}, m);
    writeExrParts(p2, {a, b}, m);
    EXPECT_EQ(slurp(p1), slurp(p2)); // no capture date, no clock
    auto in = OIIO::ImageInput::open(p1);
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().get_string_attribute("oiio:subimagename"), "rgba");
    EXPECT_EQ(in->spec().channelformat(0), OIIO::TypeDesc::HALF);
    EXPECT_EQ(in->spec().channelformat(4), OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(in->spec().get_string_attribute("easel/style"), "oil");
    EXPECT_EQ(in->spec().get_float_attribute("easel/frame"), 12.0f);
    EXPECT_TRUE(in->spec().get_string_attribute("DateTime").empty());
    float mat[16];
    ASSERT_TRUE(in->spec().getattribute("worldToCamera", OIIO::TypeMatrix, mat));
    EXPECT_EQ(mat[12], 1.0f);
    EXPECT_EQ(mat[14], 3.0f);
    std::vector<float> px(30);
    ASSERT_TRUE(in->read_image(0, 0, 0, 5, OIIO::TypeDesc::FLOAT, px.data()));
    EXPECT_EQ(px[1], -0.5f);
    EXPECT_TRUE(std::isinf(px[2])) << "1e5 is past half's range: Inf, as computed";
    EXPECT_NEAR(px[4], 123456.789f, 0.01f); // float keeps it
    ASSERT_TRUE(in->seek_subimage(1, 0));
    EXPECT_EQ(in->spec().get_string_attribute("oiio:subimagename"), "edgeCtrl");
    std::vector<float> e(6);
    ASSERT_TRUE(in->read_image(1, 0, 0, 1, OIIO::TypeDesc::FLOAT, e.data()));
    EXPECT_TRUE(std::isnan(e[4]));
    EXPECT_TRUE(std::isinf(e[5]));
    EXPECT_EQ(in->spec().get_string_attribute("easel/style"), "oil"); // on every part
}

TEST(ExrFile, AFailedWriteLeavesTheFileOnDisk) {
    const std::string p = tempPath("kept.exr");
    std::ofstream(p) << "the file already on disk";
    ExrPart bad;
    bad.width = 2, bad.height = 2;
    bad.channels = {"R"};
    bad.half = {true};
    bad.pixels = {1, 2, 3}; // one value short
    EXPECT_THROW(writeExrParts(p, {bad}, {}), std::runtime_error);
    EXPECT_EQ(slurp(p), "the file already on disk");
}
