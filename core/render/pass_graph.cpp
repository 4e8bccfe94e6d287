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
        timings_.push_back({p.decl.name, p.decl.label, p.enabled, p.skipped, 0.0, 0.0, {}});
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

namespace {

// An inactive (disabled or skipped) pass copies its first input into its first output when they differ (see
// execute()).
bool passesThrough(const GraphPass& p, bool canCopy) {
    return !p.active() && canCopy && !p.decl.inputs.empty() && !p.decl.outputs.empty() &&
           p.decl.inputs.front() != p.decl.outputs.front();
}

} // namespace

PassGraph::SlotKey PassGraph::keyOf(const TargetDecl& d) const {
    gpu::Format f = toGpuFormat(d.format);
    // Point sampling: passes fetch texels explicitly; resampling passes filter in the shader.
    return {extentOf(d), f, f != gpu::Format::Depth32F && d.size == TargetSize::Scaled};
}

PassGraph::Plan PassGraph::plan() const {
    // Lifetimes in pass order, from what each pass touches this frame.
    struct Life {
        int firstWrite = -1, firstRead = -1, last = -1;
    };
    std::map<std::string, Life> life;
    for (size_t i = 0; i < passes_.size(); ++i) {
        const GraphPass& p = passes_[i];
        std::vector<std::string> reads, writes;
        if (p.active()) {
            reads = p.decl.inputs;
            writes = p.decl.outputs;
        } else if (passesThrough(p, static_cast<bool>(copy_))) {
            reads = {p.decl.inputs.front()};
            writes = {p.decl.outputs.front()};
        }
        const int at = static_cast<int>(i);
        for (const auto& r : reads) {
            Life& l = life[r];
            if (l.firstRead < 0) l.firstRead = at;
            l.last = at;
        }
        for (const auto& w : writes) {
            Life& l = life[w];
            if (l.firstWrite < 0) l.firstWrite = at;
            l.last = at;
        }
    }
    Plan out;
    struct Item {
        int start, end;
        std::string name;
    };
    std::vector<Item> shared;
    for (const auto& [name, ph] : physical_) {
        auto it = life.find(name);
        // Written before it is first read (a pass reading its own output before any earlier pass wrote it
        // reads the previous frame's contents).
        bool share = sharing_ && !kept_.count(name) && it != life.end() && it->second.firstWrite >= 0 &&
                     (it->second.firstRead < 0 || it->second.firstRead > it->second.firstWrite);
        if (share) {
            shared.push_back({it->second.firstWrite, it->second.last, name});
            continue;
        }
        for (int c = 0; c < (ph.readAndWritten ? 2 : 1); ++c) {
            out.assignment[name].push_back(out.slots.size());
            out.slots.push_back(keyOf(ph.decl));
        }
    }
    std::sort(shared.begin(), shared.end(), [](const Item& a, const Item& b) {
        return a.start != b.start ? a.start < b.start : a.name < b.name;
    });
    // A slot is free for a target once the last target using it ended strictly before the target starts
    // (a pass never reads the texture it writes). Unshared slots stay busy for the whole frame.
    std::vector<int> busyUntil(out.slots.size(), static_cast<int>(passes_.size()));
    for (const Item& item : shared) {
        const Physical& ph = physical_.at(item.name);
        const SlotKey key = keyOf(ph.decl);
        for (int c = 0; c < (ph.readAndWritten ? 2 : 1); ++c) {
            size_t s = 0;
            while (s < out.slots.size() && !(out.slots[s] == key && busyUntil[s] < item.start)) ++s;
            if (s == out.slots.size()) {
                out.slots.push_back(key);
                busyUntil.push_back(item.end);
            }
            busyUntil[s] = item.end;
            out.assignment[item.name].push_back(s);
        }
    }
    return out;
}

void PassGraph::allocate(bool reuse) {
    Plan next = plan();
    // On a replan (same sizes), a target with textures of its own before and after keeps them, contents
    // and all: a previous-frame target keeps its history when the kept set changes.
    auto exclusive = [](const Plan& p, size_t slot) {
        int users = 0;
        for (const auto& [name, slots] : p.assignment)
            users += static_cast<int>(std::count(slots.begin(), slots.end(), slot));
        return users == 1;
    };
    std::vector<Slot> old = std::move(slots_);
    slots_.clear();
    slots_.resize(next.slots.size());
    std::vector<bool> filled(next.slots.size(), false);
    std::set<std::string> keptContents;
    if (reuse)
        for (const auto& [name, slots] : next.assignment) {
            auto was = plan_.assignment.find(name);
            if (was == plan_.assignment.end() || was->second.size() != slots.size()) continue;
            bool all = true;
            for (size_t c = 0; c < slots.size(); ++c)
                all = all && exclusive(next, slots[c]) && exclusive(plan_, was->second[c]) &&
                      was->second[c] < old.size() && old[was->second[c]].key == next.slots[slots[c]];
            if (!all) continue;
            for (size_t c = 0; c < slots.size(); ++c) {
                slots_[slots[c]] = std::move(old[was->second[c]]);
                filled[slots[c]] = true;
            }
            keptContents.insert(name);
        }
    plan_ = std::move(next);
    planDirty_ = false;
    for (size_t i = 0; i < plan_.slots.size(); ++i) {
        if (filled[i]) continue;
        const SlotKey& key = plan_.slots[i];
        Slot s{key, gpu::Texture2D(key.extent.width, key.extent.height, key.format, key.linearFilter), {}};
        // Clear so that a target read before its first write (previous-frame channels) holds zeros.
        if (key.format == gpu::Format::Depth32F) {
            float one = 1.0f;
            glClearTexImage(s.texture.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, &one);
        } else {
            float zero[4] = {0, 0, 0, 0};
            glClearTexImage(s.texture.id(), 0, GL_RGBA, GL_FLOAT, zero);
        }
        slots_[i] = std::move(s);
    }
    targetInfo_.clear();
    for (auto& [name, ph] : physical_) {
        ph.slots = plan_.assignment.at(name);
        if (!keptContents.count(name)) ph.current = 0;
        const int copies = static_cast<int>(ph.slots.size());
        TargetInfo info{name, ph.decl.format, extentOf(ph.decl), copies, 0, ph.decl.description,
                        {},   ph.decl.kind,   ph.decl.size};
        info.bytes = slots_[ph.slots.front()].texture.bytes() * static_cast<size_t>(copies);
        for (const auto& [other, slots] : plan_.assignment)
            if (other != name && std::find_first_of(slots.begin(), slots.end(), ph.slots.begin(),
                                                    ph.slots.end()) != slots.end())
                info.sharesWith.push_back(other);
        targetInfo_.push_back(info);
    }
}

void PassGraph::replanIfNeeded() {
    if (!planDirty_) return;
    planDirty_ = false;
    if (plan() != plan_) allocate(true);
}

void PassGraph::setKept(std::set<std::string> names) {
    if (names == kept_) return;
    kept_ = std::move(names);
    planDirty_ = true;
}

void PassGraph::setSharing(bool on) {
    if (on == sharing_) return;
    sharing_ = on;
    planDirty_ = true;
}

size_t PassGraph::targetBytes() const {
    size_t n = 0;
    for (const auto& s : slots_) n += s.texture.bytes();
    return n;
}

const gpu::Texture2D* PassGraph::target(const std::string& name) const {
    auto it = physical_.find(name);
    if (it == physical_.end()) return nullptr;
    const Slot& s = slots_[it->second.slots[static_cast<size_t>(it->second.current)]];
    if (!s.owner.empty() && s.owner != name) return nullptr;
    return &s.texture;
}

std::string PassGraph::overwrittenBy(const std::string& name) const {
    auto it = physical_.find(name);
    if (it == physical_.end()) return {};
    const Slot& s = slots_[it->second.slots[static_cast<size_t>(it->second.current)]];
    return s.owner == name ? std::string() : s.owner;
}

int PassGraph::indexOf(const std::string& pass) const {
    for (size_t i = 0; i < passes_.size(); ++i)
        if (passes_[i].decl.name == pass) return static_cast<int>(i);
    return -1;
}

bool PassGraph::setEnabled(const std::string& pass, bool enabled) {
    const int i = indexOf(pass);
    if (i < 0) return false;
    GraphPass& p = passes_[static_cast<size_t>(i)];
    if (p.enabled != enabled) planDirty_ = true;
    p.enabled = timings_[static_cast<size_t>(i)].enabled = enabled;
    return true;
}

bool PassGraph::isEnabled(const std::string& pass) const {
    const int i = indexOf(pass);
    return i >= 0 && passes_[static_cast<size_t>(i)].enabled;
}

bool PassGraph::setSkipped(const std::string& pass, bool skipped) {
    const int i = indexOf(pass);
    if (i < 0) return false;
    GraphPass& p = passes_[static_cast<size_t>(i)];
    if (p.skipped != skipped) planDirty_ = true;
    p.skipped = timings_[static_cast<size_t>(i)].skipped = skipped;
    return true;
}

bool PassGraph::isSkipped(const std::string& pass) const {
    const int i = indexOf(pass);
    return i >= 0 && passes_[static_cast<size_t>(i)].skipped;
}

void PassGraph::bindOutputs(const GraphPass& p, const std::vector<std::string>& outputs,
                            std::vector<int>& writeIndex) {
    writeIndex.clear();
    int colour = 0;
    glNamedFramebufferTexture(fbo_.id(), GL_DEPTH_ATTACHMENT, 0, 0);
    for (int i = 0; i < 8; ++i)
        glNamedFramebufferTexture(fbo_.id(), static_cast<GLenum>(GL_COLOR_ATTACHMENT0 + i), 0, 0);
    for (const auto& name : outputs) {
        Physical& ph = physical_.at(name);
        // A target this pass also reads is written into its other copy (ping-pong).
        int w = ph.readAndWritten &&
                        std::find(p.decl.inputs.begin(), p.decl.inputs.end(), name) != p.decl.inputs.end()
                    ? 1 - ph.current
                    : ph.current;
        writeIndex.push_back(w);
        Slot& slot = slots_[ph.slots[static_cast<size_t>(w)]];
        slot.owner = name;
        const gpu::Texture2D& tex = slot.texture;
        if (tex.format() == gpu::Format::Depth32F)
            fbo_.attachDepth(tex);
        else
            fbo_.attachColor(colour++, tex);
    }
    fbo_.setDrawBuffers(colour);
    fbo_.bind();
}

void PassGraph::execute() {
    replanIfNeeded();
    std::vector<int> writeIndex;
    for (size_t i = 0; i < passes_.size(); ++i) {
        GraphPass& p = passes_[i];
        PassTiming& t = timings_[i];
        auto cpu0 = std::chrono::steady_clock::now();
        // Inactive: copy the first input into the first output when they differ; else leave it as it is.
        const bool passThrough = passesThrough(p, static_cast<bool>(copy_));
        if (!p.active() && !passThrough) {
            t.gpuMs = 0.0;
            t.cpuMs = 0.0;
            continue;
        }
        // A pass passed through reads its first input and writes its first output only, as plan() counts
        // it: its other outputs keep their textures and contents (binding them would flip a ping-pong
        // target to the copy nobody wrote, and leave undefined values in the rest).
        const std::vector<std::string> reads =
            passThrough ? std::vector<std::string>{p.decl.inputs.front()} : p.decl.inputs;
        const std::vector<std::string> writes =
            passThrough ? std::vector<std::string>{p.decl.outputs.front()} : p.decl.outputs;
        PassContext ctx{*this, {}, {}};
        for (const auto& name : reads) ctx.inputs[name] = target(name);
        queries_[i].begin();
        bindOutputs(p, writes, writeIndex);
        const Physical& first = physical_.at(writes.front());
        ctx.extent = extentOf(first.decl);
        glViewport(0, 0, ctx.extent.width, ctx.extent.height);
        if (passThrough) {
            copy_(*ctx.inputs.at(p.decl.inputs.front()), ctx.extent);
        } else {
            p.execute(ctx);
        }
        queries_[i].end();
        for (size_t o = 0; o < writes.size(); ++o) physical_.at(writes[o]).current = writeIndex[o];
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
