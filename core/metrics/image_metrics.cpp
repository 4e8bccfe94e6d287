#include "metrics/image_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace easel {
namespace {

void checkComparable(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument("image metrics: sizes differ (" + std::to_string(a.width) + "x" +
                                    std::to_string(a.height) + " against " + std::to_string(b.width) + "x" +
                                    std::to_string(b.height) + ")");
    if (a.channels < 3 || b.channels < 3) throw std::invalid_argument("image metrics: need RGB images");
    if (a.width < 1 || a.height < 1) throw std::invalid_argument("image metrics: empty image");
}

double display(float v) {
    return std::isfinite(v) ? std::clamp(static_cast<double>(v), 0.0, 1.0) : 0.0;
}

std::vector<double> lumaOf(const Image& img) {
    std::vector<double> l(static_cast<size_t>(img.width) * static_cast<size_t>(img.height));
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            l[static_cast<size_t>(y) * static_cast<size_t>(img.width) + static_cast<size_t>(x)] =
                0.2126 * display(img.at(x, y, 0)) + 0.7152 * display(img.at(x, y, 1)) +
                0.0722 * display(img.at(x, y, 2));
    return l;
}

// Summed-area table with a zero row and column in front: (w + 1) x (h + 1).
std::vector<double> integral(const std::vector<double>& v, int w, int h) {
    std::vector<double> s(static_cast<size_t>(w + 1) * static_cast<size_t>(h + 1), 0.0);
    auto at = [&](int x, int y) -> double& {
        return s[static_cast<size_t>(y) * static_cast<size_t>(w + 1) + static_cast<size_t>(x)];
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            at(x + 1, y + 1) = v[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)] +
                               at(x, y + 1) + at(x + 1, y) - at(x, y);
    return s;
}

} // namespace

double meanSquaredError(const Image& a, const Image& b) {
    checkComparable(a, b);
    double sum = 0.0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c) {
                double d = display(a.at(x, y, c)) - display(b.at(x, y, c));
                sum += d * d;
            }
    return sum / (3.0 * static_cast<double>(a.width) * static_cast<double>(a.height));
}

double psnr(const Image& a, const Image& b) {
    double mse = meanSquaredError(a, b);
    if (mse <= 0.0) return kPsnrIdentical;
    return std::min(kPsnrIdentical, 10.0 * std::log10(1.0 / mse));
}

double ssim(const Image& a, const Image& b, int window) {
    checkComparable(a, b);
    const int w = a.width, h = a.height;
    const int wx = std::clamp(window, 1, w), wy = std::clamp(window, 1, h);
    std::vector<double> la = lumaOf(a), lb = lumaOf(b);
    std::vector<double> aa(la.size()), bb(la.size()), ab(la.size());
    for (size_t i = 0; i < la.size(); ++i) {
        aa[i] = la[i] * la[i];
        bb[i] = lb[i] * lb[i];
        ab[i] = la[i] * lb[i];
    }
    const std::vector<double> sa = integral(la, w, h), sb = integral(lb, w, h), saa = integral(aa, w, h),
                              sbb = integral(bb, w, h), sab = integral(ab, w, h);
    auto box = [&](const std::vector<double>& s, int x, int y) {
        auto at = [&](int xx, int yy) {
            return s[static_cast<size_t>(yy) * static_cast<size_t>(w + 1) + static_cast<size_t>(xx)];
        };
        return at(x + wx, y + wy) - at(x, y + wy) - at(x + wx, y) + at(x, y);
    };
    const double n = static_cast<double>(wx) * static_cast<double>(wy);
    const double c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
    double total = 0.0;
    size_t count = 0;
    for (int y = 0; y + wy <= h; ++y)
        for (int x = 0; x + wx <= w; ++x) {
            double ma = box(sa, x, y) / n, mb = box(sb, x, y) / n;
            double va = std::max(0.0, box(saa, x, y) / n - ma * ma);
            double vb = std::max(0.0, box(sbb, x, y) / n - mb * mb);
            double cov = box(sab, x, y) / n - ma * mb;
            total += ((2.0 * ma * mb + c1) * (2.0 * cov + c2)) / ((ma * ma + mb * mb + c1) * (va + vb + c2));
            ++count;
        }
    return total / static_cast<double>(count);
}

} // namespace easel
