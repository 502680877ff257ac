// JsonReader: checked reads of a JSON object with key-path error messages.
#include "core/JsonReader.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/Error.h"

namespace ghost {

namespace {

// SAX events that only track the key path of the value being read; parse_error records it.
struct PathTracker {
    struct Frame {
        bool array = false;
        size_t index = 0;
        std::string key;
    };
    std::vector<Frame> stack;
    std::string errorPath, errorToken, errorMessage;

    std::string path() const {
        std::string p;
        for (const Frame& f : stack) {
            if (f.array) p += "[" + std::to_string(f.index) + "]";
            else if (!f.key.empty()) p += (p.empty() ? "" : ".") + f.key;
        }
        return p.empty() ? "top level" : p;
    }
    bool value() {
        if (!stack.empty() && stack.back().array) ++stack.back().index;
        return true;
    }
    bool null() { return value(); }
    bool boolean(bool) { return value(); }
    bool number_integer(nlohmann::json::number_integer_t) { return value(); }
    bool number_unsigned(nlohmann::json::number_unsigned_t) { return value(); }
    bool number_float(nlohmann::json::number_float_t, const std::string&) { return value(); }
    bool string(std::string&) { return value(); }
    bool binary(nlohmann::json::binary_t&) { return value(); }
    bool start_object(std::size_t) {
        stack.push_back({false, 0, ""});
        return true;
    }
    bool key(std::string& k) {
        stack.back().key = k;
        return true;
    }
    bool end_object() {
        stack.pop_back();
        return value();
    }
    bool start_array(std::size_t) {
        stack.push_back({true, 0, ""});
        return true;
    }
    bool end_array() {
        stack.pop_back();
        return value();
    }
    bool parse_error(std::size_t, const std::string& token, const nlohmann::detail::exception& e) {
        errorPath = path(), errorToken = token, errorMessage = e.what();
        return false;
    }
};

}  // namespace

std::string describeJsonOutOfRange(const std::string& text) {
    PathTracker t;
    nlohmann::json::sax_parse(text, &t);
    if (t.errorPath.empty()) return "a number is out of range";
    return t.errorPath + ": the number '" + t.errorToken + "' is out of range (a double holds at most about 1.8e308)";
}

nlohmann::json parseJsonText(const std::string& text, const std::string& context) {
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        fail(context, ": not valid JSON (", e.what(), ")");
    } catch (const nlohmann::json::out_of_range&) {
        fail(context, ": ", describeJsonOutOfRange(text));
    }
}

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
    // What reaches the GPU is a float: a double beyond float's range would become infinite there.
    check(std::abs(v->get<double>()) <= double(std::numeric_limits<float>::max()), key,
          "a number within float's range (magnitude at most about 3.4e38)");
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
    for (size_t i = 0; i < 3; ++i)
        check(std::abs((*v)[i].get<double>()) <= double(std::numeric_limits<float>::max()), key,
              "an array of 3 numbers within float's range (magnitude at most about 3.4e38)");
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
