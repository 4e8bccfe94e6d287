#include "io/colour.h"

#include <OpenColorIO/OpenColorIO.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace OCIO = OCIO_NAMESPACE;

namespace easel {

struct ColourTransform::Impl {
    OCIO::ConstCPUProcessorRcPtr cpu; // null: the identity
};

struct ColourConfig::Impl {
    OCIO::ConstConfigRcPtr config;
};

ColourTransform::ColourTransform() : description_("identity") {}
ColourTransform::~ColourTransform() = default;
ColourTransform::ColourTransform(const ColourTransform&) = default;
ColourTransform& ColourTransform::operator=(const ColourTransform&) = default;

bool ColourTransform::identity() const {
    return !impl_ || !impl_->cpu || impl_->cpu->isNoOp();
}

void ColourTransform::apply(float* pixels, size_t pixelCount, int channels) const {
    if (identity() || pixelCount == 0 || channels < 3) return;
    // One row of the packed image per call keeps the descriptor's sizes in int range at any image size.
    const long rowPixels = 4096;
    for (size_t start = 0; start < pixelCount; start += static_cast<size_t>(rowPixels)) {
        const long n =
            static_cast<long>(std::min<size_t>(static_cast<size_t>(rowPixels), pixelCount - start));
        OCIO::PackedImageDesc desc(pixels + start * static_cast<size_t>(channels), n, 1, channels);
        impl_->cpu->apply(desc);
    }
}

std::vector<float> ColourTransform::lut(int size) const {
    const size_t n = static_cast<size_t>(std::max(size, 2));
    std::vector<float> t;
    t.reserve(n * n * n * 4);
    const float step = 1.0f / static_cast<float>(n - 1);
    for (size_t b = 0; b < n; ++b)
        for (size_t g = 0; g < n; ++g)
            for (size_t r = 0; r < n; ++r)
                t.insert(t.end(), {static_cast<float>(r) * step, static_cast<float>(g) * step,
                                   static_cast<float>(b) * step, 1.0f});
    apply(t.data(), n * n * n, 4);
    return t;
}

namespace {

OCIO::ConstConfigRcPtr makeBuiltIn() {
    OCIO::ConfigRcPtr c = OCIO::Config::Create();
    c->setDescription("Easel's built-in config: linear Rec.709 and its sRGB encoding");
    auto linear = OCIO::ColorSpace::Create();
    linear->setName("Linear Rec.709 (sRGB)");
    linear->setFamily("Scene-linear");
    linear->setEncoding("scene-linear");
    linear->setDescription("scene-linear Rec.709 primaries, D65 white: the reference");
    c->addColorSpace(linear);

    auto srgb = OCIO::ColorSpace::Create();
    srgb->setName("sRGB");
    srgb->setFamily("Display");
    srgb->setEncoding("sdr-video");
    srgb->setDescription("sRGB (IEC 61966-2-1): what Easel's styles paint in");
    auto eotf = OCIO::ExponentWithLinearTransform::Create();
    const double gamma[4] = {2.4, 2.4, 2.4, 1.0}, offset[4] = {0.055, 0.055, 0.055, 0.0};
    eotf->setGamma(gamma);
    eotf->setOffset(offset);
    srgb->setTransform(eotf, OCIO::COLORSPACE_DIR_TO_REFERENCE); // encoded -> linear
    c->addColorSpace(srgb);

    auto raw = OCIO::ColorSpace::Create();
    raw->setName("Raw");
    raw->setFamily("Data");
    raw->setIsData(true);
    c->addColorSpace(raw);

    for (const char* role : {OCIO::ROLE_SCENE_LINEAR, OCIO::ROLE_REFERENCE, OCIO::ROLE_RENDERING})
        c->setRole(role, "Linear Rec.709 (sRGB)");
    for (const char* role : {OCIO::ROLE_TEXTURE_PAINT, OCIO::ROLE_COLOR_PICKING, OCIO::ROLE_DEFAULT})
        c->setRole(role, "sRGB");
    c->setRole(OCIO::ROLE_DATA, "Raw");
    c->addDisplayView("sRGB", "Standard", "sRGB", "");
    c->validate();
    return c;
}

std::string configName(const std::string& source) {
    return source == "built-in" ? std::string("the built-in colour config") : "OCIO config " + source;
}

} // namespace

ColourConfig ColourConfig::builtIn() {
    static const OCIO::ConstConfigRcPtr config = makeBuiltIn();
    ColourConfig c;
    c.impl_ = std::make_shared<Impl>(Impl{config});
    c.source_ = "built-in";
    return c;
}

ColourConfig ColourConfig::fromFile(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw std::runtime_error(path + ": no OCIO config file here");
    ColourConfig c;
    try {
        OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromFile(path.c_str());
        config->validate();
        c.impl_ = std::make_shared<Impl>(Impl{config});
    } catch (const OCIO::Exception& e) {
        throw std::runtime_error(path + ": not a usable OCIO config (" + std::string(e.what()) + ")");
    }
    c.source_ = path;
    // Fails now, naming the file, rather than at the first frame.
    (void)c.renderSpace();
    return c;
}

ColourConfig ColourConfig::select(const std::string& path) {
    if (!path.empty()) return fromFile(path);
    const char* env = std::getenv("OCIO");
    if (env && *env) {
        try {
            return fromFile(env);
        } catch (const std::exception& e) {
            throw std::runtime_error("$OCIO: " + std::string(e.what()));
        }
    }
    return builtIn();
}

std::vector<std::string> ColourConfig::colourSpaces() const {
    std::vector<std::string> names;
    const auto& cfg = impl_->config;
    for (int i = 0; i < cfg->getNumColorSpaces(); ++i) names.push_back(cfg->getColorSpaceNameByIndex(i));
    return names;
}

std::string ColourConfig::renderSpace() const {
    const auto& cfg = impl_->config;
    if (cfg->hasRole(OCIO::ROLE_TEXTURE_PAINT)) return cfg->getCanonicalName(OCIO::ROLE_TEXTURE_PAINT);
    if (cfg->getColorSpace("sRGB")) return cfg->getCanonicalName("sRGB");
    throw std::runtime_error(source_ + ": the config has no role 'texture_paint' and no colour space 'sRGB': "
                                       "Easel cannot say what its renders are in it");
}

std::string ColourConfig::sceneLinearSpace() const {
    const auto& cfg = impl_->config;
    if (!cfg->hasRole(OCIO::ROLE_SCENE_LINEAR))
        throw std::runtime_error(source_ + ": the config has no role 'scene_linear'");
    return cfg->getCanonicalName(OCIO::ROLE_SCENE_LINEAR);
}

std::string ColourConfig::defaultDisplay() const {
    return impl_->config->getDefaultDisplay();
}

std::string ColourConfig::defaultView() const {
    return impl_->config->getDefaultView(impl_->config->getDefaultDisplay());
}

ColourTransform ColourConfig::toSpace(const std::string& space) const {
    const auto& cfg = impl_->config;
    const char* canonical = cfg->getCanonicalName(space.c_str());
    if (!canonical || !*canonical) {
        std::string names;
        for (const auto& n : colourSpaces()) names += (names.empty() ? "" : ", ") + n;
        throw std::runtime_error("--colorspace: " + configName(source_) + " has no colour space or role '" +
                                 space + "' (it has: " + names + ")");
    }
    const std::string from = renderSpace();
    ColourTransform t;
    try {
        auto cpu = cfg->getProcessor(from.c_str(), canonical)
                       ->getOptimizedCPUProcessor(OCIO::BIT_DEPTH_F32, OCIO::BIT_DEPTH_F32,
                                                  OCIO::OPTIMIZATION_DEFAULT);
        t.impl_ = std::make_shared<ColourTransform::Impl>(ColourTransform::Impl{cpu});
    } catch (const OCIO::Exception& e) {
        throw std::runtime_error(configName(source_) + ": no transform from '" + from + "' to '" + canonical +
                                 "' (" + e.what() + ")");
    }
    t.description_ = from + " -> " + canonical;
    t.destination_ = canonical;
    return t;
}

ColourTransform ColourConfig::toDisplay() const {
    const auto& cfg = impl_->config;
    const std::string from = renderSpace(), display = defaultDisplay(), view = defaultView();
    ColourTransform t;
    try {
        auto dvt = OCIO::DisplayViewTransform::Create();
        dvt->setSrc(from.c_str());
        dvt->setDisplay(display.c_str());
        dvt->setView(view.c_str());
        auto cpu = cfg->getProcessor(dvt)->getOptimizedCPUProcessor(OCIO::BIT_DEPTH_F32, OCIO::BIT_DEPTH_F32,
                                                                    OCIO::OPTIMIZATION_DEFAULT);
        t.impl_ = std::make_shared<ColourTransform::Impl>(ColourTransform::Impl{cpu});
    } catch (const OCIO::Exception& e) {
        throw std::runtime_error(configName(source_) + ": no display transform from '" + from + "' to " +
                                 display + " / " + view + " (" + e.what() + ")");
    }
    t.description_ = from + " -> display " + display + " / " + view;
    const char* cs = cfg->getDisplayViewColorSpaceName(display.c_str(), view.c_str());
    t.destination_ = cs && *cs ? std::string(cs) : display + " / " + view;
    return t;
}

} // namespace easel
