#pragma once
// Crash recovery, one session per running editor: a lock file (session-<pid>.lock) marks it, and while the
// scene has unsaved changes it is autosaved to its own recovery file (recovery-<pid>.glb) soon after each
// change (see maybeAutosave). A start that finds the lock of a session whose process is gone, with its
// recovery file, offers to open it; the locks and files of editors still running are never touched, so two
// editors at once keep each other's autosaves.
#include "scene/scene.h"

#include <chrono>
#include <deque>
#include <string>

namespace easel::app {

class Recovery {
  public:
    Recovery();
    void start();
    // Clean exit: removes this session's lock, and its recovery file unless `keepAutosave` (the scene still
    // has unsaved changes: nobody chose to discard them). A crashed session's files stay while its offer is
    // unanswered; once recovered they go with this session's (or at its first autosave).
    void stop(bool keepAutosave = false);
    // True once when a recovery file from a crashed session is waiting.
    bool offer();
    void offered() { pending_ = false; }
    // The artist chose to throw away unsaved work: this session's autosave and the crashed one it offered.
    void discard();
    // The crashed session's recovery file (what the offer opens).
    const std::string& path() const { return crashed_.file; }
    // The file the crashed session's scene was opened from or saved to (empty: it was never saved), which a
    // recovered scene keeps as its own path.
    std::string crashedScenePath() const;
    // This session's recovery file.
    const std::string& ownPath() const { return own_.file; }
    // When the scene changed (`revision` differs from the last autosave's) and kInterval has passed since
    // the last autosave, or 20 times as long as that save took (a large scene is not saved more than 5% of
    // the time): the scene to this session's recovery file, with `scenePath` (the scene's own file, empty
    // when untitled) beside it (recovery-<pid>.glb.path).
    void maybeAutosave(const Scene& scene, const std::string& scenePath, uint64_t revision);

    static constexpr std::chrono::seconds kInterval{10};

  private:
    struct Session {
        std::string lock, file;
    };
    void remove(Session& s, bool file);
    std::string dir_;
    Session own_, crashed_;
    bool pending_ = false, asked_ = false;
    std::chrono::steady_clock::time_point last_;
    std::chrono::steady_clock::duration lastTook_{};
    uint64_t savedRevision_ = ~0ull;
};

// The last files opened or saved (newest first): recovery files and files that no longer exist are never
// listed.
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
