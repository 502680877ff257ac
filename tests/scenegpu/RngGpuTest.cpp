// RngGpuTest: the counter-based streams of shaders/rng.glsl: uniform in [0, 1) (mean, variance, chi-square over
// bins), uncorrelated between successive draws and between neighbouring streams, different per segment, and
// replayable: draw n of a stream does not depend on the draws before it.
#include <gtest/gtest.h>

#include <cmath>

#include "SceneGpuTestUtil.h"

using namespace ghost;
using namespace ghost::test;

namespace {

std::vector<float> draws(uint32_t streams, uint32_t perStream, uint32_t segment, uint32_t replay) {
    auto k = sceneTestKernel("RngStreams.comp");
    gpu::ShaderVars vars(k);
    auto out = outputBuffer(uint64_t(streams) * (perStream + 1) * 4, "rng");
    vars["gOut"] = out;
    vars["pc"]["count"] = streams;
    vars["pc"]["draws"] = perStream;
    vars["pc"]["frame"] = 3u;
    vars["pc"]["segment"] = segment;
    vars["pc"]["seed"] = 17u;
    vars["pc"]["replay"] = replay;
    auto cmd = gpuDevice()->createCommandList("rng");
    cmd->dispatchThreads(vars, streams);
    gpuDevice()->submitAndWait(*cmd);
    return fromGpu<float>(out, size_t(streams) * (perStream + 1));
}

}  // namespace

class RngGpu : public GpuTest {};

TEST_F(RngGpu, StreamsAreUniformIndependentAndReplayable) {
    const uint32_t S = 4096, D = 16;
    auto v = draws(S, D, 0, 5);
    double sum = 0, sum2 = 0, lag = 0, neighbour = 0;
    std::vector<int> bins(32, 0);
    for (uint32_t s = 0; s < S; ++s)
        for (uint32_t k = 0; k < D; ++k) {
            const float x = v[s * (D + 1) + k];
            ASSERT_GE(x, 0.f);
            ASSERT_LT(x, 1.f);
            sum += x, sum2 += x * x;
            bins[std::min(31, int(x * 32))]++;
            if (k + 1 < D) lag += (x - 0.5) * (v[s * (D + 1) + k + 1] - 0.5);
            if (s + 1 < S) neighbour += (x - 0.5) * (v[(s + 1) * (D + 1) + k] - 0.5);
        }
    const double n = double(S) * D, mean = sum / n, var = sum2 / n - mean * mean;
    EXPECT_NEAR(mean, 0.5, 0.005);
    EXPECT_NEAR(var, 1.0 / 12.0, 0.002);
    double chi2 = 0;
    for (int c : bins) chi2 += (c - n / 32) * (c - n / 32) / (n / 32);
    EXPECT_LT(chi2, 61.1) << "chi-square over 32 bins (31 dof, p = 0.001)";
    // Correlation coefficients (variance 1/12): |r| well under 0.02 for 65k pairs.
    EXPECT_LT(std::fabs(lag / (double(S) * (D - 1)) * 12.0), 0.02);
    EXPECT_LT(std::fabs(neighbour / (double(S - 1) * D) * 12.0), 0.02);
    // Replay: draw 5 taken directly equals the 6th draw of the sequence.
    for (uint32_t s = 0; s < S; ++s) ASSERT_EQ(v[s * (D + 1) + D], v[s * (D + 1) + 5]) << "stream " << s;
    // Another segment of the same paths is another stream.
    auto w = draws(S, D, 1, 0);
    int same = 0;
    for (uint32_t s = 0; s < S; ++s) same += w[s * (D + 1)] == v[s * (D + 1)];
    EXPECT_LT(same, 4);
}
