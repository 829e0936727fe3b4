// The view's constants (shared/view.h) as the shaders that shade for a view
// read them: `view`. With SNELL_MULTIVIEW (a dynamic cube's six faces in one
// multiview pass, engine/render/cube_multiview.hpp) the block holds one per
// view and `view` is gl_ViewIndex's; the shader enables GL_EXT_multiview
// itself, before its first declaration.
#ifndef SNELL_VIEW_BLOCK_GLSL
#define SNELL_VIEW_BLOCK_GLSL
#include "shared/view.h"
#ifdef SNELL_MULTIVIEW
layout(std140, binding = SNELL_VIEW_BINDING) uniform View { ViewUniforms views[6]; };
#define view views[gl_ViewIndex]
#else
layout(std140, binding = SNELL_VIEW_BINDING) uniform View { ViewUniforms view; };
#endif
#endif
