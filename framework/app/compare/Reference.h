// Reference: the converged image a method's frame is measured against. `auto` renders graphs/reference.json at
// the frame's scene time to a stated number of paths per pixel, and keeps it in a cache keyed by a hash of
// the scene file and every asset it reads, the resolution, the time, the reference graph file's content and its
// --reference-set overrides, the path count, the seed, and the source of the code that renders it (every file
// under shaders/ and under passes/<Type>/ of each pass type in the reference graph): a changed asset, setting or
// kernel renders anew. (Host code elsewhere, e.g. scene loading, is not in the key: clear the cache after such
// changes.) An entry is <key>.exr and <key>.json (the EXR's hash and a check hash of the .json itself): one that
// is unreadable, truncated or damaged is reported with its path, ignored and rendered anew. Entries are published
// through unique temporaries and renames (the .json first, then the .exr that makes the entry visible), so runs
// sharing a cache at the same time each see whole entries; of two that render one entry, the last rename wins.
// Otherwise an EXR given on the command line
// is the reference of every frame.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "core/Cli.h"
#include "core/Image.h"
#include "core/PropertyOverride.h"
#include "gpu/Gpu.h"
#include "scene/Scene.h"

namespace ghost::compare {

struct ReferenceSettings {
    std::filesystem::path graphFile;  // graphs/reference.json
    std::vector<PropertyOverride> overrides;  // --reference-set
    uint32_t spp = 256;               // paths per pixel asked for
    uint32_t seed = 0;
    Resolution res;
};

struct Reference {
    Image image;
    double time = 0;
    uint32_t spp = 0;            // paths per pixel it holds (at least the settings' spp)
    bool cached = false;         // found in the cache rather than rendered now
    std::string key;             // the cache key ("" for a given file)
    std::filesystem::path file;  // the EXR
};

class ReferenceCache {
public:
    explicit ReferenceCache(std::filesystem::path dir) : mDir(std::move(dir)) {}
    // The key of a reference of a scene (its content hash, SceneAssets.h) at a time.
    static std::string key(const std::string& sceneHash, const ReferenceSettings& settings, double time);
    // A hash of the source files that render the reference graph (see above), computed once per process.
    static const std::string& codeHash(const std::filesystem::path& graphFile);
    // The cached reference of `key`, or one rendered now and stored.
    Reference get(const gpu::DevicePtr& device, Scene& scene, const ReferenceSettings& settings,
                  const std::string& sceneHash, double time, const std::string& label);

private:
    // Reads the entry of ref.key into ref (image, spp) after checking it: "" when it is whole, else what is wrong,
    // naming the file.
    static std::string readEntry(Reference& ref, const std::filesystem::path& meta, const ReferenceSettings& settings);
    std::filesystem::path mDir;
};

// Renders the reference graph at one time: frames of the graph's own paths per pixel, accumulated, until at
// least settings.spp. Returns the image and sets `spp` to the paths it holds.
Image renderReference(const gpu::DevicePtr& device, Scene& scene, const ReferenceSettings& settings, double time,
                      const std::string& label, uint32_t& spp);
// A reference EXR given by the user, checked against the resolution (the message names the file).
Reference loadReferenceFile(const std::filesystem::path& file, Resolution res);

}  // namespace ghost::compare
