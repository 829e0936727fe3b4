#version 460
// Scene objects (object_vertex.glsl) with d_N as a second vertex stream:
// the pipelines of a pass with double-refracting glass.
#extension GL_GOOGLE_include_directive : require
#define SNELL_INNER_DISTANCE
#include "object_vertex.glsl"
