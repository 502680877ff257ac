// Properties: a pass's settings as a JSON object, read with typed getters that fail with the key and the
// expected type. It remembers which keys were read, so a constructor can reject keys it does not know
// (a typo in a graph file is an error, not a silent default).
#pragma once

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <vector>

#include "core/Error.h"

namespace ghost {

class Properties {
public:
    Properties() : mJson(nlohmann::json::object()) {}
    explicit Properties(nlohmann::json json);

    // The value at key, or def when absent. Throws naming the key when the value has the wrong type.
    template <typename T>
    T get(const std::string& key, const T& def) const {
        mRead.insert(key);
        auto it = mJson.find(key);
        if (it == mJson.end()) return def;
        return convert<T>(key, *it);
    }
    template <typename T>
    void set(const std::string& key, const T& value) {
        if constexpr (std::is_same_v<T, float>) mJson[key] = shortestDouble(value);
        else mJson[key] = value;
    }
    // The double with the shortest decimal form that reads back as this float (0.9f is written as 0.9, not as
    // 0.8999999761581421): graph files keep the numbers people typed.
    static double shortestDouble(float value);
    bool has(const std::string& key) const { return mJson.contains(key); }
    void erase(const std::string& key) { mJson.erase(key); }
    const nlohmann::json& json() const { return mJson; }
    bool operator==(const Properties& o) const { return mJson == o.mJson; }

    // Keys present but never read with get(); for "unknown property" errors.
    std::vector<std::string> unreadKeys() const;
    // Throws "<context>: unknown property 'x' (properties: a, b)" if any key was not read. The list is `known` (a
    // pass's declared properties) when given, else the keys that were read.
    void rejectUnread(const std::string& context, const std::vector<std::string>& known = {}) const;

private:
    template <typename T>
    static T convert(const std::string& key, const nlohmann::json& v);
    [[noreturn]] static void typeError(const std::string& key, const char* expected, const nlohmann::json& v);

    nlohmann::json mJson;
    mutable std::set<std::string> mRead;
};

template <typename T>
T Properties::convert(const std::string& key, const nlohmann::json& v) {
    if constexpr (std::is_same_v<T, bool>) {
        if (!v.is_boolean()) typeError(key, "true or false", v);
        return v.get<bool>();
    } else if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T>) {
        if (!v.is_number_integer() || (!v.is_number_unsigned() && v.get<int64_t>() < 0))
            typeError(key, "a non-negative integer", v);
        // Beyond T's range get<T>() would wrap silently.
        if (v.get<uint64_t>() > uint64_t(std::numeric_limits<T>::max()))
            typeError(key, "a non-negative integer within range", v);
        return v.get<T>();
    } else if constexpr (std::is_integral_v<T>) {
        if (!v.is_number_integer()) typeError(key, "an integer", v);
        const bool fits = v.is_number_unsigned() ? v.get<uint64_t>() <= uint64_t(std::numeric_limits<T>::max())
                                                 : v.get<int64_t>() >= int64_t(std::numeric_limits<T>::min()) &&
                                                       v.get<int64_t>() <= int64_t(std::numeric_limits<T>::max());
        if (!fits) typeError(key, "an integer within range", v);
        return v.get<T>();
    } else if constexpr (std::is_floating_point_v<T>) {
        if (!v.is_number()) typeError(key, "a number", v);
        // A float property beyond float's range would become infinite (what reaches the GPU is a float).
        if (!(std::abs(v.get<double>()) <= double(std::numeric_limits<T>::max())))
            typeError(key, "a number within float's range (magnitude at most about 3.4e38)", v);
        return v.get<T>();
    } else if constexpr (std::is_same_v<T, std::string>) {
        if (!v.is_string()) typeError(key, "a string", v);
        return v.get<std::string>();
    } else {
        try {
            return v.get<T>();
        } catch (const std::exception&) {
            typeError(key, "a value of another type", v);
        }
    }
}

}  // namespace ghost
