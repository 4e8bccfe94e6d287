// Pipeline-ready output of `easel render`: every part at the delivery size, compositing conventions (the
// beauty part with Z in camera units, velocity in delivered pixels), metadata and byte-identical files,
// colour management checked against OpenColorIO itself, shot control (--camera, --animation, the default
// range, `easel info`) on a skinned multi-clip model, a resume that keeps only frames of the same render,
// and the command line (--version, COMMAND --help, case-insensitive names, exit codes). Runs the easel
// executable.
#include "editor_script.h"
#include "io/image.h"

#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
namespace OCIO = OCIO_NAMESPACE;
using namespace easel;
using easel::testing::failedWithOneLine;
using easel::testing::shellStatus;

namespace {

std::string dir() {
    static const std::string d = [] {
        auto p = fs::temp_directory_path() / ("easel_cli_delivery_" + std::to_string(::getpid()));
        fs::remove_all(p);
        fs::create_directories(p);
        return p.string();
    }();
    return d;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs easel; stdout to TAG.out and stderr to TAG.err in the test folder. Returns the exit status.
int run(const std::string& args, const std::string& tag = "run") {
    const std::string cmd = std::string(EASEL_BINARY_DIR) + "/app/easel " + args + " > " + dir() + "/" + tag +
                            ".out 2> " + dir() + "/" + tag + ".err";
    return shellStatus(std::system(cmd.c_str()));
}

std::string err(const std::string& tag = "run") {
    return slurp(dir() + "/" + tag + ".err");
}

// The skinned, morphed two-clip, two-camera model (tests/data/make_shot_scene.py).
const std::string& shotScene() {
    static const std::string path = [] {
        const std::string out = dir() + "/shot.gltf";
        const std::string cmd = "python3 " + std::string(EASEL_TEST_DATA) + "/make_shot_scene.py " + out;
        return std::system(cmd.c_str()) == 0 ? out : std::string();
    }();
    return path;
}

struct Part {
    std::string name;
    int width = 0, height = 0, fullWidth = 0, fullHeight = 0;
    std::vector<std::string> channels;
    std::vector<OIIO::TypeDesc> formats;
    std::vector<float> pixels;
};

std::vector<Part> readParts(const std::string& path) {
    std::vector<Part> parts;
    auto in = OIIO::ImageInput::open(path);
    if (!in) return parts;
    for (int s = 0; in->seek_subimage(s, 0); ++s) {
        const OIIO::ImageSpec& spec = in->spec();
        Part p;
        p.name = spec.get_string_attribute("oiio:subimagename");
        p.width = spec.width, p.height = spec.height;
        p.fullWidth = spec.full_width, p.fullHeight = spec.full_height;
        p.channels = spec.channelnames;
        for (int c = 0; c < spec.nchannels; ++c) p.formats.push_back(spec.channelformat(c));
        p.pixels.resize(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
        in->read_image(s, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, p.pixels.data());
        parts.push_back(std::move(p));
    }
    return parts;
}

int channelIndex(const Part& p, const std::string& name) {
    for (size_t c = 0; c < p.channels.size(); ++c)
        if (p.channels[c] == name) return static_cast<int>(c);
    return -1;
}

float srgbEncode(float l) {
    return l <= 0.0031308f ? 12.92f * l : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f;
}

const std::string kSmall = " --size 160x90 --progress none";

} // namespace

TEST(CliDelivery, EveryPartIsAtTheDeliverySizeWhateverTheRenderScale) {
    // Render scale 1.5: internal targets are 240x135.
    ASSERT_EQ(run("render --aov all --scale 1.5 --output " + dir() + "/all.exr" + kSmall), 0) << err();
    const auto parts = readParts(dir() + "/all.exr");
    ASSERT_GE(parts.size(), 12u);
    for (const Part& p : parts) {
        EXPECT_EQ(p.width, 160) << p.name;
        EXPECT_EQ(p.height, 90) << p.name;
        EXPECT_EQ(p.fullWidth, 160) << p.name;
        EXPECT_EQ(p.fullHeight, 90) << p.name;
        // Lookup tiles are not images of the frame.
        EXPECT_NE(p.name, "offsetTiles");
    }
    // A single target too.
    ASSERT_EQ(run("render --target EDGECTRL --scale 1.5 --output " + dir() + "/edge.exr" + kSmall), 0)
        << err();
    const auto edge = readParts(dir() + "/edge.exr");
    ASSERT_EQ(edge.size(), 1u);
    EXPECT_EQ(edge[0].width, 160);
    EXPECT_EQ(edge[0].height, 90);
}

TEST(CliDelivery, VelocityIsInDeliveredPixelsAtAnyRenderScale) {
    const std::string& scene = shotScene();
    ASSERT_FALSE(scene.empty());
    // The box moves up 1.2 units in 0.5 s (clip Jump): a few delivered pixels per frame.
    auto meanMotion = [&](const std::string& scale) {
        const std::string out = dir() + "/vel" + scale + ".exr";
        EXPECT_EQ(run("render " + scene + " --animation Jump --frames 6 --quality none --scale " + scale +
                      " --aov velocity --output " + out + kSmall),
                  0)
            << err();
        for (const Part& p : readParts(out)) {
            if (p.name != "velocity") continue;
            const int y = channelIndex(p, "velocity.G");
            double sum = 0.0;
            size_t n = 0;
            for (size_t i = 0; i < p.pixels.size(); i += p.channels.size())
                if (std::abs(p.pixels[i + static_cast<size_t>(y)]) > 0.05f)
                    sum += p.pixels[i + static_cast<size_t>(y)], ++n;
            return n > 0 ? sum / static_cast<double>(n) : 0.0;
        }
        return 0.0;
    };
    const double one = meanMotion("1"), scaled = meanMotion("2");
    EXPECT_GT(one, 0.5); // upward motion, +y up, in pixels
    EXPECT_NEAR(scaled, one, 0.1 * one);
}

TEST(CliDelivery, TheBeautyPartHoldsZInCameraUnits) {
    const std::string& scene = shotScene();
    ASSERT_FALSE(scene.empty());
    // From the side camera (x = 8, looking along -X) the morph box's face at x = 2.5 is 5.5 units away.
    ASSERT_EQ(run("render " + scene + " --camera Side --animation wave --frames 1 --aov depth --output " +
                  dir() + "/z.exr" + kSmall),
              0)
        << err();
    const auto parts = readParts(dir() + "/z.exr");
    ASSERT_EQ(parts.size(), 2u);
    const Part& beauty = parts[0];
    EXPECT_EQ(beauty.name, "rgba");
    EXPECT_EQ(beauty.channels, (std::vector<std::string>{"R", "G", "B", "A", "Z"}));
    EXPECT_EQ(beauty.formats[0], OIIO::TypeDesc::HALF);
    EXPECT_EQ(beauty.formats[4], OIIO::TypeDesc::FLOAT);
    EXPECT_EQ(parts[1].name, "depth");
    EXPECT_EQ(parts[1].channels[0], "depth.R"); // the normalised hardware depth beside Z
    const size_t C = beauty.channels.size();
    size_t face = 0, background = 0;
    float lo = 1e30f;
    for (size_t i = 4; i < beauty.pixels.size(); i += C) {
        const float z = beauty.pixels[i];
        ASSERT_TRUE(std::isfinite(z));
        if (z == 1e10f) {
            ++background;
            continue;
        }
        lo = std::min(lo, z);
        face += std::abs(z - 5.5f) < 0.01f ? 1 : 0;
    }
    EXPECT_GT(face, 50u);       // the face, planar at 5.5 units
    EXPECT_GT(background, 50u); // the sky above the horizon
    // The ground's nearest visible point: the bottom of the view (half of yfov 0.7 below the axis) meets
    // the ground 1.5 / tan(0.35) = 4.1 units away.
    EXPECT_NEAR(lo, 1.5f / std::tan(0.35f), 0.15f);
}

TEST(CliDelivery, FilesCarryTheCameraAndFrameAndAreIdenticalForIdenticalRenders) {
    const std::string& scene = shotScene();
    ASSERT_FALSE(scene.empty());
    const std::string base = "render " + scene + " --camera Front --animation Wave --frames 4 --fps 24";
    ASSERT_EQ(run(base + " --aov all --output " + dir() + "/meta1.exr" + kSmall), 0) << err();
    ASSERT_EQ(run(base + " --aov all --output " + dir() + "/meta2.exr" + kSmall), 0) << err();
    EXPECT_EQ(slurp(dir() + "/meta1.exr"), slurp(dir() + "/meta2.exr"))
        << "identical renders, different bytes";
    ASSERT_EQ(run("--version", "version"), 0);
    std::string version = slurp(dir() + "/version.out");
    ASSERT_EQ(version.rfind("easel ", 0), 0u) << version;
    version = version.substr(6, version.find('\n') - 6);

    auto in = OIIO::ImageInput::open(dir() + "/meta1.exr");
    ASSERT_TRUE(in);
    const OIIO::ImageSpec& spec = in->spec();
    float m[16] = {};
    ASSERT_TRUE(spec.getattribute("worldToCamera", OIIO::TypeMatrix, m));
    // The Front camera at (0, 1.5, 8), unrotated: world to camera moves by (0, -1.5, -8) (row vectors).
    EXPECT_NEAR(m[12], 0.0f, 1e-5f);
    EXPECT_NEAR(m[13], -1.5f, 1e-5f);
    EXPECT_NEAR(m[14], -8.0f, 1e-5f);
    EXPECT_NEAR(m[0], 1.0f, 1e-5f);
    ASSERT_TRUE(spec.getattribute("worldToNDC", OIIO::TypeMatrix, m));
    EXPECT_EQ(spec.get_string_attribute("easel/version"), version);
    EXPECT_EQ(spec.get_string_attribute("easel/style"), "watercolor");
    EXPECT_EQ(spec.get_string_attribute("easel/quality"), "Final");
    EXPECT_EQ(spec.get_string_attribute("easel/scene"), scene);
    EXPECT_EQ(spec.get_float_attribute("easel/frame"), 4.0f);
    EXPECT_GT(spec.get_float_attribute("easel/camera/focalLength"), 10.0f);
    EXPECT_EQ(spec.get_string_attribute("easel/fingerprint").size(), 16u);
    in->close();
    if (std::system("command -v exrheader > /dev/null") == 0) {
        const std::string cmd = "exrheader " + dir() + "/meta1.exr > " + dir() + "/exrheader.txt 2>&1";
        ASSERT_EQ(std::system(cmd.c_str()), 0);
        const std::string header = slurp(dir() + "/exrheader.txt");
        for (const char* attr :
             {"worldToCamera (type m44f)", "worldToNDC (type m44f)", "framesPerSecond (type rational): 24/1",
              "chromaticities (type chromaticities)", "name (type string): \"rgba\"",
              "easel/version (type string)"})
            EXPECT_NE(header.find(attr), std::string::npos) << attr << " in\n" << header;
        EXPECT_EQ(header.find("capDate"), std::string::npos) << "a capture date by default";
    }
    // --capture-date adds one.
    ASSERT_EQ(run(base + " --capture-date --output " + dir() + "/dated.exr" + kSmall), 0) << err();
    auto dated = OIIO::ImageInput::open(dir() + "/dated.exr");
    ASSERT_TRUE(dated);
    EXPECT_FALSE(dated->spec().get_string_attribute("DateTime").empty());
    // A PNG: the sRGB chunk and the same text fields.
    ASSERT_EQ(run(base + " --output " + dir() + "/meta.png" + kSmall), 0) << err();
    const std::string png = slurp(dir() + "/meta.png");
    EXPECT_NE(png.find("sRGB"), std::string::npos);
    EXPECT_NE(png.find(std::string("tEXteasel/fingerprint\0", 22)), std::string::npos);
    EXPECT_NE(png.find(std::string("tEXteasel/version\0", 18) + version), std::string::npos);
}

TEST(CliDelivery, TheBeautyOverABackgroundWithItsAlphaIsThePng) {
    ASSERT_EQ(run("render --aov all --output " + dir() + "/beauty.exr" + kSmall), 0) << err();
    ASSERT_EQ(run("render --output " + dir() + "/beauty.png" + kSmall), 0) << err();
    const auto parts = readParts(dir() + "/beauty.exr");
    ASSERT_FALSE(parts.empty());
    const Part& b = parts[0];
    const Image png = readImage(dir() + "/beauty.png");
    ASSERT_EQ(png.width, b.width);
    ASSERT_EQ(png.height, b.height);
    ASSERT_EQ(png.channels, 4);
    const float bg[3] = {0.2f, 0.45f, 0.7f};
    const size_t C = b.channels.size();
    double worst = 0.0;
    for (size_t i = 0; i < static_cast<size_t>(b.width) * b.height; ++i) {
        const float a = b.pixels[i * C + 3], ap = png.pixels[i * 4 + 3];
        for (int c = 0; c < 3; ++c) {
            // The EXR is scene-linear (the default): encoded for display, then over the background.
            const float exr = srgbEncode(b.pixels[i * C + static_cast<size_t>(c)]) * a + bg[c] * (1.0f - a);
            const float ref = png.pixels[i * 4 + static_cast<size_t>(c)] * ap + bg[c] * (1.0f - ap);
            worst = std::max(worst, static_cast<double>(std::abs(exr - ref)));
        }
    }
    EXPECT_LE(worst, 1.0 / 255.0);
}

TEST(CliDelivery, ColourTransformsAreOpenColorIOs) {
    // The built-in config: the EXR beauty is scene-linear by default and display-referred on request.
    ASSERT_EQ(run("render --output " + dir() + "/lin.exr" + kSmall), 0) << err();
    ASSERT_EQ(run("render --colorspace srgb --output " + dir() + "/disp.exr" + kSmall), 0) << err();
    const Image lin = readImage(dir() + "/lin.exr"), disp = readImage(dir() + "/disp.exr");
    ASSERT_EQ(lin.pixels.size(), disp.pixels.size());
    // Against OpenColorIO's own processor for the sRGB curve (IEC 61966-2-1), on every 97th pixel.
    OCIO::ConfigRcPtr raw = OCIO::Config::CreateRaw()->createEditableCopy();
    auto eotf = OCIO::ExponentWithLinearTransform::Create();
    const double gamma[4] = {2.4, 2.4, 2.4, 1.0}, offset[4] = {0.055, 0.055, 0.055, 0.0};
    eotf->setGamma(gamma);
    eotf->setOffset(offset);
    auto cpu = raw->getProcessor(eotf)->getDefaultCPUProcessor();
    size_t checked = 0;
    for (size_t i = 0; i < lin.pixels.size() / 4; i += 97) {
        float rgb[3] = {disp.pixels[i * 4], disp.pixels[i * 4 + 1], disp.pixels[i * 4 + 2]};
        cpu->applyRGB(rgb);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(lin.pixels[i * 4 + static_cast<size_t>(c)], rgb[c], 2e-3f) << i;
        EXPECT_EQ(lin.pixels[i * 4 + 3], disp.pixels[i * 4 + 3]); // alpha untouched
        ++checked;
    }
    EXPECT_GT(checked, 100u);

    // A config of one's own (--ocio): the texture_paint role is what Easel renders; a gamma 2.2 display.
    const std::string cfg = dir() + "/config.ocio";
    std::ofstream(cfg) << R"(ocio_profile_version: 2
roles:
  default: srgb_texture
  scene_linear: linear
  texture_paint: srgb_texture
  reference: linear
  data: raw
file_rules:
  - !<Rule> {name: Default, colorspace: default}
displays:
  Monitor:
    - !<View> {name: Gamma, colorspace: gamma22}
colorspaces:
  - !<ColorSpace>
    name: linear
    isdata: false
  - !<ColorSpace>
    name: srgb_texture
    isdata: false
    to_scene_reference: !<ExponentWithLinearTransform> {gamma: 2.4, offset: 0.055}
  - !<ColorSpace>
    name: gamma22
    isdata: false
    from_scene_reference: !<ExponentTransform> {value: 2.2, direction: inverse}
  - !<ColorSpace>
    name: raw
    isdata: true
)";
    ASSERT_EQ(run("render --ocio " + cfg + " --colorspace GAMMA22 --output " + dir() + "/g22.exr" + kSmall),
              0)
        << err();
    ASSERT_EQ(
        run("render --ocio " + cfg + " --colorspace srgb_texture --output " + dir() + "/tex.exr" + kSmall), 0)
        << err();
    const Image g22 = readImage(dir() + "/g22.exr"), tex = readImage(dir() + "/tex.exr");
    auto config = OCIO::Config::CreateFromFile(cfg.c_str());
    auto own = config->getProcessor("srgb_texture", "gamma22")->getDefaultCPUProcessor();
    for (size_t i = 0; i < tex.pixels.size() / 4; i += 101) {
        float rgb[3] = {tex.pixels[i * 4], tex.pixels[i * 4 + 1], tex.pixels[i * 4 + 2]};
        own->applyRGB(rgb);
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(g22.pixels[i * 4 + static_cast<size_t>(c)], rgb[c], 2e-3f) << i;
    }
    // The same config through $OCIO; a PNG goes through its default display and view.
    const std::string envCmd = "OCIO=" + cfg + " " + std::string(EASEL_BINARY_DIR) +
                               "/app/easel render --output " + dir() + "/env.png" + kSmall + " 2> " + dir() +
                               "/env.err";
    ASSERT_EQ(shellStatus(std::system(envCmd.c_str())), 0) << slurp(dir() + "/env.err");
    const Image env = readImage(dir() + "/env.png");
    ASSERT_EQ(env.pixels.size(), g22.pixels.size());
    for (size_t i = 0; i < env.pixels.size() / 4; i += 101)
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(env.pixels[i * 4 + static_cast<size_t>(c)],
                        std::clamp(g22.pixels[i * 4 + static_cast<size_t>(c)], 0.0f, 1.0f),
                        1.0f / 255.0f + 2e-3f)
                << i;
    // A colour space the config lacks: one line naming the config and listing its spaces.
    EXPECT_TRUE(failedWithOneLine(
        run("render --ocio " + cfg + " --colorspace ACEScg --output " + dir() + "/x.exr" + kSmall, "bad"),
        dir() + "/bad.err", {"--colorspace: OCIO config ", "no colour space or role 'ACEScg'", "gamma22"}));
    EXPECT_TRUE(failedWithOneLine(
        run("render --ocio " + dir() + "/none.ocio --output " + dir() + "/x.exr" + kSmall, "bad"),
        dir() + "/bad.err", {"none.ocio: no OCIO config file here"}));
}

TEST(CliDelivery, CamerasClipsTheDefaultRangeAndInfo) {
    const std::string& scene = shotScene();
    ASSERT_FALSE(scene.empty());
    ASSERT_EQ(run("info " + scene, "info"), 0) << err("info");
    const auto info = nlohmann::json::parse(slurp(dir() + "/info.out"));
    ASSERT_EQ(info["animations"].size(), 2u);
    EXPECT_EQ(info["animations"][0]["name"], "Wave");
    EXPECT_EQ(info["animations"][0]["frames"], nlohmann::json({0, 24}));
    EXPECT_EQ(info["animations"][0]["channels"][0]["node"], "Elbow");
    EXPECT_EQ(info["animations"][0]["channels"][0]["path"], "rotation");
    EXPECT_EQ(info["animations"][1]["name"], "Jump");
    EXPECT_EQ(info["animations"][1]["frames"], nlohmann::json({0, 12}));
    EXPECT_EQ(info["animations"][1]["channels"].size(), 2u);
    ASSERT_EQ(info["skins"].size(), 1u);
    EXPECT_EQ(info["skins"][0]["joints"], 2);
    ASSERT_EQ(info["morphTargets"].size(), 1u);
    EXPECT_EQ(info["morphTargets"][0]["targets"], 1);
    ASSERT_EQ(info["cameraList"].size(), 2u);
    EXPECT_EQ(info["cameraList"][1]["name"], "Side");
    EXPECT_EQ(info["cameraList"][1]["nodes"][0], "SideCam");
    EXPECT_EQ(info["timeline"]["setByFile"], false);
    EXPECT_EQ(info["timeline"]["renderRange"], nlohmann::json({0, 24})); // the first clip's
    EXPECT_EQ(info["timeline"]["renderClip"], "Wave");
    ASSERT_EQ(run("info " + scene + " --animation jump", "info2"), 0) << err("info2");
    EXPECT_EQ(nlohmann::json::parse(slurp(dir() + "/info2.out"))["timeline"]["renderRange"],
              nlohmann::json({0, 12}));

    // Without --frames a pattern renders the playing clip's range: Jump is frames 0-12.
    ASSERT_EQ(run("render " + scene + " --animation 1 --output " + dir() +
                  "/jump.####.png --size 48x27 --progress none"),
              0)
        << err();
    for (int f = 0; f <= 12; ++f) {
        char name[32];
        std::snprintf(name, sizeof name, "/jump.%04d.png", f);
        EXPECT_TRUE(fs::exists(dir() + name)) << name;
    }
    EXPECT_FALSE(fs::exists(dir() + "/jump.0013.png"));

    // Cameras by name (any case) or index.
    auto still = [&](const std::string& opts, const std::string& name) {
        EXPECT_EQ(run("render " + scene + " --frames 6 " + opts + " --output " + dir() + "/" + name + ".png" +
                      kSmall),
                  0)
            << err();
        return readImage(dir() + "/" + name + ".png").pixels;
    };
    const auto front = still("--camera Front", "front"), side = still("--camera side", "side"),
               one = still("--camera 1", "one"), none = still("", "default");
    EXPECT_NE(front, side);
    EXPECT_EQ(side, one);
    EXPECT_EQ(front, none); // the first camera by node order
    // Clips: Wave bends the arm, Jump lifts the box; all plays both.
    const auto wave = still("--animation Wave", "wave"), jump = still("--animation JUMP", "jump"),
               all = still("--animation all", "all");
    EXPECT_NE(wave, jump);
    EXPECT_NE(all, wave);
    EXPECT_NE(all, jump);
    EXPECT_EQ(wave, none); // the first clip by default
    EXPECT_TRUE(failedWithOneLine(
        run("render " + scene + " --camera Top --output " + dir() + "/x.png" + kSmall, "bad"),
        dir() + "/bad.err", {"--camera: no camera 'Top'", "0 'Front' on node 'FrontCam'", "1 'Side'"}));
    EXPECT_TRUE(failedWithOneLine(
        run("render " + scene + " --animation Run --output " + dir() + "/x.png" + kSmall, "bad"),
        dir() + "/bad.err", {"--animation: no clip 'Run'", "0 'Wave'", "1 'Jump'", "all"}));
}

TEST(CliDelivery, ResumeKeepsOnlyFramesOfTheSameRender) {
    const std::string& scene = shotScene();
    ASSERT_FALSE(scene.empty());
    const std::string pat = dir() + "/res.####.png", opts = " --frames 1-3 --size 48x27 --progress json";
    auto events = [&](const std::string& tag) {
        std::map<int, std::string> e;
        std::istringstream lines(slurp(dir() + "/" + tag + ".out"));
        for (std::string line; std::getline(lines, line);) {
            auto j = nlohmann::json::parse(line);
            if (j.contains("frame")) e[j["frame"].get<int>()] = j["event"].get<std::string>();
        }
        return e;
    };
    using E = std::map<int, std::string>;
    ASSERT_EQ(run("render " + scene + opts + " --output " + pat, "r1"), 0) << err("r1");
    ASSERT_EQ(run("render " + scene + opts + " --resume --output " + pat, "r2"), 0) << err("r2");
    EXPECT_EQ(events("r2"), (E{{1, "skipped"}, {2, "skipped"}, {3, "skipped"}}));
    // Another style: every frame again.
    ASSERT_EQ(run("render " + scene + opts + " --style oil --resume --output " + pat, "r3"), 0) << err("r3");
    EXPECT_EQ(events("r3"), (E{{1, "frame"}, {2, "frame"}, {3, "frame"}}));
    // A frame of another shot (the demo, same style and size) copied in: rendered again; the others kept.
    ASSERT_EQ(
        run("render --style oil --frames 2 --size 48x27 --progress none --output " + dir() + "/other.png",
            "r4"),
        0)
        << err("r4");
    fs::copy_file(dir() + "/other.png", dir() + "/res.0002.png", fs::copy_options::overwrite_existing);
    ASSERT_EQ(run("render " + scene + opts + " --style oil --resume --output " + pat, "r5"), 0) << err("r5");
    EXPECT_EQ(events("r5"), (E{{1, "skipped"}, {2, "frame"}, {3, "skipped"}}));
}

TEST(CliDelivery, VersionHelpNamesAndExitCodes) {
    ASSERT_EQ(run("--version", "v"), 0);
    EXPECT_EQ(slurp(dir() + "/v.out").rfind("easel 0.", 0), 0u) << slurp(dir() + "/v.out");
    ASSERT_EQ(run("render --help", "h"), 0);
    const std::string render = slurp(dir() + "/h.out");
    EXPECT_NE(render.find("easel render [SCENE] --output PATH"), std::string::npos);
    EXPECT_EQ(render.find("easel bench"), std::string::npos) << "render --help shows only render";
    EXPECT_NE(render.find("exit codes: 0 done; 1 failed"), std::string::npos);
    ASSERT_EQ(run("farm --help", "h"), 0);
    EXPECT_NE(slurp(dir() + "/h.out").find("easel farm status"), std::string::npos);
    ASSERT_EQ(run("help info", "h"), 0);
    EXPECT_NE(slurp(dir() + "/h.out").find("easel info SCENE"), std::string::npos);
    EXPECT_EQ(run("help nosuch", "h"), 2);
    // Names in any case.
    EXPECT_EQ(run("render --quality draft --style WaterColor --output " + dir() + "/q.png" + kSmall), 0)
        << err();
    EXPECT_EQ(run("render --progress NONE --output " + dir() + "/q.png --size 32x18"), 0) << err();
    // 2: the command line is wrong; 1: the work failed.
    EXPECT_EQ(run("render --output " + dir() + "/q.png --bogus", "e"), 2);
    EXPECT_EQ(run("render --quality superb --output " + dir() + "/q.png", "e"), 2);
    EXPECT_NE(err("e").find("--quality: expected draft, preview, final or none, got 'superb'"),
              std::string::npos);
    EXPECT_EQ(run("render " + dir() + "/missing.gltf --output " + dir() + "/q.png", "e"), 1);
}
