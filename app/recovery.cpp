#include "recovery.h"

#include "io/files.h"
#include "io/scene_io.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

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

Recovery::Recovery() : dir_(stateDirectory()), lock_(dir_ + "/session.lock"), file_(dir_ + "/recovery.glb") {}

void Recovery::start() {
    std::error_code ec;
    pending_ = fs::exists(lock_, ec) && fs::exists(file_, ec);
    std::ofstream(lock_) << "running\n";
    last_ = std::chrono::steady_clock::now();
}

void Recovery::stop(bool keepAutosave) {
    std::error_code ec;
    fs::remove(lock_, ec);
    if (!pending_ && !keepAutosave) fs::remove(file_, ec); // an unanswered offer keeps the file too
}

bool Recovery::offer() {
    if (!pending_ || asked_) return false;
    asked_ = true;
    return true;
}

void Recovery::discard() {
    std::error_code ec;
    fs::remove(file_, ec);
    pending_ = false;
}

void Recovery::maybeAutosave(const Scene& scene) {
    auto now = std::chrono::steady_clock::now();
    if (now - last_ < kInterval) return;
    last_ = now;
    try {
        saveScene(scene, file_);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "easel: autosave failed: %s\n", e.what());
    }
}

RecentFiles::RecentFiles() : store_(stateDirectory() + "/recent.txt") {
    std::ifstream in(store_);
    std::string line;
    while (std::getline(in, line))
        if (!line.empty()) files_.push_back(line);
}

void RecentFiles::add(const std::string& path) {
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
