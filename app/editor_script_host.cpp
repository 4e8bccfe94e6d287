#include "editor_window.h"

#include "edit/script.h"
#include "io/image.h"

#include <nlohmann/json.hpp>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>

namespace easel::app {

// Script commands that need the application, carried out by the same code paths as the menus.
class AppScriptHost : public ScriptHost {
  public:
    explicit AppScriptHost(EditorApp& app) : app_(app) {}
    EditError appCommand(const std::string& op, const nlohmann::json& command) override {
        auto path = [&]() -> std::string {
            if (!command.contains("path") || !command["path"].is_string())
                throw std::runtime_error("missing string field 'path'");
            return command["path"].get<std::string>();
        };
        try {
            if (op == "open") {
                std::string p = path();
                app_.message_.clear();
                app_.openFile(p);
                if (app_.path_ != p) return app_.message_;
                return std::nullopt;
            }
            if (op == "save") {
                std::string p = path();
                uint64_t before = app_.savedRevision_;
                app_.savedRevision_ = ~0ull;
                app_.saveTo(p);
                if (app_.savedRevision_ == ~0ull) {
                    app_.savedRevision_ = before;
                    return app_.message_;
                }
                return std::nullopt;
            }
            if (op == "screenshot") {
                std::string p = path();
                app_.sceneDirty_ = true;
                app_.renderSceneIfNeeded(app_.viewportW_, app_.viewportH_);
                writeImage(p, app_.renderer_.readPresented());
                return std::nullopt;
            }
            if (op == "quit") {
                app_.quit_ = true;
                return std::nullopt;
            }
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return "unknown command '" + op + "'";
    }
    std::optional<ViewCamera> viewCamera() override {
        return app_.viewCamera(std::max(app_.viewportW_, 1), std::max(app_.viewportH_, 1));
    }
    void afterCommand() override {
        // Each command shows in the real window, as if the user had done it.
        glfwPollEvents();
        app_.frame();
        app_.window_.swapBuffers();
    }

  private:
    EditorApp& app_;
};

int EditorApp::runScript() {
    AppScriptHost host(*this);
    ScriptRunner runner(editor_, &host);
    ScriptResult r = runner.runFile(options_.script);
    for (const auto& w : r.warnings) std::fprintf(stderr, "easel: warning: %s\n", w.c_str());
    if (!r.ok) {
        std::fprintf(stderr, "easel: %s\n", r.error.c_str());
        return 1;
    }
    return 0;
}

} // namespace easel::app
