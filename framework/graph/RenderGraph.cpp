#include "graph/RenderGraph.h"

#include <algorithm>

namespace ghost::graph {

namespace {

bool validName(const std::string& s) {
    if (s.empty()) return false;
    for (char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
    return true;
}

}  // namespace

std::string RenderGraph::label() const {
    return mSourceFile.empty() ? "graph '" + mName + "'" : "graph '" + mSourceFile + "'";
}

FieldRef RenderGraph::parseFieldRef(const std::string& text, const std::string& context) {
    auto dot = text.find('.');
    if (dot == std::string::npos || text.find('.', dot + 1) != std::string::npos)
        fail(context, ": '", text, "' is not of the form Pass.field");
    FieldRef r{text.substr(0, dot), text.substr(dot + 1)};
    if (!validName(r.pass) || !validName(r.field)) fail(context, ": '", text, "' is not of the form Pass.field");
    return r;
}

void RenderGraph::addPass(const std::string& name, const std::string& type, Properties properties) {
    if (!validName(name)) fail(label(), ": pass name '", name, "' must be letters, digits, '_' or '-'");
    if (findPass(name)) fail(label(), ": a pass named '", name, "' already exists");
    if (type.empty()) fail(label(), ": pass '", name, "' has no type");
    mPasses.push_back({name, type, std::move(properties), nullptr, {}});
    touch();
}

void RenderGraph::removePass(const std::string& name) {
    auto it = std::find_if(mPasses.begin(), mPasses.end(), [&](const PassNode& n) { return n.name == name; });
    if (it == mPasses.end()) fail(label(), ": no pass '", name, "' to remove");
    mPasses.erase(it);
    std::erase_if(mEdges, [&](const Edge& e) { return e.fromPass == name || e.toPass == name; });
    std::erase_if(mOutputs, [&](const FieldRef& o) { return o.pass == name; });
    touch();
}

void RenderGraph::addEdge(const std::string& from, const std::string& to, bool history) {
    Edge e;
    const bool fromField = from.find('.') != std::string::npos, toField = to.find('.') != std::string::npos;
    if (fromField != toField)
        fail(label(), ": edge '", from, "' -> '", to, "' mixes a field and a pass (use A.out -> B.in, or A -> B)");
    if (history && !fromField)
        fail(label(), ": history edge '", from, "' -> '", to, "' must join two fields (A.out -> B.in)");
    if (fromField) {
        auto a = parseFieldRef(from, label() + ": edge source");
        auto b = parseFieldRef(to, label() + ": edge destination");
        e = {a.pass, a.field, b.pass, b.field};
    } else {
        if (!validName(from) || !validName(to)) fail(label(), ": edge '", from, "' -> '", to, "' has a bad pass name");
        e = {from, "", to, ""};
    }
    e.history = history;
    if (std::find(mEdges.begin(), mEdges.end(), e) != mEdges.end())
        fail(label(), ": edge '", from, "' -> '", to, "' already exists");
    mEdges.push_back(e);
    touch();
}

void RenderGraph::removeEdge(const std::string& from, const std::string& to) {
    auto before = mEdges.size();
    std::erase_if(mEdges, [&](const Edge& e) { return e.from() == from && e.to() == to; });
    if (mEdges.size() == before) fail(label(), ": no edge '", from, "' -> '", to, "' to remove");
    touch();
}

void RenderGraph::markOutput(const std::string& field) {
    auto r = parseFieldRef(field, label() + ": output");
    if (std::find(mOutputs.begin(), mOutputs.end(), r) != mOutputs.end())
        fail(label(), ": output '", field, "' is already marked");
    mOutputs.push_back(r);
    touch();
}

void RenderGraph::unmarkOutput(const std::string& field) {
    auto before = mOutputs.size();
    std::erase_if(mOutputs, [&](const FieldRef& o) { return o.str() == field; });
    if (mOutputs.size() == before) fail(label(), ": output '", field, "' is not marked");
    touch();
}

void RenderGraph::setPassProperties(const std::string& name, Properties properties) {
    PassNode* n = findPass(name);
    if (!n) fail(label(), ": no pass '", name, "'");
    n->properties = std::move(properties);
    n->instance.reset();
    touch();
}

void RenderGraph::overrideProperty(const PropertyOverride& o) {
    PassNode* n = findPass(o.pass);
    if (!n) fail(o.option, ": ", label(), " has no pass '", o.pass, "' (passes: ", passNames(), ")");
    Properties p = currentProperties(*n);
    p.set(o.property, o.value);
    setPassProperties(o.pass, std::move(p));
    n->overrides.push_back(o.option);
}

std::string RenderGraph::passNames() const {
    std::string s;
    for (const auto& n : mPasses) s += (s.empty() ? "" : ", ") + n.name;
    return s.empty() ? "none" : s;
}

const PassNode* RenderGraph::findPass(const std::string& name) const {
    for (const auto& n : mPasses)
        if (n.name == name) return &n;
    return nullptr;
}

PassNode* RenderGraph::findPass(const std::string& name) {
    for (auto& n : mPasses)
        if (n.name == name) return &n;
    return nullptr;
}

RenderPass* RenderGraph::passInstance(const std::string& name) {
    PassNode* n = findPass(name);
    return n ? n->instance.get() : nullptr;
}

Properties RenderGraph::currentProperties(const PassNode& node) const {
    return node.instance ? node.instance->properties() : node.properties;
}

}  // namespace ghost::graph
