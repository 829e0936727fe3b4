#version 460
// Scene objects (object_vertex.glsl), one vertex stream.
#extension GL_GOOGLE_include_directive : require
#ifdef SNELL_MULTIVIEW
#extension GL_EXT_multiview : require
#endif
#include "object_vertex.glsl"
