#include "options.h"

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
           "      render headless; PNG for display targets, EXR for float targets (negative values kept)\n"
           "  easel bench [SCENE] [--size WxH] [--style NAME] [--frames N] [--scale S]\n"
           "      time every pass; prints JSON\n"
           "  easel info SCENE       print the scene's contents as JSON\n"
           "  easel convert IN OUT   convert any supported format to glTF/GLB\n"
           "  easel --help\n";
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
    }
    std::vector<std::string> positional;
    auto value = [&](const std::string& flag) -> std::string {
        if (i + 1 >= args.size()) throw std::runtime_error(flag + ": missing value");
        return args[++i];
    };
    for (; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            o.command = Command::Help;
            return o;
        } else if (a == "--output" || a == "-o") {
            o.output = value(a);
        } else if (a == "--size") {
            parseSize(value(a), o.width, o.height);
        } else if (a == "--scale") {
            o.scale = parseFloat(a, value(a), 0.25f, 2.0f);
        } else if (a == "--target") {
            o.target = value(a);
        } else if (a == "--material-preset") {
            o.materialPreset = value(a);
        } else if (a == "--preset") {
            o.preset = value(a);
        } else if (a == "--style") {
            o.style = value(a);
        } else if (a == "--param") {
            std::string p = value(a);
            auto eq = p.find('=');
            if (eq == std::string::npos || eq == 0)
                throw std::runtime_error("--param: expected NAME=VALUE, got '" + p + "'");
            o.params.emplace_back(p.substr(0, eq), p.substr(eq + 1));
        } else if (a == "--frames") {
            o.frames = parseInt(a, value(a), 1, 1000000);
        } else if (a == "--screenshot") {
            o.screenshot = value(a);
        } else if (a == "--script") {
            o.script = value(a);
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
    default:
        if (positional.size() > 1) throw std::runtime_error("unexpected argument '" + positional[1] + "'");
        if (!positional.empty()) o.scene = positional[0];
    }
    if (o.command == Command::Render && o.output.empty())
        throw std::runtime_error("render: --output PATH is required");
    if (o.command == Command::Bench && o.frames == 0) o.frames = 30;
    if (!o.screenshot.empty() && o.frames == 0 && o.script.empty()) o.frames = 3;
    return o;
}

} // namespace easel::app
