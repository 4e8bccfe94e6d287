#pragma once
// A headless OpenGL 4.5 context (EGL surfaceless, Mesa llvmpipe here) shared by a test program.
#include "gpu/context.h"

#include <gtest/gtest.h>

namespace easel::testing {

class GpuTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite();
    void SetUp() override;
    void TearDown() override; // fails the test on any pending GL error
};

} // namespace easel::testing
