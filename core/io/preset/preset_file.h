#pragma once
// Style preset and material preset files (style/preset.h says what they hold): JSON read and written from
// the declarations (style.h, material_decl.h), so every declared value has a place in the file. Schemas and
// rules: docs/presets.md.
//
// Loading rules (both kinds):
//   - a file is read in time linear in its size, under the limits of preset_limits.h (at most
//     kMaxPresetFileBytes: a larger one is refused with "<file>: the file is 5.2 MB; a preset is at most
//     1 MB");
//   - out-of-range values (clamped), fractional integers (rounded) and unknown option names (default used)
//     load, each with a warning "<file>: <field>: <problem>"; all unknown keys of a file make one warning
//     ("<file>: unknown keys ignored: author, params.fooBar"); at most kMaxPresetWarnings are kept, then
//     "<file>: ... and K more warnings";
//   - a file the preset names (a paper, a texture) is resolved against the preset's folder and used only
//     inside it or a trusted folder (io/files.h confinePath); another one warns, naming the file, the field
//     and the path, and is not used (procedural paper; the texture slot left unchanged);
//   - invalid JSON, a wrong type, a missing required field or an unknown style/kind are refused with one
//     error "<file>: <field>: <problem>"; nothing is returned, so nothing changes.
// Every message is one line of bounded length (scene/message.h). Saving is atomic (io/files.h): a failed
// save leaves the old file byte-identical; a file outside the preset's folder is copied beside it.
#include "io/preset/preset_limits.h"
#include "style/preset.h"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace easel {

// The outcome of reading a preset file.
template <class T> struct PresetLoad {
    std::optional<T> preset;           // empty when refused
    std::string error;                 // set when refused
    std::vector<std::string> warnings; // each names the file and the field
    bool ok() const { return preset.has_value(); }
};

// ---- Style preset files ----------------------------------------------------------------------------

PresetLoad<StylePreset> loadStylePreset(const std::string& path);
// The same from text; `source` names the text in messages, relative paths resolve against `baseDir`.
PresetLoad<StylePreset> parseStylePreset(const std::string& text, const std::string& source,
                                         const std::string& baseDir);
// Writes every declared value; a paper file outside the preset's folder is first copied beside it as
// "<preset stem>-substrate.<ext>". Throws std::runtime_error naming the file on failure.
void saveStylePreset(const StylePreset& preset, const std::string& path);
std::string stylePresetToJson(const StylePreset& preset, const std::string& baseDir);

// The outcome of loading a preset file and applying it in one step.
struct PresetApplyResult {
    bool ok = false;
    std::string error;                 // set when the file was refused; the target is unchanged
    std::vector<std::string> warnings; // load and apply warnings
};

// loadStylePreset + applyStylePreset: a refused file changes nothing.
PresetApplyResult applyStylePresetFile(const std::string& path, Stylization& stylization);

// ---- Material preset files -------------------------------------------------------------------------

PresetLoad<MaterialPreset> loadMaterialPreset(const std::string& path);
PresetLoad<MaterialPreset> parseMaterialPreset(const std::string& text, const std::string& source,
                                               const std::string& baseDir);
// Writes the preset; textures that only have encoded bytes are first written beside it as
// "<preset stem>-<slot>.png|jpg" (atomically), texture files outside the preset's folder copied beside it as
// "<preset stem>-<slot>.<ext>". Throws std::runtime_error naming the file on failure.
void saveMaterialPreset(const MaterialPreset& preset, const std::string& path);

// A material as a preset. Texture files are found as `textureBaseDir / Texture::uri` (the folder of the
// scene file); embedded textures (no uri) are carried as encoded bytes.
MaterialPreset materialPresetFromMaterial(const Material& material, const std::vector<Texture>& textures,
                                          const std::string& name, const std::string& textureBaseDir = "");

// Sets the material's kind, attributes (non-defaults only) and NoiseFX from the preset; for each texture
// slot the preset lists, loads the image into `textures` (reusing an entry with the same uri) and points
// the slot at it. The glTF core (name, base colour, other textures) is kept, so a preset applied to an
// imported, textured object keeps its texture. A texture that cannot be read leaves its slot unchanged,
// with a warning (returned).
std::vector<std::string> applyMaterialPreset(const MaterialPreset& preset, Material& material,
                                             std::vector<Texture>& textures);

// loadMaterialPreset + applyMaterialPreset: a refused file changes nothing.
PresetApplyResult applyMaterialPresetFile(const std::string& path, Material& material,
                                          std::vector<Texture>& textures);

// ---- Files and the library -------------------------------------------------------------------------

// "<preset>.png" beside "<preset>.json": the 100x100 thumbnail the app renders.
std::string presetThumbnailPath(const std::string& presetPath);
// The file stem for a display name: lower case, spaces and punctuation to '-', e.g. "Wet on wet" ->
// "wet-on-wet". Empty when the name has no letters or digits.
std::string presetIdForName(const std::string& name);

enum class PresetType { Style, Material };

// The shipped presets: <source>/presets/styles or <source>/presets/materials (read-only for the editor).
std::string shippedPresetFolder(PresetType type);
// The user's own presets: $XDG_DATA_HOME/easel/presets/styles|materials (default ~/.local/share/...).
std::string userPresetFolder(PresetType type);

struct PresetEntry {
    std::string id;        // file stem, e.g. "wet-on-wet"
    std::string name;      // display name from the file (the id when the file does not load)
    std::string path;      // the JSON file
    std::string thumbnail; // presetThumbnailPath(path), whether or not it exists yet
    bool hasThumbnail = false;
    std::string style;     // style presets: the style; material presets: "painterly" or "proxy"
    std::string error;     // non-empty when the file is refused
    size_t warnings = 0;   // number of load warnings
    bool readOnly = false; // from the read-only (shipped) folder: apply only, never renamed or deleted
};

enum class PresetStatus {
    Ok,
    Exists,      // the target file exists and overwrite was not asked for (ask the user, then pass overwrite)
    NotFound,    // no preset with that id
    InvalidName, // the name gives an empty id
    Failed,      // an I/O error; `message` says which file and why
    ReadOnly,    // a shipped preset: it cannot be renamed or deleted (save a copy under another name)
};

struct PresetResult {
    PresetStatus status = PresetStatus::Ok;
    std::string path;    // the file written, renamed to or deleted
    std::string message; // for anything but Ok
    bool ok() const { return status == PresetStatus::Ok; }
};

// A folder of presets of one type: listing, filtering, save with overwrite confirmation, rename, delete.
// With a `readOnlyFolder` (the shipped presets), its entries are listed too, marked readOnly; the writable
// `folder` (the user's) receives every save, and a user preset with the same id takes the shipped one's
// place.
class PresetLibrary {
  public:
    PresetLibrary(std::string folder, PresetType type, std::string readOnlyFolder = "");
    const std::string& folder() const { return folder_; }
    PresetType type() const { return type_; }

    // Rescans the folder (entries sorted by display name, case-insensitive). Creates nothing.
    void refresh();
    const std::vector<PresetEntry>& entries() const { return entries_; }
    // Entries whose display name contains `nameContains` (case-insensitive; "" = all) and whose style
    // (or kind) equals `style` ("" = any).
    std::vector<PresetEntry> filter(const std::string& nameContains, const std::string& style = "") const;
    const PresetEntry* find(const std::string& id) const;
    std::string pathFor(const std::string& id) const; // folder/<id>.json (where a save of `id` goes)

    PresetLoad<StylePreset> loadStyle(const std::string& id) const;
    PresetLoad<MaterialPreset> loadMaterial(const std::string& id) const;

    // Saves as folder/<presetIdForName(name)>.json; Exists unless `overwrite`. Creates the folder. Refreshes.
    PresetResult save(const StylePreset& preset, bool overwrite = false);
    PresetResult save(const MaterialPreset& preset, bool overwrite = false);
    // Sets the display name in the file and moves it (and its thumbnail) to the new id; Exists when
    // another preset has that id, unless `overwrite`. Unknown keys in the file are kept.
    PresetResult rename(const std::string& id, const std::string& newName, bool overwrite = false);
    // Deletes the JSON, its thumbnail and the files its saves wrote beside it ("<id>-<slot>.*": a material's
    // textures, a style's "<id>-substrate.*").
    PresetResult remove(const std::string& id);

  private:
    void scan(const std::string& folder, bool readOnly);
    std::string folder_, readOnlyFolder_;
    PresetType type_;
    std::vector<PresetEntry> entries_;
};

} // namespace easel
