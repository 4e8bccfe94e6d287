#pragma once
// The renderer: builds the pass graph for the active style (framework passes around the style's passes),
// draws the scene into the multi-target scene pass, runs the full-screen passes and presents any target.
// The same code serves the editor window and headless rendering.
#include "gpu/shader_library.h"
#include "io/image.h"
#include "render/mesh_cache.h"
#include "render/pass_graph.h"
#include "render/scene_pass.h"
#include "scene/camera_view.h"
#include "scene/live_controls.h"
#include "scene/scene.h"
#include "style/quality.h"
#include "style/style.h"

#include <map>
#include <optional>
#include <set>
#include <string>

namespace easel::render {

struct DebugView {
    std::string target = "output";
    glm::bvec4 channels{true, true, true, false}; // channel mask; a single channel shows as grey
    bool negative = false;                        // signed view: positive blue, negative red
    bool toSrgb = false;                          // encode linear values for display
    bool lab = false;                             // CIE Lab view
    float exposure = 1.0f;
    // Overlay of one control channel on the shown image (positive blue, negative red), for painting.
    std::string overlayTarget; // e.g. "pigmentCtrl"; empty = none
    int overlayComponent = 0;  // 0 = R, 1 = G, 2 = B
};

struct RenderCounts {
    size_t framesRendered = 0;
    size_t graphBuilds = 0;
    size_t targetsAllocated = 0;
    size_t targetBytes = 0;
    size_t shaderVariants = 0;
    size_t shaderCompiles = 0;
    size_t passesSkipped = 0; // in the last frame: no live control drives them (PassDecl::skipUnless)
    // In the last frame: parameter uniforms compiled into the passes' programs as constants (see
    // Renderer::setBakePolicy), summed over the passes.
    size_t parametersBaked = 0;
    // In the last frame, under BakePolicy::WhenHeld: values left uniforms because they changed in that
    // frame, which the next frame bakes if they hold (the editor renders once more for them when idle).
    size_t parametersHeldBack = 0;
    UploadStats uploads;
    // Bytes uploaded for the last frame: from the end of the frame before (painted ranges the editor
    // uploads between frames) to the end of this one (primitives uploaded on first use).
    size_t frameBytesUploaded = 0;
};

class Renderer {
  public:
    explicit Renderer(gpu::ShaderLibrary& shaders);

    // Renders one frame of `scene` through `camera` at viewport size `viewport`, using the scene's style
    // and parameters. `renderScale` overrides the declared "renderScale" parameter when > 0.
    // Throws std::runtime_error (naming the style) when the style is unknown.
    void render(const Scene& scene, const ViewCamera& camera, Extent viewport, float renderScale = 0.0f);

    // Renders every scene in this style instead of the scene's own (the editor's viewport shading: the
    // framework without a style); empty: the scene's style. The scene and its parameters are unchanged.
    void setStyleOverride(std::string style) { styleOverride_ = std::move(style); }
    const std::string& styleOverride() const { return styleOverride_; }

    // Editor-only drawing over the presented image (render targets never contain it).
    struct EditorOverlay {
        const Scene* scene = nullptr;
        bool proxies = false;       // the proxies in translucent blue
        std::vector<int> selection; // these nodes get an orange outline
    };
    // Draws a target through the debug/present pass into an RGBA8 texture at viewport size, then the
    // editor overlay when given.
    const gpu::Texture2D& present(const DebugView& view, const EditorOverlay* overlay = nullptr);

    // Targets that must hold their contents after each frame, besides "output" (always kept): the ones to
    // be read or shown once the frame is done. Other targets may share textures with targets of disjoint
    // lifetime (render/pass_graph.h), so after the frame they may hold another target's data; the graph
    // then reports them as not held. A change takes effect at the next render() (and reallocates).
    void keepTargets(const std::set<std::string>& names);
    // Off: no target shares a texture, every target can be read after the frame (e.g. all AOVs).
    void setTargetSharing(bool on) { graph_.setSharing(on); }
    // Whether a target's contents are held now (after the frame: kept, or not shared).
    bool holds(const std::string& name) const { return graph_.target(name) != nullptr; }

    // Reads a target back as float RGBA, row 0 at the top. Throws when the graph has no such target, or
    // when another target has since reused its texture (keep it with keepTargets before rendering).
    Image readTarget(const std::string& name) const;
    // Reads the presented image (after present()).
    Image readPresented() const;
    // The display's view transform, applied by present() to colour targets shown in colour: a size^3 RGBA
    // lookup table (io/colour.h, ColourTransform::lut); size 0 = none (the identity).
    void setViewTransform(const std::vector<float>& lut, int size);
    bool hasViewTransform() const { return static_cast<bool>(viewLut_); }

    PassGraph& graph() { return graph_; }
    const PassGraph& graph() const { return graph_; }
    MeshCache& meshes() { return meshes_; }
    gpu::ShaderLibrary& shaders() { return shaders_; }
    const std::string& styleName() const { return styleName_; }
    float renderScale() const { return renderScale_; }
    // The camera of the last frame (its projection made the depth target).
    const ViewCamera& camera() const { return camera_; }
    RenderCounts counts() const;

    // Speed/accuracy settings (style/quality.h). A different precision rebuilds the targets; the render
    // scale of `q` is not applied here (pass it to render(), or set the scene's renderScale).
    void setQuality(const RenderQuality& q);
    const RenderQuality& quality() const { return quality_; }

    // The control channels live in the last frame (scene/live_controls.h): passes compute only their effects
    // and skip when none of theirs is (PassDecl::controls). On, every channel counts as live, as in a scene
    // that paints all of them: for comparisons and for what a fully art-directed scene costs.
    const ControlSet& liveControls() const { return live_; }
    void setAllControlsLive(bool on) { allControlsLive_ = on; }
    bool allControlsLive() const { return allControlsLive_; }
    // A number uniform that a pass's shader lets be compiled in (gpu::ShaderLibrary::bakeableUniforms) is
    // compiled into the pass's program as a constant, so that the loops it
    // sizes get fixed counts: the same image, faster on llvmpipe. WhenHeld (the default, for the editor and
    // sequences): once the value has held since an earlier frame, so a value that is changing (a slider
    // being dragged, an animated parameter) stays a uniform and compiles nothing. Always (a single frame):
    // from the first frame. At most kMaxBakedVariants sets of baked values are compiled per pass; later
    // ones stay uniforms. Off: every value is a uniform (for comparisons and tests).
    enum class BakePolicy { Off, WhenHeld, Always };
    void setBakePolicy(BakePolicy p) { bakePolicy_ = p; }
    BakePolicy bakePolicy() const { return bakePolicy_; }
    static constexpr size_t kMaxBakedVariants = 8;

    // Drops GPU copies of meshes and textures. render() does it when given another Scene object than the
    // last frame's (Scene::serial); call it when a scene's topology changes in place.
    void invalidateScene();

    // Depth range (view distances mapped to 0 and 1) derived from the scene bounds and the camera.
    static glm::vec2 depthRange(const Scene& scene, const ViewCamera& camera, float margin);

  private:
    void drawProxyOverlay(const Scene& scene);
    void drawSelectionOutline(const Scene& scene, const std::vector<int>& selection);
    // Draws, with `prog` bound and u_modelViewProj set, every primitive of the visible nodes for which
    // keepNode(node index) and keepPrimitive(primitive) hold.
    template <class KeepNode, class KeepPrimitive>
    void drawNodes(const Scene& scene, const gpu::Program& prog, KeepNode keepNode,
                   KeepPrimitive keepPrimitive);
    void ensureGraph(const StyleDecl& style, Extent scaled, Extent output);
    void runFullscreen(const PassDecl& pass, PassContext& ctx);
    void setParameters(const gpu::Program& program) const;
    // The value the uniform u_<name> of a Float or Int parameter gets this frame (x render scale where the
    // parameter scales with it); nullopt for other parameters and unknown names.
    std::optional<float> numberUniform(const ParamDecl& d) const;
    void bakeParameters(const PassDecl& pass, std::vector<std::string>& defines);
    void updatePaper();

    gpu::ShaderLibrary& shaders_;
    PassGraph graph_;
    MeshCache meshes_;
    ScenePass scenePass_;
    gpu::Texture2D paper_;
    std::string paperSource_ = "<none>";
    gpu::Texture2D present_;
    gpu::Framebuffer presentFbo_;
    gpu::Texture2D selectionMask_; // allocated only while something is selected
    gpu::Framebuffer selectionFbo_;
    gpu::VertexArray emptyVao_;

    // Per frame
    const Scene* scene_ = nullptr;
    const StyleDecl* style_ = nullptr;
    ViewCamera camera_;
    gpu::Texture3D viewLut_;
    Extent viewport_;
    float renderScale_ = 1.0f;
    glm::vec2 depthRange_{0.0f, 1.0f};
    glm::mat4 previousViewProj_{1.0f};
    std::string styleName_;
    std::string styleOverride_;
    size_t frames_ = 0, graphBuilds_ = 0;
    uint64_t sceneSerial_ = 0; // Scene::serial of the last frame's scene
    size_t bytesUploadedBefore_ = 0, frameBytesUploaded_ = 0;
    RenderQuality quality_;
    ControlSet live_;
    bool allControlsLive_ = false;
    BakePolicy bakePolicy_ = BakePolicy::WhenHeld;
    struct Held {
        float value = 0.0f;
        size_t since = 0; // the frame it took this value
    };
    std::map<std::string, std::map<std::string, Held>> held_; // pass and shader -> uniform -> value
    std::map<std::string, std::set<std::string>> bakedSets_;  // pass and shader -> baked sets compiled
    size_t parametersBaked_ = 0, parametersHeldBack_ = 0;     // this frame
    TargetPrecision builtPrecision_ = TargetPrecision::Declared;
};

} // namespace easel::render
