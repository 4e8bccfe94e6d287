// The EASEL_stylization extension readers, on JSON in memory: {"scene": <root extension>, "materials":
// [<material extension>...], "nodes": [...], "primitives": [...]} (the seeds are the seed scene's).
// Input that is not JSON is the JSON parser's business, not the extension's: skipped.
#include "fuzz_support.h"
#include "io/gltf/easel_extension.h"

#include <nlohmann/json.hpp>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using nlohmann::json;
    json doc = json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
    if (doc.is_discarded() || !doc.is_object()) return 0;
    easel::fuzz::expectCleanRefusal([&] {
        if (auto it = doc.find("scene"); it != doc.end()) {
            easel::Scene s;
            easel::readSceneExtension(*it, "/extensions/EASEL_stylization", s);
        }
    });
    auto each = [&](const char* key, auto&& read) {
        auto it = doc.find(key);
        if (it == doc.end() || !it->is_array()) return;
        for (size_t i = 0; i < it->size(); ++i)
            easel::fuzz::expectCleanRefusal(
                [&] { read((*it)[i], "/" + std::string(key) + "/" + std::to_string(i)); });
    };
    each("materials", [](const json& j, const std::string& ptr) {
        easel::Material m;
        easel::readMaterialExtension(j, ptr, 2, m);
    });
    each("nodes", [](const json& j, const std::string& ptr) {
        easel::Node n;
        easel::readNodeExtension(j, ptr, n);
    });
    each("primitives", [](const json& j, const std::string& ptr) { easel::readPrimitiveExtension(j, ptr); });
    return 0;
}
