#include "io/quality_file.h"

#include "io/files.h"

#include <filesystem>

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
        QualityLevels levels = parseQualityLevels(readFileText(path, 1 << 20), path);
        if (usedFile) *usedFile = path;
        return levels;
    }
    return std::nullopt;
}

} // namespace easel
