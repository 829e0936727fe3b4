#version 460
// Scene objects (object_vertex.glsl), one vertex stream.
#extension GL_GOOGLE_include_directive : require
#include "object_vertex.glsl"
