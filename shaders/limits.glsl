// limits: the safety limits that may end a walk early, and one per-invocation record of which of them fired, so
// that nothing is cut short silently. Every guarded loop of the shared library keeps its natural exits explicit
// and, when it ends any other way, calls noteCut with the reason; a kernel folds gWalkCuts into its statistics
// (one counter per bit), and the correctness tests assert that every count is zero.
//
// lavapipe's loop limit. llvmpipe's gallivm (Mesa 22.3) gives each top-level loop of a kernel one iteration
// limiter; every iteration of every loop nested in it decrements it, and once about 65535 are spent the loop
// being run breaks as if its condition had failed and every later loop in the same top-level loop runs at most
// one iteration, with no error. A flag set at a loop's natural exit does not reveal the cut: the compiler proves
// from the loop's structure which exits can happen and folds the flag away (measured: the cut went unnoticed).
// What does reveal it is the limiter's after-effect: checkDriverLoopLimit runs a canary loop of two iterations,
// which runs only one once the limiter is spent. The path sampler calls it after the nested loops of every
// segment (inside the top-level loop), so a cut anywhere in a path is noted as kCutLoop.
// tests/gpu/LoopLimitTest.cpp measures it: 2 x 40000 nested iterations stop after about 65535 on lavapipe and the
// canary notes the cut; under the limit everything runs and nothing is noted.
#ifndef GHOST_LIMITS_GLSL
#define GHOST_LIMITS_GLSL

#extension GL_EXT_control_flow_attributes : require

const uint kCutMajorantWalk = 1u;   // majorantAdvance walked kMaxMajorantSteps cells for one tentative collision
const uint kCutTentative = 2u;      // a segment took kMaxTentativeCollisions tentative collisions
const uint kCutSegments = 4u;       // a path took kMaxPathSegments segments
const uint kCutRegular = 8u;        // a regular-tracking walk took kMaxRegularSteps voxel steps
const uint kCutLoop = 16u;          // the driver's loop limit cut a loop short (lavapipe; checkDriverLoopLimit)
const uint kCutCount = 5u;          // number of reasons (bits 0 .. kCutCount - 1)

// Reasons noted by this invocation so far.
uint gWalkCuts = 0u;

void noteCut(uint reason) { gWalkCuts |= reason; }

// For a loop `for (i = 0; i < limit; ++i)` that left without its natural exit: its guard was reached.
void noteLoopCut(uint i, uint limit, uint reason) {
    if (i >= limit) noteCut(reason);
}

// Notes kCutLoop when the driver's loop limit is spent (see above). Call it inside the top-level loop, after the
// loops nested in it.
void checkDriverLoopLimit() {
    uint canary = 0u;
    [[dont_unroll]] for (uint k = 0u; k < 2u; ++k) canary++;
    if (canary != 2u) noteCut(kCutLoop);
}

// Kernel statistics: a pass's counters live in a uint array of its own storage buffer (GLSL passes no buffers to
// functions, so these are macros over the array).
// Adds `value` to the 64-bit counter held in words [lo] (low) and [lo + 1] (high), carrying when the low wraps.
#define GHOST_ADD_COUNT64(counters, lo, value)                                          \
    {                                                                                   \
        uint ghostAdd_ = (value);                                                           \
        if (ghostAdd_ != 0u) {                                                              \
            uint ghostBefore_ = atomicAdd(counters[lo], ghostAdd_);                         \
            if (ghostBefore_ + ghostAdd_ < ghostBefore_) atomicAdd(counters[(lo) + 1u], 1u); \
        }                                                                                   \
    }
// Counts this invocation once under each cut reason it noted: words [first .. first + kCutCount).
#define GHOST_COUNT_CUTS(counters, first)                                          \
    for (uint ghostBit_ = 0u; ghostBit_ < kCutCount; ++ghostBit_)                  \
        if ((gWalkCuts & (1u << ghostBit_)) != 0u) atomicAdd(counters[(first) + ghostBit_], 1u)

#endif
