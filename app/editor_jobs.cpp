#include "editor_window.h"

#include "io/image.h"
#include "thumbnails.h"

namespace easel::app {

ImTextureID EditorApp::thumbnailTexture(const std::string& path) {
    auto it = thumbnails_.find(path);
    if (it == thumbnails_.end()) {
        gpu::Texture2D tex;
        try {
            Image img = readImage(path);
            std::vector<float> rgba(static_cast<size_t>(img.width) * static_cast<size_t>(img.height) * 4,
                                    1.0f);
            for (size_t i = 0, n = static_cast<size_t>(img.width) * static_cast<size_t>(img.height); i < n;
                 ++i)
                for (size_t c = 0; c < 4 && c < static_cast<size_t>(img.channels); ++c)
                    rgba[i * 4 + c] = img.pixels[i * static_cast<size_t>(img.channels) + c];
            tex = gpu::Texture2D(img.width, img.height, gpu::Format::RGBA8, true);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            tex.upload(rgba.data(), GL_RGBA, GL_FLOAT);
        } catch (const std::exception&) {
        }
        it = thumbnails_.emplace(path, std::move(tex)).first;
    }
    return it->second ? reinterpret_cast<ImTextureID>(static_cast<intptr_t>(it->second.id())) : ImTextureID{};
}

void EditorApp::renderMaterialThumbnail(const Material& material, const std::string& path) {
    try {
        renderMaterialThumbnailFile(shaders_, scene_.stylization, material, path);
        thumbnails_.erase(path);
    } catch (const std::exception& e) {
        setMessage(e.what());
    }
}

void EditorApp::renderThumbnail(const StylePreset& preset, const std::string& path) {
    try {
        renderStyleThumbnailFile(shaders_, preset, path);
        thumbnails_.erase(path);
    } catch (const std::exception& e) {
        setMessage(e.what());
    }
}

} // namespace easel::app
