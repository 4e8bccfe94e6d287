#include "aov.h"

#include "io/atomic_file.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace easel::app {
namespace {

int channelCount(TargetFormat f) {
    switch (f) {
    case TargetFormat::R16F:
    case TargetFormat::Depth32F:
        return 1;
    case TargetFormat::RG16F:
        return 2;
    default:
        return 4;
    }
}

const render::TargetInfo* info(const render::PassGraph& graph, const std::string& name) {
    for (const auto& t : graph.targets())
        if (t.name == name) return &t;
    return nullptr;
}

} // namespace

std::vector<std::string> aovTargets(const render::PassGraph& graph, const std::string& first,
                                    const std::vector<std::string>& requested) {
    std::vector<std::string> out{first};
    auto add = [&](const std::string& n) {
        for (const auto& o : out)
            if (o == n) return;
        out.push_back(n);
    };
    for (const auto& r : requested) {
        if (r == "all") {
            for (const auto& t : graph.targets()) add(t.name);
            continue;
        }
        if (!info(graph, r)) {
            std::string names;
            for (const auto& t : graph.targets()) names += (names.empty() ? "" : ", ") + t.name;
            throw std::runtime_error("--aov: no target '" + r + "' (available: " + names + ", all)");
        }
        add(r);
    }
    return out;
}

std::vector<AovLayer> readAovLayers(const render::Renderer& renderer,
                                    const std::vector<std::string>& targets) {
    std::vector<AovLayer> layers;
    for (const auto& name : targets) {
        const render::TargetInfo* t = info(renderer.graph(), name);
        if (!t) throw std::runtime_error("no render target '" + name + "'");
        layers.push_back({name, t->format, renderer.readTarget(name)});
    }
    return layers;
}

void writeAovExr(const std::string& path, const std::vector<AovLayer>& layers) {
    if (layers.empty()) throw std::runtime_error(path + ": no targets to write");
    std::vector<OIIO::ImageSpec> specs;
    std::vector<std::vector<float>> data;
    int fullW = 0, fullH = 0;
    for (const AovLayer& layer : layers) {
        const std::string& name = layer.name;
        const Image& img = layer.image;
        const int n = channelCount(layer.format);
        OIIO::ImageSpec spec(img.width, img.height, n,
                             layer.format == TargetFormat::RGBA8 ? OIIO::TypeDesc::HALF
                                                                 : OIIO::TypeDesc::FLOAT);
        static const char* suffix[4] = {"R", "G", "B", "A"};
        spec.channelnames.clear();
        for (int c = 0; c < n; ++c) spec.channelnames.push_back(name + "." + suffix[c]);
        spec.alpha_channel = -1; // coverage or data, never premultiplication
        spec.attribute("oiio:subimagename", name);
        spec.attribute("compression", "zip");
        fullW = std::max(fullW, img.width), fullH = std::max(fullH, img.height);
        std::vector<float> px(static_cast<size_t>(img.width) * static_cast<size_t>(img.height) *
                              static_cast<size_t>(n));
        for (size_t i = 0; i < px.size() / static_cast<size_t>(n); ++i)
            for (int c = 0; c < n; ++c) {
                // As computed: a non-finite value stays visible in the file.
                px[i * static_cast<size_t>(n) + static_cast<size_t>(c)] =
                    img.pixels[i * 4 + static_cast<size_t>(c)];
            }
        specs.push_back(spec);
        data.push_back(std::move(px));
    }
    // Parts share one display window (OpenEXR requires it): the largest target; scaled targets are smaller
    // data windows inside it.
    for (auto& s : specs) s.full_width = fullW, s.full_height = fullH;
    writeFileAtomically(path, [&](const std::string& temp) {
        std::string named = temp + ".exr";
        auto out = OIIO::ImageOutput::create(named);
        if (!out) throw std::runtime_error(path + ": cannot create an EXR writer (" + OIIO::geterror() + ")");
        if (specs.size() > 1 && !out->supports("multiimage"))
            throw std::runtime_error(path + ": this OpenImageIO cannot write multi-part EXR");
        bool ok = out->open(named, static_cast<int>(specs.size()), specs.data());
        for (size_t i = 0; ok && i < specs.size(); ++i) {
            if (i > 0) ok = out->open(named, specs[i], OIIO::ImageOutput::AppendSubimage);
            ok = ok && out->write_image(OIIO::TypeDesc::FLOAT, data[i].data());
        }
        ok = out->close() && ok;
        if (!ok) {
            std::string err = out->geterror();
            std::remove(named.c_str());
            throw std::runtime_error(path + ": EXR write failed (" + err + ")");
        }
        if (std::rename(named.c_str(), temp.c_str()) != 0)
            throw std::runtime_error(path + ": cannot stage the file");
    });
}

} // namespace easel::app
