#include "graph/GraphCompiler.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>

namespace ghost::graph {

namespace {

class Compiler {
public:
    Compiler(RenderGraph& graph, gpu::DevicePtr device, const CompileOptions& options)
        : mGraph(graph), mDevice(std::move(device)), mOptions(options),
          mRegistry(options.registry ? *options.registry : PassRegistry::global()) {}

    std::unique_ptr<ExecutionPlan> run() {
        // The passes' kernels are built together once the plan stands, in parallel, before any frame runs.
        gpu::PipelineBatch kernels(mDevice, mGraph.label());
        resolveTypes();
        reflect();
        validate();
        cull();
        order();
        auto plan = std::make_unique<ExecutionPlan>(mDevice, mGraph.name(), mGraph.version(), mOptions.width,
                                                    mOptions.height);
        allocate(*plan);
        planBarriersAndTimers(*plan);
        plan->mKernelBuild = kernels.finish();
        return plan;
    }

private:
    std::string where(const std::string& pass) const { return mGraph.label() + ": pass '" + pass + "'"; }
    size_t indexOf(const std::string& pass) const {
        for (size_t i = 0; i < mGraph.passes().size(); ++i)
            if (mGraph.passes()[i].name == pass) return i;
        return SIZE_MAX;
    }
    std::string passNames() const { return mGraph.passNames(); }

    // Stage 1: every node gets an instance from the registry (kept across recompiles).
    void resolveTypes() {
        for (auto& node : mGraph.passes()) {
            if (node.instance) continue;
            const PassInfo* info = mRegistry.find(node.type);
            if (!info)
                fail(where(node.name), ": unknown pass type '", node.type, "' (known types: ", mRegistry.typeNames(), ")");
            try {
                Properties props = node.properties;
                node.instance = info->factory(mDevice, props);
                props.rejectUnread(where(node.name) + " (" + node.type + ")", node.instance->propertyNames());
            } catch (const gpu::ShaderCompileError&) {
                throw;
            } catch (const Error& e) {
                std::string msg = e.what();
                if (msg.rfind(mGraph.label(), 0) != 0) msg = where(node.name) + " (" + node.type + "): " + msg;
                if (node.overrides.empty()) throw Error(msg);
                std::string sets;
                for (const auto& o : node.overrides) sets += (sets.empty() ? "" : ", ") + o;
                fail(msg, " (set on the command line: ", sets, ")");
            }
            node.instance->setName(node.name);
        }
        for (auto& node : mGraph.passes()) node.instance->setScene(mOptions.scene);
    }

    // Stage 2: each pass declares its fields for this resolution.
    void reflect() {
        mReflections.clear();
        for (auto& node : mGraph.passes()) {
            CompileData cd;
            cd.outputWidth = mOptions.width;
            cd.outputHeight = mOptions.height;
            mReflections.push_back(node.instance->reflect(cd));
        }
    }

    const Field& requireField(const std::string& pass, const std::string& field, const std::string& context) const {
        size_t i = indexOf(pass);
        if (i == SIZE_MAX) fail(mGraph.label(), ": ", context, ": no pass '", pass, "' (passes: ", passNames(), ")");
        const Field* f = mReflections[i].find(field);
        if (!f)
            fail(where(pass), ": ", context, ": no field '", field, "' (fields: ", mReflections[i].fieldNames(), ")");
        return *f;
    }

    // Stage 3: edges, fields, kinds and formats, one producer per input, outputs, cycles.
    void validate() {
        std::map<std::string, const Edge*> into;
        for (const auto& e : mGraph.edges()) {
            const std::string ctx = e.label();
            if (e.isExecutionOrder()) {
                for (const auto* p : {&e.fromPass, &e.toPass})
                    if (indexOf(*p) == SIZE_MAX) fail(mGraph.label(), ": ", ctx, ": no pass '", *p, "' (passes: ", passNames(), ")");
                continue;
            }
            const Field& src = requireField(e.fromPass, e.fromField, ctx);
            const Field& dst = requireField(e.toPass, e.toField, ctx);
            if (!src.isOutput() && src.visibility() != Visibility::Internal)
                fail(where(e.fromPass), ": ", ctx, ": '", e.from(), "' is an ", visibilityName(src.visibility()),
                     "; an edge must start at an output or inout field");
            if (src.visibility() == Visibility::Internal)
                fail(where(e.fromPass), ": ", ctx, ": '", e.from(), "' is internal to its pass and cannot be connected");
            if (!dst.isInput())
                fail(where(e.toPass), ": ", ctx, ": '", e.to(), "' is an ", visibilityName(dst.visibility()),
                     "; an edge must end at an input or inout field");
            // Last frame's copy is read, never written: a history edge joins an output to an input.
            if (e.history && src.visibility() != Visibility::Output)
                fail(where(e.fromPass), ": ", ctx, ": '", e.from(), "' is an ", visibilityName(src.visibility()),
                     "; a history edge must start at an output field");
            if (e.history && dst.visibility() != Visibility::Input)
                fail(where(e.toPass), ": ", ctx, ": '", e.to(), "' is an ", visibilityName(dst.visibility()),
                     "; a history edge must end at an input field");
            if (src.kind() != dst.kind())
                fail(where(e.toPass), ": ", ctx, ": kind mismatch: '", e.from(), "' is a ", resourceKindName(src.kind()),
                     ", '", e.to(), "' expects a ", resourceKindName(dst.kind()));
            if (dst.declaredFormat() && src.kind() != ResourceKind::Buffer && *dst.declaredFormat() != src.formatOrDefault())
                fail(where(e.toPass), ": ", ctx, ": format mismatch: '", e.from(), "' is ",
                     gpu::formatName(src.formatOrDefault()), ", '", e.to(), "' expects ",
                     gpu::formatName(*dst.declaredFormat()));
            if (src.kind() == ResourceKind::Buffer && src.elementSize() != dst.elementSize())
                fail(where(e.toPass), ": ", ctx, ": buffer element size mismatch: ", src.elementSize(), " vs ",
                     dst.elementSize(), " bytes ('", e.from(), "' has ", src.elementSize(), "-byte elements, '", e.to(),
                     "' expects ", dst.elementSize(), "; the properties that size them must agree)");
            auto [it, inserted] = into.try_emplace(e.to(), &e);
            if (!inserted)
                fail(where(e.toPass), ": input '", e.to(), "' has two edges into it: from '", it->second->from(),
                     "' and from '", e.from(), "'");
        }
        for (const auto& o : mGraph.outputs()) {
            const Field& f = requireField(o.pass, o.field, "marked output '" + o.str() + "'");
            if (!f.isOutput())
                fail(where(o.pass), ": marked output '", o.str(), "' is an ", visibilityName(f.visibility()),
                     " field; only outputs and inouts can be marked");
            if (f.kind() != ResourceKind::Texture2D)
                fail(where(o.pass), ": marked output '", o.str(), "' is a ", resourceKindName(f.kind()),
                     "; only 2D textures can be marked outputs");
        }
        findCycle();
    }

    // Within-frame dependencies: history edges read last frame's copy, so they neither order passes nor make cycles.
    std::vector<std::vector<size_t>> successors() const {
        std::vector<std::vector<size_t>> succ(mGraph.passes().size());
        for (const auto& e : mGraph.edges()) {
            if (e.history) continue;
            size_t a = indexOf(e.fromPass), b = indexOf(e.toPass);
            if (std::find(succ[a].begin(), succ[a].end(), b) == succ[a].end()) succ[a].push_back(b);
        }
        return succ;
    }

    void findCycle() const {
        auto succ = successors();
        const size_t n = succ.size();
        std::vector<int> state(n, 0);  // 0 new, 1 on stack, 2 done
        std::vector<size_t> stack;
        std::function<bool(size_t)> dfs = [&](size_t v) {
            state[v] = 1;
            stack.push_back(v);
            for (size_t w : succ[v]) {
                if (state[w] == 1) {
                    std::string cycle;
                    auto it = std::find(stack.begin(), stack.end(), w);
                    for (; it != stack.end(); ++it) cycle += mGraph.passes()[*it].name + " -> ";
                    cycle += mGraph.passes()[w].name;
                    fail(mGraph.label(), ": the graph has a cycle: ", cycle);
                }
                if (state[w] == 0 && dfs(w)) return true;
            }
            stack.pop_back();
            state[v] = 2;
            return false;
        };
        for (size_t v = 0; v < n; ++v)
            if (state[v] == 0) dfs(v);
    }

    // Stage 4: keep the passes a marked output needs, and passes with side effects (with what they need). History
    // edges count like any edge: a pass that runs keeps the source of its history input running (else that input
    // would hold a stale copy), while a history edge into a culled pass keeps nothing alive.
    void cull() {
        const size_t n = mGraph.passes().size();
        mNeeded.assign(n, false);
        std::vector<size_t> work;
        for (const auto& o : mGraph.outputs()) work.push_back(indexOf(o.pass));
        for (size_t i = 0; i < n; ++i)
            if (mGraph.passes()[i].instance->hasSideEffects()) work.push_back(i);
        if (work.empty()) fail(mGraph.label(), ": no marked outputs (add \"outputs\": [\"Pass.field\"]), nothing to render");
        while (!work.empty()) {
            size_t v = work.back();
            work.pop_back();
            if (mNeeded[v]) continue;
            mNeeded[v] = true;
            for (const auto& e : mGraph.edges())
                if (indexOf(e.toPass) == v) work.push_back(indexOf(e.fromPass));
        }
        // Required inputs of the passes that will run must be connected.
        for (size_t i = 0; i < n; ++i) {
            if (!mNeeded[i]) continue;
            for (const auto& f : mReflections[i].fields()) {
                if (!f.isInput() || f.isOptional()) continue;
                bool connected = false;
                for (const auto& e : mGraph.edges())
                    connected |= e.toPass == mGraph.passes()[i].name && e.toField == f.name();
                if (!connected)
                    fail(where(mGraph.passes()[i].name), ": required input '", f.name(), "' (", f.description(),
                         ") is not connected");
            }
        }
    }

    // Stage 5: stable topological order (Kahn; among ready passes, the one declared first).
    void order() {
        const size_t n = mGraph.passes().size();
        auto succ = successors();
        std::vector<int> indegree(n, 0);
        for (size_t v = 0; v < n; ++v)
            if (mNeeded[v])
                for (size_t w : succ[v])
                    if (mNeeded[w]) indegree[w]++;
        std::set<size_t> ready;
        for (size_t v = 0; v < n; ++v)
            if (mNeeded[v] && indegree[v] == 0) ready.insert(v);
        mOrder.clear();
        while (!ready.empty()) {
            size_t v = *ready.begin();
            ready.erase(ready.begin());
            mOrder.push_back(v);
            for (size_t w : succ[v])
                if (mNeeded[w] && --indegree[w] == 0) ready.insert(w);
        }
        GHOST_ASSERT(mOrder.size() == size_t(std::count(mNeeded.begin(), mNeeded.end(), true)), "cycle missed by validate");
    }

    // Stage 6: one resource per produced field; inputs and connected inouts share their producer's. The input of a
    // history edge binds last frame's copy of its source's resource, which becomes a persistent pair (never
    // aliased); as the source may come later in the order, those bindings are resolved after every pass.
    void allocate(ExecutionPlan& plan) {
        struct Deferred {
            size_t pass, binding;
            const Edge* edge;
        };
        std::vector<Deferred> deferred;
        std::map<std::string, size_t> resourceOf;  // "Pass.field" -> resource index
        std::map<std::string, std::string> published;  // CompileData::published, for this plan's passes
        auto sourceOf = [&](const std::string& pass, const std::string& field) -> const Edge* {
            for (const auto& e : mGraph.edges())
                if (e.toPass == pass && e.toField == field) return &e;
            return nullptr;
        };
        for (size_t oi = 0; oi < mOrder.size(); ++oi) {
            const size_t gi = mOrder[oi];
            auto& node = mGraph.passes()[gi];
            PlannedPass pp;
            pp.name = node.name;
            pp.type = node.type;
            pp.pass = node.instance.get();
            pp.reflection = mReflections[gi];
            CompileData cd;
            cd.outputWidth = mOptions.width;
            cd.outputHeight = mOptions.height;
            cd.published = &published;
            for (const auto& f : pp.reflection.fields()) {
                const std::string key = node.name + "." + f.name();
                size_t res = SIZE_MAX;
                const Edge* src = f.isInput() ? sourceOf(node.name, f.name()) : nullptr;
                if (src) {
                    cd.connectedInputs[f.name()] = &requireField(src->fromPass, src->fromField, "input");
                    if (src->history) {
                        deferred.push_back({plan.mPasses.size(), pp.bindings.size(), src});
                        pp.bindings.push_back({f.name(), SIZE_MAX, true, false, true});
                        continue;
                    }
                    res = resourceOf.at(src->from());
                } else if (f.visibility() != Visibility::Input) {
                    PlannedResource r;
                    r.name = key;
                    r.kind = f.kind();
                    r.format = f.formatOrDefault();
                    r.extent = f.resolve(mOptions.width, mOptions.height);
                    r.firstUse = r.lastUse = oi;
                    plan.mResources.push_back(r);
                    res = plan.mResources.size() - 1;
                }
                if (res == SIZE_MAX) continue;  // unconnected optional input
                resourceOf[key] = res;
                PlannedResource& r = plan.mResources[res];
                r.lastUse = std::max(r.lastUse, oi);
                r.history |= f.isHistory();
                r.persistent |= f.isPersistent() || f.isHistory();
                FieldBinding b{f.name(), res, f.isInput() || f.visibility() == Visibility::Internal,
                               f.isOutput() || f.visibility() == Visibility::Internal};
                pp.bindings.push_back(b);
            }
            try {
                pp.pass->compile(cd);  // passes allocate their own buffers here (reservoirs, statistics)
            } catch (const gpu::ShaderCompileError&) {
                throw;
            } catch (const Error& e) {
                std::string msg = e.what();
                if (msg.rfind(mGraph.label(), 0) == 0) throw;
                fail(where(node.name), " (", node.type, ") at ", mOptions.width, "x", mOptions.height, ": ", msg);
            }
            plan.mPasses.push_back(std::move(pp));
        }
        for (const auto& d : deferred) {
            const size_t res = resourceOf.at(d.edge->from());
            PlannedResource& r = plan.mResources[res];
            r.history = r.persistent = true;
            r.firstUse = 0;
            r.lastUse = plan.mPasses.size();  // read again next frame
            plan.mPasses[d.pass].bindings[d.binding].resource = res;
            plan.mHistoryEdges.push_back({d.edge->from(), d.edge->to(), res});
        }
        for (size_t gi = 0; gi < mGraph.passes().size(); ++gi)
            if (!mNeeded[gi]) plan.mCulled.push_back(mGraph.passes()[gi].name);
        for (const auto& o : mGraph.outputs()) {
            size_t res = resourceOf.at(o.str());
            plan.mResources[res].lastUse = plan.mPasses.size();
            plan.mOutputNames.push_back(o.str());
            plan.mOutputResources.push_back(res);
        }
        // GPU memory: history resources get a pair. An allocation that fails names the resource, the pass that
        // writes it and what the whole graph asks for at this resolution.
        auto bytesOf = [](const PlannedResource& r) {
            return r.kind == ResourceKind::Buffer
                       ? r.extent.bytes
                       : uint64_t(r.extent.width) * r.extent.height * r.extent.depth * gpu::formatBytes(r.format);
        };
        uint64_t totalBytes = 0;
        for (const auto& r : plan.mResources) totalBytes += bytesOf(r) * (r.history ? 2 : 1);
        for (auto& r : plan.mResources) {
            for (int i = 0; i < (r.history ? 2 : 1); ++i) {
                const std::string name = r.name + (i ? ".history" : "");
                try {
                    allocateResource(r, i, name);
                } catch (const Error& e) {
                    char sizes[200];
                    std::snprintf(sizes, sizeof sizes, "%.1f MiB of the %.1f MiB", double(bytesOf(r)) / 1048576.0,
                                  double(totalBytes) / 1048576.0);
                    const std::string pass = r.name.substr(0, r.name.find('.'));
                    fail(where(pass), ": cannot allocate its output '", name, "' (", sizes, " this graph's ",
                         plan.mResources.size(), " resources need at ", mOptions.width, "x", mOptions.height, "): ",
                         e.what(), "; try a smaller --res");
                }
            }
        }
    }

    void allocateResource(PlannedResource& r, int i, const std::string& name) {
        if (r.kind == ResourceKind::Buffer) {
            // A kernel binds a buffer whole: past the device's binding limit it would read a truncated range.
            const uint64_t limit = mDevice->info().maxStorageBufferRange;
            if (limit && r.extent.bytes > limit)
                fail("buffer '", name, "': ", r.extent.bytes, " bytes (", r.extent.bytes / 1048576, " MiB) is more than one "
                     "storage buffer binding may hold on '", mDevice->info().name, "' (maxStorageBufferRange = ",
                     limit / 1048576, " MiB)");
            r.buffers[i] = mDevice->createBuffer({r.extent.bytes, gpu::MemoryType::DeviceLocal, name});
            return;
        }
        gpu::TextureDesc td;
        td.type = r.kind == ResourceKind::Texture3D ? gpu::TextureType::Texture3D : gpu::TextureType::Texture2D;
        td.width = r.extent.width;
        td.height = r.extent.height;
        td.depth = r.extent.depth;
        td.format = r.format;
        td.name = name;
        r.textures[i] = mDevice->createTexture(td);
    }

    // Stage 7: where barriers will be needed between passes (the command list inserts them with exact access
    // flags at record time), and one GPU timer slot per pass.
    void planBarriersAndTimers(ExecutionPlan& plan) {
        const size_t nr = plan.mResources.size();
        std::vector<size_t> lastWriter(nr, SIZE_MAX);
        std::vector<std::vector<size_t>> readersSinceWrite(nr);
        for (size_t pi = 0; pi < plan.mPasses.size(); ++pi) {
            auto& pp = plan.mPasses[pi];
            pp.timerScope = uint32_t(pi);
            for (const auto& b : pp.bindings) {
                if (b.previousFrame) continue;  // the other copy of the pair: no hazard within the frame
                if (b.reads && lastWriter[b.resource] != SIZE_MAX)
                    pp.hazards.push_back({b.resource, lastWriter[b.resource], HazardKind::ReadAfterWrite});
                if (b.writes) {
                    for (size_t reader : readersSinceWrite[b.resource])
                        if (reader != pi) pp.hazards.push_back({b.resource, reader, HazardKind::WriteAfterRead});
                    if (lastWriter[b.resource] != SIZE_MAX && !b.reads)
                        pp.hazards.push_back({b.resource, lastWriter[b.resource], HazardKind::WriteAfterWrite});
                }
            }
            for (const auto& b : pp.bindings) {
                if (b.previousFrame) continue;
                if (b.writes) {
                    lastWriter[b.resource] = pi;
                    readersSinceWrite[b.resource].clear();
                }
                if (b.reads && !b.writes) readersSinceWrite[b.resource].push_back(pi);
            }
        }
        plan.createTimer();
    }

    RenderGraph& mGraph;
    gpu::DevicePtr mDevice;
    CompileOptions mOptions;
    const PassRegistry& mRegistry;
    std::vector<RenderPassReflection> mReflections;
    std::vector<bool> mNeeded;
    std::vector<size_t> mOrder;
};

}  // namespace

std::unique_ptr<ExecutionPlan> compileGraph(RenderGraph& graph, gpu::DevicePtr device, const CompileOptions& options) {
    if (options.width == 0 || options.height == 0) fail(graph.label(), ": output resolution must be positive");
    return Compiler(graph, std::move(device), options).run();
}

}  // namespace ghost::graph

namespace ghost::graph {

std::string reloadPasses(RenderGraph& graph, gpu::DevicePtr device, const PassRegistry* registry) {
    const PassRegistry& reg = registry ? *registry : PassRegistry::global();
    std::string errors;
    bool any = false;
    gpu::PipelineBatch kernels(device, graph.label());
    for (auto& node : graph.passes()) {
        if (!node.instance) continue;
        const PassInfo* info = reg.find(node.type);
        if (!info) continue;
        try {
            Properties props = graph.currentProperties(node);
            auto fresh = info->factory(device, props);
            fresh->setName(node.name);
            node.instance = std::move(fresh);
            any = true;
        } catch (const Error& e) {
            errors += (errors.empty() ? "" : "\n") + std::string("pass '") + node.name + "': " + e.what();
        }
    }
    try {
        kernels.finish();
    } catch (const Error& e) {
        errors += (errors.empty() ? "" : "\n") + std::string(e.what());
    }
    if (any) graph.touch();  // recompile: reflection and resources may have changed
    return errors;
}

}  // namespace ghost::graph
