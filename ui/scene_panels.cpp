#include "item_rects.h"
#include "panels.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cstring>

namespace easel::ui {
namespace {

void drawNode(const Scene& scene, int n, const std::vector<int>& selection, OutlinerActions& a, int depth,
              int renameNode) {
    if (n < 0 || static_cast<size_t>(n) >= scene.nodes.size() || depth > 64) return;
    const Node& node = scene.nodes[static_cast<size_t>(n)];
    ImGui::PushID(n);
    bool selected = std::find(selection.begin(), selection.end(), n) != selection.end();
    ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_SpanAvailWidth |
                               ImGuiTreeNodeFlags_DefaultOpen | (selected ? ImGuiTreeNodeFlags_Selected : 0) |
                               (node.children.empty() ? ImGuiTreeNodeFlags_Leaf : 0);
    bool visible = node.visible;
    if (ImGui::Checkbox("##vis", &visible)) a.toggleVisible = n;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("show / hide");
    ImGui::SameLine();
    std::string kind = node.mesh >= 0     ? ""
                       : node.light >= 0  ? " (light)"
                       : node.camera >= 0 ? " (camera)"
                                          : "";
    std::string label = (node.name.empty() ? "node " + std::to_string(n) : node.name) + kind;
    bool open = ImGui::TreeNodeEx("##node", flags, "%s", label.c_str());
    noteItem("outliner/" + label);
    a.rows.push_back(n);
    if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen()) {
        a.select = n;
        a.toggle = ImGui::GetIO().KeyCtrl;
        a.range = ImGui::GetIO().KeyShift;
    }
    // Double-click or F2 (the selected node) renames, as in Maya's and Blender's outliners.
    if ((ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(0)) || n == renameNode)
        ImGui::OpenPopup("ctx");
    if (ImGui::BeginPopupContextItem("ctx")) {
        static char buf[256];
        const bool appearing = ImGui::IsWindowAppearing();
        if (appearing) {
            std::strncpy(buf, node.name.c_str(), sizeof buf - 1);
            buf[sizeof buf - 1] = '\0';
        }
        ImGui::TextUnformatted("Rename");
        if (appearing) ImGui::SetKeyboardFocusHere(); // type the new name at once; Enter takes it
        if (ImGui::InputText("##rename", buf, sizeof buf,
                             ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll)) {
            a.rename = std::make_pair(n, std::string(buf));
            ImGui::CloseCurrentPopup();
        }
        if (ImGui::MenuItem("Frame")) a.frame = n;
        ImGui::EndPopup();
    }
    if (open) {
        for (int c : node.children) drawNode(scene, c, selection, a, depth + 1, renameNode);
        ImGui::TreePop();
    }
    ImGui::PopID();
}

} // namespace

OutlinerActions drawOutliner(const Scene& scene, const std::vector<int>& selection, int renameNode) {
    OutlinerActions a;
    for (int r : scene.roots) drawNode(scene, r, selection, a, 0, renameNode);
    return a;
}

std::optional<TransformEdit> drawTransform(const Scene& scene, int node) {
    if (node < 0 || static_cast<size_t>(node) >= scene.nodes.size()) return std::nullopt;
    Transform t = scene.nodes[static_cast<size_t>(node)].transform;
    if (t.useMatrix) {
        ImGui::TextDisabled("Matrix transform (from the file)");
        return std::nullopt;
    }
    bool changed = false, commit = false;
    changed |= ImGui::DragFloat3("Translate", &t.translation.x, 0.01f);
    noteItem("attributes/translate");
    commit |= ImGui::IsItemDeactivatedAfterEdit();
    glm::vec3 euler = glm::degrees(glm::eulerAngles(t.rotation));
    if (ImGui::DragFloat3("Rotate (deg)", &euler.x, 0.5f)) {
        t.rotation = glm::quat(glm::radians(euler));
        changed = true;
    }
    commit |= ImGui::IsItemDeactivatedAfterEdit();
    changed |= ImGui::DragFloat3("Scale", &t.scale.x, 0.01f);
    commit |= ImGui::IsItemDeactivatedAfterEdit();
    if (!changed && !commit) return std::nullopt;
    return TransformEdit{node, t, commit};
}

} // namespace easel::ui
