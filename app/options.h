#pragma once
// Command-line options of the `easel` executable.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace easel::app {

enum class Command { Edit, Render, Bench, Info, Convert, Help };

struct Options {
    Command command = Command::Edit;
    std::string scene;  // empty = the bundled demo
    std::string output; // render: PATH; convert: OUT
    int width = 960, height = 540;
    float scale = 0.0f; // 0 = the scene's (declared default 1)
    std::string target = "output";
    std::string materialPreset; // a material preset applied to every material of the scene
    std::string preset;         // a style preset, applied before --style/--param
    std::string style;          // empty = the scene's
    std::vector<std::pair<std::string, std::string>> params; // --param NAME=VALUE
    int frames = 0;         // edit: run N frames then exit (0 = interactive); bench: frames to time
    std::string screenshot; // edit: save the window image after the frames
    std::string script;     // edit: run a JSON-lines script
    bool hidden = false;    // edit: do not show the window (tests)
};

// Parses argv. Throws std::runtime_error with a one-line reason on bad input.
Options parseOptions(int argc, char** argv);
std::string usage();

} // namespace easel::app
