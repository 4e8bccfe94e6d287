#pragma once
// The editor's preferences, kept between runs in the user's state folder
// ($XDG_STATE_HOME/easel/editor.json, beside the recent files). A file that cannot be read is reported and
// left alone; the editor then starts with the defaults and writes a new file only when a setting changes.
#include <string>

namespace easel::app {

struct EditorSettings {
    float leftPanelWidth = 300.0f, rightPanelWidth = 390.0f; // pixels, as the artist dragged them
    std::string lastFolder;                                  // where the last file was opened or saved
    bool middleDragOrbits = false;                           // Blender's navigation (else Maya's Alt+drag)
    bool autoKey = true;
    friend bool operator==(const EditorSettings&, const EditorSettings&) = default;
};

// The settings file's path.
std::string editorSettingsPath();
// Reads the settings file; a missing file gives the defaults. A file that is not valid gives the defaults
// and `problem` names the file, the field and what is wrong.
EditorSettings loadEditorSettings(const std::string& path, std::string* problem = nullptr);
// Writes atomically (a failed write leaves the file on disk as it was); throws std::runtime_error.
void saveEditorSettings(const std::string& path, const EditorSettings& s);

} // namespace easel::app
