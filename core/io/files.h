#pragma once
// The one set of file helpers the model uses: reading whole files (regular files only, so a FIFO or a
// device never hangs a load), atomic text and byte writes, and path resolution against a folder.
#include <cstdint>
#include <string>
#include <vector>

namespace easel {

// Refuses anything but an existing regular file (directories, FIFOs, devices, sockets), naming the file.
// Throws std::runtime_error "<path>: <problem>".
void requireRegularFile(const std::string& path);

// Whole-file reads. Both call requireRegularFile first and throw std::runtime_error naming the file.
// `maxBytes` refuses larger files with a message (0 = no limit).
std::vector<unsigned char> readFileBytes(const std::string& path, uint64_t maxBytes = 0);
std::string readFileText(const std::string& path, uint64_t maxBytes = 0);

// Atomic writes (atomic_file.h): a failure leaves the file already on disk byte-identical.
void writeTextFileAtomically(const std::string& path, const std::string& text);
void writeBytesFileAtomically(const std::string& path, const std::vector<unsigned char>& bytes);

// The absolute, normalised folder that holds `path`.
std::string absoluteDir(const std::string& path);
// `p` if absolute, else `baseDir / p`; normalised.
std::string resolvePath(const std::string& p, const std::string& baseDir);
// `p` relative to `baseDir` (generic separators), or absolute when no relative form exists.
std::string relativePath(const std::string& p, const std::string& baseDir);

} // namespace easel
