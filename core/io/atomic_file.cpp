#include "io/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace easel {
namespace fs = std::filesystem;
namespace {
bool failNext = false;
std::atomic<unsigned> tempCounter{0};

fs::path folderOf(const fs::path& target) {
    return target.has_parent_path() ? target.parent_path() : fs::path(".");
}

// ".NAME.tmp-" (built with append: GCC 12 at -O3 reports a false -Wrestrict on a chain of operator+).
std::string tempPrefix(const fs::path& target) {
    std::string s(".");
    s.append(target.filename().string());
    s.append(".tmp-");
    return s;
}

bool processRuns(long long pid) {
    if (pid <= 0 || pid > 0x7fffffff) return false;
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}
} // namespace

void syncFile(const std::string& path) {
    int fd = ::open(path.c_str(), O_RDONLY);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}

void syncDirectory(const std::string& dir) {
    int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}

size_t sweepStaleTemporaries(const std::string& path) {
    const fs::path target(path);
    const std::string prefix = tempPrefix(target);
    size_t removed = 0;
    std::error_code ec;
    for (fs::directory_iterator it(folderOf(target), ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
        // PID, optionally "-N".
        size_t i = prefix.size();
        long long pid = 0;
        while (i < name.size() && name[i] >= '0' && name[i] <= '9' && i - prefix.size() < 12)
            pid = pid * 10 + (name[i++] - '0');
        if (i == prefix.size()) continue;
        if (i < name.size() && name[i] != '-') continue;
        if (pid == ::getpid() || processRuns(pid)) continue;
        std::error_code rec;
        if (fs::remove(it->path(), rec)) ++removed;
    }
    return removed;
}

void simulateAtomicWriteFailureOnce() {
    failNext = true;
}

void writeFileAtomically(const std::string& path, const std::function<void(const std::string&)>& write) {
    fs::path target(path);
    const fs::path dir = folderOf(target);
    sweepStaleTemporaries(path);
    std::string name = tempPrefix(target);
    name.append(std::to_string(::getpid()));
    name.push_back('-');
    name.append(std::to_string(tempCounter++));
    const std::string temp = (dir / name).string();
    auto cleanup = [&] {
        std::error_code ec;
        fs::remove(temp, ec);
    };
    try {
        write(temp);
    } catch (...) {
        cleanup();
        throw;
    }
    if (failNext) {
        failNext = false;
        cleanup();
        throw std::runtime_error(path +
                                 ": simulated failure while saving; the existing file was not changed");
    }
    syncFile(temp);
    std::error_code ec;
    fs::rename(temp, target, ec);
    if (ec) {
        cleanup();
        throw std::runtime_error(path + ": cannot replace the file (" + ec.message() + ")");
    }
    syncDirectory(dir.string());
}

} // namespace easel
