#include "io/files.h"

#include "io/atomic_file.h"

#include <filesystem>
#include <fstream>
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

} // namespace easel
