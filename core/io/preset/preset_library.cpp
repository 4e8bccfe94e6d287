// The preset library: thumbnails, ids, the shipped and user folders, and PresetLibrary.
#include "io/preset/preset_file.h"
#include "io/preset/preset_json.h"

#include "io/files.h"
#include "style/material_decl.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace easel {
namespace fs = std::filesystem;
using namespace presetio;

namespace {
// The extensions of the files a save writes beside a preset (fileForSave keeps the source's).
constexpr const char* kSavedImageExtensions[] = {".png", ".jpg",  ".jpeg", ".exr",
                                                 ".tif", ".tiff", ".bmp",  ".tga"};
} // namespace

std::string presetThumbnailPath(const std::string& presetPath) {
    fs::path p(presetPath);
    p.replace_extension(".png");
    return p.string();
}

std::string presetIdForName(const std::string& name) {
    std::string id;
    for (unsigned char c : name) {
        if (std::isalnum(c) && c < 0x80)
            id += static_cast<char>(std::tolower(c));
        else if (c == '_')
            id += '_';
        else if (!id.empty() && id.back() != '-')
            id += '-';
    }
    while (!id.empty() && id.back() == '-') id.pop_back();
    return id;
}

std::string shippedPresetFolder(PresetType type) {
    return (fs::path(EASEL_SOURCE_DIR) / "presets" / (type == PresetType::Style ? "styles" : "materials"))
        .string();
}

PresetLibrary::PresetLibrary(std::string folder, PresetType type, std::string readOnlyFolder)
    : folder_(std::move(folder)), readOnlyFolder_(std::move(readOnlyFolder)), type_(type) {
    refresh();
}

std::string userPresetFolder(PresetType type) {
    const char* xdg = std::getenv("XDG_DATA_HOME");
    const char* home = std::getenv("HOME");
    fs::path base = xdg && *xdg ? fs::path(xdg) : fs::path(home && *home ? home : "/tmp") / ".local/share";
    return (base / "easel" / "presets" / (type == PresetType::Style ? "styles" : "materials")).string();
}

void PresetLibrary::refresh() {
    entries_.clear();
    if (!readOnlyFolder_.empty() && readOnlyFolder_ != folder_) scan(readOnlyFolder_, true);
    scan(folder_, false);
    std::sort(entries_.begin(), entries_.end(), [](const PresetEntry& a, const PresetEntry& b) {
        std::string la = lower(a.name), lb = lower(b.name);
        return la != lb ? la < lb : a.id < b.id;
    });
}

void PresetLibrary::scan(const std::string& folder, bool readOnly) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return;
    for (const auto& f : fs::directory_iterator(folder, ec)) {
        const fs::path& p = f.path();
        if (!f.is_regular_file(ec) || p.extension() != ".json" || p.filename().string().front() == '.')
            continue;
        PresetEntry e;
        e.id = p.stem().string();
        e.path = p.string();
        e.readOnly = readOnly;
        e.thumbnail = presetThumbnailPath(e.path);
        e.hasThumbnail = fs::is_regular_file(e.thumbnail, ec);
        e.name = e.id;
        if (type_ == PresetType::Style) {
            auto r = loadStylePreset(e.path);
            if (r.ok()) {
                e.name = r.preset->name;
                e.style = r.preset->style;
            }
            e.error = r.error;
            e.warnings = r.warnings.size();
        } else {
            auto r = loadMaterialPreset(e.path);
            if (r.ok()) {
                e.name = r.preset->name;
                e.style = materialKindName(r.preset->kind);
            }
            e.error = r.error;
            e.warnings = r.warnings.size();
        }
        std::erase_if(entries_, [&](const PresetEntry& x) { return x.id == e.id; }); // the user's copy wins
        entries_.push_back(std::move(e));
    }
}

std::vector<PresetEntry> PresetLibrary::filter(const std::string& nameContains,
                                               const std::string& style) const {
    std::vector<PresetEntry> out;
    const std::string needle = lower(nameContains);
    for (const auto& e : entries_) {
        if (!style.empty() && e.style != style) continue;
        if (!needle.empty() && lower(e.name).find(needle) == std::string::npos) continue;
        out.push_back(e);
    }
    return out;
}

const PresetEntry* PresetLibrary::find(const std::string& id) const {
    for (const auto& e : entries_)
        if (e.id == id) return &e;
    return nullptr;
}

std::string PresetLibrary::pathFor(const std::string& id) const {
    return (fs::path(folder_) / (id + ".json")).string();
}

PresetLoad<StylePreset> PresetLibrary::loadStyle(const std::string& id) const {
    const PresetEntry* e = find(id);
    return loadStylePreset(e ? e->path : pathFor(id));
}

PresetLoad<MaterialPreset> PresetLibrary::loadMaterial(const std::string& id) const {
    const PresetEntry* e = find(id);
    return loadMaterialPreset(e ? e->path : pathFor(id));
}

namespace {
template <class Save>
PresetResult saveInto(PresetLibrary& lib, const std::string& name, bool overwrite, Save save) {
    PresetResult res;
    const std::string id = presetIdForName(name);
    if (id.empty()) {
        res.status = PresetStatus::InvalidName;
        res.message = "preset name '" + name + "' has no letters or digits";
        return res;
    }
    res.path = lib.pathFor(id);
    std::error_code ec;
    if (fs::exists(res.path, ec) && !overwrite) {
        res.status = PresetStatus::Exists;
        res.message = res.path + ": a preset with this name exists; overwrite it?";
        return res;
    }
    if (const PresetEntry* shipped = lib.find(id); shipped && shipped->readOnly && !overwrite) {
        res.status = PresetStatus::Exists;
        res.message = shipped->name + " is a shipped preset; save your own version in its place?";
        return res;
    }
    try {
        fs::create_directories(lib.folder());
        save(res.path);
    } catch (const std::exception& e) {
        res.status = PresetStatus::Failed;
        res.message = e.what();
    }
    lib.refresh();
    return res;
}
} // namespace

PresetResult PresetLibrary::save(const StylePreset& preset, bool overwrite) {
    if (type_ != PresetType::Style)
        return {PresetStatus::Failed, "",
                folder_ + ": this library holds material presets, not style presets"};
    return saveInto(*this, preset.name, overwrite, [&](const std::string& p) { saveStylePreset(preset, p); });
}

PresetResult PresetLibrary::save(const MaterialPreset& preset, bool overwrite) {
    if (type_ != PresetType::Material)
        return {PresetStatus::Failed, "",
                folder_ + ": this library holds style presets, not material presets"};
    return saveInto(*this, preset.name, overwrite,
                    [&](const std::string& p) { saveMaterialPreset(preset, p); });
}

PresetResult PresetLibrary::rename(const std::string& id, const std::string& newName, bool overwrite) {
    if (const PresetEntry* e = find(id); e && e->readOnly)
        return {PresetStatus::ReadOnly, e->path,
                e->name + " is shipped with Easel and read-only: save a copy under another name"};
    PresetResult res;
    const std::string from = pathFor(id);
    std::error_code ec;
    if (!fs::is_regular_file(from, ec)) return {PresetStatus::NotFound, from, from + ": no such preset"};
    const std::string newId = presetIdForName(newName);
    if (newId.empty())
        return {PresetStatus::InvalidName, "", "preset name '" + newName + "' has no letters or digits"};
    res.path = pathFor(newId);
    if (newId != id && fs::exists(res.path, ec) && !overwrite)
        return {PresetStatus::Exists, res.path, res.path + ": a preset with this name exists; overwrite it?"};
    try {
        std::string text;
        if (auto problem = readPresetText(from, text)) throw std::runtime_error(*problem + "; cannot rename");
        ojson root;
        if (auto problem = parseOrderedJson(text, root))
            throw std::runtime_error(from + ": " + *problem + "; cannot rename");
        if (!root.is_object()) throw std::runtime_error(from + ": not a preset object; cannot rename");
        root["name"] = newName;
        writeTextFileAtomically(res.path, root.dump(2) + "\n");
        if (newId != id) {
            fs::remove(from, ec);
            const std::string thumb = presetThumbnailPath(from);
            if (fs::is_regular_file(thumb, ec)) fs::rename(thumb, presetThumbnailPath(res.path));
        }
    } catch (const std::exception& e) {
        res.status = PresetStatus::Failed;
        res.message = e.what();
    }
    refresh();
    return res;
}

PresetResult PresetLibrary::remove(const std::string& id) {
    if (const PresetEntry* e = find(id); e && e->readOnly)
        return {PresetStatus::ReadOnly, e->path, e->name + " is shipped with Easel and read-only"};
    const std::string path = pathFor(id);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return {PresetStatus::NotFound, path, path + ": no such preset"};
    // Files this preset wrote itself beside it: "<id>-<slot>.*" (a material's textures, a style's paper).
    const std::vector<std::string> slots =
        type_ == PresetType::Material ? std::vector<std::string>{"albedo", "normal", "specular", "cookie"}
                                      : std::vector<std::string>{"substrate"};
    for (const auto& slot : slots)
        for (const char* ext : kSavedImageExtensions)
            fs::remove(fs::path(folder_) / (id + "-" + slot + ext), ec);
    fs::remove(presetThumbnailPath(path), ec);
    PresetResult res{PresetStatus::Ok, path, ""};
    if (!fs::remove(path, ec) || ec) {
        res.status = PresetStatus::Failed;
        res.message = path + ": cannot delete (" + ec.message() + ")";
    }
    refresh();
    return res;
}

} // namespace easel
