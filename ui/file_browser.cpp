#include "file_browser.h"

#include "item_rects.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace easel::ui {
namespace fs = std::filesystem;

void FileBrowser::open(const std::string& title, const std::string& startDir,
                       std::vector<std::string> extensions, bool saving, const std::string& defaultName) {
    title_ = title;
    std::error_code ec;
    if (!go(startDir.empty() ? "." : startDir)) go(fs::current_path(ec).string());
    extensions_ = std::move(extensions);
    saving_ = saving;
    name_ = defaultName;
    error_.clear();
    visible_ = pendingOpen_ = true;
    refresh();
}

bool FileBrowser::go(const std::string& folder) {
    std::error_code ec;
    fs::path p = fs::absolute(fs::path(folder), ec).lexically_normal();
    std::string clean = p.string();
    while (clean.size() > 1 && clean.back() == '/') clean.pop_back(); // "/a/b/" -> "/a/b"
    if (ec || !fs::is_directory(clean, ec)) {
        error_ = folder + ": not a folder";
        return false;
    }
    dir_ = clean;
    pathField_ = dir_;
    error_.clear();
    refresh();
    return true;
}

void FileBrowser::refresh() {
    entries_.clear();
    std::error_code ec;
    for (fs::directory_iterator it(dir_, fs::directory_options::skip_permission_denied, ec), end;
         !ec && it != end; it.increment(ec)) {
        std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        bool folder = it->is_directory(ec);
        std::string ext = it->path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        if (!folder && !extensions_.empty() &&
            std::find(extensions_.begin(), extensions_.end(), ext) == extensions_.end())
            continue;
        entries_.emplace_back(name, folder);
    }
    std::sort(entries_.begin(), entries_.end(), [](const auto& a, const auto& b) {
        return a.second != b.second ? a.second > b.second : a.first < b.first;
    });
    if (ec) error_ = dir_ + ": " + ec.message();
}

std::optional<std::string> FileBrowser::draw() {
    if (!visible_) return std::nullopt;
    if (pendingOpen_) {
        ImGui::OpenPopup(title_.c_str());
        pendingOpen_ = false;
    }
    std::optional<std::string> chosen;
    ImGui::SetNextWindowSize(ImVec2(560, 420), ImGuiCond_Appearing);
    if (ImGui::BeginPopupModal(title_.c_str(), &visible_)) {
        char path[1024];
        std::snprintf(path, sizeof path, "%s", pathField_.c_str());
        ImGui::SetNextItemWidth(-60);
        const bool entered =
            ImGui::InputText("##path", path, sizeof path, ImGuiInputTextFlags_EnterReturnsTrue);
        pathField_ = path;
        if (entered) go(pathField_);
        ImGui::SameLine();
        if (ImGui::Button("Up")) go(fs::path(dir_).parent_path().string());
        ImGui::TextDisabled("filter:");
        for (const auto& e : extensions_) {
            ImGui::SameLine();
            ImGui::TextDisabled("%s", e.c_str());
        }
        ImGui::BeginChild("bookmarks", ImVec2(140, -60), true);
        std::error_code ec;
        for (const auto& [label, folder] : bookmarks_) {
            if (folder.empty() || !fs::is_directory(folder, ec)) continue;
            if (ImGui::Selectable(label.c_str(), fs::path(folder).lexically_normal() == fs::path(dir_)))
                go(folder);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", folder.c_str());
        }
        ImGui::EndChild();
        ImGui::SameLine();
        ImGui::BeginChild("entries", ImVec2(0, -60), true);
        std::string enter;
        for (const auto& [name, folder] : entries_) {
            std::string label = folder ? "[" + name + "]" : name;
            const bool clicked = ImGui::Selectable(label.c_str(), !folder && name == name_,
                                                   ImGuiSelectableFlags_AllowDoubleClick);
            noteItem("file/" + label);
            if (clicked) {
                if (folder) {
                    enter = (fs::path(dir_) / name).string();
                    break;
                }
                name_ = name;
                if (ImGui::IsMouseDoubleClicked(0) && !saving_) chosen = (fs::path(dir_) / name_).string();
            }
        }
        ImGui::EndChild();
        if (!enter.empty()) go(enter);
        char buf[512];
        std::strncpy(buf, name_.c_str(), sizeof buf - 1);
        buf[sizeof buf - 1] = '\0';
        if (ImGui::IsWindowAppearing() && saving_) ImGui::SetKeyboardFocusHere(); // type a name at once
        // Enter confirms, in the name field or anywhere in the dialog but the path field (which goes there).
        bool confirm = ImGui::InputText("File name", buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue);
        name_ = buf;
        noteItem("file/name");
        if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", error_.c_str());
        confirm |= ImGui::Button(saving_ ? "Save" : "Open");
        noteItem("file/confirm");
        confirm |= !entered && !ImGui::IsAnyItemActive() &&
                   (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
                    ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter)));
        if (confirm && !name_.empty()) {
            // A typed absolute path is taken as it is; a name is in the folder shown.
            fs::path typed(name_);
            chosen = (typed.is_absolute() ? typed : fs::path(dir_) / typed).lexically_normal().string();
        }
        ImGui::SameLine();
        const bool cancel = ImGui::Button("Cancel");
        noteItem("file/cancel");
        if (cancel || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) visible_ = false;
        if (chosen) visible_ = false;
        if (!visible_) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    return chosen;
}

} // namespace easel::ui
