// JsonReader: typed, checked access to one JSON object of a user file. Every read records the key as known, so
// finish() can reject unknown keys; every error names the file, the key path and what was expected, e.g.
// "scene 'scenes/cloud.json': volumes[0].albedo: expected an array of 3 numbers".
#pragma once

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <vector>

#include "core/Error.h"

namespace ghost {

// nlohmann's parser throws json::out_of_range (not parse_error) for a number too large for a double, such as
// 1e400, and says nothing of where. This re-reads `text` and describes it with its key path:
// "camera.fovY: the number '1e400' is out of range (a double holds at most about 1.8e308)". Loaders catch
// json::out_of_range and fail with their file's context and this.
std::string describeJsonOutOfRange(const std::string& text);
// Parses a file's JSON text; fails "<context>: not valid JSON (...)" or, for a number beyond a double, with
// describeJsonOutOfRange's key path. `context` names the file ("scene 'scenes/cloud.json'").
nlohmann::json parseJsonText(const std::string& text, const std::string& context);

class JsonReader {
public:
    // `context` names the file ("scene 'scenes/cloud.json'"); `path` is this object's key path ("" at the root).
    JsonReader(const nlohmann::json& object, std::string context, std::string path);

    bool has(const std::string& key);
    // The raw value (nullptr when absent); marks the key as known.
    const nlohmann::json* raw(const std::string& key) { return find(key); }
    // Optional reads return `fallback` when the key is absent (or null, for strings); required reads fail.
    float getFloat(const std::string& key, float fallback);
    float requireFloat(const std::string& key);
    int getInt(const std::string& key, int fallback);
    int requireInt(const std::string& key);
    bool getBool(const std::string& key, bool fallback);
    std::string getString(const std::string& key, const std::string& fallback);
    std::string requireString(const std::string& key);
    // An array of 3 numbers, as any type built by V3{x, y, z} (the scene's float3, std::array<float, 3>).
    template <typename V3>
    V3 getFloat3(const std::string& key, V3 fallback) {
        float v[3];
        if (!readFloat3(key, v)) return fallback;
        return V3{v[0], v[1], v[2]};
    }
    template <typename V3>
    V3 requireFloat3(const std::string& key) {
        if (!has(key)) failAt(key, "missing (expected an array of 3 numbers)");
        return getFloat3<V3>(key, V3{});
    }
    // Reads an array of 3 numbers into out; false when the key is absent; fails on a bad value.
    bool readFloat3(const std::string& key, float out[3]);
    // A child object or array element reader (the child is required to be an object).
    JsonReader object(const std::string& key);
    // The elements of an array (empty when the key is absent); fails when the value is not an array.
    const nlohmann::json* array(const std::string& key);
    // Reader for element i of an array value at `key` (path "key[i]").
    JsonReader element(const std::string& key, size_t i);

    // Checks range constraints: fails with "expected <what>" unless ok.
    void check(bool ok, const std::string& key, const std::string& what) const;
    [[noreturn]] void failAt(const std::string& key, const std::string& what) const;
    // Rejects keys never asked for, listing the keys this object accepts.
    void finish() const;

    std::string keyPath(const std::string& key) const { return mPath.empty() ? key : mPath + "." + key; }
    const std::string& context() const { return mContext; }

private:
    const nlohmann::json* find(const std::string& key);

    const nlohmann::json& mObject;
    std::string mContext;
    std::string mPath;
    std::set<std::string> mKnown;
};

}  // namespace ghost
