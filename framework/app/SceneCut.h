// SceneCut: tells a discontinuity of the scene from its continuous motion, for GraphRunner::resetHistory (a cut:
// temporal history is invalid) versus motion (an animated camera, a volume sequence playing forward), which keeps
// history. Scenes have no explicit cuts; a volume sequence looping back to an earlier frame is one.
#pragma once

#include <climits>
#include <vector>

#include "scene/Scene.h"

namespace ghost {

class SceneCutDetector {
public:
    // Call once per rendered frame after Scene::update; true when a volume's frame number went down since the last
    // call (a looping sequence jumped back to its start).
    bool update(const Scene& scene) {
        const auto& volumes = scene.volumes();
        mFrames.resize(volumes.size(), INT_MIN);
        bool cut = false;
        for (size_t i = 0; i < volumes.size(); ++i) {
            const int frame = volumes[i].frame().frame;
            cut |= frame < mFrames[i];
            mFrames[i] = frame;
        }
        return cut;
    }

private:
    std::vector<int> mFrames;  // per volume, the frame number at the last update
};

}  // namespace ghost
