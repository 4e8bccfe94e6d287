// Writes the seeds the project makes itself into DIR/<harness>/: the seed scene (fuzz_support.h) as .gltf
// (+ .bin) and .glb, its EASEL_stylization objects in the shape fuzz_easel_extension reads, and a script.
// The glTF seeds also hold what the animation, skin and morph-target readers read, each as a .gltf with its
// buffer in a data URI (nothing beside it to find) and as a .glb: the deformed seed scene and an animated
// one through the exporter, and two files built here by hand with what the exporter never writes (every
// interpolation on every path, normalised integer outputs, strided views, sparse accessors with and
// without a buffer view, channels without a node or with an unknown path, JOINTS_0 / WEIGHTS_0 of every
// type, POSITION and NORMAL deltas, mesh and node weights, a skeleton).
#include "fuzz_support.h"
#include "gltf_mutator.h"
#include "io/files.h"
#include "io/scene_io.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// A glTF document and its one buffer, built by hand.
class Builder {
  public:
    json doc = {{"asset", {{"version", "2.0"}, {"generator", "easel_fuzz_seeds"}}}, {"scene", 0}};

    template <class T> int view(const std::vector<T>& values, int stride = 0) {
        while (bin_.size() % 4) bin_ += '\0';
        json v = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", values.size() * sizeof(T)}};
        if (stride) v["byteStride"] = stride;
        bin_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
        return push("bufferViews", std::move(v));
    }
    int accessor(json a) { return push("accessors", std::move(a)); }
    // FLOAT data of `type` (`components` floats an element) in a view of its own.
    int floats(const std::vector<float>& values, const char* type, size_t components) {
        return accessor({{"bufferView", view(values)},
                         {"componentType", 5126},
                         {"count", values.size() / components},
                         {"type", type}});
    }
    int push(const char* key, json value) {
        doc[key].push_back(std::move(value));
        return static_cast<int>(doc[key].size() - 1);
    }

    // The .gltf, its buffer as a data URI.
    void writeGltf(const fs::path& path) const {
        json d = doc;
        d["buffers"] = {{{"byteLength", bin_.size()},
                         {"uri", easel::fuzz::gltf::kDataUriPrefix + easel::fuzz::gltf::base64Encode(bin_)}}};
        easel::writeTextFileAtomically(path.string(), d.dump(1));
    }
    // The .glb, its buffer the BIN chunk.
    void writeGlb(const fs::path& path) const {
        json d = doc;
        d["buffers"] = {{{"byteLength", bin_.size()}}};
        easel::writeTextFileAtomically(path.string(), easel::fuzz::gltf::joinGlb(d.dump(), &bin_));
    }

  private:
    std::string bin_;
};

const std::vector<float> kQuad = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
const std::vector<float> kQuadNormals = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
const std::vector<uint16_t> kQuadIndices = {0, 1, 2, 0, 2, 3};

// Nodes that move: every path with every interpolation, FLOAT and normalised SHORT and BYTE rotations (one
// of them in a strided view), sparse outputs with and without a buffer view, an output at a byteOffset in a
// shared view, a channel without a node and one with a path Easel does not animate.
Builder animatedTrs() {
    Builder b;
    const int pos = b.floats(kQuad, "VEC3", 3), nrm = b.floats(kQuadNormals, "VEC3", 3);
    const int idx = b.accessor({{"bufferView", b.view(kQuadIndices)},
                                {"componentType", 5123},
                                {"count", kQuadIndices.size()},
                                {"type", "SCALAR"}});
    b.push("meshes",
           {{"name", "quad"},
            {"primitives", {{{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}, {"indices", idx}}}}});
    b.push("nodes", {{"name", "root"}, {"mesh", 0}, {"children", {1}}});
    b.push("nodes", {{"name", "child"}, {"mesh", 0}, {"translation", {2, 0, 0}}});
    b.push("nodes", {{"name", "spinner"}, {"mesh", 0}, {"translation", {0, 2, 0}}});
    b.push("nodes", {{"name", "empty"}});
    b.push("scenes", {{"nodes", {0, 2, 3}}});

    const int t3 = b.floats({0.0f, 0.5f, 1.0f}, "SCALAR", 1), t2 = b.floats({0.0f, 2.0f}, "SCALAR", 1);
    const int translation = b.floats({0, 0, 0, 1, 0, 0, 1, 1, 0}, "VEC3", 3);
    // Normalised SHORT quaternions, 8 bytes each every 12 bytes.
    const std::vector<int16_t> shorts = {0, 0,     0, 32767, 0, 0, 0, 23170, 0,
                                         0, 23170, 0, 0,     0, 0, 0, 32767, 0};
    const int rotShort = b.accessor({{"bufferView", b.view(shorts, 12)},
                                     {"componentType", 5122},
                                     {"normalized", true},
                                     {"count", 3},
                                     {"type", "VEC4"}});
    const std::vector<int8_t> bytes = {0, 0, 0, 127, 0, 90, 0, 90, 0, 127, 0, 0};
    const int rotByte = b.accessor({{"bufferView", b.view(bytes)},
                                    {"componentType", 5120},
                                    {"normalized", true},
                                    {"count", 3},
                                    {"type", "VEC4"}});
    std::vector<float> scaleCubic, rotCubic; // in-tangent, value, out-tangent per key
    for (int k = 0; k < 3; ++k) {
        const float v = 1.0f + 0.5f * static_cast<float>(k);
        scaleCubic.insert(scaleCubic.end(), {0, 0, 0, v, v, v, 0.5f, 0.5f, 0.5f});
        rotCubic.insert(rotCubic.end(), {0, 0, 0, 0, 0, 0, 0.38268343f * k, 0.92387953f, 0, 0, 0, 0});
    }
    const int scale = b.floats(scaleCubic, "VEC3", 3), rotation = b.floats(rotCubic, "VEC4", 4);
    json& anim = b.doc["animations"];
    anim.push_back({{"name", "trs"},
                    {"samplers",
                     {{{"input", t3}, {"output", translation}, {"interpolation", "LINEAR"}},
                      {{"input", t3}, {"output", rotShort}, {"interpolation", "STEP"}},
                      {{"input", t3}, {"output", scale}, {"interpolation", "CUBICSPLINE"}},
                      {{"input", t3}, {"output", rotation}, {"interpolation", "CUBICSPLINE"}},
                      {{"input", t3}, {"output", rotByte}}}},
                    {"channels",
                     {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
                      {{"sampler", 1}, {"target", {{"node", 1}, {"path", "rotation"}}}},
                      {{"sampler", 2}, {"target", {{"node", 2}, {"path", "scale"}}}},
                      {{"sampler", 3}, {"target", {{"node", 2}, {"path", "rotation"}}}},
                      {{"sampler", 4}, {"target", {{"node", 3}, {"path", "rotation"}}}},
                      {{"sampler", 0}, {"target", {{"path", "translation"}}}}}}});

    // Sparse outputs: zeros with one substitution, and a view with one; an output at byteOffset 12.
    const int iv = b.view(std::vector<uint8_t>{1, 0, 0, 0}), iv16 = b.view(std::vector<uint16_t>{0, 0});
    const int vv = b.view(std::vector<float>{0, 3, 0});
    const int zeros = b.accessor({{"componentType", 5126},
                                  {"count", 2},
                                  {"type", "VEC3"},
                                  {"sparse",
                                   {{"count", 1},
                                    {"indices", {{"bufferView", iv}, {"componentType", 5121}}},
                                    {"values", {{"bufferView", vv}}}}}});
    const int base = b.floats({1, 0, 0, 2, 0, 0}, "VEC3", 3);
    const int patched = b.accessor({{"bufferView", b.doc["accessors"][base]["bufferView"]},
                                    {"componentType", 5126},
                                    {"count", 2},
                                    {"type", "VEC3"},
                                    {"sparse",
                                     {{"count", 1},
                                      {"indices", {{"bufferView", iv16}, {"componentType", 5123}}},
                                      {"values", {{"bufferView", vv}}}}}});
    const int shared = b.view(std::vector<float>{9, 9, 9, 0, 1, 0, 0, 2, 0});
    const int offset = b.accessor({{"bufferView", shared},
                                   {"byteOffset", 12},
                                   {"componentType", 5126},
                                   {"count", 2},
                                   {"type", "VEC3"}});
    anim.push_back({{"name", "sparse"},
                    {"samplers",
                     {{{"input", t2}, {"output", zeros}, {"interpolation", "STEP"}},
                      {{"input", t2}, {"output", patched}, {"interpolation", "LINEAR"}},
                      {{"input", t2}, {"output", offset}, {"interpolation", "LINEAR"}}}},
                    {"channels",
                     {{{"sampler", 0}, {"target", {{"node", 3}, {"path", "translation"}}}},
                      {{"sampler", 1}, {"target", {{"node", 1}, {"path", "translation"}}}},
                      {{"sampler", 2}, {"target", {{"node", 2}, {"path", "translation"}}}},
                      {{"sampler", 2}, {"target", {{"node", 0}, {"path", "pointer"}}}}}}});
    return b;
}

// A skinned and morphed mesh of two primitives (JOINTS_0 UNSIGNED_BYTE with FLOAT weights, UNSIGNED_SHORT
// with normalised UNSIGNED_BYTE weights; POSITION and NORMAL deltas, one sparse; mesh weights), a second
// mesh with node weights, a skin with inverse bind matrices and a skeleton; weights channels (LINEAR FLOAT,
// CUBICSPLINE normalised UNSIGNED_SHORT, STEP normalised UNSIGNED_BYTE) and the joints' TRS.
Builder skinnedMorphed() {
    Builder b;
    const int pos = b.floats(kQuad, "VEC3", 3), nrm = b.floats(kQuadNormals, "VEC3", 3);
    const int idx = b.accessor({{"bufferView", b.view(kQuadIndices)},
                                {"componentType", 5123},
                                {"count", kQuadIndices.size()},
                                {"type", "SCALAR"}});
    const int joints8 = b.accessor(
        {{"bufferView", b.view(std::vector<uint8_t>{0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0})},
         {"componentType", 5121},
         {"count", 4},
         {"type", "VEC4"}});
    const int weightsF = b.floats({1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4", 4);
    const int joints16 = b.accessor(
        {{"bufferView", b.view(std::vector<uint16_t>{0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0})},
         {"componentType", 5123},
         {"count", 4},
         {"type", "VEC4"}});
    const int weights8 =
        b.accessor({{"bufferView",
                     b.view(std::vector<uint8_t>{255, 0, 0, 0, 255, 0, 0, 0, 128, 127, 0, 0, 255, 0, 0, 0})},
                    {"componentType", 5121},
                    {"normalized", true},
                    {"count", 4},
                    {"type", "VEC4"}});
    const int dPos = b.floats({0, 0, 0, 0, 0, 0, 0, 0.5f, 0, 0, 0.5f, 0}, "VEC3", 3);
    const int dNrm = b.floats({0, 0.1f, 0, 0, 0.1f, 0, 0, 0, 0, 0, 0, 0}, "VEC3", 3);
    const int dSparse = b.accessor(
        {{"componentType", 5126},
         {"count", 4},
         {"type", "VEC3"},
         {"sparse",
          {{"count", 2},
           {"indices", {{"bufferView", b.view(std::vector<uint8_t>{2, 3, 0, 0})}, {"componentType", 5121}}},
           {"values", {{"bufferView", b.view(std::vector<float>{0.2f, 0, 0, 0.2f, 0, 0})}}}}}});
    std::vector<float> ibm;
    for (int j = 0; j < 2; ++j)
        ibm.insert(ibm.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -static_cast<float>(j), 0, 1});
    const int inverseBind = b.floats(ibm, "MAT4", 16);
    b.push("meshes",
           {{"name", "skinned"},
            {"weights", {0.5, 0.0}},
            {"primitives",
             {{{"attributes",
                {{"POSITION", pos}, {"NORMAL", nrm}, {"JOINTS_0", joints8}, {"WEIGHTS_0", weightsF}}},
               {"indices", idx},
               {"targets", {{{"POSITION", dPos}, {"NORMAL", dNrm}}, {{"POSITION", dSparse}}}}},
              {{"attributes",
                {{"POSITION", pos}, {"NORMAL", nrm}, {"JOINTS_0", joints16}, {"WEIGHTS_0", weights8}}},
               {"mode", 5},
               {"targets", {{{"POSITION", dPos}}, {{"NORMAL", dNrm}}}}}}}});
    b.push("meshes",
           {{"name", "morphed"},
            {"weights", {1.0}},
            {"primitives", {{{"attributes", {{"POSITION", pos}}}, {"targets", {{{"POSITION", dPos}}}}}}}});
    b.push("nodes", {{"name", "skinned"}, {"mesh", 0}, {"skin", 0}});
    b.push("nodes", {{"name", "joint0"}, {"children", {2}}});
    b.push("nodes", {{"name", "joint1"}, {"translation", {0, 1, 0}}});
    b.push("nodes", {{"name", "morphed"}, {"mesh", 1}, {"weights", {0.25}}, {"translation", {3, 0, 0}}});
    b.push("scenes", {{"nodes", {0, 1, 3}}});
    b.push("skins",
           {{"name", "rig"}, {"joints", {1, 2}}, {"inverseBindMatrices", inverseBind}, {"skeleton", 1}});

    const int t2 = b.floats({0.0f, 1.0f}, "SCALAR", 1), t3 = b.floats({0.0f, 0.5f, 1.0f}, "SCALAR", 1);
    const int w = b.floats({0, 0, 1, 0.5f}, "SCALAR", 1);
    const int rot = b.floats({0, 0, 0, 1, 0, 0, 0.38268343f, 0.92387953f}, "VEC4", 4);
    const int move = b.floats({0, 0, 0, 0, 0.5f, 0}, "VEC3", 3);
    const int grow = b.floats({1, 1, 1, 1.5f, 1.5f, 1.5f}, "VEC3", 3);
    const int wCubic =
        b.accessor({{"bufferView", b.view(std::vector<uint16_t>{0, 0, 0, 0, 65535, 0, 0, 32768, 0, 0, 0, 0})},
                    {"componentType", 5123},
                    {"normalized", true},
                    {"count", 9},
                    {"type", "SCALAR"}});
    const int wStep = b.accessor({{"bufferView", b.view(std::vector<uint8_t>{0, 255, 255, 0})},
                                  {"componentType", 5121},
                                  {"normalized", true},
                                  {"count", 4},
                                  {"type", "SCALAR"}});
    json& anim = b.doc["animations"];
    anim.push_back({{"name", "deform"},
                    {"samplers",
                     {{{"input", t2}, {"output", w}, {"interpolation", "LINEAR"}},
                      {{"input", t2}, {"output", rot}, {"interpolation", "LINEAR"}},
                      {{"input", t2}, {"output", move}, {"interpolation", "STEP"}},
                      {{"input", t3}, {"output", wCubic}, {"interpolation", "CUBICSPLINE"}},
                      {{"input", t2}, {"output", grow}}}},
                    {"channels",
                     {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}},
                      {{"sampler", 1}, {"target", {{"node", 2}, {"path", "rotation"}}}},
                      {{"sampler", 2}, {"target", {{"node", 1}, {"path", "translation"}}}},
                      {{"sampler", 3}, {"target", {{"node", 3}, {"path", "weights"}}}},
                      {{"sampler", 4}, {"target", {{"node", 2}, {"path", "scale"}}}}}}});
    anim.push_back({{"name", "blink"},
                    {"samplers", {{{"input", t2}, {"output", wStep}, {"interpolation", "STEP"}}}},
                    {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}}});
    return b;
}

// The seed scene with its box moving on every path: translation LINEAR, rotation STEP, scale CUBICSPLINE.
easel::Scene animatedSeedScene() {
    easel::Scene s = easel::fuzz::seedScene();
    easel::Animation a;
    a.name = "box";
    easel::AnimationSampler t, r, c;
    t.input = r.input = c.input = {0.0f, 1.0f};
    t.output = {0, 0, 0, 0, 1, 0};
    r.interpolation = easel::AnimationInterpolation::Step;
    r.output = {0, 0, 0, 1, 0, 0.38268343f, 0, 0.92387953f};
    c.interpolation = easel::AnimationInterpolation::CubicSpline;
    c.output = {0, 0, 0, 1, 1, 1, 1, 1, 1, -1, -1, -1, 2, 2, 2, 0, 0, 0};
    a.samplers = {t, r, c};
    a.channels = {{0, 0, easel::AnimationPath::Translation},
                  {1, 0, easel::AnimationPath::Rotation},
                  {2, 0, easel::AnimationPath::Scale}};
    s.animations.push_back(a);
    return s;
}

// A .gltf the exporter wrote beside its .bin, with the buffer moved into a data URI (and the .bin removed).
void embedBuffer(const fs::path& gltf) {
    json doc = json::parse(easel::readFileText(gltf.string()));
    for (json& b : doc["buffers"]) {
        const fs::path bin = gltf.parent_path() / b["uri"].get<std::string>();
        b["uri"] = easel::fuzz::gltf::kDataUriPrefix +
                   easel::fuzz::gltf::base64Encode(easel::readFileText(bin.string()));
        fs::remove(bin);
    }
    easel::writeTextFileAtomically(gltf.string(), doc.dump(1));
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: easel_fuzz_seeds DIR\n";
        return 2;
    }
    const fs::path dir(argv[1]);
    try {
        for (const char* h : {"gltf_json", "glb", "easel_extension", "script"})
            fs::create_directories(dir / h);
        const easel::Scene scene = easel::fuzz::seedScene();
        easel::saveScene(scene, (dir / "gltf_json" / "seed.gltf").string());
        easel::saveScene(scene, (dir / "glb" / "seed.glb").string());
        // The .bin is not a seed of the JSON harnesses (they keep their own copy beside their input).
        fs::remove(dir / "gltf_json" / "seed.bin");
        // Skins, morph targets and animations: the other .gltf seeds carry their buffer in a data URI (the
        // harnesses have only seed.bin beside their input).
        const easel::Scene deform = easel::fuzz::deformSeedScene(), animated = animatedSeedScene();
        for (const auto& [name, sc] : {std::pair<const char*, const easel::Scene*>{"seed_deform", &deform},
                                       std::pair<const char*, const easel::Scene*>{"seed_anim", &animated}}) {
            easel::saveScene(*sc, (dir / "gltf_json" / (std::string(name) + ".gltf")).string());
            embedBuffer(dir / "gltf_json" / (std::string(name) + ".gltf"));
            easel::saveScene(*sc, (dir / "glb" / (std::string(name) + ".glb")).string());
        }
        for (const auto& [name, b] : {std::pair<const char*, Builder>{"anim_trs", animatedTrs()},
                                      std::pair<const char*, Builder>{"skin_morph", skinnedMorphed()}}) {
            b.writeGltf(dir / "gltf_json" / (std::string(name) + ".gltf"));
            b.writeGlb(dir / "glb" / (std::string(name) + ".glb"));
        }

        const json doc = json::parse(easel::readFileText((dir / "gltf_json" / "seed.gltf").string()));
        const char* ext = "EASEL_stylization";
        json out = json::object();
        if (doc.contains("extensions") && doc["extensions"].contains(ext))
            out["scene"] = doc["extensions"][ext];
        auto collect = [&](const json& list, const char* key) {
            json arr = json::array();
            for (const json& item : list)
                if (item.contains("extensions") && item["extensions"].contains(ext))
                    arr.push_back(item["extensions"][ext]);
            out[key] = arr;
        };
        collect(doc.value("materials", json::array()), "materials");
        collect(doc.value("nodes", json::array()), "nodes");
        json prims = json::array();
        for (const json& m : doc.value("meshes", json::array()))
            for (const json& p : m.value("primitives", json::array())) prims.push_back(p);
        collect(prims, "primitives");
        easel::writeTextFileAtomically((dir / "easel_extension" / "seed.json").string(), out.dump(1));

        easel::writeTextFileAtomically(
            (dir / "script" / "seed.jsonl").string(),
            "{\"op\":\"select\",\"name\":\"box\"}\n"
            "{\"op\":\"style\",\"name\":\"watercolor\"}\n"
            "{\"op\":\"param\",\"name\":\"bleedingRadius\",\"value\":12}\n"
            "{\"op\":\"brush\",\"channel\":\"pigment.density\",\"mode\":\"add\",\"radius_px\":40,"
            "\"strength\":0.5,\"falloff\":\"smooth\"}\n"
            "{\"op\":\"stroke\",\"points\":[[0.40,0.50],[0.50,0.48],[0.60,0.50]]}\n"
            "{\"op\":\"flood\",\"channel\":\"edge.intensity\",\"value\":0.4}\n"
            "{\"op\":\"frame\",\"frame\":1}\n{\"op\":\"key\",\"what\":\"paint\"}\n"
            "{\"op\":\"undo\"}\n{\"op\":\"redo\"}\n");
    } catch (const std::exception& e) {
        std::cerr << "easel_fuzz_seeds: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
