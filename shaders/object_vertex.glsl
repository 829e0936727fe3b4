// Scene objects: the one interleaved vertex layout (engine/objects/mesh.hpp)
// through vertex input, each draw's object (transform and material) from the
// objects buffer at gl_InstanceIndex (the draw's firstInstance). Included by
// object.vert and, with SNELL_INNER_DISTANCE (a second vertex stream of d_N
// for double refraction), by object_inner.vert.
#ifndef SNELL_OBJECT_VERTEX_GLSL
#define SNELL_OBJECT_VERTEX_GLSL
#include "shared/object.h"
#include "view_block.glsl"
layout(std430, binding = SNELL_OBJECTS_BINDING) readonly buffer Objects { ObjectGpu objects[]; };

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec2 in_uv;
layout(location = 3) in vec4 in_tangent;
layout(location = 4) in vec4 in_color;
#ifdef SNELL_INNER_DISTANCE
layout(location = 5) in float in_inner;  // d_N (glass, techniques.refraction double): through the object along -normal (m)
#endif

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec3 world_normal;
layout(location = 2) out vec2 uv;
layout(location = 3) flat out int object;
layout(location = 4) out vec4 color;
layout(location = 5) out vec4 world_tangent;  // xyz, w: bitangent sign
layout(location = 6) out float inner;

void main() {
  object = gl_InstanceIndex;
  const ObjectGpu o = objects[object];
  const vec4 w = o.model * vec4(in_position, 1.0);
  world_pos = w.xyz;
  world_normal = mat3(o.normal_model) * in_normal;
  uv = in_uv;
  color = in_color;
#ifdef SNELL_INNER_DISTANCE
  inner = in_inner;
#else
  inner = 0.0;
#endif
  world_tangent = vec4(mat3(o.model) * in_tangent.xyz, in_tangent.w * (determinant(mat3(o.model)) < 0.0 ? -1.0 : 1.0));
  gl_Position = view.view_proj * w;
}

#endif
