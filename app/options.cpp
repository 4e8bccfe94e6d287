#include "options.h"

#include "io/files.h"
#include "style/style.h"

#include <cctype>
#include <cstdlib>
#include <stdexcept>

namespace easel::app {
namespace {

int parseInt(const std::string& flag, const std::string& v, int lo, int hi) {
    char* end = nullptr;
    long x = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || x < lo || x > hi)
        throw UsageError(flag + ": expected a whole number from " + std::to_string(lo) + " to " +
                         std::to_string(hi) + ", got '" + v + "'");
    return static_cast<int>(x);
}

float parseFloat(const std::string& flag, const std::string& v, float lo, float hi) {
    char* end = nullptr;
    float x = std::strtof(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !(x >= lo && x <= hi))
        throw UsageError(flag + ": expected a number from " + std::to_string(lo) + " to " +
                         std::to_string(hi) + ", got '" + v + "'");
    return x;
}

void parseSize(const std::string& v, int& w, int& h) {
    auto x = v.find('x');
    if (x == std::string::npos) throw UsageError("--size: expected WxH, got '" + v + "'");
    w = parseInt("--size", v.substr(0, x), 1, 16384);
    h = parseInt("--size", v.substr(x + 1), 1, 16384);
    const uint64_t pixels = static_cast<uint64_t>(w) * static_cast<uint64_t>(h);
    if (pixels > kMaxRenderPixels)
        throw UsageError("--size: " + v + " is " + std::to_string(pixels) + " pixels; a render is at most " +
                         std::to_string(kMaxRenderPixels) + " (8192x8192, or 8K UHD at 7680x4320)");
}

} // namespace

namespace {

struct CommandHelp {
    const char* name;
    const char* text;
};

// One entry per command, in the order the whole help lists them.
const CommandHelp kHelp[] = {
    {"edit",
     "  easel [SCENE] [--frames N --screenshot PATH] [--script FILE [--script-output DIR]] [--hidden]\n"
     "      open the editor (no SCENE = the bundled demo scene); --frames N --screenshot PATH: run N\n"
     "      frames, save the window, exit; --script: run a JSON-lines script (docs/scripting.md)\n"},
    {"render",
     "  easel render [SCENE] --output PATH [--size WxH] [--scale S] [--target NAME]\n"
     "               [--preset FILE] [--material-preset FILE] [--style NAME] [--param NAME=VALUE]...\n"
     "               [--quality draft|preview|final|none] (default final: the measured levels)\n"
     "               [--camera NAME|INDEX] [--animation NAME|INDEX|all] [--no-bake] [--all-controls]\n"
     "               [--colorspace NAME] [--ocio CONFIG] [--capture-date]\n"
     "      render headless; PNG (8-bit, in the display's colour space) or EXR (half float, scene-linear by\n"
     "      default; --colorspace names another space of the OCIO config: $OCIO, --ocio or the built-in\n"
     "      sRGB one). Every part of a file is at --size. --camera: a glTF camera by name or index\n"
     "      (default: the first camera by node order, else one framing the scene); --animation: the clip(s)\n"
     "      that play (default: the first); --capture-date records the date (else identical renders give\n"
     "      identical files)\n"
     "  easel render [SCENE] --frames A-B[:STEP] --output shot.####.png|.exr [--fps F] [--resume]\n"
     "               [--progress bar|lines|json|none] [--aov NAME[,NAME...]|all] [render options]\n"
     "      render a sequence (#### = the frame number, zero padded); keys and glTF animations are\n"
     "      evaluated per frame; without --frames an output with #### renders the scene's frame range\n"
     "      (the playing clips' range when the file sets none); --resume keeps a frame only when it is\n"
     "      complete and was rendered from the same scene, settings and easel version (its fingerprint);\n"
     "      --aov: further targets as the parts of a multi-part EXR (the first part, unnamed, is the\n"
     "      image with Z: camera-space depth)\n"},
    {"bench",
     "  easel bench [SCENE] [--size WxH] [--style NAME] [--frames N] [--scale S] [--quality Q]\n"
     "              [--all-controls] [--no-bake]\n"
     "      time every pass, and the same frame with the framework alone; prints JSON;\n"
     "      --all-controls: every control channel counts as painted (passes skip none of their effects)\n"
     "      --no-bake: every parameter stays a uniform (by default one that holds still is compiled in)\n"
     "  easel bench --ladder [SCENE] [--size WxH] [--style NAME] [--frames N] [--output F.json]\n"
     "               [--plot F.png] [--write-levels F.json]\n"
     "      frame time against PSNR/SSIM for every speed/accuracy setting; JSON, plots, quality levels\n"},
    {"info",
     "  easel info SCENE\n"
     "      the scene's contents as JSON: nodes, meshes, materials, cameras, lights, animations (name,\n"
     "      time and frame range, channels), skins, morph targets and the timeline\n"},
    {"convert", "  easel convert IN OUT\n      convert any supported format to glTF/GLB\n"},
    {"docs",
     "  easel docs params --style NAME|framework [--update PAGE.md]\n"
     "      the parameter reference generated from the declarations (Markdown); --update rewrites the\n"
     "      page's generated block\n"},
    {"farm",
     "  easel farm submit [SCENE] --frames A-B --chunk N --output PATTERN [--job-dir DIR]\n"
     "             [--partition P] [--sbatch-arg ARG]... [render options]\n"
     "      submit a Slurm job array (sbatch --array), one task per chunk of frames\n"
     "  easel farm status [DIR]\n"
     "      the job's tasks (pending, running, and failed or cancelled ones with their exit code and log)\n"
     "      and the frames on disk\n"
     "  easel farm collect [DIR] [--resubmit]\n"
     "      check every frame (complete, and of this job's fingerprint); list (and resubmit) the others\n"},
};

const char* kHelpTail =
    "  easel --help | easel COMMAND --help | easel --version\n"
    "\n"
    "names given as option values (styles, targets, quality levels, cameras, clips, colour spaces) are\n"
    "matched case-insensitively\n"
    "files a scene, preset or script names are read only inside its own folder, Easel's shipped\n"
    "presets and shaders, and the folders given with --asset-path DIR (repeatable) or\n"
    "EASEL_ASSET_PATH (DIR:DIR...); a script writes only inside its own folder or --script-output DIR\n"
    "\n"
    "exit codes: 0 done; 1 failed (the reason is printed); 2 wrong command line; 3 farm collect: frames\n"
    "missing or stale; 130 interrupted (SIGINT/SIGTERM) after a complete frame\n";

// A target name in its declared spelling (matched case-insensitively against every declaration); an
// unknown name is kept as given, for the render's own error listing the style's targets.
std::string canonicalTarget(const std::string& name) {
    std::vector<std::string> names;
    for (const auto& t : frameworkDecl().targets) names.push_back(t.name);
    for (const auto& st : styleDecls())
        for (const auto& t : st.targets) names.push_back(t.name);
    return matchName(name, names).value_or(name);
}

} // namespace

std::string usage(const std::string& command) {
    std::string out = "Easel - real-time expressive NPR editor\n\nusage:\n";
    for (const auto& h : kHelp)
        if (command.empty() || command == h.name) out += h.text;
    return out + (command.empty() ? "" : "\n") + kHelpTail;
}

bool hasHelp(const std::string& command) {
    for (const auto& h : kHelp)
        if (command == h.name) return true;
    return false;
}

std::optional<std::string> matchName(const std::string& name, const std::vector<std::string>& candidates) {
    auto lower = [](std::string t) {
        for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return t;
    };
    const std::string n = lower(name);
    for (const auto& c : candidates)
        if (c == name) return c;
    for (const auto& c : candidates)
        if (lower(c) == n) return c;
    return std::nullopt;
}

Options parseOptions(int argc, char** argv) {
    Options o;
    std::vector<std::string> args(argv + 1, argv + argc);
    size_t i = 0;
    if (!args.empty()) {
        const std::string& c = args[0];
        if (c == "--version" || c == "version") {
            o.command = Command::Version;
            return o;
        }
        if (c == "help") {
            o.command = Command::Help;
            if (args.size() > 1) o.helpFor = args[1];
            return o;
        }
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
            if (args.size() >= 2 && (args[1] == "--help" || args[1] == "-h")) {
                o.command = Command::Help;
                o.helpFor = "docs";
                return o;
            }
            if (args.size() < 2 || args[1] != "params")
                throw UsageError("docs: expected 'params' (easel docs params --style NAME [--update FILE])");
        } else if (c == "farm") {
            o.command = Command::Farm, i = 2;
            if (args.size() < 2 || (args[1] != "submit" && args[1] != "status" && args[1] != "collect")) {
                if (args.size() >= 2 && (args[1] == "--help" || args[1] == "-h")) {
                    o.command = Command::Help;
                    o.helpFor = "farm";
                    return o;
                }
                throw UsageError("farm: expected submit, status or collect");
            }
            o.farmAction = args[1];
        }
    }
    std::vector<std::string> positional;
    auto value = [&](const std::string& flag) -> std::string {
        if (i + 1 >= args.size()) throw UsageError(flag + ": missing value");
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
            static const char* names[] = {"edit", "render", "bench", "info", "convert", "farm", "docs"};
            o.helpFor = i == 0 ? "" : names[static_cast<int>(o.command)];
            o.command = Command::Help;
            return o;
        } else if (a == "--version") {
            o.command = Command::Version;
            return o;
        } else if (a == "--output" || a == "-o") {
            o.output = value(a);
        } else if (a == "--size") {
            parseSize(value(a), o.width, o.height);
            passOn(start);
        } else if (a == "--asset-path") {
            // A folder whose files a scene, preset or script may name (io/files.h, confinePath).
            try {
                trustFolder(value(a));
            } catch (const UsageError&) {
                throw;
            } catch (const std::exception& e) {
                throw UsageError(e.what());
            }
            passOn(start);
        } else if (a == "--update") {
            o.update = value(a);
        } else if (a == "--script-output") {
            o.scriptOutput = value(a);
        } else if (a == "--scale") {
            o.scale = parseFloat(a, value(a), 0.25f, 2.0f);
            passOn(start);
        } else if (a == "--target") {
            o.target = canonicalTarget(value(a));
            passOn(start);
        } else if (a == "--camera") {
            o.camera = value(a);
            passOn(start);
        } else if (a == "--animation") {
            o.animation = value(a);
            passOn(start);
        } else if (a == "--colorspace") {
            o.colorspace = value(a);
            passOn(start);
        } else if (a == "--ocio") {
            o.ocio = value(a);
            passOn(start);
        } else if (a == "--capture-date") {
            o.captureDate = true;
            passOn(start);
        } else if (a == "--material-preset") {
            o.materialPreset = value(a);
            passOn(start);
        } else if (a == "--preset") {
            o.preset = value(a);
            passOn(start);
        } else if (a == "--style") {
            o.style = value(a);
            std::vector<std::string> styles{"framework"};
            for (const auto& st : styleDecls()) styles.push_back(st.name);
            if (auto m = matchName(o.style, styles)) o.style = *m;
            passOn(start);
        } else if (a == "--param") {
            std::string p = value(a);
            auto eq = p.find('=');
            if (eq == std::string::npos || eq == 0)
                throw UsageError("--param: expected NAME=VALUE, got '" + p + "'");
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
            for (char& c : p) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            if (p == "bar")
                o.progress = Progress::Bar;
            else if (p == "lines")
                o.progress = Progress::Lines;
            else if (p == "json")
                o.progress = Progress::Json;
            else if (p == "none")
                o.progress = Progress::None;
            else
                throw UsageError("--progress: expected bar, lines, json or none, got '" + p + "'");
        } else if (a == "--aov") {
            std::string list = value(a);
            size_t from = 0;
            while (from <= list.size()) {
                size_t comma = list.find(',', from);
                std::string name =
                    list.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
                if (name.empty()) throw UsageError("--aov: empty target name in '" + list + "'");
                o.aovs.push_back(name == "ALL" || name == "All" ? std::string("all") : canonicalTarget(name));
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
            const std::string q = value(a);
            auto m = matchName(q, {"Draft", "Preview", "Final", "none"});
            if (!m) throw UsageError("--quality: expected draft, preview, final or none, got '" + q + "'");
            o.quality = *m;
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
            throw UsageError("unknown option '" + a + "' (see easel --help)");
        } else {
            positional.push_back(a);
        }
    }
    switch (o.command) {
    case Command::Convert:
        if (positional.size() != 2) throw UsageError("convert: expected IN and OUT");
        o.scene = positional[0];
        o.output = positional[1];
        break;
    case Command::Info:
        if (positional.size() != 1) throw UsageError("info: expected one SCENE");
        o.scene = positional[0];
        break;
    case Command::Docs:
        if (!positional.empty()) throw UsageError("unexpected argument '" + positional[0] + "'");
        if (o.style.empty()) throw UsageError("docs params: --style NAME is required (or framework)");
        break;
    case Command::Farm:
        if (o.farmAction == "submit") {
            if (positional.size() > 1) throw UsageError("unexpected argument '" + positional[1] + "'");
            if (!positional.empty()) o.scene = positional[0]; // none = the bundled demo
            if (o.output.empty()) throw UsageError("farm submit: --output PATTERN is required");
            if (o.frameSpec.empty()) throw UsageError("farm submit: --frames A-B is required");
        } else {
            if (positional.size() > 1) throw UsageError("unexpected argument '" + positional[1] + "'");
            if (!positional.empty()) o.jobDir = positional[0];
            if (o.jobDir.empty()) o.jobDir = ".";
        }
        break;
    default:
        if (positional.size() > 1) throw UsageError("unexpected argument '" + positional[1] + "'");
        if (!positional.empty()) o.scene = positional[0];
    }
    if (o.command == Command::Render && o.output.empty())
        throw UsageError("render: --output PATH is required");
    if (o.command == Command::Bench && o.frames == 0) o.frames = o.ladder ? 5 : 30;
    if (o.command != Command::Bench && (o.ladder || !o.plot.empty() || !o.writeLevels.empty()))
        throw UsageError("--ladder, --plot and --write-levels belong to 'easel bench'");
    if (!o.ladder && (!o.plot.empty() || !o.writeLevels.empty()))
        throw UsageError("--plot and --write-levels need --ladder");
    if (o.ladder && !o.quality.empty())
        throw UsageError("--quality: the ladder measures every setting itself; drop --quality");
    if (!o.quality.empty() && o.command != Command::Render && o.command != Command::Bench &&
        o.command != Command::Farm)
        throw UsageError("--quality belongs to 'easel render' and 'easel bench'");
    if (!o.screenshot.empty() && o.frames == 0 && o.script.empty()) o.frames = 3;
    return o;
}

} // namespace easel::app
