#include "editor_window.h"

#include "io/image.h"
#include "io/scene_io.h"
#include "thumbnails.h"

#include <cmath>
#include <filesystem>

namespace easel::app {

void EditorApp::openFileInBackground(const std::string& path) {
    // The model loads without a GL context, so a worker thread reads and builds the scene while the window
    // stays live; the open scene is replaced only when the load succeeds and was not cancelled.
    if (loadJob_) cancelLoad();
    auto job = std::make_unique<LoadJob>();
    job->path = path;
    job->started = Clock::now();
    std::error_code ec;
    job->bytes = std::filesystem::file_size(path, ec);
    job->result = std::async(std::launch::async, [path] { return loadScene(path); });
    loadJob_ = std::move(job);
}

void EditorApp::cancelLoad() {
    if (!loadJob_) return;
    // The worker cannot be interrupted inside the importers: it finishes on its own and its result is
    // dropped (abandoned jobs are reaped in pollJobs).
    abandoned_.push_back(std::move(loadJob_->result));
    setMessage("Cancelled loading " + loadJob_->path);
    loadJob_.reset();
}

bool EditorApp::pollJobs(bool wait) {
    std::erase_if(abandoned_, [](std::future<Scene>& f) {
        return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
    });
    if (!loadJob_) return false;
    if (wait) loadJob_->result.wait();
    if (loadJob_->result.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return true;
    auto job = std::move(loadJob_);
    try {
        openLoaded(job->result.get(), job->path);
    } catch (const std::exception& e) {
        setMessage(e.what());
    }
    return false;
}

void EditorApp::drawJobs() {
    if (!loadJob_) return;
    ImGui::OpenPopup("Loading");
    if (ImGui::BeginPopupModal("Loading", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        const double seconds = std::chrono::duration<double>(Clock::now() - loadJob_->started).count();
        ImGui::Text("Loading %s", loadJob_->path.c_str());
        // The importers report no fraction: a moving bar shows the work is alive, the text says how long.
        const float phase = static_cast<float>(std::fmod(seconds, 2.0) / 2.0);
        const std::string label = std::to_string(static_cast<int>(seconds * 10.0) / 10) + "." +
                                  std::to_string(static_cast<int>(seconds * 10.0) % 10) + " s, " +
                                  ui::formatBytes(static_cast<size_t>(loadJob_->bytes));
        ImGui::ProgressBar(phase, ImVec2(360, 0), label.c_str());
        if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
            cancelLoad();
            ImGui::CloseCurrentPopup();
        }
        ImGui::EndPopup();
    }
}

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
