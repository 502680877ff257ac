#version 460
// MajorantWalk: per ray of volume pc.volume, the optical depth the DDA accumulates over its segments and the
// number of segments; and the t where majorantAdvance puts a tentative collision for optical depth tau (then for
// a second tau from there), to compare against the CPU integral of the majorant.
#include "volume/MajorantDDA.glsl"

layout(local_size_x = 64) in;
struct RayIn { vec4 o; vec4 d; };  // o.w = tMin, d.w = tMax
layout(set = 0, binding = 0, std430) readonly buffer Rays { RayIn rays[]; } gRays;
layout(set = 0, binding = 1, std430) readonly buffer Taus { vec2 taus[]; } gTaus;
layout(set = 0, binding = 2, std430) writeonly buffer Out { vec4 values[]; } gOut;  // tau, segments, t1, t2
layout(push_constant) uniform Push { uint count; uint volume; } pc;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    Ray r = makeRay(gRays.rays[i].o.xyz, gRays.rays[i].d.xyz, gRays.rays[i].o.w, gRays.rays[i].d.w);
    // Sum of mu_bar dt over the segments.
    MajorantDDA it = majorantDDABegin(pc.volume, r);
    float total = 0.0, t0, t1, mu;
    uint segments = 0u;
    while (majorantNextSegment(it, t0, t1, mu)) {
        total += mu * (t1 - t0);
        segments++;
    }
    // Two successive tentative collisions (-1 when the ray escapes first).
    it = majorantDDABegin(pc.volume, r);
    float tau = gTaus.taus[i].x, tA = -1.0, tB = -1.0, mu_bar;
    if (majorantAdvance(it, tau, tA, mu_bar)) {
        tau = gTaus.taus[i].y;
        if (!majorantAdvance(it, tau, tB, mu_bar)) tB = -1.0;
    } else {
        tA = -1.0;
    }
    gOut.values[i] = vec4(total, float(segments), tA, tB);
}
