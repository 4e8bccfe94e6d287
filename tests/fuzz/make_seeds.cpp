// Writes the seeds the project makes itself into DIR/<harness>/: the seed scene (fuzz_support.h) as .gltf
// (+ .bin) and .glb, its EASEL_stylization objects in the shape fuzz_easel_extension reads, and a script.
#include "fuzz_support.h"
#include "io/files.h"
#include "io/scene_io.h"

#include <nlohmann/json.hpp>

#include <iostream>

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    using nlohmann::json;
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
        const easel::Scene deform = easel::fuzz::deformSeedScene(); // skins, morph targets, weights channel
        easel::saveScene(deform, (dir / "gltf_json" / "seed_deform.gltf").string());
        easel::saveScene(deform, (dir / "glb" / "seed_deform.glb").string());
        // The .bin is not a seed of the JSON harness (it keeps its own copy beside its input).
        fs::remove(dir / "gltf_json" / "seed.bin");
        fs::remove(dir / "gltf_json" / "seed_deform.bin");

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
