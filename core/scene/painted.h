#pragma once
// Painted (mapped) control values and their keyframes. GL-free.
#include "scene/control.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace easel {

// Per-vertex signed RGB values for each of the four control maps. A map that was never painted holds no
// memory at all; painting allocates that one map, sized to the vertex count.
class PaintedChannels {
  public:
    bool painted(ControlMap m) const { return !maps_[idx(m)].empty(); }
    bool anyPainted() const;
    const std::vector<glm::vec3>& values(ControlMap m) const { return maps_[idx(m)]; }
    // Allocates the map (zero-filled) on first use.
    std::vector<glm::vec3>& ensure(ControlMap m, size_t vertexCount);
    void clear(ControlMap m) { std::vector<glm::vec3>().swap(maps_[idx(m)]); }
    void clearAll();
    glm::vec3 value(ControlMap m, size_t v) const { return painted(m) ? maps_[idx(m)][v] : glm::vec3(0.0f); }
    size_t bytes() const;
    friend bool operator==(const PaintedChannels&, const PaintedChannels&) = default;

  private:
    static size_t idx(ControlMap m) { return static_cast<size_t>(m); }
    std::array<std::vector<glm::vec3>, kControlMapCount> maps_;
};

enum class Interpolation { Step, Linear, Smooth };

// One key of one control map: only the vertices whose value is non-zero are stored (sparse); every other
// vertex is 0 at this key.
struct PaintKey {
    double time = 0.0;                                   // seconds
    Interpolation interpolation = Interpolation::Linear; // how to go from this key to the next
    std::vector<uint32_t> vertices;                      // sorted ascending
    std::vector<glm::vec3> values;                       // same length as vertices
    friend bool operator==(const PaintKey&, const PaintKey&) = default;
};

// Keys per control map, sorted by time. A map without keys is not animated and keeps its painted values.
struct PaintKeys {
    std::array<std::vector<PaintKey>, kControlMapCount> maps;
    bool empty() const;
    size_t keyCount() const;
    size_t bytes() const;
    friend bool operator==(const PaintKeys&, const PaintKeys&) = default;
};

} // namespace easel
