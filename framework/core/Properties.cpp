#include "core/Properties.h"

#include <charconv>
#include <cmath>

namespace ghost {

Properties::Properties(nlohmann::json json) : mJson(std::move(json)) {
    if (mJson.is_null()) mJson = nlohmann::json::object();
    if (!mJson.is_object()) fail("properties: expected a JSON object, got ", mJson.dump());
}

std::vector<std::string> Properties::unreadKeys() const {
    std::vector<std::string> out;
    for (auto it = mJson.begin(); it != mJson.end(); ++it)
        if (!mRead.count(it.key())) out.push_back(it.key());
    return out;
}

void Properties::rejectUnread(const std::string& context, const std::vector<std::string>& known) const {
    auto unread = unreadKeys();
    if (unread.empty()) return;
    std::string names;
    if (known.empty())
        for (const auto& k : mRead) names += (names.empty() ? "" : ", ") + k;
    for (const auto& k : known) names += (names.empty() ? "" : ", ") + k;
    fail(context, ": unknown property '", unread.front(), "' (properties: ", names.empty() ? "none" : names, ")");
}

void Properties::typeError(const std::string& key, const char* expected, const nlohmann::json& v) {
    fail("property '", key, "': expected ", expected, ", got ", v.dump());
}

double Properties::shortestDouble(float value) {
    if (!std::isfinite(value)) return double(value);
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof(buf), value);  // shortest round-trip form of the float
    double out = double(value);
    std::from_chars(buf, r.ptr, out);
    return out;
}

}  // namespace ghost
