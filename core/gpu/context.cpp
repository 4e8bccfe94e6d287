#include "gpu/context.h"

#include "gpu/gl.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace easel::gpu {

std::string Context::rendererName() const {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return s ? s : "";
}

std::string Context::versionString() const {
    const auto* s = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return s ? s : "";
}

namespace {

bool debugWanted() {
#ifndef NDEBUG
    return true;
#else
    const char* e = std::getenv("EASEL_GL_DEBUG");
    return e && e[0] == '1';
#endif
}

std::function<void(const std::string&)>& debugSink() {
    static std::function<void(const std::string&)> sink;
    return sink;
}

void GLAPIENTRY onDebugMessage(GLenum, GLenum type, GLuint, GLenum severity, GLsizei, const GLchar* message,
                               const void*) {
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
    std::string msg = std::string(type == GL_DEBUG_TYPE_ERROR ? "GL error: " : "GL: ") + message;
    if (debugSink())
        debugSink()(msg);
    else
        std::fprintf(stderr, "%s\n", msg.c_str());
}

void loadGl(GLADloadfunc loader, const char* backend) {
    int version = gladLoadGL(loader);
    if (version == 0) throw std::runtime_error(std::string(backend) + ": could not load OpenGL functions");
    if (GLAD_VERSION_MAJOR(version) < 4 ||
        (GLAD_VERSION_MAJOR(version) == 4 && GLAD_VERSION_MINOR(version) < 5))
        throw std::runtime_error(std::string(backend) + ": OpenGL 4.5 core is required");
    if (debugWanted()) installDebugOutput({});
}

class EglContext final : public Context {
  public:
    EglContext() {
        auto getPlatformDisplay =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (!getPlatformDisplay) throw std::runtime_error("EGL: eglGetPlatformDisplayEXT is not available");
        display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        EGLint major = 0, minor = 0;
        if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor))
            throw std::runtime_error("EGL: no surfaceless display (is Mesa's EGL installed?)");
        if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error("EGL: cannot bind the OpenGL API");
        const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                  4,
                                  EGL_CONTEXT_MINOR_VERSION,
                                  5,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                  EGL_CONTEXT_OPENGL_DEBUG,
                                  debugWanted() ? EGL_TRUE : EGL_FALSE,
                                  EGL_NONE};
        context_ = eglCreateContext(display_, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
        if (context_ == EGL_NO_CONTEXT) {
            eglTerminate(display_);
            throw std::runtime_error("EGL: cannot create an OpenGL 4.5 core context");
        }
        makeCurrent();
        loadGl(reinterpret_cast<GLADloadfunc>(eglGetProcAddress), "EGL");
    }
    ~EglContext() override {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display_, context_);
        eglTerminate(display_);
    }
    void makeCurrent() override {
        if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
            throw std::runtime_error("EGL: eglMakeCurrent failed");
    }
    bool headless() const override { return true; }

  private:
    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
};

} // namespace

std::unique_ptr<Context> createHeadlessContext() {
    return std::make_unique<EglContext>();
}

WindowContext::WindowContext(int width, int height, const std::string& title, bool visible) {
    if (!glfwInit()) throw std::runtime_error("GLFW: cannot initialise (is a display available?)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, debugWanted() ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        glfwTerminate();
        throw std::runtime_error("GLFW: cannot create an OpenGL 4.5 core window");
    }
    makeCurrent();
    glfwSwapInterval(1);
    loadGl(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress), "GLFW");
}

WindowContext::~WindowContext() {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

void WindowContext::makeCurrent() {
    glfwMakeContextCurrent(window_);
}
void WindowContext::swapBuffers() {
    glfwSwapBuffers(window_);
}
bool WindowContext::shouldClose() const {
    return glfwWindowShouldClose(window_);
}
void WindowContext::framebufferSize(int& w, int& h) const {
    glfwGetFramebufferSize(window_, &w, &h);
}

void installDebugOutput(const std::function<void(const std::string&)>& sink) {
    if (sink) debugSink() = sink;
    if (!GLAD_GL_KHR_debug && !GLAD_GL_VERSION_4_3) return;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(onDebugMessage, nullptr);
}

} // namespace easel::gpu
