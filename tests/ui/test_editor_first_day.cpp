// An artist's first day in the editor, driven by real mouse and keyboard events: the X server's XTEST
// posts them (script op "input"), GLFW delivers them to the window as from a hand, each editor run on an X
// server of its own (tests/ui/own_display.sh). Each test is one item an artist from Maya or Blender
// expects: strokes that end where the button is released however slow the frame, paint that stays on a
// keyed object, handles that move the whole selection, the outliner's Ctrl/Shift clicks, file dialogs that
// open where the work is and take Enter, a panel width that is remembered, viewport shading, Blender's
// middle-drag orbit, and view bookmarks saved with the scene.
#include "editor_script.h"
#include "io/image.h"
#include "io/scene_io.h"
#include "scene/primitives.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace fs = std::filesystem;
using easel::testing::fileText;
using easel::testing::freshDir;
using easel::testing::runScript;
using nlohmann::json;

namespace {

std::string q(const fs::path& p) {
    return json(p.string()).dump();
}

// A script line writing the editor's state to `file` (op "stats").
std::string stats(const fs::path& file) {
    return "{\"op\":\"stats\",\"path\":" + q(file) + "}\n";
}

json readJson(const fs::path& file) {
    return json::parse(fileText(file));
}

// Runs the lines then quits; fails the test with the editor's log when the run failed.
::testing::AssertionResult run(const fs::path& dir, const std::string& lines, const std::string& env = "") {
    std::ofstream(dir / "env.txt") << env;
    const int status = runScript(dir, lines + "{\"op\":\"quit\"}\n");
    if (status == 0) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "the editor exited with " << status << ":\n"
                                         << fileText(dir / "log.txt");
}

std::set<uint32_t> painted(const easel::Scene& s, const std::string& node, easel::ControlMap map, int c) {
    std::set<uint32_t> out;
    for (const auto& n : s.nodes) {
        if (n.name != node || n.mesh < 0) continue;
        const auto& p = s.meshes[static_cast<size_t>(n.mesh)].primitives.at(0);
        if (!p.painted.painted(map)) continue;
        const auto& v = p.painted.values(map);
        for (uint32_t i = 0; i < v.size(); ++i)
            if (v[i][c] != 0.0f) out.insert(i);
    }
    return out;
}

glm::vec3 translationOf(const easel::Scene& s, const std::string& node) {
    for (const auto& n : s.nodes)
        if (n.name == node) return n.transform.translation;
    ADD_FAILURE() << "no node " << node;
    return glm::vec3(0.0f);
}

const char* kSelectSphere = "{\"op\":\"select\",\"name\":\"Sphere\"}\n";

} // namespace

// The stroke is released while a frame takes a second, and the hand moves on over the object half a second
// later: the stroke still ends at the release point (the vertices the same path painted through the stroke
// command paints, to the pixel rounding of real pointer positions), it is one undo step, and the motion
// after the release paints nothing (the path that goes on to where the hand went paints many more).
TEST(FirstDay, AStrokeReleasedDuringASlowFrameEndsWhereTheButtonWasReleased) {
    const fs::path dir = freshDir("easel_first_day_stroke");
    const fs::path saved = dir / "painted.glb", st = dir / "stats.json";
    const std::string path = "[0.35,0.55],[0.40,0.555],[0.45,0.56],[0.50,0.565],[0.55,0.57]",
                      after = "[0.45,0.50],[0.40,0.45],[0.36,0.62]";
    std::string s = kSelectSphere;
    s += "{\"op\":\"brush\",\"channel\":\"pigment.density\",\"mode\":\"add\",\"radius_px\":14,\"strength\":1,"
         "\"value\":1}\n";
    s += "{\"op\":\"input\",\"events\":[{\"move\":[0.35,0.55]},{\"key\":\"b\"},{\"frames\":1}]}\n";
    s += "{\"op\":\"input\",\"frame_ms\":1000,\"events\":[{\"press\":\"left\"},{\"move\":[0.40,0.555]},"
         "{\"move\":[0.45,0.56]},{\"move\":[0.50,0.565]},{\"move\":[0.55,0.57]},{\"release\":\"left\"},"
         "{\"wait\":500},{\"move\":[0.45,0.50]},{\"move\":[0.40,0.45]},{\"move\":[0.36,0.62]},{\"wait\":300}]"
         "}\n";
    s += stats(st);
    s += "{\"op\":\"brush\",\"channel\":\"edge.intensity\"}\n";
    s += "{\"op\":\"stroke\",\"points\":[" + path + "]}\n";
    s += "{\"op\":\"brush\",\"channel\":\"abstraction.detail\"}\n";
    s += "{\"op\":\"stroke\",\"points\":[" + path + "," + after + "]}\n";
    s += "{\"op\":\"save\",\"path\":" + q(saved) + "}\n";
    ASSERT_TRUE(run(dir, s));
    const json j = readJson(st);
    EXPECT_EQ(j["undoSteps"], 1) << "press, motions and release are one stroke, one undo step";
    EXPECT_EQ(j["undoLabel"], "Paint pigment.density");
    const easel::Scene scene = easel::loadScene(saved.string());
    const auto real = painted(scene, "Sphere", easel::ControlMap::Pigment, 2);
    const auto reference = painted(scene, "Sphere", easel::ControlMap::Edge, 0);
    const auto onwards = painted(scene, "Sphere", easel::ControlMap::Abstraction, 0);
    ASSERT_FALSE(reference.empty());
    ASSERT_GT(onwards.size(), reference.size() + 20) << "the motion after the release passes over the sphere";
    size_t differ = 0, beyond = 0;
    for (uint32_t v : real) differ += !reference.count(v), beyond += onwards.count(v) && !reference.count(v);
    for (uint32_t v : reference) differ += !real.count(v);
    EXPECT_LE(differ, 4u) << "the real events painted " << real.size() << " vertices, the path "
                          << reference.size();
    EXPECT_LE(beyond, 2u) << "vertices painted only by the motion after the release";
}

// Auto-key (on by default): a stroke on a control map that has keys is keyed at the current frame in the
// same undo step, and survives a frame change. Turned off (its checkbox clicked), the change is reported
// as unkeyed and no key is made: the next frame change replaces it with the keys' values.
TEST(FirstDay, PaintOnAKeyedMapIsKeptByAutoKeyOrReportedWhenItIsOff) {
    const fs::path dir = freshDir("easel_first_day_autokey");
    const fs::path on = dir / "on.json", off = dir / "off.json", after = dir / "after.json",
                   kept = dir / "kept.glb", lost = dir / "lost.glb";
    const std::string stroke = "{\"op\":\"pointer\",\"events\":[[\"press\",0.36,0.55],[\"move\",0.42,0.56],["
                               "\"release\",0.46,0.56]]}\n";
    std::string s = kSelectSphere;
    s += "{\"op\":\"flood\",\"channel\":\"pigment.density\",\"value\":0.5}\n";
    s += "{\"op\":\"frame\",\"frame\":1}\n{\"op\":\"key\"}\n{\"op\":\"frame\",\"frame\":10}\n";
    s += "{\"op\":\"brush\",\"channel\":\"pigment.density\",\"mode\":\"add\",\"radius_px\":18,\"strength\":1}"
         "\n";
    s += stroke + stats(on);
    s += "{\"op\":\"frame\",\"frame\":20}\n{\"op\":\"frame\",\"frame\":10}\n";
    s += "{\"op\":\"save\",\"path\":" + q(kept) + "}\n";
    // Auto-key off: the real checkbox, clicked.
    s += "{\"op\":\"input\",\"events\":[{\"move\":\"timeline/"
         "autokey\"},{\"click\":\"left\"},{\"frames\":1}]}\n";
    s += "{\"op\":\"frame\",\"frame\":15}\n" + stroke + stats(off);
    s += "{\"op\":\"frame\",\"frame\":20}\n" + stats(after);
    s += "{\"op\":\"save\",\"path\":" + q(lost) + "}\n";
    ASSERT_TRUE(run(dir, s));
    const json a = readJson(on), b = readJson(off), c = readJson(after);
    EXPECT_EQ(a["autoKey"], true);
    EXPECT_EQ(a["undoLabel"], "Paint pigment.density (auto-key)") << "stroke and key are one step";
    EXPECT_EQ(a["unkeyedPaint"], 0);
    const auto keysOf = [](const fs::path& file) {
        const easel::Scene scene = easel::loadScene(file.string());
        for (const auto& n : scene.nodes)
            if (n.name == "Sphere")
                return scene.meshes[static_cast<size_t>(n.mesh)]
                    .primitives[0]
                    .keys.maps[static_cast<size_t>(easel::ControlMap::Pigment)]
                    .size();
        return size_t(0);
    };
    EXPECT_EQ(keysOf(kept), 2u) << "frame 1 and the auto-key at frame 10";
    EXPECT_EQ(b["autoKey"], false);
    EXPECT_EQ(b["undoLabel"], "Paint pigment.density");
    EXPECT_EQ(b["unkeyedPaint"], 1) << "the unkeyed change is reported while it can still be keyed";
    EXPECT_EQ(c["unkeyedPaint"], 0) << "the frame change replaced it";
    EXPECT_EQ(keysOf(lost), 2u) << "no key at frame 15";
}

// Ctrl+click in the outliner adds an object; the move handle then moves both, by the same world vector,
// and one undo puts both back. Shift+click selects the rows between.
TEST(FirstDay, HandlesMoveTheWholeSelectionAsOneUndoStep) {
    const fs::path dir = freshDir("easel_first_day_multi");
    const fs::path moved = dir / "moved.glb", undone = dir / "undone.glb", sel = dir / "sel.json",
                   range = dir / "range.json", st = dir / "stats.json";
    std::string s;
    s += "{\"op\":\"input\",\"events\":[{\"move\":\"outliner/Sphere\"},{\"click\":\"left\"},{\"frames\":1},"
         "{\"key_down\":\"Control_L\"},{\"move\":\"outliner/Torus\"},{\"click\":\"left\"},"
         "{\"key_up\":\"Control_L\"},{\"frames\":1}]}\n";
    s += stats(sel);
    s += "{\"op\":\"input\",\"events\":[{\"move\":[0.5,0.5]},{\"key\":\"w\"},{\"frames\":1}]}\n";
    s += "{\"op\":\"drag\",\"handle\":\"x\",\"pixels\":[80,0]}\n";
    s += stats(st);
    s += "{\"op\":\"save\",\"path\":" + q(moved) + "}\n";
    s += "{\"op\":\"input\",\"events\":[{\"key_down\":\"Control_L\"},{\"key\":\"z\"},{\"key_up\":\"Control_"
         "L\"},"
         "{\"frames\":1}]}\n";
    s += "{\"op\":\"save\",\"path\":" + q(undone) + "}\n";
    s += "{\"op\":\"input\",\"events\":[{\"move\":\"outliner/Ground\"},{\"click\":\"left\"},{\"frames\":1},"
         "{\"key_down\":\"Shift_L\"},{\"move\":\"outliner/Box\"},{\"click\":\"left\"},"
         "{\"key_up\":\"Shift_L\"},{\"frames\":1}]}\n";
    s += stats(range);
    ASSERT_TRUE(run(dir, s));
    EXPECT_EQ(readJson(sel)["selection"], json({"Sphere", "Torus"}));
    EXPECT_EQ(readJson(range)["selection"], json({"Ground", "Sphere", "Torus", "Box"}));
    EXPECT_EQ(readJson(st)["undoLabel"], "Move 2 objects");
    const easel::Scene before = easel::makeDemoScene(), after = easel::loadScene(moved.string()),
                       back = easel::loadScene(undone.string());
    const glm::vec3 dSphere = translationOf(after, "Sphere") - translationOf(before, "Sphere"),
                    dTorus = translationOf(after, "Torus") - translationOf(before, "Torus");
    EXPECT_GT(dSphere.x, 0.05f) << "the drag moved the sphere along +x";
    EXPECT_NEAR(dSphere.x, dTorus.x, 1e-4f) << "both by the same world vector";
    EXPECT_NEAR(dSphere.y, 0.0f, 1e-5f);
    EXPECT_NEAR(dTorus.z, 0.0f, 1e-5f);
    for (const char* n : {"Sphere", "Torus", "Box"})
        EXPECT_EQ(translationOf(back, n), translationOf(before, n)) << n << ": one undo puts both back";
}

namespace {

std::string keys(std::initializer_list<const char*> held, const char* key) {
    std::string s = "{\"op\":\"input\",\"events\":[";
    for (const char* h : held) s += "{\"key_down\":\"" + std::string(h) + "\"},";
    s += "{\"key\":\"" + std::string(key) + "\"}";
    for (const char* h : held) s += ",{\"key_up\":\"" + std::string(h) + "\"}";
    return s + ",{\"frames\":2}]}\n";
}

std::string clickOn(const std::string& widget) {
    return "{\"op\":\"input\",\"events\":[{\"move\":" + json(widget).dump() +
           "},{\"frames\":1},{\"click\":\"left\"},{\"frames\":2}]}\n";
}

// A drag with `button` from a viewport point by `du` across, in steps with a frame each (as a hand moves),
// with `held` keys down.
std::string viewportDrag(const char* button, double du, std::initializer_list<const char*> held = {}) {
    std::string s = "{\"op\":\"input\",\"events\":[{\"move\":[0.5,0.5]},{\"frames\":1},";
    for (const char* h : held) s += "{\"key_down\":\"" + std::string(h) + "\"},";
    s += "{\"press\":\"" + std::string(button) + "\"},{\"frames\":1}";
    for (int k = 1; k <= 4; ++k)
        s += ",{\"move\":[" + std::to_string(0.5 + du * k / 4.0) + ",0.5]},{\"frames\":1}";
    s += ",{\"release\":\"" + std::string(button) + "\"}";
    for (const char* h : held) s += ",{\"key_up\":\"" + std::string(h) + "\"}";
    return s + ",{\"frames\":2}]}\n";
}

struct HomeFolder {
    explicit HomeFolder(const fs::path& home) : saved_(std::getenv("HOME") ? std::getenv("HOME") : "") {
        fs::create_directories(home);
        setenv("HOME", home.c_str(), 1);
    }
    ~HomeFolder() { setenv("HOME", saved_.c_str(), 1); }
    std::string saved_;
};

} // namespace

// Save As opens in the scene's folder, else the folder last saved to, else the home folder (never the
// program's folder); Enter in the dialog saves.
TEST(FirstDay, FileDialogsOpenWhereTheWorkIsAndEnterConfirms) {
    const fs::path dir = freshDir("easel_first_day_dialogs");
    const HomeFolder home(dir / "home");
    fs::create_directories(dir / "work");
    const fs::path a = dir / "a.json", b = dir / "b.json", c = dir / "c.json", d = dir / "d.json";
    const std::string saveAs = keys({"Control_L", "Shift_L"}, "s");
    // A new scene (the demo has no file): the home folder; Enter saves there under the name offered.
    ASSERT_TRUE(run(dir, saveAs + stats(a) + keys({}, "Return") + stats(b) +
                             "{\"op\":\"save\",\"path\":" + q(dir / "work" / "w.gltf") + "}\n"));
    EXPECT_EQ(readJson(a)["fileDialog"], (dir / "home").string());
    EXPECT_EQ(readJson(b)["fileDialog"], "") << "Enter closed the dialog";
    EXPECT_EQ(readJson(b)["scenePath"], (dir / "home" / "scene.glb").string());
    EXPECT_TRUE(fs::exists(dir / "home" / "scene.glb"));
    // A scene from a file: its folder; Enter saves w.glb beside it.
    ASSERT_TRUE(run(dir, "{\"op\":\"open\",\"path\":" + q(dir / "work" / "w.gltf") +
                             "}\n{\"op\":\"wait\"}\n" + saveAs + stats(c) + keys({}, "Return")));
    EXPECT_EQ(readJson(c)["fileDialog"], (dir / "work").string());
    EXPECT_TRUE(fs::exists(dir / "work" / "w.glb"));
    // A new scene again: the folder last saved to (remembered between runs).
    ASSERT_TRUE(run(dir, saveAs + stats(d) + keys({}, "Escape")));
    EXPECT_EQ(readJson(d)["fileDialog"], (dir / "work").string());
}

// The left panel's edge dragged wider; the next run opens with that width.
TEST(FirstDay, TheLeftPanelWidthIsDraggedAndRemembered) {
    const fs::path dir = freshDir("easel_first_day_panel");
    const fs::path a = dir / "a.json", b = dir / "b.json", c = dir / "c.json";
    std::string s = stats(a);
    s += "{\"op\":\"input\",\"events\":[{\"move\":{\"widget\":\"panel/"
         "left\",\"edge\":\"right\"}},{\"frames\":2},"
         "{\"press\":\"left\"},{\"frames\":1}";
    for (int k = 1; k <= 4; ++k) // positions from where the edge was before the drag
        s += ",{\"move\":{\"widget\":\"panel/left\",\"edge\":\"right\",\"dx\":" + std::to_string(30 * k) +
             "}},{\"frames\":1}";
    s += ",{\"release\":\"left\"},{\"frames\":2}]}\n" + stats(b);
    ASSERT_TRUE(run(dir, s));
    const double before = readJson(a)["leftPanelWidth"], after = readJson(b)["leftPanelWidth"];
    EXPECT_GT(after, before + 60.0) << "the drag widened the panel (" << before << " -> " << after << ")";
    ASSERT_TRUE(run(dir, stats(c)));
    EXPECT_NEAR(readJson(c)["leftPanelWidth"].get<double>(), after, 1.0) << "the next run keeps the width";
}

// 6, 7, 8 and 5 switch the viewport between the framework alone, flat colour, the control overlay and the
// style: different pictures, and the scene is not edited.
TEST(FirstDay, ViewportShadingKeysChangeTheViewNotTheScene) {
    const fs::path dir = freshDir("easel_first_day_shading");
    std::string s = "{\"op\":\"input\",\"events\":[{\"move\":[0.5,0.5]},{\"frames\":1}]}\n";
    s += "{\"op\":\"screenshot\",\"path\":" + q(dir / "style.png") + "}\n";
    const char* modes[] = {"6", "7", "8", "5"};
    for (const char* k : modes)
        s += keys({}, k) + stats(dir / (std::string(k) + ".json")) +
             "{\"op\":\"screenshot\",\"path\":" + q(dir / (std::string(k) + ".png")) + "}\n";
    ASSERT_TRUE(run(dir, s));
    EXPECT_EQ(readJson(dir / "6.json")["shading"], "Framework (no style)");
    EXPECT_EQ(readJson(dir / "7.json")["shading"], "Flat colour");
    EXPECT_EQ(readJson(dir / "8.json")["shading"], "Control overlay");
    EXPECT_EQ(readJson(dir / "5.json")["shading"], "Style");
    EXPECT_EQ(readJson(dir / "5.json")["undoSteps"], 0) << "shading is a view setting, not an edit";
    const auto image = [&](const std::string& n) { return easel::readImage((dir / (n + ".png")).string()); };
    const auto diff = [](const easel::Image& x, const easel::Image& y) {
        double sum = 0.0;
        for (size_t i = 0; i < x.pixels.size() && i < y.pixels.size(); ++i)
            sum += std::abs(x.pixels[i] - y.pixels[i]);
        return sum / static_cast<double>(std::max<size_t>(x.pixels.size(), 1));
    };
    const easel::Image style = image("style");
    EXPECT_GT(diff(style, image("6")), 0.003) << "the framework alone is not the style";
    EXPECT_GT(diff(image("6"), image("7")), 0.01) << "flat colour is not the lit framework";
    EXPECT_LT(diff(style, image("5")), 1e-3) << "5 goes back to the style";
}

// With "Middle-drag orbits" (a preference kept between runs) the middle button orbits as in Blender;
// without it a middle drag leaves the view alone (Maya: Alt+middle pans).
TEST(FirstDay, MiddleDragOrbitsWhenTheBlenderOptionIsOn) {
    for (bool blender : {false, true}) {
        const fs::path dir = freshDir(std::string("easel_first_day_mmb_") + (blender ? "on" : "off"));
        fs::create_directories(dir / "state" / "easel");
        std::ofstream(dir / "state" / "easel" / "editor.json")
            << json({{"middleDragOrbits", blender}}).dump() << "\n";
        const fs::path a = dir / "a.json", b = dir / "b.json";
        ASSERT_TRUE(run(dir, stats(a) + viewportDrag("middle", 0.2) + stats(b)));
        const double yaw0 = readJson(a)["camera"]["yaw"], yaw1 = readJson(b)["camera"]["yaw"];
        if (blender)
            EXPECT_GT(std::abs(yaw1 - yaw0), 0.3) << "middle-drag orbited";
        else
            EXPECT_EQ(yaw1, yaw0) << "without the option a plain middle drag does not orbit";
    }
}

// Ctrl+B bookmarks the view, Alt+drag moves away, Ctrl+1 comes back; the bookmark is saved with the scene
// and its adding is one undo step.
TEST(FirstDay, ViewBookmarksComeBackAndAreSavedWithTheScene) {
    const fs::path dir = freshDir("easel_first_day_bookmarks");
    const fs::path a = dir / "a.json", b = dir / "b.json", c = dir / "c.json", d = dir / "d.json",
                   saved = dir / "marked.glb";
    std::string s = "{\"op\":\"input\",\"events\":[{\"move\":[0.5,0.5]},{\"frames\":1}]}\n";
    s += keys({"Control_L"}, "b") + stats(a);
    s += viewportDrag("left", 0.25, {"Alt_L"}) + stats(b);
    s += keys({"Control_L"}, "1") + stats(c);
    s += "{\"op\":\"save\",\"path\":" + q(saved) + "}\n";
    s += keys({"Control_L"}, "z") + stats(d);
    ASSERT_TRUE(run(dir, s));
    EXPECT_EQ(readJson(a)["bookmarks"], json({"View 1"}));
    EXPECT_NE(readJson(b)["camera"], readJson(a)["camera"]) << "Alt+drag orbited";
    EXPECT_EQ(readJson(c)["camera"], readJson(a)["camera"]) << "Ctrl+1 is the bookmarked view";
    const easel::Scene scene = easel::loadScene(saved.string());
    ASSERT_EQ(scene.viewBookmarks.size(), 1u);
    EXPECT_EQ(scene.viewBookmarks[0].name, "View 1");
    EXPECT_EQ(readJson(d)["bookmarks"], json::array()) << "undo removes the bookmark";
}

// Delete, then Ctrl+Z, selects the object again; Ctrl+D shows the copy's move/rotate/scale fields; a click
// on a style preset's thumbnail applies it (one undo step).
TEST(FirstDay, DeleteUndoDuplicateAndPresetClicksWithTheKeyboardAndMouse) {
    const fs::path dir = freshDir("easel_first_day_small");
    const fs::path a = dir / "a.json", b = dir / "b.json", c = dir / "c.json", d = dir / "d.json",
                   e = dir / "e.json";
    std::string s = clickOn("outliner/Torus");
    s += "{\"op\":\"input\",\"events\":[{\"move\":[0.5,0.5]},{\"key\":\"Delete\"},{\"frames\":2}]}\n" +
         stats(a);
    s += keys({"Control_L"}, "z") + stats(b);
    s += keys({"Control_L"}, "d") + stats(c);
    s += clickOn("tab/Presets") + clickOn("preset/Bold edges") + stats(d);
    // A material preset: the same single click, on the selected object's material.
    const std::string scroll = "{\"op\":\"input\",\"events\":[{\"move\":\"panel/left\"},{\"frames\":1},"
                               "{\"scroll\":-40},{\"frames\":3}]}\n";
    s += clickOn("outliner/Sphere") + scroll + clickOn("tree/Material presets") + scroll +
         "{\"op\":\"idle\",\"frames\":30}\n" + clickOn("material-preset/Cangiante") + stats(e);
    ASSERT_TRUE(run(dir, s));
    EXPECT_EQ(readJson(a)["selection"], json::array());
    EXPECT_EQ(readJson(b)["selection"], json({"Torus"})) << "undoing the delete selects it again";
    const json copy = readJson(c);
    ASSERT_EQ(copy["selection"].size(), 1u);
    const auto& widgets = copy["widgets"];
    EXPECT_NE(std::find(widgets.begin(), widgets.end(), "attributes/translate"), widgets.end())
        << "the duplicate shows its Translate field: " << widgets.dump();
    EXPECT_EQ(readJson(d)["undoLabel"], "Preset Bold edges") << "one click applied the preset";
    EXPECT_EQ(readJson(e)["undoLabel"], "Apply material preset Cangiante") << "one click applied it";
}

// Alt+drag away from the default view, View > Camera from view (clicked), F12 and the dialog's Render button
// (clicked): the dialog says it renders through the new camera, and its picture is the command line's
// through that camera. (tests/ui/test_viewport_render.cpp shows that camera's render equals the viewport.)
TEST(FirstDay, F12RendersThroughTheCameraMadeFromTheView) {
    const fs::path dir = freshDir("easel_first_day_f12");
    const HomeFolder home(dir / "home");
    const fs::path a = dir / "a.json", b = dir / "b.json", scene = dir / "shot.gltf";
    std::string s = "{\"op\":\"input\",\"events\":[{\"move\":[0.5,0.5]},{\"frames\":1}]}\n";
    s += viewportDrag("left", 0.15, {"Alt_L"});
    s += "{\"op\":\"save\",\"path\":" + q(scene) + "}\n";
    s += clickOn("menu/View") + clickOn("menu/Camera from view") + stats(a);
    s += "{\"op\":\"save\"}\n";
    s += keys({}, "F12") + stats(b) + clickOn("render/go") + "{\"op\":\"wait\"}\n";
    ASSERT_TRUE(run(dir, s));
    const json ja = readJson(a), jb = readJson(b);
    EXPECT_EQ(ja["lookThrough"].get<int>() >= 0, true) << "the new camera is looked through";
    EXPECT_EQ(jb["renderDialog"], true) << "F12 opened the render dialog";
    EXPECT_EQ(jb["renderCamera"], "'Camera'") << "it renders through the camera made from the view";
    const std::string output = jb["renderOutput"];
    EXPECT_EQ(fs::path(output).parent_path(), dir) << "the render goes beside the scene";
    ASSERT_TRUE(fs::exists(output)) << fileText(dir / "log.txt");
    const easel::Image gui = easel::readImage(output);
    const fs::path cli = dir / "cli.png";
    const std::string cmd = easel::testing::easelBinary() + " render " + scene.string() +
                            " --camera Camera --output " + cli.string() + " --size " +
                            std::to_string(gui.width) + "x" + std::to_string(gui.height) + " > " +
                            (dir / "render.log").string() + " 2>&1";
    ASSERT_EQ(easel::testing::shellStatus(std::system(cmd.c_str())), 0) << fileText(dir / "render.log");
    const easel::Image ref = easel::readImage(cli.string());
    ASSERT_EQ(ref.pixels.size(), gui.pixels.size());
    float worst = 0.0f;
    for (size_t i = 0; i < ref.pixels.size(); ++i)
        worst = std::max(worst, std::abs(ref.pixels[i] - gui.pixels[i]));
    EXPECT_LE(worst * 255.0f, 1.01f) << "F12's picture is the command line's through the same camera";
}

// On a loaded machine (frames of 0.8 s) a key tapped faster than a frame still acts, with the modifier it
// was pressed with: ImGui samples the keyboard once a frame, the editor also takes the presses between.
TEST(FirstDay, QuickKeyTapsDuringSlowFramesAreNotLost) {
    const fs::path dir = freshDir("easel_first_day_taps");
    const fs::path a = dir / "a.json", b = dir / "b.json";
    std::string s = kSelectSphere;
    s += "{\"op\":\"flood\",\"channel\":\"pigment.density\",\"value\":1}\n";
    s += "{\"op\":\"input\",\"frame_ms\":800,\"events\":[{\"move\":[0.5,0.5]},{\"wait\":900},{\"key_down\":"
         "\"6\"},"
         "{\"key_up\":\"6\"},{\"wait\":1000}]}\n" +
         stats(a);
    s += "{\"op\":\"input\",\"frame_ms\":800,\"events\":[{\"key_down\":\"Control_L\"},{\"key_down\":\"z\"},"
         "{\"key_up\":\"z\"},{\"key_up\":\"Control_L\"},{\"wait\":1000}]}\n" +
         stats(b);
    ASSERT_TRUE(run(dir, s));
    EXPECT_EQ(readJson(a)["shading"], "Framework (no style)") << "the tap of 6 between two frames acted";
    EXPECT_EQ(readJson(b)["undoSteps"], 0) << "the quick Ctrl+Z undid the flood";
}

// F2 opens the selected node's name field with its name selected: typing replaces it, Enter renames (one
// undo step). Saving, editing and undoing back to the save leaves the scene unmodified.
TEST(FirstDay, F2RenamesAndUndoingBackToTheSaveIsUnmodified) {
    const fs::path dir = freshDir("easel_first_day_rename");
    const fs::path a = dir / "a.json", b = dir / "b.json", c = dir / "c.json";
    std::string s = clickOn("outliner/Torus") + keys({}, "F2");
    s += "{\"op\":\"input\",\"events\":[{\"key\":\"r\"},{\"key\":\"i\"},{\"key\":\"n\"},{\"key\":\"g\"},"
         "{\"key\":\"Return\"},{\"frames\":2}]}\n" +
         stats(a);
    s += "{\"op\":\"save\",\"path\":" + q(dir / "saved.glb") + "}\n";
    s += "{\"op\":\"flood\",\"channel\":\"pigment.density\",\"value\":1}\n" + stats(b);
    s += keys({"Control_L"}, "z") + stats(c);
    ASSERT_TRUE(run(dir, s));
    EXPECT_EQ(readJson(a)["selection"], json({"ring"}));
    EXPECT_EQ(readJson(b)["modified"], true);
    EXPECT_EQ(readJson(c)["modified"], false) << "undone back to the saved state";
}

// The autosave follows a change within seconds (not minutes): after an edit and ten seconds, the
// recovery file holds it. (A clean exit with unsaved changes keeps the file.)
TEST(FirstDay, TheAutosaveFollowsEachChangeWithinSeconds) {
    const fs::path dir = freshDir("easel_first_day_autosave");
    const fs::path a = dir / "a.json";
    std::string s = kSelectSphere;
    s += "{\"op\":\"flood\",\"channel\":\"pigment.density\",\"value\":1}\n{\"op\":\"idle\",\"frames\":2}\n";
    s += "{\"op\":\"flood\",\"channel\":\"edge.intensity\",\"value\":1}\n";
    s += "{\"op\":\"input\",\"events\":[{\"wait\":6000},{\"wait\":4600},{\"frames\":2}]}\n" + stats(a);
    ASSERT_TRUE(run(dir, s));
    const std::string file = readJson(a)["recoveryFile"];
    ASSERT_TRUE(fs::exists(file)) << file;
    const easel::Scene saved = easel::loadScene(file);
    EXPECT_FALSE(painted(saved, "Sphere", easel::ControlMap::Pigment, 2).empty()) << "the first edit";
    EXPECT_FALSE(painted(saved, "Sphere", easel::ControlMap::Edge, 0).empty()) << "the edit ten seconds ago";
}

// A left drag over the whole viewport selects every object it touches; numpad 1 and 7 turn the view to
// the front and the top, orthographic until an orbit.
TEST(FirstDay, MarqueeSelectionAndStandardViews) {
    const fs::path dir = freshDir("easel_first_day_marquee");
    const fs::path a = dir / "a.json", b = dir / "b.json", c = dir / "c.json", d = dir / "d.json";
    std::string s =
        "{\"op\":\"input\",\"events\":[{\"move\":[0.01,0.01]},{\"frames\":1},{\"press\":\"left\"},"
        "{\"frames\":1},{\"move\":[0.5,0.5]},{\"frames\":1},{\"move\":[0.99,0.99]},{\"frames\":1},"
        "{\"release\":\"left\"},{\"frames\":2}]}\n" +
        stats(a);
    s += keys({}, "KP_1") + stats(b) + keys({}, "KP_7") + stats(c) + viewportDrag("left", 0.1, {"Alt_L"}) +
         stats(d);
    ASSERT_TRUE(run(dir, s));
    const json sel = readJson(a)["selection"];
    for (const char* n : {"Ground", "Sphere", "Torus", "Box", "Cylinder"})
        EXPECT_NE(std::find(sel.begin(), sel.end(), n), sel.end()) << n << " in " << sel.dump();
    EXPECT_NEAR(readJson(b)["camera"]["yaw"].get<double>(), 0.0, 1e-6);
    EXPECT_NEAR(readJson(b)["camera"]["pitch"].get<double>(), 0.0, 1e-6);
    EXPECT_NEAR(readJson(c)["camera"]["pitch"].get<double>(), -1.55, 1e-6) << "looking down from the top";
    EXPECT_EQ(readJson(c)["orthographic"], true) << "a standard view is orthographic";
    EXPECT_EQ(readJson(d)["orthographic"], false) << "orbiting away returns to perspective";
}

// Deleting an object listed before the camera looked through renumbers the nodes: the view stays through
// that camera, and so does F12; undo and redo keep it too.
TEST(FirstDay, TheCameraLookedThroughSurvivesDeletingOtherObjects) {
    const fs::path dir = freshDir("easel_first_day_camera_follow");
    const fs::path a = dir / "a.json", b = dir / "b.json", c = dir / "c.json";
    std::string s = "{\"op\":\"camera_from_view\",\"name\":\"Shot\"}\n" + stats(a);
    s += clickOn("outliner/Ground") + "{\"op\":\"look\",\"node\":\"Shot\"}\n";
    s += "{\"op\":\"input\",\"events\":[{\"move\":\"outliner/"
         "Ground\"},{\"key\":\"Delete\"},{\"frames\":2}]}\n" +
         stats(b);
    s += keys({"Control_L"}, "z") + keys({"Control_L"}, "y") + keys({}, "F12") + stats(c);
    ASSERT_TRUE(run(dir, s));
    EXPECT_EQ(readJson(a)["lookThroughName"], "Shot");
    EXPECT_EQ(readJson(b)["lookThroughName"], "Shot") << "after the delete";
    EXPECT_NE(readJson(b)["lookThrough"], readJson(a)["lookThrough"]) << "the camera's node was renumbered";
    EXPECT_EQ(readJson(c)["lookThroughName"], "Shot") << "after undo and redo";
    EXPECT_EQ(readJson(c)["renderCamera"], "'Shot'");
}
