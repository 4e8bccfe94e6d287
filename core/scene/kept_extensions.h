#pragma once
// glTF extensions Easel does not interpret, kept so that a load and a save do not lose them.
#include <string>

namespace easel {

// The `extensions` object of one glTF object (a material, node, mesh ...) less the extensions Easel reads
// itself, as compact JSON text: "" when there is none, else an object such as
// {"KHR_materials_clearcoat":{"clearcoatFactor":1.0}}. Opaque to the model; the glTF exporter merges it
// back into the object it writes (io/gltf/gltf_extensions.h, docs/file-format.md "Other extensions").
using KeptExtensions = std::string;

} // namespace easel
