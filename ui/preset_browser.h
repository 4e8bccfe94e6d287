#pragma once
// The style preset browser: thumbnails in a grid, filter by name and style, apply (one undo step), save the
// current look as a new preset (overwrite asks first), rename, delete, re-render a thumbnail.
#include "edit/editor.h"
#include "io/preset/preset_file.h"

#include <imgui.h>

#include <functional>
#include <string>

namespace easel {

struct PresetBrowserHooks {
    // The thumbnail image as an ImGui texture (0 when none is loaded); the app caches and uploads it.
    std::function<ImTextureID(const std::string& pngPath)> thumbnail;
    // Renders a thumbnail of `preset` to `pngPath` (the app renders with its renderer).
    std::function<void(const StylePreset& preset, const std::string& pngPath)> renderThumbnail;
};

class PresetBrowser {
  public:
    // Saves go to `userFolder`; `shippedFolder`'s presets are listed read-only beside them.
    PresetBrowser(std::string userFolder, std::string shippedFolder)
        : library_(std::move(userFolder), PresetType::Style, std::move(shippedFolder)) {}
    void draw(Editor& editor, const PresetBrowserHooks& hooks);
    PresetLibrary& library() { return library_; }

  private:
    PresetLibrary library_;
    char filter_[64] = "";
    int styleFilter_ = 0; // 0 = all styles
    char newName_[64] = "";
    char renameTo_[64] = "";
    std::string selected_, message_, pendingOverwrite_;
};

} // namespace easel
