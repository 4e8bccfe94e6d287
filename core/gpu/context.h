#pragma once
// OpenGL 4.5 core contexts: EGL surfaceless (headless: tests, command line) or a GLFW window (editor).
#include <functional>
#include <memory>
#include <string>

struct GLFWwindow;

namespace easel::gpu {

class Context {
  public:
    virtual ~Context() = default;
    virtual void makeCurrent() = 0;
    virtual bool headless() const = 0;
    std::string rendererName() const; // GL_RENDERER
    std::string versionString() const;
};

// Throws std::runtime_error with a one-line reason when no context can be created.
std::unique_ptr<Context> createHeadlessContext();

class WindowContext : public Context {
  public:
    WindowContext(int width, int height, const std::string& title, bool visible = true);
    ~WindowContext() override;
    WindowContext(const WindowContext&) = delete;
    WindowContext& operator=(const WindowContext&) = delete;
    void makeCurrent() override;
    bool headless() const override { return false; }
    GLFWwindow* window() const { return window_; }
    void swapBuffers();
    bool shouldClose() const;
    void framebufferSize(int& w, int& h) const;

  private:
    GLFWwindow* window_ = nullptr;
};

// Routes KHR_debug messages to the log (stderr) with the given callback; called by both back ends in
// debug builds, or when EASEL_GL_DEBUG=1.
void installDebugOutput(const std::function<void(const std::string&)>& sink);

} // namespace easel::gpu
