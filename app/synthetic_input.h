#pragma once
// Real input events for scripts and workflow tests: the X server's XTEST extension moves the pointer, presses
// buttons and keys, and the window receives them through GLFW exactly as from a mouse and keyboard (the
// same callbacks, the same ordering, the same per-frame sampling by ImGui). Positions are in the window's
// coordinates (GLFW's, top left of the client area).
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace easel::app {

struct SyntheticEvent {
    enum class Kind { Move, Button, Key, Wait };
    Kind kind = Kind::Move;
    double x = 0.0, y = 0.0; // Move: window coordinates
    int button = 1;          // Button: 1 left, 2 middle, 3 right, 4/5 wheel up/down
    std::string key;         // Key: an X keysym name ("Return", "Shift_L", "a", "F12")
    bool down = true;        // Button, Key: press or release
    int waitMs = 0;          // Wait: pause before the next event
};

// Why events cannot be posted to this window (not on X11, no XTEST), or nullopt when they can.
std::optional<std::string> syntheticInputUnavailable(GLFWwindow* window);

// Posts the events in order to the window's display, pausing at each Wait, and waits until the server has
// handled them (they are then in the window's event queue for the next glfwPollEvents). Returns the
// problem (an unknown key name) or nullopt.
std::optional<std::string> postEvents(GLFWwindow* window, const std::vector<SyntheticEvent>& events);

// The same from another thread, on its own connection to the display (so the window's thread may keep
// running frames meanwhile): start, then join() for the result.
class EventPoster {
  public:
    EventPoster(GLFWwindow* window, std::vector<SyntheticEvent> events);
    ~EventPoster();
    EventPoster(const EventPoster&) = delete;
    EventPoster& operator=(const EventPoster&) = delete;
    bool done() const;
    std::optional<std::string> join();

  private:
    struct State;
    State* state_;
};

} // namespace easel::app
