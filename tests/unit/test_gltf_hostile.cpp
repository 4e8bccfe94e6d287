// Hostile glTF/GLB files (issue 10): every file is built here from a small valid scene, then broken in
// one way; each must be refused with the element's JSON pointer and the problem (or load with a named
// warning), never crash, hang, read outside the scene's folder or show raw library text. A valid file
// still loads bit-identically.
#include "gltf_test_support.h"
#include "io/gltf/gltf_import.h"
#include "io/gltf/gltf_schema.h"
#include "io/image.h"
#include "io/scene_io.h"

#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>

using namespace easel;
using namespace easel::test;
namespace fs = std::filesystem;

namespace {

// The refusal names the file first, is one line, and shows no raw library text.
void expectReadable(const std::string& path, const std::string& err) {
    EXPECT_EQ(err.rfind(path + ": ", 0), 0u) << err;
    EXPECT_EQ(err.find('\n'), std::string::npos) << err;
    EXPECT_EQ(err.find("json.exception"), std::string::npos) << err;
    EXPECT_EQ(err.find("max_size"), std::string::npos) << err;
}

struct Case {
    std::string name, expected; // `expected`: the exact text after "<path>: " (a prefix of the rest)
    std::function<void(GltfBuilder&)> edit;
};

const std::vector<glm::vec3> kQuad = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};

// A valid triangle: accessor 0 = POSITION (buffer view 0), accessor 1 = indices (buffer view 1).
void triangle(GltfBuilder& b) {
    b.single({{"attributes", {{"POSITION", b.positions(kQuad)}}}, {"indices", b.indices16({0, 1, 2})}});
}

class GltfHostile : public ::testing::Test {
  protected:
    std::string dir = tempDir("hostile");
    void TearDown() override { fs::remove_all(dir); }

    // Each case: built, written, refused with "<path>: <expected>...".
    void expectRefusals(const std::vector<Case>& cases) {
        for (const auto& c : cases) {
            SCOPED_TRACE(c.name);
            GltfBuilder b;
            c.edit(b);
            const std::string path = b.write(dir + "/" + c.name + ".gltf");
            const std::string err = loadError(path);
            ASSERT_FALSE(err.empty()) << c.name << " loaded";
            EXPECT_EQ(err.rfind(path + ": " + c.expected, 0), 0u) << c.name << ":\n  " << err;
            expectReadable(path, err);
        }
    }

    std::string writeText(const std::string& name, const std::string& text) {
        const std::string path = dir + "/" + name;
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
};

// A GLB container: JSON chunk (padded with spaces) and an optional BIN chunk.
std::vector<unsigned char> glb(const std::string& jsonText, const std::vector<unsigned char>& bin,
                               int64_t binLengthOverride = -1) {
    std::string j = jsonText;
    while (j.size() % 4) j += ' ';
    std::vector<unsigned char> binPadded = bin;
    while (binPadded.size() % 4) binPadded.push_back(0);
    auto u32 = [](std::vector<unsigned char>& out, uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
    };
    std::vector<unsigned char> out = {'g', 'l', 'T', 'F'};
    u32(out, 2);
    const size_t total = 12 + 8 + j.size() + (bin.empty() ? 0 : 8 + binPadded.size());
    u32(out, static_cast<uint32_t>(total));
    u32(out, static_cast<uint32_t>(j.size()));
    u32(out, 0x4E4F534Au);
    out.insert(out.end(), j.begin(), j.end());
    if (!bin.empty()) {
        u32(out, binLengthOverride >= 0 ? static_cast<uint32_t>(binLengthOverride)
                                        : static_cast<uint32_t>(binPadded.size()));
        u32(out, 0x004E4942u);
        out.insert(out.end(), binPadded.begin(), binPadded.end());
    }
    return out;
}

void writeBytes(const std::string& path, const std::vector<unsigned char>& bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::string nested(size_t depth) {
    return std::string(depth, '[') + std::string(depth, ']');
}

// A PNG with a header (IHDR) and an empty IDAT chunk, no pixels: enough for a decoder to read the size.
std::vector<unsigned char> pngHeader(uint32_t width, uint32_t height) {
    auto be32 = [](std::vector<unsigned char>& out, uint32_t v) {
        for (int i = 3; i >= 0; --i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
    };
    std::vector<unsigned char> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    auto chunk = [&](const char* type, const std::vector<unsigned char>& data) {
        std::vector<unsigned char> c(type, type + 4);
        c.insert(c.end(), data.begin(), data.end());
        uint32_t crc = 0xFFFFFFFFu;
        for (unsigned char x : c) {
            crc ^= x;
            for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
        }
        be32(out, static_cast<uint32_t>(data.size()));
        out.insert(out.end(), c.begin(), c.end());
        be32(out, crc ^ 0xFFFFFFFFu);
    };
    std::vector<unsigned char> ihdr;
    be32(ihdr, width);
    be32(ihdr, height);
    for (unsigned char c : {8, 2, 0, 0, 0}) ihdr.push_back(c); // 8-bit RGB
    chunk("IHDR", ihdr);
    chunk("IDAT", {});
    chunk("IEND", {});
    return out;
}

// A texture whose image is the given encoded bytes (a data URI), on a material of the triangle.
void texturedTriangle(GltfBuilder& b, const std::vector<unsigned char>& png) {
    triangle(b);
    b.doc["images"] = json::array({{{"uri", "data:image/png;base64," + base64(png)}}});
    b.doc["textures"] = json::array({{{"source", 0}}});
    b.doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
}

bool anyWarning(const Scene& s, const std::string& a, const std::string& b = "") {
    for (const auto& w : s.warnings)
        if (w.find(a) != std::string::npos && w.find(b) != std::string::npos) return true;
    return false;
}

std::string joined(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += "\n  " + x;
    return s;
}

const std::string kExt = "/extensions/EASEL_stylization";

} // namespace

// ---- 1. accessor and buffer view bounds ----

TEST_F(GltfHostile, AccessorAndBufferViewBoundsAreCheckedIn64Bits) {
    const uint64_t huge = std::numeric_limits<uint64_t>::max() - 7;
    std::vector<Case> cases = {
        {"view-past-buffer",
         "/meshes/0/primitives/0/attributes/POSITION: accessor 0 reads past the end of buffer 0: buffer view "
         "0 "
         "covers bytes 0 + 148, the buffer has 54 (missing or truncated buffer?)",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["bufferViews"][0]["byteLength"] = 148;
         }},
        {"view-offset-wraps",
         "/meshes/0/primitives/0/attributes/POSITION: accessor 0 reads past the end of buffer 0: buffer view "
         "0 "
         "covers bytes 18446744073709551608 + 16",
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["bufferViews"][0]["byteOffset"] = huge;
             b.doc["bufferViews"][0]["byteLength"] = 16;
         }},
        {"accessor-past-view",
         "/meshes/0/primitives/0/attributes/POSITION: accessor 0 reads past the end of buffer view 0: 40 "
         "elements "
         "do not fit",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["accessors"][0]["count"] = 40;
         }},
        {"accessor-offset-wraps", "/meshes/0/primitives/0/attributes/POSITION: accessor 0 reads past the end",
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["accessors"][0]["byteOffset"] = huge;
         }},
        {"count-times-size-overflows",
         "/meshes/0/primitives/0/attributes/POSITION: accessor 0: 4611686018427387904 elements are too many",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["accessors"][0]["count"] = uint64_t(1) << 62;
         }},
        {"stride-times-count-overflows",
         "/meshes/0/primitives/0/attributes/POSITION: accessor 0 reads past the end of buffer view 0",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["bufferViews"][0]["byteStride"] = 252;
             b.doc["accessors"][0]["count"] = 1000000;
         }},
        {"stride-below-element",
         "/meshes/0/primitives/0/attributes/POSITION: accessor 0: byteStride 8 of buffer view 0 is smaller "
         "than "
         "an element (12 bytes)",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["bufferViews"][0]["byteStride"] = 8;
         }},
        {"stride-not-multiple-of-4", "/bufferViews/0/byteStride: 14 is not a multiple of 4",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["bufferViews"][0]["byteStride"] = 14;
         }},
        {"zero-accessor-huge",
         "/meshes/0/primitives/0/attributes/POSITION: accessor 0: 1000000000 elements of 12 bytes without a "
         "buffer view are more than the file's buffers hold",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["accessors"][0].erase("bufferView");
             b.doc["accessors"][0]["count"] = 1000000000;
         }},
        {"sparse-count-above-count",
         "/accessors/0/sparse/count: 5 substitutions, but the accessor has 4 elements",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["accessors"][0]["sparse"] = {{"count", 5},
                                                {"indices", {{"bufferView", 1}, {"componentType", 5123}}},
                                                {"values", {{"bufferView", 0}}}};
         }},
        {"sparse-offset-negative-as-int", "/accessors/0/sparse/indices/byteOffset: 4294967294 is too large",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["accessors"][0]["sparse"] = {
                 {"count", 1},
                 {"indices", {{"bufferView", 1}, {"componentType", 5123}, {"byteOffset", 4294967294u}}},
                 {"values", {{"bufferView", 0}}}};
         }},
        {"sparse-indices-past-view",
         "/meshes/0/primitives/0/attributes/POSITION: accessor 0 sparse indices read past the end of buffer "
         "view 1",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["accessors"][0]["sparse"] = {{"count", 2},
                                                {"indices", {{"bufferView", 1}, {"componentType", 5125}}},
                                                {"values", {{"bufferView", 0}}}};
         }},
        {"image-view-past-buffer",
         "/images/0/bufferView: buffer view 2 (bytes 40 + 100000) lies past the end of buffer 0 (54 bytes)",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 40}, {"byteLength", 100000}});
             b.doc["images"] = json::array({{{"bufferView", 2}, {"mimeType", "image/png"}}});
         }},
        {"missing-accessor", "/meshes/0/primitives/0/indices: accessor 9 does not exist (2 accessors)",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["meshes"][0]["primitives"][0]["indices"] = 9;
         }},
        {"indices-without-view",
         "/meshes/0/primitives/0/indices: accessor 1 has no buffer view (indices need one)",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["accessors"][1].erase("bufferView");
         }},
        {"missing-target-accessor", "/meshes/0/primitives/0/targets/0/POSITION: accessor 5 does not exist",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["meshes"][0]["primitives"][0]["targets"] = json::array({{{"POSITION", 5}}});
         }},
        {"view-of-missing-buffer", "/bufferViews/0/buffer: buffer 3 does not exist (1)",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["bufferViews"][0]["buffer"] = 3;
         }},
    };
    expectRefusals(cases);

    // GLB: the BIN chunk and buffer 0 checked against the file.
    GltfBuilder b;
    triangle(b);
    json d = b.doc;
    d["buffers"] = json::array({{{"byteLength", b.bin.size()}}});
    const std::string good = dir + "/good.glb", cut = dir + "/bin-past-end.glb",
                      big = dir + "/buffer-past-bin.glb";
    writeBytes(good, glb(d.dump(), b.bin));
    EXPECT_NO_THROW(loadScene(good));
    writeBytes(cut, glb(d.dump(), b.bin, 4096));
    EXPECT_EQ(loadError(cut), cut + ": truncated GLB: the BIN chunk (4096 bytes) runs past the end");
    d["buffers"][0]["byteLength"] = b.bin.size() + 64;
    writeBytes(big, glb(d.dump(), b.bin));
    EXPECT_EQ(loadError(big), big + ": /buffers/0/byteLength: 118 bytes, but the GLB's BIN chunk holds 56");
}

// ---- 2. deeply nested JSON ----

TEST_F(GltfHostile, DeepNestingIsRefusedBeforeAnyParser) {
    const std::string deep = nested(100000);
    // The nesting has to be in the text (nlohmann would refuse to build it): splice it in.
    for (const auto& [name, key] :
         std::vector<std::pair<std::string, std::string>>{{"node-extras", "\"extras\":{}"},
                                                          {"asset-extras", "\"extras\":{}"},
                                                          {"easel-value", "\"x\":{}"}}) {
        SCOPED_TRACE(name);
        GltfBuilder b;
        triangle(b);
        if (name == "node-extras") b.doc["nodes"][0]["extras"] = json::object();
        if (name == "asset-extras") b.doc["asset"]["extras"] = json::object();
        if (name == "easel-value") b.doc["extensions"]["EASEL_stylization"]["params"]["x"] = json::object();
        b.write(dir + "/tmp.gltf");
        std::string text;
        {
            std::ifstream in(dir + "/tmp.gltf");
            text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        }
        std::string compact = json::parse(text).dump();
        const size_t at = compact.find(key);
        ASSERT_NE(at, std::string::npos);
        compact.replace(at + key.size() - 2, 2, deep);
        const std::string path = writeText(name + ".gltf", compact);
        const std::string err = loadError(path);
        EXPECT_EQ(err.rfind(path + ": JSON nested deeper than 64 levels (at byte ", 0), 0u) << err;
        expectReadable(path, err);

        // The same in a GLB's JSON chunk.
        const std::string glbPath = dir + "/" + name + ".glb";
        json d = json::parse(text);
        d["buffers"] = json::array({{{"byteLength", b.bin.size()}}});
        std::string g = d.dump();
        const size_t gat = g.find(key);
        g.replace(gat + key.size() - 2, 2, deep);
        writeBytes(glbPath, glb(g, b.bin));
        const std::string gerr = loadError(glbPath);
        EXPECT_EQ(gerr.rfind(glbPath + ": JSON nested deeper than 64 levels", 0), 0u) << gerr;
    }

    // A node hierarchy is walked in linear time and limited in depth: a chain of 100,000 nodes is refused at
    // once (it used to take ~10^10 steps), a chain of 1,000 loads, a loop is still found.
    auto chain = [&](size_t n, bool loop) {
        GltfBuilder c;
        triangle(c);
        c.doc["nodes"] = json::array();
        for (size_t i = 0; i < n; ++i)
            c.doc["nodes"].push_back(i + 1 < n ? json{{"children", {i + 1}}} : json{{"mesh", 0}});
        if (loop) c.doc["nodes"][n - 1]["children"] = {0};
        return c.write(dir + "/chain" + std::to_string(n) + (loop ? "loop" : "") + ".gltf");
    };
    const std::string longChain = chain(100000, false);
    EXPECT_EQ(loadError(longChain),
              longChain + ": /nodes/1025: the node hierarchy is deeper than 1024 levels");
    Scene thousand = loadScene(chain(1000, false));
    EXPECT_EQ(thousand.nodes.size(), 1000u);
    const std::string looped = chain(500, true);
    EXPECT_EQ(loadError(looped),
              looped + ": /nodes/0: node loop (the node is its own ancestor; recursive nodes)");

    // Brackets inside strings do not count; nesting within the limit loads.
    GltfBuilder ok;
    triangle(ok);
    ok.doc["nodes"][0]["extras"] = {{"text", std::string(5000, '[')}, {"deep", json::parse(nested(50))}};
    EXPECT_NO_THROW(loadScene(ok.write(dir + "/fine.gltf")));
    EXPECT_FALSE(checkJsonDepth(R"({"a": "\"[[[[", "b": [1]})", 2).has_value());
    EXPECT_EQ(*checkJsonDepth("[[[]]]", 2),
              "JSON nested deeper than 2 levels (at byte 2); refused before parsing");
}

// ---- 3. indices of 2^32 and above ----

TEST_F(GltfHostile, IndicesThatWouldWrapAreRefused) {
    const uint64_t big = uint64_t(1) << 32;
    const std::string tooLarge = "4294967296 is too large (at most 2147483647)";
    std::vector<Case> cases = {
        {"node-mesh", "/nodes/0/mesh: " + tooLarge,
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["nodes"][0]["mesh"] = big;
         }},
        {"attribute", "/meshes/0/primitives/0/attributes/POSITION: " + tooLarge,
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = big;
         }},
        {"indices", "/meshes/0/primitives/0/indices: " + tooLarge,
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["meshes"][0]["primitives"][0]["indices"] = big;
         }},
        {"material", "/meshes/0/primitives/0/material: " + tooLarge,
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["materials"] = json::array({json::object()});
             b.doc["meshes"][0]["primitives"][0]["material"] = big;
         }},
        {"scene", "/scene: " + tooLarge,
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["scene"] = big;
         }},
        {"children", "/nodes/0/children/0: " + tooLarge,
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["nodes"][0]["children"] = {big};
         }},
        {"texture-source", "/textures/0/source: " + tooLarge,
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["textures"] = json::array({{{"source", big}}});
         }},
        {"texture-sampler", "/textures/0/sampler: " + tooLarge,
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["textures"] = json::array({{{"sampler", big}}});
         }},
        {"texture-info", "/materials/0/normalTexture/index: " + tooLarge,
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["materials"] = json::array({{{"normalTexture", {{"index", big}}}}});
         }},
        {"buffer-view", "/accessors/0/bufferView: " + tooLarge,
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["accessors"][0]["bufferView"] = big;
         }},
        {"light", "/nodes/0/extensions/KHR_lights_punctual/light: " + tooLarge,
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array({{{"type", "point"}}});
             b.doc["nodes"][0]["extensions"]["KHR_lights_punctual"]["light"] = big;
         }},
        {"easel-key-accessor",
         "/meshes/0/primitives/0/extensions/EASEL_stylization/keys/pigment/0/vertices: expected an accessor "
         "index, "
         "found 4294967296",
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["meshes"][0]["primitives"][0]["extensions"]["EASEL_stylization"]["keys"]["pigment"] =
                 json::array({{{"time", 0}, {"vertices", big}, {"values", 0}}});
         }},
        {"easel-texture",
         "/materials/0/extensions/EASEL_stylization/cookieTexture/index: texture 4294967296 does not "
         "exist (0 textures)",
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["materials"] = json::array(
                 {{{"extensions",
                    {{"EASEL_stylization", {{"kind", "proxy"}, {"cookieTexture", {{"index", big}}}}}}}}});
         }},
    };
    expectRefusals(cases);
}

// ---- 4. values the specification forbids ----

TEST_F(GltfHostile, ValuesTheSpecificationForbidsAreRefused) {
    std::vector<Case> cases = {
        {"component-type",
         "/accessors/0/componentType: 5124 is not allowed (5120, 5121, 5122, 5123, 5125 or 5126)",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["accessors"][0]["componentType"] = 5124;
         }},
        {"count-zero", "/accessors/0/count: 0 is out of range (at least 1)",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["accessors"][0]["count"] = 0;
         }},
        {"accessor-type", "/accessors/0/type: 'VEC5' is not allowed",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["accessors"][0]["type"] = "VEC5";
         }},
        {"min-length", "/accessors/0/min: 2 values, but a VEC3 accessor needs 3",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["accessors"][0]["min"] = {0, 0};
         }},
        {"normalized-float", "/accessors/0/normalized: a FLOAT accessor cannot be normalized",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["accessors"][0]["normalized"] = true;
         }},
        {"negative-offset",
         "/bufferViews/0/byteOffset: expected a non-negative integer, found a negative integer",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["bufferViews"][0]["byteOffset"] = -12;
         }},
        {"index-out-of-range",
         "/meshes/0/primitives/0/indices: index 9 at position 2 is out of range (4 vertices)",
         [](GltfBuilder& b) {
             b.single(
                 {{"attributes", {{"POSITION", b.positions(kQuad)}}}, {"indices", b.indices16({0, 1, 9})}});
         }},
        {"normal-type", "/meshes/0/primitives/0/attributes/NORMAL: accessor 2: wrong accessor type VEC2",
         [](GltfBuilder& b) {
             triangle(b);
             std::vector<glm::vec2> n(4, glm::vec2(0, 1));
             b.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] =
                 b.accessor(n.data(), 4, 5126, "VEC2", 8);
         }},
        {"attribute-count",
         "/meshes/0/primitives/0/attributes/NORMAL: accessor 2 has 3 elements, POSITION has 4",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] =
                 b.vec3s({{0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
         }},
        {"indices-stride",
         "/meshes/0/primitives/0/indices: accessor 1: buffer view 1 of primitive indices must not have a "
         "byteStride",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["bufferViews"][1]["byteStride"] = 4;
         }},
        {"sparse-not-increasing",
         "/meshes/0/primitives/0/attributes/POSITION: accessor 0 sparse indices are not strictly increasing",
         [](GltfBuilder& b) {
             triangle(b);
             std::vector<uint16_t> idx = {2, 1};
             int iv = b.view(idx.data(), 4);
             b.doc["accessors"][0]["sparse"] = {{"count", 2},
                                                {"indices", {{"bufferView", iv}, {"componentType", 5123}}},
                                                {"values", {{"bufferView", 0}}}};
         }},
        {"mode", "/meshes/0/primitives/0/mode: 9 is not allowed (0, 1, 2, 3, 4, 5 or 6)",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["meshes"][0]["primitives"][0]["mode"] = 9;
         }},
        {"no-primitives", "/meshes/0/primitives: expected at least 1 element(s), found 0",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["meshes"][0]["primitives"] = json::array();
         }},
        {"wrap", "/samplers/0/wrapS: 1 is not allowed (33071, 33648 or 10497)",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["samplers"] = json::array({{{"wrapS", 1}}});
         }},
        {"yfov", "/cameras/0/perspective/yfov: 0 is out of range (more than 0)",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["cameras"] =
                 json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0}, {"znear", 0.1}}}}});
         }},
        {"metallic", "/materials/0/pbrMetallicRoughness/metallicFactor: 2 is out of range (from 0 to 1)",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"metallicFactor", 2}}}}});
         }},
        {"float-range", "/nodes/0/translation/0: 1e+39 is out of range for a 32-bit float",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["nodes"][0]["translation"] = {1e39, 0, 0};
         }},
        {"image-uri-and-view", "/images/0: needs exactly one of 'uri' and 'bufferView'",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["images"] =
                 json::array({{{"bufferView", 0}, {"uri", "a.png"}, {"mimeType", "image/png"}}});
         }},
        {"light-type", "/extensions/KHR_lights_punctual/lights/0/type: 'laser' is not allowed",
         [](GltfBuilder& b) {
             triangle(b);
             b.doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array({{{"type", "laser"}}});
         }},
    };
    expectRefusals(cases);
}

// ---- 5. EASEL_stylization values through the declarations ----

TEST_F(GltfHostile, StylizationValuesGoThroughTheDeclarations) {
    auto root = [](GltfBuilder& b) -> json& { return b.doc["extensions"]["EASEL_stylization"]; };
    std::vector<Case> cases = {
        {"param-type",
         kExt + "/params/bleedingRadius: parameter 'bleedingRadius': expected a number, found a string",
         [&](GltfBuilder& b) {
             triangle(b);
             root(b) = {{"style", "watercolor"}, {"params", {{"bleedingRadius", "abc"}}}};
         }},
        {"track-target", kExt + "/paramTracks/0/target: material 99 does not exist (1 materials)",
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["materials"] = json::array({json::object()});
             root(b)["paramTracks"] = json::array(
                 {{{"target", "material:99"}, {"param", "diffuseFactor"}, {"keys", json::array()}}});
         }},
        {"track-target-name",
         kExt + "/paramTracks/0/target: unknown target 'camera' (style or material:<index>)",
         [&](GltfBuilder& b) {
             triangle(b);
             root(b)["paramTracks"] =
                 json::array({{{"target", "camera"}, {"param", "x"}, {"keys", json::array()}}});
         }},
        {"track-value-type",
         kExt + "/paramTracks/0/keys/0/value: parameter 'pigmentDensity': expected a number",
         [&](GltfBuilder& b) {
             triangle(b);
             root(b)["paramTracks"] =
                 json::array({{{"target", "style"},
                               {"param", "pigmentDensity"},
                               {"keys", json::array({{{"time", 0}, {"value", true}}})}}});
         }},
        {"first-frame",
         kExt + "/timeline/firstFrame: 1e+30 is not a frame number (a whole number from -10000000 to "
                "10000000)",
         [&](GltfBuilder& b) {
             triangle(b);
             root(b)["timeline"] = {{"firstFrame", 1e30}};
         }},
        {"fps", kExt + "/timeline/fps: must be positive and at most 1000",
         [&](GltfBuilder& b) {
             triangle(b);
             root(b)["timeline"] = {{"fps", 1e9}};
         }},
        {"material-param",
         "/materials/0/extensions/EASEL_stylization/params/diffuseFactor: parameter "
         "'diffuseFactor': expected a number, found a string",
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["materials"] =
                 json::array({{{"extensions",
                                {{"EASEL_stylization",
                                  {{"kind", "painterly"}, {"params", {{"diffuseFactor", "x"}}}}}}}}});
         }},
        {"noise-float",
         "/materials/0/extensions/EASEL_stylization/noise/pigment.density/scale: 1e+300 is out of range for "
         "a "
         "32-bit float",
         [&](GltfBuilder& b) {
             triangle(b);
             b.doc["materials"] = json::array(
                 {{{"extensions",
                    {{"EASEL_stylization", {{"noise", {{"pigment.density", {{"scale", 1e300}}}}}}}}}}});
         }},
    };
    expectRefusals(cases);

    // Out of range: clamped as --param and presets clamp, with a warning that names the value.
    GltfBuilder b;
    triangle(b);
    b.doc["materials"] = json::array(
        {{{"extensions",
           {{"EASEL_stylization", {{"kind", "painterly"}, {"params", {{"diffuseFactor", 7.5}}}}}}}}});
    root(b) = {{"style", "watercolor"},
               {"params", {{"pigmentDensity", 1e30}, {"bleedingRadius", 10.4}, {"futureKnob", 3}}},
               {"paramTracks", json::array({{{"target", "style"},
                                             {"param", "pigmentDensity"},
                                             {"keys", json::array({{{"time", 0}, {"value", -5}}})}}})}};
    Scene s = loadScene(b.write(dir + "/clamped.gltf"));
    EXPECT_EQ(std::get<double>(s.stylization.params.at("pigmentDensity")), 100.0);
    EXPECT_EQ(std::get<double>(s.stylization.params.at("bleedingRadius")), 10.0);
    EXPECT_EQ(std::get<double>(s.materials[0].painterly.at("diffuseFactor")), 1.0);
    EXPECT_EQ(std::get<double>(s.paramTracks[0].keys[0].value), 0.0);
    EXPECT_TRUE(
        anyWarning(s, kExt + "/params/pigmentDensity: parameter 'pigmentDensity': 1e+30 is outside 0..100; "
                             "clamped to 100"))
        << joined(s.warnings);
    EXPECT_TRUE(anyWarning(s, kExt + "/params/bleedingRadius", "rounded to 10")) << joined(s.warnings);
    EXPECT_TRUE(
        anyWarning(s, "/materials/0/extensions/EASEL_stylization/params/diffuseFactor", "clamped to 1"))
        << joined(s.warnings);
    EXPECT_TRUE(anyWarning(s, kExt + "/paramTracks/0/keys/0/value", "clamped to 0")) << joined(s.warnings);
    // An undeclared parameter (a newer Easel's) is kept, by name, so saving loses nothing.
    EXPECT_EQ(std::get<double>(s.stylization.params.at("futureKnob")), 3.0);
    EXPECT_TRUE(
        anyWarning(s, kExt + "/params/futureKnob: style 'watercolor' declares no parameter 'futureKnob'"))
        << joined(s.warnings);

    // A style this build lacks loads with a warning (the renderer and --param then refuse it by name).
    GltfBuilder u;
    triangle(u);
    root(u) = {{"style", "oil-on-velvet"}, {"params", {{"grain", 0.5}}}};
    Scene us = loadScene(u.write(dir + "/unknown-style.gltf"));
    EXPECT_EQ(us.stylization.style, "oil-on-velvet");
    EXPECT_TRUE(anyWarning(us, kExt + "/style: style 'oil-on-velvet' is not known to this build"))
        << joined(us.warnings);
}

// ---- 6. URIs stay inside the scene's folder ----

TEST_F(GltfHostile, UrisCannotLeaveTheScenesFolder) {
    const std::string scenes = dir + "/scenes";
    fs::create_directories(scenes + "/sub");
    GltfBuilder base;
    triangle(base);
    // The buffer as a file: outside the scene's folder (dir/outside.bin) and inside (scenes/sub/inside.bin).
    writeBytes(dir + "/outside.bin", base.bin);
    writeBytes(scenes + "/sub/inside.bin", base.bin);
    auto withBufferUri = [&](const std::string& name, const std::string& uri) {
        json d = base.doc;
        d["buffers"] = json::array({{{"byteLength", base.bin.size()}, {"uri", uri}}});
        const std::string path = scenes + "/" + name + ".gltf";
        std::ofstream(path) << d.dump();
        return path;
    };
    struct UriCase {
        std::string name, uri, expected;
    };
    const std::vector<UriCase> cases = {
        {"dotdot", "../outside.bin",
         "/buffers/0/uri: '../outside.bin' leaves the scene's folder (\"..\"); only files in the folder or "
         "below it "
         "are read"},
        {"inner-dotdot", "sub/../../outside.bin",
         "/buffers/0/uri: 'sub/../../outside.bin' leaves the scene's folder"},
        {"percent", "%2e%2e/outside.bin", "/buffers/0/uri: '%2e%2e/outside.bin' leaves the scene's folder"},
        {"percent-slash", "..%2Foutside.bin", "/buffers/0/uri: '..%2Foutside.bin' leaves the scene's folder"},
        {"absolute", dir + "/outside.bin", "/buffers/0/uri: '" + dir + "/outside.bin' is an absolute path"},
        {"dev", "/dev/zero", "/buffers/0/uri: '/dev/zero' is an absolute path"},
        {"proc", "%2Fproc/self/environ", "/buffers/0/uri: '%2Fproc/self/environ' is an absolute path"},
        {"scheme", "file:///etc/passwd", "/buffers/0/uri: 'file:///etc/passwd' names a scheme"},
        {"bad-escape", "a%zz.bin", "/buffers/0/uri: 'a%zz.bin' has a malformed percent escape"},
    };
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        const std::string path = withBufferUri(c.name, c.uri);
        const std::string err = loadError(path);
        EXPECT_EQ(err.rfind(path + ": " + c.expected, 0), 0u) << err;
        expectReadable(path, err);
    }
    // Inside the folder: loads, bit-identical to the embedded buffer.
    const Scene inside = loadScene(withBufferUri("inside", "sub/inside.bin"));
    const Scene embedded = loadScene(base.write(scenes + "/embedded.gltf"));
    expectSameScene(inside, embedded);

    // A symbolic link inside the folder that points outside it.
    fs::create_symlink(dir + "/outside.bin", scenes + "/link.bin");
    const std::string linked = withBufferUri("link", "link.bin");
    EXPECT_EQ(loadError(linked), linked + ": 'link.bin' resolves to " + dir + "/outside.bin" +
                                     ", outside the scene's folder; it is not read");
    // A FIFO is never opened (it would hang).
    ASSERT_EQ(::mkfifo((scenes + "/fifo.bin").c_str(), 0600), 0);
    const std::string fifo = withBufferUri("fifo", "fifo.bin");
    EXPECT_EQ(loadError(fifo),
              fifo + ": 'fifo.bin' is not a regular file (a device, FIFO or folder is never read)");
    // No fallback to the working directory: a file that exists only there is not found.
    const fs::path cwd = fs::current_path();
    fs::current_path(dir);
    const std::string fallback = withBufferUri("cwd", "outside.bin");
    const std::string ferr = loadError(fallback);
    fs::current_path(cwd);
    EXPECT_EQ(ferr.rfind(fallback + ": cannot read the glTF data: File not found : outside.bin", 0), 0u)
        << ferr;

    // Images: an image URI that leaves the folder is refused (so `easel convert` cannot embed /etc/passwd).
    GltfBuilder img;
    triangle(img);
    img.doc["images"] = json::array({{{"uri", "../../../../../../etc/passwd"}}});
    img.doc["textures"] = json::array({{{"source", 0}}});
    const std::string ip = img.write(scenes + "/image.gltf");
    EXPECT_EQ(loadError(ip).rfind(
                  ip + ": /images/0/uri: '../../../../../../etc/passwd' leaves the scene's folder", 0),
              0u)
        << loadError(ip);
}

// ---- 7. huge images ----

TEST_F(GltfHostile, HugeImagesAreRefusedFromTheirHeader) {
    ::unsetenv("EASEL_MAX_IMAGE_PIXELS");
    GltfBuilder b;
    texturedTriangle(b, pngHeader(16384, 16384));
    const std::string path = b.write(dir + "/huge.gltf");
    Scene s = loadScene(path); // the scene loads; the texture is not decoded
    ASSERT_EQ(s.textures.size(), 1u);
    EXPECT_TRUE(s.textures[0].pixels.empty());
    EXPECT_TRUE(
        anyWarning(s, "/images/0: image is too large (16384x16384, 3 channels; the limit is 67108864 pixels, "
                      "set EASEL_MAX_IMAGE_PIXELS to change it)"))
        << joined(s.warnings);

    // Files (a paper texture) the same way, before decoding.
    writeBytes(dir + "/huge.png", pngHeader(20000, 20000));
    try {
        readImage(dir + "/huge.png");
        ADD_FAILURE() << "a 400 Mpixel image was decoded";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("image is too large (20000x20000"), std::string::npos)
            << e.what();
    }

    // The limit is overridable: a real 8x8 image decodes, and is refused under a 16-pixel limit.
    Image small;
    small.width = small.height = 8;
    small.channels = 3;
    small.pixels.assign(8 * 8 * 3, 0.5f);
    writeImage(dir + "/small.png", small);
    GltfBuilder ok;
    texturedTriangle(ok, fileBytes(dir + "/small.png"));
    const std::string okPath = ok.write(dir + "/small.gltf");
    EXPECT_EQ(loadScene(okPath).textures[0].width, 8);
    ::setenv("EASEL_MAX_IMAGE_PIXELS", "16", 1);
    Scene limited = loadScene(okPath);
    ::unsetenv("EASEL_MAX_IMAGE_PIXELS");
    EXPECT_TRUE(limited.textures[0].pixels.empty());
    EXPECT_TRUE(anyWarning(limited, "image is too large (8x8", "the limit is 16 pixels"))
        << joined(limited.warnings);
}

// ---- 8. readable refusals, and a valid file unchanged ----

TEST_F(GltfHostile, RefusalsAreReadableAndValidFilesLoadBitIdentically) {
    // Library failures that used to reach the user as raw text.
    const std::vector<std::pair<std::string, std::string>> texts = {
        {"bad-json.gltf", "not a glTF file (invalid JSON: parse error at line 1, column 12"},
        {"bad-number.gltf", "not a glTF file (invalid JSON: number overflow parsing '1e99999')"},
        {"cut.glb", "truncated GLB"},
    };
    writeText("bad-json.gltf", R"({"asset": nope})");
    writeText("bad-number.gltf", R"({"asset": {"version": "2.0"}, "scene": 1e99999})");
    writeText("cut.glb", std::string("glTF\x02\0\0\0\xff\xff\0\0", 12) + std::string(12, '\0'));
    for (const auto& [name, expected] : texts) {
        const std::string path = dir + "/" + name;
        const std::string err = loadError(path);
        EXPECT_EQ(err.rfind(path + ": " + expected, 0), 0u) << err;
        expectReadable(path, err);
    }

    // A valid file: every vertex bit-identical to what was written, and the same scene after a GLB round
    // trip.
    GltfBuilder b;
    std::vector<glm::vec3> p = {{0.1f, 0.2f, 0.3f}, {1.0f / 3.0f, 0, 0}, {1, 1e-30f, 0}, {0, 1, -7.25f}};
    b.single({{"attributes", {{"POSITION", b.positions(p)}}}, {"indices", b.indices32({0, 1, 2, 2, 3, 0})}});
    b.doc["materials"] = json::array(
        {{{"extensions",
           {{"EASEL_stylization", {{"kind", "painterly"}, {"params", {{"diffuseFactor", 0.3}}}}}}}}});
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    b.doc["extensions"]["EASEL_stylization"] = {
        {"style", "watercolor"},
        {"params", {{"bleedingRadius", 12}, {"pigmentDensity", 1.0 / 3.0}}},
        {"timeline", {{"fps", 24}, {"firstFrame", -5}, {"lastFrame", 90}, {"time", 0.125}}},
        {"paramTracks",
         json::array(
             {{{"target", "material:0"},
               {"param", "diffuseFactor"},
               {"keys", json::array({{{"time", 0}, {"value", 0.1}}, {{"time", 1}, {"value", 0.9}}})}}})}};
    const std::string path = b.write(dir + "/valid.gltf");
    Scene s = loadScene(path);
    EXPECT_TRUE(s.warnings.empty()) << joined(s.warnings);
    ASSERT_EQ(s.meshes.size(), 1u);
    const Primitive& prim = s.meshes[0].primitives[0];
    ASSERT_EQ(prim.sourceVertexCount, 4u);
    for (size_t v = 0; v < prim.sourceVertex.size(); ++v) {
        const auto q = prim.mesh.point(OpenMesh::VertexHandle(static_cast<int>(v)));
        const glm::vec3 want = p[prim.sourceVertex[v]];
        EXPECT_TRUE(bitEqual(glm::vec3(q[0], q[1], q[2]), want)) << v;
    }
    EXPECT_TRUE(bitEqual(std::get<double>(s.stylization.params.at("pigmentDensity")), 1.0 / 3.0));
    EXPECT_EQ(s.timeline.firstFrame, -5);
    EXPECT_EQ(s.timeline.lastFrame, 90);
    saveScene(s, dir + "/valid.glb");
    Scene again = loadScene(dir + "/valid.glb");
    expectSameScene(s, again);
}

// ---- every class at once: each byte of a small GLB flipped, and every truncation ----

TEST_F(GltfHostile, EveryByteFlipAndTruncationOfAGlbIsHandled) {
    // A GLB that uses most of the reader: indices, a sparse accessor, a texture from a buffer view, painted
    // keys and stylization values.
    Image img;
    img.width = img.height = 2;
    img.channels = 3;
    img.pixels.assign(12, 0.25f);
    writeImage(dir + "/t.png", img);
    const std::vector<unsigned char> png = fileBytes(dir + "/t.png");
    GltfBuilder b;
    triangle(b);
    const int imageView = b.view(png.data(), png.size());
    b.doc["images"] = json::array({{{"bufferView", imageView}, {"mimeType", "image/png"}}});
    b.doc["textures"] = json::array({{{"source", 0}}});
    b.doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    std::vector<uint8_t> sparseIdx = {1, 3};
    std::vector<glm::vec3> sparseVal = {{0, 0, 1}, {0, 0, 2}};
    const int si = b.view(sparseIdx.data(), 2), sv = b.view(sparseVal.data(), 24);
    b.doc["accessors"][0]["sparse"] = {{"count", 2},
                                       {"indices", {{"bufferView", si}, {"componentType", 5121}}},
                                       {"values", {{"bufferView", sv}}}};
    b.doc["accessors"][0].erase("min");
    b.doc["accessors"][0].erase("max");
    std::vector<uint32_t> keyVerts = {0, 2};
    const int kv = b.indices32(keyVerts), kval = b.vec3s({{0.5f, 0, 0}, {1, 0, 0}});
    b.doc["meshes"][0]["primitives"][0]["extensions"]["EASEL_stylization"]["keys"]["pigment"] =
        json::array({{{"time", 0.5}, {"vertices", kv}, {"values", kval}}});
    b.doc["extensions"]["EASEL_stylization"] = {
        {"style", "watercolor"},
        {"params", {{"bleedingRadius", 12}}},
        {"timeline", {{"fps", 24}, {"firstFrame", 1}, {"lastFrame", 48}}}};
    json d = b.doc;
    d["buffers"] = json::array({{{"byteLength", b.bin.size()}}});
    const std::vector<unsigned char> good = glb(d.dump(), b.bin);
    const std::string path = dir + "/mutant.glb";
    writeBytes(path, good);
    ASSERT_NO_THROW(loadScene(path));

    size_t loaded = 0, refused = 0;
    auto attempt = [&](const std::vector<unsigned char>& bytes, const std::string& what) {
        writeBytes(path, bytes);
        const std::string err = loadError(path);
        if (err.empty()) {
            ++loaded;
            return;
        }
        ++refused;
        SCOPED_TRACE(what);
        expectReadable(path, err);
    };
    for (size_t i = 0; i < good.size(); ++i)
        for (unsigned char v : {0x00, 0xFF, 0x22 /* " */}) {
            if (good[i] == v) continue;
            std::vector<unsigned char> m = good;
            m[i] = v;
            attempt(m, "byte " + std::to_string(i) + " = " + std::to_string(v));
        }
    for (size_t keep = 0; keep < good.size(); keep += 7)
        attempt(std::vector<unsigned char>(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(keep)),
                "first " + std::to_string(keep) + " bytes");
    std::printf("%zu-byte GLB: %zu mutants loaded, %zu refused readably\n", good.size(), loaded, refused);
    EXPECT_GT(refused, good.size()); // most mutations break the file ...
    EXPECT_GT(loaded, 0u);           // ... some (in names, padding, values) do not
}
