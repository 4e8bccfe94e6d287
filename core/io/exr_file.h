#pragma once
// OpenEXR files written through the OpenEXR library itself: one or more parts, each channel half or float,
// and exactly the attributes given (no capture date unless asked for), so that the same render gives the
// same bytes. Also the metadata Easel writes into PNG and EXR files alike.
#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace easel {

// What a file says about how it was made. EXR: `text` as string attributes, `numbers` as float attributes,
// the matrices as m44f, fps as the rational `framesPerSecond`, Rec.709/sRGB `chromaticities`. PNG: `text`
// and `numbers` as tEXt chunks, and an sRGB chunk.
struct FileMetadata {
    std::vector<std::pair<std::string, std::string>> text;
    std::vector<std::pair<std::string, double>> numbers;
    // The camera: world to camera space (OpenGL: the camera looks down -Z, +Y up) and world to normalised
    // device coordinates (x and y -1..1 across the image, +Y up), as OpenEXR stores them (row vectors: a
    // point p maps to p * M; the same 16 floats as GLM's column-major matrix for column vectors).
    std::optional<glm::mat4> worldToCamera, worldToNDC;
    std::optional<double> framesPerSecond;
    bool chromaticities = true; // Rec.709 primaries, D65 white (sRGB, and linear Rec.709)
    std::string captureDate;    // "YYYY:MM:DD HH:MM:SS"; empty = none (identical renders, identical files)

    void add(const std::string& key, const std::string& value) { text.emplace_back(key, value); }
    void add(const std::string& key, double value) { numbers.emplace_back(key, value); }
};

struct ExrPart {
    std::string name;                  // the part's name (empty: "rgba")
    std::vector<std::string> channels; // channel names, e.g. "R", "G", "B", "A", "Z" or "edgeCtrl.R"
    std::vector<bool> half;            // per channel: 16-bit half (else 32-bit float)
    int width = 0, height = 0;
    std::vector<float> pixels; // interleaved, channels.size() per pixel, row 0 at the top
};

// Writes the parts atomically (a failed write leaves any file at `path` as it was). Every part has the
// same display window, the first part's size. Throws std::runtime_error naming the file and the problem.
void writeExrParts(const std::string& path, const std::vector<ExrPart>& parts, const FileMetadata& meta);

} // namespace easel
