#include "editor_settings.h"

#include "io/files.h"
#include "recovery.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace easel::app {
namespace {

using nlohmann::json;

float finiteOr(const json& j, const char* field, float fallback, float lo, float hi) {
    if (!j.contains(field)) return fallback;
    if (!j[field].is_number()) throw std::runtime_error(std::string("field '") + field + "' is not a number");
    const float v = j[field].get<float>();
    if (!std::isfinite(v) || v < lo || v > hi)
        throw std::runtime_error(std::string("field '") + field + "' is outside " + std::to_string(lo) +
                                 ".." + std::to_string(hi));
    return v;
}

} // namespace

std::string editorSettingsPath() {
    return stateDirectory() + "/editor.json";
}

EditorSettings loadEditorSettings(const std::string& path, std::string* problem) {
    EditorSettings s;
    std::ifstream in(path);
    if (!in) return s; // none yet
    try {
        std::stringstream text;
        text << in.rdbuf();
        const json j = json::parse(text.str());
        if (!j.is_object()) throw std::runtime_error("the file does not hold a JSON object");
        s.leftPanelWidth = finiteOr(j, "leftPanelWidth", s.leftPanelWidth, 100.0f, 10000.0f);
        s.rightPanelWidth = finiteOr(j, "rightPanelWidth", s.rightPanelWidth, 100.0f, 10000.0f);
        if (j.contains("lastFolder")) {
            if (!j["lastFolder"].is_string()) throw std::runtime_error("field 'lastFolder' is not a string");
            s.lastFolder = j["lastFolder"].get<std::string>();
        }
        for (const char* b : {"middleDragOrbits", "autoKey"})
            if (j.contains(b) && !j[b].is_boolean())
                throw std::runtime_error(std::string("field '") + b + "' is not true or false");
        s.middleDragOrbits = j.value("middleDragOrbits", s.middleDragOrbits);
        s.autoKey = j.value("autoKey", s.autoKey);
    } catch (const std::exception& e) {
        if (problem) *problem = path + ": " + e.what() + " (using the default settings)";
        return EditorSettings{};
    }
    return s;
}

void saveEditorSettings(const std::string& path, const EditorSettings& s) {
    const json j = {{"leftPanelWidth", s.leftPanelWidth},
                    {"rightPanelWidth", s.rightPanelWidth},
                    {"lastFolder", s.lastFolder},
                    {"middleDragOrbits", s.middleDragOrbits},
                    {"autoKey", s.autoKey}};
    writeTextFileAtomically(path, j.dump(2) + "\n");
}

} // namespace easel::app
