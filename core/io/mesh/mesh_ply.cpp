#include "io/mesh/mesh_reader_support.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <stdexcept>
#include <unordered_map>

namespace easel::meshread {

namespace {

// ---- PLY ---------------------------------------------------------------------------------------------

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::optional<PlyType> plyType(std::string_view s) {
    if (s == "char" || s == "int8") return PlyType::Int8;
    if (s == "uchar" || s == "uint8") return PlyType::UInt8;
    if (s == "short" || s == "int16") return PlyType::Int16;
    if (s == "ushort" || s == "uint16") return PlyType::UInt16;
    if (s == "int" || s == "int32") return PlyType::Int32;
    if (s == "uint" || s == "uint32") return PlyType::UInt32;
    if (s == "float" || s == "float32") return PlyType::Float32;
    if (s == "double" || s == "float64") return PlyType::Float64;
    return std::nullopt;
}

size_t plySize(PlyType t) {
    switch (t) {
    case PlyType::Int8:
    case PlyType::UInt8:
        return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
        return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
        return 4;
    case PlyType::Float64:
        return 8;
    }
    return 1;
}

bool plyIsInteger(PlyType t) {
    return t != PlyType::Float32 && t != PlyType::Float64;
}

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::Float32;
    bool isList = false;
    PlyType countType = PlyType::UInt8;
};

struct PlyElement {
    std::string name;
    uint64_t count = 0;
    size_t headerLine = 0;
    std::vector<PlyProperty> props;
};

enum class PlyFormat { Ascii, BinaryLE, BinaryBE };

// Reads one value of `type` from binary data at `pos` (bounds checked by the caller).
double plyBinaryValue(const unsigned char* p, PlyType type, bool bigEndian) {
    unsigned char buf[8];
    const size_t n = plySize(type);
    for (size_t i = 0; i < n; ++i) buf[i] = bigEndian ? p[n - 1 - i] : p[i];
    switch (type) {
    case PlyType::Int8:
        return static_cast<int8_t>(buf[0]);
    case PlyType::UInt8:
        return buf[0];
    case PlyType::Int16: {
        int16_t v;
        std::memcpy(&v, buf, 2);
        return v;
    }
    case PlyType::UInt16: {
        uint16_t v;
        std::memcpy(&v, buf, 2);
        return v;
    }
    case PlyType::Int32: {
        int32_t v;
        std::memcpy(&v, buf, 4);
        return v;
    }
    case PlyType::UInt32: {
        uint32_t v;
        std::memcpy(&v, buf, 4);
        return v;
    }
    case PlyType::Float32: {
        float v;
        std::memcpy(&v, buf, 4);
        return v;
    }
    case PlyType::Float64: {
        double v;
        std::memcpy(&v, buf, 8);
        return v;
    }
    }
    return 0.0;
}

// Where a vertex property goes.
enum class VSlot { None, X, Y, Z, NX, NY, NZ, R, G, B, A, U, V };

VSlot vertexSlot(const std::string& n) {
    if (n == "x") return VSlot::X;
    if (n == "y") return VSlot::Y;
    if (n == "z") return VSlot::Z;
    if (n == "nx") return VSlot::NX;
    if (n == "ny") return VSlot::NY;
    if (n == "nz") return VSlot::NZ;
    if (n == "red" || n == "diffuse_red" || n == "r") return VSlot::R;
    if (n == "green" || n == "diffuse_green" || n == "g") return VSlot::G;
    if (n == "blue" || n == "diffuse_blue" || n == "b") return VSlot::B;
    if (n == "alpha" || n == "diffuse_alpha" || n == "a") return VSlot::A;
    if (n == "u" || n == "s" || n == "texture_u" || n == "texture_s") return VSlot::U;
    if (n == "v" || n == "t" || n == "texture_v" || n == "texture_t") return VSlot::V;
    return VSlot::None;
}

} // namespace

MeshFileGeometry readPly(std::string_view bytes, const std::string& source) {
    MeshFileGeometry m;
    SourceGeometry& g = m.g;
    // ---- header
    const size_t headerEnd = [&] {
        size_t e = bytes.find("end_header");
        return e;
    }();
    if (bytes.substr(0, 3) != "ply" || (bytes.size() > 3 && bytes[3] != '\n' && bytes[3] != '\r'))
        fail(source, lineWhere(1), "the file does not start with 'ply'");
    if (headerEnd == std::string_view::npos) fail(source, "", "the header has no 'end_header'");
    Lines lines(bytes);
    std::string_view line;
    lines.next(line); // "ply"
    std::optional<PlyFormat> format;
    std::vector<PlyElement> elements;
    bool ended = false;
    while (!ended && lines.next(line)) {
        const std::string where = lineWhere(lines.number());
        if (line.find('\0') != std::string_view::npos) fail(source, where, "a NUL byte in the header");
        Tokens t(line);
        std::string_view key;
        if (!t.next(key)) continue;
        std::vector<std::string_view> tok;
        for (std::string_view s; t.next(s);) tok.push_back(s);
        if (key == "comment" || key == "obj_info") continue;
        if (key == "end_header") {
            if (!tok.empty()) fail(source, where, "'end_header' followed by " + excerpt(tok[0]));
            ended = true;
        } else if (key == "format") {
            if (format) fail(source, where, "a second 'format' line");
            if (!elements.empty()) fail(source, where, "'format' after the first element");
            if (tok.size() != 2)
                fail(source, where, "expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
            if (tok[0] == "ascii")
                format = PlyFormat::Ascii;
            else if (tok[0] == "binary_little_endian")
                format = PlyFormat::BinaryLE;
            else if (tok[0] == "binary_big_endian")
                format = PlyFormat::BinaryBE;
            else
                fail(source, where, "unknown format " + excerpt(tok[0]));
            if (tok[1] != "1.0" && tok[1] != "1")
                fail(source, where, "unsupported PLY version " + excerpt(tok[1]));
        } else if (key == "element") {
            if (tok.size() != 2) fail(source, where, "expected 'element <name> <count>'");
            std::optional<int64_t> c = parseInteger(tok[1]);
            if (!c || *c < 0)
                fail(source, where,
                     "element " + excerpt(tok[0]) + " count " + excerpt(tok[1]) + " is not a count");
            for (const PlyElement& e : elements)
                if (e.name == tok[0]) fail(source, where, "element " + excerpt(tok[0]) + " declared twice");
            elements.push_back({std::string(tok[0]), static_cast<uint64_t>(*c), lines.number(), {}});
        } else if (key == "property") {
            if (elements.empty()) fail(source, where, "a property before any element");
            PlyProperty p;
            if (!tok.empty() && tok[0] == "list") {
                if (tok.size() != 4)
                    fail(source, where, "expected 'property list <count type> <index type> <name>'");
                std::optional<PlyType> ct = plyType(tok[1]), it = plyType(tok[2]);
                if (!ct) fail(source, where, "unknown type " + excerpt(tok[1]));
                if (!it) fail(source, where, "unknown type " + excerpt(tok[2]));
                if (!plyIsInteger(*ct))
                    fail(source, where,
                         "a list count of type " + excerpt(tok[1]) + " (must be an integer type)");
                p.isList = true;
                p.countType = *ct;
                p.type = *it;
                p.name = tok[3];
            } else {
                if (tok.size() != 2) fail(source, where, "expected 'property <type> <name>'");
                std::optional<PlyType> ty = plyType(tok[0]);
                if (!ty) fail(source, where, "unknown type " + excerpt(tok[0]));
                p.type = *ty;
                p.name = tok[1];
            }
            for (const PlyProperty& q : elements.back().props)
                if (q.name == p.name) fail(source, where, "property " + excerpt(p.name) + " declared twice");
            elements.back().props.push_back(std::move(p));
        } else {
            // Some writers put free text in the header (Blender 2.4: "Created by ..."): ignored, with a
            // warning.
            m.warnings.push_back(where + ": header line with the unknown keyword " + excerpt(key) +
                                 " ignored");
        }
    }
    if (!ended) fail(source, "", "the header has no 'end_header'");
    if (!format) fail(source, "", "the header has no 'format' line");
    const size_t dataStart = std::min(lines.offset(), bytes.size());
    const uint64_t dataBytes = bytes.size() - dataStart;

    // ---- what the elements mean
    const PlyElement* vertexEl = nullptr;
    const PlyElement* faceEl = nullptr;
    for (const PlyElement& e : elements) {
        if (e.count > 0 && e.props.empty())
            fail(source, lineWhere(e.headerLine),
                 "element " + excerpt(e.name) + " has " + std::to_string(e.count) +
                     " entries but no properties");
        if (e.name == "vertex") vertexEl = &e;
        if (e.name == "face") faceEl = &e;
    }
    if (!vertexEl) fail(source, "", "the header declares no 'vertex' element");
    std::vector<VSlot> slots;
    bool seen[13] = {};
    for (const PlyProperty& p : vertexEl->props) {
        VSlot s = p.isList ? VSlot::None : vertexSlot(p.name);
        if (s != VSlot::None && seen[static_cast<int>(s)]) s = VSlot::None; // r and red both: the first wins
        seen[static_cast<int>(s)] = true;
        slots.push_back(s);
    }
    for (VSlot s : {VSlot::X, VSlot::Y, VSlot::Z})
        if (!seen[static_cast<int>(s)])
            fail(source, lineWhere(vertexEl->headerLine),
                 "the vertex element has no '" +
                     std::string(s == VSlot::X   ? "x"
                                 : s == VSlot::Y ? "y"
                                                 : "z") +
                     "' property");
    const bool hasNormal = seen[int(VSlot::NX)] && seen[int(VSlot::NY)] && seen[int(VSlot::NZ)];
    const bool hasColor = seen[int(VSlot::R)] && seen[int(VSlot::G)] && seen[int(VSlot::B)];
    const bool hasTex = seen[int(VSlot::U)] && seen[int(VSlot::V)];
    int faceList = -1;
    if (faceEl) {
        for (size_t i = 0; i < faceEl->props.size(); ++i)
            if (faceEl->props[i].isList &&
                (faceEl->props[i].name == "vertex_indices" || faceEl->props[i].name == "vertex_index"))
                faceList = static_cast<int>(i);
        if (faceList < 0 && faceEl->count > 0)
            fail(source, lineWhere(faceEl->headerLine), "the face element has no 'vertex_indices' list");
        if (faceList >= 0 && !plyIsInteger(faceEl->props[static_cast<size_t>(faceList)].type))
            fail(source, lineWhere(faceEl->headerLine), "face vertex indices of a floating-point type");
    }

    // ---- counts against the bytes: each entry needs at least this many bytes
    uint64_t minimum = 0;
    for (const PlyElement& e : elements) {
        uint64_t per = 0;
        for (const PlyProperty& p : e.props)
            per += *format == PlyFormat::Ascii ? 2 : (p.isList ? plySize(p.countType) : plySize(p.type));
        if (per > 0 && e.count > (dataBytes + 1) / per)
            fail(source, lineWhere(e.headerLine),
                 "element " + excerpt(e.name) + " declares " + std::to_string(e.count) +
                     " entries, more than the " + std::to_string(dataBytes) +
                     " bytes after the header can hold (truncated file or wrong count)");
        minimum += per * e.count;
        if (minimum > dataBytes + 1)
            fail(source, lineWhere(e.headerLine),
                 "the elements up to " + excerpt(e.name) + " need at least " + std::to_string(minimum) +
                     " bytes, the file has " + std::to_string(dataBytes) +
                     " after the header (truncated file or wrong count)");
    }

    const size_t nv = static_cast<size_t>(vertexEl->count);
    g.positions.reserve(nv);
    if (hasNormal) g.normals.reserve(nv);
    if (hasColor) g.colors.reserve(nv);
    if (hasTex) g.texcoords.reserve(nv);

    // ---- data
    size_t pos = dataStart;
    Lines asciiLines(bytes, dataStart, lines.number() + 1);
    std::vector<std::string_view> tok;
    size_t tokIndex = 0;
    std::string where;
    // The next value of an entry: from the current ASCII line or the binary data.
    auto value = [&](PlyType type, const char* what) -> double {
        if (*format == PlyFormat::Ascii) {
            if (tokIndex >= tok.size()) fail(source, where, std::string("the line ends before its ") + what);
            std::string_view s = tok[tokIndex++];
            if (plyIsInteger(type)) {
                std::optional<int64_t> i = parseInteger(s);
                if (!i) fail(source, where, std::string(what) + " " + excerpt(s) + " is not an integer");
                return static_cast<double>(*i);
            }
            std::optional<double> d = parseNumber(s);
            if (!d) fail(source, where, std::string(what) + " " + excerpt(s) + " is not a number");
            return *d;
        }
        const size_t n = plySize(type);
        if (pos + n > bytes.size()) fail(source, where, std::string("the file ends inside its ") + what);
        double v = plyBinaryValue(reinterpret_cast<const unsigned char*>(bytes.data()) + pos, type,
                                  *format == PlyFormat::BinaryBE);
        pos += n;
        return v;
    };
    auto beginEntry = [&](const PlyElement& e, uint64_t i) {
        if (*format == PlyFormat::Ascii) {
            std::string_view l;
            do {
                if (!asciiLines.next(l))
                    fail(source, "element " + excerpt(e.name) + " " + std::to_string(i),
                         "the file ends after " + std::to_string(i) + " of " + std::to_string(e.count) +
                             " entries");
                tok = splitTokens(l);
            } while (tok.empty());
            tokIndex = 0;
            where = lineWhere(asciiLines.number()) + ": " + e.name + " " + std::to_string(i);
        } else {
            where = e.name + " " + std::to_string(i) + " (byte " + std::to_string(pos) + ")";
        }
    };
    auto endEntry = [&]() {
        if (*format == PlyFormat::Ascii && tokIndex != tok.size())
            fail(source, where,
                 std::to_string(tok.size()) + " values where the header declares " +
                     std::to_string(tokIndex));
    };
    auto colorValue = [](double v, PlyType t) {
        switch (t) {
        case PlyType::UInt8:
        case PlyType::Int8:
            return static_cast<float>(v / 255.0);
        case PlyType::UInt16:
        case PlyType::Int16:
            return static_cast<float>(v / 65535.0);
        case PlyType::UInt32:
        case PlyType::Int32:
            return static_cast<float>(v / 4294967295.0);
        default:
            return static_cast<float>(v);
        }
    };
    std::vector<uint32_t> poly;
    for (const PlyElement& e : elements) {
        const bool isVertex = &e == vertexEl, isFace = &e == faceEl;
        for (uint64_t i = 0; i < e.count; ++i) {
            beginEntry(e, i);
            glm::vec3 p(0.0f), n(0.0f);
            glm::vec4 c(1.0f);
            glm::vec2 uv(0.0f);
            for (size_t k = 0; k < e.props.size(); ++k) {
                const PlyProperty& prop = e.props[k];
                if (prop.isList) {
                    double countValue = value(prop.countType, "list count");
                    if (countValue < 0) fail(source, where, prop.name + ": negative list count");
                    const uint64_t count = static_cast<uint64_t>(countValue);
                    if (*format != PlyFormat::Ascii && count * plySize(prop.type) > bytes.size() - pos)
                        fail(source, where,
                             prop.name + ": a list of " + std::to_string(count) +
                                 " values runs past the end of the file");
                    if (*format == PlyFormat::Ascii && count > tok.size() - tokIndex)
                        fail(source, where,
                             prop.name + ": a list of " + std::to_string(count) + " values, the line has " +
                                 std::to_string(tok.size() - tokIndex) + " left");
                    const bool indices = isFace && static_cast<int>(k) == faceList;
                    if (indices) poly.clear();
                    for (uint64_t j = 0; j < count; ++j) {
                        double v = value(prop.type, "list value");
                        if (indices) {
                            if (v < 0 || v >= static_cast<double>(nv))
                                fail(source, where, outOfRange(static_cast<int64_t>(v), nv));
                            poly.push_back(static_cast<uint32_t>(v));
                        }
                    }
                    if (indices) addPolygon(m, poly);
                    continue;
                }
                const double v = value(prop.type, prop.name.c_str());
                if (!isVertex) continue;
                const VSlot s = slots[k];
                if (s == VSlot::None) continue;
                if (!finiteFloat(v)) fail(source, where, prop.name + " is not a finite number");
                const float f = static_cast<float>(v);
                switch (s) {
                case VSlot::X:
                    p.x = f;
                    break;
                case VSlot::Y:
                    p.y = f;
                    break;
                case VSlot::Z:
                    p.z = f;
                    break;
                case VSlot::NX:
                    n.x = f;
                    break;
                case VSlot::NY:
                    n.y = f;
                    break;
                case VSlot::NZ:
                    n.z = f;
                    break;
                case VSlot::R:
                    c.r = colorValue(v, prop.type);
                    break;
                case VSlot::G:
                    c.g = colorValue(v, prop.type);
                    break;
                case VSlot::B:
                    c.b = colorValue(v, prop.type);
                    break;
                case VSlot::A:
                    c.a = colorValue(v, prop.type);
                    break;
                case VSlot::U:
                    uv.x = f;
                    break;
                case VSlot::V:
                    uv.y = f;
                    break;
                case VSlot::None:
                    break;
                }
            }
            endEntry();
            if (isVertex) {
                g.positions.push_back(p);
                if (hasNormal) g.normals.push_back(n);
                if (hasColor) g.colors.push_back(c);
                if (hasTex) g.texcoords.push_back(uv);
            }
        }
    }
    if (*format != PlyFormat::Ascii && pos < bytes.size())
        m.warnings.push_back(std::to_string(bytes.size() - pos) + " byte(s) after the last element ignored");
    return m;
}

} // namespace easel::meshread
