#pragma once
// An in-app file browser (a modal): a path field, bookmarks (home, the scene's folder, recent folders),
// folders and files filtered by extension, a name field for Save As (a typed absolute path works too).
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
    // Shown on the left; each is (label, folder). Folders that do not exist are left out.
    void setBookmarks(std::vector<std::pair<std::string, std::string>> bookmarks) {
        bookmarks_ = std::move(bookmarks);
    }
    // The folder shown (absolute, normalised).
    const std::string& folder() const { return dir_; }
    // Moves to a folder (normalised); false, with the reason shown, when it is not one.
    bool go(const std::string& folder);

  private:
    void refresh();
    std::string title_, dir_, name_, error_, pathField_;
    std::vector<std::pair<std::string, std::string>> bookmarks_;
    std::vector<std::string> extensions_;
    std::vector<std::pair<std::string, bool>> entries_; // name, is folder
    bool saving_ = false, visible_ = false, pendingOpen_ = false;
};

} // namespace easel::ui
