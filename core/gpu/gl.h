#pragma once
// The one place that includes the generated OpenGL loader.
#include <glad/gl.h>
