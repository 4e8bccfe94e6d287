#pragma once
// Internal to the glTF importer and exporter: the extensions Easel does not interpret, kept so that a load
// and a save leave them as they were (scene/kept_extensions.h; docs/file-format.md, "Other extensions").
//
// The rule for references inside a kept extension: Easel writes materials, textures, nodes, cameras and
// skins in the file's order, one for one (a texture only a kept extension uses included), so an index in a
// kept extension names the same object after a save and is not rewritten. A texture reference in one
// (`{"index": i}` under a key ending in "Texture", as every KHR_materials_* extension writes them) must name
// an existing texture, or the extension is not kept. Accessors, buffer views, buffers, images and samplers
// are rewritten on save, so an extension that names them (a texture's `source` in KHR_texture_basisu or
// EXT_texture_webp, EXT_mesh_gpu_instancing's accessors) is not kept, with a warning naming it.
#include "scene/kept_extensions.h"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace easel::gltfext {

// Required extensions Easel accepts although it does not interpret them: PBR shading that Easel's painterly
// materials replace anyway. They are kept, and required again by the saved file.
bool acceptedWhenRequired(const std::string& name);

// Keeps the extensions of one object after another, remembering the names it kept.
class ExtensionKeeper {
  public:
    // `textureCount`: the textures of the file; `warnings` gets one line per extension not kept.
    ExtensionKeeper(size_t textureCount, std::vector<std::string>& warnings)
        : textureCount_(textureCount), warnings_(warnings) {}

    // The members of `object["extensions"]` to keep, as compact JSON text ("" for none): all but the
    // `consumed` ones (read by Easel itself) and those that cannot survive a save (see above), which get a
    // warning that starts with `ptr` (the object's JSON pointer) and names the extension.
    KeptExtensions keep(const nlohmann::json& object, const std::string& ptr,
                        std::initializer_list<std::string_view> consumed = {});

    // The names of the extensions kept so far.
    const std::set<std::string>& names() const { return names_; }

  private:
    size_t textureCount_;
    std::vector<std::string>& warnings_;
    std::set<std::string> names_;
};

// Merges `kept` into `object["extensions"]`; a member the exporter wrote itself stays. A member whose
// texture reference no longer names one of the `textureCount` textures is left out.
void restore(nlohmann::json& object, const KeptExtensions& kept, size_t textureCount);

// Every name used as a member of an `extensions` object anywhere in `doc` (for extensionsUsed).
void collectNames(const nlohmann::json& doc, std::set<std::string>& names);

// Warnings for the extensions of objects Easel rewrites rather than keeps (accessors, buffer views,
// buffers, images, samplers, animations, the asset, lights), one per collection and name, and for names in
// extensionsUsed that appear nowhere it keeps them. `kept` are the names of every kept extension.
void warnDropped(const nlohmann::json& doc, const std::set<std::string>& kept,
                 std::initializer_list<std::string_view> interpreted, std::vector<std::string>& warnings);

} // namespace easel::gltfext
