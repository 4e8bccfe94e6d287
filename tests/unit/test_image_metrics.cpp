// PSNR, SSIM and the Pareto front of the speed/accuracy ladder against hand-computed values.
#include "metrics/image_metrics.h"
#include "metrics/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace easel;

namespace {

// A w x h grey RGBA image (R = G = B = v, so the Rec. 709 luma is v), row by row.
Image grey(int w, int h, std::vector<float> v) {
    Image img;
    img.width = w;
    img.height = h;
    img.channels = 4;
    for (float x : v)
        for (float c : {x, x, x, 1.0f}) img.pixels.push_back(c);
    return img;
}

} // namespace

TEST(ImageMetrics, PsnrOfAKnownError) {
    // MSE = (3 x 0.1^2 + 0) / 6 = 0.005; PSNR = 10 log10(1 / 0.005) = 23.0103 dB.
    Image a = grey(2, 1, {0.0f, 1.0f}), b = grey(2, 1, {0.1f, 1.0f});
    EXPECT_NEAR(meanSquaredError(a, b), 0.005, 1e-9);
    EXPECT_NEAR(psnr(a, b), 23.0103, 1e-3);
    EXPECT_NEAR(psnr(b, a), 23.0103, 1e-3);
}

TEST(ImageMetrics, PsnrComparesDisplayedValues) {
    Image a = grey(2, 1, {0.0f, 1.0f});
    EXPECT_EQ(psnr(a, a), kPsnrIdentical);
    // Above 1 displays as 1, NaN and Inf as 0: the same image as `a`.
    Image b = grey(2, 1, {std::numeric_limits<float>::quiet_NaN(), 1.5f});
    EXPECT_EQ(psnr(a, b), kPsnrIdentical);
    Image c = grey(2, 1, {std::numeric_limits<float>::infinity(), 1.0f});
    EXPECT_EQ(psnr(a, c), kPsnrIdentical);
    // Alpha is ignored.
    Image d = a;
    d.pixels[3] = 0.0f;
    EXPECT_EQ(psnr(a, d), kPsnrIdentical);
}

TEST(ImageMetrics, SsimOfOneWindow) {
    const double c2 = 9e-4;
    Image a = grey(2, 2, {0.0f, 1.0f, 0.0f, 1.0f}); // mean 0.5, variance 0.25
    EXPECT_NEAR(ssim(a, a), 1.0, 1e-12);
    // Inverted: covariance -0.25: (0.5 + c1)(-0.5 + c2) / ((0.5 + c1)(0.5 + c2)).
    Image inv = grey(2, 2, {1.0f, 0.0f, 1.0f, 0.0f});
    EXPECT_NEAR(ssim(a, inv), (-0.5 + c2) / (0.5 + c2), 1e-9);
    EXPECT_NEAR(ssim(a, inv), -0.996406, 1e-6);
    // Flat 0.5: same mean, no variance: c2 / (0.25 + c2).
    Image flat = grey(2, 2, {0.5f, 0.5f, 0.5f, 0.5f});
    EXPECT_NEAR(ssim(a, flat), c2 / (0.25 + c2), 1e-9);
}

TEST(ImageMetrics, SsimAveragesSlidingWindows) {
    // 3x1, window 2 (1 high): windows [0,1]/[0,1] -> 1 and [1,1]/[1,0] -> means 1 and 0.5, variances 0 and
    // 0.25, covariance 0: (2 x 0.5 + c1) c2 / ((1 + 0.25 + c1)(0.25 + c2)).
    const double c1 = 1e-4, c2 = 9e-4;
    Image a = grey(3, 1, {0.0f, 1.0f, 1.0f}), b = grey(3, 1, {0.0f, 1.0f, 0.0f});
    double second = (1.0 + c1) * c2 / ((1.25 + c1) * (0.25 + c2));
    EXPECT_NEAR(ssim(a, b, 2), 0.5 * (1.0 + second), 1e-9);
}

TEST(ImageMetrics, RefusesDifferentSizes) {
    EXPECT_THROW(psnr(grey(2, 1, {0, 0}), grey(1, 2, {0, 0})), std::invalid_argument);
    EXPECT_THROW(ssim(grey(2, 1, {0, 0}), grey(1, 1, {0})), std::invalid_argument);
}

TEST(ParetoFront, KeepsOnlyUnbeatenPoints) {
    // (ms, dB): (10, 20) and (20, 30) and (40, 45) are the front; (25, 28) is beaten by (20, 30), (50, 45)
    // by (40, 45); a NaN point is never on it.
    std::vector<glm::dvec2> p = {{20, 30}, {25, 28}, {10, 20}, {40, 45}, {50, 45}, {std::nan(""), 99}};
    std::vector<size_t> front = paretoFront(p);
    ASSERT_EQ(front.size(), 3u);
    EXPECT_EQ(front[0], 2u);
    EXPECT_EQ(front[1], 0u);
    EXPECT_EQ(front[2], 3u);
    // Two equal points: one of them.
    EXPECT_EQ(paretoFront({{1, 1}, {1, 1}}).size(), 1u);
}

TEST(Plot, DrawsSeriesAndFront) {
    Plot plot;
    plot.title = "Test";
    plot.series.push_back({"red", {1.0f, 0.0f, 0.0f}, {{0.0, 0.0}, {10.0, 10.0}}});
    plot.front = {{10.0, 10.0}};
    Image img = renderPlot(plot, 400, 300);
    ASSERT_EQ(img.width, 400);
    ASSERT_EQ(img.height, 300);
    size_t red = 0, black = 0;
    for (size_t i = 0; i + 2 < img.pixels.size(); i += 3) {
        float r = img.pixels[i], g = img.pixels[i + 1], b = img.pixels[i + 2];
        ASSERT_TRUE(std::isfinite(r) && std::isfinite(g) && std::isfinite(b));
        if (r > 0.9f && g < 0.1f && b < 0.1f) ++red;
        if (r < 0.05f && g < 0.05f && b < 0.05f) ++black;
    }
    EXPECT_GT(red, 100u);  // the line from (0,0) to (10,10) and its markers
    EXPECT_GT(black, 20u); // the ring on the front point and the legend's marker
}
