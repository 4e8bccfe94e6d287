#pragma once
// An in-app file browser (a modal): folders, files filtered by extension, a name field for Save As.
#include <optional>
#include <string>
#include <vector>

namespace easel::ui {

class FileBrowser {
  public:
    // Opens the modal on the next draw. `saving` shows a file name field.
    void open(const std::string& title, const std::string& startDir, std::vector<std::string> extensions,
              bool saving, const std::string& defaultName = "");
    // Draws the modal when open; returns the chosen path once.
    std::optional<std::string> draw();
    bool isOpen() const { return visible_; }

  private:
    void refresh();
    std::string title_, dir_, name_, error_;
    std::vector<std::string> extensions_;
    std::vector<std::pair<std::string, bool>> entries_; // name, is folder
    bool saving_ = false, visible_ = false, pendingOpen_ = false;
};

} // namespace easel::ui
