#include "synthetic_input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>

#include <X11/Xlib.h>
#include <X11/extensions/XTest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

namespace easel::app {
namespace {

// The window's client area origin on the root window, in pixels.
void windowOrigin(Display* dpy, Window win, int& x, int& y) {
    Window child = 0;
    x = y = 0;
    XTranslateCoordinates(dpy, win, DefaultRootWindow(dpy), 0, 0, &x, &y, &child);
}

std::optional<std::string> post(Display* dpy, int originX, int originY,
                                const std::vector<SyntheticEvent>& events) {
    for (const SyntheticEvent& e : events) {
        switch (e.kind) {
        case SyntheticEvent::Kind::Move:
            XTestFakeMotionEvent(dpy, -1, originX + static_cast<int>(std::lround(e.x)),
                                 originY + static_cast<int>(std::lround(e.y)), CurrentTime);
            break;
        case SyntheticEvent::Kind::Button:
            XTestFakeButtonEvent(dpy, static_cast<unsigned>(e.button), e.down ? True : False, CurrentTime);
            break;
        case SyntheticEvent::Kind::Key: {
            const KeySym sym = XStringToKeysym(e.key.c_str());
            const KeyCode code = sym == NoSymbol ? 0 : XKeysymToKeycode(dpy, sym);
            if (code == 0) return "unknown key '" + e.key + "' (an X keysym name: Return, Shift_L, a, F12)";
            XTestFakeKeyEvent(dpy, code, e.down ? True : False, CurrentTime);
            break;
        }
        case SyntheticEvent::Kind::Wait:
            XSync(dpy, False);
            std::this_thread::sleep_for(std::chrono::milliseconds(e.waitMs));
            break;
        }
    }
    XSync(dpy, False); // the server has handled every event: the window's queue holds them
    return std::nullopt;
}

} // namespace

std::optional<std::string> syntheticInputUnavailable(GLFWwindow* window) {
    Display* dpy = glfwGetX11Display(); // null unless the window is on X11
    if (!dpy) return std::string("real input events need an X11 display");
    int event = 0, error = 0, major = 0, minor = 0;
    if (!window || !XTestQueryExtension(dpy, &event, &error, &major, &minor))
        return std::string("the X display has no XTEST extension to post input events");
    return std::nullopt;
}

std::optional<std::string> postEvents(GLFWwindow* window, const std::vector<SyntheticEvent>& events) {
    if (auto why = syntheticInputUnavailable(window)) return why;
    Display* dpy = glfwGetX11Display();
    int x = 0, y = 0;
    windowOrigin(dpy, glfwGetX11Window(window), x, y);
    return post(dpy, x, y, events);
}

struct EventPoster::State {
    std::thread thread;
    std::atomic<bool> done{false};
    std::optional<std::string> result;
};

EventPoster::EventPoster(GLFWwindow* window, std::vector<SyntheticEvent> events) : state_(new State) {
    if (auto why = syntheticInputUnavailable(window)) {
        state_->result = why;
        state_->done = true;
        return;
    }
    Display* own = XOpenDisplay(DisplayString(glfwGetX11Display()));
    if (!own) {
        state_->result = std::string("cannot open a second connection to the X display");
        state_->done = true;
        return;
    }
    int x = 0, y = 0;
    windowOrigin(own, glfwGetX11Window(window), x, y);
    state_->thread = std::thread([s = state_, own, x, y, ev = std::move(events)] {
        s->result = post(own, x, y, ev);
        XCloseDisplay(own);
        s->done = true;
    });
}

EventPoster::~EventPoster() {
    if (state_->thread.joinable()) state_->thread.join();
    delete state_;
}

bool EventPoster::done() const {
    return state_->done;
}

std::optional<std::string> EventPoster::join() {
    if (state_->thread.joinable()) state_->thread.join();
    return state_->result;
}

} // namespace easel::app
