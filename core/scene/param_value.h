#pragma once
// The values the scene stores for declared parameters (style globals, framework settings, material
// attributes). Declarations, which give them names, ranges and meaning, live above in style/param.h.
#include <glm/glm.hpp>

#include <map>
#include <string>
#include <variant>

namespace easel {

// Numbers (Float, Int) are double; Color is linear RGB; Enum holds the option's name; String is free text
// (a file path, for example).
using ParamValue = std::variant<double, bool, glm::vec3, std::string>;

// Values by parameter name; a name absent from the map takes its declared default.
using ParamValues = std::map<std::string, ParamValue>;

} // namespace easel
