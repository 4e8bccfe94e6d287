// The editor as artists use it, driven in the real window under Xvfb: strokes from raw pointer events
// (a slow frame that holds the last motion and the release still paints to the release point), and
// closing the window never loses unsaved work.
#include "editor_script.h"
#include "io/image.h"
#include "io/scene_io.h"
#include "scene/primitives.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using easel::testing::freshDir;
using easel::testing::runScript;

namespace {

std::set<uint32_t> paintedVertices(const easel::Primitive& p, easel::ControlMap map, int component) {
    std::set<uint32_t> out;
    if (!p.painted.painted(map)) return out;
    const auto& values = p.painted.values(map);
    for (uint32_t v = 0; v < values.size(); ++v)
        if (values[v][component] != 0.0f) out.insert(v);
    return out;
}

// The scene's node of that name; a missing one fails the test (the exception names it).
const easel::Node& nodeNamed(const easel::Scene& scene, const std::string& name) {
    for (const auto& n : scene.nodes)
        if (n.name == name) return n;
    throw std::runtime_error("no node named '" + name + "'");
}

// The first primitive of the named node's mesh.
easel::Primitive primitiveOf(const std::string& file, const std::string& name) {
    const easel::Scene scene = easel::loadScene(file);
    return scene.meshes.at(static_cast<size_t>(nodeNamed(scene, name).mesh)).primitives.at(0);
}

} // namespace

// One slow frame holds press, motions and release: the stroke is painted to the release point, the same
// vertices as the same path painted point by point through the stroke command.
TEST(EditorWorkflow, PointerStrokeInOneFramePaintsToTheReleasePoint) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the editor tests need a display (xvfb-run)";
    const fs::path dir = freshDir("easel_pointer");
    const std::string saved = (dir / "painted.glb").string();
    const std::string path = "[0.35,0.55],[0.45,0.56],[0.55,0.57],[0.62,0.58]";
    std::string s;
    s += "{\"op\":\"select\",\"name\":\"Sphere\"}\n";
    s += "{\"op\":\"brush\",\"channel\":\"pigment.density\",\"mode\":\"add\",\"radius_px\":14,\"strength\":1,"
         "\"falloff\":\"constant\"}\n";
    s += "{\"op\":\"pointer\",\"events\":[[\"press\",0.35,0.55],[\"move\",0.45,0.56],[\"move\",0.55,0.57],"
         "[\"release\",0.62,0.58]]}\n";
    s += "{\"op\":\"brush\",\"channel\":\"edge.intensity\"}\n";
    s += "{\"op\":\"stroke\",\"points\":[" + path + "]}\n";
    s += "{\"op\":\"save\",\"path\":\"" + saved + "\"}\n{\"op\":\"quit\"}\n";
    ASSERT_EQ(runScript(dir, s), 0) << "see " << (dir / "log.txt");
    easel::Scene scene = easel::loadScene(saved);
    const easel::Primitive* sphere = nullptr;
    for (const auto& n : scene.nodes)
        if (n.name == "Sphere") sphere = &scene.meshes.at(static_cast<size_t>(n.mesh)).primitives.at(0);
    ASSERT_NE(sphere, nullptr);
    auto byPointer = paintedVertices(*sphere, easel::ControlMap::Pigment, 2);
    auto byStroke = paintedVertices(*sphere, easel::ControlMap::Edge, 0);
    ASSERT_GT(byStroke.size(), 20u);
    size_t common = 0;
    for (uint32_t v : byPointer) common += byStroke.count(v);
    // The pointer path reaches the release point: it covers what the point-by-point stroke covers.
    EXPECT_GE(common, byStroke.size() * 95 / 100) << byPointer.size() << " vs " << byStroke.size();
    EXPECT_LE(byPointer.size(), byStroke.size() * 105 / 100);
}

// A tool change while the button is still down (W here; B or the brush's checkbox alike) ends the stroke
// there, keeping what it painted as one undo step: the brush, turned on again, does not paint on with the
// button up, and the release that never came leaves nothing half done.
TEST(EditorWorkflow, AToolChangeMidStrokeEndsTheStroke) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the editor tests need a display (xvfb-run)";
    const fs::path dir = freshDir("easel_tool_mid_stroke");
    const std::string after = (dir / "after.glb").string(), undone = (dir / "undone.glb").string();
    std::string s;
    s += "{\"op\":\"select\",\"name\":\"Sphere\"}\n";
    s += "{\"op\":\"brush\",\"channel\":\"pigment.density\",\"mode\":\"add\",\"radius_px\":14,\"strength\":1}"
         "\n";
    s += "{\"op\":\"pointer\",\"events\":[[\"press\",0.35,0.55],[\"move\",0.40,0.55]]}\n";
    s += "{\"op\":\"tool\",\"tool\":\"move\"}\n{\"op\":\"idle\",\"frames\":2}\n";
    s += "{\"op\":\"brush\",\"channel\":\"edge.intensity\"}\n";
    s += "{\"op\":\"pointer\",\"events\":[[\"move\",0.55,0.57],[\"move\",0.62,0.58]]}\n";
    s += "{\"op\":\"save\",\"path\":\"" + after + "\"}\n";
    s += "{\"op\":\"undo\"}\n{\"op\":\"save\",\"path\":\"" + undone + "\"}\n{\"op\":\"quit\"}\n";
    ASSERT_EQ(runScript(dir, s), 0) << "see " << (dir / "log.txt");
    const easel::Primitive a = primitiveOf(after, "Sphere"), b = primitiveOf(undone, "Sphere");
    EXPECT_GT(paintedVertices(a, easel::ControlMap::Pigment, 2).size(), 0u) << "the stroke's paint is kept";
    EXPECT_EQ(paintedVertices(a, easel::ControlMap::Edge, 0).size(), 0u) << "painted with the button up";
    EXPECT_EQ(paintedVertices(b, easel::ControlMap::Pigment, 2).size(), 0u) << "the stroke is one undo step";
}

// W / E / R: the handles move, rotate and scale the selected node through the real window's input path
// (raw events queued, consumed by the next frame), each drag one undo step.
TEST(EditorWorkflow, MoveRotateScaleHandlesEditTheSelectionOneUndoStepEach) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the editor tests need a display (xvfb-run)";
    const fs::path dir = freshDir("easel_gizmo");
    const std::string moved = (dir / "moved.glb").string(), turned = (dir / "turned.glb").string(),
                      undone = (dir / "undone.glb").string();
    std::string s;
    s += "{\"op\":\"select\",\"name\":\"Sphere\"}\n";
    s += "{\"op\":\"tool\",\"tool\":\"move\"}\n{\"op\":\"drag\",\"handle\":\"x\",\"pixels\":[60,0]}\n";
    s += "{\"op\":\"save\",\"path\":\"" + moved + "\"}\n";
    s += "{\"op\":\"tool\",\"tool\":\"rotate\"}\n{\"op\":\"drag\",\"handle\":\"y\",\"pixels\":[40,40]}\n";
    s += "{\"op\":\"tool\",\"tool\":\"scale\"}\n{\"op\":\"drag\",\"handle\":\"centre\",\"pixels\":[45,0]}\n";
    s += "{\"op\":\"save\",\"path\":\"" + turned + "\"}\n";
    s += "{\"op\":\"undo\",\"count\":3}\n{\"op\":\"save\",\"path\":\"" + undone + "\"}\n{\"op\":\"quit\"}\n";
    ASSERT_EQ(runScript(dir, s), 0) << "see " << (dir / "log.txt");
    auto sphere = [](const std::string& file) {
        return nodeNamed(easel::loadScene(file), "Sphere").transform;
    };
    const easel::Transform a = sphere(moved), b = sphere(turned), c = sphere(undone);
    // The demo's sphere stands at (-1.6, 1, 0.3): the X handle moved it along X only.
    EXPECT_GT(a.translation.x, -1.6f + 0.1f);
    EXPECT_NEAR(a.translation.y, 1.0f, 1e-4f);
    EXPECT_NEAR(a.translation.z, 0.3f, 1e-4f);
    // Rotated about Y (the axis stays Y), scaled uniformly by 1 + 45 / 90.
    EXPECT_GT(std::abs(2.0f * std::acos(std::min(1.0f, std::abs(b.rotation.w)))), 0.1f);
    EXPECT_NEAR(std::abs(b.rotation.x) + std::abs(b.rotation.z), 0.0f, 1e-4f);
    EXPECT_NEAR(b.scale.x, 1.5f, 1e-3f);
    EXPECT_NEAR(b.scale.z, 1.5f, 1e-3f);
    EXPECT_FLOAT_EQ(b.translation.x, a.translation.x);
    // Three drags, three undo steps: back where it started.
    EXPECT_NEAR(c.translation.x, -1.6f, 1e-5f);
    EXPECT_NEAR(c.rotation.w, 1.0f, 1e-6f);
    EXPECT_NEAR(c.scale.x, 1.0f, 1e-6f);
}

// The panels' widgets (a slider dragged, then released) go through the same code as the script op "slide":
// the scene previews every value, and the release is one undo step from the value before the drag, for a
// node's transform, a material attribute and a style parameter alike. A typed non-finite value is refused.
TEST(EditorWorkflow, PanelDragsAreOneUndoStepFromTheValueBeforeTheDrag) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the editor tests need a display (xvfb-run)";
    const fs::path dir = freshDir("easel_panel_drags");
    const std::string first = (dir / "first.glb").string(), dragged = (dir / "dragged.glb").string(),
                      undone = (dir / "undone.glb").string(), refused = (dir / "refused.glb").string();
    const easel::Scene demo = easel::makeDemoScene();
    int sphereMaterial = -1;
    easel::Transform sphereBefore;
    for (const auto& n : demo.nodes)
        if (n.name == "Sphere") {
            sphereMaterial = demo.meshes.at(static_cast<size_t>(n.mesh)).primitives.at(0).material;
            sphereBefore = n.transform;
        }
    ASSERT_GE(sphereMaterial, 0);
    const std::string mat = std::to_string(sphereMaterial);
    std::string s;
    s += "{\"op\":\"select\",\"name\":\"Sphere\"}\n{\"op\":\"save\",\"path\":\"" + first + "\"}\n";
    s +=
        "{\"op\":\"slide\",\"transform\":\"translation\",\"values\":[[-1.5,1,0.3],[-1,1,0.3],[0.5,1,0.3]]}\n";
    s += "{\"op\":\"slide\",\"material\":" + mat + ",\"param\":\"cangiante\",\"values\":[0.5,0.7,0.9]}\n";
    s += "{\"op\":\"slide\",\"param\":\"pigmentDensity\",\"values\":[6,7,8]}\n";
    s += "{\"op\":\"save\",\"path\":\"" + dragged + "\"}\n";
    s += "{\"op\":\"undo\",\"count\":3}\n{\"op\":\"save\",\"path\":\"" + undone + "\"}\n";
    s += "{\"op\":\"slide\",\"transform\":\"scale\",\"values\":[[2,2,2],[1e39,1,1]]}\n";
    s += "{\"op\":\"save\",\"path\":\"" + refused + "\"}\n{\"op\":\"quit\"}\n";
    ASSERT_EQ(runScript(dir, s), 0) << "see " << (dir / "log.txt");
    struct Seen {
        easel::Transform sphere;
        double cangiante = -99.0, pigmentDensity = -99.0;
    };
    auto read = [&](const std::string& file) {
        easel::Scene scene = easel::loadScene(file);
        Seen out;
        for (const auto& n : scene.nodes)
            if (n.name == "Sphere") out.sphere = n.transform;
        const auto& painterly = scene.materials.at(static_cast<size_t>(sphereMaterial)).painterly;
        if (auto it = painterly.find("cangiante"); it != painterly.end())
            out.cangiante = std::get<double>(it->second);
        const auto& params = scene.stylization.params;
        if (auto it = params.find("pigmentDensity"); it != params.end())
            out.pigmentDensity = std::get<double>(it->second);
        return out;
    };
    const Seen start = read(first), a = read(dragged), b = read(undone), c = read(refused);
    EXPECT_NEAR(a.sphere.translation.x, 0.5f, 1e-6f);
    EXPECT_NEAR(a.cangiante, 0.9, 1e-6);
    EXPECT_NEAR(a.pigmentDensity, 8.0, 1e-6);
    // Three drags, three undo steps, each back to the value before its drag (not its first live value).
    EXPECT_NEAR(b.sphere.translation.x, start.sphere.translation.x, 1e-6f);
    EXPECT_DOUBLE_EQ(b.cangiante, start.cangiante);
    EXPECT_DOUBLE_EQ(b.pigmentDensity, start.pigmentDensity);
    EXPECT_NE(start.cangiante, 0.5);
    EXPECT_NE(start.pigmentDensity, 6.0);
    // The release of a non-finite scale is refused (with a message) and the node keeps its scale.
    EXPECT_NEAR(c.sphere.scale.x, sphereBefore.scale.x, 1e-6f);
    EXPECT_TRUE(std::isfinite(c.sphere.scale.y));
}

// The window manager's close with unsaved changes asks first: the editor stays open (the script goes on
// and can still save), and the autosave is not thrown away on a close nobody confirmed.
TEST(EditorWorkflow, CloseWithUnsavedChangesAsksInsteadOfExiting) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the editor tests need a display (xvfb-run)";
    const fs::path dir = freshDir("easel_close");
    const std::string after = (dir / "after-close.glb").string();
    std::string s;
    s += "{\"op\":\"select\",\"name\":\"Sphere\"}\n";
    s += "{\"op\":\"flood\",\"channel\":\"pigment.density\",\"value\":1}\n";
    s += "{\"op\":\"close\"}\n";
    s += "{\"op\":\"save\",\"path\":\"" + after + "\"}\n{\"op\":\"quit\"}\n";
    ASSERT_EQ(runScript(dir, s), 0) << "see " << (dir / "log.txt");
    EXPECT_TRUE(fs::exists(after)) << "the editor exited at the close instead of asking";

    // Nothing unsaved: the close closes, and the script stops there.
    const fs::path dir2 = freshDir("easel_close_clean");
    const std::string never = (dir2 / "never.glb").string();
    ASSERT_EQ(runScript(dir2, "{\"op\":\"close\"}\n{\"op\":\"save\",\"path\":\"" + never + "\"}\n"), 0);
    EXPECT_FALSE(fs::exists(never)) << "the window should have closed at once";

    // Nothing unsaved but File > Render still writing a sequence: the close asks before stopping it.
    const fs::path dir3 = freshDir("easel_close_rendering");
    const std::string kept = (dir3 / "kept.glb").string();
    std::string r;
    r += "{\"op\":\"render\",\"path\":\"" + (dir3 / "f####.png").string() +
         "\",\"size\":[32,18],\"frames\":\"1-500\",\"background\":true}\n";
    r += "{\"op\":\"close\"}\n{\"op\":\"save\",\"path\":\"" + kept + "\"}\n";
    r += "{\"op\":\"cancel\"}\n{\"op\":\"wait\"}\n{\"op\":\"quit\"}\n";
    ASSERT_EQ(runScript(dir3, r), 0) << "see " << (dir3 / "log.txt");
    EXPECT_TRUE(fs::exists(kept)) << "the editor closed under a running render without asking";
}

// Crash recovery is per editor: a start offers the autosave of a session whose process is gone, never
// that of an editor still running, and neither its exit nor the offer touches the other session's files.
TEST(EditorWorkflow, RecoveryOffersOnlyACrashedSessionsAutosave) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the editor tests need a display (xvfb-run)";
    const fs::path dir = freshDir("easel_recovery");
    const fs::path state = dir / "state" / "easel";
    fs::create_directories(state);
    // A crashed editor: a process that has exited (its id is free) left its lock and autosave.
    const pid_t gone = ::fork();
    if (gone == 0) ::_exit(0);
    ASSERT_GT(gone, 0);
    ::waitpid(gone, nullptr, 0);
    const std::string crashed = (state / ("recovery-" + std::to_string(gone) + ".glb")).string();
    easel::saveScene(easel::makeDemoScene(), crashed);
    std::ofstream(state / ("session-" + std::to_string(gone) + ".lock")) << gone << "\n";
    // An editor still running (this test's own process stands in for it), with its autosave.
    const std::string live = (state / ("recovery-" + std::to_string(::getpid()) + ".glb")).string();
    const fs::path liveLock = state / ("session-" + std::to_string(::getpid()) + ".lock");
    easel::saveScene(easel::makeDemoScene(), live);
    std::ofstream(liveLock) << ::getpid() << "\n";
    // A crashed editor that had nothing to autosave (a stale lock: removed), and a running one (pid 1).
    const pid_t gone2 = ::fork();
    if (gone2 == 0) ::_exit(0);
    ASSERT_GT(gone2, 0);
    ::waitpid(gone2, nullptr, 0);
    const fs::path staleLock = state / ("session-" + std::to_string(gone2) + ".lock");
    std::ofstream(staleLock) << gone2 << "\n";
    std::ofstream(state / "session-1.lock") << "1\n";
    const std::string stats = (dir / "stats.json").string();
    ASSERT_EQ(runScript(dir, "{\"op\":\"stats\",\"path\":\"" + stats + "\"}\n{\"op\":\"quit\"}\n"), 0)
        << "see " << (dir / "log.txt");
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("recoveryOffered").get<std::string>(), crashed);
    const std::string own = j.at("recoveryFile").get<std::string>();
    EXPECT_NE(own, crashed);
    EXPECT_NE(own, live);
    // The running editor's files are untouched; the unanswered offer keeps the crashed session's files;
    // the editor's own lock went with its clean exit.
    EXPECT_TRUE(fs::exists(live));
    EXPECT_TRUE(fs::exists(liveLock));
    EXPECT_TRUE(fs::exists(crashed));
    EXPECT_TRUE(fs::exists(state / ("session-" + std::to_string(gone) + ".lock")));
    EXPECT_TRUE(fs::exists(state / "session-1.lock")) << "pid 1 runs: its lock is not stale";
    EXPECT_FALSE(fs::exists(staleLock));
    size_t locks = 0;
    for (const auto& e : fs::directory_iterator(state)) locks += e.path().extension() == ".lock";
    EXPECT_EQ(locks, 3u);
}

// A recovered scene is the scene it was: its own file name (File > Save writes there, not to the recovery
// file), its changes unsaved, and the recent-files list never shows a recovery file.
TEST(EditorWorkflow, ARecoveredSceneKeepsItsOwnPathAndSavesBackToIt) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the editor tests need a display (xvfb-run)";
    const fs::path dir = freshDir("easel_recovery_path");
    const fs::path state = dir / "state" / "easel";
    fs::create_directories(state);
    const std::string mine = (dir / "mine.glb").string();
    easel::Scene original = easel::makeDemoScene();
    easel::saveScene(original, mine);
    // The crashed editor had mine.glb open with an unsaved change (saturation 0.25) when it died.
    const pid_t gone = ::fork();
    if (gone == 0) ::_exit(0);
    ASSERT_GT(gone, 0);
    ::waitpid(gone, nullptr, 0);
    easel::Scene changed = original;
    changed.stylization.params["saturation"] = 0.25;
    const std::string autosave = (state / ("recovery-" + std::to_string(gone) + ".glb")).string();
    easel::saveScene(changed, autosave);
    std::ofstream(autosave + ".path") << mine << "\n";
    std::ofstream(state / ("session-" + std::to_string(gone) + ".lock")) << gone << "\n";
    // A recent-files list from before, naming a recovery file and a file since deleted.
    std::ofstream(state / "recent.txt") << autosave << "\n" << (dir / "deleted.glb").string() << "\n";

    const std::string stats = (dir / "stats.json").string();
    // The offer's Recover button clicked, then Ctrl+S, as real mouse and keyboard events.
    const std::string click = "{\"op\":\"input\",\"events\":[{\"move\":\"recover/recover\"},{\"frames\":1},"
                              "{\"click\":\"left\"},{\"frames\":2}]}\n",
                      ctrlS = "{\"op\":\"input\",\"events\":[{\"key_down\":\"Control_L\"},{\"key\":\"s\"},"
                              "{\"key_up\":\"Control_L\"},{\"frames\":2}]}\n";
    ASSERT_EQ(runScript(dir, click + "{\"op\":\"stats\",\"path\":\"" + stats + "\"}\n" + ctrlS +
                                 "{\"op\":\"quit\"}\n"),
              0)
        << "see " << (dir / "log.txt");
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j.at("scenePath").get<std::string>(), mine);
    EXPECT_TRUE(j.at("modified").get<bool>()) << "the recovered changes are not saved anywhere yet";
    for (const auto& f : j.at("recentFiles")) {
        EXPECT_EQ(f.get<std::string>().find("recovery-"), std::string::npos) << f;
        EXPECT_EQ(f.get<std::string>().find("deleted.glb"), std::string::npos) << f;
    }
    ASSERT_FALSE(j.at("recentFiles").empty());
    EXPECT_EQ(j.at("recentFiles")[0].get<std::string>(), mine);
    // File > Save wrote the recovered change into the scene's own file.
    const easel::Scene saved = easel::loadScene(mine);
    ASSERT_TRUE(saved.stylization.params.count("saturation"));
    EXPECT_EQ(std::get<double>(saved.stylization.params.at("saturation")), 0.25);
}

// File > Open loads on a worker thread: the result replaces the scene when it is done; a cancelled load
// leaves the open scene as it was.
TEST(EditorWorkflow, BackgroundOpenLoadsOrCancels) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the editor tests need a display (xvfb-run)";
    const fs::path dir = freshDir("easel_bgload");
    const std::string marked = (dir / "marked.glb").string(), loaded = (dir / "loaded.glb").string(),
                      kept = (dir / "kept.glb").string();
    // A scene told apart from the demo by its painted sphere.
    ASSERT_EQ(runScript(dir, "{\"op\":\"select\",\"name\":\"Sphere\"}\n"
                             "{\"op\":\"flood\",\"channel\":\"pigment.density\",\"value\":1}\n"
                             "{\"op\":\"save\",\"path\":\"" +
                                 marked + "\"}\n{\"op\":\"quit\"}\n"),
              0);
    auto sphereIsPainted = [](const std::string& file) {
        easel::Scene s = easel::loadScene(file);
        for (const auto& n : s.nodes)
            if (n.name == "Sphere")
                return s.meshes.at(static_cast<size_t>(n.mesh)).primitives.at(0).painted.anyPainted();
        ADD_FAILURE() << "no Sphere in " << file;
        return false;
    };
    ASSERT_TRUE(sphereIsPainted(marked));
    ASSERT_EQ(runScript(dir, "{\"op\":\"open\",\"path\":\"" + marked +
                                 "\",\"background\":true}\n"
                                 "{\"op\":\"wait\"}\n{\"op\":\"save\",\"path\":\"" +
                                 loaded + "\"}\n{\"op\":\"quit\"}\n"),
              0)
        << "see " << (dir / "log.txt");
    EXPECT_TRUE(sphereIsPainted(loaded)) << "the background load replaced the scene";
    ASSERT_EQ(runScript(dir, "{\"op\":\"open\",\"path\":\"" + marked +
                                 "\",\"background\":true}\n"
                                 "{\"op\":\"cancel\"}\n{\"op\":\"save\",\"path\":\"" +
                                 kept + "\"}\n{\"op\":\"quit\"}\n"),
              0)
        << "see " << (dir / "log.txt");
    EXPECT_FALSE(sphereIsPainted(kept)) << "a cancelled load must leave the open (demo) scene";
    // A failing background load reports its reason through "wait" (the script's line 2): status 1, not a
    // crash, and one line naming the file and the problem.
    const std::string missing = (dir / "nonexistent.glb").string();
    EXPECT_TRUE(easel::testing::failedWithOneLine(runScript(dir, "{\"op\":\"open\",\"path\":\"" + missing +
                                                                     "\",\"background\":true}\n"
                                                                     "{\"op\":\"wait\"}\n"),
                                                  dir / "log.txt",
                                                  {"script.jsonl:2: wait: " + missing + ": file not found"}));
}

// A script names files in its own folder: it may not read a scene outside it (nor outside the shipped data
// or an --asset-path folder), and it writes only in its folder or under --script-output. Relative paths
// start at the script's folder, not the working directory.
TEST(EditorWorkflow, ScriptPathsAreConfinedToTheScriptsFolder) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the editor tests need a display (xvfb-run)";
    const fs::path dir = freshDir("easel_script_confined"), outside = freshDir("easel_script_outside");
    const std::string escape = (outside / "escaped.glb").string();
    EXPECT_TRUE(easel::testing::failedWithOneLine(
        runScript(dir, "{\"op\":\"save\",\"path\":\"" + escape + "\"}\n"), dir / "log.txt",
        {"script.jsonl:1", escape, "outside the script's folder", "--script-output"}));
    EXPECT_FALSE(fs::exists(escape));
    EXPECT_TRUE(easel::testing::failedWithOneLine(
        runScript(dir, "{\"op\":\"save\",\"path\":\"../easel_script_outside/up.glb\"}\n"), dir / "log.txt",
        {"script.jsonl:1", "outside the script's folder"}));
    EXPECT_FALSE(fs::exists(outside / "up.glb"));
    // Reading: a scene beside the script opens by a relative name; one outside is refused.
    ASSERT_EQ(runScript(dir, "{\"op\":\"save\",\"path\":\"here.glb\"}\n{\"op\":\"quit\"}\n"), 0)
        << easel::testing::fileText(dir / "log.txt");
    ASSERT_TRUE(fs::exists(dir / "here.glb"));
    ASSERT_EQ(runScript(dir, "{\"op\":\"open\",\"path\":\"here.glb\"}\n{\"op\":\"quit\"}\n"), 0)
        << easel::testing::fileText(dir / "log.txt");
    fs::copy_file(dir / "here.glb", outside / "there.glb");
    EXPECT_TRUE(easel::testing::failedWithOneLine(
        runScript(dir, "{\"op\":\"open\",\"path\":\"" + (outside / "there.glb").string() + "\"}\n"),
        dir / "log.txt", {"script.jsonl:1", "there.glb", "outside the script's folder", "--asset-path"}));
}

// File > Render: a 3-frame sequence rendered from the GUI (the script op runs the dialog's job, one renderer
// call per UI frame) is the same, frame for frame, as `easel render` of the same frames (within 1/255); the
// render is no edit (the scene stays unmodified: a close closes at once); a cancelled render leaves only
// complete frames.
TEST(EditorWorkflow, RenderFromTheGuiMatchesEaselRender) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the editor tests need a display (xvfb-run)";
    const fs::path dir = freshDir("easel_gui_render");
    const std::string keyed = (dir / "keyed.gltf").string();
    // Paint and parameter keys at frames 1 and 6: the frames of the render differ.
    std::string s;
    s += "{\"op\":\"select\",\"name\":\"Sphere\"}\n{\"op\":\"frame\",\"frame\":1}\n";
    s += "{\"op\":\"flood\",\"channel\":\"pigment.density\",\"value\":-1.0}\n";
    s += "{\"op\":\"key\",\"what\":\"paint\",\"map\":\"pigment\"}\n";
    s += "{\"op\":\"param\",\"name\":\"saturation\",\"value\":1.0}\n";
    s += "{\"op\":\"key\",\"what\":\"param\",\"name\":\"saturation\"}\n{\"op\":\"frame\",\"frame\":6}\n";
    s += "{\"op\":\"reset\",\"channel\":\"pigment.density\"}\n";
    s += "{\"op\":\"flood\",\"channel\":\"pigment.density\",\"value\":2.0}\n";
    s += "{\"op\":\"key\",\"what\":\"paint\",\"map\":\"pigment\"}\n";
    s += "{\"op\":\"param\",\"name\":\"saturation\",\"value\":0.2}\n";
    s += "{\"op\":\"key\",\"what\":\"param\",\"name\":\"saturation\"}\n";
    s += "{\"op\":\"save\",\"path\":\"" + keyed + "\"}\n{\"op\":\"quit\"}\n";
    ASSERT_EQ(runScript(dir, s), 0) << "see " << (dir / "log.txt");

    const std::string gui = (dir / "gui.####.png").string(), cancelled = (dir / "cancel.####.png").string();
    const std::string never = (dir / "never.glb").string();
    std::string r;
    r += "{\"op\":\"open\",\"path\":\"" + keyed + "\"}\n";
    r += "{\"op\":\"render\",\"path\":\"" + gui + "\",\"size\":[160,90],\"frames\":\"2-4\"}\n";
    // In the background: the render op and the next command each take one step (the warm-up frame 0, then
    // frame 1); the cancel lets frame 1's write complete and starts no other frame.
    r += "{\"op\":\"render\",\"path\":\"" + cancelled +
         "\",\"size\":[160,90],\"frames\":\"1-3\",\"background\":true}\n";
    r += "{\"op\":\"frame\",\"frame\":3}\n{\"op\":\"cancel\"}\n";
    r += "{\"op\":\"close\"}\n{\"op\":\"save\",\"path\":\"" + never + "\"}\n";
    ASSERT_EQ(runScript(dir, r), 0) << "see " << (dir / "log.txt");
    EXPECT_FALSE(fs::exists(never)) << "rendering changed the scene: the close asked about unsaved changes";

    const std::string cli = (dir / "cli.####.png").string();
    const std::string cmd = easel::testing::easelBinary() + " render " + keyed +
                            " --frames 2-4 --size 160x90 --output " + cli + " > " +
                            (dir / "cli.txt").string() + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << (dir / "cli.txt");
    std::vector<easel::Image> frames;
    for (int f = 2; f <= 4; ++f) {
        const std::string a = (dir / ("gui.000" + std::to_string(f) + ".png")).string();
        const std::string b = (dir / ("cli.000" + std::to_string(f) + ".png")).string();
        ASSERT_TRUE(fs::exists(a)) << a;
        ASSERT_TRUE(fs::exists(b)) << b;
        const easel::Image x = easel::readImage(a), y = easel::readImage(b);
        ASSERT_EQ(x.width, 160);
        ASSERT_EQ(x.height, 90);
        ASSERT_EQ(x.pixels.size(), y.pixels.size());
        float worst = 0.0f;
        size_t equal = 0;
        for (size_t i = 0; i < x.pixels.size(); ++i) {
            worst = std::max(worst, std::abs(x.pixels[i] - y.pixels[i]));
            equal += x.pixels[i] == y.pixels[i];
        }
        EXPECT_LE(worst, 1.0f / 255.0f + 1e-6f) << "frame " << f;
        std::printf("frame %d: %zu of %zu values equal, largest difference %.4f\n", f, equal, x.pixels.size(),
                    static_cast<double>(worst));
        frames.push_back(x);
    }
    double change = 0.0;
    for (size_t i = 0; i < frames[0].pixels.size(); ++i)
        change += std::abs(frames[0].pixels[i] - frames[2].pixels[i]);
    EXPECT_GT(change / static_cast<double>(frames[0].pixels.size()), 1e-3)
        << "the keys should change the frames";

    // The cancelled render: frame 1 complete, no later frame started.
    ASSERT_TRUE(fs::exists(dir / "cancel.0001.png"));
    const easel::Image one = easel::readImage((dir / "cancel.0001.png").string());
    EXPECT_EQ(one.width, 160);
    EXPECT_EQ(one.height, 90);
    EXPECT_FALSE(fs::exists(dir / "cancel.0002.png"));
    EXPECT_FALSE(fs::exists(dir / "cancel.0003.png"));

    // A bad request is refused with the field named (status 1, not a crash, and one line: the command, the
    // field, the problem), and nothing is written.
    EXPECT_TRUE(easel::testing::failedWithOneLine(
        runScript(dir,
                  "{\"op\":\"render\",\"path\":\"" + (dir / "one.png").string() + "\",\"frames\":\"1-3\"}\n"),
        dir / "log.txt",
        {"script.jsonl:1: render: output: a sequence needs a frame-number pattern in '" +
         (dir / "one.png").string() + "'"}));
    EXPECT_FALSE(fs::exists(dir / "one.png"));
}

// What only the scene requires: an idle editor draws nothing (no redraw over many loop iterations), one edit
// draws one frame, and a dab on an already painted map uploads only the changed range of that map.
TEST(EditorWorkflow, IdleEditorDoesNotRedrawAndADabUploadsOnlyItsRange) {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "the editor tests need a display (xvfb-run)";
    const fs::path dir = freshDir("easel_counts");
    const std::string first = (dir / "first.glb").string(), second = (dir / "second.glb").string();
    auto stats = [&](int i) { return (dir / ("stats" + std::to_string(i) + ".json")).string(); };
    std::string s;
    s += "{\"op\":\"select\",\"name\":\"Sphere\"}\n";
    s += "{\"op\":\"brush\",\"channel\":\"pigment.density\",\"mode\":\"add\",\"radius_px\":10,\"strength\":1,"
         "\"falloff\":\"constant\"}\n";
    s += "{\"op\":\"stroke\",\"points\":[[0.35,0.55],[0.45,0.56]]}\n"; // allocates the map
    s += "{\"op\":\"save\",\"path\":\"" + first + "\"}\n";
    s += "{\"op\":\"stats\",\"path\":\"" + stats(0) + "\"}\n";
    s += "{\"op\":\"idle\",\"frames\":30}\n";
    s += "{\"op\":\"stats\",\"path\":\"" + stats(1) + "\"}\n";
    s += "{\"op\":\"stroke\",\"points\":[[0.37,0.56],[0.41,0.56]]}\n";
    s += "{\"op\":\"stats\",\"path\":\"" + stats(2) + "\"}\n";
    s += "{\"op\":\"save\",\"path\":\"" + second + "\"}\n{\"op\":\"quit\"}\n";
    ASSERT_EQ(runScript(dir, s), 0) << "see " << (dir / "log.txt");
    auto read = [](const std::string& f) {
        std::ifstream in(f);
        return nlohmann::json::parse(in);
    };
    const nlohmann::json s0 = read(stats(0)), s1 = read(stats(1)), s2 = read(stats(2));
    // 31 idle iterations of the loop (30 and the one after the stats command): nothing drawn.
    EXPECT_EQ(s1["redraws"], s0["redraws"]);
    EXPECT_EQ(s1["framesRendered"], s0["framesRendered"]);
    // One dab: one frame.
    EXPECT_EQ(s2["redraws"].get<int>(), s1["redraws"].get<int>() + 1);
    EXPECT_EQ(s2["framesRendered"].get<int>(), s1["framesRendered"].get<int>() + 1);
    // Its frame uploaded the vertices between the first and the last one the dab changed, not the map.
    auto sphere = [](const std::string& file) {
        easel::Scene scene = easel::loadScene(file);
        for (const auto& n : scene.nodes)
            if (n.name == "Sphere") return scene.meshes.at(static_cast<size_t>(n.mesh)).primitives.at(0);
        ADD_FAILURE() << "no Sphere in " << file;
        return easel::Primitive{};
    };
    const easel::Primitive a = sphere(first), b = sphere(second);
    ASSERT_TRUE(a.painted.painted(easel::ControlMap::Pigment));
    const auto &va = a.painted.values(easel::ControlMap::Pigment),
               &vb = b.painted.values(easel::ControlMap::Pigment);
    ASSERT_EQ(va.size(), vb.size());
    size_t lo = va.size(), hi = 0, changed = 0;
    for (size_t v = 0; v < va.size(); ++v)
        if (va[v] != vb[v]) lo = std::min(lo, v), hi = std::max(hi, v), ++changed;
    ASSERT_GT(changed, 5u);
    const size_t uploaded = s2["frameBytesUploaded"].get<size_t>();
    const size_t vertexBytes = sizeof(float) * 3;
    EXPECT_GE(uploaded, changed * vertexBytes);
    EXPECT_LE(uploaded, (hi - lo + 1) * vertexBytes);
    EXPECT_LT(uploaded, va.size() * vertexBytes / 4) << "the whole map is " << va.size() * vertexBytes;
    EXPECT_GT(s2["controlRangeUploads"].get<int>(), s1["controlRangeUploads"].get<int>());
}
