#include "style/quality.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace easel {
namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

} // namespace

const char* precisionName(TargetPrecision p) {
    switch (p) {
    case TargetPrecision::Declared:
        return "declared";
    case TargetPrecision::Low:
        return "8bit";
    case TargetPrecision::Half:
        return "16f";
    case TargetPrecision::Full:
        return "32f";
    }
    return "declared";
}

const char* antiAliasingName(AntiAliasingMode m) {
    switch (m) {
    case AntiAliasingMode::Off:
        return "off";
    case AntiAliasingMode::Fast:
        return "fast";
    case AntiAliasingMode::Full:
        return "full";
    }
    return "full";
}

std::optional<TargetPrecision> precisionFromName(const std::string& s) {
    for (TargetPrecision p :
         {TargetPrecision::Declared, TargetPrecision::Low, TargetPrecision::Half, TargetPrecision::Full})
        if (s == precisionName(p)) return p;
    return std::nullopt;
}

std::optional<AntiAliasingMode> antiAliasingFromName(const std::string& s) {
    for (AntiAliasingMode m : {AntiAliasingMode::Off, AntiAliasingMode::Fast, AntiAliasingMode::Full})
        if (s == antiAliasingName(m)) return m;
    return std::nullopt;
}

TargetFormat targetFormatFor(const TargetDecl& decl, TargetPrecision precision) {
    const TargetFormat f = decl.format;
    if (f == TargetFormat::Depth32F) return f;
    switch (precision) {
    case TargetPrecision::Declared:
        return f;
    case TargetPrecision::Low:
        return decl.unbounded || f != TargetFormat::RGBA16F ? f : TargetFormat::RGBA8;
    case TargetPrecision::Half:
        return f == TargetFormat::RGBA8 ? TargetFormat::RGBA16F : f;
    case TargetPrecision::Full:
        return TargetFormat::RGBA32F;
    }
    return f;
}

const QualityLevel* QualityLevels::find(const std::string& name) const {
    for (const auto& l : levels)
        if (lower(l.name) == lower(name)) return &l;
    return nullptr;
}

std::string qualityLevelsToJson(const QualityLevels& q) {
    nlohmann::json j;
    j["style"] = q.style;
    j["measuredOn"] = q.measuredOn;
    j["levels"] = nlohmann::json::array();
    for (const auto& l : q.levels) {
        const RenderQuality& s = l.settings;
        j["levels"].push_back({{"name", l.name},
                               {"renderScale", s.renderScale},
                               {"precision", precisionName(s.precision)},
                               {"antiAliasing", antiAliasingName(s.antiAliasing)},
                               {"shadowMapSize", s.shadowMapSize},
                               {"maxLights", s.maxLights},
                               {"ms", std::round(l.ms * 10.0) / 10.0},
                               {"psnrDb", std::round(l.psnrDb * 100.0) / 100.0},
                               {"ssim", std::round(l.ssim * 10000.0) / 10000.0}});
    }
    return j.dump(2) + "\n";
}

QualityLevels parseQualityLevels(const std::string& text, const std::string& source) {
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    auto fail = [&](const std::string& what) { throw std::runtime_error(source + ": " + what); };
    if (j.is_discarded() || !j.is_object()) fail("not a JSON object");
    QualityLevels q;
    if (j.contains("style") && j["style"].is_string()) q.style = j["style"].get<std::string>();
    if (j.contains("measuredOn") && j["measuredOn"].is_string())
        q.measuredOn = j["measuredOn"].get<std::string>();
    if (!j.contains("levels") || !j["levels"].is_array()) fail("'levels' must be an array");
    for (size_t i = 0; i < j["levels"].size(); ++i) {
        const auto& e = j["levels"][i];
        const std::string at = "levels[" + std::to_string(i) + "]";
        if (!e.is_object()) fail(at + " must be an object");
        auto number = [&](const char* key, double lo, double hi) {
            if (!e.contains(key) || !e[key].is_number()) fail(at + "." + key + " must be a number");
            double v = e[key].get<double>();
            if (!(v >= lo && v <= hi))
                fail(at + "." + key + " must be from " + std::to_string(lo) + " to " + std::to_string(hi));
            return v;
        };
        auto str = [&](const char* key) {
            if (!e.contains(key) || !e[key].is_string()) fail(at + "." + key + " must be a string");
            return e[key].get<std::string>();
        };
        QualityLevel l;
        l.name = str("name");
        if (l.name.empty()) fail(at + ".name must not be empty");
        RenderQuality& s = l.settings;
        s.renderScale = static_cast<float>(number("renderScale", 0.25, 2.0));
        auto p = precisionFromName(str("precision"));
        if (!p) fail(at + ".precision must be declared, 8bit, 16f or 32f");
        s.precision = *p;
        auto aa = antiAliasingFromName(str("antiAliasing"));
        if (!aa) fail(at + ".antiAliasing must be off, fast or full");
        s.antiAliasing = *aa;
        s.shadowMapSize = static_cast<int>(number("shadowMapSize", 16, 8192));
        s.maxLights = static_cast<int>(number("maxLights", 1, 16));
        l.ms = number("ms", 0.0, 1e9);
        l.psnrDb = number("psnrDb", 0.0, 1000.0);
        l.ssim = number("ssim", -1.0, 1.0);
        q.levels.push_back(l);
    }
    return q;
}

} // namespace easel
