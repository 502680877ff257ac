// gbuffer: what the w of GBuffer.posW says about a pixel (passes/GBuffer/GBuffer.comp writes it; the reuse passes
// read it). w >= 0: the distance to the surface the camera ray hits; on a miss one of the two codes below.
#ifndef GHOST_GBUFFER_GLSL
#define GHOST_GBUFFER_GLSL

// No surface and no medium on the camera ray: every path through the pixel's centre sees the environment alone,
// so its estimate has no variance there and Ghost ReSTIR's reuse passes leave its sample as it is.
const float kGBufferBackground = -1.0;
// No surface on the camera ray, but the pixel is not background: a medium (non-zero density) on a ray through its
// centre or a corner, or a surface on a corner's ray.
const float kGBufferMissNotBackground = -2.0;

bool gbufferIsBackground(float w) { return w == kGBufferBackground; }

#endif
