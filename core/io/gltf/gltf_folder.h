#pragma once
// Internal to the glTF importer: tinygltf's file access, confined to the scene's folder. tinygltf joins
// each URI to the folder, and then to "." (the working directory) as a fallback; only names under the
// folder that resolve (symbolic links and ".." included) to a regular file inside it are read, through
// readFileBytes. Anything else is not read, and refusal() says why (for the import's error message).
#include "io/gltf/tinygltf_config.h"

#include <filesystem>
#include <string>

namespace easel::gltfread {

struct FolderState {
    std::filesystem::path root; // canonical
    std::string prefix;         // root with a trailing separator, as tinygltf joins it
    std::string refusal;        // why a file was not read, for the error message
};

class SceneFolder {
  public:
    // The folder of the scene file `scenePath`; a FileError when it cannot be resolved.
    explicit SceneFolder(const std::string& scenePath);
    SceneFolder(const SceneFolder&) = delete; // the callbacks point at this object
    SceneFolder& operator=(const SceneFolder&) = delete;
    // For TinyGLTF::SetFsCallbacks: valid while this object lives.
    tinygltf::FsCallbacks callbacks();
    std::string root() const { return state_.root.string(); }
    const std::string& refusal() const { return state_.refusal; }

  private:
    FolderState state_;
};

} // namespace easel::gltfread
