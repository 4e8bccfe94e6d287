#include "io/files.h"

#include <cctype>

#include "io/atomic_file.h"
#include "scene/message.h"

#include <algorithm>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

namespace easel {
namespace fs = std::filesystem;

void requireRegularFile(const std::string& path) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (ec || !fs::exists(st)) throw std::runtime_error(path + ": file not found");
    if (fs::is_directory(st)) throw std::runtime_error(path + ": is a directory, not a file");
    if (!fs::is_regular_file(st))
        throw std::runtime_error(path + ": not a regular file (a device, FIFO or socket is never read)");
}

namespace {
template <class Out> Out readWhole(const std::string& path, uint64_t maxBytes) {
    requireRegularFile(path);
    std::error_code ec;
    const uintmax_t size = fs::file_size(path, ec);
    if (ec) throw std::runtime_error(path + ": cannot read the file size");
    if (maxBytes != 0 && size > maxBytes)
        throw std::runtime_error(path + ": file is " + std::to_string(size) +
                                 " bytes, more than the limit of " + std::to_string(maxBytes));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open the file for reading");
    Out out;
    out.resize(static_cast<size_t>(size));
    in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(size));
    if (in.bad() || static_cast<uintmax_t>(in.gcount()) != size)
        throw std::runtime_error(path + ": read error");
    return out;
}

void writeAtomically(const std::string& path, const char* data, size_t size) {
    writeFileAtomically(path, [&](const std::string& temp) {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error(path + ": cannot open a temporary file for writing");
        out.write(data, static_cast<std::streamsize>(size));
        out.flush();
        if (!out) throw std::runtime_error(path + ": writing failed");
    });
}
} // namespace

std::vector<unsigned char> readFileBytes(const std::string& path, uint64_t maxBytes) {
    return readWhole<std::vector<unsigned char>>(path, maxBytes);
}

std::string readFileText(const std::string& path, uint64_t maxBytes) {
    return readWhole<std::string>(path, maxBytes);
}

void writeTextFileAtomically(const std::string& path, const std::string& text) {
    writeAtomically(path, text.data(), text.size());
}

void writeBytesFileAtomically(const std::string& path, const std::vector<unsigned char>& bytes) {
    writeAtomically(path, reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

std::string absoluteDir(const std::string& path) {
    fs::path p = fs::absolute(fs::path(path));
    return p.parent_path().lexically_normal().string();
}

std::string resolvePath(const std::string& p, const std::string& baseDir) {
    fs::path path(p);
    if (path.is_absolute()) return path.lexically_normal().string();
    return (fs::absolute(fs::path(baseDir)) / path).lexically_normal().string();
}

std::string relativePath(const std::string& p, const std::string& baseDir) {
    fs::path abs = fs::absolute(fs::path(p)).lexically_normal();
    fs::path rel = abs.lexically_relative(fs::absolute(fs::path(baseDir)).lexically_normal());
    return rel.empty() ? abs.string() : rel.generic_string();
}

namespace {

std::mutex trustedMutex;

fs::path resolvedFolder(const std::string& folder) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::absolute(fs::path(folder)), ec);
    return ec ? fs::path() : p;
}

std::vector<std::string>& trustedList() {
    static std::vector<std::string> list = [] {
        std::vector<std::string> out;
        for (const char* shipped : {"presets", "shaders"})
            if (auto p = resolvedFolder(std::string(EASEL_SOURCE_DIR) + "/" + shipped); !p.empty())
                out.push_back(p.string());
        if (const char* env = std::getenv("EASEL_ASSET_PATH")) {
            std::string all = env;
            for (size_t from = 0; from <= all.size();) {
                size_t to = all.find(':', from);
                if (to == std::string::npos) to = all.size();
                if (to > from)
                    if (auto p = resolvedFolder(all.substr(from, to - from)); !p.empty())
                        out.push_back(p.string());
                from = to + 1;
            }
        }
        return out;
    }();
    return list;
}

} // namespace

bool insideFolder(const std::string& resolvedPath, const std::string& folder) {
    const fs::path root = resolvedFolder(folder);
    if (root.empty()) return false;
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(fs::absolute(fs::path(resolvedPath)), ec);
    if (ec) return false;
    // Component by component: /a/bc is not inside /a/b.
    const fs::path rel = p.lexically_relative(root);
    return !rel.empty() && rel != "." && *rel.begin() != ".." && !rel.is_absolute();
}

void trustFolder(const std::string& folder) {
    const fs::path p = resolvedFolder(folder);
    if (p.empty()) throw std::runtime_error(folder + ": cannot resolve the folder");
    std::lock_guard<std::mutex> lock(trustedMutex);
    auto& list = trustedList();
    if (std::find(list.begin(), list.end(), p.string()) == list.end()) list.push_back(p.string());
}

std::vector<std::string> trustedFolders() {
    std::lock_guard<std::mutex> lock(trustedMutex);
    return trustedList();
}

ConfinedPath confinePath(const std::string& p, const std::string& baseDir, const std::string& owner) {
    ConfinedPath out;
    if (p.empty()) {
        out.reason = "no path";
        return out;
    }
    const std::string resolved = resolvePath(p, baseDir);
    std::error_code ec;
    const fs::path real = fs::weakly_canonical(fs::path(resolved), ec);
    const std::string shown = real.empty() || ec ? resolved : real.string();
    if (insideFolder(resolved, baseDir)) {
        out.path = shown;
        return out;
    }
    for (const std::string& folder : trustedFolders())
        if (insideFolder(resolved, folder)) {
            out.path = shown;
            return out;
        }
    out.reason = "'" + quoteExcerpt(p) + "' resolves to " + shown + ", outside " + owner +
                 " (trust another folder with --asset-path DIR or EASEL_ASSET_PATH)";
    return out;
}

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

} // namespace easel
