#pragma once
// Test data: style may include scene (downward), which the check allows.
#include "scene/upward.h"
