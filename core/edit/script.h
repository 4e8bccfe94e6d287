#pragma once
// JSON-lines scripts: one command object per line, run through the same Editor the UI uses. Commands that
// need the application (open, save, screenshot, quit, and any op this layer does not know) go to a
// ScriptHost that the app implements. docs/scripting.md documents every command.
#include "edit/editor.h"

#include <nlohmann/json_fwd.hpp>

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace easel {

class ScriptHost {
  public:
    virtual ~ScriptHost() = default;
    // open, save, screenshot, quit and unknown ops. Return an error message on failure. For "quit", return
    // nullopt and the runner stops after this line.
    virtual EditError appCommand(const std::string& op, const nlohmann::json& command) = 0;
    // The viewport camera that strokes are painted through; nullopt = the runner's own (see "camera").
    virtual std::optional<ViewCamera> viewCamera() { return std::nullopt; }
    // After every successful command (the editor renders a frame here).
    virtual void afterCommand() {}
    // True once the application has ended (for example a "close" with nothing unsaved closed the window):
    // the runner stops after the current line, as after "quit".
    virtual bool finished() { return false; }
};

struct ScriptResult {
    bool ok = true;
    int lines = 0;                     // lines read (including blank and comment lines)
    int commands = 0;                  // commands run successfully
    int errorLine = 0;                 // 1-based line of the first failing command, 0 when ok
    std::string error;                 // "line N: <op>: <problem>"
    bool quit = false;                 // a quit command ended the script
    std::vector<std::string> warnings; // "line N: ..." (clamped values, preset warnings)
};

class ScriptRunner {
  public:
    explicit ScriptRunner(Editor& editor, ScriptHost* host = nullptr);
    // Runs lines until the first failure (or quit).
    ScriptResult run(std::istream& in);
    ScriptResult runText(const std::string& text);
    // A file; a missing file is an error on line 0.
    ScriptResult runFile(const std::string& path);
    // One command (no line bookkeeping). Sets `quit` when it was a quit.
    EditError runCommand(const std::string& line, bool& quit, std::vector<std::string>& warnings);
    // The camera used for strokes when the host has none: frames the scene at 800 x 600 until a "camera"
    // command sets another.
    std::optional<ViewCamera> camera;

  private:
    EditError execute(const nlohmann::json& cmd, const std::string& op, bool& quit,
                      std::vector<std::string>& warnings);
    ViewCamera strokeCamera();
    Editor& editor_;
    ScriptHost* host_;
};

// Stroke points and pointer events are fractions of the view (0..1, origin top left) and may lie up to a
// view's width or height beyond its edges (-1..2); dabs are spaced in pixels along the path, so a point far
// beyond would make a segment of 100,000 dabs. The error for point `n` (from 1) outside, else none.
EditError checkViewPoint(double u, double v, size_t n);

} // namespace easel
