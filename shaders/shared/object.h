// ObjectGpu: one scene object as its passes read it (binding 6, std430, one
// entry per object, indexed by the draw's instance): its transform and its
// material. IblUniforms: the environment's lighting for objects (binding 9).
// Written by the host (engine/objects/material_params.cpp, engine/render/objects_module.cpp).
#ifndef SNELL_OBJECT_H
#define SNELL_OBJECT_H
#include "glsl_cpp.h"

#ifdef __cplusplus
namespace snell::gpu {
#endif

#define SNELL_OBJECTS_BINDING 6
#define SNELL_IBL_BINDING 9
// A draw's five textures (glTF's), bindings 10..14, pushed per draw:
#define SNELL_TEXTURES_BINDING 10  // base colour (sRGB) + alpha
#define SNELL_METAL_ROUGH_BINDING 11  // G roughness, B metallic (linear)
#define SNELL_NORMAL_MAP_BINDING 12   // tangent-space normal (linear)
#define SNELL_OCCLUSION_BINDING 13    // R ambient occlusion (linear)
#define SNELL_EMISSIVE_BINDING 14     // emissive colour (sRGB)
#define SNELL_MAX_TEXTURES 64  // texture images per scene

// ObjectGpu.texture.x
#define SNELL_TEX_NONE 0
#define SNELL_TEX_CHECKER 1
#define SNELL_TEX_IMAGE 2

// How a pipeline treats alpha (a specialization constant of the object passes)
#define SNELL_ALPHA_OPAQUE 0    // ignored
#define SNELL_ALPHA_MASK 1      // cut below the cutoff
#define SNELL_ALPHA_COVERAGE 2  // alpha to coverage (MSAA)
#define SNELL_ALPHA_BLEND 3     // premultiplied "over", after the opaque geometry
#define SNELL_ALPHA_ADDITIVE 4  // added, after the opaque geometry

// What an objects pass writes (its fragment shader's kOutput).
#define SNELL_OUTPUT_RADIANCE 0    // the shaded colour
#define SNELL_OUTPUT_UNDER_WATER 1  // the light reaching the water surface, premultiplied, coverage in alpha (water_refraction)
#define SNELL_OUTPUT_BACK_FACES 2  // outward normal and distance of back faces (glass_back)
#define SNELL_OUTPUT_FRONT_FACES 3  // the same of front faces (glass_front: where rough glass is, for its blur)
#define SNELL_GLASS_BACK_BINDING 15
#define SNELL_MIRROR_VIEW_BINDING 17  // a planar mirror's view (mirror_view: premultiplied, alpha the coverage)
#define SNELL_MIRROR_DISTANCE_BINDING 18  // a rough planar mirror's distance chain (passes/mirror_blur_pass.hpp)
#define SNELL_BACKDROP_BINDING 16  // objects_glass: the frame behind the glass (rgb) and its depth (a; 0 = none)
#define SNELL_BACKDROP_BLUR_BINDING 19      // objects_glass, rough glass: the backdrop's blurred chain
#define SNELL_BACKDROP_DISTANCE_BINDING 20  // and its distance chain (passes/glass_backdrop_pass.hpp)

// ObjectGpu.kind.x
#define SNELL_MAT_OPAQUE 0
#define SNELL_MAT_METAL 1
#define SNELL_MAT_MIRROR 2
#define SNELL_MAT_GLASS 3
#define SNELL_MAT_TRANSPARENT 4

struct ObjectGpu {
  mat4 model;         // object -> world
  mat4 normal_model;  // inverse transpose of model (its upper 3x3 is used)
  vec4 base_color;    // rgb: albedo (opaque) or tint (transparent); a: alpha
  vec4 f0;            // rgb: reflectance at normal incidence (Schlick); w: GGX perceptual roughness
  vec4 ior_n;         // rgb: n per channel (metals, exact conductor Fresnel); w: dielectric ior (glass)
  vec4 ior_k;         // rgb: k per channel; w: metallic (opaque), thickness in m (glass)
  vec4 texture;       // x: SNELL_TEX_*; y: checker squares across [0, 1]; z: transmission (glass); w: alpha cutoff
  ivec4 kind;         // x: SNELL_MAT_*; y: 1 = reflects its dynamic cube map (metal, mirror, glass); z: SNELL_ALPHA_*;
                      // w: 1 = a planar mirror that shows its mirror_view
  vec4 emissive;      // rgb: emitted radiance (glTF factor x strength); w: normal map scale
  vec4 maps;          // x: 1 = metal-rough texture, y: 1 = normal map, z: occlusion strength (0: none), w: 1 = emissive texture
  vec4 uv_xform[2];   // rows of the 2x3 texture transform (KHR_texture_transform): uv' = (dot(r0, (uv, 1)), dot(r1, (uv, 1)))
  vec4 glass;         // rgb: absorption per metre inside the volume (0: none); w: dispersion half-spread
                      // (n_R = ior - w, n_G = ior, n_B = ior + w), < 0 for a thin wall (thickness 0: no bending)
};

// Diffuse irradiance as 9 spherical-harmonic coefficients (Ramamoorthi &
// Hanrahan 2001), rgb each; the prefiltered cube's mip count.
struct IblUniforms {
  vec4 sh[9];    // rgb: coefficient of the irradiance E(n) (already convolved with the cosine lobe)
  vec4 params;   // x: prefiltered mip count, y: roughness of the last mip (1)
};

#ifdef __cplusplus
static_assert(sizeof(ObjectGpu) == 2 * 64 + 11 * 16, "std430 layout of ObjectGpu");
static_assert(sizeof(IblUniforms) == 10 * 16, "std140 layout of IblUniforms");
}
#endif
#endif
