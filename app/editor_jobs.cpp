#include "editor_window.h"

#include "io/image.h"
#include "io/scene_io.h"
#include "thumbnails.h"

#include <algorithm>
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
    if (!thumbnailQueue_.empty()) {
        // Not modal: the editor stays usable while thumbnails render, one per frame.
        const ImGuiViewport* vp = ImGui::GetMainViewport();
        ImGui::SetNextWindowPos(
            ImVec2(vp->WorkPos.x + vp->WorkSize.x - 16, vp->WorkPos.y + vp->WorkSize.y - 40),
            ImGuiCond_Always, ImVec2(1, 1));
        ImGui::Begin("Thumbnails", nullptr,
                     ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_AlwaysAutoResize |
                         ImGuiWindowFlags_NoMove);
        const std::string label =
            std::to_string(thumbnailsDone_ + 1) + " of " + std::to_string(thumbnailsQueued_);
        ImGui::Text("Rendering preset thumbnails");
        ImGui::ProgressBar(static_cast<float>(thumbnailsDone_) /
                               static_cast<float>(std::max<size_t>(thumbnailsQueued_, 1)),
                           ImVec2(220, 0), label.c_str());
        ImGui::SameLine();
        if (ImGui::SmallButton("Cancel##thumbnails")) cancelThumbnails();
        ImGui::End();
    }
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

void EditorApp::queueThumbnail(const std::string& path, std::function<void()> render) {
    for (auto& t : thumbnailQueue_)
        if (t.path == path) {
            t.render = std::move(render); // the newest request for a file wins
            return;
        }
    if (thumbnailQueue_.empty()) thumbnailsQueued_ = thumbnailsDone_ = 0;
    thumbnailQueue_.push_back({path, std::move(render)});
    ++thumbnailsQueued_;
}

void EditorApp::stepThumbnails() {
    if (thumbnailQueue_.empty()) return;
    ThumbnailTask task = std::move(thumbnailQueue_.front());
    thumbnailQueue_.pop_front();
    try {
        task.render();
        thumbnails_.erase(task.path); // the panel loads the new file next time it draws it
    } catch (const std::exception& e) {
        setMessage(e.what());
    }
    ++thumbnailsDone_;
    sceneDirty_ = true; // the viewport's renderer shares the shaders: draw it again
}

void EditorApp::cancelThumbnails() {
    if (thumbnailQueue_.empty()) return;
    setMessage("Cancelled " + std::to_string(thumbnailQueue_.size()) +
               " thumbnails (right-click a preset: "
               "Re-render thumbnail)");
    thumbnailQueue_.clear();
}

size_t EditorApp::queueMaterialThumbnails() {
    PresetLibrary library(userPresetFolder(PresetType::Material), PresetType::Material,
                          shippedPresetFolder(PresetType::Material));
    size_t n = 0;
    for (const auto& e : library.entries()) {
        auto loaded = library.loadMaterial(e.id);
        if (!loaded.preset) continue;
        Material m;
        std::vector<Texture> textures;
        applyMaterialPreset(*loaded.preset, m, textures);
        renderMaterialThumbnail(m, e.thumbnail);
        ++n;
    }
    return n;
}

void EditorApp::renderMaterialThumbnail(const Material& material, const std::string& path) {
    queueThumbnail(path, [this, material, stylization = scene_.stylization, path] {
        renderMaterialThumbnailFile(shaders_, stylization, material, path);
    });
}

void EditorApp::renderThumbnail(const StylePreset& preset, const std::string& path) {
    queueThumbnail(path, [this, preset, path] { renderStyleThumbnailFile(shaders_, preset, path); });
}

} // namespace easel::app
