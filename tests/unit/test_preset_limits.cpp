// Hostile preset files: every file the preset code reads (style, material, quality) is read in time linear
// in its size under preset_limits.h, with bounded one-line messages; and every file a preset names is
// confined to the preset's folder (io/files.h confinePath).
#include "io/image.h"
#include "io/preset/preset_file.h"
#include "io/preset/quality_file.h"
#include "scene/control.h"
#include "scene/message.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <unistd.h>

using namespace easel;
namespace fs = std::filesystem;

namespace {

void writeFile(const fs::path& p, const std::string& text) {
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
}

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += x.substr(0, 300) + "\n";
    return s;
}

// Seconds `f` takes.
double seconds(const std::function<void()>& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Four base-36 digits: 1,679,616 distinct keys of 9 bytes each ("abcd":0,).
std::string key4(size_t i) {
    const char* digits = "0123456789abcdefghijklmnopqrstuvwxyz";
    std::string k(4, '0');
    for (int d = 3; d >= 0; --d, i /= 36) k[static_cast<size_t>(d)] = digits[i % 36];
    return k;
}

// `n` unknown keys "0000": 0, "0001": 0, ... as the body of an object.
std::string unknownKeys(size_t n) {
    std::string s;
    s.reserve(n * 9);
    for (size_t i = 0; i < n; ++i) s += (i ? ",\"" : "\"") + key4(i) + "\":0";
    return s;
}

// An array of `n` zeros.
std::string zeros(size_t n) {
    std::string s = "[0";
    s.reserve(2 * n + 1);
    for (size_t i = 1; i < n; ++i) s += ",0";
    return s + "]";
}

// `text` padded with spaces before its closing brace to exactly `bytes` bytes.
std::string padded(std::string text, size_t bytes) {
    text.insert(text.size() - 1, std::string(bytes - text.size(), ' '));
    return text;
}

void writeTestPng(const fs::path& p) {
    Image img;
    img.width = img.height = 2;
    img.channels = 3;
    img.pixels.assign(2 * 2 * 3, 0.5f);
    fs::create_directories(p.parent_path());
    writeImage(p.string(), img);
}

// Every message: one line of bounded length, naming the file, no library prefix, no "fractional".
void expectPlain(const std::string& m, const std::string& file) {
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_LE(m.size(), kMaxMessageChars) << m;
    EXPECT_EQ(m.rfind(file, 0), 0u) << m;
    EXPECT_EQ(m.find("json.exception"), std::string::npos) << m;
    EXPECT_EQ(m.find("fractional"), std::string::npos) << m;
}

template <class T> void expectPlain(const PresetLoad<T>& r, const std::string& file) {
    if (!r.ok()) expectPlain(r.error, file);
    EXPECT_LE(r.warnings.size(), kMaxPresetWarnings + 1) << joined(r.warnings);
    for (const auto& w : r.warnings) expectPlain(w, file);
}

class PresetLimits : public ::testing::Test {
  protected:
    void SetUp() override {
        // Short: the confinement messages quote paths under it.
        static int n = 0;
        dir = fs::temp_directory_path() /
              ("easel-pl-" + std::to_string(::getpid()) + "-" + std::to_string(++n));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;

    std::string write(const std::string& name, const std::string& text) {
        writeFile(dir / name, text);
        return (dir / name).string();
    }
};

const std::string kStyleHead = "{\"style\":\"watercolor\",";
const std::string kMaterialHead = "{\"kind\":\"painterly\",";

} // namespace

// ---- size and time ------------------------------------------------------------------------------------

TEST_F(PresetLimits, HundredThousandUnknownKeysLoadInUnderASecondWithOneWarning) {
    const std::string style = write("keys.json", kStyleHead + unknownKeys(100'000) + "}");
    const std::string material = write("mkeys.json", kMaterialHead + unknownKeys(100'000) + "}");
    const std::string params = write("pkeys.json", kStyleHead + "\"params\":{" + unknownKeys(100'000) + "}}");
    ASSERT_LT(fs::file_size(style), kMaxPresetFileBytes);
    ASSERT_LT(fs::file_size(params), kMaxPresetFileBytes);

    PresetLoad<StylePreset> s, p;
    PresetLoad<MaterialPreset> m;
    EXPECT_LT(seconds([&] { s = loadStylePreset(style); }), 1.0);
    EXPECT_LT(seconds([&] { m = loadMaterialPreset(material); }), 1.0);
    EXPECT_LT(seconds([&] { p = loadStylePreset(params); }), 1.0);
    ASSERT_TRUE(s.ok()) << s.error;
    ASSERT_TRUE(m.ok()) << m.error;
    ASSERT_TRUE(p.ok()) << p.error;
    ASSERT_EQ(s.warnings.size(), 1u) << joined(s.warnings);
    EXPECT_EQ(s.warnings[0], style + ": unknown keys ignored: 0000, 0001, 0002, 0003, 0004 and 99,995 more");
    ASSERT_EQ(m.warnings.size(), 1u) << joined(m.warnings);
    EXPECT_EQ(m.warnings[0],
              material + ": unknown keys ignored: 0000, 0001, 0002, 0003, 0004 and 99,995 more");
    ASSERT_EQ(p.warnings.size(), 1u) << joined(p.warnings);
    EXPECT_EQ(p.warnings[0], params + ": unknown keys ignored: params.0000, params.0001, params.0002, "
                                      "params.0003, params.0004 and 99,995 more");

    // The browser scans such a folder at once.
    PresetLibrary lib(dir.string(), PresetType::Style);
    EXPECT_LT(seconds([&] { lib.refresh(); }), 3.0);
    ASSERT_NE(lib.find("keys"), nullptr);
    EXPECT_EQ(lib.find("keys")->warnings, 1u);
    // Renaming keeps every key, in order (the rename rescans the folder: three such files).
    PresetResult rn;
    EXPECT_LT(seconds([&] { rn = lib.rename("keys", "Renamed"); }), 3.0);
    ASSERT_TRUE(rn.ok()) << rn.message;
    const std::string renamed = readFile(lib.pathFor("renamed"));
    EXPECT_EQ(nlohmann::json::parse(renamed).size(), 100'002u); // style, name and the keys
    EXPECT_EQ(renamed.rfind("{\n  \"style\": \"watercolor\",\n  \"0000\": 0,", 0), 0u)
        << renamed.substr(0, 80);
}

TEST_F(PresetLimits, AFileOverTheLimitIsRefusedAtOnce) {
    // 4 MB with 100,000 keys (40 bytes each).
    std::string keys;
    for (size_t i = 0; i < 100'000; ++i) keys += (i ? ",\"" : "\"") + key4(i) + std::string(30, 'x') + "\":0";
    const std::string styleText = padded(kStyleHead + keys + "}", 4'000'000);
    const std::string materialText = padded(kMaterialHead + keys + "}", 4'000'000);
    const std::string style = write("big.json", styleText), material = write("mbig.json", materialText);

    PresetLoad<StylePreset> s, st;
    PresetLoad<MaterialPreset> m, mt;
    EXPECT_LT(seconds([&] { s = loadStylePreset(style); }), 1.0);
    EXPECT_LT(seconds([&] { m = loadMaterialPreset(material); }), 1.0);
    EXPECT_LT(seconds([&] { st = parseStylePreset(styleText, "p.json", dir.string()); }), 1.0);
    EXPECT_LT(seconds([&] { mt = parseMaterialPreset(materialText, "m.json", dir.string()); }), 1.0);
    EXPECT_FALSE(s.ok());
    EXPECT_EQ(s.error, style + ": the file is 4 MB; a preset is at most 1 MB");
    EXPECT_FALSE(m.ok());
    EXPECT_EQ(m.error, material + ": the file is 4 MB; a preset is at most 1 MB");
    EXPECT_EQ(st.error, "p.json: the file is 4 MB; a preset is at most 1 MB");
    EXPECT_EQ(mt.error, "m.json: the file is 4 MB; a preset is at most 1 MB");
    EXPECT_TRUE(s.warnings.empty());

    // Just over the limit: the bytes, not "1 MB; ... at most 1 MB".
    const std::string edge = write("edge.json", padded(kStyleHead + "\"x\":0}", kMaxPresetFileBytes + 1));
    EXPECT_EQ(loadStylePreset(edge).error,
              edge + ": the file is 1,000,001 bytes; a preset is at most 1,000,000 bytes");
    EXPECT_TRUE(loadStylePreset(write("at.json", padded(kStyleHead + "\"x\":0}", kMaxPresetFileBytes))).ok());

    // Applying a refused file changes nothing; the library lists it with its error.
    Stylization before;
    before.style = "framework";
    Stylization stylization = before;
    auto a = applyStylePresetFile(style, stylization);
    EXPECT_FALSE(a.ok);
    EXPECT_EQ(stylization.style, "framework");
    PresetLibrary lib(dir.string(), PresetType::Style);
    ASSERT_NE(lib.find("big"), nullptr);
    EXPECT_EQ(lib.find("big")->error, s.error);
}

TEST_F(PresetLimits, HugeArraysAreRefusedOrIgnoredInUnderASecond) {
    const std::string arr = zeros(450'000); // 900 KB
    struct Case {
        std::string name, text, error; // error "" = loads
        bool material;
    };
    const std::vector<Case> cases = {
        {"colour.json", kStyleHead + "\"substrate\":{\"substrateColor\":" + arr + "}}",
         "substrate.substrateColor: expected a colour [r, g, b], found an array", false},
        {"number.json", kStyleHead + "\"params\":{\"bleedingRadius\":" + arr + "}}",
         "params.bleedingRadius: expected a number, found an array", false},
        {"offset.json", kStyleHead + "\"controls\":{\"offsets\":{\"pigment.density\":" + arr + "}}}",
         "controls.offsets.pigment.density: expected a number, found an array", false},
        {"junk.json", kStyleHead + "\"junk\":" + arr + "}", "", false},
        {"root.json", arr, "expected a JSON object at the top level, found an array", false},
        {"mcolour.json", kMaterialHead + "\"params\":{\"shadeColor\":" + arr + "}}",
         "params.shadeColor: expected a colour [r, g, b], found an array", true},
        {"mnoise.json", kMaterialHead + "\"noise\":{\"pigment.density\":" + arr + "}}",
         "noise.pigment.density: expected an object {enabled, space, scale, intensity, shift}, found an "
         "array",
         true},
        {"mtexture.json", kMaterialHead + "\"textures\":{\"albedo\":" + arr + "}}",
         "textures.albedo: expected a file path (string), found an array", true},
        {"mroot.json", arr, "expected a JSON object at the top level, found an array", true},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        const std::string path = write(c.name, c.text);
        std::string error;
        std::vector<std::string> warnings;
        const double t = seconds([&] {
            if (c.material) {
                auto r = loadMaterialPreset(path);
                expectPlain(r, path);
                error = r.error, warnings = r.warnings;
            } else {
                auto r = loadStylePreset(path);
                expectPlain(r, path);
                error = r.error, warnings = r.warnings;
            }
        });
        EXPECT_LT(t, 1.0);
        if (c.error.empty()) {
            EXPECT_TRUE(error.empty()) << error;
            ASSERT_EQ(warnings.size(), 1u) << joined(warnings);
            EXPECT_EQ(warnings[0], path + ": unknown key ignored: junk");
        } else {
            EXPECT_EQ(error, path + ": " + c.error);
        }
    }
}

TEST_F(PresetLimits, WarningsAreBounded) {
    // 12 channels x 3 fields out of range: 36 clamp warnings, plus 2 unknown keys in one warning.
    std::string noise;
    for (int i = 0; i < kControlChannelCount; ++i)
        noise += std::string(i ? "," : "") + "\"" +
                 std::string(controlChannelName(ControlChannel::fromIndex(i))) +
                 "\":{\"scale\":1e9,\"intensity\":1e9,\"shift\":-1e9}";
    const std::string path = write("many.json", kMaterialHead + "\"a\":1,\"noise\":{" + noise + "},\"b\":2}");
    auto r = loadMaterialPreset(path);
    ASSERT_TRUE(r.ok()) << r.error;
    expectPlain(r, path);
    ASSERT_EQ(r.warnings.size(), kMaxPresetWarnings + 1) << joined(r.warnings);
    EXPECT_EQ(r.warnings.front(), path + ": unknown keys ignored: a, b");
    EXPECT_EQ(r.warnings[1],
              path + ": noise.pigment.variation.scale: 1e+09 is outside 0..1000; clamped to 1000");
    // 1 + 36 warnings, 20 kept: 17 more.
    EXPECT_EQ(r.warnings.back(), path + ": ... and 17 more warnings");
    // The same for a style's controls.
    const std::string style = write("smany.json", kStyleHead + "\"controls\":{\"noise\":{" + noise + "}}}");
    auto s = loadStylePreset(style);
    ASSERT_TRUE(s.ok()) << s.error;
    ASSERT_EQ(s.warnings.size(), kMaxPresetWarnings + 1) << joined(s.warnings);
    EXPECT_EQ(s.warnings.back(), style + ": ... and 16 more warnings");
}

// ---- messages -----------------------------------------------------------------------------------------

TEST_F(PresetLimits, LongStringsAreCutAndMessagesStayOnOneLine) {
    const std::string longText(100'000, 'x');
    const std::string cut = std::string(kMaxQuoteChars - 3, 'x') + "...";
    {
        const std::string p = write("key.json", kStyleHead + "\"" + longText + "\":1,\"a\\nb\":2}");
        auto r = loadStylePreset(p);
        ASSERT_TRUE(r.ok()) << r.error;
        expectPlain(r, p);
        ASSERT_EQ(r.warnings.size(), 1u);
        EXPECT_EQ(r.warnings[0], p + ": unknown keys ignored: " + cut + ", a b");
    }
    {
        const std::string p =
            write("enum.json", kMaterialHead + "\"params\":{\"specularModel\":\"" + longText + "\"}}");
        auto r = loadMaterialPreset(p);
        ASSERT_TRUE(r.ok()) << r.error;
        expectPlain(r, p);
        ASSERT_EQ(r.warnings.size(), 1u);
        EXPECT_EQ(r.warnings[0].rfind(p + ": params.specularModel: '" + cut + "' is not an option (", 0), 0u)
            << r.warnings[0];
    }
    {
        const std::string p = write("style.json", "{\"style\":\"" + longText + "\"}");
        auto r = loadStylePreset(p);
        expectPlain(r, p);
        EXPECT_EQ(r.error.rfind(p + ": style: unknown style '" + cut + "'; expected one of ", 0), 0u)
            << r.error;
    }
    {
        const std::string p = write("kind.json", "{\"kind\":\"" + longText + "\"}");
        auto r = loadMaterialPreset(p);
        expectPlain(r, p);
        EXPECT_EQ(r.error, p + ": kind: unknown kind '" + cut + "'; expected \"painterly\" or \"proxy\"");
    }
    {
        // A string of 100,000 letters ended by a tab: the token is quoted cut, the position is given.
        const std::string p = write("literal.json", "{\n  \"style\": \"" + longText + "\t\"}");
        auto r = loadStylePreset(p);
        expectPlain(r, p);
        EXPECT_EQ(r.error.rfind(p + ": not valid JSON at line 2, column 100013: ", 0), 0u) << r.error;
        EXPECT_NE(r.error.find("last read: '\"" + std::string(kMaxQuoteChars - 4, 'x') + "...'"),
                  std::string::npos)
            << r.error;
    }
    {
        const std::string p = write("truncated.json", "{\"style\": \"watercolor\", ");
        auto r = loadStylePreset(p);
        expectPlain(r, p);
        EXPECT_EQ(r.error.rfind(p + ": not valid JSON at line 1, column ", 0), 0u) << r.error;
    }
    {
        const std::string p =
            write("deep.json", kStyleHead + "\"x\":" + std::string(100, '[') + std::string(100, ']') + "}");
        auto r = loadStylePreset(p);
        EXPECT_EQ(r.error, p + ": values nested deeper than 64 levels");
    }
}

TEST_F(PresetLimits, LargeNumbersAreOutOfRangeNotFractional) {
    // 2^64 and 1e308 where an integer is expected: clamped, "outside"; 1e999 does not fit a double.
    const std::string p =
        write("numbers.json", kStyleHead + "\"version\":18446744073709551616,"
                                           "\"params\":{\"bleedingRadius\":18446744073709551616,"
                                           "\"pigmentDensity\":1e308},"
                                           "\"substrate\":{\"substrateColor\":[1e300,0.5,-1e300]}}");
    auto r = loadStylePreset(p);
    ASSERT_TRUE(r.ok()) << r.error;
    expectPlain(r, p);
    ASSERT_EQ(r.warnings.size(), 4u) << joined(r.warnings);
    EXPECT_EQ(r.warnings[0],
              p + ": version: written by a newer Easel (version 1.84467e+19); unknown fields are ignored");
    EXPECT_EQ(r.warnings[1], p + ": params.bleedingRadius: 1.84467e+19 is outside 1..40; clamped to 40");
    EXPECT_EQ(r.warnings[2].rfind(p + ": params.pigmentDensity: 1e+308 is outside ", 0), 0u) << r.warnings[2];
    EXPECT_EQ(r.warnings[3],
              p + ": substrate.substrateColor: [1e+300, 0.5, -1e+300] is outside 0..1; clamped to "
                  "[1, 0.5, 0]");
    EXPECT_EQ(std::get<double>(r.preset->params.at("bleedingRadius")), 40.0);

    const std::string big = write("huge.json", kStyleHead + "\"params\":{\"bleedingRadius\":1e999}}");
    auto h = loadStylePreset(big);
    expectPlain(h, big);
    EXPECT_EQ(h.error, big + ": not valid JSON at line 1, column 50: the number '1e999' is too large");
    const std::string digits =
        write("digits.json", kMaterialHead + "\"version\":1" + std::string(5000, '0') + "}");
    auto d = loadMaterialPreset(digits);
    expectPlain(d, digits);
    EXPECT_NE(d.error.find("is too large"), std::string::npos) << d.error;
}

// ---- quality files --------------------------------------------------------------------------------------

TEST_F(PresetLimits, QualityFilesHaveTheSameLimits) {
    const std::string good = readFile(qualityPresetDir() + "/framework.json");
    ASSERT_FALSE(good.empty());
    // 100,000 extra keys: read in under a second.
    writeFile(dir / "framework.json", good.substr(0, good.rfind('}')) + "," + unknownKeys(100'000) + "}");
    std::optional<QualityLevels> levels;
    EXPECT_LT(seconds([&] { levels = loadQualityLevels(dir.string(), "framework"); }), 1.0);
    ASSERT_TRUE(levels);
    EXPECT_EQ(levels->levels.size(), 3u);
    // Over the limit, or nested too deep: refused with one line naming the file.
    const std::string path = (dir / "framework.json").string();
    writeFile(dir / "framework.json", padded(good, 2'000'000));
    try {
        loadQualityLevels(dir.string(), "framework");
        ADD_FAILURE() << "not refused";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), path + ": the file is 2 MB; a quality file is at most 1 MB");
    }
    writeFile(dir / "framework.json", "{\"levels\":" + std::string(1000, '[') + "}");
    try {
        loadQualityLevels(dir.string(), "framework");
        ADD_FAILURE() << "not refused";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), path + ": values nested deeper than 64 levels");
    }
}

// ---- confinement: files a preset names ------------------------------------------------------------------

TEST_F(PresetLimits, StylePaperIsConfinedToThePresetsFolder) {
    const fs::path styles = dir / "styles";
    writeTestPng(styles / "papers" / "cold.png");
    writeTestPng(dir / "outside" / "paper.png");
    fs::create_symlink(dir / "outside" / "paper.png", styles / "papers" / "link.png");
    fs::create_directory_symlink(dir / "outside", styles / "linkdir");
    const std::string inside = fs::weakly_canonical(styles / "papers" / "cold.png").string();

    auto load = [&](const std::string& name, const std::string& texture) {
        nlohmann::json j = {{"style", "watercolor"}, {"substrate", {{"substrateTexture", texture}}}};
        writeFile(styles / name, j.dump());
        return loadStylePreset((styles / name).string());
    };
    // Inside: relative, relative with a ".." that stays inside, absolute inside.
    for (const std::string& t : {std::string("papers/cold.png"), std::string("papers/../papers/cold.png"),
                                 (styles / "papers" / "cold.png").string()}) {
        SCOPED_TRACE(t);
        auto r = load("in.json", t);
        ASSERT_TRUE(r.ok()) << r.error;
        EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);
        EXPECT_EQ(std::get<std::string>(r.preset->params.at("substrateTexture")), inside);
    }
    // Outside: "..", absolute, a symbolic link to a file outside, through a linked folder.
    for (const std::string& t :
         {std::string("../outside/paper.png"), std::string("../../../../../../etc/passwd"),
          std::string("/etc/passwd"), (dir / "outside" / "paper.png").string(),
          std::string("papers/link.png"), std::string("linkdir/paper.png")}) {
        SCOPED_TRACE(t);
        const std::string file = (styles / "out.json").string();
        auto r = load("out.json", t);
        ASSERT_TRUE(r.ok()) << r.error;
        expectPlain(r, file);
        ASSERT_EQ(r.warnings.size(), 1u) << joined(r.warnings);
        EXPECT_EQ(r.warnings[0].rfind(
                      file + ": substrate.substrateTexture: '" + quoteExcerpt(t) + "' resolves to ", 0),
                  0u)
            << r.warnings[0];
        EXPECT_NE(r.warnings[0].find("outside the preset's folder"), std::string::npos) << r.warnings[0];
        EXPECT_NE(r.warnings[0].find("the procedural paper is used"), std::string::npos) << r.warnings[0];
        EXPECT_EQ(std::get<std::string>(r.preset->params.at("substrateTexture")), ""); // the default
        // Applied: the procedural paper.
        Stylization st;
        auto a = applyStylePresetFile(file, st);
        ASSERT_TRUE(a.ok) << a.error;
        EXPECT_EQ(st.params.count("substrateTexture"), 0u);
    }
}

TEST_F(PresetLimits, MaterialTexturesAreConfinedToThePresetsFolder) {
    const fs::path mats = dir / "materials";
    writeTestPng(mats / "textures" / "canvas.png");
    writeTestPng(dir / "outside" / "secret.png");
    fs::create_symlink(dir / "outside" / "secret.png", mats / "textures" / "link.png");
    auto load = [&](const std::string& texture) {
        nlohmann::json j = {{"kind", "painterly"}, {"textures", {{"albedo", texture}}}};
        writeFile(mats / "m.json", j.dump());
        return loadMaterialPreset((mats / "m.json").string());
    };
    auto in = load("textures/canvas.png");
    ASSERT_TRUE(in.ok()) << in.error;
    EXPECT_TRUE(in.warnings.empty()) << joined(in.warnings);
    EXPECT_EQ(in.preset->textures.at("albedo").path,
              fs::weakly_canonical(mats / "textures" / "canvas.png").string());

    const std::string file = (mats / "m.json").string();
    for (const std::string& t :
         {std::string("../outside/secret.png"), std::string("../../../../../../../etc/passwd"),
          std::string("/etc/passwd"), (dir / "outside" / "secret.png").string(),
          std::string("textures/link.png")}) {
        SCOPED_TRACE(t);
        auto r = load(t);
        ASSERT_TRUE(r.ok()) << r.error;
        expectPlain(r, file);
        ASSERT_EQ(r.warnings.size(), 1u) << joined(r.warnings);
        EXPECT_EQ(r.warnings[0].rfind(file + ": textures.albedo: '" + quoteExcerpt(t) + "' resolves to ", 0),
                  0u)
            << r.warnings[0];
        EXPECT_NE(r.warnings[0].find("outside the preset's folder"), std::string::npos) << r.warnings[0];
        EXPECT_NE(r.warnings[0].find("the slot is left unchanged"), std::string::npos) << r.warnings[0];
        EXPECT_TRUE(r.preset->textures.empty());
        // Applied: the material keeps its own texture, nothing is read.
        Material m;
        m.baseColorTexture.texture = 0;
        std::vector<Texture> textures(1);
        auto a = applyMaterialPresetFile(file, m, textures);
        ASSERT_TRUE(a.ok) << a.error;
        EXPECT_EQ(m.baseColorTexture.texture, 0);
        EXPECT_EQ(textures.size(), 1u);
    }
}

TEST_F(PresetLimits, SavingCopiesFilesFromOutsideBesideThePreset) {
    writeTestPng(dir / "elsewhere" / "paper.png");
    writeTestPng(dir / "elsewhere" / "albedo.png");
    PresetLibrary styles((dir / "styles").string(), PresetType::Style);
    StylePreset look = stylePresetFromStylization(Stylization{}, "Look");
    look.params["substrateTexture"] = (dir / "elsewhere" / "paper.png").string();
    ASSERT_TRUE(styles.save(look).ok());
    EXPECT_EQ(nlohmann::json::parse(readFile(dir / "styles" / "look.json"))["substrate"]["substrateTexture"],
              "look-substrate.png");
    auto r = styles.loadStyle("look");
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_TRUE(r.warnings.empty()) << joined(r.warnings);
    EXPECT_EQ(readFile(dir / "styles" / "look-substrate.png"), readFile(dir / "elsewhere" / "paper.png"));
    ASSERT_TRUE(styles.remove("look").ok());
    EXPECT_FALSE(fs::exists(dir / "styles" / "look-substrate.png"));

    PresetLibrary mats((dir / "materials").string(), PresetType::Material);
    Material clay;
    clay.baseColorTexture.texture = 0;
    std::vector<Texture> textures(1);
    textures[0].uri = "elsewhere/albedo.png";
    ASSERT_TRUE(mats.save(materialPresetFromMaterial(clay, textures, "Clay", dir.string())).ok());
    EXPECT_EQ(nlohmann::json::parse(readFile(dir / "materials" / "clay.json"))["textures"]["albedo"],
              "clay-albedo.png");
    auto m = mats.loadMaterial("clay");
    ASSERT_TRUE(m.ok()) << m.error;
    EXPECT_TRUE(m.warnings.empty()) << joined(m.warnings);
    ASSERT_TRUE(mats.remove("clay").ok());
    EXPECT_FALSE(fs::exists(dir / "materials" / "clay-albedo.png"));
}

TEST(PresetLimitsShipped, EveryShippedPresetLoadsWithoutWarnings) {
    for (PresetType type : {PresetType::Style, PresetType::Material}) {
        PresetLibrary lib(shippedPresetFolder(type), type);
        ASSERT_GE(lib.entries().size(), 5u);
        for (const auto& e : lib.entries()) {
            EXPECT_TRUE(e.error.empty()) << e.path << ": " << e.error;
            EXPECT_EQ(e.warnings, 0u) << e.path;
            EXPECT_LT(fs::file_size(e.path), kMaxPresetFileBytes / 100) << e.path;
        }
    }
    for (const char* style : {"framework", "watercolor", "oil", "charcoal"})
        EXPECT_TRUE(loadQualityLevels(qualityPresetDir(), style)) << style;
}
