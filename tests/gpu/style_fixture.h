#pragma once
// The fixture of the style tests (watercolor, oil, charcoal): a renderer over the project's shaders,
// frames rendered headless, the style's own passes switched on up to a named one, the check that they ran
// in their declared order, and the sweep that paints every control channel.
#include "gpu/shader_library.h"
#include "gpu_fixture.h"
#include "render_helpers.h"
#include "scene/primitives.h"
#include "style/style.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace easel::testing {

class StyleTest : public GpuTest {
  protected:
    // `style`: the style's name; `passes`: its own passes in their order. `invalidateEachFrame`: every
    // frame re-uploads the scene (for tests that change meshes between frames).
    StyleTest(std::string style, std::vector<std::string> passes, bool invalidateEachFrame = false)
        : style_(std::move(style)), passes_(std::move(passes)), invalidate_(invalidateEachFrame) {}
    void SetUp() override {
        GpuTest::SetUp();
        shaders = std::make_unique<gpu::ShaderLibrary>(shaderRoot());
        renderer = std::make_unique<render::Renderer>(*shaders);
    }
    void renderFrame(const Scene& scene, int w, int h, float scale = 1.0f) {
        if (invalidate_) renderer->invalidateScene();
        ViewCamera cam = front ? frontView(scene, w, h) : framedView(scene, w, h);
        renderer->render(scene, cam, {w, h}, scale);
        ASSERT_TRUE(shaders->diagnostics().empty()) << shaders->diagnostics().front().log;
    }
    // Enables the style's passes up to and including `last` (by order), disables the rest ("" = all on).
    // Builds the style's graph first when the graph does not hold its passes yet.
    void enableUpTo(const std::string& last) {
        if (!renderer->graph().built() || !renderer->graph().setEnabled(passes_.front(), true)) {
            Scene s;
            s.stylization.style = style_;
            renderFrame(s, 8, 8);
        }
        bool on = true;
        for (const std::string& p : passes_) {
            ASSERT_TRUE(renderer->graph().setEnabled(p, on)) << p;
            if (last == p) on = false;
        }
    }
    void enableAll() { enableUpTo(""); }
    // The last frame ran the style's passes in order, right after edgeDetection and before `next`.
    void expectStylePassesInOrder(const std::string& next) {
        std::vector<std::string> names;
        for (const auto& t : renderer->graph().timings()) names.push_back(t.name);
        auto it = std::find(names.begin(), names.end(), "edgeDetection");
        ASSERT_NE(it, names.end());
        for (const std::string& p : passes_) {
            ++it;
            ASSERT_NE(it, names.end());
            EXPECT_EQ(*it, p);
        }
        ASSERT_NE(++it, names.end());
        EXPECT_EQ(*it, next);
    }
    // Two twin spheres in front of a coloured wall, seen from the front; returns the left twin's node.
    int twinSpheres(Scene& scene) {
        front = true;
        addObject(scene, "Wall", makeBox(glm::vec3(6.0f, 3.0f, 0.2f)), glm::vec3(0.8f, 0.7f, 0.4f),
                  glm::vec3(0.0f, 0.0f, -1.5f));
        const int left = addObject(scene, "Left", makeSphere(0.9f, 48, 24), glm::vec3(0.3f, 0.5f, 0.8f),
                                   glm::vec3(-1.4f, 0.0f, 0.0f));
        addObject(scene, "Right", makeSphere(0.9f, 48, 24), glm::vec3(0.3f, 0.5f, 0.8f),
                  glm::vec3(1.4f, 0.0f, 0.0f));
        scene.stylization.style = style_;
        return left;
    }
    // Three identical spheres side by side (left, middle, right) in the style; returns their nodes.
    std::array<int, 3> threeSpheres(Scene& scene, glm::vec3 colour) {
        std::array<int, 3> n{};
        const float xs[3] = {-2.3f, 0.0f, 2.3f};
        const char* names[3] = {"Left", "Middle", "Right"};
        for (int i = 0; i < 3; ++i)
            n[static_cast<size_t>(i)] =
                addObject(scene, names[i], makeSphere(1.0f, 48, 24), colour, glm::vec3(xs[i], 0.0f, 0.0f));
        scene.stylization.style = style_;
        return n;
    }
    // Paints every control channel +1 and -1 on `node` (all other maps zero) and checks each used channel
    // changes the output by more than 0.02 (5/255: visible) and each unused one, declared as "not used by
    // this style", changes nothing. `prepare(channel, value)` runs before each measurement.
    void sweepChannels(Scene& scene, int node, const std::function<void(int, float)>& prepare = {}) {
        const StyleDecl* decl = findStyle(style_);
        ASSERT_NE(decl, nullptr);
        ASSERT_EQ(decl->effects.size(), static_cast<size_t>(kControlChannelCount));
        for (int i = 0; i < kControlChannelCount; ++i) {
            const ControlChannel ch = ControlChannel::fromIndex(i);
            const bool used = effectUsed(*decl, ch);
            if (!used) {
                EXPECT_NE(effectLabel(*decl, ch).find("not used by this style"), std::string::npos) << i;
            }
            for (float v : {1.0f, -1.0f}) {
                if (prepare) prepare(i, v);
                for (int m = 0; m < kControlMapCount; ++m)
                    paint(scene, node, static_cast<ControlMap>(m), glm::vec3(0.0f));
                renderer->invalidateScene();
                renderFrame(scene, 128, 64);
                Image base = renderer->readTarget("output");
                glm::vec3 value(0.0f);
                value[ch.component] = v;
                paint(scene, node, ch.map, value);
                renderer->invalidateScene();
                renderFrame(scene, 128, 64);
                Image out = renderer->readTarget("output");
                double diff = 0.0;
                for (size_t k = 0; k < out.pixels.size(); ++k)
                    diff = std::max(diff, static_cast<double>(std::abs(out.pixels[k] - base.pixels[k])));
                std::printf("%-45s %+.0f: max change %.3f\n", effectLabel(*decl, ch).c_str(), v, diff);
                if (used)
                    EXPECT_GT(diff, 0.02) << effectLabel(*decl, ch) << " painted " << v;
                else
                    EXPECT_EQ(diff, 0.0) << effectLabel(*decl, ch) << " painted " << v;
            }
        }
    }

    std::unique_ptr<gpu::ShaderLibrary> shaders;
    std::unique_ptr<render::Renderer> renderer;
    bool front = false; // frontView instead of framedView

  private:
    std::string style_;
    std::vector<std::string> passes_;
    bool invalidate_;
};

} // namespace easel::testing
