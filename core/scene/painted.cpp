#include "scene/painted.h"

namespace easel {

bool PaintedChannels::anyPainted() const {
    for (const auto& m : maps_)
        if (!m.empty()) return true;
    return false;
}

std::vector<glm::vec3>& PaintedChannels::ensure(ControlMap m, size_t vertexCount) {
    auto& values = maps_[idx(m)];
    if (values.size() != vertexCount) values.resize(vertexCount, glm::vec3(0.0f));
    return values;
}

void PaintedChannels::clearAll() {
    for (int m = 0; m < kControlMapCount; ++m) clear(static_cast<ControlMap>(m));
}

size_t PaintedChannels::bytes() const {
    size_t n = 0;
    for (const auto& m : maps_) n += m.capacity() * sizeof(glm::vec3);
    return n;
}

bool PaintKeys::empty() const {
    return keyCount() == 0;
}

size_t PaintKeys::keyCount() const {
    size_t n = 0;
    for (const auto& m : maps) n += m.size();
    return n;
}

size_t PaintKeys::bytes() const {
    size_t n = 0;
    for (const auto& m : maps)
        for (const auto& k : m)
            n += k.vertices.capacity() * sizeof(uint32_t) + k.values.capacity() * sizeof(glm::vec3);
    return n;
}

} // namespace easel
