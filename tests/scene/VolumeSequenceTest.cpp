// VolumeSequenceTest: animated volumes load ahead of the clock on a worker thread, never stall a non-waiting
// update, rebuild the majorant per frame, and report per-frame load failures.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "TestUtil.h"
#include "scene/Volume.h"
#include "scene/VolumeSequence.h"

using namespace ghost;
using namespace ghost::test;

namespace {
VolumeDesc fireSequence() {
    VolumeDesc d;
    d.name = "fire";
    d.file = sharedAsset("vdb/embergen_fire_seq") / "embergen_fire_a_##.vdb";
    d.isSequence = true;
    d.firstFrame = 24, d.lastFrame = 31, d.fps = 24;
    d.densityGrid = "flames";
    d.temperatureGrid = "temperature";
    return d;
}
}  // namespace

TEST(VolumeSequence, PrefetchesAheadAndDropsOldFrames) {
    std::atomic<int> calls{0};
    VolumeSequence seq(
        [&](int frame) {
            ++calls;
            auto f = std::make_shared<VolumeFrame>();
            f->frame = frame;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            return std::shared_ptr<const VolumeFrame>(f);
        },
        0, 9, true, 3);
    EXPECT_EQ(seq.request(0, false), nullptr);  // not ready yet: no stall
    auto f0 = seq.request(0, true);
    ASSERT_TRUE(f0);
    EXPECT_EQ(f0->frame, 0);
    // Frames 1..3 arrive without being asked for individually.
    for (int i = 0; i < 200 && !(seq.isReady(1) && seq.isReady(2) && seq.isReady(3)); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_TRUE(seq.isReady(3));
    EXPECT_FALSE(seq.isReady(5));
    // Looping: near the end the window wraps to the first frames.
    EXPECT_EQ(seq.request(9, true)->frame, 9);
    for (int i = 0; i < 200 && !seq.isReady(2); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_TRUE(seq.isReady(0));
    EXPECT_TRUE(seq.isReady(2));
    EXPECT_FALSE(seq.isReady(4));  // dropped: outside the window
    EXPECT_LE(calls.load(), 10);
}

TEST(VolumeSequence, LoadErrorsSurfaceOnRequest) {
    VolumeSequence seq([](int frame) -> std::shared_ptr<const VolumeFrame> { fail("frame ", frame, " is broken"); }, 0, 3,
                       false, 1);
    EXPECT_EQ(errorOf([&] { seq.request(2, true); }), "frame 2 is broken");
}

TEST(VolumeSequence, FireSequenceAdvancesWithTheClock) {
    VolumeLoadOptions o;
    o.prefetchFrames = 2;
    Volume v(fireSequence(), o, "test");
    ASSERT_TRUE(v.animated());
    EXPECT_EQ(v.frame().frame, 24);
    EXPECT_FALSE(v.frame().emission.has_value());
    ASSERT_TRUE(v.frame().density && v.frame().temperature && v.frame().majorant);
    EXPECT_EQ(v.frameAt(0.0), 24);
    EXPECT_EQ(v.frameAt(1.0 / 24 + 1e-6), 25);
    EXPECT_EQ(v.frameAt(8.0 / 24 + 1e-6), 24);  // loops
    const uint64_t voxels24 = v.frame().density->activeVoxelCount();
    const auto majorant24 = v.frame().majorant->cells();

    // Without waiting, update never blocks; once the worker has the frame, it becomes current.
    bool changed = false;
    for (int i = 0; i < 400 && !changed; ++i) {
        changed = v.update(1.5 / 24);
        if (!changed) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(changed);
    EXPECT_EQ(v.frame().frame, 25);
    EXPECT_NE(v.frame().density->activeVoxelCount(), voxels24);  // the fire grows: new grids
    EXPECT_NE(v.frame().majorant->cells(), majorant24);          // and a new majorant

    // Offline renders wait for the exact frame.
    VolumeLoadOptions w = o;
    w.waitForFrames = true;
    Volume offline(fireSequence(), w, "test");
    EXPECT_TRUE(offline.update(7.5 / 24));
    EXPECT_EQ(offline.frame().frame, 31);
    EXPECT_GT(offline.frame().density->activeVoxelCount(), voxels24);
}

TEST(VolumeSequence, EmissionOnlyMediumHasNoDensity) {
    VolumeDesc d;
    d.name = "fire";
    d.file = sharedAsset("vdb/embergen_fire_a_50.vdb");
    d.densityGrid = "";
    d.emissionGrid = "flames";
    d.temperatureGrid = "temperature";
    Volume v(d, {}, "test");
    EXPECT_FALSE(v.frame().density.has_value());
    EXPECT_FALSE(v.frame().majorant.has_value());
    ASSERT_TRUE(v.frame().emission && v.frame().temperature);
    VolumeGpuParams p = v.gpuParams();
    EXPECT_EQ(p.flags, kVolumeHasEmission | kVolumeHasTemperature);
    EXPECT_EQ(p.majorantMax, 0.f);
    EXPECT_FALSE(v.frame().worldBounds.empty());
}

TEST(VolumeSequence, MissingFrameFileNamesIt) {
    VolumeDesc d = fireSequence();
    d.lastFrame = 40;  // frames 32..40 do not exist
    VolumeLoadOptions o;
    o.waitForFrames = true;
    Volume v(d, o, "scene 'x.json': volumes[0] 'fire'");
    std::string e = errorOf([&] { v.update(10.0 / 24); });
    EXPECT_CONTAINS(e, "scene 'x.json': volumes[0] 'fire': VDB '");
    EXPECT_CONTAINS(e, "embergen_fire_a_34.vdb': file not found");
}
