#version 460
// Objects (opaque, metal, mirror, glass, transparent; see object_shading.glsl).
// One pipeline per (material kind, alpha handling) present in the scene.
#extension GL_GOOGLE_include_directive : require
#ifdef SNELL_MULTIVIEW
#extension GL_EXT_multiview : require
#endif
#include "shared/frame.h"
#include "shared/object.h"
#include "view_block.glsl"
#include "common.glsl"
layout(std140, binding = 0) uniform Frame { FrameUniforms frame; };
layout(std430, binding = SNELL_OBJECTS_BINDING) readonly buffer Objects { ObjectGpu objects[]; };
layout(std140, binding = SNELL_IBL_BINDING) uniform Ibl { IblUniforms ibl; };
layout(binding = 1) uniform samplerCube env_cube;     // the environment (mirrors, glass)
layout(binding = 4) uniform sampler2D env_map;        // environment.parameterization's map (unread for the cube)
layout(binding = 7) uniform samplerCube prefiltered;  // GGX-prefiltered environment, mip = roughness * (mips - 1)
layout(binding = 8) uniform sampler2D brdf_lut;       // split sum (A, B): u = n.v, v = roughness
// The draw's textures, pushed per draw (an array indexed per object crashed
// lavapipe's shader compiler, LLVM 15 EarlyCSE); white where the draw has none.
layout(binding = SNELL_TEXTURES_BINDING) uniform sampler2D base_color_tex;
layout(binding = SNELL_METAL_ROUGH_BINDING) uniform sampler2D metal_rough_tex;
layout(binding = SNELL_NORMAL_MAP_BINDING) uniform sampler2D normal_tex;
layout(binding = SNELL_OCCLUSION_BINDING) uniform sampler2D occlusion_tex;
layout(binding = SNELL_EMISSIVE_BINDING) uniform sampler2D emissive_tex;
#include "environment.glsl"
#include "env_param.glsl"
#include "view_point.glsl"
#include "object_shading.glsl"

// techniques.fresnel for metals: 0 Schlick with the seed's R0, 1 exact (complex index), 2 cg (Schlick's form).
layout(constant_id = 0) const int kFresnel = 0;
layout(constant_id = 1) const int kEnvParam = 0;
// The material kind (SNELL_MAT_*) this pipeline draws: one pipeline per kind
// present, so no pixel pays for another kind's branch.
layout(constant_id = 2) const int kKind = SNELL_MAT_OPAQUE;
// SNELL_ALPHA_*: opaque, mask (discard), coverage (the pipeline's alpha to coverage), blend, additive.
layout(constant_id = 3) const int kAlpha = SNELL_ALPHA_OPAQUE;

// What the pass writes (SNELL_OUTPUT_*, object.h):
// - radiance: the shaded colour;
// - water_refraction: the light as it reaches the water surface, absorbed on
//   its way through the water, with the water body's own light over the rest
//   of what the object covers, premultiplied, the coverage in alpha (the end
//   of main);
// - glass_back: the back faces' outward normal and their distance from the camera;
// - glass_front: the same of the front faces (rough glass under screen
//   refraction, which blurs only what lies behind it: glass_backdrop.frag).
layout(constant_id = 4) const int kOutput = SNELL_OUTPUT_RADIANCE;
// techniques.refraction double: glass refracts again at the back face from glass_back.
layout(constant_id = 5) const bool kDoubleRefraction = false;
layout(binding = SNELL_GLASS_BACK_BINDING) uniform sampler2D glass_back;
// Objects with a dynamic cube map (kind.y = 1, engine/render/dynamic_cubes.hpp)
// find it bound where the environment (binding 1) and the prefiltered
// environment (binding 7) are: the scene around them at the scene's
// intensity, sky and sun included, with box-filtered mips down to 1x1,
// looked up at the pixel's footprint. Only the camera's passes.
layout(constant_id = 6) const bool kDynamicCubes = false;
// techniques.fresnel cg's clamp(bias + scale (1 - cos)^power), for glass.
layout(constant_id = 7) const float kCgBias = 0.02;
layout(constant_id = 8) const float kCgScale = 0.98;
layout(constant_id = 9) const float kCgPower = 5.0;
// techniques.screen_refraction (objects_glass): the refracted ray is followed
// through the frame as it stood before the glass (the backdrop: rgb radiance,
// a the scene depth drawn there, reversed Z, 0 = nothing).
layout(constant_id = 10) const bool kScreenRefraction = false;
layout(binding = SNELL_BACKDROP_BINDING) uniform sampler2D backdrop;
// Rough glass looks through the backdrop blurred by its lobe
// (passes/glass_backdrop_pass.hpp): what was drawn, premultiplied by its
// coverage w, and (w d, w) with d its distance from the camera, box-filtered
// down to 1x1.
layout(constant_id = 14) const bool kBlurredBackdrop = false;  // the scene has rough glass (ObjectsPass::Options)
layout(binding = SNELL_BACKDROP_BLUR_BINDING) uniform sampler2D backdrop_blur;
layout(binding = SNELL_BACKDROP_DISTANCE_BINDING) uniform sampler2D backdrop_distance;
// Planar mirrors (ObjectsModule::add_mirror_views): a mirror with kind.w = 1
// shows its mirror_view at this pixel, the other objects as the mirrored
// camera saw them, premultiplied with their coverage in alpha; the
// environment behind them. Only the camera's passes.
layout(constant_id = 11) const bool kPlanarMirrors = false;
layout(binding = SNELL_MIRROR_VIEW_BINDING) uniform sampler2D mirror_view;
// A rough one's view is a mip chain blurred from it, with the distances it
// shows beside it (passes/mirror_blur_pass.hpp): rg = (w d, w) box-filtered,
// so rg / g at a level is the mean distance beyond the mirror of what was
// drawn in that texel (g = 0: only the environment).
layout(binding = SNELL_MIRROR_DISTANCE_BINDING) uniform sampler2D mirror_distance;
layout(constant_id = 15) const bool kRoughMirrors = false;  // the scene has a rough planar mirror (ObjectsPass::Options)
// environment.fog_density (the camera's passes): what is drawn at distance d
// keeps T = exp(-density d) of its light and gains (1 - T) of the fog's
// (FrameUniforms::sky_fog); additive light is only attenuated.
layout(constant_id = 12) const bool kFog = false;
// techniques.screen_refraction_steps: the fixed-point steps along a refracted ray.
layout(constant_id = 13) const int kScreenSteps = 3;

// Glass's reflectance at cos_v = n.v, from outside per techniques.fresnel
// (Schlick with F0 = ((n - 1) / (n + 1))^2, exact, or cg); from inside
// always exact, which has total internal reflection.
float glass_fresnel(float cos_v, float ior, bool inside) {
  if (inside) return fresnel_exact(cos_v, ior);
  if (kFresnel == 2) return clamp(kCgBias + kCgScale * pow(1.0 - cos_v, kCgPower), 0.0, 1.0);
  if (kFresnel == 0) {
    const float r = (ior - 1.0) / (ior + 1.0);
    return fresnel_schlick(cos_v, r * r);
  }
  return fresnel_exact(cos_v, 1.0 / ior);
}
layout(location = 0) in vec3 world_pos;
layout(location = 1) in vec3 world_normal;
layout(location = 2) in vec2 uv;
layout(location = 3) flat in int object;
layout(location = 4) in vec4 vertex_color;
layout(location = 5) in vec4 world_tangent;
layout(location = 6) in float inner;  // d_N
layout(location = 0) out vec4 radiance;

bool own_cube(ObjectGpu o) { return kDynamicCubes && o.kind.y == 1; }

// The level of the object's own cube a lookup along d takes: the pixel's
// footprint, but no coarser than 32^2 texels a face. At an object's outline
// the derivatives come from helper pixels off the object, and unclamped they
// pick the 1x1 level there (RMSE against the tracer 0.030, clamped 0.013).
float own_cube_lod(samplerCube c, vec3 d) {
  return min(textureQueryLod(c, d).x, max(float(textureQueryLevels(c)) - 6.0, 0.0));
}

// A rough planar mirror (alpha = roughness^2): its view blurred over the
// GGX lobe's footprint. The lobe spreads the mirrored ray by about
// kLobeSpread alpha radians, so what lies d beyond the mirror is blurred over
// kLobeSpread alpha d / (eye + d) of the mirrored view's field (eye: the
// camera's distance to the mirror), and the view is looked up at the level
// whose texels span that (pixel: the radians one pixel spans here). d is the
// distance the view drew at this pixel, or where it drew nothing (the
// environment), the mean distance of what it drew within the widest
// footprint such a lobe can have, refined once. So what touches the mirror
// stays sharp and what is far from it blurs (contact hardening). The lookup
// follows the lobe's dominant direction (Lagarde and de Rousiers, "Moving
// Frostbite to PBR", 2014, eq. 55: towards the normal as the roughness
// grows): the point d along it, seen through the mirror. kLobeSpread is
// calibrated against a quadrature of the GGX lobe
// (tests/render/rough_mirror_gpu_test.cpp).
const float kLobeSpread = 2.0;
// The level of a blurred chain (a mirror's view, the glass's backdrop) whose
// texels span a lobe `spread` radians wide at what lies d beyond a surface
// eye from the camera, pixel the radians one pixel spans there.
float blur_level(float spread, float eye, float d, float pixel) {
  return log2(max(spread * d / (max(eye + d, 1e-4) * pixel), 1.0));  // a camera on the surface: no 0 / 0
}
vec4 rough_mirror_view(float alpha, float pixel, vec3 n, vec3 r) {
  const float spread = kLobeSpread * alpha;
  const vec2 uv = gl_FragCoord.xy * view.viewport.zw;
  const float eye = length(view.camera_pos.xyz - world_pos);
  const vec2 here = texelFetch(mirror_distance, ivec2(gl_FragCoord.xy), 0).rg;
  float d = here.g > 0.5 ? here.r / here.g : 0.0;
  if (here.g <= 0.5) {
    float level = log2(max(spread / pixel, 1.0));
    for (int i = 0; i < 2; ++i) {
      const vec2 wd = textureLod(mirror_distance, uv, level).rg;
      if (wd.g <= 1e-4) break;  // nothing drawn in the footprint: nothing to blur
      d = wd.r / wd.g;
      level = blur_level(spread, eye, d, pixel);
    }
  }
  const float s = 1.0 - alpha;
  const vec3 dominant = normalize(mix(n, r, s * (sqrt(s) + alpha)));
  const vec4 clip = view.view_proj * vec4(world_pos + d * reflect(dominant, n), 1.0);  // unfolded through the mirror
  const vec2 at = clip.w > 0.0 ? clip.xy / clip.w * 0.5 + 0.5 : uv;
  return textureLod(mirror_view, at, blur_level(spread, eye, d, pixel));
}

// Glass: this pixel's roughness (set in main); 0 = sharp.
float g_rough = 0.0;
// The radians one pixel spans here (set in main where a rough lookup needs it).
float g_pixel = 1e-5;


// The light arriving along a unit direction: the object's own cube map, or
// the environment and the sun's disk. Rough glass (g_rough > 0) sees the
// prefiltered environment at its roughness's level instead (frosted; the
// sun's disk spread by it is left out), or its own cube's mips.
vec3 seen_along(vec3 d, bool own) {
  if (g_rough > 0.0) {
    if (own) return textureLod(prefiltered, d, max(own_cube_lod(prefiltered, d), g_rough * float(textureQueryLevels(prefiltered) - 1))).rgb;
    return textureLod(prefiltered, d, g_rough * (ibl.params.x - 1.0)).rgb * frame.env.x;
  }
  // The environment cube has one level; the object's own cube is filtered
  // over the pixel's footprint (the mips), or it aliases where a curved
  // surface squeezes many texels into a pixel.
  if (own) return textureLod(env_cube, d, own_cube_lod(env_cube, d)).rgb;
  return textureLod(env_cube, d, 0.0).rgb * frame.env.x + sun_disk(d);
}

// The same along a mirror direction, from environment.parameterization's map.
vec3 mirrored(vec3 dir, bool own) {
  if (kEnvParam == 0 || own || g_rough > 0.0) return seen_along(dir, own);
  return textureLod(env_map, env_param_uv(kEnvParam, normalize(dir)), 0.0).rgb * frame.env.x + sun_disk(dir);
}

// The world point drawn at backdrop texel c, or none (w = 0) where only the environment is.
vec4 backdrop_point(ivec2 c, out vec3 rgb) {
  const vec4 b = texelFetch(backdrop, c, 0);
  rgb = b.rgb;
  if (b.a <= 0.0) return vec4(0.0);
  return vec4(view_point(view, vec2(c) + 0.5, b.a), b.a);
}

// Rough glass under techniques.screen_refraction: the light arriving at p
// along d through the backdrop blurred by the lobe. The lobe is the one the
// environment is prefiltered with at this roughness (env_prefilter.comp),
// about kPrefilterSpread alpha radians wide, so that an object behind the
// glass blurs as the sky behind it does: blur_level's level, looked up where
// p + t d projects, and the prefiltered environment fills what the blurred
// backdrop does not cover. t: where the ray met the backdrop (arriving), or
// 0 where it met nothing drawn; then the mean distance of what was drawn
// within the widest footprint such a lobe can have, refined once, around
// where the ray's direction vanishes. kPrefilterSpread is calibrated against
// a quadrature of that lobe (tests/render/frosted_glass_gpu_test.cpp).
const float kPrefilterSpread = 4.0;
vec3 blurred_behind(vec3 p, vec3 d, bool own, float t) {
  const float spread = kPrefilterSpread * g_rough * g_rough, eye = length(view.camera_pos.xyz - p);
  vec2 uv = vec2(-1.0);
  if (t <= 0.0) {
    const vec4 far = view.view_proj * vec4(d, 0.0);
    if (far.w > 0.0) {
      uv = far.xy / far.w * 0.5 + 0.5;
      float level = log2(max(spread / g_pixel, 1.0));
      for (int i = 0; i < 2; ++i) {
        const vec2 wd = textureLod(backdrop_distance, uv, level).rg;
        if (wd.g <= 1e-4) break;  // nothing drawn in the footprint
        t = max(wd.r / wd.g - eye, 0.0);
        level = blur_level(spread, eye, t, g_pixel);
      }
    }
  }
  if (t > 0.0) {
    const vec4 clip = view.view_proj * vec4(p + t * d, 1.0);
    if (clip.w > 0.0) uv = clip.xy / clip.w * 0.5 + 0.5;
  }
  const vec3 env = seen_along(d, own);
  if (uv.x < 0.0) return env;  // the direction leaves the screen: only the environment
  const vec4 local = textureLod(backdrop_blur, uv, blur_level(spread, eye, t, g_pixel));
  return local.rgb + (1.0 - local.a) * env;
}

// The light arriving at p along the unit direction d, p a point of the glass
// (this pixel's surface point, or where the ray leaves the glass): with
// kScreenRefraction what the backdrop shows where the ray meets it, else the
// environment (seen_along). The ray is followed by fixed-point iteration:
// guess how far along it the backdrop lies (t; the first guess what is
// behind this pixel), project that point, and take the projection of the
// point drawn there onto the ray as the next guess, `steps` times. A point
// that lies in front of the glass (nearer the camera than this pixel's
// glass, or behind p along d) is an occluder, not what the ray meets: it is
// rejected, and so are rays that leave the screen or reach the environment,
// which then give the environment itself. So an object in front of the glass
// never appears in it. t: in, a guess (<= 0: none); out, the distance whose
// projection gave the result (0: the environment). With dispersion the middle
// channel iterates and the others look once from its t, so that channels
// with one index are the same lookup (dispersion 0 and a dispersion too small
// to change an index render alike).
vec3 arriving(vec3 p, vec3 d, bool own, inout float t, int steps) {
  // Rough glass without the blurred backdrop: the prefiltered environment alone.
  if (!kScreenRefraction || (!kBlurredBackdrop && g_rough > 0.0)) return seen_along(d, own);
  vec3 seen;
  if (t <= 0.0) {
    const vec4 here = backdrop_point(ivec2(gl_FragCoord.xy), seen);
    t = here.w > 0.0 ? max(dot(here.xyz - p, d), 0.0) : length(view.camera_pos.xyz - world_pos);
  }
  for (int i = 0; i < steps; ++i) {
    const vec4 clip = view.view_proj * vec4(p + t * d, 1.0);
    const vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
    if (clip.w <= 0.0 || any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0)))) break;
    const vec4 s = backdrop_point(ivec2(uv * view.viewport.xy), seen);
    // Reversed Z: a larger depth is nearer the camera than this pixel's glass.
    if (s.w <= 0.0 || s.w > gl_FragCoord.z || dot(s.xyz - p, d) <= 0.0) break;
    if (i == steps - 1) return kBlurredBackdrop && g_rough > 0.0 ? blurred_behind(p, d, own, t) : seen;  // t stays the distance that found it
    t = dot(s.xyz - p, d);
  }
  t = 0.0;
  return kBlurredBackdrop && g_rough > 0.0 ? blurred_behind(p, d, own, 0.0) : seen_along(d, own);
}
vec3 arriving(vec3 p, vec3 d, bool own) {
  float t = 0.0;
  return arriving(p, d, own, t, kScreenSteps);
}

// Glass, techniques.refraction single: refracted once at the surface (from
// outside, or out of it when `inside`), the environment looked up along the
// refracted ray, one index per channel with dispersion, attenuated by the
// volume's optical depth. A thin wall (glass.w < 0) lets light through
// unbent; past the critical angle the light reflects instead.
vec3 refracted_once(ObjectGpu o, vec3 n, vec3 v, vec3 r, bool inside) {
  const bool own = own_cube(o);
  if (o.glass.w < 0.0) return arriving(world_pos, -v, own);
  const vec3 absorb = exp(-o.glass.rgb * o.ior_k.w);  // over the material's thickness
  const float ior = o.ior_n.w, s = o.glass.w;
  if (s == 0.0) {
    vec3 t = refract_stable(-v, n, inside ? ior : 1.0 / ior);
    return (dot(t, t) > 0.0 ? arriving(world_pos, t, own) : seen_along(r, own)) * absorb;
  }
  const vec3 iors = vec3(ior - s, ior, ior + s);
  vec3 c;
  float along = 0.0;  // the middle channel's, first: the others step once from it
  for (int j = 0; j < 3; ++j) {
    const int k = (j + 1) % 3;
    vec3 t = refract_stable(-v, n, inside ? iors[k] : 1.0 / iors[k]);
    float tk = along;
    // Where the middle channel's ray reached the environment, the others' do.
    const bool look = dot(t, t) > 0.0 && (j == 0 || along > 0.0);
    c[k] = (look ? arriving(world_pos, t, own, tk, j == 0 ? kScreenSteps : 1) : seen_along(dot(t, t) > 0.0 ? t : r, own))[k];
    if (j == 0) along = tk;
  }
  return c * absorb;
}

// Glass, techniques.refraction double (Wyman 2005): refracted at the front
// face, the exit point estimated along the refracted ray at
//   d = (theta_t / theta_i) d_V + (1 - theta_t / theta_i) d_N,
// d_V the distance to the back faces at this pixel (glass_back), d_N the
// vertex's through the object along its normal; the back face's normal
// looked up where that point projects, refracted out (or, past the critical
// angle, reflected back: total internal reflection), and the environment
// looked up there, per channel with dispersion, absorbed over d.
vec3 refracted_twice(ObjectGpu o, vec3 n, vec3 v, vec3 r) {
  const float ior = o.ior_n.w, s = o.glass.w;
  const bool own = own_cube(o);
  if (s < 0.0) return arriving(world_pos, -v, own);  // thin wall
  const vec4 here = texelFetch(glass_back, ivec2(gl_FragCoord.xy), 0);
  const float d_v = here.a > 0.0 ? max(here.a - length(view.camera_pos.xyz - world_pos), 0.0) : inner;
  const float cos_i = clamp(dot(n, v), 0.0, 1.0), theta_i = acos(cos_i);
  vec3 c;
  const int channels = s == 0.0 ? 1 : 3;
  float along = 0.0;  // the middle channel's, first: the others step once from it
  for (int j = 0; j < channels; ++j) {
    const int k = (j + 1) % 3;
    const float nk = ior + float(k - 1) * s * float(channels == 3 ? 1 : 0);
    const vec3 t1 = refract_stable(-v, n, 1.0 / nk);  // into the denser glass: always refracts
    const float theta_t = acos(clamp(-dot(n, t1), 0.0, 1.0));
    const float ratio = theta_i > 1e-4 ? theta_t / theta_i : 1.0 / nk;
    const float d = ratio * d_v + (1.0 - ratio) * inner;
    const vec4 clip = view.view_proj * vec4(world_pos + d * t1, 1.0);
    const vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
    vec4 back = vec4(0.0);
    if (clip.w > 0.0 && all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0))))
      back = textureLod(glass_back, uv, 0.0);
    const vec3 n2 = back.a > 0.0 && dot(back.xyz, back.xyz) > 1e-12 ? normalize(back.xyz) : t1;  // none: leave unbent
    const vec3 t2 = refract_stable(t1, -n2, nk);
    const bool tir = dot(t2, t2) == 0.0;
    const vec3 out_dir = tir ? reflect(t1, -n2) : t2;
    const float w2 = tir ? 1.0 : 1.0 - fresnel_exact(clamp(dot(n2, t1), 0.0, 1.0), nk);
    const vec3 exit = world_pos + d * t1;
    float tk = along;
    const bool look = !tir && (j == 0 || along > 0.0);  // as in refracted_once
    const vec3 l = (look ? arriving(exit, normalize(out_dir), own, tk, j == 0 ? kScreenSteps : 1) : seen_along(normalize(out_dir), own)) *
                   w2 * exp(-o.glass.rgb * d);
    if (j == 0) along = tk;
    if (channels == 1) return l;
    c[k] = l[k];
  }
  return c;
}

void main() {
  const ObjectGpu o = objects[object];
  if (kOutput == SNELL_OUTPUT_BACK_FACES || kOutput == SNELL_OUTPUT_FRONT_FACES) {  // glass_back culls front faces
    radiance = vec4(normalize(world_normal), length(view.camera_pos.xyz - world_pos));
    return;
  }
  const vec3 v = normalize(view.camera_pos.xyz - world_pos);
  // The radians a pixel spans here (a rough planar mirror's or rough glass's
  // blur; derivatives outside any branch).
  const float pixel_angle = (kRoughMirrors && kKind == SNELL_MAT_MIRROR) || (kBlurredBackdrop && kKind == SNELL_MAT_GLASS)
                                ? max(max(length(dFdx(v)), length(dFdy(v))), 1e-5)
                                : 1e-5;
  g_pixel = pixel_angle;
  vec3 n = normalize(world_normal);
  const bool back = dot(n, v) < 0.0;  // a plane seen from below: its other side
  if (back) n = -n;
  const vec2 tuv = vec2(dot(o.uv_xform[0].xyz, vec3(uv, 1.0)), dot(o.uv_xform[1].xyz, vec3(uv, 1.0)));
  if (o.maps.y > 0.5) {  // normal map, tangent space (glTF: +Y up in the image)
    const vec3 t = normalize(world_tangent.xyz - n * dot(n, world_tangent.xyz));
    const vec3 b = cross(normalize(world_normal), t) * world_tangent.w * (back ? -1.0 : 1.0);
    vec3 tn = texture(normal_tex, tuv).xyz * 2.0 - 1.0;
    tn.xy *= o.emissive.w;
    const vec3 mapped = t * tn.x + b * tn.y + n * tn.z;
    if (dot(mapped, mapped) > 1e-12) n = normalize(mapped);
  }
  const float nv = clamp(dot(n, v), 1e-4, 1.0);
  const vec3 r = reflect(-v, n);
  const int kind = kKind;
  vec3 albedo = o.base_color.rgb * vertex_color.rgb;
  float alpha = o.base_color.a * vertex_color.a;
  if (o.texture.x > 1.5) {  // image
    const vec4 t = texture(base_color_tex, tuv);
    albedo *= t.rgb;
    alpha *= t.a;
  } else if (o.texture.x > 0.5) {  // checker
    const ivec2 c = ivec2(floor(uv * o.texture.y));
    albedo *= ((c.x + c.y) & 1) == 0 ? 1.0 : 0.25;
  }
  if (kAlpha == SNELL_ALPHA_MASK && alpha < o.texture.w) discard;
  float roughness = o.f0.w, metallic_map = 1.0;
  if (o.maps.x > 0.5) {  // glTF metal-rough: G roughness, B metallic
    const vec4 t = texture(metal_rough_tex, tuv);
    roughness *= t.g;
    metallic_map = t.b;
  }
  const float a = max(roughness * roughness, 2e-3);
  // Opaque (glTF metal-rough): the reflectance from this pixel's albedo and metalness.
  const float metal_opaque = o.ior_k.w * metallic_map;
  const vec3 f0_here = kind == SNELL_MAT_OPAQUE || kind == SNELL_MAT_TRANSPARENT ? mix(vec3(0.04), albedo, metal_opaque) : o.f0.rgb;
  const float ao = o.maps.z > 0.0 ? 1.0 + o.maps.z * (texture(occlusion_tex, tuv).r - 1.0) : 1.0;
  // The reflectance at this view angle.
  vec3 f;
  if (kind == SNELL_MAT_METAL && kFresnel == 1)
    f = vec3(fresnel_conductor(nv, o.ior_n.r, o.ior_k.r), fresnel_conductor(nv, o.ior_n.g, o.ior_k.g),
             fresnel_conductor(nv, o.ior_n.b, o.ior_k.b));
  else if (kind == SNELL_MAT_MIRROR)
    f = vec3(1.0);
  else if (kind == SNELL_MAT_GLASS)
    f = vec3(glass_fresnel(nv, o.ior_n.w, back));  // out of the glass when seen from inside
  else
    f = schlick3(nv, f0_here);

  vec3 color;
  // A rough mirror is a metal of reflectance 1 (the prefiltered environment
  // and the sun's GGX lobe), and a rough planar mirror shows its blurred view over them.
  if ((kind == SNELL_MAT_MIRROR && roughness == 0.0) || kind == SNELL_MAT_GLASS) {
    if (kind == SNELL_MAT_GLASS) g_rough = roughness;
    // Sharp: the environment itself along r, and the sun's disk in it.
    color = f * mirrored(r, own_cube(o));
    if (kPlanarMirrors && o.kind.w == 1) {  // the seed's composite: local.rgb + (1 - local.a) env
      const vec4 local = texelFetch(mirror_view, ivec2(gl_FragCoord.xy), 0);
      color = f * local.rgb + (1.0 - local.a) * color;
    }
    if (kind == SNELL_MAT_GLASS)
      color += (1.0 - f) * o.texture.z *
               (kDoubleRefraction && !back ? refracted_twice(o, n, v, r) : refracted_once(o, n, v, r, back));
  } else {
    const float mips = ibl.params.x;
    // A metal's own cube map: its box-filtered mips, the level from the
    // roughness (roughness 1: the face's mean) or the pixel's footprint,
    // whichever is blurrier; an approximation of the GGX prefiltering that
    // the environment's cube has.
    const bool own = own_cube(o);
    const float own_lod = max(own_cube_lod(prefiltered, r), roughness * float(textureQueryLevels(prefiltered) - 1));
    vec3 spec_env = textureLod(prefiltered, r, own ? own_lod : roughness * (mips - 1.0)).rgb * (own ? 1.0 : frame.env.x);
    // A rough planar mirror: its blurred view over the environment, the seed's
    // composite local.rgb + (1 - local.a) env inside the lobe's split sum.
    float sun_seen = 1.0;
    if (kRoughMirrors && kind == SNELL_MAT_MIRROR && o.kind.w == 1) {
      const vec4 local = rough_mirror_view(roughness * roughness, pixel_angle, n, r);
      spec_env = local.rgb + (1.0 - local.a) * spec_env;
      sun_seen = 1.0 - local.a;
    }
    const vec2 ab = textureLod(brdf_lut, vec2(nv, roughness), 0.0).rg;
    // Split sum: the Schlick weights A, B scale F0; the exact conductor uses F(n.v) instead.
    const vec3 spec_weight = (kind == SNELL_MAT_METAL && kFresnel == 1) ? f * (ab.x + ab.y) : f0_here * ab.x + ab.y;
    const float metallic = kind == SNELL_MAT_METAL || kind == SNELL_MAT_MIRROR ? 1.0 : metal_opaque;
    const vec3 diffuse = albedo * (1.0 - metallic) * (1.0 - f) * sh_irradiance(n) * frame.env.x / PI;
    color = ao * (spec_weight * spec_env + diffuse);
    // The sun: GGX with Smith visibility, carrying the disk's irradiance.
    const vec3 l = frame.sun_dir.xyz;
    const float nl = dot(n, l);
    if (nl > 0.0) {
      const vec3 h = normalize(l + v);
      const float solid_angle = 2.0 * PI * (1.0 - frame.sun_color.w);
      const vec3 e_sun = frame.sun_color.rgb * frame.sun_dir.w * solid_angle * nl;
      const float aa = max(a, 0.02);  // the disk is not a point: no lobe narrower than it
      const vec3 fs = schlick3(clamp(dot(v, h), 0.0, 1.0), kind == SNELL_MAT_METAL && kFresnel == 1 ? f : f0_here);
      color += e_sun * sun_seen * (fs * ggx_d(clamp(dot(n, h), 0.0, 1.0), aa) * smith_visibility(nl, nv, aa) +
                                   albedo * (1.0 - metallic) / PI);
    }
  }
  color += o.emissive.rgb * (o.maps.w > 0.5 ? texture(emissive_tex, tuv).rgb : vec3(1.0));
  if (kFog) {
    const float t = exp(-frame.sky_fog.w * length(view.camera_pos.xyz - world_pos));
    color = kAlpha == SNELL_ALPHA_ADDITIVE ? color * t : mix(frame.sky_fog.rgb, color, t);
  }
  if (kAlpha == SNELL_ALPHA_BLEND) radiance = vec4(color * alpha, alpha);         // premultiplied over
  else if (kAlpha == SNELL_ALPHA_ADDITIVE) radiance = vec4(color * alpha, 0.0);   // adds, covers nothing
  else if (kAlpha == SNELL_ALPHA_COVERAGE) radiance = vec4(color, alpha);         // alpha -> sample mask
  else radiance = vec4(color, 1.0);
  if (kOutput == SNELL_OUTPUT_UNDER_WATER) {
    // water_refraction: the light as it reaches the surface. It crossed the
    // water from the plane down to here along the camera's ray and, as the
    // sun's and sky's light, its depth on the way down: it keeps
    // T = exp(-absorption d), and the water body's own light fills the rest
    // of what it covers (refr = obj T + body (1 - T), the seed's refr).
    // Premultiplied with the coverage in alpha, so a blended layer composites
    // over what is behind it as in air.
    const vec3 cam = view.camera_pos.xyz;
    const float len = length(cam - world_pos);
    const float in_air = cam.y > world_pos.y ? clamp((cam.y - frame.water.x) / (cam.y - world_pos.y), 0.0, 1.0) : 0.0;
    const float d = len * (1.0 - in_air) + max(frame.water.x - world_pos.y, 0.0);
    const vec3 t = exp(-frame.water_absorption.rgb * d);
    radiance = vec4(t * radiance.rgb + radiance.a * (1.0 - t) * frame.water_color.rgb, radiance.a);
  }
}
