#include "render/pass_graph.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace easel::render {

gpu::Format toGpuFormat(TargetFormat f) {
    switch (f) {
    case TargetFormat::RGBA8:
        return gpu::Format::RGBA8;
    case TargetFormat::RGBA16F:
        return gpu::Format::RGBA16F;
    case TargetFormat::RGBA32F:
        return gpu::Format::RGBA32F;
    case TargetFormat::RG16F:
        return gpu::Format::RG16F;
    case TargetFormat::R16F:
        return gpu::Format::R16F;
    case TargetFormat::Depth32F:
        return gpu::Format::Depth32F;
    }
    return gpu::Format::RGBA8;
}

void PassGraph::build(std::vector<GraphPass> passes, const std::vector<TargetDecl>& targets, Extent scaled,
                      Extent output) {
    std::map<std::string, TargetDecl> declared;
    for (const auto& t : targets) declared[t.name] = t;

    // Only targets that some pass reads or writes are allocated.
    std::set<std::string> written;
    std::map<std::string, Physical> physical;
    for (const auto& p : passes) {
        std::set<std::string> outs(p.decl.outputs.begin(), p.decl.outputs.end());
        for (const auto& name : p.decl.inputs) {
            if (!declared.count(name))
                throw std::runtime_error("pass '" + p.decl.name + "' reads undeclared target '" + name + "'");
            // A pass may read its own output (previous contents / previous frame); otherwise it must be
            // written by an earlier pass.
            if (!written.count(name) && !outs.count(name))
                throw std::runtime_error("pass '" + p.decl.name + "' reads target '" + name +
                                         "' before any pass writes it");
        }
        for (const auto& name : p.decl.outputs) {
            if (!declared.count(name))
                throw std::runtime_error("pass '" + p.decl.name + "' writes undeclared target '" + name +
                                         "'");
            written.insert(name);
        }
        for (const auto& name : p.decl.inputs) physical[name].decl = declared[name];
        for (const auto& name : p.decl.outputs) {
            physical[name].decl = declared[name];
            if (std::find(p.decl.inputs.begin(), p.decl.inputs.end(), name) != p.decl.inputs.end())
                physical[name].readAndWritten = true;
        }
    }
    // Passes that will keep their enabled state across rebuilds (same name).
    std::map<std::string, bool> wasEnabled;
    for (const auto& p : passes_) wasEnabled[p.decl.name] = p.enabled;
    passes_ = std::move(passes);
    for (auto& p : passes_)
        if (auto it = wasEnabled.find(p.decl.name); it != wasEnabled.end()) p.enabled = it->second;
    physical_ = std::move(physical);
    scaled_ = scaled;
    output_ = output;
    if (!fbo_) fbo_ = gpu::Framebuffer::create();
    timings_.clear();
    queries_.clear();
    for (const auto& p : passes_) {
        timings_.push_back({p.decl.name, p.decl.label, p.enabled, 0.0, 0.0, {}});
        queries_.push_back(gpu::TimerQuery::create());
    }
    allocate();
}

void PassGraph::resize(Extent scaled, Extent output) {
    if (scaled == scaled_ && output == output_) return;
    scaled_ = scaled;
    output_ = output;
    allocate();
}

void PassGraph::allocate() {
    targetInfo_.clear();
    for (auto& [name, ph] : physical_) {
        Extent e = extentOf(ph.decl);
        gpu::Format f = toGpuFormat(ph.decl.format);
        ph.textures.clear();
        int copies = ph.readAndWritten ? 2 : 1;
        for (int i = 0; i < copies; ++i) {
            // Point sampling: passes fetch texels explicitly; resampling passes filter in the shader.
            ph.textures.emplace_back(e.width, e.height, f,
                                     f != gpu::Format::Depth32F && ph.decl.size == TargetSize::Scaled);
            // Clear so that a target read before its first write (previous-frame channels) holds zeros.
            if (f == gpu::Format::Depth32F) {
                float one = 1.0f;
                glClearTexImage(ph.textures.back().id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, &one);
            } else {
                float zero[4] = {0, 0, 0, 0};
                glClearTexImage(ph.textures.back().id(), 0, GL_RGBA, GL_FLOAT, zero);
            }
        }
        ph.current = 0;
        TargetInfo info{name, ph.decl.format, e, copies, 0, ph.decl.description};
        info.bytes = ph.textures.front().bytes() * static_cast<size_t>(copies);
        targetInfo_.push_back(info);
    }
}

size_t PassGraph::targetBytes() const {
    size_t n = 0;
    for (const auto& t : targetInfo_) n += t.bytes;
    return n;
}

const gpu::Texture2D* PassGraph::target(const std::string& name) const {
    auto it = physical_.find(name);
    if (it == physical_.end()) return nullptr;
    return &it->second.textures[static_cast<size_t>(it->second.current)];
}

bool PassGraph::setEnabled(const std::string& pass, bool enabled) {
    for (size_t i = 0; i < passes_.size(); ++i)
        if (passes_[i].decl.name == pass) {
            passes_[i].enabled = enabled;
            timings_[i].enabled = enabled;
            return true;
        }
    return false;
}

bool PassGraph::isEnabled(const std::string& pass) const {
    for (const auto& p : passes_)
        if (p.decl.name == pass) return p.enabled;
    return false;
}

void PassGraph::bindOutputs(const GraphPass& p, std::vector<int>& writeIndex) {
    writeIndex.clear();
    int colour = 0;
    glNamedFramebufferTexture(fbo_.id(), GL_DEPTH_ATTACHMENT, 0, 0);
    for (int i = 0; i < 8; ++i)
        glNamedFramebufferTexture(fbo_.id(), static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i), 0, 0);
    for (const auto& name : p.decl.outputs) {
        Physical& ph = physical_.at(name);
        // A target this pass also reads is written into its other copy (ping-pong).
        int w = ph.readAndWritten &&
                        std::find(p.decl.inputs.begin(), p.decl.inputs.end(), name) != p.decl.inputs.end()
                    ? 1 - ph.current
                    : ph.current;
        writeIndex.push_back(w);
        const gpu::Texture2D& tex = ph.textures[static_cast<size_t>(w)];
        if (tex.format() == gpu::Format::Depth32F)
            fbo_.attachDepth(tex);
        else
            fbo_.attachColor(colour++, tex);
    }
    fbo_.setDrawBuffers(colour);
    fbo_.bind();
}

void PassGraph::execute() {
    std::vector<int> writeIndex;
    for (size_t i = 0; i < passes_.size(); ++i) {
        GraphPass& p = passes_[i];
        PassTiming& t = timings_[i];
        auto cpu0 = std::chrono::steady_clock::now();
        bool passThrough = !p.enabled;
        if (passThrough) {
            // Disabled: copy the first input into the first output when they differ; else leave it as it is.
            if (p.decl.inputs.empty() || p.decl.outputs.empty() ||
                p.decl.inputs.front() == p.decl.outputs.front() || !copy_) {
                t.gpuMs = 0.0;
                t.cpuMs = 0.0;
                continue;
            }
        }
        PassContext ctx{*this, {}, {}};
        for (const auto& name : p.decl.inputs) ctx.inputs[name] = target(name);
        queries_[i].begin();
        bindOutputs(p, writeIndex);
        const Physical& first = physical_.at(p.decl.outputs.front());
        ctx.extent = extentOf(first.decl);
        glViewport(0, 0, ctx.extent.width, ctx.extent.height);
        if (passThrough) {
            copy_(*ctx.inputs.at(p.decl.inputs.front()), ctx.extent);
        } else {
            p.execute(ctx);
        }
        queries_[i].end();
        for (size_t o = 0; o < p.decl.outputs.size(); ++o)
            physical_.at(p.decl.outputs[o]).current = writeIndex[o];
        auto cpu1 = std::chrono::steady_clock::now();
        t.cpuMs = std::chrono::duration<double, std::milli>(cpu1 - cpu0).count();
        double g = queries_[i].lastMs();
        if (g >= 0.0) {
            t.gpuMs = g;
            t.gpuHistory.push_back(static_cast<float>(g));
            if (t.gpuHistory.size() > 120) t.gpuHistory.pop_front();
        }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

} // namespace easel::render
