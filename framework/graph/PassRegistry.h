// PassRegistry: pass type name -> factory and a one-line description. Passes are registered explicitly
// (passes/PassLibrary.cpp) rather than by static initializers, which static libraries would drop.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "graph/RenderPass.h"

namespace ghost::graph {

using PassFactory = std::function<std::unique_ptr<RenderPass>(gpu::DevicePtr, const Properties&)>;

struct PassInfo {
    std::string type;
    std::string description;
    PassFactory factory;
};

class PassRegistry {
public:
    static PassRegistry& global();

    void add(const std::string& type, const std::string& description, PassFactory factory);
    template <typename T>
    void add(const std::string& type, const std::string& description) {
        add(type, description, [](gpu::DevicePtr d, const Properties& p) { return std::make_unique<T>(std::move(d), p); });
    }
    const PassInfo* find(const std::string& type) const;
    std::vector<PassInfo> list() const;  // sorted by type
    std::string typeNames() const;       // "Blur, PathTracer, ..." for error messages

private:
    std::vector<PassInfo> mPasses;
};

}  // namespace ghost::graph
