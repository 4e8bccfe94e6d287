#include "io/preset/quality_file.h"

#include "io/preset/preset_json.h"

#include <filesystem>
#include <stdexcept>

namespace easel {

std::string qualityPresetDir() {
    return std::string(EASEL_SOURCE_DIR) + "/presets/quality";
}

std::optional<QualityLevels> loadQualityLevels(const std::string& dir, const std::string& style,
                                               std::string* usedFile) {
    for (const std::string& name : {style, std::string("framework")}) {
        std::string path = dir + "/" + name + ".json";
        std::error_code ec;
        if (!std::filesystem::is_regular_file(path, ec)) continue;
        // The preset files' limits: at most kMaxPresetFileBytes, valid JSON nested at most kMaxPresetNesting
        // deep (checked in linear time), before parseQualityLevels reads the fields.
        std::string text;
        if (auto problem = presetio::readPresetText(path, text, "a quality file"))
            throw std::runtime_error(*problem);
        if (auto problem = presetio::checkJson(text)) throw std::runtime_error(path + ": " + *problem);
        QualityLevels levels = parseQualityLevels(text, path);
        if (usedFile) *usedFile = path;
        return levels;
    }
    return std::nullopt;
}

} // namespace easel
