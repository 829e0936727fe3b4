#version 460
// glass_backdrop: the frame as it stands before the glass is drawn, for the
// glass to refract (object.frag, kScreenRefraction): rgb the radiance, a the
// scene depth (reversed Z; 0 where nothing was drawn: the environment). The
// glass turns depth into a point only where its rays look (half this pass's
// cost when done here for every pixel).
layout(binding = 0) uniform sampler2D hdr;
layout(binding = 1) uniform sampler2D depth;  // reversed Z: 0 = nothing drawn

layout(location = 0) out vec4 backdrop;

void main() {
  const ivec2 p = ivec2(gl_FragCoord.xy);
  backdrop = vec4(texelFetch(hdr, p, 0).rgb, texelFetch(depth, p, 0).r);
}
