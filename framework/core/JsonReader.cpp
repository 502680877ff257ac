// JsonReader: checked reads of a JSON object with key-path error messages.
#include "core/JsonReader.h"

#include <cmath>

#include "core/Error.h"

namespace ghost {

JsonReader::JsonReader(const nlohmann::json& object, std::string context, std::string path)
    : mObject(object), mContext(std::move(context)), mPath(std::move(path)) {
    if (!mObject.is_object()) fail(mContext, ": ", mPath.empty() ? "top level" : mPath, ": expected an object");
}

const nlohmann::json* JsonReader::find(const std::string& key) {
    mKnown.insert(key);
    auto it = mObject.find(key);
    return it == mObject.end() ? nullptr : &*it;
}

bool JsonReader::has(const std::string& key) {
    const nlohmann::json* v = find(key);
    return v && !v->is_null();
}

void JsonReader::failAt(const std::string& key, const std::string& what) const {
    fail(mContext, ": ", keyPath(key), ": ", what);
}

void JsonReader::check(bool ok, const std::string& key, const std::string& what) const {
    if (!ok) failAt(key, "expected " + what);
}

float JsonReader::getFloat(const std::string& key, float fallback) {
    const nlohmann::json* v = find(key);
    if (!v) return fallback;
    check(v->is_number() && std::isfinite(v->get<double>()), key, "a number");
    return v->get<float>();
}

float JsonReader::requireFloat(const std::string& key) {
    if (!has(key)) failAt(key, "missing (expected a number)");
    return getFloat(key, 0.f);
}

int JsonReader::getInt(const std::string& key, int fallback) {
    const nlohmann::json* v = find(key);
    if (!v) return fallback;
    check(v->is_number_integer(), key, "an integer");
    return v->get<int>();
}

int JsonReader::requireInt(const std::string& key) {
    if (!has(key)) failAt(key, "missing (expected an integer)");
    return getInt(key, 0);
}

bool JsonReader::getBool(const std::string& key, bool fallback) {
    const nlohmann::json* v = find(key);
    if (!v) return fallback;
    check(v->is_boolean(), key, "true or false");
    return v->get<bool>();
}

std::string JsonReader::getString(const std::string& key, const std::string& fallback) {
    const nlohmann::json* v = find(key);
    if (!v || v->is_null()) return fallback;
    check(v->is_string(), key, "a string");
    return v->get<std::string>();
}

std::string JsonReader::requireString(const std::string& key) {
    if (!has(key)) failAt(key, "missing (expected a string)");
    return getString(key, "");
}

bool JsonReader::readFloat3(const std::string& key, float out[3]) {
    const nlohmann::json* v = find(key);
    if (!v) return false;
    bool ok = v->is_array() && v->size() == 3;
    for (size_t i = 0; ok && i < 3; ++i) ok = (*v)[i].is_number() && std::isfinite((*v)[i].get<double>());
    check(ok, key, "an array of 3 numbers");
    for (int i = 0; i < 3; ++i) out[i] = (*v)[i].get<float>();
    return true;
}

JsonReader JsonReader::object(const std::string& key) {
    const nlohmann::json* v = find(key);
    if (!v) failAt(key, "missing (expected an object)");
    check(v->is_object(), key, "an object");
    return JsonReader(*v, mContext, keyPath(key));
}

const nlohmann::json* JsonReader::array(const std::string& key) {
    const nlohmann::json* v = find(key);
    if (!v) return nullptr;
    check(v->is_array(), key, "an array");
    return v;
}

JsonReader JsonReader::element(const std::string& key, size_t i) {
    const nlohmann::json* v = array(key);
    GHOST_ASSERT(v && i < v->size(), "element out of range");
    const std::string path = keyPath(key) + "[" + std::to_string(i) + "]";
    if (!(*v)[i].is_object()) fail(mContext, ": ", path, ": expected an object");
    return JsonReader((*v)[i], mContext, path);
}

void JsonReader::finish() const {
    for (auto it = mObject.begin(); it != mObject.end(); ++it) {
        if (mKnown.count(it.key())) continue;
        std::string known;
        for (const auto& k : mKnown) known += (known.empty() ? "" : ", ") + k;
        failAt(it.key(), "unknown key (expected one of: " + known + ")");
    }
}

}  // namespace ghost
