#include "io/atomic_file.h"

#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace easel {
namespace {
bool failNext = false;

void syncFile(const std::string& path) {
    int fd = ::open(path.c_str(), O_RDONLY);
    if (fd >= 0) {
        ::fsync(fd);
        ::close(fd);
    }
}
} // namespace

void simulateAtomicWriteFailureOnce() {
    failNext = true;
}

void writeFileAtomically(const std::string& path, const std::function<void(const std::string&)>& write) {
    namespace fs = std::filesystem;
    fs::path target(path);
    fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string temp =
        (dir / ("." + target.filename().string() + ".tmp-" + std::to_string(::getpid()))).string();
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
}

} // namespace easel
