#pragma once
// The pass graph: passes declare named inputs and outputs; the graph orders them, allocates only the
// targets its passes use, ping-pongs a target that a pass both reads and writes, times every pass (GPU timer
// query + CPU), lets any pass be switched off, and exposes every target to the debug view.
#include "gpu/resources.h"
#include "style/style.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <memory>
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
    bool enabled = true;
};

struct PassTiming {
    std::string name;
    std::string label;
    bool enabled = true;
    double gpuMs = 0.0;           // last completed GPU measurement
    double cpuMs = 0.0;           // CPU time of the last execution (command submission)
    std::deque<float> gpuHistory; // last frames, for plots
};

struct TargetInfo {
    std::string name;
    TargetFormat format;
    Extent extent;
    int copies = 1; // 2 when ping-ponged
    size_t bytes = 0;
    std::string description;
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

    // The latest texture written to a target this frame (nullptr if the graph has no such target).
    const gpu::Texture2D* target(const std::string& name) const;
    const std::vector<TargetInfo>& targets() const { return targetInfo_; }
    size_t targetBytes() const;
    const std::vector<GraphPass>& passes() const { return passes_; }
    std::vector<PassTiming>& timings() { return timings_; }
    const std::vector<PassTiming>& timings() const { return timings_; }
    bool setEnabled(const std::string& pass, bool enabled);
    bool isEnabled(const std::string& pass) const;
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
        std::vector<gpu::Texture2D> textures; // 1 or 2 (ping-pong)
        int current = 0;                      // index holding the latest contents
        bool readAndWritten = false;
    };
    void allocate();
    Extent extentOf(const TargetDecl& d) const {
        if (d.size == TargetSize::Fixed) return {std::max(d.width, 1), std::max(d.height, 1)};
        return d.size == TargetSize::Output ? output_ : scaled_;
    }
    void bindOutputs(const GraphPass& p, std::vector<int>& writeIndex);

    std::vector<GraphPass> passes_;
    std::map<std::string, Physical> physical_;
    std::vector<TargetInfo> targetInfo_;
    std::vector<PassTiming> timings_;
    std::vector<gpu::TimerQuery> queries_;
    gpu::Framebuffer fbo_;
    Extent scaled_, output_;
    std::function<void(const gpu::Texture2D&, Extent)> copy_;
};

} // namespace easel::render
