#include "style/param_docs.h"

#include "style/style.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace easel {
namespace {

const char* typeName(ParamType t) {
    switch (t) {
    case ParamType::Float:
        return "number";
    case ParamType::Int:
        return "whole number";
    case ParamType::Bool:
        return "on/off";
    case ParamType::Color:
        return "colour";
    case ParamType::Enum:
        return "choice";
    case ParamType::String:
        return "file";
    }
    return "?";
}

std::string number(double v) {
    char buf[64];
    if (v == std::floor(v) && std::fabs(v) < 1e9)
        std::snprintf(buf, sizeof buf, "%.0f", v);
    else
        std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

// Table cells hold no line breaks or pipes.
std::string cell(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    std::string out;
    for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

std::string valueText(const ParamDecl& d, const ParamValue& v) {
    if (const double* x = std::get_if<double>(&v)) return number(*x);
    if (const bool* b = std::get_if<bool>(&v)) return *b ? "on" : "off";
    if (const glm::vec3* c = std::get_if<glm::vec3>(&v))
        return number(c->r) + ", " + number(c->g) + ", " + number(c->b);
    const std::string& s = std::get<std::string>(v);
    if (d.type == ParamType::String && s.empty()) return "(none)";
    return s;
}

std::string rangeText(const ParamDecl& d) {
    switch (d.type) {
    case ParamType::Float:
    case ParamType::Int: {
        std::string r = number(d.softMin) + " to " + number(d.softMax);
        if (d.hardMin != d.softMin || d.hardMax != d.softMax)
            r += " (typed: " + number(d.hardMin) + " to " + number(d.hardMax) + ")";
        return r;
    }
    case ParamType::Enum: {
        std::string r;
        for (size_t i = 0; i < d.options.size(); ++i) r += (i ? ", " : "") + d.options[i];
        return r;
    }
    default:
        return "";
    }
}

std::string paramTable(const ParamSet& params) {
    std::string out = "| Parameter | Group | Type | Default | Range | Unit | What it does |\n"
                      "|---|---|---|---|---|---|---|\n";
    for (const ParamDecl& d : params.decls()) {
        std::string unit = d.unit;
        if (d.scalesWithRenderScale)
            unit += unit.empty() ? "scales with the render scale" : " (x render scale)";
        out += "| **" + cell(d.label) + "** `" + d.name + "` | " + cell(d.group) + " | " + typeName(d.type) +
               " | " + cell(valueText(d, d.defaultValue)) + " | " + cell(rangeText(d)) + " | " + cell(unit) +
               " | " + cell(d.description) + " |\n";
    }
    return out;
}

} // namespace

std::optional<std::string> paramReference(const std::string& style) {
    std::string out = "<!-- Generated from the declarations by `easel docs params --style " + style +
                      "`; do not edit by hand. -->\n\n";
    if (style == "framework") {
        out += "#### Framework parameters (every style has them)\n\n" + paramTable(frameworkDecl().params);
        return out;
    }
    const StyleDecl* decl = findStyle(style);
    if (!decl) return std::nullopt;
    out += "#### " + decl->label + " parameters\n\n";
    out += decl->params.decls().empty() ? std::string("This style has no parameters of its own.\n")
                                        : paramTable(decl->params);
    out += "\n#### Control channels\n\nWhat " + decl->label +
           " does with each of the twelve painted control channels (signed, -1 to +1; the framework's "
           "parameters above apply to every style).\n\n"
           "| Channel | Effect in this style | Read |\n|---|---|---|\n";
    for (int i = 0; i < kControlChannelCount; ++i) {
        const ControlChannel c = ControlChannel::fromIndex(i);
        out += "| `" + std::string(controlChannelName(c)) + "` | " + cell(effectLabel(*decl, c)) + " | " +
               (effectUsed(*decl, c) ? "yes" : "not used by this style") + " |\n";
    }
    return out;
}

std::string generatedBlockBegin(const std::string& style) {
    return "<!-- BEGIN generated: easel docs params --style " + style + " -->";
}

namespace {
// The block's content range [from, to) in `page`.
std::optional<std::pair<size_t, size_t>> blockRange(const std::string& page, const std::string& style) {
    const std::string begin = generatedBlockBegin(style);
    const size_t b = page.find(begin);
    if (b == std::string::npos) return std::nullopt;
    size_t from = page.find('\n', b);
    if (from == std::string::npos) return std::nullopt;
    ++from;
    const size_t to = page.find(kGeneratedBlockEnd, from);
    if (to == std::string::npos) return std::nullopt;
    return std::make_pair(from, to);
}
} // namespace

std::optional<std::string> generatedBlock(const std::string& page, const std::string& style) {
    auto r = blockRange(page, style);
    if (!r) return std::nullopt;
    return page.substr(r->first, r->second - r->first);
}

std::optional<std::string> replaceGeneratedBlock(const std::string& page, const std::string& style,
                                                 const std::string& content) {
    auto r = blockRange(page, style);
    if (!r) return std::nullopt;
    return page.substr(0, r->first) + content + page.substr(r->second);
}

} // namespace easel
