#include "graph/PassRegistry.h"

#include <algorithm>

namespace ghost::graph {

PassRegistry& PassRegistry::global() {
    static PassRegistry registry;
    return registry;
}

void PassRegistry::add(const std::string& type, const std::string& description, PassFactory factory) {
    for (auto& p : mPasses)
        if (p.type == type) {
            p = {type, description, std::move(factory)};  // re-registration replaces (tests register twice)
            return;
        }
    mPasses.push_back({type, description, std::move(factory)});
}

const PassInfo* PassRegistry::find(const std::string& type) const {
    for (const auto& p : mPasses)
        if (p.type == type) return &p;
    return nullptr;
}

std::vector<PassInfo> PassRegistry::list() const {
    auto out = mPasses;
    std::sort(out.begin(), out.end(), [](const PassInfo& a, const PassInfo& b) { return a.type < b.type; });
    return out;
}

std::string PassRegistry::typeNames() const {
    std::string s;
    for (const auto& p : list()) s += (s.empty() ? "" : ", ") + p.type;
    return s.empty() ? "none registered" : s;
}

}  // namespace ghost::graph
