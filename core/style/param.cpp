#include "style/param.h"

#include <stdexcept>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace easel {

const ParamDecl* ParamSet::find(const std::string& name) const {
    for (const auto& d : decls_)
        if (d.name == name) return &d;
    return nullptr;
}

void ParamSet::describe(const std::string& name, std::string text) {
    for (auto& d : decls_)
        if (d.name == name) {
            d.description = std::move(text);
            return;
        }
    throw std::logic_error("describe: no parameter '" + name + "' is declared");
}

namespace {
ParamDecl baseDecl(std::string name, std::string label, ParamType type, ParamValue def, std::string group) {
    ParamDecl d;
    d.name = std::move(name);
    d.label = std::move(label);
    d.type = type;
    d.defaultValue = std::move(def);
    d.group = std::move(group);
    return d;
}
} // namespace

ParamDecl floatParam(std::string name, std::string label, double def, double hardMin, double hardMax,
                     double softMin, double softMax, std::string unit, std::string group) {
    ParamDecl d = baseDecl(std::move(name), std::move(label), ParamType::Float, def, std::move(group));
    d.hardMin = hardMin;
    d.hardMax = hardMax;
    d.softMin = softMin;
    d.softMax = softMax;
    d.unit = std::move(unit);
    return d;
}

ParamDecl boolParam(std::string name, std::string label, bool def, std::string group) {
    return baseDecl(std::move(name), std::move(label), ParamType::Bool, def, std::move(group));
}

ParamDecl colorParam(std::string name, std::string label, glm::vec3 def, std::string group) {
    ParamDecl d = baseDecl(std::move(name), std::move(label), ParamType::Color, def, std::move(group));
    d.hardMin = d.softMin = 0.0;
    d.hardMax = d.softMax = 1.0;
    return d;
}

ParamDecl enumParam(std::string name, std::string label, std::vector<std::string> options, std::string def,
                    std::string group) {
    ParamDecl d =
        baseDecl(std::move(name), std::move(label), ParamType::Enum, std::move(def), std::move(group));
    d.options = std::move(options);
    return d;
}

ParamDecl stringParam(std::string name, std::string label, std::string def, std::string group) {
    return baseDecl(std::move(name), std::move(label), ParamType::String, std::move(def), std::move(group));
}

namespace {
const ParamValue* lookup(const ParamValues& values, const ParamDecl& decl) {
    auto it = values.find(decl.name);
    return it == values.end() ? nullptr : &it->second;
}
} // namespace

double paramNumber(const ParamValues& values, const ParamDecl& decl) {
    const ParamValue* v = lookup(values, decl);
    if (v && std::holds_alternative<double>(*v)) return std::get<double>(*v);
    if (std::holds_alternative<double>(decl.defaultValue)) return std::get<double>(decl.defaultValue);
    return 0.0;
}

bool paramBool(const ParamValues& values, const ParamDecl& decl) {
    const ParamValue* v = lookup(values, decl);
    if (v && std::holds_alternative<bool>(*v)) return std::get<bool>(*v);
    return std::holds_alternative<bool>(decl.defaultValue) && std::get<bool>(decl.defaultValue);
}

glm::vec3 paramColor(const ParamValues& values, const ParamDecl& decl) {
    const ParamValue* v = lookup(values, decl);
    if (v && std::holds_alternative<glm::vec3>(*v)) return std::get<glm::vec3>(*v);
    if (std::holds_alternative<glm::vec3>(decl.defaultValue)) return std::get<glm::vec3>(decl.defaultValue);
    return glm::vec3(0.0f);
}

std::string paramEnum(const ParamValues& values, const ParamDecl& decl) {
    const ParamValue* v = lookup(values, decl);
    if (v && std::holds_alternative<std::string>(*v)) return std::get<std::string>(*v);
    if (std::holds_alternative<std::string>(decl.defaultValue))
        return std::get<std::string>(decl.defaultValue);
    return decl.options.empty() ? std::string() : decl.options.front();
}

std::string paramString(const ParamValues& values, const ParamDecl& decl) {
    const ParamValue* v = lookup(values, decl);
    if (v && std::holds_alternative<std::string>(*v)) return std::get<std::string>(*v);
    return std::holds_alternative<std::string>(decl.defaultValue) ? std::get<std::string>(decl.defaultValue)
                                                                  : std::string();
}

std::optional<std::string> validateParam(const ParamDecl& decl, ParamValue& value, bool& clamped) {
    clamped = false;
    switch (decl.type) {
    case ParamType::Float:
    case ParamType::Int: {
        if (!std::holds_alternative<double>(value)) return "parameter '" + decl.name + "' expects a number";
        double& x = std::get<double>(value);
        if (!std::isfinite(x)) return "parameter '" + decl.name + "' is not a finite number";
        double y = std::clamp(x, decl.hardMin, decl.hardMax);
        if (decl.type == ParamType::Int) y = std::round(y);
        clamped = y != x;
        x = y;
        return std::nullopt;
    }
    case ParamType::Bool:
        if (!std::holds_alternative<bool>(value))
            return "parameter '" + decl.name + "' expects true or false";
        return std::nullopt;
    case ParamType::Color: {
        if (!std::holds_alternative<glm::vec3>(value))
            return "parameter '" + decl.name + "' expects a colour [r, g, b]";
        glm::vec3& c = std::get<glm::vec3>(value);
        for (int i = 0; i < 3; ++i) {
            if (!std::isfinite(c[i]))
                return "parameter '" + decl.name + "' has a non-finite colour component";
            float y = std::clamp(c[i], static_cast<float>(decl.hardMin), static_cast<float>(decl.hardMax));
            clamped = clamped || y != c[i];
            c[i] = y;
        }
        return std::nullopt;
    }
    case ParamType::Enum: {
        if (!std::holds_alternative<std::string>(value))
            return "parameter '" + decl.name + "' expects one of its option names";
        const auto& s = std::get<std::string>(value);
        if (std::find(decl.options.begin(), decl.options.end(), s) == decl.options.end())
            return "parameter '" + decl.name + "' has no option '" + s + "'";
        return std::nullopt;
    }
    case ParamType::String:
        if (!std::holds_alternative<std::string>(value))
            return "parameter '" + decl.name + "' expects a string";
        return std::nullopt;
    }
    return std::nullopt;
}

std::optional<std::string> parseParamText(const ParamDecl& decl, const std::string& text, ParamValue& out,
                                          bool& clamped) {
    auto number = [&](const std::string& t, double& x) {
        char* end = nullptr;
        x = std::strtod(t.c_str(), &end);
        return !t.empty() && end && *end == '\0';
    };
    switch (decl.type) {
    case ParamType::Float:
    case ParamType::Int: {
        double x = 0.0;
        if (!number(text, x)) return "parameter '" + decl.name + "' expects a number, got '" + text + "'";
        out = x;
        break;
    }
    case ParamType::Bool:
        if (text == "true" || text == "1" || text == "on")
            out = true;
        else if (text == "false" || text == "0" || text == "off")
            out = false;
        else
            return "parameter '" + decl.name + "' expects true or false, got '" + text + "'";
        break;
    case ParamType::Color: {
        glm::vec3 c(0.0f);
        size_t start = 0;
        for (int i = 0; i < 3; ++i) {
            size_t comma = text.find(',', start);
            if ((i < 2) != (comma != std::string::npos))
                return "parameter '" + decl.name + "' expects a colour r,g,b, got '" + text + "'";
            double x = 0.0;
            if (!number(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start),
                        x))
                return "parameter '" + decl.name + "' expects a colour r,g,b, got '" + text + "'";
            c[i] = static_cast<float>(x);
            start = comma + 1;
        }
        out = c;
        break;
    }
    case ParamType::Enum:
    case ParamType::String:
        out = text;
        break;
    }
    return validateParam(decl, out, clamped);
}

} // namespace easel
