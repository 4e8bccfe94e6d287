#pragma once
// Running the easel executable from the editor tests: the binary, a fresh folder per test, the editor
// driven by a script in the real window, and the checks of a failed run (its exit status and its reason).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <sys/wait.h>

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

// The status of a std::system call as the shell reports it: the exit status of a command that exited,
// 128 + N for one killed by signal N (a crash: 139 for SIGSEGV, 134 for SIGABRT), -1 when none ran.
inline int shellStatus(int rc) {
    if (rc == -1) return -1;
    if (WIFEXITED(rc)) return WEXITSTATUS(rc);
    if (WIFSIGNALED(rc)) return 128 + WTERMSIG(rc);
    return -1;
}

// Runs the editor (the demo scene) with a script, its own state folder (no recovery offers from other
// runs), its own X server (tests/ui/own_display.sh: the real input events a script posts reach no other
// test's window) and its output in dir/log.txt. Returns the exit status (shellStatus).
inline int runScript(const std::filesystem::path& dir, const std::string& lines,
                     const std::string& args = "") {
    const std::filesystem::path script = dir / "script.jsonl";
    std::ofstream(script) << lines;
    const std::string cmd = "XDG_STATE_HOME=" + (dir / "state").string() + " " + EASEL_TEST_DATA +
                            "/../ui/own_display.sh " + easelBinary() + " --script " + script.string() + " " +
                            args + " > " + (dir / "log.txt").string() + " 2>&1";
    return shellStatus(std::system(cmd.c_str()));
}

// easel's exit status for bad input and failed work alike: main prints the exception's one-line reason as
// "easel: REASON" on stderr and returns 1 (app/main.cpp), and so does a failed editor script
// (EditorApp::runScript). There is no separate status for usage errors.
inline constexpr int kEaselFailed = 1; // a file, scene or render failed
inline constexpr int kEaselUsage = 2;  // the command line was wrong

inline std::string fileText(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// A run of easel that failed as the project requires: it exited by itself with kEaselFailed or, for a
// wrong command line, kEaselUsage (a crash reports 128 + N, see shellStatus), and its output (the file
// `output`), warnings ("easel: warning: ...") and blank lines aside, is exactly one line, "easel: REASON",
// where REASON holds every one of `parts` (the file, the option or field, the problem).
inline ::testing::AssertionResult failedWithOneLine(int status, const std::filesystem::path& output,
                                                    std::initializer_list<std::string_view> parts) {
    const std::string text = fileText(output);
    auto failure = [&](const std::string& what) {
        return ::testing::AssertionFailure()
               << what << " (exit status " << status << "; " << output << " holds:\n"
               << text << ")";
    };
    if (status != kEaselFailed && status != kEaselUsage)
        return failure("expected exit status " + std::to_string(kEaselFailed) + " or " +
                       std::to_string(kEaselUsage));
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.find_first_not_of(" \t\r") == std::string::npos || line.rfind("easel: warning: ", 0) == 0)
            continue;
        lines.push_back(line);
    }
    if (lines.size() != 1)
        return failure("expected one line giving the reason, found " + std::to_string(lines.size()));
    if (lines[0].rfind("easel: ", 0) != 0) return failure("the reason does not start with 'easel: '");
    for (std::string_view part : parts)
        if (lines[0].find(part) == std::string::npos)
            return failure("the reason does not hold '" + std::string(part) + "'");
    return ::testing::AssertionSuccess();
}

} // namespace easel::testing
