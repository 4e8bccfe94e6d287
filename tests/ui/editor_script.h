#pragma once
// Running the easel executable from the editor tests: the binary, a fresh folder per test, and the editor
// driven by a script in the real window.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace easel::testing {

inline std::string easelBinary() {
    return std::string(EASEL_BINARY_DIR) + "/app/easel";
}

inline std::filesystem::path freshDir(const std::string& name) {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// Runs the editor (the demo scene) with a script, its own state folder (no recovery offers from other
// runs) and its output in dir/log.txt. Returns the exit status.
inline int runScript(const std::filesystem::path& dir, const std::string& lines) {
    const std::filesystem::path script = dir / "script.jsonl";
    std::ofstream(script) << lines;
    const std::string cmd = "XDG_STATE_HOME=" + (dir / "state").string() + " " + easelBinary() +
                            " --script " + script.string() + " > " + (dir / "log.txt").string() + " 2>&1";
    int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 128;
}

} // namespace easel::testing
