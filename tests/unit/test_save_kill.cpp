// Crash-safe saving: a child process saves a scene over an existing one and is killed with SIGKILL at a
// random moment, 50 times per format. Every time the file (for .gltf, the .gltf + .bin pair, after the
// loader's recovery rule) must load as either the old scene or the new one, and the next save leaves no
// temporary behind.
#include "gltf_test_support.h"
#include "io/atomic_file.h"
#include "io/files.h"
#include "io/scene_io.h"
#include "scene/primitives.h"

#include <chrono>
#include <csignal>
#include <iostream>
#include <random>
#include <sys/wait.h>
#include <unistd.h>

using namespace easel;
using namespace easel::test;
namespace fs = std::filesystem;

namespace {

Scene sceneWith(Primitive p, const std::string& name) {
    Scene s;
    s.name = name;
    addObject(s, name, std::move(p), glm::vec3(0.5f), glm::vec3(0.0f));
    return s;
}

size_t leftovers(const std::string& dir) {
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name.find(".tmp-") != std::string::npos || name.find(".pending") != std::string::npos) ++n;
    }
    return n;
}

void killDuringSave(const std::string& ext) {
    const std::string dir = tempDir("save_kill" + ext.substr(1));
    const std::string path = dir + "/scene" + ext;
    const Scene oldScene = sceneWith(makeSphere(1.0f, 16, 8), "old");
    const Scene newScene = sceneWith(makeTorus(1.0f, 0.3f, 256, 96), "new");
    const size_t oldTriangles = oldScene.triangleCount(), newTriangles = newScene.triangleCount();
    ASSERT_NE(oldTriangles, newTriangles);

    // How long a forked child takes to save the new scene here (fork and copy-on-write included): the kills
    // fall uniformly over 0 .. 1.2 x that.
    saveScene(oldScene, path);
    const auto t0 = std::chrono::steady_clock::now();
    const pid_t timed = ::fork();
    ASSERT_GE(timed, 0);
    if (timed == 0) {
        saveScene(newScene, path);
        ::_exit(0);
    }
    int timedStatus = 0;
    ::waitpid(timed, &timedStatus, 0);
    ASSERT_TRUE(WIFEXITED(timedStatus) && WEXITSTATUS(timedStatus) == 0);
    const auto saveUs =
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0).count();
    std::mt19937 rng(12345);
    std::uniform_int_distribution<long> delay(0, saveUs * 12 / 10 + 1);

    int sawOld = 0, sawNew = 0;
    const int kills = 50;
    for (int i = 0; i < kills; ++i) {
        SCOPED_TRACE("kill " + std::to_string(i));
        saveScene(oldScene, path);
        ASSERT_EQ(loadScene(path).triangleCount(), oldTriangles);
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            try {
                saveScene(newScene, path);
            } catch (...) {
                ::_exit(3);
            }
            ::_exit(0);
        }
        ::usleep(static_cast<useconds_t>(delay(rng)));
        ::kill(child, SIGKILL);
        int status = 0;
        ::waitpid(child, &status, 0);
        Scene loaded;
        ASSERT_NO_THROW(loaded = loadScene(path)) << "the save killed at a random moment left a broken file";
        const size_t t = loaded.triangleCount();
        EXPECT_TRUE(t == oldTriangles || t == newTriangles) << t;
        (t == oldTriangles ? sawOld : sawNew)++;
    }
    std::cout << ext << ": " << kills << " kills during save, " << sawOld << " left the old scene, " << sawNew
              << " the new one (one save: " << saveUs << " us)\n";
    // The kills must have landed both before and after the commit point, or the test proved nothing.
    EXPECT_GT(sawOld, 0);
    EXPECT_GT(sawNew, 0);
    // Temporaries of the killed processes are swept by the next save; recovery leaves no pending file.
    saveScene(oldScene, path);
    EXPECT_EQ(leftovers(dir), 0u);
    fs::remove_all(dir);
}

} // namespace

TEST(SaveKill, GltfPairSurvivesKills) {
    killDuringSave(".gltf");
}

TEST(SaveKill, GlbSurvivesKills) {
    killDuringSave(".glb");
}

TEST(SaveKill, StaleTemporariesOfDeadProcessesAreSwept) {
    const std::string dir = tempDir("sweep");
    const std::string path = dir + "/a.glb";
    // A PID that cannot run (above the kernel's pid_max) and this process's own (kept: it may be writing).
    std::ofstream(dir + "/.a.glb.tmp-2147483000") << "stale";
    std::ofstream(dir + "/.a.glb.tmp-2147483001-7") << "stale";
    std::ofstream(dir + "/.a.glb.tmp-" + std::to_string(::getpid()) + "-99") << "mine";
    std::ofstream(dir + "/.other.glb.tmp-2147483000") << "another file's";
    EXPECT_EQ(sweepStaleTemporaries(path), 2u);
    EXPECT_FALSE(fs::exists(dir + "/.a.glb.tmp-2147483000"));
    EXPECT_TRUE(fs::exists(dir + "/.a.glb.tmp-" + std::to_string(::getpid()) + "-99"));
    EXPECT_TRUE(fs::exists(dir + "/.other.glb.tmp-2147483000"));
    fs::remove_all(dir);
}

TEST(SaveKill, RecoveryRuleFinishesACommittedSaveAndDropsAnUncommittedOne) {
    const std::string dir = tempDir("recover");
    const std::string path = dir + "/s.gltf";
    const Scene a = sceneWith(makeBox(glm::vec3(1.0f)), "a");
    const Scene b = sceneWith(makeSphere(1.0f, 12, 6), "b");
    saveScene(b, dir + "/b.gltf");
    saveScene(a, path);
    // Committed: the pending .gltf exists (with or without its pending .bin still there).
    fs::copy_file(dir + "/b.bin", dir + "/.s.bin.pending");
    std::string text = readFileText(dir + "/b.gltf");
    text.replace(text.find("\"b.bin\""), 7, "\"s.bin\"");
    std::ofstream(dir + "/.s.gltf.pending") << text;
    EXPECT_EQ(loadScene(path).triangleCount(), b.triangleCount());
    EXPECT_EQ(leftovers(dir), 0u);
    // Uncommitted: only a pending .bin; it is dropped and the old pair loads.
    saveScene(a, path);
    fs::copy_file(dir + "/b.bin", dir + "/.s.bin.pending");
    EXPECT_EQ(loadScene(path).triangleCount(), a.triangleCount());
    EXPECT_EQ(leftovers(dir), 0u);
    fs::remove_all(dir);
}
