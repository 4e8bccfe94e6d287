#include "recovery.h"

#include "io/files.h"
#include "io/scene_io.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <signal.h>
#include <unistd.h>

namespace easel::app {
namespace fs = std::filesystem;

std::string stateDirectory() {
    const char* xdg = std::getenv("XDG_STATE_HOME");
    const char* home = std::getenv("HOME");
    fs::path dir = xdg && *xdg ? fs::path(xdg) / "easel"
                               : fs::path(home && *home ? home : "/tmp") / ".local/state/easel";
    std::error_code ec;
    fs::create_directories(dir, ec);
    return dir.string();
}

namespace {

// A process of that id runs (kill(pid, 0) succeeds, or is refused because another user owns it).
bool running(long pid) {
    return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM);
}

} // namespace

Recovery::Recovery() : dir_(stateDirectory()) {
    const std::string pid = std::to_string(::getpid());
    own_ = {dir_ + "/session-" + pid + ".lock", dir_ + "/recovery-" + pid + ".glb"};
}

void Recovery::start() {
    // The newest recovery file of a session whose process is gone (a lock with no recovery file is only
    // stale: removed). "session.lock" + "recovery.glb" are the files of editors before per-session files.
    std::error_code ec;
    fs::file_time_type newest = fs::file_time_type::min();
    for (const auto& entry : fs::directory_iterator(dir_, ec)) {
        const std::string name = entry.path().filename().string();
        long pid = -1;
        Session s;
        if (name == "session.lock") {
            s = {entry.path().string(), dir_ + "/recovery.glb"};
        } else if (name.starts_with("session-") && name.ends_with(".lock")) {
            const std::string id = name.substr(8, name.size() - 13);
            if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos || id.size() > 9)
                continue;
            pid = std::stol(id);
            if (pid == ::getpid() || running(pid)) continue; // another editor's session, still open
            s = {entry.path().string(), dir_ + "/recovery-" + id + ".glb"};
        } else {
            continue;
        }
        if (!fs::is_regular_file(s.file, ec)) {
            if (pid > 0) fs::remove(s.lock, ec);
            continue;
        }
        const auto t = fs::last_write_time(s.file, ec);
        if (!ec && (crashed_.file.empty() || t > newest)) newest = t, crashed_ = s;
    }
    pending_ = !crashed_.file.empty();
    std::ofstream(own_.lock) << ::getpid() << "\n";
    last_ = std::chrono::steady_clock::now();
}

void Recovery::remove(Session& s, bool file) {
    std::error_code ec;
    if (!s.lock.empty()) fs::remove(s.lock, ec);
    if (file && !s.file.empty()) fs::remove(s.file, ec), fs::remove(s.file + ".path", ec);
}

std::string Recovery::crashedScenePath() const {
    if (crashed_.file.empty()) return {};
    std::ifstream in(crashed_.file + ".path");
    std::string line;
    std::getline(in, line);
    return line;
}

void Recovery::stop(bool keepAutosave) {
    remove(own_, !keepAutosave);
    // A recovered session's files go with this one's, unless unsaved work keeps them; an unanswered offer
    // keeps them for the next start.
    if (!pending_ && !keepAutosave) remove(crashed_, true);
}

bool Recovery::offer() {
    if (!pending_ || asked_) return false;
    asked_ = true;
    return true;
}

void Recovery::discard() {
    std::error_code ec;
    fs::remove(own_.file, ec);
    fs::remove(own_.file + ".path", ec);
    remove(crashed_, true);
    crashed_ = {};
    pending_ = false;
}

void Recovery::maybeAutosave(const Scene& scene, const std::string& scenePath, uint64_t revision) {
    auto now = std::chrono::steady_clock::now();
    if (revision == savedRevision_ ||
        now - last_ < std::max<std::chrono::steady_clock::duration>(kInterval, 20 * lastTook_))
        return;
    last_ = now;
    savedRevision_ = revision;
    try {
        saveScene(scene, own_.file);
        lastTook_ = std::chrono::steady_clock::now() - now;
        std::error_code ec;
        writeTextFileAtomically(own_.file + ".path", scenePath.empty()
                                                         ? std::string()
                                                         : fs::absolute(scenePath, ec).string() + "\n");
        // This session's autosave now holds the work: a crashed session it recovered is done with.
        if (!pending_ && !crashed_.file.empty()) remove(crashed_, true), crashed_ = {};
    } catch (const std::exception& e) {
        std::fprintf(stderr, "easel: autosave failed: %s\n", e.what());
    }
}

namespace {

// Recovery files live in the state folder: never a recent file.
bool listable(const std::string& path) {
    std::error_code ec;
    const fs::path p = fs::absolute(path, ec).lexically_normal();
    if (p.parent_path() == fs::absolute(stateDirectory(), ec).lexically_normal() &&
        p.filename().string().starts_with("recovery"))
        return false;
    return fs::exists(p, ec);
}

} // namespace

RecentFiles::RecentFiles() : store_(stateDirectory() + "/recent.txt") {
    std::ifstream in(store_);
    std::string line;
    while (std::getline(in, line))
        if (!line.empty() && listable(line)) files_.push_back(line);
}

void RecentFiles::add(const std::string& path) {
    if (!listable(path)) return;
    std::error_code ec;
    std::string abs = fs::absolute(path, ec).string();
    std::erase(files_, abs);
    files_.push_front(abs);
    while (files_.size() > 10) files_.pop_back();
    std::string text;
    for (const auto& f : files_) text += f + "\n";
    try {
        writeTextFileAtomically(store_, text);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "easel: cannot remember recent files: %s\n", e.what());
    }
}

} // namespace easel::app
