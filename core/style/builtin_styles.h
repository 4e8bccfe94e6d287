#pragma once
// The styles shipped with Easel. Adding a style: its shaders under shaders/<style>/, one file here in
// core/style/ that returns its declaration, and one line in styleDecls() (style.cpp).
#include "style/style.h"

namespace easel {

StyleDecl makeWatercolorStyle();
StyleDecl makeOilStyle();
StyleDecl makeCharcoalStyle();

} // namespace easel
