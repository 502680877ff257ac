// RenderGraph: passes by name, edges between their fields ("A.out" -> "B.in") or between passes (execution
// order only: "A" -> "B"), and the marked outputs. It is the editable description; GraphCompiler turns it
// into an ExecutionPlan. Pass instances live here, so their edited properties survive recompiles.
//
// A history edge ("Spatial.reservoirs" -> "Temporal.prevReservoirs", history) feeds an input with what the source
// output held at the end of the previous frame: it may run from a later pass to an earlier one (ReSTIR's temporal
// pass reads the reservoirs the spatial pass wrote), takes no part in ordering or the cycle check, and makes the
// source's resource a pair the plan swaps every frame (see GraphCompiler.h for the rules).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/Properties.h"
#include "core/PropertyOverride.h"
#include "graph/RenderPass.h"

namespace ghost::graph {

struct Edge {
    std::string fromPass, fromField;  // fromField "" for an execution-order edge
    std::string toPass, toField;
    bool history = false;  // the input reads the previous frame's copy of the output
    bool isExecutionOrder() const { return fromField.empty(); }
    std::string from() const { return fromField.empty() ? fromPass : fromPass + "." + fromField; }
    std::string to() const { return toField.empty() ? toPass : toPass + "." + toField; }
    // "edge 'A.out' -> 'B.in'" or "history edge 'A.out' -> 'B.in'", for messages.
    std::string label() const {
        return std::string(history ? "history " : "") + "edge '" + from() + "' -> '" + to() + "'";
    }
    bool operator==(const Edge&) const = default;
};

struct FieldRef {
    std::string pass, field;
    std::string str() const { return pass + "." + field; }
    bool operator==(const FieldRef&) const = default;
};

struct PassNode {
    std::string name, type;
    Properties properties;               // as given; the instance's properties() once it exists
    std::unique_ptr<RenderPass> instance;  // made by the compiler's first stage
    std::vector<std::string> overrides;    // "--set A.k=v" options applied to `properties`, for error messages
};

class RenderGraph {
public:
    explicit RenderGraph(std::string name = "graph") : mName(std::move(name)) {}
    RenderGraph(RenderGraph&&) = default;
    RenderGraph& operator=(RenderGraph&&) = default;

    void addPass(const std::string& name, const std::string& type, Properties properties = {});
    void removePass(const std::string& name);
    // "A.out" -> "B.in" connects fields; "A" -> "B" orders passes without a resource. With history, B.in reads what
    // A.out held at the end of the previous frame (fields only).
    void addEdge(const std::string& from, const std::string& to, bool history = false);
    void removeEdge(const std::string& from, const std::string& to);
    void markOutput(const std::string& field);
    void unmarkOutput(const std::string& field);
    // Replaces a pass's properties; its instance is rebuilt at the next compile.
    void setPassProperties(const std::string& name, Properties properties);
    // Sets one property of a pass (ghost-render / ghost-editor --set), remembering the option for the error the
    // pass gives if it refuses the value. Fails listing the graph's passes when it has no such pass.
    void overrideProperty(const PropertyOverride& o);
    std::string passNames() const;  // "A, B" ("none"), for messages

    const std::string& name() const { return mName; }
    void setName(std::string name) { mName = std::move(name); }
    const std::string& description() const { return mDescription; }
    void setDescription(std::string d) { mDescription = std::move(d); }
    // The file the graph came from, for error messages ("" for graphs built in code).
    const std::string& sourceFile() const { return mSourceFile; }
    void setSourceFile(std::string f) { mSourceFile = std::move(f); }
    // "graph 'graphs/x.json'" or "graph 'name'": the prefix of every error about this graph.
    std::string label() const;

    const std::vector<PassNode>& passes() const { return mPasses; }
    std::vector<PassNode>& passes() { return mPasses; }
    const PassNode* findPass(const std::string& name) const;
    PassNode* findPass(const std::string& name);
    RenderPass* passInstance(const std::string& name);
    const std::vector<Edge>& edges() const { return mEdges; }
    const std::vector<FieldRef>& outputs() const { return mOutputs; }
    // The pass's current properties: its instance's if it has one, else those it was given.
    Properties currentProperties(const PassNode& node) const;

    // Bumped by every structural change; a plan compiled at another version is stale.
    uint64_t version() const { return mVersion; }
    void touch() { ++mVersion; }

    static FieldRef parseFieldRef(const std::string& text, const std::string& context);

private:
    std::string mName, mDescription, mSourceFile;
    std::vector<PassNode> mPasses;
    std::vector<Edge> mEdges;
    std::vector<FieldRef> mOutputs;
    uint64_t mVersion = 1;
};

}  // namespace ghost::graph
