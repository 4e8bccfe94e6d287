#pragma once
// Declared parameters: one mechanism for style globals, framework settings and material attributes.
// The parameter panel, presets, `--param` and the file format all read these declarations.
#include "scene/param_value.h"

#include <glm/glm.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace easel {

enum class ParamType { Float, Int, Bool, Color, Enum, String };

struct ParamDecl {
    std::string name;  // identifier used in files, scripts and --param, e.g. "bleedingRadius"
    std::string label; // UI label, e.g. "Bleeding radius"
    ParamType type = ParamType::Float;
    ParamValue defaultValue = 0.0;
    double hardMin = 0.0, hardMax = 1.0; // values are clamped to the hard range
    double softMin = 0.0, softMax = 1.0; // the slider's range; typing may go up to the hard range
    std::string unit;                    // "px", "deg", "" ...
    bool scalesWithRenderScale = false;  // measured in pixels: multiplied by the render scale
    std::vector<std::string> options;    // Enum only
    std::string group;                   // UI grouping, e.g. "Substrate"
    std::string description;             // what it does, in the artist's words (the panel's tooltip)
    // A cost knob (a kernel size, a tap count ...): the values `easel bench --ladder` measures, cheapest
    // first (within the hard range). Empty: not a cost knob.
    std::vector<double> ladder;
};

// A set of declarations with lookups; values absent from a ParamValues map take the declared default.
class ParamSet {
  public:
    ParamSet() = default;
    explicit ParamSet(std::vector<ParamDecl> decls) : decls_(std::move(decls)) {}
    const std::vector<ParamDecl>& decls() const { return decls_; }
    const ParamDecl* find(const std::string& name) const;
    void add(ParamDecl d) { decls_.push_back(std::move(d)); }
    // Sets the description of a declared parameter. Throws std::logic_error naming an undeclared one (a
    // declaration's typo is a programming error, caught by the tests that build every declaration).
    void describe(const std::string& name, std::string text);
    void describe(std::initializer_list<std::pair<const char*, const char*>> texts) {
        for (const auto& [n, t] : texts) describe(n, t);
    }

  private:
    std::vector<ParamDecl> decls_;
};

// Building declarations (the style, framework and material declarations all use these).
ParamDecl floatParam(std::string name, std::string label, double def, double hardMin, double hardMax,
                     double softMin, double softMax, std::string unit = "", std::string group = "");
ParamDecl boolParam(std::string name, std::string label, bool def, std::string group = "");
ParamDecl colorParam(std::string name, std::string label, glm::vec3 def, std::string group = "");
ParamDecl enumParam(std::string name, std::string label, std::vector<std::string> options, std::string def,
                    std::string group = "");
ParamDecl stringParam(std::string name, std::string label, std::string def, std::string group = "");

// Reading values with their declared defaults.
double paramNumber(const ParamValues& values, const ParamDecl& decl);
bool paramBool(const ParamValues& values, const ParamDecl& decl);
glm::vec3 paramColor(const ParamValues& values, const ParamDecl& decl);
std::string paramEnum(const ParamValues& values, const ParamDecl& decl);
std::string paramString(const ParamValues& values, const ParamDecl& decl);

// Coerces and clamps a value to a declaration. Returns an error message (naming the parameter and the
// problem) when the value's type does not fit; sets `clamped` when a number was brought into range.
std::optional<std::string> validateParam(const ParamDecl& decl, ParamValue& value, bool& clamped);

// Parses a value written as text (command line `--param NAME=VALUE`): numbers, true/false/1/0, colours as
// "r,g,b", option names. Then validates it as validateParam does. Returns an error message on failure.
std::optional<std::string> parseParamText(const ParamDecl& decl, const std::string& text, ParamValue& out,
                                          bool& clamped);

} // namespace easel
