// Direction through (s, t) in [0, 1]^2 of a Vulkan cube face, the inverse of
// the spec's face selection ("Cube Map Face Selection and Transformations");
// not normalised. Faces in layer order +X, -X, +Y, -Y, +Z, -Z.
#ifndef SNELL_CUBE_DIR_GLSL
#define SNELL_CUBE_DIR_GLSL
vec3 cube_face_direction(uint face, vec2 st) {
  const vec2 c = st * 2.0 - 1.0;  // (sc, tc) / |ma|
  if (face == 0u) return vec3(1.0, -c.y, -c.x);
  if (face == 1u) return vec3(-1.0, -c.y, c.x);
  if (face == 2u) return vec3(c.x, 1.0, c.y);
  if (face == 3u) return vec3(c.x, -1.0, -c.y);
  if (face == 4u) return vec3(c.x, -c.y, 1.0);
  return vec3(-c.x, -c.y, -1.0);
}
#endif
