#include "item_rects.h"

#include <algorithm>
#include <map>

namespace easel::ui {
namespace {
std::map<std::string, ItemRect>& current() {
    static std::map<std::string, ItemRect> m;
    return m;
}
std::map<std::string, ItemRect>& last() {
    static std::map<std::string, ItemRect> m;
    return m;
}
} // namespace

void beginItemFrame() {
    last().swap(current());
    current().clear();
}

void noteItem(const std::string& name) {
    // Only the part that can be clicked: inside the window's clip rectangle (a scrolled list, a child).
    if (!ImGui::IsItemVisible()) return;
    const ImVec2 lo = ImGui::GetWindowDrawList()->GetClipRectMin(),
                 hi = ImGui::GetWindowDrawList()->GetClipRectMax();
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    ItemRect r{ImVec2(std::max(a.x, lo.x), std::max(a.y, lo.y)),
               ImVec2(std::min(b.x, hi.x), std::min(b.y, hi.y))};
    if (r.max.x > r.min.x && r.max.y > r.min.y) current()[name] = r;
}

void noteWindow(const std::string& name) {
    const ImVec2 p = ImGui::GetWindowPos(), s = ImGui::GetWindowSize();
    current()[name] = {p, ImVec2(p.x + s.x, p.y + s.y)};
}

std::optional<ItemRect> itemRect(const std::string& name) {
    auto it = last().find(name);
    if (it == last().end()) return std::nullopt;
    return it->second;
}

std::vector<std::string> itemNames() {
    std::vector<std::string> names;
    for (const auto& [name, rect] : last()) names.push_back(name);
    return names;
}

} // namespace easel::ui
