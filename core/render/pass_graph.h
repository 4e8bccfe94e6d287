#pragma once
// The pass graph: passes declare named inputs and outputs; the graph orders them, allocates only the
// targets its passes use, ping-pongs a target that a pass both reads and writes, shares one texture between
// targets whose lifetimes in the frame do not overlap, times every pass (GPU timer query + CPU), lets any
// pass be switched off, and exposes every kept target to the debug view.
//
// Sharing: a target lives from the first pass that writes it to the last pass that reads or writes it
// (in pass order, counting only what the active passes and the pass-throughs of inactive ones touch; a pass
// is active when it is enabled and not skipped).
// Two targets of the same format, size and filtering whose lifetimes are disjoint (one ends strictly
// before the other starts) may use the same texture. Never shared: a target read before it is written in
// the frame (it carries the previous frame), a target no pass writes, and the kept targets (read after the
// frame: the output, the debug view's target), which therefore hold their contents when the frame ends.
#include "gpu/resources.h"
#include "style/style.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace easel::render {

gpu::Format toGpuFormat(TargetFormat f);

struct Extent {
    int width = 1, height = 1;
    friend bool operator==(Extent, Extent) = default;
};

class PassGraph;

// What a pass sees while it executes: its inputs (textures to read) and its framebuffer (outputs bound).
struct PassContext {
    const PassGraph& graph;
    std::map<std::string, const gpu::Texture2D*> inputs;
    Extent extent; // size of the outputs
};

struct GraphPass {
    PassDecl decl;
    // Draws with the outputs bound as the current framebuffer (colour attachments in declared order, depth
    // if the pass writes `depth`) and the viewport set to their size.
    std::function<void(PassContext&)> execute;
    bool enabled = true;  // the user's switch (debug panel, tests)
    bool skipped = false; // the renderer's, per frame: nothing in the scene drives the pass's controls
    bool active() const { return enabled && !skipped; }
};

struct PassTiming {
    std::string name;
    std::string label;
    bool enabled = true;
    bool skipped = false;
    double gpuMs = 0.0;           // last completed GPU measurement
    double cpuMs = 0.0;           // CPU time of the last execution (command submission)
    std::deque<float> gpuHistory; // last frames, for plots
};

struct TargetInfo {
    std::string name;
    TargetFormat format;
    Extent extent;
    int copies = 1;   // 2 when ping-ponged
    size_t bytes = 0; // of its own copies, whether or not they are shared
    std::string description;
    std::vector<std::string> sharesWith;  // targets using one of its textures at other times in the frame
    TargetKind kind = TargetKind::Data;   // as declared (TargetDecl::kind)
    TargetSize size = TargetSize::Scaled; // as declared
};

class PassGraph {
  public:
    // Declares the passes and the available target declarations, then allocates for the two sizes.
    // Throws std::runtime_error when a pass reads a target no earlier pass (or the previous frame) writes,
    // or names an undeclared target.
    void build(std::vector<GraphPass> passes, const std::vector<TargetDecl>& targets, Extent scaled,
               Extent output);
    void resize(Extent scaled, Extent output);
    void execute();

    // The texture holding a target's latest contents; nullptr if the graph has no such target or, for a
    // shared target, once another target has written its texture (after the frame, only kept and unshared
    // targets are sure to be held: keep the ones to be read or shown then).
    const gpu::Texture2D* target(const std::string& name) const;
    bool has(const std::string& name) const { return physical_.count(name) != 0; }
    // The target that last wrote the texture `name` uses, when that is another target (else empty).
    std::string overwrittenBy(const std::string& name) const;
    const std::vector<TargetInfo>& targets() const { return targetInfo_; }
    // Bytes of the textures allocated (shared textures counted once) and their number.
    size_t targetBytes() const;
    size_t textureCount() const { return slots_.size(); }

    // Targets whose contents must survive the frame (never shared). Takes effect at the next execute().
    void setKept(std::set<std::string> names);
    const std::set<std::string>& kept() const { return kept_; }
    // Sharing on (the default) or off (every target has textures of its own).
    void setSharing(bool on);
    bool sharing() const { return sharing_; }
    const std::vector<GraphPass>& passes() const { return passes_; }
    std::vector<PassTiming>& timings() { return timings_; }
    const std::vector<PassTiming>& timings() const { return timings_; }
    bool setEnabled(const std::string& pass, bool enabled);
    bool isEnabled(const std::string& pass) const;
    // Skips a pass for the frames to come (as a disabled one: passed through or left out), whatever its
    // enabled state; the renderer skips a pass whose effects no live control drives.
    bool setSkipped(const std::string& pass, bool skipped);
    bool isSkipped(const std::string& pass) const;
    Extent scaledExtent() const { return scaled_; }
    Extent outputExtent() const { return output_; }
    bool built() const { return !passes_.empty(); }

    // Copies (resamples) `from` into the bound framebuffer; used by disabled passes to pass their first input
    // through to their first output, so that switching a pass off never leaves a target stale.
    void setCopyFunction(std::function<void(const gpu::Texture2D& from, Extent to)> copy) {
        copy_ = std::move(copy);
    }

  private:
    struct Physical {
        TargetDecl decl;
        std::vector<size_t> slots; // indices into slots_: 1 or 2 (ping-pong)
        int current = 0;           // index (into slots) holding the latest contents
        bool readAndWritten = false;
    };
    struct SlotKey {
        Extent extent;
        gpu::Format format = gpu::Format::RGBA8;
        bool linearFilter = false;
        friend bool operator==(const SlotKey&, const SlotKey&) = default;
    };
    struct Slot {
        SlotKey key;
        gpu::Texture2D texture;
        std::string owner; // the target that last wrote it
    };
    struct Plan {
        std::vector<SlotKey> slots;
        std::map<std::string, std::vector<size_t>> assignment; // target -> slot per copy
        friend bool operator==(const Plan&, const Plan&) = default;
    };
    Plan plan() const;
    int indexOf(const std::string& pass) const; // -1 when no pass has that name
    void allocate(bool reuse = false);
    void replanIfNeeded();
    SlotKey keyOf(const TargetDecl& d) const;
    Extent extentOf(const TargetDecl& d) const {
        if (d.size == TargetSize::Fixed) return {std::max(d.width, 1), std::max(d.height, 1)};
        return d.size == TargetSize::Output ? output_ : scaled_;
    }
    // Attaches `outputs` (of pass p) for writing; writeIndex gets the copy each one writes.
    void bindOutputs(const GraphPass& p, const std::vector<std::string>& outputs,
                     std::vector<int>& writeIndex);

    std::vector<GraphPass> passes_;
    std::map<std::string, Physical> physical_;
    std::vector<Slot> slots_;
    Plan plan_;
    bool planDirty_ = false;
    std::set<std::string> kept_;
    bool sharing_ = true;
    std::vector<TargetInfo> targetInfo_;
    std::vector<PassTiming> timings_;
    std::vector<gpu::TimerQuery> queries_;
    gpu::Framebuffer fbo_;
    Extent scaled_, output_;
    std::function<void(const gpu::Texture2D&, Extent)> copy_;
};

} // namespace easel::render
