// FileWatcher: notices edits under a set of folders by polling modification times (no OS notification API, so
// it behaves the same everywhere; a poll over the project's shader folders takes well under a millisecond).
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace ghost {

class FileWatcher {
public:
    // Watches files under `roots` whose extension is one of `extensions` (e.g. ".comp", ".glsl").
    FileWatcher(std::vector<std::filesystem::path> roots, std::vector<std::string> extensions,
                std::chrono::milliseconds interval = std::chrono::milliseconds(500));
    // True once per batch of changes (a file edited, added or removed) since the last call that returned true.
    // Polls at most once per interval; calls in between return false.
    bool changed();
    // The files that changed in the last batch that changed() reported.
    const std::vector<std::filesystem::path>& lastChanges() const { return mLastChanges; }

private:
    std::map<std::filesystem::path, std::filesystem::file_time_type> scan() const;
    std::vector<std::filesystem::path> mRoots;
    std::vector<std::string> mExtensions;
    std::chrono::milliseconds mInterval;
    std::chrono::steady_clock::time_point mLastPoll;
    std::map<std::filesystem::path, std::filesystem::file_time_type> mState;
    std::vector<std::filesystem::path> mLastChanges;
};

}  // namespace ghost
