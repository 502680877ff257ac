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
//
// Multiple scattering (pc.maxBounces B > 1; the release's ComputeInitialSample with MAX_BOUNCES > 1): each of the
// candidates' vertices continues its path for up to B - 1 extra bounces: a direction from the phase function or
// BSDF (rounded to what the reservoir stores), one distance sample with pdf sigma_t* T* on the next coarser
// conservative level (the release's useCoarserGridForIndirectBounce) or the ray's surface with probability T*
// there, and Russian roulette in the medium from vertex pc.rouletteFrom on (the release's third; continue with
// probability max albedo).
// Every vertex of the path is a candidate as the first is (emission vs its light sample by RIS) with
//   p_hat = lum(T* products x scale x f along the path x the end term),  p = the path's pdf x the choice
// (weights from beta / pdf; the chosen sample's p_hat becomes its scale, BaselineReservoir.glsl's logScale)
// so a traversal adds one candidate per vertex to the same reservoir (M = pc.candidates, one per traversal: each
// traversal is a path tracer's estimate of all path lengths, so RIS over them is unbiased). After a bounce only
// emission no light sample reaches counts (NEE only, as the release: no phase/NEE MIS). A path that leaves to the
// environment or a light after a bounce ends (NEE already counted them).
#include "restir/BaselineTarget.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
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
    uint maxBounces;  // B: scattering vertices per path (the reservoirs hold B - 1 extra bounces)
    uint indirectLevel;  // T* and distance sampling after a bounce: conservative level
    uint rouletteFrom;  // Russian roulette in the medium from this vertex (1-based) on; 0: none
} pc;
BASELINE_RESERVOIRS(0, Reservoirs, gReservoirs, pc.maxBounces)
// The bounces of the path being traced (the head is unused): a chosen candidate copies its prefix from here.
BASELINE_RESERVOIRS(2, PathScratch, gPath, pc.maxBounces)

const uint kSourceReservoirs = 0u, kSourcePath = 1u;
uvec3 baselineBounceWords(uint source, uint index, uint j) {
    return source == kSourcePath ? gPathBounceWords(index, j) : gReservoirsBounceWords(index, j);
}

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    uint index = p.y * pc.size.x + p.x;
    Ray cam = baselineCameraRay(p, pc.size, pc.frame, pc.seed, false);
    BaselineRayEnd end = baselineRayEnd(cam);
    Rng rng = rngSegment(pathStreamSalted(p, pc.frame, 1u, pc.seed, kSaltBaseline), 0u);
    BaselineTr neeTr = baselineTTilde(pc.neeLevel, pc.neeStep, kPyramidDensity);
    Ray toEnd = cam;
    toEnd.tMax = end.t;
    uint truncations = 0u, discarded = 0u, candidates = 0u;
    SceneVolume vol;
    if (gScene.volumeCount > 0u) vol = sceneVolume(0u);

    ReservoirStream s = ReservoirStream(0.0, 0.0);
    BaselineReservoir chosen = emptyBaselineReservoir();
    uint rounds = (pc.candidates + 3u) / 4u;
    for (uint round = 0u; round < rounds; ++round) {
        uint count = min(4u, pc.candidates - 4u * round);
        // Distance samples from one traversal of the conservative level (none without a volume: all pass).
        DistanceSamples d = baselineDistances(toEnd, pc.starLevel, count, rng);
        truncations += d.truncated ? 1u : 0u;
        for (uint c = 0u; c < count; ++c) {
            bool atEnd = (d.escaped & (1u << c)) != 0u;
            float depth = atEnd ? kBaselineNoVertex : d.t[c];
            // The first vertex: what scattering there multiplies by (scale), its emission E, whether it scatters.
            vec3 E, scale;
            bool scatters = true;
            ScatterVertex v;
            if (atEnd) {
                baselineEndVertex(end, true, v, scale, E, scatters);
            } else if (!baselineMediumVertex(cam.o + d.t[c] * cam.d, cam.d, kPyramidDensity, v, scale, E)) {
                continue;  // no density at full resolution: a candidate of weight 0
            }
            // The path's throughput with T* over its pdf so far (beta / pdf, near 1) and the log of that pdf: the
            // candidates' p_hat = lum(beta x term) leaves float range on long paths in dense media, their weights do not.
            if (!(d.pdf[c] > 0.0)) continue;
            vec3 ratio = vec3(d.T[c] / d.pdf[c]);
            float logPdf = log(d.pdf[c]);
            [[dont_unroll]] for (uint bounce = 0u; bounce < pc.maxBounces; ++bounce) {
                // One light sample at the vertex, then emission vs in-scattering by RIS.
                vec2 uLight = rngNext2(rng);
                float uChoice = rngNext(rng), uKeep = rngNext(rng), uIndex = rngNext(rng);
                uint light = kBaselineSelfEmission;
                vec3 S = vec3(0.0);
                if (scatters && gScene.lightCount > 0u) {
                    float pmf;
                    light = sampleLightIndex(uIndex, pmf);
                    S = scale * baselineLightTerm(v, light, uLight, neeTr, truncations);
                }
                float lumE = luminance(ratio * E), lumS = luminance(ratio * S);  // p_hat / pdf of each end
                float r = lumE + lumS > 0.0 ? lumE / (lumE + lumS) : 0.0;
                bool emission = uChoice < r;
                float choice = emission ? r : 1.0 - r, pHatOverPdf = emission ? lumE : lumS;
                float w = choice > 0.0 ? pHatOverPdf / choice : 0.0;
                candidates++;
                if (isinf(w) || isnan(w)) {
                    discarded++;
                } else if (streamCandidate(s, w, uKeep)) {
                    chosen.depth = depth;
                    chosen.light = emission ? kBaselineSelfEmission : light;
                    chosen.lightU = uLight;
                    // In the sample's own scale (BaselineReservoir.glsl): p_hat / exp(logScale) = 1.
                    chosen.pHat = 1.0;
                    chosen.logScale = log(pHatOverPdf) + logPdf;
                    setBaselineExtraBounces(chosen, bounce);
                    gReservoirsCopyBounces(index, bounce, kSourcePath, index);
                }
                if (!scatters || bounce + 1u >= pc.maxBounces) break;

                // The next direction (rounded as the reservoir stores it) and Russian roulette.
                vec3 u = vec3(rngNext(rng), rngNext2(rng));
                float uRoulette = rngNext(rng);
                vec3 wi, weight;
                float pdfDir;
                if (!scatterSample(v, u, wi, pdfDir, weight)) break;
                vec2 oct = baselineOctEncode(wi);
                wi = baselineOctDecode(oct);  // the direction F will read back
                float dist = kBaselineNoVertex;
                vec3 f = scatterEval(v, wi);
                if (f == vec3(0.0) || !(pdfDir > 0.0)) break;
                ratio *= scale * f / pdfDir;
                logPdf += log(pdfDir);
                if (pc.rouletteFrom != 0u && bounce + 1u >= pc.rouletteFrom && !v.surface) {
                    float q = min(1.0, maxComponent(vol.params.albedo));
                    if (!(uRoulette < q)) break;
                    ratio /= q;
                    logPdf += log(q);
                }
                // The next vertex: one distance sample on the coarser level, or the ray's end.
                Ray ray = makeRay(scatterRayOrigin(v, wi), wi, 0.0, kInf);
                BaselineRayEnd e = baselineRayEnd(ray);
                ray.tMax = e.t;
                DistanceSamples dn = baselineDistances(ray, pc.indirectLevel, 1u, rng);
                truncations += dn.truncated ? 1u : 0u;
                if (!(dn.pdf[0] > 0.0)) break;
                ratio *= dn.T[0] / dn.pdf[0];
                logPdf += log(dn.pdf[0]);
                if ((dn.escaped & 1u) != 0u) {
                    // The ray's end: a surface scatters on; the environment or a light ends the path (NEE counted it).
                    if (!e.surface) break;
                    baselineEndVertex(e, false, v, scale, E, scatters);
                } else {
                    // Empty at full resolution: the path has no vertex here.
                    if (!baselineMediumVertex(ray.o + dn.t[0] * wi, wi, kPyramidDensity, v, scale, E)) break;
                    dist = dn.t[0];
                }
                gPathStoreBounceWords(index, bounce + 1u, uvec3(floatBitsToUint(oct.x), floatBitsToUint(oct.y), floatBitsToUint(dist)));
            }
        }
    }
    BaselineReservoir out_ = baselineFinish(chosen, s.wSum / float(pc.candidates), float(pc.candidates));  // W = wSum / (M p_hat)
    // Retarget to T~ of the reuse stages: wSum *= p_hat_new / p_hat_old (W unchanged).
    uint lost = 0u;
    if (baselineValid(out_)) {
        vec3 F = baselineContribution(out_, uvec2(kSourceReservoirs, index), cam,
                                      baselineTTilde(pc.tildeLevel, pc.tildeStep, kPyramidDensity), truncations);
        float pHat = baselineTarget(F);
        if (pHat > 0.0 && isFiniteVec(F)) {
            out_.wSum *= pHat / out_.pHat;
            out_.pHat = pHat;
        } else {
            lost = 1u;
            out_ = baselineFinish(out_, 0.0, out_.M);
        }
    }
    gReservoirsStore(index, out_);

    atomicAdd(gStats.counters[0], 1u);
    atomicAdd(gStats.counters[1], candidates);
    if (discarded > 0u) atomicAdd(gStats.counters[2], discarded);
    if (lost > 0u) atomicAdd(gStats.counters[3], lost);
    if (truncations > 0u) atomicAdd(gStats.counters[4], truncations);
    GHOST_COUNT_CUTS(gStats.counters, 5u);
}
