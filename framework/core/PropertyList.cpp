// PropertyList: declared properties read, checked, written and drawn (see PropertyList.h).
#include "core/PropertyList.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace ghost {

namespace {

template <typename T>
struct IsOptional : std::false_type {};
template <typename T>
struct IsOptional<std::optional<T>> : std::true_type {};

// Bounds as a user reads them: integers without a decimal point.
std::string formatBound(double v) {
    if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(int64_t(v));
    return detail::concat(v);
}

// "a, b or c"
std::string joinChoices(const std::vector<std::string>& choices) {
    std::string s;
    for (size_t i = 0; i < choices.size(); ++i)
        s += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
    return s;
}

}  // namespace

using Property = PropertyList::Property;

Property& Property::range(double lo, double hi) {
    mMin = lo;
    mMax = hi;
    mMinExclusive = false;
    return *this;
}

Property& Property::min(double lo) {
    mMin = lo;
    mMinExclusive = false;
    return *this;
}

Property& Property::max(double hi) {
    mMax = hi;
    return *this;
}

Property& Property::positive() {
    mMin = isInteger() ? 1.0 : 0.0;
    mMinExclusive = !isInteger();
    return *this;
}

Property& Property::slider(double lo, double hi, bool logarithmic) {
    mSliderMin = lo;
    mSliderMax = hi;
    mLogarithmic = logarithmic;
    return *this;
}

Property& Property::drag(float speed) {
    mDragSpeed = speed;
    return *this;
}

Property& Property::visibleIf(std::function<bool()> when) {
    mVisible = std::move(when);
    return *this;
}

Property& Property::shownAs(std::function<double()> value) {
    mShown = std::move(value);
    return *this;
}

bool Property::isInteger() const {
    return std::holds_alternative<int32_t*>(mTarget) || std::holds_alternative<uint32_t*>(mTarget) ||
           std::holds_alternative<std::optional<uint32_t>*>(mTarget);
}

bool Property::inBounds(double v) const {
    if (mMin && !(mMinExclusive ? v > *mMin : v >= *mMin)) return false;
    if (mMax && !(v <= *mMax)) return false;
    return true;
}

std::string Property::expectation() const {
    const std::string noun = isInteger() ? "integer" : "number";
    if (mMin && mMax)
        return mMinExclusive ? "more than " + formatBound(*mMin) + " and at most " + formatBound(*mMax)
                             : formatBound(*mMin) + " to " + formatBound(*mMax);
    if (mMin) {
        if (*mMin == 0) return (mMinExclusive ? "a positive " : "a non-negative ") + noun;
        if (*mMin == 1 && isInteger() && !mMinExclusive) return "a positive integer";
        return (mMinExclusive ? "more than " : "at least ") + formatBound(*mMin);
    }
    if (mMax) return "at most " + formatBound(*mMax);
    return "a" + std::string(isInteger() ? "n " : " ") + noun;
}

void Property::checkNumber(double v, const std::string& shown) const {
    if (!inBounds(v)) fail("property '", mName, "': expected ", expectation(), ", got ", shown);
}

void Property::checkChoice(const std::string& v) const {
    if (!mChoices.empty() && std::find(mChoices.begin(), mChoices.end(), v) == mChoices.end())
        fail("property '", mName, "': expected ", joinChoices(mChoices), ", got \"", v, "\"");
}

void Property::read(const Properties& props) {
    auto check = [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::string>)
            checkChoice(v);
        else if constexpr (!std::is_same_v<T, bool>)
            checkNumber(double(v), detail::concat(v));
    };
    std::visit(
        [&](auto* target) {
            using T = std::remove_pointer_t<decltype(target)>;
            if constexpr (IsOptional<T>::value) {
                using V = typename T::value_type;
                const bool present = props.has(mName);
                const V v = props.get<V>(mName, V{});  // marks the key as known even when absent
                if (!present) return;
                check(v);
                *target = v;
            } else {
                const T v = props.get<T>(mName, *target);
                check(v);
                *target = v;
            }
        },
        mTarget);
}

void Property::write(Properties& out) const {
    std::visit(
        [&](auto* target) {
            using T = std::remove_pointer_t<decltype(target)>;
            if constexpr (IsOptional<T>::value) {
                if (*target) out.set(mName, **target);
            } else {
                out.set(mName, *target);
            }
        },
        mTarget);
}

// A slider over the slider range (else the bounds, when both are given), else a drag box; an edit outside the
// bounds is refused, so the UI never makes a value that read() would reject.
template <typename T>
bool Property::drawNumber(Ui& ui, T& value) const {
    const bool slider = mSliderMin || (mMin && mMax);
    const double lo = mSliderMin ? *mSliderMin : mMin.value_or(0.0);
    const double hi = mSliderMax ? *mSliderMax : mMax.value_or(0.0);
    if constexpr (std::is_floating_point_v<T>) {
        float v = float(value);
        const bool changed = slider ? ui.sliderFloat(mName, v, float(lo), float(hi), mLogarithmic)
                                    : ui.dragFloat(mName, v, mDragSpeed > 0.f ? mDragSpeed : 0.01f,
                                                   float(mMin.value_or(0.0)), float(mMax.value_or(0.0)));
        if (!changed || !inBounds(v)) return false;
        value = T(v);
    } else {
        int v = int(value);
        const bool changed = slider ? ui.sliderInt(mName, v, int(lo), int(hi))
                                    : ui.dragInt(mName, v, mDragSpeed > 0.f ? mDragSpeed : 1.f, int(mMin.value_or(0.0)),
                                                 int(mMax.value_or(0.0)));
        if (!changed || !inBounds(v) || (std::is_unsigned_v<T> && v < 0)) return false;
        value = T(v);
    }
    return true;
}

bool Property::draw(Ui& ui) {
    if (mVisible && !mVisible()) return false;
    const bool changed = std::visit(
        [&](auto* target) -> bool {
            using T = std::remove_pointer_t<decltype(target)>;
            if constexpr (std::is_same_v<T, bool>) {
                return ui.checkbox(mName, *target);
            } else if constexpr (std::is_same_v<T, std::string>) {
                if (!mChoices.empty()) return ui.combo(mName, *target, mChoices);
                ui.text(mName + ": " + (target->empty() ? std::string("(none)") : *target));
                return false;
            } else if constexpr (IsOptional<T>::value) {
                using V = typename T::value_type;
                V shown = *target ? **target : mShown ? V(mShown()) : V{};
                if (!drawNumber(ui, shown)) return false;
                *target = shown;
                return true;
            } else {
                return drawNumber(ui, *target);
            }
        },
        mTarget);
    ui.tooltip(help());
    return changed;
}

std::string Property::typeName() const {
    return std::visit(
        [](auto* target) -> std::string {
            using T = std::remove_pointer_t<decltype(target)>;
            if constexpr (std::is_same_v<T, bool>)
                return "bool";
            else if constexpr (std::is_same_v<T, int32_t>)
                return "int";
            else if constexpr (std::is_same_v<T, uint32_t>)
                return "uint";
            else if constexpr (std::is_same_v<T, float>)
                return "float";
            else if constexpr (std::is_same_v<T, std::string>)
                return "string";
            else if constexpr (std::is_same_v<T, std::optional<uint32_t>>)
                return "uint (optional)";
            else
                return "float (optional)";
        },
        mTarget);
}

std::string Property::allowed() const {
    if (!mChoices.empty()) {
        std::string s;
        for (const auto& c : mChoices) s += (s.empty() ? "" : ", ") + c;
        return s;
    }
    return mMin || mMax ? expectation() : "";
}

std::string Property::summary() const {
    const std::string s = typeName() + (mDefault.empty() ? ", unset by default" : ", default " + mDefault);
    const std::string a = allowed();
    return a.empty() ? s : s + "; " + a;
}

std::string Property::help() const {
    return mDescription.empty() ? summary() : mDescription + "\n" + summary();
}

Property& PropertyList::add(const std::string& name, Property::Target target, const char* description) {
    GHOST_ASSERT(!find(name), "property '", name, "' declared twice");
    mProperties.push_back(Property(name, description, target));
    Property& p = mProperties.back();
    Properties declared;
    p.write(declared);
    if (declared.has(name)) p.mDefault = declared.json().at(name).dump();
    return p;
}

Property& PropertyList::add(const std::string& n, bool& v, const char* d) {
    return add(n, &v, d);
}
Property& PropertyList::add(const std::string& n, int32_t& v, const char* d) {
    return add(n, &v, d);
}
Property& PropertyList::add(const std::string& n, uint32_t& v, const char* d) {
    return add(n, &v, d);
}
Property& PropertyList::add(const std::string& n, float& v, const char* d) {
    return add(n, &v, d);
}
Property& PropertyList::add(const std::string& n, std::string& v, const char* d) {
    return add(n, &v, d);
}
Property& PropertyList::add(const std::string& n, std::optional<uint32_t>& v, const char* d) {
    return add(n, &v, d);
}
Property& PropertyList::add(const std::string& n, std::optional<float>& v, const char* d) {
    return add(n, &v, d);
}

Property& PropertyList::add(const std::string& name, std::string& value, std::vector<std::string> choices,
                            const char* description) {
    GHOST_ASSERT(!choices.empty(), "property '", name, "': an empty list of choices");
    Property& p = add(name, &value, description);
    p.mChoices = std::move(choices);
    return p;
}

void PropertyList::read(const Properties& props) {
    for (auto& p : mProperties) p.read(props);
}

Properties PropertyList::write() const {
    Properties out;
    for (const auto& p : mProperties) p.write(out);
    return out;
}

bool PropertyList::renderUI(Ui& ui) {
    bool changed = false;
    for (auto& p : mProperties) changed |= p.draw(ui);
    return changed;
}

std::vector<std::string> PropertyList::names() const {
    std::vector<std::string> out;
    for (const auto& p : mProperties) out.push_back(p.name());
    return out;
}

const Property* PropertyList::find(const std::string& name) const {
    for (const auto& p : mProperties)
        if (p.name() == name) return &p;
    return nullptr;
}

}  // namespace ghost
