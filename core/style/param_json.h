#pragma once
// Declared parameter values in JSON, one rule for presets and EASEL_stylization: Float and Int are JSON
// numbers (Int written as an integer), Bool is true/false, Color is [r, g, b], Enum and String are strings.
#include "style/param.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace easel {

nlohmann::json paramToJson(const ParamDecl& decl, const ParamValue& value);

// Outcome of reading one value: `value` is set unless `error` is; `warning` describes a value that was
// brought into range (clamped, rounded) or replaced by the default (an Enum option that does not exist).
struct ParamReadResult {
    ParamValue value;
    std::optional<std::string>
        error; // wrong JSON type or non-finite number: "expected a number, found a string"
    std::optional<std::string> warning; // "5000 is outside 1..40; clamped to 40"
};

// Reads a JSON value for `decl`, coerced and clamped by validateParam. Messages do not name the file or the
// field; the caller prefixes them.
ParamReadResult paramFromJson(const ParamDecl& decl, const nlohmann::json& j);

// "a string", "a number", "an array", ... for error messages.
std::string jsonTypeName(const nlohmann::json& j);

} // namespace easel
