#include "edit/script.h"

#include "scene/message.h"

#include "io/files.h"
#include "scene/keyframes.h"

#include <nlohmann/json.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace easel {

using nlohmann::json;

namespace {

// Reads an optional field of a given JSON type; returns an error naming the field when it has another type.
EditError needNumber(const json& j, const char* field, double& out, bool required = true) {
    if (!j.contains(field))
        return required ? EditError(std::string("missing field '") + field + "'") : std::nullopt;
    const json& v = j.at(field);
    if (!v.is_number()) return std::string("field '") + field + "' must be a number";
    out = v.get<double>();
    if (!std::isfinite(out)) return std::string("field '") + field + "' is not finite";
    return std::nullopt;
}

EditError needString(const json& j, const char* field, std::string& out, bool required = true) {
    if (!j.contains(field))
        return required ? EditError(std::string("missing field '") + field + "'") : std::nullopt;
    if (!j.at(field).is_string()) return std::string("field '") + field + "' must be a string";
    out = j.at(field).get<std::string>();
    return std::nullopt;
}

EditError needBool(const json& j, const char* field, bool& out) {
    if (!j.contains(field)) return std::nullopt;
    if (!j.at(field).is_boolean()) return std::string("field '") + field + "' must be true or false";
    out = j.at(field).get<bool>();
    return std::nullopt;
}

EditError toParamValue(const json& v, ParamValue& out) {
    if (v.is_boolean()) {
        out = v.get<bool>();
    } else if (v.is_number()) {
        out = v.get<double>();
    } else if (v.is_string()) {
        out = v.get<std::string>();
    } else if (v.is_array() && v.size() == 3 && v[0].is_number() && v[1].is_number() && v[2].is_number()) {
        out = glm::vec3(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
    } else {
        return std::string("field 'value' must be a number, true/false, a string or [r, g, b]");
    }
    return std::nullopt;
}

EditError parseChannel(const json& cmd, const char* field, ControlChannel& out) {
    std::string name;
    if (auto e = needString(cmd, field, name, false)) return e;
    if (name.empty()) return std::nullopt;
    auto c = parseControlChannel(name);
    if (!c) return "unknown channel '" + name + "' (expected e.g. \"pigment.density\")";
    out = *c;
    return std::nullopt;
}

EditError parseVec3(const json& cmd, const char* field, glm::vec3& out) {
    if (!cmd.contains(field)) return std::nullopt;
    const json& v = cmd.at(field);
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
        return std::string("field '") + field + "' must be [x, y, z]";
    out = glm::vec3(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
    if (!std::isfinite(out.x + out.y + out.z)) return std::string("field '") + field + "' is not finite";
    return std::nullopt;
}

EditError parseBrush(const json& cmd, BrushSettings& b) {
    if (auto e = parseChannel(cmd, "channel", b.channel)) return e;
    std::string s;
    if (auto e = needString(cmd, "mode", s, false)) return e;
    if (!s.empty()) {
        auto m = parseBrushMode(s);
        if (!m) return "unknown mode '" + s + "' (add, subtract, set, smooth, erase)";
        b.mode = *m;
    }
    s.clear();
    if (auto e = needString(cmd, "falloff", s, false)) return e;
    if (!s.empty()) {
        auto f = parseFalloff(s);
        if (!f) return "unknown falloff '" + s + "' (smooth, linear, constant)";
        b.falloff = *f;
    }
    if (cmd.contains("radius_px") && cmd.contains("radius"))
        return std::string("give radius_px or radius, not both");
    double x = 0.0;
    if (cmd.contains("radius_px")) {
        if (auto e = needNumber(cmd, "radius_px", x)) return e;
        b.radius = static_cast<float>(x);
        b.unit = RadiusUnit::Pixels;
    }
    if (cmd.contains("radius")) {
        if (auto e = needNumber(cmd, "radius", x)) return e;
        b.radius = static_cast<float>(x);
        b.unit = RadiusUnit::World;
    }
    if (cmd.contains("strength")) {
        if (auto e = needNumber(cmd, "strength", x)) return e;
        b.strength = static_cast<float>(x);
    }
    if (cmd.contains("value")) {
        if (auto e = needNumber(cmd, "value", x)) return e;
        b.value = static_cast<float>(x);
    }
    if (cmd.contains("mirror")) {
        if (auto e = needString(cmd, "mirror", s)) return e;
        bool m[3] = {false, false, false};
        for (char c : s) {
            if (c == 'x' || c == 'X')
                m[0] = true;
            else if (c == 'y' || c == 'Y')
                m[1] = true;
            else if (c == 'z' || c == 'Z')
                m[2] = true;
            else
                return "field 'mirror' takes a combination of x, y and z (or \"\"), not '" + s + "'";
        }
        for (int i = 0; i < 3; ++i) b.mirror[i] = m[i];
    }
    if (auto e = needBool(cmd, "front_faces", b.frontFacesOnly)) return e;
    return sanitizeBrush(b);
}

EditError parseInterp(const json& cmd, Interpolation& out) {
    std::string s;
    if (auto e = needString(cmd, "interpolation", s, false)) return e;
    if (s.empty()) return std::nullopt;
    auto i = parseInterpolation(s);
    if (!i) return "unknown interpolation '" + s + "' (step, linear, smooth)";
    out = *i;
    return std::nullopt;
}

EditError keyTarget(const json& cmd, const Scene& scene, std::string& target) {
    target = "style";
    if (!cmd.contains("material")) return std::nullopt;
    const json& m = cmd.at("material");
    if (m.is_number_integer()) {
        int i = m.get<int>();
        if (i < 0 || static_cast<size_t>(i) >= scene.materials.size())
            return "no material " + std::to_string(i);
        target = "material:" + std::to_string(i);
        return std::nullopt;
    }
    if (m.is_string()) {
        for (size_t i = 0; i < scene.materials.size(); ++i)
            if (scene.materials[i].name == m.get<std::string>()) {
                target = "material:" + std::to_string(i);
                return std::nullopt;
            }
        return "no material named '" + m.get<std::string>() + "'";
    }
    return std::string("field 'material' must be an index or a name");
}

} // namespace

ScriptRunner::ScriptRunner(Editor& editor, ScriptHost* host) : editor_(editor), host_(host) {}

EditError checkViewPoint(double u, double v, size_t n) {
    if (u >= -1.0 && u <= 2.0 && v >= -1.0 && v <= 2.0) return std::nullopt; // NaN fails too
    std::ostringstream e;
    e << "point " << n << " (" << u << ", " << v << ") is outside -1..2 (0..1 is the view, origin top left)";
    return e.str();
}

ViewCamera ScriptRunner::strokeCamera() {
    if (host_)
        if (auto c = host_->viewCamera()) return *c;
    if (camera) return *camera;
    OrbitCamera orbit = framedCamera(editor_.scene());
    float radius = 1.0f;
    if (auto b = editor_.scene().bounds()) radius = glm::length(b->max - b->min) * 0.5f;
    return orbit.view(800, 600, radius);
}

EditError ScriptRunner::runCommand(const std::string& line, bool& quit, std::vector<std::string>& warnings) {
    json cmd;
    try {
        cmd = json::parse(line);
    } catch (const json::exception& e) {
        return std::string("not valid JSON: ") + plainJsonMessage(e.what());
    }
    if (!cmd.is_object()) return std::string("a command must be a JSON object");
    if (!cmd.contains("op") || !cmd.at("op").is_string()) return std::string("missing string field 'op'");
    const std::string op = cmd.at("op").get<std::string>();
    EditError e;
    try {
        e = execute(cmd, op, quit, warnings);
    } catch (const json::exception& ex) { // a field of the wrong type: "type must be number, but is string"
        e = "a field has the wrong type (" + plainJsonMessage(ex.what()) + ")";
    } catch (const std::exception& ex) {
        e = std::string(ex.what());
    }
    if (e) return quoteExcerpt(op) + ": " + boundedLine(*e);
    if (host_) host_->afterCommand();
    return std::nullopt;
}

EditError ScriptRunner::execute(const json& cmd, const std::string& op, bool& quit,
                                std::vector<std::string>& warnings) {
    Editor& ed = editor_;
    if (op == "delete") return ed.deleteNodes(ed.selection());
    if (op == "duplicate") return ed.duplicateNodes(ed.selection());
    if (op == "timeline") {
        const Timeline& t = ed.scene().timeline;
        double first = t.firstFrame, last = t.lastFrame, fps = t.fps;
        if (auto e = needNumber(cmd, "first", first, false)) return e;
        if (auto e = needNumber(cmd, "last", last, false)) return e;
        if (auto e = needNumber(cmd, "fps", fps, false)) return e;
        for (double f : {first, last})
            if (!std::isfinite(f) || f != std::floor(f) || std::abs(f) > 1e7)
                return std::string(
                    "fields 'first' and 'last' must be whole frame numbers within +-10,000,000");
        return ed.setTimeline(static_cast<int>(first), static_cast<int>(last), fps);
    }
    if (op == "select") {
        bool add = false;
        if (auto e = needBool(cmd, "add", add)) return e;
        if (cmd.contains("names")) {
            if (!cmd.at("names").is_array()) return std::string("field 'names' must be an array of strings");
            if (!add) ed.setSelection({});
            for (const auto& n : cmd.at("names")) {
                if (!n.is_string()) return std::string("field 'names' must be an array of strings");
                if (auto e = ed.selectByName(n.get<std::string>(), true)) return e;
            }
            return std::nullopt;
        }
        std::string name;
        if (auto e = needString(cmd, "name", name)) return e;
        if (name.empty()) {
            ed.setSelection({});
            return std::nullopt;
        }
        return ed.selectByName(name, add);
    }
    if (op == "style") {
        std::string name;
        if (auto e = needString(cmd, "name", name)) return e;
        return ed.setStyle(name);
    }
    if (op == "param") {
        std::string name;
        if (auto e = needString(cmd, "name", name)) return e;
        if (!cmd.contains("value")) return std::string("missing field 'value'");
        ParamValue v;
        if (auto e = toParamValue(cmd.at("value"), v)) return e;
        std::string target, warning;
        if (auto e = keyTarget(cmd, ed.scene(), target)) return e;
        EditError e = target == "style" ? ed.setParam(name, v, &warning)
                                        : ed.setMaterialParam(std::stoi(target.substr(9)), name, v, &warning);
        if (!warning.empty()) warnings.push_back(warning);
        return e;
    }
    if (op == "brush") {
        BrushSettings b = ed.brush;
        if (auto e = parseBrush(cmd, b)) return e;
        return ed.setBrush(b);
    }
    if (op == "stroke") {
        if (!cmd.contains("points") || !cmd.at("points").is_array() || cmd.at("points").empty())
            return std::string("field 'points' must be a non-empty array of [x, y]");
        std::vector<glm::vec2> pts;
        for (const auto& p : cmd.at("points")) {
            if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
                return std::string("each point must be [x, y] in 0..1 (origin top left)");
            glm::vec2 q(p[0].get<float>(), p[1].get<float>());
            if (!std::isfinite(q.x) || !std::isfinite(q.y)) return std::string("a point is not finite");
            if (auto e = checkViewPoint(q.x, q.y, pts.size() + 1)) return e;
            pts.push_back(q);
        }
        ViewCamera cam = strokeCamera();
        ed.beginStroke();
        for (auto q : pts) ed.strokeTo(cam, q);
        if (!ed.endStroke())
            warnings.push_back("stroke changed nothing (no paintable surface under its points?)");
        return std::nullopt;
    }
    if (op == "flood" || op == "reset") {
        ControlChannel c = ed.brush.channel;
        if (auto e = parseChannel(cmd, "channel", c)) return e;
        if (op == "reset") return ed.reset(c);
        double v = 0.0;
        if (auto e = needNumber(cmd, "value", v)) return e;
        return ed.flood(c, static_cast<float>(v));
    }
    if (op == "frame") {
        double f = 0.0;
        if (auto e = needNumber(cmd, "frame", f)) return e;
        ed.setFrame(f);
        return std::nullopt;
    }
    if (op == "time") {
        double t = 0.0;
        if (auto e = needNumber(cmd, "time", t)) return e;
        ed.setTime(t);
        return std::nullopt;
    }
    if (op == "key") {
        std::string what = "paint";
        if (auto e = needString(cmd, "what", what, false)) return e;
        bool del = false;
        if (auto e = needBool(cmd, "delete", del)) return e;
        Interpolation interp = Interpolation::Linear;
        if (auto e = parseInterp(cmd, interp)) return e;
        if (what == "paint") {
            std::optional<ControlMap> map;
            std::string m;
            if (auto e = needString(cmd, "map", m, false)) return e;
            if (!m.empty()) {
                map = parseControlMap(m);
                if (!map) return "unknown map '" + m + "' (pigment, substrate, edge, abstraction)";
            }
            return del ? ed.deletePaintKeys(map) : ed.setPaintKeys(map, interp);
        }
        if (what == "param") {
            std::string name, target;
            if (auto e = needString(cmd, "name", name)) return e;
            if (auto e = keyTarget(cmd, ed.scene(), target)) return e;
            if (del) return ed.deleteParamKey(target, name);
            std::optional<ParamValue> value;
            if (cmd.contains("value")) {
                ParamValue v;
                if (auto e = toParamValue(cmd.at("value"), v)) return e;
                value = v;
            }
            return ed.setParamKey(target, name, value, interp);
        }
        return "field 'what' must be \"paint\" or \"param\", not '" + what + "'";
    }
    if (op == "undo" || op == "redo") {
        double n = 1.0;
        if (auto e = needNumber(cmd, "count", n, false)) return e;
        if (n < 1.0 || n != std::floor(n))
            return std::string("field 'count' must be a positive whole number");
        for (int i = 0; i < static_cast<int>(n); ++i)
            if (!(op == "undo" ? ed.undo() : ed.redo())) return "nothing to " + op;
        return std::nullopt;
    }
    if (op == "camera") {
        glm::vec3 eye(0, 0, 5), target(0.0f);
        if (auto e = parseVec3(cmd, "eye", eye)) return e;
        if (auto e = parseVec3(cmd, "target", target)) return e;
        double fov = 45.0, w = 800, h = 600;
        if (auto e = needNumber(cmd, "fov", fov, false)) return e;
        if (auto e = needNumber(cmd, "width", w, false)) return e;
        if (auto e = needNumber(cmd, "height", h, false)) return e;
        if (glm::length(eye - target) <= 0.0f) return std::string("eye and target coincide");
        if (!(fov > 0.0 && fov < 180.0) || w < 1 || h < 1)
            return std::string("fov must be in 0..180 degrees, width/height >= 1");
        ViewCamera c;
        c.width = static_cast<int>(w);
        c.height = static_cast<int>(h);
        c.yfov = glm::radians(static_cast<float>(fov));
        float dist = glm::length(eye - target);
        c.znear = dist * 1e-3f;
        c.zfar = dist * 100.0f;
        glm::vec3 up(0, 1, 0);
        if (glm::length(glm::cross(glm::normalize(target - eye), up)) < 1e-4f) up = glm::vec3(0, 0, -1);
        c.view = glm::lookAt(eye, target, up);
        c.projection = glm::perspective(c.yfov, static_cast<float>(w / h), c.znear, c.zfar);
        camera = c;
        return std::nullopt;
    }
    // Everything else belongs to the application.
    if (!host_) return std::string("needs the editor (run it with easel --script)");
    EditError e = host_->appCommand(op, cmd);
    if (!e && op == "quit") quit = true;
    return e;
}

ScriptResult ScriptRunner::run(std::istream& in) {
    ScriptResult r;
    std::string line;
    while (std::getline(in, line)) {
        ++r.lines;
        size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#' || line.compare(first, 2, "//") == 0) continue;
        bool quit = false;
        std::vector<std::string> w;
        EditError e = runCommand(line, quit, w);
        for (auto& x : w) r.warnings.push_back("line " + std::to_string(r.lines) + ": " + x);
        if (e) {
            r.ok = false;
            r.errorLine = r.lines;
            r.error = "line " + std::to_string(r.lines) + ": " + *e;
            return r;
        }
        ++r.commands;
        if (quit || (host_ && host_->finished())) {
            r.quit = true;
            return r;
        }
    }
    return r;
}

ScriptResult ScriptRunner::runText(const std::string& text) {
    std::istringstream in(text);
    return run(in);
}

ScriptResult ScriptRunner::runFile(const std::string& path) {
    std::string text;
    try {
        text = readFileText(path); // regular files only: a FIFO or device never hangs the editor
    } catch (const std::exception& e) {
        ScriptResult r;
        r.ok = false;
        r.error = std::string("cannot open script: ") + e.what();
        return r;
    }
    std::istringstream in(text);
    ScriptResult r = run(in);
    if (!r.ok) r.error = path + ":" + r.error.substr(5); // "path:N: ..."
    return r;
}

} // namespace easel
