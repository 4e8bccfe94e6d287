#include "metrics/plot.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>

namespace easel {
namespace {

// 5x7 glyphs, one string of 7 rows of 5 columns per character ('#' = ink).
struct Glyph {
    char c;
    const char* rows[7];
};

constexpr Glyph kFont[] = {
    {'0', {" ### ", "#   #", "#  ##", "# # #", "##  #", "#   #", " ### "}},
    {'1', {"  #  ", " ##  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "}},
    {'2', {" ### ", "#   #", "    #", "   # ", "  #  ", " #   ", "#####"}},
    {'3', {"#####", "   # ", "  #  ", "   # ", "    #", "#   #", " ### "}},
    {'4', {"   # ", "  ## ", " # # ", "#  # ", "#####", "   # ", "   # "}},
    {'5', {"#####", "#    ", "#### ", "    #", "    #", "#   #", " ### "}},
    {'6', {"  ## ", " #   ", "#    ", "#### ", "#   #", "#   #", " ### "}},
    {'7', {"#####", "    #", "   # ", "  #  ", " #   ", " #   ", " #   "}},
    {'8', {" ### ", "#   #", "#   #", " ### ", "#   #", "#   #", " ### "}},
    {'9', {" ### ", "#   #", "#   #", " ####", "    #", "   # ", " ##  "}},
    {'A', {" ### ", "#   #", "#   #", "#####", "#   #", "#   #", "#   #"}},
    {'B', {"#### ", "#   #", "#   #", "#### ", "#   #", "#   #", "#### "}},
    {'C', {" ### ", "#   #", "#    ", "#    ", "#    ", "#   #", " ### "}},
    {'D', {"#### ", "#   #", "#   #", "#   #", "#   #", "#   #", "#### "}},
    {'E', {"#####", "#    ", "#    ", "#### ", "#    ", "#    ", "#####"}},
    {'F', {"#####", "#    ", "#    ", "#### ", "#    ", "#    ", "#    "}},
    {'G', {" ### ", "#   #", "#    ", "# ###", "#   #", "#   #", " ####"}},
    {'H', {"#   #", "#   #", "#   #", "#####", "#   #", "#   #", "#   #"}},
    {'I', {" ### ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", " ### "}},
    {'J', {"  ###", "   # ", "   # ", "   # ", "   # ", "#  # ", " ##  "}},
    {'K', {"#   #", "#  # ", "# #  ", "##   ", "# #  ", "#  # ", "#   #"}},
    {'L', {"#    ", "#    ", "#    ", "#    ", "#    ", "#    ", "#####"}},
    {'M', {"#   #", "## ##", "# # #", "# # #", "#   #", "#   #", "#   #"}},
    {'N', {"#   #", "#   #", "##  #", "# # #", "#  ##", "#   #", "#   #"}},
    {'O', {" ### ", "#   #", "#   #", "#   #", "#   #", "#   #", " ### "}},
    {'P', {"#### ", "#   #", "#   #", "#### ", "#    ", "#    ", "#    "}},
    {'Q', {" ### ", "#   #", "#   #", "#   #", "# # #", "#  # ", " ## #"}},
    {'R', {"#### ", "#   #", "#   #", "#### ", "# #  ", "#  # ", "#   #"}},
    {'S', {" ####", "#    ", "#    ", " ### ", "    #", "    #", "#### "}},
    {'T', {"#####", "  #  ", "  #  ", "  #  ", "  #  ", "  #  ", "  #  "}},
    {'U', {"#   #", "#   #", "#   #", "#   #", "#   #", "#   #", " ### "}},
    {'V', {"#   #", "#   #", "#   #", "#   #", "#   #", " # # ", "  #  "}},
    {'W', {"#   #", "#   #", "#   #", "# # #", "# # #", "# # #", " # # "}},
    {'X', {"#   #", "#   #", " # # ", "  #  ", " # # ", "#   #", "#   #"}},
    {'Y', {"#   #", "#   #", " # # ", "  #  ", "  #  ", "  #  ", "  #  "}},
    {'Z', {"#####", "    #", "   # ", "  #  ", " #   ", "#    ", "#####"}},
    {'.', {"     ", "     ", "     ", "     ", "     ", " ##  ", " ##  "}},
    {',', {"     ", "     ", "     ", "     ", " ##  ", "  #  ", " #   "}},
    {'-', {"     ", "     ", "     ", "#####", "     ", "     ", "     "}},
    {'+', {"     ", "  #  ", "  #  ", "#####", "  #  ", "  #  ", "     "}},
    {'/', {"    #", "    #", "   # ", "  #  ", " #   ", "#    ", "#    "}},
    {'(', {"   # ", "  #  ", " #   ", " #   ", " #   ", "  #  ", "   # "}},
    {')', {" #   ", "  #  ", "   # ", "   # ", "   # ", "  #  ", " #   "}},
    {':', {"     ", " ##  ", " ##  ", "     ", " ##  ", " ##  ", "     "}},
    {'=', {"     ", "     ", "#####", "     ", "#####", "     ", "     "}},
    {'_', {"     ", "     ", "     ", "     ", "     ", "     ", "#####"}},
    {'%', {"##   ", "##  #", "   # ", "  #  ", " #   ", "#  ##", "   ##"}},
    {'x', {"     ", "     ", "#   #", " # # ", "  #  ", " # # ", "#   #"}},
};

const Glyph* glyphFor(char c) {
    if (c == 'x') return &kFont[sizeof(kFont) / sizeof(kFont[0]) - 1];
    char u = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    for (const Glyph& g : kFont)
        if (g.c == u) return &g;
    return nullptr;
}

class Canvas {
  public:
    Canvas(int w, int h) {
        img.width = w;
        img.height = h;
        img.channels = 3;
        img.pixels.assign(static_cast<size_t>(w) * static_cast<size_t>(h) * 3, 1.0f);
    }
    void put(int x, int y, glm::vec3 c, float alpha = 1.0f) {
        if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
        size_t i = (static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x)) * 3;
        for (int k = 0; k < 3; ++k)
            img.pixels[i + static_cast<size_t>(k)] += alpha * (c[k] - img.pixels[i + static_cast<size_t>(k)]);
    }
    void rect(int x0, int y0, int x1, int y1, glm::vec3 c) {
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) put(x, y, c);
    }
    // A line of `thickness` pixels (a disc stamped along it).
    void line(glm::dvec2 a, glm::dvec2 b, glm::vec3 c, double thickness) {
        double len = glm::length(b - a);
        int steps = std::max(1, static_cast<int>(std::ceil(len * 2.0)));
        double r = thickness * 0.5;
        for (int s = 0; s <= steps; ++s) {
            glm::dvec2 p = a + (b - a) * (static_cast<double>(s) / steps);
            disc(p, r, c);
        }
    }
    void disc(glm::dvec2 p, double r, glm::vec3 c) {
        int x0 = static_cast<int>(std::floor(p.x - r - 1)), x1 = static_cast<int>(std::ceil(p.x + r + 1));
        int y0 = static_cast<int>(std::floor(p.y - r - 1)), y1 = static_cast<int>(std::ceil(p.y + r + 1));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                double d = glm::length(glm::dvec2(x + 0.5, y + 0.5) - p);
                float cover = static_cast<float>(std::clamp(r + 0.5 - d, 0.0, 1.0));
                if (cover > 0.0f) put(x, y, c, cover);
            }
    }
    void ring(glm::dvec2 p, double r, glm::vec3 c, double width) {
        int x0 = static_cast<int>(std::floor(p.x - r - 2)), x1 = static_cast<int>(std::ceil(p.x + r + 2));
        int y0 = static_cast<int>(std::floor(p.y - r - 2)), y1 = static_cast<int>(std::ceil(p.y + r + 2));
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                double d = std::abs(glm::length(glm::dvec2(x + 0.5, y + 0.5) - p) - r);
                float cover = static_cast<float>(std::clamp(width * 0.5 + 0.5 - d, 0.0, 1.0));
                if (cover > 0.0f) put(x, y, c, cover);
            }
    }
    // Text at (x, y) = top left; `scale` pixels per font dot; vertical = rotated 90 degrees (bottom up).
    void text(int x, int y, const std::string& s, glm::vec3 c, int scale = 1, bool vertical = false) {
        int pen = 0;
        for (char ch : s) {
            if (const Glyph* g = glyphFor(ch))
                for (int row = 0; row < 7; ++row)
                    for (int col = 0; col < 5; ++col)
                        if (g->rows[row][col] == '#')
                            for (int sy = 0; sy < scale; ++sy)
                                for (int sx = 0; sx < scale; ++sx) {
                                    int gx = (pen + col) * scale + sx, gy = row * scale + sy;
                                    if (vertical)
                                        put(x + gy, y - gx, c);
                                    else
                                        put(x + gx, y + gy, c);
                                }
            pen += 6;
        }
    }
    static int textWidth(const std::string& s, int scale = 1) {
        return static_cast<int>(s.size()) * 6 * scale;
    }
    Image img;
};

// A "nice" tick step (1, 2 or 5 x 10^k) giving about `count` ticks over `span`.
double tickStep(double span, int count) {
    double raw = span / std::max(count, 1);
    double p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * p >= raw) return m * p;
    return 10.0 * p;
}

std::string formatTick(double v, double step) {
    char buf[32];
    int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
    std::snprintf(buf, sizeof buf, "%.*f", std::min(decimals, 4), v);
    return buf;
}

bool finite(glm::dvec2 p) {
    return std::isfinite(p.x) && std::isfinite(p.y);
}

} // namespace

std::vector<size_t> paretoFront(const std::vector<glm::dvec2>& points) {
    std::vector<size_t> front;
    for (size_t i = 0; i < points.size(); ++i) {
        if (!finite(points[i])) continue;
        bool beaten = false;
        for (size_t j = 0; j < points.size() && !beaten; ++j) {
            if (j == i || !finite(points[j])) continue;
            const glm::dvec2 a = points[j], b = points[i];
            bool noWorse = a.x <= b.x && a.y >= b.y;
            bool better = a.x < b.x || a.y > b.y;
            // Equal points: keep the first of them only.
            beaten = noWorse && (better || j < i);
        }
        if (!beaten) front.push_back(i);
    }
    std::sort(front.begin(), front.end(), [&](size_t a, size_t b) { return points[a].x < points[b].x; });
    return front;
}

Image renderPlot(const Plot& plot, int width, int height) {
    width = std::clamp(width, 200, 4096);
    height = std::clamp(height, 150, 4096);
    Canvas cv(width, height);
    const glm::vec3 ink(0.1f), grid(0.88f);
    double xmin = std::numeric_limits<double>::max(), xmax = -xmin, ymin = xmin, ymax = -xmin;
    auto extend = [&](glm::dvec2 p) {
        if (!finite(p)) return;
        xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
        ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
    };
    for (const auto& s : plot.series)
        for (auto p : s.points) extend(p);
    for (auto p : plot.front) extend(p);
    if (xmin > xmax) xmin = 0, xmax = 1, ymin = 0, ymax = 1;
    if (xmax - xmin < 1e-9) xmin -= 0.5, xmax += 0.5;
    if (ymax - ymin < 1e-9) ymin -= 0.5, ymax += 0.5;
    double xs = tickStep(xmax - xmin, 8), ys = tickStep(ymax - ymin, 6);
    xmin = std::floor(xmin / xs) * xs, xmax = std::ceil(xmax / xs) * xs;
    ymin = std::floor(ymin / ys) * ys, ymax = std::ceil(ymax / ys) * ys;

    const int left = 70, right = width - 200, top = 40, bottom = height - 50;
    auto toPx = [&](glm::dvec2 p) {
        return glm::dvec2(left + (p.x - xmin) / (xmax - xmin) * (right - left),
                          bottom - (p.y - ymin) / (ymax - ymin) * (bottom - top));
    };
    // Grid, ticks and labels.
    for (double x = xmin; x <= xmax + xs * 0.5; x += xs) {
        int px = static_cast<int>(std::lround(toPx({x, ymin}).x));
        cv.rect(px, top, px, bottom, grid);
        std::string t = formatTick(x, xs);
        cv.text(px - Canvas::textWidth(t) / 2, bottom + 6, t, ink);
    }
    for (double y = ymin; y <= ymax + ys * 0.5; y += ys) {
        int py = static_cast<int>(std::lround(toPx({xmin, y}).y));
        cv.rect(left, py, right, py, grid);
        std::string t = formatTick(y, ys);
        cv.text(left - 6 - Canvas::textWidth(t), py - 3, t, ink);
    }
    cv.rect(left, top, left, bottom, ink);
    cv.rect(left, bottom, right, bottom, ink);
    cv.text(left, 12, plot.title, ink, 2);
    cv.text((left + right) / 2 - Canvas::textWidth(plot.xLabel) / 2, bottom + 22, plot.xLabel, ink);
    cv.text(16, (top + bottom) / 2 + Canvas::textWidth(plot.yLabel) / 2, plot.yLabel, ink, 1, true);

    // The front under the series, thick and black; then the series.
    std::vector<glm::dvec2> front;
    for (auto p : plot.front)
        if (finite(p)) front.push_back(p);
    std::sort(front.begin(), front.end(), [](glm::dvec2 a, glm::dvec2 b) { return a.x < b.x; });
    for (size_t i = 1; i < front.size(); ++i)
        cv.line(toPx(front[i - 1]), toPx(front[i]), glm::vec3(0.0f), 5.0);
    for (const auto& s : plot.series) {
        std::vector<glm::dvec2> pts;
        for (auto p : s.points)
            if (finite(p)) pts.push_back(toPx(p));
        for (size_t i = 1; i < pts.size(); ++i) cv.line(pts[i - 1], pts[i], s.colour, 2.0);
        for (auto p : pts) cv.disc(p, 3.5, s.colour);
    }
    for (auto p : front) cv.ring(toPx(p), 7.0, glm::vec3(0.0f), 2.0);

    // Legend.
    int ly = top;
    for (const auto& s : plot.series) {
        cv.rect(right + 16, ly + 2, right + 30, ly + 5, s.colour);
        cv.disc({right + 23.0, ly + 3.5}, 3.5, s.colour);
        cv.text(right + 36, ly, s.name, ink);
        ly += 14;
    }
    if (!front.empty()) {
        cv.rect(right + 16, ly + 1, right + 30, ly + 5, glm::vec3(0.0f));
        cv.ring({right + 23.0, ly + 3.0}, 6.0, glm::vec3(0.0f), 2.0);
        cv.text(right + 36, ly, "PARETO FRONT", ink);
    }
    return cv.img;
}

} // namespace easel
