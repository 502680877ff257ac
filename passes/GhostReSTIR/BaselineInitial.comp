#version 460
// GhostReSTIR-Initial kernel, method baseline (Lin et al. 2021; docs/baseline-notes.md section 3): per pixel,
// pc.candidates distance samples along the domain's camera ray (restir/BaselineTarget.glsl), up to 4 from one
// traversal of the conservative level pc.starLevel (nearest), each with pdf sigma_t*(t) T*(t) (or, past the
// camera ray's end, the probability T*(end)), and one light sample each. At a volume vertex (its full-resolution
// density 0: no candidate) or a surface at the ray's end, emission vs in-scattering is chosen by RIS with
// probability r = lum(E) / (lum(E) + lum(S)), E the emission term and S the light term; a candidate at the ray's
// end without a surface is its emission (environment, quad light). Candidate weights w = p_hat / p with
//   p_hat = T* lum(E)  and  p = pdf_t r            (emission)
//   p_hat = T* lum(S)  and  p = pdf_t (1 - r)       (light; S includes 1 / pmf of the light choice)
// where S's shadow ray uses T~ on level pc.neeLevel at pc.neeStep voxels (the release's lighting options). After
// the weighted reservoir sampling over the candidates, p_hat is re-evaluated with the reuse stages' T~ (level
// pc.tildeLevel, pc.tildeStep) and wSum *= p_hat_new / p_hat_old, which leaves W unchanged.
#include "restir/BaselineTarget.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, std430) writeonly buffer Reservoirs { BaselineReservoir r[]; } gReservoirs;
// [0] pixels, [1] candidates, [2] non-finite candidates discarded, [3] samples the retargeting lost (T~ = 0),
// [4] walks truncated, [5 + b] pixels with a cut of limits.glsl reason bit b.
layout(set = 0, binding = 1, std430) buffer Stats { uint counters[5 + kCutCount]; } gStats;
layout(push_constant) uniform Push {
    uvec2 size;
    uint frame;
    uint seed;
    uint candidates;  // 1 .. 16
    uint starLevel;   // T* and distance sampling: conservative level
    uint neeLevel;    // candidates' shadow rays: T~ level
    float neeStep;    // and step in voxels of that level
    uint tildeLevel;  // reuse stages' T~ level
    float tildeStep;  // and step
} pc;

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    Ray cam = baselineCameraRay(p, pc.size, pc.frame, pc.seed, false);
    BaselineRayEnd end = baselineRayEnd(cam);
    Rng rng = rngSegment(pathStreamSalted(p, pc.frame, 1u, pc.seed, kSaltBaseline), 0u);
    BaselineTr neeTr = baselineTTilde(pc.neeLevel, pc.neeStep, kPyramidDensity);
    Ray toEnd = cam;
    toEnd.tMax = end.t;
    uint truncations = 0u, discarded = 0u;

    ReservoirStream s = ReservoirStream(0.0, 0.0);
    BaselineReservoir chosen = emptyBaselineReservoir();
    uint rounds = (pc.candidates + 3u) / 4u;
    for (uint round = 0u; round < rounds; ++round) {
        uint count = min(4u, pc.candidates - 4u * round);
        // Distance samples from one traversal of the conservative level (none without a volume: all pass).
        DistanceSamples d;
        d.t = vec4(end.t), d.pdf = vec4(1.0), d.T = vec4(1.0), d.count = count, d.escaped = 0xfu, d.truncated = false;
        if (gScene.volumeCount > 0u) d = approxSampleDistances(0u, toEnd, pc.starLevel, kPyramidConservative, count, rng);
        truncations += d.truncated ? 1u : 0u;
        for (uint k = 0u; k < count; ++k) {
            bool atEnd = (d.escaped & (1u << k)) != 0u;
            vec2 uLight = rngNext2(rng);
            float uChoice = rngNext(rng), uKeep = rngNext(rng), uIndex = rngNext(rng);
            // The vertex: emission term E and the scale of the light term (sigma_s at a volume vertex).
            vec3 E = end.emission, scatter = vec3(1.0);
            bool lit = end.surface;
            ScatterVertex v = end.vertex;
            if (!atEnd) {  // (only with a volume)
                SceneVolume vol = sceneVolume(0u);
                vec3 albedo = vol.params.albedo, x = cam.o + d.t[k] * cam.d;
                float sigma_t = baselineSigmaT(x, kPyramidDensity);
                if (!(sigma_t > 0.0)) continue;  // no density at full resolution: a candidate of weight 0
                E = (1.0 - albedo) * sigma_t * volumeEmission(vol, x);
                scatter = albedo * sigma_t;
                v = mediumVertex(x, cam.d, vol.params.anisotropy);
                lit = true;
            }
            // One light sample.
            uint light = kBaselineSelfEmission;
            vec3 S = vec3(0.0);
            if (lit && gScene.lightCount > 0u) {
                float pmf;
                light = sampleLightIndex(uIndex, pmf);
                S = scatter * baselineLightTerm(v, light, uLight, neeTr, truncations);
            }
            // Emission vs in-scattering by RIS.
            float lumE = luminance(E), lumS = luminance(S);
            float r = lumE + lumS > 0.0 ? lumE / (lumE + lumS) : 0.0;
            bool emission = uChoice < r;
            float pHat = d.T[k] * (emission ? lumE : lumS);
            float pdf = d.pdf[k] * (emission ? r : 1.0 - r);
            float w = pdf > 0.0 ? pHat / pdf : 0.0;
            if (isinf(w) || isnan(w)) {
                discarded++;
                continue;
            }
            if (streamCandidate(s, w, uKeep)) {
                chosen.depth = atEnd ? kBaselineNoVertex : d.t[k];
                chosen.light = emission ? kBaselineSelfEmission : light;
                chosen.lightU = uLight;
                chosen.pHat = pHat;
            }
        }
    }
    BaselineReservoir out_ = baselineFinish(chosen, s.wSum / float(pc.candidates), float(pc.candidates));  // W = wSum / (M p_hat)
    // Retarget to T~ of the reuse stages: wSum *= p_hat_new / p_hat_old (W unchanged).
    uint lost = 0u;
    if (baselineValid(out_)) {
        vec3 F = baselineContribution(out_, cam, baselineTTilde(pc.tildeLevel, pc.tildeStep, kPyramidDensity), truncations);
        float pHat = baselineTarget(F);
        if (pHat > 0.0 && isFiniteVec(F)) {
            out_.wSum *= pHat / out_.pHat;
            out_.pHat = pHat;
        } else {
            lost = 1u;
            out_ = baselineFinish(out_, 0.0, out_.M);
        }
    }
    gReservoirs.r[p.y * pc.size.x + p.x] = out_;

    atomicAdd(gStats.counters[0], 1u);
    atomicAdd(gStats.counters[1], pc.candidates);
    if (discarded > 0u) atomicAdd(gStats.counters[2], discarded);
    if (lost > 0u) atomicAdd(gStats.counters[3], lost);
    if (truncations > 0u) atomicAdd(gStats.counters[4], truncations);
    GHOST_COUNT_CUTS(gStats.counters, 5u);
}
