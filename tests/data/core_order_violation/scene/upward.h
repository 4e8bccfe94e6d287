#pragma once
// Test data for core_dependency_order_refuses_upward_include: a scene header that includes style.
#include "style/param.h"
