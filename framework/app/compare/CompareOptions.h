// CompareOptions: ghost-compare's command line, and its checks of everything a run needs before anything
// renders: the graphs (names in graphs/ or files), the scenes, the --set overrides, the reference, the mode.
// Each refusal names the option, file or field and what was expected.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/Cli.h"
#include "core/PropertyOverride.h"

namespace ghost::compare {

struct CompareOptions {
    std::vector<std::string> scenes;  // --scene, repeatable
    std::string graphs = "ghost_restir,baseline,null_scattering";
    Resolution res{160, 90};
    uint32_t frames = 8;
    bool equalTime = false, equalFrames = false;  // equal time unless --equal-frames
    float time = -1.f;                            // --time: every frame at this instant
    float fps = 24.f;                             // frame f renders scene time f / fps
    std::string reference = "auto";               // auto | FILE.exr
    uint32_t referenceSpp = 256;                  // paths per pixel of an auto reference
    std::string cacheDir;                         // where auto references are kept (default <build>/reference-cache)
    std::vector<std::string> sets;                // --set PASS.PROPERTY=VALUE (method graphs)
    std::vector<std::string> referenceSets;       // --reference-set PASS.PROPERTY=VALUE (graphs/reference.json)
    std::vector<PropertyOverride> referenceOverrides;  // parsed from referenceSets by checkOptions
    std::string outDir;
    uint32_t seed = 0;
    float exposure = 0.f;  // stops, for every PNG of the report (ACES tone curve, sRGB, as the ToneMapper)
    std::string deviceName;
    bool timeGiven = false;

    bool equalTimeMode() const { return !equalFrames; }
};

// One method of the comparison: a graph file and the name it has in the report (its file's stem).
struct MethodSpec {
    std::string name;
    std::filesystem::path file;
    // Equal time: the method whose GPU time a Null-Scattering entry matches ("": the first other method). With
    // two or more other methods, null_scattering is run once per method as "null_scattering@<method>".
    std::string matchTo;
};

// Declares every option on the parser (targets in `o`).
void declareOptions(Cli& cli, CompareOptions& o);
// Checks the options that need no file (mode, counts, --out, --set syntax); throws ghost::Error. The first takes
// --time's presence from the command line, the second from o.timeGiven.
std::vector<PropertyOverride> checkOptions(CompareOptions& o, const Cli& cli);
std::vector<PropertyOverride> checkOptions(CompareOptions& o);
// --graphs a,b,c: each a name in graphDir or a path to a .json file. Unknown names fail listing the available
// graphs; a repeated method fails too.
std::vector<MethodSpec> resolveGraphs(const std::string& list, const std::filesystem::path& graphDir);
// Every --scene exists and parses (errors name the file and the key).
void checkScenes(const std::vector<std::string>& scenes);

}  // namespace ghost::compare
