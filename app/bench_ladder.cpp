// The speed/accuracy ladder. Two families of settings, each measured against its own reference:
//  * approximation settings (style/quality.h: render scale, target precision, anti-aliasing, shadow-map
//    resolution, light count) approximate one image. Reference: every one at its most accurate value
//    (render scale 2, 32-bit float targets, full anti-aliasing, 4096 shadow maps, 16 lights). A curve varies
//    one setting: its error is measured with the others at the reference (the setting's own error), its
//    time with the others at the defaults (what the setting costs in use). The Pareto front is taken over
//    all these points.
//  * cost knobs (ParamDecl::ladder: the style's kernel sizes) change the look as well as the cost. A knob's
//    reference is its largest value at the reference settings; its curve is measured like the others.
// Settings interact (anti-aliasing matters less at render scale 2), so each point also reports its error
// at the defaults against the defaults' frame (psnrVsDefaultsDb). The quality levels are found greedily
// and measured as combined: from the reference, each setting in turn takes its cheapest value for which
// the whole combination still meets the level's bound (Draft 25 dB, Preview 30 dB, Final 40 dB).
#include "bench_ladder.h"

#include "headless.h"
#include "io/files.h"
#include "io/image.h"
#include "metrics/image_metrics.h"
#include "metrics/plot.h"
#include "style/quality.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>

namespace easel::app {
namespace {

double medianOf(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

constexpr double kPlotTopDb = 60.0;

struct Timing {
    double gpuMs = 0.0;        // enabled passes, summed medians
    double fullscreenMs = 0.0; // the same without the scene pass
    std::map<std::string, double> passMs;
    size_t targetBytes = 0;
};

struct Point {
    std::string setting, value;
    RenderQuality quality;
    ParamValues params;
    Timing timing;
    double psnrDb = 0.0, ssim = 0.0;
    double psnrVsDefaultsDb = -1.0; // approximations: at the defaults, against the defaults' frame
    bool onFront = false;
};

class Ladder {
  public:
    Ladder(Headless& h, const Options& o)
        : h_(h), o_(o), cam_(cameraFor(h.scene, o.width, o.height)), baseParams_(h.scene.stylization.params) {
        const ParamDecl* rs = frameworkDecl().params.find("renderScale");
        base_.renderScale = o.scale > 0.0f ? o.scale
                            : rs           ? static_cast<float>(paramNumber(baseParams_, *rs))
                                           : 1.0f;
        reference_.renderScale = 2.0f;
        reference_.precision = TargetPrecision::Full;
        reference_.antiAliasing = AntiAliasingMode::Full;
        reference_.shadowMapSize = 4096;
        reference_.maxLights = 16;
    }

    const RenderQuality& base() const { return base_; }
    const RenderQuality& reference() const { return reference_; }
    const ParamValues& baseParams() const { return baseParams_; }

    // The output of two frames (the second has valid previous-frame data), as read back.
    Image outputOf(const RenderQuality& q, const ParamValues& params) {
        apply(q, params);
        render(q);
        render(q);
        checkShaders(h_.shaders);
        return h_.renderer.readTarget("output");
    }

    Timing time(const RenderQuality& q, const ParamValues& params) {
        apply(q, params);
        std::map<std::string, std::vector<double>> ms;
        const int warmup = 2;
        for (int f = 0; f < warmup + o_.frames; ++f) {
            render(q);
            glFinish();
            if (f < warmup) continue;
            for (const auto& t : h_.renderer.graph().timings())
                if (t.enabled) ms[t.name].push_back(t.gpuMs);
        }
        Timing t;
        for (const auto& [name, v] : ms) {
            double m = medianOf(v);
            t.passMs[name] = m;
            t.gpuMs += m;
            if (name != "scene") t.fullscreenMs += m;
        }
        t.targetBytes = h_.renderer.graph().targetBytes();
        return t;
    }

  private:
    void apply(const RenderQuality& q, const ParamValues& params) {
        h_.scene.stylization.params = params;
        h_.renderer.setQuality(q);
    }
    void render(const RenderQuality& q) {
        h_.renderer.render(h_.scene, cam_, {o_.width, o_.height}, q.renderScale);
    }

    Headless& h_;
    const Options& o_;
    ViewCamera cam_;
    ParamValues baseParams_;
    RenderQuality base_, reference_;
};

// One approximation setting: its name, its values (cheapest first) and how each sets a RenderQuality.
struct Setting {
    std::string name;
    std::vector<std::string> labels;
    std::function<void(RenderQuality&, size_t)> set;
};

std::vector<Setting> approximationSettings() {
    std::vector<Setting> s;
    const std::vector<float> scales = {0.25f, 0.5f, 0.75f, 1.0f, 1.5f, 2.0f};
    s.push_back({"renderScale",
                 {"0.25", "0.5", "0.75", "1", "1.5", "2"},
                 [scales](RenderQuality& q, size_t i) { q.renderScale = scales[i]; }});
    const std::vector<TargetPrecision> precisions = {TargetPrecision::Low, TargetPrecision::Declared,
                                                     TargetPrecision::Half, TargetPrecision::Full};
    std::vector<std::string> pl;
    for (auto p : precisions) pl.push_back(precisionName(p));
    s.push_back({"precision", pl, [precisions](RenderQuality& q, size_t i) { q.precision = precisions[i]; }});
    const std::vector<AntiAliasingMode> aa = {AntiAliasingMode::Off, AntiAliasingMode::Fast,
                                              AntiAliasingMode::Full};
    s.push_back({"antiAliasing", {"off", "fast", "full"}, [aa](RenderQuality& q, size_t i) {
                     q.antiAliasing = aa[i];
                 }});
    const std::vector<int> shadows = {256, 512, 1024, 2048, 4096};
    s.push_back({"shadowMapSize",
                 {"256", "512", "1024", "2048", "4096"},
                 [shadows](RenderQuality& q, size_t i) { q.shadowMapSize = shadows[i]; }});
    const std::vector<int> lights = {1, 2, 4, 8, 16};
    s.push_back({"maxLights", {"1", "2", "4", "8", "16"}, [lights](RenderQuality& q, size_t i) {
                     q.maxLights = lights[i];
                 }});
    return s;
}

std::string valueText(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

nlohmann::json pointJson(const Point& p) {
    nlohmann::json passes;
    for (const auto& [n, ms] : p.timing.passMs) passes[n] = std::round(ms * 100.0) / 100.0;
    return {{"setting", p.setting},
            {"value", p.value},
            {"gpuMs", std::round(p.timing.gpuMs * 100.0) / 100.0},
            {"fullscreenMs", std::round(p.timing.fullscreenMs * 100.0) / 100.0},
            {"passMs", passes},
            {"targetBytes", p.timing.targetBytes},
            {"psnrDb", std::round(p.psnrDb * 100.0) / 100.0},
            {"ssim", std::round(p.ssim * 10000.0) / 10000.0},
            {"psnrVsDefaultsDb", std::round(p.psnrVsDefaultsDb * 100.0) / 100.0},
            {"onFront", p.onFront}};
}

const std::vector<glm::vec3>& palette() {
    static const std::vector<glm::vec3> p = {
        {0.85f, 0.15f, 0.10f}, {0.10f, 0.45f, 0.85f}, {0.15f, 0.65f, 0.20f}, {0.90f, 0.55f, 0.05f},
        {0.55f, 0.25f, 0.75f}, {0.0f, 0.65f, 0.65f},  {0.6f, 0.4f, 0.2f},    {0.9f, 0.3f, 0.6f}};
    return p;
}

Plot plotOf(const std::vector<Point>& points, const std::string& title, bool withFront) {
    Plot plot;
    plot.title = title;
    plot.xLabel = "GPU MS PER FRAME";
    plot.yLabel = "PSNR DB (60 = 60 OR MORE)";
    std::map<std::string, size_t> index;
    for (const Point& p : points) {
        if (!index.count(p.setting)) {
            index[p.setting] = plot.series.size();
            PlotSeries s;
            s.name = p.setting;
            s.colour = palette()[plot.series.size() % palette().size()];
            plot.series.push_back(s);
        }
        // Above kPlotTopDb the difference is invisible: plotted at the top, so that the range that matters
        // keeps its resolution.
        const glm::dvec2 xy(p.timing.gpuMs, std::min(p.psnrDb, kPlotTopDb));
        plot.series[index[p.setting]].points.push_back(xy);
        if (withFront && p.onFront) plot.front.push_back(xy);
    }
    return plot;
}

std::string siblingPath(const std::string& png, const std::string& suffix) {
    std::string stem = png.size() > 4 ? png.substr(0, png.size() - 4) : png;
    return stem + suffix + ".png";
}

} // namespace

int runLadder(const Options& o) {
    if (!o.output.empty() && (o.output.size() < 5 || o.output.substr(o.output.size() - 5) != ".json"))
        throw std::runtime_error("--output: the ladder writes JSON; use a .json file name");
    const std::string plotPath = o.plot.empty() ? "ladder.png" : o.plot;
    if (plotPath.size() < 5 || plotPath.substr(plotPath.size() - 4) != ".png")
        throw std::runtime_error("--plot: use a .png file name");
    Headless h(o);
    const StyleDecl* style = findStyle(h.scene.stylization.style);
    if (!style) throw std::runtime_error("unknown style '" + h.scene.stylization.style + "'");
    Ladder ladder(h, o);
    auto progress = [](const std::string& s) { std::fprintf(stderr, "easel: ladder: %s\n", s.c_str()); };

    // Approximation settings.
    progress("reference frame");
    const Image reference = ladder.outputOf(ladder.reference(), ladder.baseParams());
    const Image defaults = ladder.outputOf(ladder.base(), ladder.baseParams());
    std::vector<Point> approx;
    for (const Setting& s : approximationSettings())
        for (size_t i = 0; i < s.labels.size(); ++i) {
            progress(s.name + " = " + s.labels[i]);
            Point p;
            p.setting = s.name;
            p.value = s.labels[i];
            RenderQuality errorQ = ladder.reference(), timeQ = ladder.base();
            s.set(errorQ, i);
            s.set(timeQ, i);
            p.quality = timeQ;
            Image img = ladder.outputOf(errorQ, ladder.baseParams());
            p.psnrDb = psnr(img, reference);
            p.ssim = ssim(img, reference);
            p.timing = ladder.time(timeQ, ladder.baseParams());
            // The frame the timing rendered (this value, the others at the defaults) against the defaults'.
            p.psnrVsDefaultsDb = psnr(h.renderer.readTarget("output"), defaults);
            approx.push_back(p);
        }
    std::vector<glm::dvec2> xy;
    for (const Point& p : approx) xy.push_back({p.timing.gpuMs, p.psnrDb});
    for (size_t i : paretoFront(xy)) approx[i].onFront = true;

    // Cost knobs of the framework and the style, each against its largest value.
    std::vector<Point> knobs;
    std::vector<const ParamDecl*> knobDecls;
    for (const auto& d : frameworkDecl().params.decls())
        if (!d.ladder.empty()) knobDecls.push_back(&d);
    for (const auto& d : style->params.decls())
        if (!d.ladder.empty()) knobDecls.push_back(&d);
    for (const ParamDecl* d : knobDecls) {
        ParamValues refParams = ladder.baseParams();
        refParams[d->name] = d->ladder.back();
        progress(d->name + " reference");
        const Image knobRef = ladder.outputOf(ladder.reference(), refParams);
        for (double v : d->ladder) {
            progress(d->name + " = " + valueText(v));
            ParamValues params = ladder.baseParams();
            params[d->name] = v;
            Point p;
            p.setting = d->name;
            p.value = valueText(v);
            p.quality = ladder.base();
            Image img = ladder.outputOf(ladder.reference(), params);
            p.psnrDb = psnr(img, knobRef);
            p.ssim = ssim(img, knobRef);
            p.timing = ladder.time(ladder.base(), params);
            knobs.push_back(p);
        }
    }

    // Quality levels: per setting, the cheapest value whose own error meets the bound.
    struct Bound {
        const char* name;
        double db;
    };
    QualityLevels levels;
    levels.style = style->name;
    levels.measuredOn = (o.scene.empty() ? std::string("demo") : o.scene) + " " + std::to_string(o.width) +
                        "x" + std::to_string(o.height) + ", " + h.context->rendererName();
    nlohmann::json levelsJson = nlohmann::json::array();
    const auto settings = approximationSettings();
    for (Bound b : {Bound{"Draft", 25.0}, Bound{"Preview", 30.0}, Bound{"Final", 40.0}}) {
        // Greedy, measured as combined: from the reference, each setting in turn takes its cheapest value
        // (values are listed cheapest first) for which the whole combination still meets the bound.
        RenderQuality q = ladder.reference();
        for (const Setting& s : settings)
            for (size_t i = 0; i + 1 < s.labels.size(); ++i) {
                RenderQuality trial = q;
                s.set(trial, i);
                progress(std::string("level ") + b.name + ": " + s.name + " = " + s.labels[i]);
                if (psnr(ladder.outputOf(trial, ladder.baseParams()), reference) >= b.db) {
                    q = trial;
                    break;
                }
            }
        progress(std::string("level ") + b.name);
        QualityLevel l;
        l.name = b.name;
        l.settings = q;
        RenderQuality errorQ = q;
        Image img = ladder.outputOf(errorQ, ladder.baseParams());
        l.psnrDb = psnr(img, reference);
        l.ssim = ssim(img, reference);
        Timing t = ladder.time(q, ladder.baseParams());
        l.ms = t.gpuMs;
        levels.levels.push_back(l);
    }

    nlohmann::json j;
    j["renderer"] = h.context->rendererName();
    j["scene"] = o.scene.empty() ? "demo" : o.scene;
    j["triangles"] = h.scene.triangleCount();
    j["style"] = style->name;
    j["size"] = {o.width, o.height};
    j["framesTimed"] = o.frames;
    auto qualityJson = [](const RenderQuality& q) {
        return nlohmann::json{{"renderScale", q.renderScale},
                              {"precision", precisionName(q.precision)},
                              {"antiAliasing", antiAliasingName(q.antiAliasing)},
                              {"shadowMapSize", q.shadowMapSize},
                              {"maxLights", q.maxLights}};
    };
    j["reference"] = qualityJson(ladder.reference());
    j["defaults"] = qualityJson(ladder.base());
    j["approximations"] = nlohmann::json::array();
    for (const Point& p : approx) j["approximations"].push_back(pointJson(p));
    j["costKnobs"] = nlohmann::json::array();
    for (const Point& p : knobs) j["costKnobs"].push_back(pointJson(p));
    j["levels"] = nlohmann::json::parse(qualityLevelsToJson(levels))["levels"];
    j["notMeasured"] = {
        {"noiseFx2d3d", "NoiseFX UV (2D) and object/world (3D) noise are different looks, not approximations "
                        "of one image; the scene pass costs the same within noise"},
        {"paperResolution", "the procedural paper is sampled one texel per pixel: its size sets the tile "
                            "period (a look), not an accuracy; it costs one upload when it changes"},
        {"shadowFilter", "shadows are filtered with a fixed 3x3 PCF (9 hardware-compared fetches); there is "
                         "no filter setting yet"}};

    const std::string text = j.dump(2) + "\n";
    if (o.output.empty())
        std::cout << text;
    else
        writeTextFileAtomically(o.output, text);
    const std::string what = style->label + " " + std::to_string(o.width) + "x" + std::to_string(o.height);
    writeImage(plotPath, renderPlot(plotOf(approx, "APPROXIMATIONS, " + what, true)));
    if (!knobs.empty())
        writeImage(siblingPath(plotPath, "-kernels"),
                   renderPlot(plotOf(knobs, "COST KNOBS, " + what, false)));
    if (!o.writeLevels.empty()) writeTextFileAtomically(o.writeLevels, qualityLevelsToJson(levels));
    return 0;
}

} // namespace easel::app
