#pragma once
// What the parts of the Python module share: the scene object Python holds (a scene with its Editor, so
// that every edit goes through the editor's commands and history), the exceptions and warnings of
// easel._errors, and conversions of declared values.
#include "edit/editor.h"
#include "style/param.h"

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

namespace easel::py {

namespace pyb = pybind11;

// A scene opened in Python: the model and its editor. Node, material and parameter objects hold a shared
// pointer to it and an index, so they stay valid while Python holds them (an index that no longer exists
// raises).
struct PyScene {
    PyScene(Scene s, std::string p)
        : scene(std::make_unique<Scene>(std::move(s))), editor(std::make_unique<Editor>(*scene)),
          path(std::move(p)) {}
    std::unique_ptr<Scene> scene;
    std::unique_ptr<Editor> editor;
    std::string path;           // the file it came from or was last saved to; empty for the demo
    uint64_t savedRevision = 0; // history revision at open or save
};
using ScenePtr = std::shared_ptr<PyScene>;

// ---- errors (easel._errors) ----
// easel.Error (RuntimeError): any failure, with the one-line reason the command line prints.
[[noreturn]] void fail(const std::string& message);
// easel.UnknownNameError (Error, KeyError): an unknown parameter, node, material, channel, style, preset or
// target.
[[noreturn]] void failName(const std::string& message);
// easel.WrongTypeError (Error, TypeError): a value of the wrong type for its declaration.
[[noreturn]] void failType(const std::string& message);
// easel.BadValueError (Error, ValueError): a value of the right type that cannot be used (not finite, no
// such option, out of a range that is not clamped).
[[noreturn]] void failValue(const std::string& message);
// easel.ClampWarning (a value was brought into its declared range) or easel.EaselWarning (anything else
// the command line prints as a warning). Raises when the warnings filter turns it into an error.
void warn(const std::string& message, bool clamped = false);
// Raises easel.Error with the message of a failed edit.
void check(const EditError& e);

// ---- declared values ----
// A Python value as the declaration's kind of value: bool, number, str or three numbers. Raises
// WrongTypeError naming the parameter when it cannot be one.
ParamValue toParamValue(const ParamDecl& decl, const pyb::handle& value);
// A value as Python sees it: int for Int parameters, float, bool, str, or an (r, g, b) tuple.
pyb::object fromParamValue(const ParamDecl& decl, const ParamValue& value);
// Validates like the editor does and raises the matching exception (WrongTypeError or BadValueError).
void checkParamValue(const ParamDecl& decl, ParamValue value);
// name, label, type, default, min, max, soft_min, soft_max, unit, options, group, description,
// scales_with_render_scale.
pyb::dict paramInfo(const ParamDecl& decl);

// ---- lookups ----
int findNode(const Scene& scene, const std::string& name); // node name, else mesh name; raises
int findMaterial(const Scene& scene, const pyb::handle& nameOrIndex);
ControlChannel parseChannel(const std::string& name);
std::string knownStyles();

void bindScene(pyb::module_& m);

} // namespace easel::py
