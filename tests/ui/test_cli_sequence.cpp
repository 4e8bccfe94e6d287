// `easel render` of sequences: keys and glTF animations per frame, determinism (a frame alone, in a
// sequence, after a skip), --resume, SIGINT, progress, AOVs in multi-part EXR. Runs the easel executable.
#include "editor_script.h"
#include "io/image.h"
#include "io/scene_io.h"
#include "scene/animation.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace fs = std::filesystem;
using namespace easel;

namespace {

std::string easelExe() {
    return std::string(EASEL_BINARY_DIR) + "/app/easel";
}

std::string dir() {
    static const std::string d = [] {
        auto p = fs::temp_directory_path() / ("easel_cli_seq_" + std::to_string(::getpid()));
        fs::create_directories(p);
        return p.string();
    }();
    return d;
}

// Runs easel with `args`; stdout to OUT, stderr to ERR (in the test folder). Returns the exit status (a
// crash: 128 + the signal).
int run(const std::string& args, const std::string& tag = "run") {
    std::string cmd =
        easelExe() + " " + args + " > " + dir() + "/" + tag + ".out 2> " + dir() + "/" + tag + ".err";
    return easel::testing::shellStatus(std::system(cmd.c_str()));
}

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

bool samePixels(const std::string& a, const std::string& b) {
    Image ia = readImage(a), ib = readImage(b);
    return ia.width == ib.width && ia.height == ib.height && ia.channels == ib.channels &&
           ia.pixels == ib.pixels;
}

double meanDifference(const std::string& a, const std::string& b) {
    Image ia = readImage(a), ib = readImage(b);
    double d = 0.0;
    for (size_t i = 0; i < ia.pixels.size(); ++i) d += std::abs(ia.pixels[i] - ib.pixels[i]);
    return d / static_cast<double>(ia.pixels.size());
}

AnimationSampler linear(std::vector<float> in, std::vector<float> out) {
    AnimationSampler s;
    s.input = std::move(in);
    s.output = std::move(out);
    s.interpolation = AnimationInterpolation::Linear;
    return s;
}

// The demo scene with painted keys and a parameter key (made through the editor's own script commands),
// then a glTF animation on the torus and an animated camera added through the model, saved as a .glb.
// Frames at 24 fps: time = frame / 24.
const std::string& animatedScene() {
    static const std::string path = [] {
        const std::string keyed = dir() + "/keyed.gltf", script = dir() + "/keys.jsonl";
        std::ofstream(script) << R"({"op":"select","name":"Sphere"}
{"op":"frame","frame":1}
{"op":"flood","channel":"pigment.density","value":-1.0}
{"op":"key","what":"paint","map":"pigment"}
{"op":"param","name":"saturation","value":1.0}
{"op":"key","what":"param","name":"saturation"}
{"op":"frame","frame":6}
{"op":"reset","channel":"pigment.density"}
{"op":"flood","channel":"pigment.density","value":2.0}
{"op":"key","what":"paint","map":"pigment"}
{"op":"param","name":"saturation","value":0.2}
{"op":"key","what":"param","name":"saturation"}
{"op":"save","path":")" + keyed + R"("}
{"op":"quit"}
)";
        if (run("--hidden --script " + script, "script") != 0) return std::string();
        Scene s = loadScene(keyed);
        int torus = -1;
        for (size_t i = 0; i < s.nodes.size(); ++i)
            if (s.nodes[i].name == "Torus") torus = static_cast<int>(i);
        if (torus < 0) return std::string();
        Animation a;
        a.name = "shot";
        // The torus rises 1.5 units from frame 0 to frame 12 (0.5 s); the camera trucks right.
        a.samplers.push_back(linear({0.0f, 0.5f}, {1.5f, 0.35f, 0.9f, 1.5f, 1.85f, 0.9f}));
        a.samplers.push_back(linear({0.0f, 0.5f}, {-1.0f, 1.8f, 9.0f, 1.0f, 1.8f, 9.0f}));
        a.channels.push_back({0, torus, AnimationPath::Translation});
        Camera cam;
        cam.name = "ShotCam";
        cam.yfov = 0.6f;
        s.cameras.push_back(cam);
        Node cn;
        cn.name = "ShotCam";
        cn.camera = static_cast<int>(s.cameras.size() - 1);
        cn.transform.translation = {-1.0f, 1.8f, 9.0f};
        s.nodes.push_back(cn);
        s.roots.push_back(static_cast<int>(s.nodes.size() - 1));
        a.channels.push_back({1, static_cast<int>(s.nodes.size() - 1), AnimationPath::Translation});
        s.animations.push_back(a);
        s.timeline.firstFrame = 3;
        s.timeline.lastFrame = 5;
        const std::string out = dir() + "/animated.glb";
        saveScene(s, out);
        return out;
    }();
    return path;
}

const std::string kSize = " --size 64x36 --progress lines";

} // namespace

TEST(CliSequence, FramesAreDeterministicAloneInSequenceAndAfterSkips) {
    const std::string& scene = animatedScene();
    ASSERT_FALSE(scene.empty()) << slurp(dir() + "/script.err");
    const std::string seq = dir() + "/seq.####.png";
    ASSERT_EQ(run("render " + scene + " --frames 1-8 --output " + seq + kSize), 0)
        << slurp(dir() + "/run.err");
    for (int f = 1; f <= 8; ++f) ASSERT_TRUE(fs::exists(dir() + "/seq.000" + std::to_string(f) + ".png"));
    // Keys and animations act: the first and last frames differ clearly, and so do neighbours.
    EXPECT_GT(meanDifference(dir() + "/seq.0001.png", dir() + "/seq.0008.png"), 0.01);
    EXPECT_GT(meanDifference(dir() + "/seq.0003.png", dir() + "/seq.0004.png"), 1e-4);
    // Frame 5 alone, frame 2 alone (in that order), and every other frame from a stepped range.
    ASSERT_EQ(run("render " + scene + " --frames 5 --output " + dir() + "/alone5.png" + kSize), 0)
        << slurp(dir() + "/run.err");
    ASSERT_EQ(run("render " + scene + " --frames 2 --output " + dir() + "/alone2.png" + kSize), 0);
    ASSERT_EQ(run("render " + scene + " --frames 1-7:3 --output " + dir() + "/step.##.png" + kSize), 0);
    EXPECT_TRUE(samePixels(dir() + "/alone5.png", dir() + "/seq.0005.png"));
    EXPECT_TRUE(samePixels(dir() + "/alone2.png", dir() + "/seq.0002.png"));
    EXPECT_TRUE(samePixels(dir() + "/step.04.png", dir() + "/seq.0004.png"));
    EXPECT_TRUE(samePixels(dir() + "/step.07.png", dir() + "/seq.0007.png"));
    EXPECT_FALSE(fs::exists(dir() + "/step.02.png"));
    // Plain progress lines when stderr is not a terminal.
    EXPECT_NE(slurp(dir() + "/run.err").find("frame 4 (2 of 3)"), std::string::npos)
        << slurp(dir() + "/run.err");
}

TEST(CliSequence, WithoutFramesAPatternRendersTheScenesRange) {
    const std::string& scene = animatedScene();
    ASSERT_FALSE(scene.empty());
    ASSERT_EQ(run("render " + scene + " --output " + dir() + "/range.####.png" + kSize), 0)
        << slurp(dir() + "/run.err");
    EXPECT_FALSE(fs::exists(dir() + "/range.0002.png"));
    for (int f = 3; f <= 5; ++f)
        EXPECT_TRUE(fs::exists(dir() + "/range.000" + std::to_string(f) + ".png")) << f;
    EXPECT_FALSE(fs::exists(dir() + "/range.0006.png"));
    // --fps changes the time of a frame: frame 4 at 48 fps is frame 2 at 24 fps.
    ASSERT_EQ(run("render " + scene + " --frames 4 --fps 48 --output " + dir() + "/fps48.png" + kSize), 0);
    ASSERT_EQ(run("render " + scene + " --frames 2 --output " + dir() + "/fps24.png" + kSize), 0);
    // Their warm-up frames differ (3 at 48 fps, 1 at 24 fps), but the output target does not depend on the
    // renderer's history (only the velocity and linearDepth targets do).
    EXPECT_TRUE(samePixels(dir() + "/fps48.png", dir() + "/fps24.png"));
}

TEST(CliSequence, ResumeSkipsValidFramesAndRedoesMissingOrBrokenOnes) {
    const std::string& scene = animatedScene();
    ASSERT_FALSE(scene.empty());
    const std::string pat = dir() + "/res.####.png";
    ASSERT_EQ(run("render " + scene + " --frames 1-4 --output " + pat + kSize), 0);
    ASSERT_EQ(run("render " + scene + " --frames 1-4 --output " + dir() + "/ref.####.png" + kSize), 0);
    fs::remove(dir() + "/res.0002.png");
    std::ofstream(dir() + "/res.0003.png") << "not a png";
    ASSERT_EQ(run("render " + scene + " --frames 1-4 --resume --progress json --size 64x36 --output " + pat,
                  "resume"),
              0);
    std::istringstream lines(slurp(dir() + "/resume.out"));
    std::map<int, std::string> events;
    for (std::string line; std::getline(lines, line);) {
        auto j = nlohmann::json::parse(line);
        if (j.contains("frame")) events[j["frame"].get<int>()] = j["event"].get<std::string>();
        if (j["event"] == "done") {
            EXPECT_EQ(j["rendered"], 2);
            EXPECT_EQ(j["skipped"], 2);
        }
    }
    EXPECT_EQ(events[1], "skipped");
    EXPECT_EQ(events[2], "frame");
    EXPECT_EQ(events[3], "frame");
    EXPECT_EQ(events[4], "skipped");
    for (int f = 1; f <= 4; ++f)
        EXPECT_TRUE(samePixels(dir() + "/res.000" + std::to_string(f) + ".png",
                               dir() + "/ref.000" + std::to_string(f) + ".png"))
            << f;
}

TEST(CliSequence, SigintStopsAfterACompleteFrame) {
    const std::string& scene = animatedScene();
    ASSERT_FALSE(scene.empty());
    const std::string out = dir() + "/int.out", pat = dir() + "/int.####.png";
    std::string exe = easelExe();
    std::vector<std::string> args = {exe, "render", scene,   "--frames",   "1-200", "--output",
                                     pat, "--size", "64x36", "--progress", "json"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&fa);
    // Wait for two written frames, then interrupt.
    for (int i = 0; i < 1200; ++i) {
        std::string text = slurp(out);
        size_t n = 0;
        for (size_t p = text.find("\"event\":\"frame\""); p != std::string::npos;
             p = text.find("\"event\":\"frame\"", p + 1))
            ++n;
        if (n >= 2) break;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    ASSERT_EQ(kill(pid, SIGINT), 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 130);
    EXPECT_NE(slurp(out).find("\"event\":\"interrupted\""), std::string::npos) << slurp(out);
    int written = 0;
    for (int f = 1; f <= 200; ++f) {
        char name[64];
        std::snprintf(name, sizeof name, "/int.%04d.png", f);
        if (!fs::exists(dir() + name)) continue;
        ++written;
        Image img = readImage(dir() + name); // complete: it reads
        EXPECT_EQ(img.width, 64);
    }
    EXPECT_GE(written, 2);
    EXPECT_LT(written, 200);
    // No temporary files are left behind.
    for (const auto& e : fs::directory_iterator(dir()))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(CliSequence, AovsAreLayersOfOneMultiPartExr) {
    const std::string& scene = animatedScene();
    ASSERT_FALSE(scene.empty());
    const std::string pat = dir() + "/aov.####.exr";
    ASSERT_EQ(run("render " + scene + " --frames 1-2 --aov pigmentCtrl,velocity --output " + pat + kSize), 0)
        << slurp(dir() + "/run.err");
    auto in = OIIO::ImageInput::open(dir() + "/aov.0001.exr");
    ASSERT_TRUE(in);
    std::vector<std::string> parts;
    bool negativeDensity = false;
    for (int s = 0; in->seek_subimage(s, 0); ++s) {
        const OIIO::ImageSpec& spec = in->spec();
        const std::string name = spec.get_string_attribute("oiio:subimagename");
        parts.push_back(name);
        ASSERT_GE(spec.nchannels, 1);
        // The first part is the beauty in compositing convention (R, G, B, A and Z); the others are named.
        EXPECT_EQ(spec.channelnames[0], s == 0 ? std::string("R") : name + ".R");
        if (name == "pigmentCtrl") {
            ASSERT_EQ(spec.nchannels, 4);
            EXPECT_EQ(spec.channelnames[2], "pigmentCtrl.B");
            EXPECT_EQ(spec.format, OIIO::TypeDesc::HALF); // a 16-bit target: half suffices
            std::vector<float> px(static_cast<size_t>(spec.width) * spec.height * 4);
            ASSERT_TRUE(in->read_image(s, 0, 0, 4, OIIO::TypeDesc::FLOAT, px.data()));
            // The sphere's density was flooded with -1 (x 0.5) at frame 1: the signed value survives. The
            // demo's default look adds pigment-density turbulence of intensity 0.25 on top.
            float lo = 0.0f;
            for (size_t i = 2; i < px.size(); i += 4) lo = std::min(lo, px[i]);
            EXPECT_LE(lo, -0.5f + 0.02f);
            EXPECT_GE(lo, -0.5f - 0.25f - 0.02f);
            negativeDensity = lo < -0.4f;
        }
    }
    EXPECT_EQ(parts, (std::vector<std::string>{"rgba", "pigmentCtrl", "velocity"}));
    EXPECT_TRUE(negativeDensity);
    // --aov all: one part per render target.
    ASSERT_EQ(run("render " + scene + " --frames 2 --aov all --output " + dir() + "/all.exr" + kSize), 0);
    auto all = OIIO::ImageInput::open(dir() + "/all.exr");
    ASSERT_TRUE(all);
    int count = 0;
    while (all->seek_subimage(count, 0)) ++count;
    EXPECT_GE(count, 12);
    // oiiotool (a compositing tool's reader) sees the layers.
    std::string cmd = "oiiotool --info -v -a " + dir() + "/aov.0002.exr > " + dir() + "/oiiotool.txt 2>&1";
    if (std::system("command -v oiiotool > /dev/null") == 0) {
        ASSERT_EQ(std::system(cmd.c_str()), 0);
        EXPECT_NE(slurp(dir() + "/oiiotool.txt").find("pigmentCtrl.R"), std::string::npos);
    }
}

// Each bad sequence option: status 1 (not a crash) and one line on stderr naming the option and the problem.
TEST(CliSequence, BadSequenceOptionsFailWithAReason) {
    using easel::testing::failedWithOneLine;
    const std::string& scene = animatedScene();
    ASSERT_FALSE(scene.empty());
    const std::string err = dir() + "/bad.err";
    EXPECT_TRUE(failedWithOneLine(
        run("render " + scene + " --frames 5-1 --output " + dir() + "/x.####.png" + kSize, "bad"), err,
        {"--frames: the last frame comes before the first in '5-1'"}));
    EXPECT_TRUE(failedWithOneLine(
        run("render " + scene + " --frames a-b --output " + dir() + "/x.####.png" + kSize, "bad"), err,
        {"--frames: expected A-B[:STEP] or N", "got 'a-b'"}));
    EXPECT_TRUE(failedWithOneLine(
        run("render " + scene + " --frames 1-3:0 --output " + dir() + "/x.####.png" + kSize, "bad"), err,
        {"--frames: STEP must be at least 1, got '1-3:0'"}));
    EXPECT_TRUE(failedWithOneLine(
        run("render " + scene + " --frames 1-3 --output " + dir() + "/x.png" + kSize, "bad"), err,
        {"--output: 3 frames need a frame-number pattern"}));
    EXPECT_TRUE(failedWithOneLine(
        run("render " + scene + " --frames 1 --aov nosuch --output " + dir() + "/x.exr" + kSize, "bad"), err,
        {"--aov: no target 'nosuch' (available: ", "pigmentCtrl"}));
    EXPECT_TRUE(failedWithOneLine(
        run("render " + scene + " --frames 1 --aov pigmentCtrl --output " + dir() + "/x.png" + kSize, "bad"),
        err, {"--aov: the output must be an .exr file"}));
    EXPECT_TRUE(failedWithOneLine(
        run("render " + scene + " --frames 1 --progress loud --output " + dir() + "/x.png" + kSize, "bad"),
        err, {"--progress: expected bar, lines, json or none, got 'loud'"}));
}

// The bundled demo opens with the shipped default look (issue 11): the same picture as the demo with the
// cold-press default preset applied, and not the bare style defaults (which carry no pigment turbulence).
TEST(CliSequence, TheDemoOpensWithTheShippedDefaultPreset) {
    const std::string plain = dir() + "/demo_plain.png", preset = dir() + "/demo_preset.png",
                      bare = dir() + "/demo_bare.png";
    const std::string presetFile = std::string(EASEL_SOURCE_DIR) + "/presets/styles/watercolor-default.json";
    ASSERT_EQ(run("render --size 96x54 --output " + plain, "demo_plain"), 0)
        << slurp(dir() + "/demo_plain.err");
    ASSERT_EQ(run("render --size 96x54 --preset " + presetFile + " --output " + preset, "demo_preset"), 0);
    EXPECT_TRUE(samePixels(plain, preset));
    // The bare defaults: the same preset minus its controls section renders differently.
    nlohmann::json j = nlohmann::json::parse(slurp(presetFile));
    ASSERT_TRUE(j.contains("controls"));
    j.erase("controls");
    const std::string bareFile = dir() + "/bare.json";
    std::ofstream(bareFile) << j.dump(2);
    ASSERT_EQ(run("render --size 96x54 --preset " + bareFile + " --output " + bare, "demo_bare"), 0)
        << slurp(dir() + "/demo_bare.err");
    EXPECT_GT(meanDifference(plain, bare), 1e-3);
}
