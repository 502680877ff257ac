#include "core/Properties.h"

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

void Properties::rejectUnread(const std::string& context) const {
    auto unread = unreadKeys();
    if (unread.empty()) return;
    std::string known;
    for (const auto& k : mRead) known += (known.empty() ? "" : ", ") + k;
    fail(context, ": unknown property '", unread.front(), "' (properties: ", known.empty() ? "none" : known, ")");
}

void Properties::typeError(const std::string& key, const char* expected, const nlohmann::json& v) {
    fail("property '", key, "': expected ", expected, ", got ", v.dump());
}

}  // namespace ghost
