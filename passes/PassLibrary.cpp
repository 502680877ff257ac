#include "PassLibrary.h"

#include "Blur/Blur.h"
#include "TestPattern/TestPattern.h"

namespace ghost::passes {

void registerBuiltinPasses(graph::PassRegistry& r) {
    r.add<TestPattern>("TestPattern", "procedural test image (ramps, checkerboard, moving disc); no scene needed");
    r.add<Blur>("Blur", "Gaussian blur of a 2D texture");
}

}  // namespace ghost::passes
