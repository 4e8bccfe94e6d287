#include "style/decl_builders.h"

#include <algorithm>
#include <stdexcept>

namespace easel::decl {

ParamDecl number(std::string name, std::string label, double def, double hardMin, double hardMax,
                 double softMin, double softMax, std::string unit, bool scales, std::string group) {
    ParamDecl d = floatParam(std::move(name), std::move(label), def, hardMin, hardMax, softMin, softMax,
                             std::move(unit), std::move(group));
    d.scalesWithRenderScale = scales;
    return d;
}

ParamDecl integer(std::string name, std::string label, double def, double lo, double hi, std::string unit,
                  bool scales, std::string group) {
    ParamDecl d = number(std::move(name), std::move(label), def, lo, hi, lo, hi, std::move(unit), scales,
                         std::move(group));
    d.type = ParamType::Int;
    return d;
}

PassDecl pass(std::string name, std::string label, std::string shader, std::vector<std::string> inputs,
              std::vector<std::string> outputs, std::vector<std::string> defines, std::string enabledBy) {
    PassDecl p;
    p.name = std::move(name);
    p.label = std::move(label);
    p.kind = PassKind::Fullscreen;
    p.shader = std::move(shader);
    p.inputs = std::move(inputs);
    p.outputs = std::move(outputs);
    p.defines = std::move(defines);
    p.enabledBy = std::move(enabledBy);
    return p;
}

PassDecl withControls(PassDecl p, std::vector<ControlChannel> controls,
                      std::vector<ControlChannel> skipUnless) {
    p.controls = std::move(controls);
    p.skipUnless = std::move(skipUnless);
    return p;
}

void markUnbounded(std::vector<TargetDecl>& targets, const std::vector<std::string>& names) {
    for (auto& t : targets)
        if (std::find(names.begin(), names.end(), t.name) != names.end()) t.unbounded = true;
}

void markKind(std::vector<TargetDecl>& targets, const std::vector<std::string>& names, TargetKind kind) {
    for (const auto& n : names) {
        auto t =
            std::find_if(targets.begin(), targets.end(), [&](const TargetDecl& d) { return d.name == n; });
        if (t == targets.end()) throw std::logic_error("markKind: no target '" + n + "' in the declaration");
        t->kind = kind;
    }
}

ParamDecl costKnob(ParamDecl d, std::vector<double> ladder) {
    d.ladder = std::move(ladder);
    return d;
}

} // namespace easel::decl
