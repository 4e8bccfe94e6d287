#include "gpu_fixture.h"

#include "gpu/gl.h"

#include <memory>

namespace easel::testing {
namespace {
std::unique_ptr<gpu::Context>& context() {
    static std::unique_ptr<gpu::Context> ctx;
    return ctx;
}
} // namespace

void GpuTest::SetUpTestSuite() {
    if (!context()) context() = gpu::createHeadlessContext();
}

void GpuTest::SetUp() {
    ASSERT_TRUE(context() != nullptr);
    context()->makeCurrent();
    while (glGetError() != GL_NO_ERROR) {
    }
}

void GpuTest::TearDown() {
    GLenum err = glGetError();
    EXPECT_EQ(err, static_cast<GLenum>(GL_NO_ERROR)) << "GL error 0x" << std::hex << err;
}

} // namespace easel::testing
