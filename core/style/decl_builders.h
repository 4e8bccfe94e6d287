#pragma once
// Short builders for style declarations (style.cpp and one file per style: watercolor.cpp, ...).
#include "style/style.h"

#include <string>
#include <vector>

namespace easel::decl {

// A Float parameter; `scales`: a pixel length that is multiplied by the render scale before it reaches the
// shaders.
ParamDecl number(std::string name, std::string label, double def, double hardMin, double hardMax,
                 double softMin, double softMax, std::string unit = "", bool scales = false,
                 std::string group = "");
// An Int parameter with equal hard and soft ranges.
ParamDecl integer(std::string name, std::string label, double def, double lo, double hi,
                  std::string unit = "", bool scales = false, std::string group = "");
// A full-screen pass.
PassDecl pass(std::string name, std::string label, std::string shader, std::vector<std::string> inputs,
              std::vector<std::string> outputs, std::vector<std::string> defines = {},
              std::string enabledBy = "");

// The control channels a pass computes effects for (PassDecl::controls), and those without which it
// changes nothing (PassDecl::skipUnless).
PassDecl withControls(PassDecl p, std::vector<ControlChannel> controls,
                      std::vector<ControlChannel> skipUnless = {});

// Marks the named targets as holding values outside 0..1 (TargetDecl::unbounded).
void markUnbounded(std::vector<TargetDecl>& targets, const std::vector<std::string>& names);
// Declares what the named targets hold (TargetDecl::kind).
void markKind(std::vector<TargetDecl>& targets, const std::vector<std::string>& names, TargetKind kind);
// Marks a parameter as a cost knob with the values the ladder measures (ParamDecl::ladder).
ParamDecl costKnob(ParamDecl d, std::vector<double> ladder);

} // namespace easel::decl
