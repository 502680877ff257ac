#include "core/FileWatcher.h"

#include <algorithm>

namespace ghost {

namespace fs = std::filesystem;

FileWatcher::FileWatcher(std::vector<fs::path> roots, std::vector<std::string> extensions,
                         std::chrono::milliseconds interval)
    : mRoots(std::move(roots)), mExtensions(std::move(extensions)), mInterval(interval),
      mLastPoll(std::chrono::steady_clock::now()) {
    mState = scan();
}

std::map<fs::path, fs::file_time_type> FileWatcher::scan() const {
    std::map<fs::path, fs::file_time_type> state;
    for (const auto& root : mRoots) {
        std::error_code ec;
        if (!fs::is_directory(root, ec)) continue;
        for (fs::recursive_directory_iterator it(root, fs::directory_options::skip_permission_denied, ec), end;
             it != end; it.increment(ec)) {
            if (ec) break;
            if (!it->is_regular_file(ec)) continue;
            const std::string ext = it->path().extension().string();
            if (!mExtensions.empty() && std::find(mExtensions.begin(), mExtensions.end(), ext) == mExtensions.end())
                continue;
            state[it->path()] = it->last_write_time(ec);
        }
    }
    return state;
}

bool FileWatcher::changed() {
    auto now = std::chrono::steady_clock::now();
    if (now - mLastPoll < mInterval) return false;
    mLastPoll = now;
    auto state = scan();
    if (state == mState) return false;
    mLastChanges.clear();
    for (const auto& [path, time] : state) {
        auto it = mState.find(path);
        if (it == mState.end() || it->second != time) mLastChanges.push_back(path);
    }
    for (const auto& [path, time] : mState)
        if (!state.count(path)) mLastChanges.push_back(path);
    mState = std::move(state);
    return true;
}

}  // namespace ghost
