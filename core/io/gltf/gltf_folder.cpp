#include "io/gltf/gltf_folder.h"

#include "io/files.h"
#include "io/gltf/gltf_accessor.h"

#include <limits>
#include <vector>

namespace easel::gltfread {
namespace {

// The scene's own folder only (no trusted folders: a glTF file's URIs name its own files), by the same test
// as every other confined path (io/files.h).
bool withinScene(const std::string& candidate, FolderState& f, bool record) {
    namespace fs = std::filesystem;
    if (candidate.rfind(f.prefix, 0) != 0) return false; // tinygltf's working-directory fallback
    std::error_code ec;
    const fs::path resolved = fs::weakly_canonical(fs::path(candidate), ec);
    if (ec) return false;
    const std::string shown = candidate.substr(f.prefix.size());
    if (!insideFolder(resolved.string(), f.root.string())) {
        if (record)
            f.refusal = "'" + shown + "' resolves to " + resolved.string() +
                        ", outside the scene's folder; it is not read";
        return false;
    }
    const fs::file_status st = fs::status(resolved, ec);
    if (ec || !fs::exists(st)) return false;
    if (!fs::is_regular_file(st)) {
        if (record)
            f.refusal = "'" + shown + "' is not a regular file (a device, FIFO or folder is never read)";
        return false;
    }
    return true;
}

bool folderFileExists(const std::string& path, void* user) {
    return withinScene(path, *static_cast<FolderState*>(user), true);
}

std::string folderExpandPath(const std::string& path, void*) {
    return path; // no ~ or $VAR expansion
}

bool folderReadFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    if (!withinScene(path, *static_cast<FolderState*>(user), true)) {
        if (err) *err += path + ": not read (outside the scene's folder or not a regular file)\n";
        return false;
    }
    try {
        *out = readFileBytes(path, std::numeric_limits<uint32_t>::max());
        return true;
    } catch (const std::exception& e) {
        if (err) *err += std::string(e.what()) + "\n";
        return false;
    }
}

bool refuseWrite(std::string* err, const std::string& path, const std::vector<unsigned char>&, void*) {
    if (err) *err += path + ": the importer writes no file\n";
    return false;
}

} // namespace

SceneFolder::SceneFolder(const std::string& scenePath) {
    namespace fs = std::filesystem;
    std::error_code ec;
    state_.root = fs::weakly_canonical(fs::absolute(fs::path(scenePath)).parent_path(), ec);
    if (ec) fail("cannot resolve the scene's folder");
    state_.prefix = state_.root.string();
    if (state_.prefix.empty() || state_.prefix.back() != '/') state_.prefix += '/';
}

tinygltf::FsCallbacks SceneFolder::callbacks() {
    return {&folderFileExists, &folderExpandPath, &folderReadFile, &refuseWrite, &state_};
}

} // namespace easel::gltfread
