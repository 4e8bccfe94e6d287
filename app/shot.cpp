#include "shot.h"

#include "options.h"
#include "scene/animation.h"
#include "scene/message.h"
#include "scene/scene.h"

#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>

namespace easel::app {
namespace {

std::optional<size_t> parseIndex(const std::string& s) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 9)
        return std::nullopt;
    return static_cast<size_t>(std::strtoul(s.c_str(), nullptr, 10));
}

bool sameName(const std::string& a, const std::string& b) {
    return !a.empty() && matchName(a, {b}).has_value();
}

} // namespace

int resolveCameraNode(const Scene& scene, const std::string& spec) {
    if (spec.empty()) return -1;
    auto nodeOf = [&](size_t camera) {
        for (size_t n = 0; n < scene.nodes.size(); ++n)
            if (scene.nodes[n].camera == static_cast<int>(camera)) return static_cast<int>(n);
        return -1;
    };
    if (auto i = parseIndex(spec); i && *i < scene.cameras.size() && nodeOf(*i) >= 0) return nodeOf(*i);
    for (size_t c = 0; c < scene.cameras.size(); ++c)
        if (sameName(scene.cameras[c].name, spec) && nodeOf(c) >= 0) return nodeOf(c);
    for (size_t n = 0; n < scene.nodes.size(); ++n)
        if (scene.nodes[n].camera >= 0 && static_cast<size_t>(scene.nodes[n].camera) < scene.cameras.size() &&
            sameName(scene.nodes[n].name, spec))
            return static_cast<int>(n);
    std::string list;
    for (size_t c = 0; c < scene.cameras.size(); ++c) {
        const int n = nodeOf(c);
        list +=
            (list.empty() ? "" : ", ") + std::to_string(c) + " '" + quoteExcerpt(scene.cameras[c].name) + "'";
        list += n >= 0 ? " on node '" + quoteExcerpt(scene.nodes[static_cast<size_t>(n)].name) + "'"
                       : std::string(" (on no node)");
    }
    throw std::runtime_error("--camera: no camera '" + quoteExcerpt(spec) + "' in the scene (" +
                             (list.empty() ? std::string("it has none") : "cameras: " + list) + ")");
}

void selectAnimations(Scene& scene, const std::string& spec) {
    if (spec == "all" || scene.animations.empty()) {
        if (!spec.empty() && spec != "all" && scene.animations.empty())
            throw std::runtime_error("--animation: the scene has no animation clips");
        return;
    }
    std::optional<size_t> pick;
    if (spec.empty()) pick = 0;
    if (!pick) {
        if (auto i = parseIndex(spec); i && *i < scene.animations.size()) pick = *i;
    }
    for (size_t a = 0; !pick && a < scene.animations.size(); ++a)
        if (sameName(scene.animations[a].name, spec)) pick = a;
    if (!pick) {
        std::string list;
        for (size_t a = 0; a < scene.animations.size(); ++a)
            list += (list.empty() ? "" : ", ") + std::to_string(a) + " '" +
                    quoteExcerpt(scene.animations[a].name) + "'";
        throw std::runtime_error("--animation: no clip '" + quoteExcerpt(spec) + "' (clips: " + list +
                                 ", all)");
    }
    Animation kept = std::move(scene.animations[*pick]);
    scene.animations.clear();
    scene.animations.push_back(std::move(kept));
}

std::pair<int, int> defaultFrameRange(const Scene& scene) {
    const Timeline& t = scene.timeline;
    if (!t.fromFile)
        if (auto r = animationTimeRange(scene.animations)) {
            const double fps = t.fps > 0.0 ? t.fps : 24.0;
            const double a = r->first * fps, b = r->second * fps;
            const int first = static_cast<int>(std::floor(a + 1e-6));
            const int last = static_cast<int>(std::ceil(b - 1e-6));
            if (std::isfinite(a) && std::isfinite(b) && std::abs(a) < 1e7 && std::abs(b) < 1e7)
                return {first, std::max(first, last)};
        }
    return {t.firstFrame, t.lastFrame};
}

} // namespace easel::app
