// PropertyList: a pass's properties declared once. The one list reads them from a graph file's Properties (types,
// ranges and choices checked), writes them back exactly as a graph file holds them (so load -> save round-trips),
// draws them in the editor through Ui (returning "changed") and names them for "unknown property" errors and
// --set. Each property is bound to a member of the pass; the member's value at declaration is the default.
//
//   MyPass::MyPass(gpu::DevicePtr device, const Properties& props) : RenderPass(std::move(device)) {
//       mProperties.add("spp", mSpp, "paths per pixel per frame").range(1, 4096).slider(1, 64);
//       mProperties.add("mis", mMis, {"nee", "phase", "mis"}, "which strategies reach emitters");  // a combo
//       mProperties.add("enabled", mEnabled, "reuse last frame's reservoirs");                      // a checkbox
//       mProperties.add("radius", mRadius, "spatial radius in pixels").positive().slider(1.f, 64.f, true);
//       mProperties.add("scale", mScale).drag(0.01f);                                     // no natural range
//       mProperties.add("maxBounces", mMaxBounces, "vertices per path").range(0, 1024).slider(0, 128)
//           .shownAs([this] { return double(maxBounces()); });  // std::optional: absent unless set
//       mProperties.add("frames", mFrames).positive().visibleIf([this] { return mMode == "fixed"; });
//       mProperties.read(props);  // throws e.g. "property 'spp': expected 1 to 4096, got 0"
//   }
// RenderPass::properties(), renderUI() and propertyNames() come from its mProperties; a pass that shows more
// (counters, metrics) overrides renderUI() and calls RenderPass::renderUI(ui) first.
//
// Types and widgets: bool (checkbox); int32_t, uint32_t and float (slider when slider() or both bounds are given,
// else a drag box); std::string (read-only text, or with choices a combo); std::optional<uint32_t> and
// std::optional<float> (written only when set; the UI shows shownAs() while unset). Bounds: range(lo, hi),
// min(lo), max(hi), positive() (> 0; integers >= 1); edits in the UI that break them are refused. The description
// is the third argument of add() (a string literal: a braced list there is the choices).
//
// The list is also the pass's reference: typeName(), defaultValue(), allowed() and description() are what
// `ghost-render --list-passes --properties` prints (and README's "Pass reference", generated from it by
// scripts/pass_docs.py), and help() is the editor's tooltip on each widget.
#pragma once

#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/Properties.h"
#include "core/Ui.h"

namespace ghost {

class PropertyList {
public:
    class Property {
    public:
        // Bounds the value must keep (reading fails naming them; the UI refuses edits outside them).
        Property& range(double lo, double hi);
        Property& min(double lo);
        Property& max(double hi);
        Property& positive();
        // UI: a slider over [lo, hi] (optionally logarithmic), or a drag box moving `speed` per pixel.
        Property& slider(double lo, double hi, bool logarithmic = false);
        Property& drag(float speed);
        // UI: shown only while `when` holds (e.g. a mode's parameter).
        Property& visibleIf(std::function<bool()> when);
        // UI of an optional value: what to show while it is unset (the effective default).
        Property& shownAs(std::function<double()> value);

        const std::string& name() const { return mName; }
        const std::string& description() const { return mDescription; }
        const std::vector<std::string>& choices() const { return mChoices; }
        // "bool", "int", "uint", "float", "string", "uint (optional)" or "float (optional)".
        std::string typeName() const;
        // The value at declaration as a graph file writes it (true, 3, 0.5, "hybrid"); "" for an optional unset.
        const std::string& defaultValue() const { return mDefault; }
        // The values read() accepts beyond the type: "1 to 8", "a positive number", "pairwise, defensive"; ""
        // when any value of the type is accepted.
        std::string allowed() const;
        // "uint, default 3; 1 to 8": type, default and allowed values in one line.
        std::string summary() const;
        // The description, then summary() on a line of its own (the editor's tooltip).
        std::string help() const;

    private:
        friend class PropertyList;
        using Target = std::variant<bool*, int32_t*, uint32_t*, float*, std::string*, std::optional<uint32_t>*,
                                    std::optional<float>*>;
        Property(std::string name, std::string description, Target target)
            : mName(std::move(name)), mDescription(std::move(description)), mTarget(target) {}
        void read(const Properties& props);
        void write(Properties& out) const;
        bool draw(Ui& ui);
        template <typename T>
        bool drawNumber(Ui& ui, T& value) const;
        bool isInteger() const;
        bool inBounds(double v) const;
        std::string expectation() const;  // "1 to 4096", "a positive number", ...
        void checkNumber(double v, const std::string& shown) const;
        void checkChoice(const std::string& v) const;

        std::string mName, mDescription, mDefault;
        Target mTarget;
        std::vector<std::string> mChoices;
        std::optional<double> mMin, mMax;
        bool mMinExclusive = false;
        std::optional<double> mSliderMin, mSliderMax;
        bool mLogarithmic = false;
        float mDragSpeed = 0.f;
        std::function<bool()> mVisible;
        std::function<double()> mShown;
    };

    Property& add(const std::string& name, bool& value, const char* description = "");
    Property& add(const std::string& name, int32_t& value, const char* description = "");
    Property& add(const std::string& name, uint32_t& value, const char* description = "");
    Property& add(const std::string& name, float& value, const char* description = "");
    Property& add(const std::string& name, std::string& value, const char* description = "");
    Property& add(const std::string& name, std::string& value, std::vector<std::string> choices,
                  const char* description = "");
    Property& add(const std::string& name, std::optional<uint32_t>& value, const char* description = "");
    Property& add(const std::string& name, std::optional<float>& value, const char* description = "");

    // Sets every declared property present in `props` (marking it read, so Properties::rejectUnread knows it) and
    // checks it; throws "property 'x': expected ..., got ..." on a wrong type, a value out of bounds or not a choice.
    void read(const Properties& props);
    // Every property (optional ones only when set), as a graph file holds them.
    Properties write() const;
    // Draws each visible property; true when the user changed one.
    bool renderUI(Ui& ui);
    std::vector<std::string> names() const;
    const Property* find(const std::string& name) const;
    // Every property in the order declared (for a reference of them).
    const std::deque<Property>& declared() const { return mProperties; }

private:
    Property& add(const std::string& name, Property::Target target, const char* description);
    std::deque<Property> mProperties;  // a deque: add() hands out references that later adds must not move
};

}  // namespace ghost
