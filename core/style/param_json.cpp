#include "style/param_json.h"

#include "scene/message.h"

#include <algorithm>
#include <limits>
#include <sstream>

namespace easel {
namespace {
std::string formatNumber(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
}

std::string formatValue(const ParamValue& v) {
    if (const double* d = std::get_if<double>(&v)) return formatNumber(*d);
    if (const glm::vec3* c = std::get_if<glm::vec3>(&v))
        return "[" + formatNumber(c->x) + ", " + formatNumber(c->y) + ", " + formatNumber(c->z) + "]";
    if (const bool* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
    return "'" + quoteExcerpt(std::get<std::string>(v)) + "'";
}

const char* expected(ParamType t) {
    switch (t) {
    case ParamType::Float:
    case ParamType::Int:
        return "a number";
    case ParamType::Bool:
        return "true or false";
    case ParamType::Color:
        return "a colour [r, g, b]";
    case ParamType::Enum:
        return "an option name (string)";
    case ParamType::String:
        return "a string";
    }
    return "a value";
}
} // namespace

std::string jsonTypeName(const nlohmann::json& j) {
    switch (j.type()) {
    case nlohmann::json::value_t::null:
        return "null";
    case nlohmann::json::value_t::object:
        return "an object";
    case nlohmann::json::value_t::array:
        return "an array";
    case nlohmann::json::value_t::string:
        return "a string";
    case nlohmann::json::value_t::boolean:
        return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
        return "a number";
    default:
        return "an unsupported value";
    }
}

nlohmann::json paramToJson(const ParamDecl& decl, const ParamValue& value) {
    switch (decl.type) {
    case ParamType::Float:
        return std::holds_alternative<double>(value) ? std::get<double>(value) : 0.0;
    case ParamType::Int:
        return static_cast<long long>(std::holds_alternative<double>(value) ? std::get<double>(value) : 0.0);
    case ParamType::Bool:
        return std::holds_alternative<bool>(value) && std::get<bool>(value);
    case ParamType::Color: {
        glm::vec3 c = std::holds_alternative<glm::vec3>(value) ? std::get<glm::vec3>(value) : glm::vec3(0.0f);
        return nlohmann::json::array({c.x, c.y, c.z});
    }
    case ParamType::Enum:
    case ParamType::String:
        return std::holds_alternative<std::string>(value) ? std::get<std::string>(value) : std::string();
    }
    return nullptr;
}

ParamReadResult paramFromJson(const ParamDecl& decl, const nlohmann::json& j) {
    ParamReadResult r;
    auto wrongType = [&] {
        r.error = std::string("expected ") + expected(decl.type) + ", found " + jsonTypeName(j);
        return r;
    };
    std::string colorShown; // a colour as written
    switch (decl.type) {
    case ParamType::Float:
    case ParamType::Int:
        if (!j.is_number()) return wrongType();
        r.value = j.get<double>();
        break;
    case ParamType::Bool:
        if (!j.is_boolean()) return wrongType();
        r.value = j.get<bool>();
        break;
    case ParamType::Color: {
        if (!j.is_array() || j.size() != 3) return wrongType();
        // Read as doubles: a component beyond a float's range (1e300) is clamped like any other instead of
        // becoming infinite, and the warning shows it as written.
        glm::vec3 c;
        for (int i = 0; i < 3; ++i) {
            if (!j[static_cast<size_t>(i)].is_number()) return wrongType();
            const double x = j[static_cast<size_t>(i)].get<double>();
            constexpr double kMax = std::numeric_limits<float>::max();
            c[i] = static_cast<float>(std::clamp(x, -kMax, kMax));
            colorShown += (i ? ", " : "[") + formatNumber(x);
        }
        colorShown += "]";
        r.value = c;
        break;
    }
    case ParamType::Enum:
    case ParamType::String:
        if (!j.is_string()) return wrongType();
        r.value = j.get<std::string>();
        break;
    }
    const ParamValue original = r.value;
    bool clamped = false;
    if (auto err = validateParam(decl, r.value, clamped)) {
        if (decl.type == ParamType::Enum) {
            std::string options;
            for (const auto& o : decl.options) options += (options.empty() ? "" : ", ") + o;
            r.warning = "'" + quoteExcerpt(std::get<std::string>(original)) + "' is not an option (" +
                        options + "); using the default '" + std::get<std::string>(decl.defaultValue) + "'";
            r.value = decl.defaultValue;
            return r;
        }
        r.error = *err;
        return r;
    }
    if (clamped) {
        if (decl.type == ParamType::Color)
            r.warning = colorShown + " is outside " + formatNumber(decl.hardMin) + ".." +
                        formatNumber(decl.hardMax) + "; clamped to " + formatValue(r.value);
        else if (std::get<double>(original) >= decl.hardMin && std::get<double>(original) <= decl.hardMax)
            r.warning = formatValue(original) + " is not a whole number; rounded to " + formatValue(r.value);
        else
            r.warning = formatValue(original) + " is outside " + formatNumber(decl.hardMin) + ".." +
                        formatNumber(decl.hardMax) + "; clamped to " + formatValue(r.value);
    }
    return r;
}

} // namespace easel
