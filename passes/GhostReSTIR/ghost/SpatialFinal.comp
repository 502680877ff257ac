#version 460
// GhostReSTIR-Spatial's combining kernel (ghost/Spatial.comp traces the shifts and states the weights). Pairing
// shared: dispatch j combines neighbour j from the two records its shift dispatch left (the partner's sample shifted
// here, this pixel's shifted there), and the last one, j = k - 1, goes on to the final step; independent: only the
// final step, after the shifting kernel's 2k phases. The final step: the pixel's own (canonical) sample as the last
// candidate, with the MIS weight the neighbours' combinations summed in gState.y, then the final weight W_out = sum
// w / p_c(Y) and M_out = M_c + sum M_j, and with pc.expected (last round) the expected estimate (the neighbours'
// weighted contributions, summed in gEstimateSum, plus the canonical's). A background pixel keeps its sample, flagged.
// No path is traced here, so this is a kernel of its own: on lavapipe a kernel costs all of its code per pixel
// whatever it runs (README, What a kernel costs on lavapipe).
#include "SpatialReuse.glsl"

void main() {
    uvec2 p = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(p, pc.size))) return;
    uint index = p.y * pc.size.x + p.x;
    GhostReservoir c = gInput.r[index];
    bool paired = pc.pairing != 0u;
    bool last = !paired || pc.phase + 1u == pc.neighbours;  // the final step follows
    if (isBackground(p)) {
        if (last) {
            setReservoirFlag(c, kReservoirBackground, true);
            gOutput.r[index] = c;
        }
        return;
    }
    ivec2 ns[8];
    float Ms[8];
    float M_sum = neighboursOf(p, c.M, ns, Ms);
    vec4 state = paired && pc.phase == 0u ? initialSpatialState(c, M_sum) : gState.s[index];
    ReservoirStream s = ReservoirStream(state.x, 0.0);
    bool expected = pc.expected != 0u && pc.lastRound != 0u;
    if (paired) {
        // Neighbour j, whose shifts the dispatch before traced.
        uint j = pc.phase;
        Rng choice = spatialChoiceStream(p, 2u * j + 1u);
        combineSharedNeighbour(p, index, c, ns[j], j, Ms[j], M_sum, state, s, choice, expected);
        if (!last) {
            gState.s[index] = state;
            return;
        }
    }
    Rng choice = spatialChoiceStream(p, 2u * pc.neighbours);
    GhostReservoir out_ = c;
    if (state.x != 0.0) out_ = gOutput.r[index];  // else no neighbour was chosen (or there was none)
    if (streamCandidate(s, state.y * c.pHat * c.W, rngNext(choice))) out_ = c;
    finishReservoir(out_, state.z, s.wSum);
    setReservoirFlag(out_, kReservoirBackground, false);  // this pixel is not background
    vec3 sum = vec3(0.0);
    float paths = 1.0;  // the colour's confidence of the output's expected estimate (reservoirColourPaths)
    if (expected) {
        sum = gEstimateSum.s[index].xyz;
        // The canonical's w_c F_c / p_c(y_c) = m_c W_c F_c. Under defensive MIS the part M_c / M_sum of m_c does not
        // depend on the canonical's sample, so there W_c F_c may be its conditional expectation, the canonical's own
        // expected estimate (reservoirEstimate: the colour averaged over its history; same luminance).
        float base = pc.defensive != 0u ? min(defensiveCanonicalBase(c.M, M_sum), state.y) : 0.0;
        bool valid = state.y * c.pHat * c.W > 0.0;
        vec3 sampled = valid ? (state.y - base) * c.W * c.F : vec3(0.0);  // its sample's part beyond base
        vec3 mean = valid ? reservoirEstimate(c) : vec3(0.0);
        vec3 own = sampled + base * mean;
        if (!isFiniteVec(own)) sampled = mean = own = vec3(0.0);
        // The defensive estimator without its base part (the neighbours' parts and the canonical sample's beyond
        // base), of expectation (1 - base) I.
        vec3 rest = sum + sampled;
        sum = s.wSum > 0.0 ? sum + own : vec3(0.0);
        // The neighbours that are techniques each bring one sample's colour (a shift drops their estimates).
        float techniques = 0.0;
        for (uint j = 0u; j < pc.neighbours; ++j) techniques += Ms[j] > 0.0 ? 1.0 : 0.0;
        float n_c = reservoirColourPaths(c);
        paths = techniques > 0.0 ? meanColourPaths(base, n_c, 1.0 - base, techniques) : n_c;
        vec3 shown = sum;
        if (pc.defensive != 0u && pc.colourVariance > 0.0 && base < 1.0 && s.wSum > 0.0) {
            // colourVariance rho: the pixel's estimate (shown; the reservoir keeps the defensive one, whose luminance
            // is its pHat W) X = s H_c + (1 - s) / (1 - base) R, R = rest, with the share s of least variance when a
            // path's luminance has variance 1 and its colour rho: the canonical's H_c averages M_c paths' luminance
            // and n_c paths' colour, R the neighbours' M_sum - M_c and their samples' colours, one each. rho = 0
            // gives base. Unbiased for any share that does not depend on this frame's samples (the confidences and
            // n_c do not).
            float vc = 1.0 / c.M + pc.colourVariance / n_c;
            float vr = 1.0 / (M_sum - c.M) + pc.colourVariance / techniques;
            float share = clamp(vr / (vc + vr), 0.0, 1.0);
            shown = share * mean + ((1.0 - share) / (1.0 - base)) * rest;
        }
        imageStore(gEstimate, ivec2(p), vec4(shown, 1.0));
    }
    setReservoirColour(out_, sum, expected);  // the output's expected estimate (the next round's or frame's)
    setReservoirColourPaths(out_, paths);
    gOutput.r[index] = out_;
}
