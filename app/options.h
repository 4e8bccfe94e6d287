#pragma once
// Command-line options of the `easel` executable.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace easel::app {

// The largest --size a render accepts (docs/reliability.md, "Limits"): 64 Mpixel holds 8K UHD; every target
// of a style at 16384x16384 would need tens of GiB.
inline constexpr uint64_t kMaxRenderPixels = uint64_t(8192) * 8192;

enum class Command { Edit, Render, Bench, Info, Convert, Farm, Docs, Help, Version };

// Exit codes of `easel` (listed in its help).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;     // a file, scene, render or farm step failed (the reason is printed)
inline constexpr int kExitUsage = 2;      // the command line is wrong (unknown option, bad value)
inline constexpr int kExitIncomplete = 3; // farm collect: frames are missing or stale
inline constexpr int kExitInterrupted = 130; // SIGINT/SIGTERM stopped a sequence after a complete frame

// A command-line mistake: `easel` exits with kExitUsage.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

enum class Progress { Auto, Bar, Lines, Json, None };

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
    int frames = 0;           // edit: run N frames then exit (0 = interactive); bench: frames to time
    std::string screenshot;   // edit: save the window image after the frames
    std::string script;       // edit: run a JSON-lines script
    std::string scriptOutput; // edit: a folder the script may write into besides its own
    std::string update;       // docs: the Markdown page whose generated block is rewritten
    bool hidden = false;      // edit: do not show the window (tests)
    std::string quality;      // render, bench: a measured quality level (Draft, Preview, Final)
    bool ladder = false;      // bench: the speed/accuracy ladder (app/bench_ladder.h)
    bool allControls = false; // render, bench: every control channel counts as live (a fully painted scene)
    bool noBake = false;      // render, bench: no parameter compiled in (render::Renderer::setBakePolicy)
    std::string helpFor;      // help: the command whose help was asked for (empty: all)
    std::string plot;         // bench --ladder: the plot's PNG
    std::string writeLevels;  // bench --ladder: write the derived quality levels (JSON) here

    // render: a sequence. `frameSpec` is --frames' text ("A-B[:STEP]" or "N"; empty = a still, or the
    // scene's own range when `output` holds a #### frame pattern).
    std::string frameSpec;
    double fps = 0.0;                   // 0 = the scene's timeline fps
    bool resume = false;                // skip frames already on disk and valid
    Progress progress = Progress::Auto; // Auto: a bar on a terminal, plain lines otherwise
    std::vector<std::string> aovs;      // --aov NAME[,NAME...] ("all" = every target)
    std::string camera;                 // --camera NAME|INDEX: a glTF camera (empty: the first by node order)
    std::string animation;              // --animation NAME|INDEX|all (empty: the first clip)
    std::string colorspace;             // --colorspace NAME: the output colour space (empty: by format)
    std::string ocio;                   // --ocio FILE: an OCIO config (empty: $OCIO, else the built-in one)
    bool captureDate = false;           // --capture-date: record the render's date and time in each file

    // farm: submit | status | collect
    std::string farmAction;
    int chunk = 10;        // frames per array task
    bool resubmit = false; // collect: resubmit the missing frames
    std::string jobDir;    // farm: where the job script, logs and manifest live (default OUTPUT's folder)
    std::string partition; // farm submit: sbatch --partition
    std::vector<std::string> sbatchArgs; // farm submit: extra sbatch arguments (--sbatch-arg ARG)
    std::vector<std::string> renderArgs; // farm submit: the render options passed on to each task
};

// Parses argv.
// Throws UsageError with a one-line reason on bad input.
Options parseOptions(int argc, char** argv);
// The whole help, or one command's ("render", "bench", "info", "convert", "docs", "farm", "edit").
std::string usage(const std::string& command = "");
// Whether `command` has a help section (usage(command)).
bool hasHelp(const std::string& command);
// `name` in the spelling of the candidate it matches case-insensitively, or nullopt.
std::optional<std::string> matchName(const std::string& name, const std::vector<std::string>& candidates);

} // namespace easel::app
