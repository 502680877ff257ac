// ghost-merge: adds partial renders written by `ghost-render --sample-range A:B` and writes their mean, the
// image a single render of the frames they cover gives (framework/app/common/PartialRender.h).
#include <cstdio>
#include <filesystem>

#include "app/common/PartialRender.h"
#include "core/Cli.h"
#include "core/Error.h"
#include "core/Image.h"

using namespace ghost;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
    try {
        std::string out;
        std::vector<std::string> inputs;
        Cli cli("ghost-merge",
                "Merges partial renders (ghost-render --sample-range A:B) of one run into the mean over the frames they\n"
                "cover. The ranges must neither overlap nor leave a gap; the result names its range in its header.\n"
                "Example: ghost-merge part0.exr part1.exr part2.exr part3.exr --out reference.exr");
        cli.option("--out", out, "FILE", "the merged EXR to write")
            .positional(inputs, "PARTIAL.exr", "partial renders (two or more, any order)");
        if (!cli.parse(argc, argv)) return 0;
        if (out.empty()) fail("option --out FILE is required (see --help)");
        if (inputs.empty()) fail("expected partial renders to merge (see --help)");
        if (fs::is_directory(out)) fail("option --out: '", out, "' is a directory; expected a file name");
        std::error_code ec;
        for (const auto& f : inputs)
            if (fs::equivalent(f, out, ec))
                fail("option --out: '", out, "' is one of the partials to merge (", f,
                     "); writing it would destroy that partial's sum: name a new file");
        std::vector<app::Partial> partials;
        for (const auto& f : inputs) {
            partials.push_back(app::readPartial(f));
            std::fprintf(stderr, "%s: frames %s\n", f.c_str(), partials.back().range.str().c_str());
        }
        const std::string run = partials.front().run;
        app::SampleRange covered;
        Image mean = app::mergePartials(std::move(partials), covered);
        writeExr(out, mean, ExrPixelType::Float, app::partialAttributes(covered, "mean", run));
        std::printf("wrote %s: the mean of frames %s (%llu frames from %zu partials)\n", out.c_str(),
                    covered.str().c_str(), static_cast<unsigned long long>(covered.count()), inputs.size());
        return 0;
    } catch (const Error& e) {
        std::fprintf(stderr, "ghost-merge: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {  // a failure without a message of ours: still an error, never an abort
        std::fprintf(stderr, "ghost-merge: unexpected error: %s\n", e.what());
        return 1;
    }
}
