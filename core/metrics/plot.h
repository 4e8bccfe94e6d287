#pragma once
// A small line-plot renderer for the speed/accuracy ladder (time on x, dB on y): draws into an Image
// (no plotting library), with axes, ticks, a legend and a marked Pareto front, in a built-in 5x7 font.
#include "scene/image.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace easel {

struct PlotSeries {
    std::string name;
    glm::vec3 colour{0.0f};
    std::vector<glm::dvec2> points; // drawn in this order, joined by lines
};

struct Plot {
    std::string title;
    std::string xLabel, yLabel;
    std::vector<PlotSeries> series;
    std::vector<glm::dvec2> front; // the Pareto front: ringed and joined by a thick black line
};

// Renders `plot` into a `width` x `height` RGB image. Non-finite points are skipped.
Image renderPlot(const Plot& plot, int width = 900, int height = 560);

// Indices of the points that no other point beats in both ways (lower x and higher y, one of them
// strictly), sorted by x. Points with a non-finite coordinate are never on the front.
std::vector<size_t> paretoFront(const std::vector<glm::dvec2>& points);

} // namespace easel
