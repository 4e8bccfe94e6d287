#pragma once
// Crash recovery: a lock file marks a running session; while the scene has unsaved changes it is autosaved
// to a recovery file every few minutes. A start that finds the lock of a session that did not exit cleanly
// (and its recovery file) offers to open it.
#include "scene/scene.h"

#include <chrono>
#include <deque>
#include <string>

namespace easel::app {

class Recovery {
  public:
    Recovery();
    void start();
    // Clean exit: removes the lock, and the recovery file unless `keepAutosave` (the scene still has unsaved
    // changes: nobody chose to discard them) or an offer from a crashed session was never answered.
    void stop(bool keepAutosave = false);
    // True once when a recovery file from a crashed session is waiting.
    bool offer();
    void offered() { pending_ = false; }
    void discard();
    const std::string& path() const { return file_; }
    void maybeAutosave(const Scene& scene);
    static constexpr std::chrono::minutes kInterval{3};

  private:
    std::string dir_, lock_, file_;
    bool pending_ = false, asked_ = false;
    std::chrono::steady_clock::time_point last_;
};

class RecentFiles {
  public:
    RecentFiles();
    const std::deque<std::string>& files() const { return files_; }
    void add(const std::string& path);

  private:
    std::string store_;
    std::deque<std::string> files_;
};

// Per-user folder for Easel's state ($XDG_STATE_HOME/easel or ~/.local/state/easel).
std::string stateDirectory();

} // namespace easel::app
