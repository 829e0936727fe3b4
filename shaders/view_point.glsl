// The world point a view drew at a pixel: its centre `pixel` (in pixels,
// as gl_FragCoord.xy) and the depth z there (reversed Z, > 0), unprojected by
// the view's inverse view-projection. Needs shared/view.h's ViewUniforms.
#ifndef SNELL_VIEW_POINT_GLSL
#define SNELL_VIEW_POINT_GLSL

vec3 view_point(ViewUniforms v, vec2 pixel, float z) {
  const vec4 w = v.inv_view_proj * vec4(pixel * v.viewport.zw * 2.0 - 1.0, z, 1.0);
  return w.xyz / w.w;
}

#endif
