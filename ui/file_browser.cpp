#include "file_browser.h"

#include <imgui.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

namespace easel::ui {
namespace fs = std::filesystem;

void FileBrowser::open(const std::string& title, const std::string& startDir,
                       std::vector<std::string> extensions, bool saving, const std::string& defaultName) {
    title_ = title;
    std::error_code ec;
    dir_ =
        fs::is_directory(startDir, ec) ? fs::absolute(startDir, ec).string() : fs::current_path(ec).string();
    extensions_ = std::move(extensions);
    saving_ = saving;
    name_ = defaultName;
    error_.clear();
    visible_ = pendingOpen_ = true;
    refresh();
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
        ImGui::TextWrapped("%s", dir_.c_str());
        if (ImGui::Button("Up")) {
            dir_ = fs::path(dir_).parent_path().string();
            refresh();
        }
        ImGui::SameLine();
        ImGui::TextDisabled("filter: ");
        for (const auto& e : extensions_) {
            ImGui::SameLine();
            ImGui::TextDisabled("%s", e.c_str());
        }
        ImGui::BeginChild("entries", ImVec2(0, -60), true);
        for (const auto& [name, folder] : entries_) {
            std::string label = folder ? "[" + name + "]" : name;
            if (ImGui::Selectable(label.c_str(), !folder && name == name_,
                                  ImGuiSelectableFlags_AllowDoubleClick)) {
                if (folder) {
                    dir_ = (fs::path(dir_) / name).string();
                    refresh();
                    break;
                }
                name_ = name;
                if (ImGui::IsMouseDoubleClicked(0) && !saving_) chosen = (fs::path(dir_) / name_).string();
            }
        }
        ImGui::EndChild();
        char buf[512];
        std::strncpy(buf, name_.c_str(), sizeof buf - 1);
        buf[sizeof buf - 1] = '\0';
        if (ImGui::InputText("File name", buf, sizeof buf)) name_ = buf;
        if (!error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", error_.c_str());
        if (ImGui::Button(saving_ ? "Save" : "Open") && !name_.empty())
            chosen = (fs::path(dir_) / name_).string();
        ImGui::SameLine();
        if (ImGui::Button("Cancel")) visible_ = false;
        if (chosen) visible_ = false;
        if (!visible_) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
    return chosen;
}

} // namespace easel::ui
