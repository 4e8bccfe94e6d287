// Hostile mesh files: special files are refused at once, every malformed OBJ/PLY/OFF/STL is refused with
// the file, the line or element and the problem, and a deterministic sweep of byte flips and truncations
// of small files of each format (ASCII and binary) never crashes, hangs or throws anything but a clean
// refusal.
#include "gltf_test_support.h"
#include "io/image.h"
#include "io/mesh/mesh_import.h"
#include "io/scene_io.h"

#include <chrono>
#include <cstring>
#include <future>
#include <iostream>
#include <sys/stat.h>
#include <thread>

using namespace easel;
using namespace easel::test;
namespace fs = std::filesystem;

namespace {

// The refusal message of importMeshBytes, or "" when the bytes load.
std::string refusal(MeshFormat f, const std::string& bytes, const std::string& source = "t") {
    try {
        importMeshBytes(f, bytes, source, "/scene");
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

// loadScene on another thread: a refusal must come back within a few seconds (a FIFO or a device would
// block an open or a read for ever).
std::string loadErrorWithin(const std::string& path, std::chrono::seconds limit) {
    auto promise = std::make_shared<std::promise<std::string>>();
    std::future<std::string> result = promise->get_future();
    std::thread([promise, path] { promise->set_value(loadError(path)); }).detach();
    if (result.wait_for(limit) != std::future_status::ready) {
        ADD_FAILURE() << path << ": loadScene did not return within " << limit.count() << " s";
        std::_Exit(1); // the blocked thread cannot be joined
    }
    return result.get();
}

std::string binaryPly(uint32_t vertexCount, uint32_t faceCount, bool truncate) {
    std::string h = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(vertexCount) +
                    "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                    std::to_string(faceCount) + "\nproperty list uchar int vertex_indices\nend_header\n";
    const float v[3][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    for (const auto& p : v) h.append(reinterpret_cast<const char*>(p), sizeof p);
    h.push_back(3);
    const int32_t idx[3] = {0, 1, 2};
    h.append(reinterpret_cast<const char*>(idx), sizeof idx);
    if (truncate) h.resize(h.size() - 5);
    return h;
}

std::string binaryStl(uint32_t declared, uint32_t actual) {
    std::string s(80, ' ');
    s.append(reinterpret_cast<const char*>(&declared), 4);
    for (uint32_t t = 0; t < actual; ++t) {
        const float f[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, float(t)};
        s.append(reinterpret_cast<const char*>(f), sizeof f);
        s.append(2, '\0');
    }
    return s;
}

const std::string kAsciiPly = "ply\nformat ascii 1.0\ncomment c\nelement vertex 4\nproperty float x\n"
                              "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
                              "property uchar blue\nelement face 2\nproperty list uchar int vertex_indices\n"
                              "end_header\n0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n0 1 0 9 9 9\n"
                              "3 0 1 2\n3 0 2 3\n";
const std::string kOff = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n4 0 1 2 3\n";
const std::string kObj = "mtllib box.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 1\nvn 0 0 1\n"
                         "f 1/1/1 2/2/1 3/1/1\nf -4 -2 -1\n";
const std::string kAsciiStl = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                              "vertex 0 1 0\nendloop\nendfacet\nendsolid s\n";

} // namespace

TEST(MeshHostile, SpecialFilesAreRefusedAtOnce) {
    const std::string dir = tempDir("hostile_special");
    const std::string fifo = dir + "/pipe.stl";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::string err = loadErrorWithin(fifo, std::chrono::seconds(5));
    EXPECT_EQ(err.rfind(fifo + ": ", 0), 0u) << err;
    EXPECT_NE(err.find("not a regular file"), std::string::npos) << err;
    const std::string fifoGltf = dir + "/pipe.gltf";
    ASSERT_EQ(::mkfifo(fifoGltf.c_str(), 0600), 0);
    EXPECT_NE(loadErrorWithin(fifoGltf, std::chrono::seconds(5)).find("not a regular file"),
              std::string::npos);
    // A device behind a mesh name, and devices named directly.
    fs::create_symlink("/dev/urandom", dir + "/random.stl");
    err = loadErrorWithin(dir + "/random.stl", std::chrono::seconds(5));
    EXPECT_NE(err.find("not a regular file"), std::string::npos) << err;
    EXPECT_NE(loadErrorWithin("/dev/zero", std::chrono::seconds(5)).find("not a regular file"),
              std::string::npos);
    EXPECT_NE(loadErrorWithin(dir, std::chrono::seconds(5)).find("is a directory"), std::string::npos);
    // importMeshFile on its own refuses them too.
    EXPECT_THROW(importMeshFile(dir + "/random.stl"), std::runtime_error);
    // Image files (paper height maps, textures, thumbnails) too: a substrateTexture of /dev/zero or a FIFO.
    auto imageError = [](const std::string& path) {
        auto f = std::async(std::launch::async, [path]() -> std::string {
            try {
                readImage(path);
            } catch (const std::exception& e) {
                return e.what();
            }
            return "";
        });
        if (f.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
            ADD_FAILURE() << path << ": readImage hangs";
            std::abort(); // the worker cannot be joined: stop rather than hang the suite
        }
        return f.get();
    };
    EXPECT_NE(imageError("/dev/zero").find("not a regular file"), std::string::npos);
    const std::string fifoPng = dir + "/pipe.png";
    ASSERT_EQ(::mkfifo(fifoPng.c_str(), 0600), 0);
    EXPECT_NE(imageError(fifoPng).find("not a regular file"), std::string::npos);
    EXPECT_NE(imageError(dir + "/missing.png").find("file not found"), std::string::npos);
    fs::remove_all(dir);
}

TEST(MeshHostile, SmallSamplesLoad) {
    EXPECT_EQ(refusal(MeshFormat::Ply, kAsciiPly), "");
    EXPECT_EQ(refusal(MeshFormat::Ply, binaryPly(3, 1, false)), "");
    EXPECT_EQ(refusal(MeshFormat::Off, kOff), "");
    EXPECT_EQ(refusal(MeshFormat::Obj, kObj), "");
    EXPECT_EQ(refusal(MeshFormat::Stl, kAsciiStl), "");
    EXPECT_EQ(refusal(MeshFormat::Stl, binaryStl(2, 2)), "");
    Scene ply = importMeshBytes(MeshFormat::Ply, kAsciiPly, "a.ply", "/");
    EXPECT_EQ(ply.triangleCount(), 2u);
    EXPECT_TRUE(ply.meshes[0].primitives[0].hasColors);
    Scene off = importMeshBytes(MeshFormat::Off, kOff, "a.off", "/");
    EXPECT_EQ(off.triangleCount(), 3u); // the quad is fanned
    Scene obj = importMeshBytes(MeshFormat::Obj, kObj, "a.obj", "/");
    EXPECT_EQ(obj.triangleCount(), 2u); // the negative indices are the last vertices
    Scene stl = importMeshBytes(MeshFormat::Stl, binaryStl(2, 2), "a.stl", "/");
    EXPECT_EQ(stl.triangleCount(), 2u);
    EXPECT_EQ(stl.meshes[0].primitives[0].sourceVertexCount, 4u); // shared corners merged
}

TEST(MeshHostile, PlyRefusalsNameTheElementAndTheProblem) {
    // Counts beyond the bytes: refused before anything is reserved.
    std::string err = refusal(MeshFormat::Ply, binaryPly(3000000000u, 1, false), "big.ply");
    EXPECT_EQ(err.rfind("big.ply: line 3: element 'vertex' declares 3000000000 entries", 0), 0u) << err;
    err = refusal(MeshFormat::Ply, binaryPly(3, 1, true), "cut.ply");
    EXPECT_NE(err.find("cut.ply: "), std::string::npos) << err;
    EXPECT_NE(err.find("face"), std::string::npos) << err;
    // Header problems name the line.
    std::string bad = kAsciiPly;
    bad.replace(bad.find("property float y"), 16, "property flaot y");
    err = refusal(MeshFormat::Ply, bad, "h.ply");
    EXPECT_EQ(err, "h.ply: line 6: unknown type 'flaot'");
    bad = kAsciiPly;
    bad.replace(bad.find("format ascii 1.0"), 16, "format asci1 1.0");
    EXPECT_EQ(refusal(MeshFormat::Ply, bad, "h.ply"), "h.ply: line 2: unknown format 'asci1'");
    bad = kAsciiPly;
    bad.erase(bad.find("end_header"), 10);
    EXPECT_NE(refusal(MeshFormat::Ply, bad).find("no 'end_header'"), std::string::npos);
    // Data problems name the line and the element.
    bad = kAsciiPly;
    bad.replace(bad.find("3 0 2 3"), 7, "3 0 2 9");
    err = refusal(MeshFormat::Ply, bad, "i.ply");
    EXPECT_EQ(err, "i.ply: line 19: face 1: refers to vertex 9, which does not exist (4 vertices)");
    bad = kAsciiPly;
    bad.replace(bad.find("1 1 0 0 0 255"), 13, "1 nan 0 0 0 255");
    err = refusal(MeshFormat::Ply, bad, "n.ply");
    EXPECT_EQ(err, "n.ply: line 16: vertex 2: y is not a finite number");
    bad = kAsciiPly;
    bad.replace(bad.find("0 1 0 9 9 9"), 11, "0 1 0 9 9");
    EXPECT_EQ(refusal(MeshFormat::Ply, bad, "s.ply"),
              "s.ply: line 17: vertex 3: the line ends before its blue");
}

TEST(MeshHostile, OffRefusalsGiveTheRightReason) {
    // A NaN vertex is a non-finite coordinate on its line (it used to be "face refers to vertex 783256087").
    std::string bad = kOff;
    bad.replace(bad.find("1 1 0"), 5, "1 nan 0");
    EXPECT_EQ(refusal(MeshFormat::Off, bad, "n.off"),
              "n.off: line 5: vertex 2: coordinate 'nan' is not a finite number");
    bad = kOff;
    bad.replace(bad.find("1 0 0"), 5, "1 1e39 0");
    EXPECT_NE(refusal(MeshFormat::Off, bad).find("not a finite number"), std::string::npos);
    // Counts against the bytes.
    EXPECT_EQ(refusal(MeshFormat::Off, "OFF\n900000000 1 0\n0 0 0\n", "c.off")
                  .rfind("c.off: line 2: declares 900000000 vertices", 0),
              0u);
    EXPECT_EQ(refusal(MeshFormat::Off, "OFF\n4 5 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n", "t.off"),
              "t.off: face 1: the file ends after 1 of 5 faces");
    EXPECT_EQ(refusal(MeshFormat::Off, "OFF\n3 1 0\n0 0 0\n1 0 0\n1 1 0\n3 0 1 783256087\n", "i.off"),
              "i.off: line 6: face 0: refers to vertex 783256087, which does not exist (3 vertices)");
    EXPECT_EQ(refusal(MeshFormat::Off, "OFX\n", "x.off"), "x.off: line 1: the first word is 'OFX', not OFF");
}

TEST(MeshHostile, StlRefusals) {
    std::string err = refusal(MeshFormat::Stl, binaryStl(1000000, 2), "b.stl");
    EXPECT_EQ(err,
              "b.stl: binary STL declares 1000000 triangles (50000084 bytes) but the file has 184 bytes");
    std::string bad = kAsciiStl;
    bad.replace(bad.find("vertex 1 0 0"), 12, "vertex 1 0");
    EXPECT_EQ(refusal(MeshFormat::Stl, bad, "a.stl"), "a.stl: line 5: a vertex has fewer than 3 coordinates");
    bad = kAsciiStl;
    bad.replace(bad.find("endloop"), 7, "endlop");
    EXPECT_EQ(refusal(MeshFormat::Stl, bad, "a.stl"), "a.stl: line 7: unknown keyword 'endlop'");
    bad = kAsciiStl;
    bad.erase(bad.find("vertex 0 1 0"), 13);
    EXPECT_EQ(refusal(MeshFormat::Stl, bad, "a.stl"),
              "a.stl: line 6: a facet has 2 vertices (3 or more needed)");
    EXPECT_NE(refusal(MeshFormat::Stl, kAsciiStl.substr(0, kAsciiStl.find("vertex 0 1 0")), "c.stl")
                  .find("ends inside a facet"),
              std::string::npos);
}

TEST(MeshHostile, ObjRefusals) {
    EXPECT_EQ(
        refusal(MeshFormat::Obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4294967297\n", "h.obj"),
        "h.obj: line 4: vertex index 4294967297 refers to a vertex that does not exist (3 defined so far)");
    EXPECT_EQ(refusal(MeshFormat::Obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "n.obj"),
              "n.obj: line 4: vertex index -4 refers to a vertex that does not exist (3 defined so far)");
    EXPECT_NE(refusal(MeshFormat::Obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999999\n")
                  .find("is not an integer"),
              std::string::npos);
    EXPECT_EQ(refusal(MeshFormat::Obj, "v 1 abc 2\n", "m.obj"),
              "m.obj: line 1: coordinate 'abc' is not a number");
    EXPECT_EQ(refusal(MeshFormat::Obj, "mtllib ../../etc/x.mtl\nv 0 0 0\n", "u.obj"),
              "u.obj: line 1: mtllib '../../etc/x.mtl' leaves the scene's folder");
    EXPECT_NE(refusal(MeshFormat::Obj, "mtllib /etc/passwd\n").find("absolute path"), std::string::npos);
    EXPECT_EQ(refusal(MeshFormat::Obj, "mtllib sub/../box.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), "");
    EXPECT_EQ(
        refusal(MeshFormat::Obj, "v 0 0 0\nf 1/5 1 1\n", "t.obj"),
        "t.obj: line 2: texture coordinate index 5 refers to a texture coordinate that does not exist (0 "
        "defined so far)");
    // UTF-16 (NUL bytes) is not read as text.
    EXPECT_NE(refusal(MeshFormat::Obj, std::string("v\0 \0", 4)).find("NUL byte"), std::string::npos);
}

// Every byte of small files of each format flipped to a few values, and every truncation: a scene or a
// refusal that names the file, never a crash or another exception.
TEST(MeshHostile, ByteFlipsAndTruncationsAreRefusedCleanly) {
    const std::vector<std::pair<MeshFormat, std::string>> samples = {
        {MeshFormat::Ply, kAsciiPly}, {MeshFormat::Ply, binaryPly(3, 1, false)},
        {MeshFormat::Off, kOff},      {MeshFormat::Obj, kObj},
        {MeshFormat::Stl, kAsciiStl}, {MeshFormat::Stl, binaryStl(2, 2)}};
    size_t tried = 0, refused = 0;
    for (const auto& entry : samples) {
        const MeshFormat format = entry.first; // not a binding: clang 14 lambdas cannot capture one
        const std::string& sample = entry.second;
        auto check = [&](const std::string& bytes) {
            ++tried;
            try {
                importMeshBytes(format, bytes, "flip", "/scene");
            } catch (const std::runtime_error& e) {
                ++refused;
                ASSERT_EQ(std::string(e.what()).rfind("flip: ", 0), 0u) << e.what();
            }
        };
        for (size_t i = 0; i < sample.size(); ++i) {
            for (unsigned char v : {0x00, 0xff, 0x7f, 0x80, 0x20, 0x0a, 0x2d, 0x39}) {
                std::string bytes = sample;
                if (static_cast<unsigned char>(bytes[i]) == v) continue;
                bytes[i] = static_cast<char>(v);
                check(bytes);
            }
            check(sample.substr(0, i));
        }
    }
    std::cout << "byte flips and truncations: " << tried << " inputs, " << refused << " refused cleanly, "
              << tried - refused << " loaded\n";
    EXPECT_GT(tried, 4000u);
    EXPECT_GT(refused, tried / 4); // most flips break something; all were refused cleanly
}
