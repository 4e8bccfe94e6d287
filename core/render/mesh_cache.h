#pragma once
// GPU copies of the scene's primitives. Uploads a primitive once; afterwards only changed ranges of its
// painted control values, and the positions and normals of a skinned or morphed primitive when its pose
// changed (Primitive::poseVersion). A control map that was never painted has no buffer: the shader reads a
// constant 0.
#include "gpu/resources.h"
#include "scene/scene.h"

#include <array>
#include <map>

namespace easel::render {

struct GpuPrimitive {
    gpu::VertexArray vao;
    gpu::Buffer positions, normals, texcoords, colors, indices;
    gpu::Buffer tangents; // attribute 8 (xyz, w = handedness); empty = constant 0 (derivative frame)
    std::array<gpu::Buffer, kControlMapCount> controls; // empty = constant 0
    GLsizei indexCount = 0;
    size_t vertexCount = 0;
    uint64_t serial = 0;          // the Primitive::serial it was uploaded from
    uint64_t poseVersion = 0;     // the Primitive::poseVersion the positions and normals hold
    bool dynamicGeometry = false; // positions and normals can be updated (the primitive deforms)
};

struct UploadStats {
    size_t primitivesUploaded = 0; // whole-primitive uploads
    size_t controlRangeUploads = 0;
    size_t poseUploads = 0; // positions + normals of a deformed primitive whose pose changed
    size_t bytesUploaded = 0;
    size_t staleReplaced = 0; // entries found at a primitive's address but made for another primitive
};

class MeshCache {
  public:
    // The GPU primitive, uploaded on first use; a deformed one's positions and normals re-uploaded when its
    // pose changed since.
    GpuPrimitive& get(const Primitive& p);
    // Uploads vertices [first, first + count) of one painted map (allocating its buffer on first paint).
    void updateControls(const Primitive& p, ControlMap map, size_t first, size_t count);
    // Re-uploads all painted maps of a primitive (after undo of a large change, keyframe evaluation...).
    void updateAllControls(const Primitive& p);
    void clear() { cache_.clear(); }
    size_t size() const { return cache_.size(); }
    const UploadStats& stats() const { return stats_; }
    size_t gpuBytes() const;

  private:
    void upload(GpuPrimitive& g, const Primitive& p);
    void uploadPose(GpuPrimitive& g, const Primitive& p);
    std::map<const Primitive*, GpuPrimitive> cache_;
    UploadStats stats_;
};

} // namespace easel::render
