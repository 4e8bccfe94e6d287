#include "scene/control.h"
#include "scene/painted.h"

#include <gtest/gtest.h>

using namespace easel;

TEST(Control, ChannelNamesRoundTrip) {
    for (int i = 0; i < kControlChannelCount; ++i) {
        ControlChannel c = ControlChannel::fromIndex(i);
        auto parsed = parseControlChannel(controlChannelName(c));
        ASSERT_TRUE(parsed.has_value());
        EXPECT_EQ(parsed->index(), i);
    }
    EXPECT_EQ(controlChannelName({ControlMap::Pigment, 2}), "pigment.density");
    EXPECT_EQ(controlChannelName({ControlMap::Abstraction, 2}), "abstraction.blending");
    EXPECT_FALSE(parseControlChannel("pigment.nope").has_value());
}

TEST(PaintedChannels, UnpaintedCostsNothing) {
    PaintedChannels p;
    EXPECT_FALSE(p.anyPainted());
    EXPECT_EQ(p.bytes(), 0u);
    EXPECT_EQ(p.value(ControlMap::Edge, 5), glm::vec3(0.0f));
    p.ensure(ControlMap::Edge, 10)[3] = glm::vec3(1, 2, 3);
    EXPECT_TRUE(p.painted(ControlMap::Edge));
    EXPECT_FALSE(p.painted(ControlMap::Pigment));
    EXPECT_EQ(p.value(ControlMap::Edge, 3), glm::vec3(1, 2, 3));
    EXPECT_EQ(p.bytes(), 10 * sizeof(glm::vec3));
    p.clear(ControlMap::Edge);
    EXPECT_EQ(p.bytes(), 0u);
}
