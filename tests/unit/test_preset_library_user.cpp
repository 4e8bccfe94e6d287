// Shipped presets stay read-only; the user's folder receives every save, and the browser lists both.
#include "io/preset/preset_file.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <variant>

using namespace easel;
namespace fs = std::filesystem;

namespace {
fs::path freshDir(const std::string& name) {
    fs::path d = fs::temp_directory_path() / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}
StylePreset look(const std::string& name, double saturation = 0.5) {
    StylePreset p = stylePresetFromStylization(Stylization{}, name);
    p.params["saturation"] = saturation;
    return p;
}
std::string bytesOf(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}
double saturationOf(const PresetLoad<StylePreset>& r) {
    if (!r.ok()) return -1.0;
    auto it = r.preset->params.find("saturation");
    const double* v = it == r.preset->params.end() ? nullptr : std::get_if<double>(&it->second);
    return v ? *v : -1.0;
}
} // namespace

TEST(PresetLibraryUser, ShippedAreReadOnlyAndUserSavesGoToTheUserFolder) {
    const fs::path shipped = freshDir("easel_shipped"), user = freshDir("easel_user") / "styles";
    saveStylePreset(look("Wet on wet"), (shipped / "wet-on-wet.json").string());
    saveStylePreset(look("Dry brush"), (shipped / "dry-brush.json").string());
    const std::string shippedBytes = bytesOf(shipped / "wet-on-wet.json");
    ASSERT_FALSE(shippedBytes.empty());

    PresetLibrary lib(user.string(), PresetType::Style, shipped.string());
    ASSERT_EQ(lib.entries().size(), 2u);
    for (const auto& e : lib.entries()) EXPECT_TRUE(e.readOnly) << e.id;
    EXPECT_TRUE(lib.loadStyle("dry-brush").ok());

    // Rename and delete of a shipped preset are refused; nothing on disk changes.
    EXPECT_EQ(lib.rename("wet-on-wet", "Soaked").status, PresetStatus::ReadOnly);
    EXPECT_EQ(lib.remove("dry-brush").status, PresetStatus::ReadOnly);
    EXPECT_TRUE(fs::exists(shipped / "dry-brush.json"));

    // A save goes to the user's folder (created on demand); the same name as a shipped one asks first,
    // then the user's copy (other values: a write to the shipped file would change its bytes) takes its
    // place in the list while the shipped file stays byte for byte.
    EXPECT_TRUE(lib.save(look("My look")).ok());
    EXPECT_TRUE(fs::exists(user / "my-look.json"));
    EXPECT_EQ(lib.save(look("Wet on wet", 0.9)).status, PresetStatus::Exists);
    EXPECT_EQ(bytesOf(shipped / "wet-on-wet.json"), shippedBytes); // the refused save wrote nothing
    ASSERT_TRUE(lib.save(look("Wet on wet", 0.9), true).ok());
    EXPECT_EQ(bytesOf(shipped / "wet-on-wet.json"), shippedBytes);
    ASSERT_TRUE(fs::exists(user / "wet-on-wet.json"));
    EXPECT_NE(bytesOf(user / "wet-on-wet.json"), shippedBytes); // the user's copy holds the new values
    ASSERT_EQ(lib.entries().size(), 3u);
    const PresetEntry* mine = lib.find("wet-on-wet");
    ASSERT_NE(mine, nullptr);
    EXPECT_FALSE(mine->readOnly);
    EXPECT_EQ(fs::path(mine->path).parent_path(), user);
    EXPECT_DOUBLE_EQ(saturationOf(lib.loadStyle("wet-on-wet")), 0.9);
    // The user's presets can be renamed and deleted; deleting the override shows the shipped one again.
    EXPECT_TRUE(lib.rename("my-look", "Mine").ok());
    EXPECT_TRUE(lib.remove("wet-on-wet").ok());
    ASSERT_NE(lib.find("wet-on-wet"), nullptr);
    EXPECT_TRUE(lib.find("wet-on-wet")->readOnly);
    EXPECT_DOUBLE_EQ(saturationOf(lib.loadStyle("wet-on-wet")), 0.5);
    EXPECT_EQ(bytesOf(shipped / "wet-on-wet.json"), shippedBytes);
}

TEST(PresetLibraryUser, UserFolderFollowsXdgDataHome) {
    ::setenv("XDG_DATA_HOME", "/tmp/easel-xdg-test", 1);
    EXPECT_EQ(userPresetFolder(PresetType::Style), "/tmp/easel-xdg-test/easel/presets/styles");
    EXPECT_EQ(userPresetFolder(PresetType::Material), "/tmp/easel-xdg-test/easel/presets/materials");
    ::unsetenv("XDG_DATA_HOME");
    const char* home = std::getenv("HOME");
    if (home && *home) {
        EXPECT_EQ(userPresetFolder(PresetType::Style),
                  std::string(home) + "/.local/share/easel/presets/styles");
    }
}
