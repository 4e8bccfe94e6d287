#include "delivery.h"

#include "aov.h"
#include "io/files.h"
#include "io/image.h"
#include "io/preset/quality_file.h"
#include "io/scene_io.h"
#include "render/renderer.h"
#include "scene/camera_view.h"
#include "scene/scene.h"
#include "version.h"

#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <unistd.h>

namespace easel::app {
namespace fs = std::filesystem;

namespace {

// FNV-1a, 64 bits: a fingerprint, not a defence against a forger.
struct Digest {
    uint64_t h = 1469598103934665603ull;
    void bytes(const void* data, size_t n) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    }
    void text(const std::string& s) {
        const uint64_t n = s.size();
        bytes(&n, sizeof n); // length first: "ab"+"c" differs from "a"+"bc"
        bytes(s.data(), s.size());
    }
    void file(const std::string& path) {
        text(path.empty() ? std::string("(none)") : fs::path(path).filename().string());
        std::ifstream in(path, std::ios::binary);
        if (!in) {
            text("(unreadable)");
            return;
        }
        char buf[1 << 16];
        uint64_t total = 0;
        while (in) {
            in.read(buf, sizeof buf);
            const auto got = static_cast<size_t>(in.gcount());
            bytes(buf, got);
            total += got;
        }
        bytes(&total, sizeof total);
    }
    std::string hex() const {
        char buf[17];
        std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
        return buf;
    }
};

// The files a .gltf names beside itself (buffers and images that are not data: URIs).
std::vector<std::string> gltfResources(const std::string& path) {
    std::vector<std::string> out;
    if (lowerExtension(path) != ".gltf") return out;
    std::ifstream in(path);
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return out;
    for (const char* key : {"buffers", "images"}) {
        if (!j.contains(key) || !j[key].is_array()) continue;
        for (const auto& e : j[key])
            if (e.is_object() && e.contains("uri") && e["uri"].is_string()) {
                const std::string uri = e["uri"].get<std::string>();
                if (uri.rfind("data:", 0) != 0) out.push_back((fs::path(path).parent_path() / uri).string());
            }
    }
    return out;
}

} // namespace

ColourTransform outputColour(const Options& o, const std::string& output) {
    const ColourConfig config = ColourConfig::select(o.ocio);
    if (!o.colorspace.empty()) return config.toSpace(o.colorspace);
    if (lowerExtension(output) == ".exr") return config.toSpace(config.sceneLinearSpace());
    return config.toDisplay();
}

std::string sceneContentDigest(const Scene& scene) {
    // Saved as a .glb beside the other temporary files, hashed, removed.
    const fs::path temp =
        fs::temp_directory_path() / ("easel-digest-" + std::to_string(::getpid()) + "-" +
                                     std::to_string(reinterpret_cast<uintptr_t>(&scene)) + ".glb");
    Digest d;
    try {
        saveScene(scene, temp.string());
        d.file(temp.string());
    } catch (const std::exception& e) {
        // Contents that cannot be saved cannot be compared: a digest no other render has, so that a resume
        // renders every frame again rather than keep one it cannot vouch for.
        d.text(std::string("(unsaved: ") + e.what() + ")");
        const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
        d.bytes(&now, sizeof now);
    }
    std::error_code ec;
    fs::remove(temp, ec);
    return d.hex();
}

std::string renderFingerprint(const Options& o, const std::string& style, const std::string& sceneDigest) {
    Digest d;
    d.text("easel " + versionString());
    d.text(!sceneDigest.empty() ? "contents " + sceneDigest
           : o.scene.empty()    ? std::string("(demo)")
                                : std::string("scene"));
    if (sceneDigest.empty() && !o.scene.empty()) {
        d.file(o.scene);
        for (const auto& r : gltfResources(o.scene)) d.file(r);
    }
    d.text("preset");
    if (!o.preset.empty()) d.file(o.preset);
    d.text("material preset");
    if (!o.materialPreset.empty()) d.file(o.materialPreset);
    d.text("style " + style);
    for (const auto& [k, v] : o.params) d.text("param " + k + "=" + v);
    const std::string quality = o.quality.empty() ? std::string("Final") : o.quality;
    d.text("quality " + quality);
    if (quality != "none") d.file(qualityPresetDir() + "/" + style + ".json");
    char buf[160];
    std::snprintf(buf, sizeof buf, "size %dx%d scale %.9g fps %.9g controls %d bake %d", o.width, o.height,
                  static_cast<double>(o.scale), o.fps, o.allControls ? 1 : 0, o.noBake ? 0 : 1);
    d.text(buf);
    d.text("target " + o.target);
    for (const auto& a : o.aovs) d.text("aov " + a);
    d.text("camera " + o.camera);
    d.text("animation " + o.animation);
    d.text("colorspace " + o.colorspace);
    const char* env = std::getenv("OCIO");
    const std::string ocio = !o.ocio.empty() ? o.ocio : env ? std::string(env) : std::string();
    d.text("ocio");
    if (!ocio.empty()) d.file(ocio);
    return d.hex();
}

FileMetadata frameMetadata(const Options& o, const Scene& scene, const ViewCamera& camera, int frame,
                           const std::string& fingerprint, const ColourTransform& colour) {
    FileMetadata m;
    // Rec.709 primaries and white (EXR chromaticities, the PNG sRGB chunk): what the built-in config's
    // spaces have; another config's output space may have other primaries, so then none is claimed.
    m.chromaticities = o.ocio.empty() && !std::getenv("OCIO");
    m.worldToCamera = camera.view;
    m.worldToNDC = camera.projection * camera.view;
    m.framesPerSecond = scene.timeline.fps;
    m.add("easel/version", versionString());
    m.add("easel/scene", o.scene.empty() ? std::string("(the bundled demo)") : o.scene);
    m.add("easel/style", scene.stylization.style);
    if (!o.preset.empty()) m.add("easel/preset", o.preset);
    if (!o.materialPreset.empty()) m.add("easel/materialPreset", o.materialPreset);
    m.add("easel/quality", o.quality.empty() ? std::string("Final") : o.quality);
    m.add("easel/target", o.target);
    m.add("easel/colorspace",
          colour.destination().empty() ? std::string("as rendered (sRGB)") : colour.destination());
    m.add("easel/fingerprint", fingerprint);
    m.add("easel/frame", static_cast<double>(frame));
    m.add("easel/camera/projection", camera.orthographic ? "orthographic" : "perspective");
    m.add("easel/camera/near", static_cast<double>(camera.znear));
    m.add("easel/camera/far", static_cast<double>(camera.zfar));
    if (camera.orthographic) {
        m.add("easel/camera/orthoHeight", static_cast<double>(camera.orthoHeight));
    } else {
        // A 36 mm wide film back (full frame) with the image's aspect: the focal length that gives the
        // camera's field of view on it.
        const double aspect = static_cast<double>(camera.width) / std::max(1, camera.height);
        const double apertureW = 36.0, apertureH = 36.0 / aspect;
        m.add("easel/camera/yfov", static_cast<double>(camera.yfov));
        m.add("easel/camera/filmApertureWidth", apertureW);
        m.add("easel/camera/filmApertureHeight", apertureH);
        m.add("easel/camera/focalLength", apertureH * 0.5 / std::tan(static_cast<double>(camera.yfov) * 0.5));
    }
    if (!o.camera.empty()) m.add("easel/camera/name", o.camera);
    if (!o.animation.empty()) m.add("easel/animation", o.animation);
    if (o.captureDate) {
        const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
        std::tm tm{};
        localtime_r(&now, &tm);
        char buf[32];
        std::strftime(buf, sizeof buf, "%Y:%m:%d %H:%M:%S", &tm);
        m.captureDate = buf;
    }
    return m;
}

FrameWriter::FrameWriter(const Options& o, const std::string& style, const std::string& sceneDigest)
    : options_(o), colour_(outputColour(o, o.output)),
      fingerprint_(renderFingerprint(o, style, sceneDigest)) {}

std::function<void()> FrameWriter::capture(const render::Renderer& renderer, const Scene& scene, int frame,
                                           const std::string& path,
                                           const std::vector<std::string>& aovs) const {
    FileMetadata meta = frameMetadata(options_, scene, renderer.camera(), frame, fingerprint_, colour_);
    if (!aovs.empty())
        return [path, f = readAovFrame(renderer, aovs), colour = colour_, meta = std::move(meta)] {
            writeAovExr(path, f, colour, meta);
        };
    const render::TargetInfo* t = targetInfo(renderer.graph(), options_.target);
    const TargetKind kind = t ? t->kind : TargetKind::Data;
    return [path, img = deliveredTarget(renderer, options_.target), kind, colour = colour_,
            meta = std::move(meta)]() mutable {
        if (kind == TargetKind::Colour) colour.apply(img);
        writeImage(path, img, meta);
    };
}

std::string fileFingerprint(const std::string& path) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        (void)OIIO::geterror();
        return {};
    }
    std::string f = in->spec().get_string_attribute("easel/fingerprint");
    in->close();
    return f;
}

} // namespace easel::app
