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
// The extension of `path`'s file name, lower-cased, with its dot (".glb"); "" when it has none.
std::string lowerExtension(const std::string& path);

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

// ---- Confinement: the folders a file may name paths in ----------------------------------------------
// A scene, a preset or a script names other files (a paper height map, a texture, an output). Each such
// path is resolved against the naming file's own folder and is used only when, after `..` and symbolic
// links are resolved, it lies inside that folder or inside a trusted folder: Easel's shipped data
// (presets/, shaders/) and the folders the user trusts with `--asset-path DIR` or EASEL_ASSET_PATH
// (folders separated by ':'). glTF URIs follow the same rule (io/gltf/gltf_folder.h).

struct ConfinedPath {
    std::string path;   // the resolved path, when allowed
    std::string reason; // why it is refused ("'../x' resolves to /x, outside the scene's folder ...")
    bool ok() const { return reason.empty(); }
};

// `p` resolved against `baseDir` and checked. `owner` names the folder in the reason ("the scene's
// folder", "the preset's folder"). An empty `p` is refused with "no path".
ConfinedPath confinePath(const std::string& p, const std::string& baseDir, const std::string& owner);
// Whether `resolvedPath` (absolute) lies inside `folder` after resolving both.
bool insideFolder(const std::string& resolvedPath, const std::string& folder);
// Adds a folder the user trusts (the --asset-path option); EASEL_ASSET_PATH is read on first use.
void trustFolder(const std::string& folder);
// Every trusted folder besides the naming file's own, resolved.
std::vector<std::string> trustedFolders();

} // namespace easel
