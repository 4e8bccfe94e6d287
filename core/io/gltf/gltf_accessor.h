#pragma once
// Internal to the glTF importer (gltf_import.cpp): reading accessors with every check their data needs
// before it is trusted, and the names and sizes of glTF component and element types. An import failure
// is a FileError; the importer prefixes it with the file's path.
#include "io/gltf/tinygltf_config.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace easel::gltfread {

// An import failure at a known place in the file: caught at the top and prefixed with the path.
struct FileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};
[[noreturn]] inline void fail(const std::string& message) {
    throw FileError(message);
}

// Refuses an index into an array of `count` elements that lies outside it, naming the field (`ptr`) and
// what the index names ("node", "texture" ...).
inline void checkIndex(int index, size_t count, const std::string& ptr, const char* what) {
    if (index < 0 || static_cast<size_t>(index) >= count)
        fail(ptr + ": " + what + " " + std::to_string(index) + " does not exist (" + std::to_string(count) +
             ")");
}

// "/<collection>/<i>", a JSON pointer to an element of a top-level array.
inline std::string indexed(const char* collection, size_t i) {
    return std::string("/") + collection + "/" + std::to_string(i);
}

inline size_t componentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return 4;
    default:
        return 0;
    }
}

inline const char* componentName(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
        return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return "FLOAT";
    default:
        return "unknown";
    }
}

inline const char* typeName(int type) {
    switch (type) {
    case TINYGLTF_TYPE_SCALAR:
        return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
        return "VEC2";
    case TINYGLTF_TYPE_VEC3:
        return "VEC3";
    case TINYGLTF_TYPE_VEC4:
        return "VEC4";
    case TINYGLTF_TYPE_MAT2:
        return "MAT2";
    case TINYGLTF_TYPE_MAT3:
        return "MAT3";
    case TINYGLTF_TYPE_MAT4:
        return "MAT4";
    default:
        return "unknown";
    }
}

// a + b and a * b in 64 bits, false when they wrap.
inline bool add64(uint64_t a, uint64_t b, uint64_t& out) {
    return !__builtin_add_overflow(a, b, &out);
}
inline bool mul64(uint64_t a, uint64_t b, uint64_t& out) {
    return !__builtin_mul_overflow(a, b, &out);
}

// An accessor without a buffer view is all zeros (before sparse substitution): no bytes of the file hold
// it, so its size is bounded by the bytes the file does have. It may hold as many bytes as all the file's
// buffers together (a sparse morph target of a mesh is as large as the mesh's own positions), or this
// many elements in a file with less data, and never more than kMaxZeroAccessorFloats floats.
constexpr uint64_t kMinZeroAccessorElements = 4096;
constexpr uint64_t kMaxZeroAccessorFloats = uint64_t(1) << 28;

// Reads accessors with every check the data needs before it is trusted: ranges of views and buffers,
// component types, strides, sparse substitutions. Every range is checked in 64-bit arithmetic with
// overflow tests before any memory is allocated or touched. `what` names the element that uses the
// accessor (a JSON pointer such as /meshes/0/primitives/1/attributes/POSITION).
// One component as a float: FLOAT as stored, the integer types normalised (glTF: signed ones clamped to -1).
inline float decodeComponent(const unsigned char* p, int type) {
    switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float f;
        std::memcpy(&f, p, 4);
        return f;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return static_cast<float>(*p) / 255.0f;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return static_cast<float>(v) / 65535.0f;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE:
        return std::max(static_cast<float>(static_cast<int8_t>(*p)) / 127.0f, -1.0f);
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p, 2);
        return std::max(static_cast<float>(v) / 32767.0f, -1.0f);
    }
    default:
        return 0.0f;
    }
}

class AccessorReader {
  public:
    explicit AccessorReader(const tinygltf::Model& model) : model_(model) {
        for (const auto& b : model.buffers) bufferBytes_ += b.data.size();
    }

    const tinygltf::Accessor& accessor(int index, const std::string& what) const {
        if (index < 0 || static_cast<size_t>(index) >= model_.accessors.size())
            fail(what + ": accessor " + std::to_string(index) + " does not exist (" +
                 std::to_string(model_.accessors.size()) + " accessors)");
        return model_.accessors[static_cast<size_t>(index)];
    }

    // `allowed` lists component types; `components` the element width (1 = SCALAR ... 4 = VEC4).
    std::vector<float> floats(int index, const std::vector<int>& componentCounts,
                              const std::vector<int>& allowed, const std::string& what,
                              int& components) const {
        const auto& a = accessor(index, what);
        const std::string where = what + ": accessor " + std::to_string(index);
        components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
        if (std::find(componentCounts.begin(), componentCounts.end(), components) == componentCounts.end())
            fail(where + ": wrong accessor type " + typeName(a.type));
        if (std::find(allowed.begin(), allowed.end(), a.componentType) == allowed.end())
            fail(where + ": wrong component type " + componentName(a.componentType));
        if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !a.normalized)
            fail(where + ": integer components must be normalized");
        const size_t count = checkRanges(a, where, components, false);
        std::vector<float> out(count * static_cast<size_t>(components), 0.0f);
        auto decode = [&](const unsigned char* src, float* dst) {
            for (int c = 0; c < components; ++c)
                dst[c] = decodeComponent(src + static_cast<size_t>(c) * componentSize(a.componentType),
                                         a.componentType);
        };
        forEachElement(a, components, out.data(), decode);
        for (size_t i = 0; i < out.size(); ++i)
            if (!std::isfinite(out[i]))
                fail(where + ": element " + std::to_string(i / static_cast<size_t>(components)) +
                     " is not a finite number (NaN or Inf)");
        return out;
    }

    // `primitiveIndices`: the indices of a primitive, whose buffer view must not have a byteStride.
    std::vector<uint32_t> indices(int index, const std::string& what, bool primitiveIndices) const {
        const auto& a = accessor(index, what);
        const std::string where = what + ": accessor " + std::to_string(index);
        if (a.type != TINYGLTF_TYPE_SCALAR)
            fail(where + ": wrong accessor type " + typeName(a.type) + " (indices must be SCALAR)");
        if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
            a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
            fail(where + ": wrong component type " + componentName(a.componentType) + " for indices");
        if (a.normalized) fail(where + ": indices cannot be normalized");
        const size_t count = checkRanges(a, where, 1, primitiveIndices);
        std::vector<uint32_t> out(count, 0);
        auto decode = [&](const unsigned char* src, uint32_t* dst) {
            switch (a.componentType) {
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                *dst = *src;
                break;
            case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                uint16_t v;
                std::memcpy(&v, src, 2);
                *dst = v;
                break;
            }
            default:
                std::memcpy(dst, src, 4);
            }
        };
        forEachElement(a, 1, out.data(), decode);
        return out;
    }

    // JOINTS_n: VEC4 of UNSIGNED_BYTE or UNSIGNED_SHORT, not normalized.
    std::vector<glm::u16vec4> joints(int index, const std::string& what) const {
        const auto& a = accessor(index, what);
        const std::string where = what + ": accessor " + std::to_string(index);
        if (a.type != TINYGLTF_TYPE_VEC4)
            fail(where + ": wrong accessor type " + typeName(a.type) + " (joints must be VEC4)");
        if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
            a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
            fail(where + ": wrong component type " + componentName(a.componentType) +
                 " for joints (UNSIGNED_BYTE or UNSIGNED_SHORT)");
        if (a.normalized) fail(where + ": joints cannot be normalized");
        const size_t count = checkRanges(a, where, 4, false);
        const size_t size = componentSize(a.componentType);
        std::vector<uint16_t> flat(count * 4, 0);
        auto decode = [&](const unsigned char* src, uint16_t* dst) {
            for (size_t c = 0; c < 4; ++c) dst[c] = static_cast<uint16_t>(readIndex(src + c * size, size));
        };
        forEachElement(a, 4, flat.data(), decode);
        std::vector<glm::u16vec4> out(count);
        for (size_t i = 0; i < count; ++i)
            out[i] = {flat[4 * i], flat[4 * i + 1], flat[4 * i + 2], flat[4 * i + 3]};
        return out;
    }

  private:
    // A buffer view, checked against its buffer (the bytes tinygltf actually holds).
    const tinygltf::BufferView& view(int index, const std::string& where) const {
        if (index < 0 || static_cast<size_t>(index) >= model_.bufferViews.size())
            fail(where + ": buffer view " + std::to_string(index) + " does not exist");
        const auto& v = model_.bufferViews[static_cast<size_t>(index)];
        if (v.buffer < 0 || static_cast<size_t>(v.buffer) >= model_.buffers.size())
            fail(where + ": buffer view " + std::to_string(index) + " refers to buffer " +
                 std::to_string(v.buffer) + ", which does not exist");
        const uint64_t size = model_.buffers[static_cast<size_t>(v.buffer)].data.size();
        if (v.byteOffset > size || v.byteLength > size - v.byteOffset)
            fail(where + " reads past the end of buffer " + std::to_string(v.buffer) + ": buffer view " +
                 std::to_string(index) + " covers bytes " + std::to_string(v.byteOffset) + " + " +
                 std::to_string(v.byteLength) + ", the buffer has " + std::to_string(size) +
                 " (missing or truncated buffer?)");
        return v;
    }

    const unsigned char* viewBytes(const tinygltf::BufferView& v) const {
        return model_.buffers[static_cast<size_t>(v.buffer)].data.data() + v.byteOffset;
    }

    static uint32_t readIndex(const unsigned char* p, size_t size) {
        if (size == 1) return *p;
        if (size == 2) {
            uint16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
    }

    // Every range the accessor reads, before anything is allocated; returns the element count.
    size_t checkRanges(const tinygltf::Accessor& a, const std::string& where, int components,
                       bool noStride) const {
        const uint64_t elemSize = componentSize(a.componentType) * static_cast<uint64_t>(components);
        if (elemSize == 0) fail(where + ": unknown component type " + std::to_string(a.componentType));
        const uint64_t count = a.count;
        if (count == 0) fail(where + ": count is 0 (an accessor has at least one element)");
        uint64_t floats = 0;
        if (!mul64(count, static_cast<uint64_t>(components), floats) ||
            floats > std::numeric_limits<uint32_t>::max())
            fail(where + ": " + std::to_string(count) + " elements are too many");
        if (a.bufferView >= 0) {
            const auto& v = view(a.bufferView, where);
            const std::string vw = "buffer view " + std::to_string(a.bufferView);
            if (noStride && v.byteStride != 0)
                fail(where + ": " + vw + " of primitive indices must not have a byteStride");
            const uint64_t stride = v.byteStride ? v.byteStride : elemSize;
            if (stride < elemSize)
                fail(where + ": byteStride " + std::to_string(stride) + " of " + vw +
                     " is smaller than an element (" + std::to_string(elemSize) + " bytes)");
            // byteOffset + stride * (count - 1) + elemSize <= view length.
            uint64_t span = 0, end = 0;
            const bool fits = mul64(stride, count - 1, span) && add64(span, elemSize, span) &&
                              add64(span, a.byteOffset, end) && end <= v.byteLength;
            if (!fits)
                fail(where + " reads past the end of " + vw + ": " + std::to_string(count) +
                     " elements do not fit in buffer view " + std::to_string(a.bufferView) + " (byteOffset " +
                     std::to_string(a.byteOffset) + ", stride " + std::to_string(stride) + ", the view has " +
                     std::to_string(v.byteLength) + " bytes)");
        } else {
            uint64_t bytes = 0;
            const bool fits = mul64(count, elemSize, bytes) && floats <= kMaxZeroAccessorFloats &&
                              (bytes <= bufferBytes_ || count <= kMinZeroAccessorElements);
            if (!fits)
                fail(where + ": " + std::to_string(count) + " elements of " + std::to_string(elemSize) +
                     " bytes without a buffer view are more than the file's buffers hold (" +
                     std::to_string(bufferBytes_) + " bytes)");
        }
        if (a.sparse.isSparse) {
            const std::string sp = where + " sparse";
            if (a.sparse.count <= 0 || static_cast<uint64_t>(a.sparse.count) > count)
                fail(sp + " count " + std::to_string(a.sparse.count) + " is out of range (1 to " +
                     std::to_string(count) + ")");
            if (a.sparse.indices.byteOffset < 0 || a.sparse.values.byteOffset < 0)
                fail(sp + ": negative byteOffset");
            const uint64_t n = static_cast<uint64_t>(a.sparse.count);
            const uint64_t isz = componentSize(a.sparse.indices.componentType);
            if (isz == 0 || a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ||
                a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
                a.sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT)
                fail(sp + " indices have a wrong component type " +
                     componentName(a.sparse.indices.componentType));
            const auto& iv = view(a.sparse.indices.bufferView, sp + " indices");
            const auto& vv = view(a.sparse.values.bufferView, sp + " values");
            uint64_t ibytes = 0, vbytes = 0, iend = 0, vend = 0;
            if (!mul64(n, isz, ibytes) ||
                !add64(ibytes, static_cast<uint64_t>(a.sparse.indices.byteOffset), iend) ||
                iend > iv.byteLength)
                fail(sp + " indices read past the end of buffer view " +
                     std::to_string(a.sparse.indices.bufferView));
            if (!mul64(n, elemSize, vbytes) ||
                !add64(vbytes, static_cast<uint64_t>(a.sparse.values.byteOffset), vend) ||
                vend > vv.byteLength)
                fail(sp + " values read past the end of buffer view " +
                     std::to_string(a.sparse.values.bufferView));
            const unsigned char* ib = viewBytes(iv) + a.sparse.indices.byteOffset;
            for (uint64_t k = 0; k < n; ++k) {
                const uint32_t target = readIndex(ib + k * isz, isz);
                if (target >= count)
                    fail(sp + " index " + std::to_string(target) + " is out of range (" +
                         std::to_string(count) + " elements)");
                if (k > 0 && target <= readIndex(ib + (k - 1) * isz, isz))
                    fail(sp + " indices are not strictly increasing (at substitution " + std::to_string(k) +
                         ")");
            }
        }
        return static_cast<size_t>(count);
    }

    // Decodes every element into `out` (sized count * components); the ranges were checked.
    template <typename T, typename Decode>
    void forEachElement(const tinygltf::Accessor& a, int components, T* out, Decode decode) const {
        const size_t elemSize = componentSize(a.componentType) * static_cast<size_t>(components);
        if (a.bufferView >= 0) {
            const auto& v = model_.bufferViews[static_cast<size_t>(a.bufferView)];
            const unsigned char* base = viewBytes(v) + a.byteOffset;
            const size_t stride = v.byteStride ? v.byteStride : elemSize;
            if (stride == elemSize && std::is_same_v<T, float> &&
                a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
                std::memcpy(out, base, a.count * elemSize);
            } else {
                for (size_t i = 0; i < a.count; ++i)
                    decode(base + i * stride, out + i * static_cast<size_t>(components));
            }
        }
        if (a.sparse.isSparse) {
            const size_t n = static_cast<size_t>(a.sparse.count);
            const size_t isz = componentSize(a.sparse.indices.componentType);
            const unsigned char* ib =
                viewBytes(model_.bufferViews[static_cast<size_t>(a.sparse.indices.bufferView)]) +
                a.sparse.indices.byteOffset;
            const unsigned char* vb =
                viewBytes(model_.bufferViews[static_cast<size_t>(a.sparse.values.bufferView)]) +
                a.sparse.values.byteOffset;
            for (size_t k = 0; k < n; ++k)
                decode(vb + k * elemSize, out + static_cast<size_t>(readIndex(ib + k * isz, isz)) *
                                                    static_cast<size_t>(components));
        }
    }

    const tinygltf::Model& model_;
    uint64_t bufferBytes_ = 0; // every buffer's bytes: what bounds accessors without a buffer view
};

template <typename V> std::vector<V> toVectors(const std::vector<float>& flat, int components) {
    std::vector<V> out(flat.size() / static_cast<size_t>(components));
    for (size_t i = 0; i < out.size(); ++i)
        for (int c = 0; c < components && c < V::length(); ++c)
            out[i][c] = flat[i * static_cast<size_t>(components) + static_cast<size_t>(c)];
    return out;
}

} // namespace easel::gltfread
