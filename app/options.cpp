#include "options.h"

#include "io/files.h"

#include <cstdlib>
#include <stdexcept>

namespace easel::app {
namespace {

int parseInt(const std::string& flag, const std::string& v, int lo, int hi) {
    char* end = nullptr;
    long x = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || x < lo || x > hi)
        throw std::runtime_error(flag + ": expected a whole number from " + std::to_string(lo) + " to " +
                                 std::to_string(hi) + ", got '" + v + "'");
    return static_cast<int>(x);
}

float parseFloat(const std::string& flag, const std::string& v, float lo, float hi) {
    char* end = nullptr;
    float x = std::strtof(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !(x >= lo && x <= hi))
        throw std::runtime_error(flag + ": expected a number from " + std::to_string(lo) + " to " +
                                 std::to_string(hi) + ", got '" + v + "'");
    return x;
}

void parseSize(const std::string& v, int& w, int& h) {
    auto x = v.find('x');
    if (x == std::string::npos) throw std::runtime_error("--size: expected WxH, got '" + v + "'");
    w = parseInt("--size", v.substr(0, x), 1, 16384);
    h = parseInt("--size", v.substr(x + 1), 1, 16384);
    const uint64_t pixels = static_cast<uint64_t>(w) * static_cast<uint64_t>(h);
    if (pixels > kMaxRenderPixels)
        throw std::runtime_error("--size: " + v + " is " + std::to_string(pixels) +
                                 " pixels; a render is at most " + std::to_string(kMaxRenderPixels) +
                                 " (8192x8192, or 8K UHD at 7680x4320)");
}

} // namespace

std::string usage() {
    return "Easel - real-time expressive NPR editor\n"
           "\n"
           "usage:\n"
           "  easel [SCENE] [--frames N --screenshot PATH] [--script FILE]\n"
           "      open the editor (no SCENE = the bundled demo scene)\n"
           "  easel render [SCENE] --output PATH [--size WxH] [--scale S] [--target NAME]\n"
           "               [--preset FILE] [--material-preset FILE] [--style NAME] [--param NAME=VALUE]...\n"
           "               [--quality Draft|Preview|Final|none] (default Final: the measured levels)\n"
           "               [--no-bake] (every parameter a uniform; by default they are compiled in)\n"
           "      render headless; PNG for display targets, EXR for float targets (negative values kept)\n"
           "  easel render [SCENE] --frames A-B[:STEP] --output shot.####.png|.exr [--fps F] [--resume]\n"
           "               [--progress bar|lines|json|none] [--aov NAME[,NAME...]|all] [render options]\n"
           "      render a sequence (#### = the frame number, zero padded); keys and glTF animations are\n"
           "      evaluated per frame; without --frames an output with #### renders the scene's frame range\n"
           "  easel bench [SCENE] [--size WxH] [--style NAME] [--frames N] [--scale S] [--quality Q]\n"
           "              [--all-controls] [--no-bake]\n"
           "      time every pass, and the same frame with the framework alone; prints JSON;\n"
           "      --all-controls: every control channel counts as painted (passes skip none of their "
           "effects)\n"
           "      --no-bake: every parameter stays a uniform (by default one that holds still is compiled "
           "in)\n"
           "  easel bench --ladder [SCENE] [--size WxH] [--style NAME] [--frames N] [--output F.json]\n"
           "               [--plot F.png] [--write-levels F.json]\n"
           "      frame time against PSNR/SSIM for every speed/accuracy setting; JSON, plots, quality "
           "levels\n"
           "  easel info SCENE       print the scene's contents as JSON\n"
           "  easel convert IN OUT   convert any supported format to glTF/GLB\n"
           "  easel docs params --style NAME|framework [--update PAGE.md]\n"
           "      the parameter reference generated from the declarations (Markdown); --update rewrites the\n"
           "      page's generated block\n"
           "  easel farm submit [SCENE] --frames A-B --chunk N --output PATTERN [--job-dir DIR]\n"
           "             [--partition P] [--sbatch-arg ARG]... [render options]\n"
           "      submit a Slurm job array (sbatch --array), one task per chunk of frames\n"
           "  easel farm status [DIR]              the job's tasks and the frames on disk\n"
           "  easel farm collect [DIR] [--resubmit] check every frame; list (and resubmit) missing ones\n"
           "  easel --help\n"
           "\n"
           "files a scene, preset or script names are read only inside its own folder, Easel's shipped\n"
           "presets and shaders, and the folders given with --asset-path DIR (repeatable) or\n"
           "EASEL_ASSET_PATH (DIR:DIR...); a script writes only inside its own folder or --script-output "
           "DIR\n";
}

Options parseOptions(int argc, char** argv) {
    Options o;
    std::vector<std::string> args(argv + 1, argv + argc);
    size_t i = 0;
    if (!args.empty()) {
        const std::string& c = args[0];
        if (c == "render")
            o.command = Command::Render, i = 1;
        else if (c == "bench")
            o.command = Command::Bench, i = 1;
        else if (c == "info")
            o.command = Command::Info, i = 1;
        else if (c == "convert")
            o.command = Command::Convert, i = 1;
        else if (c == "docs") {
            o.command = Command::Docs, i = 2;
            if (args.size() < 2 || args[1] != "params")
                throw std::runtime_error(
                    "docs: expected 'params' (easel docs params --style NAME [--update FILE])");
        } else if (c == "farm") {
            o.command = Command::Farm, i = 2;
            if (args.size() < 2 || (args[1] != "submit" && args[1] != "status" && args[1] != "collect")) {
                if (args.size() >= 2 && (args[1] == "--help" || args[1] == "-h")) {
                    o.command = Command::Help;
                    return o;
                }
                throw std::runtime_error("farm: expected submit, status or collect");
            }
            o.farmAction = args[1];
        }
    }
    std::vector<std::string> positional;
    auto value = [&](const std::string& flag) -> std::string {
        if (i + 1 >= args.size()) throw std::runtime_error(flag + ": missing value");
        return args[++i];
    };
    // Options a farm task passes on to `easel render` as they were given.
    auto passOn = [&](size_t from) {
        if (o.command == Command::Farm)
            for (size_t k = from; k <= i; ++k) o.renderArgs.push_back(args[k]);
    };
    for (; i < args.size(); ++i) {
        const std::string& a = args[i];
        const size_t start = i;
        if (a == "--help" || a == "-h") {
            o.command = Command::Help;
            return o;
        } else if (a == "--output" || a == "-o") {
            o.output = value(a);
        } else if (a == "--size") {
            parseSize(value(a), o.width, o.height);
            passOn(start);
        } else if (a == "--asset-path") {
            // A folder whose files a scene, preset or script may name (io/files.h, confinePath).
            trustFolder(value(a));
            passOn(start);
        } else if (a == "--update") {
            o.update = value(a);
        } else if (a == "--script-output") {
            o.scriptOutput = value(a);
        } else if (a == "--scale") {
            o.scale = parseFloat(a, value(a), 0.25f, 2.0f);
            passOn(start);
        } else if (a == "--target") {
            o.target = value(a);
            passOn(start);
        } else if (a == "--material-preset") {
            o.materialPreset = value(a);
            passOn(start);
        } else if (a == "--preset") {
            o.preset = value(a);
            passOn(start);
        } else if (a == "--style") {
            o.style = value(a);
            passOn(start);
        } else if (a == "--param") {
            std::string p = value(a);
            auto eq = p.find('=');
            if (eq == std::string::npos || eq == 0)
                throw std::runtime_error("--param: expected NAME=VALUE, got '" + p + "'");
            o.params.emplace_back(p.substr(0, eq), p.substr(eq + 1));
            passOn(start);
        } else if (a == "--frames") {
            if (o.command == Command::Render || o.command == Command::Farm)
                o.frameSpec = value(a); // checked by parseFrameRange
            else
                o.frames = parseInt(a, value(a), 1, 1000000);
        } else if (a == "--fps") {
            o.fps = parseFloat(a, value(a), 0.001f, 1000.0f);
            passOn(start);
        } else if (a == "--resume") {
            o.resume = true;
        } else if (a == "--progress") {
            std::string p = value(a);
            if (p == "bar")
                o.progress = Progress::Bar;
            else if (p == "lines")
                o.progress = Progress::Lines;
            else if (p == "json")
                o.progress = Progress::Json;
            else if (p == "none")
                o.progress = Progress::None;
            else
                throw std::runtime_error("--progress: expected bar, lines, json or none, got '" + p + "'");
        } else if (a == "--aov") {
            std::string list = value(a);
            size_t from = 0;
            while (from <= list.size()) {
                size_t comma = list.find(',', from);
                std::string name =
                    list.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
                if (name.empty()) throw std::runtime_error("--aov: empty target name in '" + list + "'");
                o.aovs.push_back(name);
                if (comma == std::string::npos) break;
                from = comma + 1;
            }
            passOn(start);
        } else if (a == "--chunk") {
            o.chunk = parseInt(a, value(a), 1, 1000000);
        } else if (a == "--resubmit") {
            o.resubmit = true;
        } else if (a == "--job-dir") {
            o.jobDir = value(a);
        } else if (a == "--partition") {
            o.partition = value(a);
        } else if (a == "--sbatch-arg") {
            o.sbatchArgs.push_back(value(a));
        } else if (a == "--screenshot") {
            o.screenshot = value(a);
        } else if (a == "--script") {
            o.script = value(a);
        } else if (a == "--quality") {
            o.quality = value(a);
            if (o.quality != "Draft" && o.quality != "Preview" && o.quality != "Final" && o.quality != "none")
                throw std::runtime_error("--quality: expected Draft, Preview, Final or none, got '" +
                                         o.quality + "'");
            passOn(start);
        } else if (a == "--ladder") {
            o.ladder = true;
        } else if (a == "--all-controls") {
            o.allControls = true;
            passOn(start);
        } else if (a == "--no-bake") {
            o.noBake = true;
            passOn(start);
        } else if (a == "--plot") {
            o.plot = value(a);
        } else if (a == "--write-levels") {
            o.writeLevels = value(a);
        } else if (a == "--hidden") {
            o.hidden = true;
        } else if (!a.empty() && a[0] == '-') {
            throw std::runtime_error("unknown option '" + a + "' (see easel --help)");
        } else {
            positional.push_back(a);
        }
    }
    switch (o.command) {
    case Command::Convert:
        if (positional.size() != 2) throw std::runtime_error("convert: expected IN and OUT");
        o.scene = positional[0];
        o.output = positional[1];
        break;
    case Command::Info:
        if (positional.size() != 1) throw std::runtime_error("info: expected one SCENE");
        o.scene = positional[0];
        break;
    case Command::Docs:
        if (!positional.empty()) throw std::runtime_error("unexpected argument '" + positional[0] + "'");
        if (o.style.empty()) throw std::runtime_error("docs params: --style NAME is required (or framework)");
        break;
    case Command::Farm:
        if (o.farmAction == "submit") {
            if (positional.size() > 1)
                throw std::runtime_error("unexpected argument '" + positional[1] + "'");
            if (!positional.empty()) o.scene = positional[0]; // none = the bundled demo
            if (o.output.empty()) throw std::runtime_error("farm submit: --output PATTERN is required");
            if (o.frameSpec.empty()) throw std::runtime_error("farm submit: --frames A-B is required");
        } else {
            if (positional.size() > 1)
                throw std::runtime_error("unexpected argument '" + positional[1] + "'");
            if (!positional.empty()) o.jobDir = positional[0];
            if (o.jobDir.empty()) o.jobDir = ".";
        }
        break;
    default:
        if (positional.size() > 1) throw std::runtime_error("unexpected argument '" + positional[1] + "'");
        if (!positional.empty()) o.scene = positional[0];
    }
    if (o.command == Command::Render && o.output.empty())
        throw std::runtime_error("render: --output PATH is required");
    if (o.command == Command::Bench && o.frames == 0) o.frames = o.ladder ? 5 : 30;
    if (o.command != Command::Bench && (o.ladder || !o.plot.empty() || !o.writeLevels.empty()))
        throw std::runtime_error("--ladder, --plot and --write-levels belong to 'easel bench'");
    if (!o.ladder && (!o.plot.empty() || !o.writeLevels.empty()))
        throw std::runtime_error("--plot and --write-levels need --ladder");
    if (o.ladder && !o.quality.empty())
        throw std::runtime_error("--quality: the ladder measures every setting itself; drop --quality");
    if (!o.quality.empty() && o.command != Command::Render && o.command != Command::Bench &&
        o.command != Command::Farm)
        throw std::runtime_error("--quality belongs to 'easel render' and 'easel bench'");
    if (!o.screenshot.empty() && o.frames == 0 && o.script.empty()) o.frames = 3;
    return o;
}

} // namespace easel::app
