// PropertyOverride: parsing "--set PASS.PROPERTY=VALUE" (see PropertyOverride.h).
#include "core/PropertyOverride.h"

#include "core/Error.h"

namespace ghost {

PropertyOverride parsePropertyOverride(const std::string& text, const std::string& optionName) {
    PropertyOverride o;
    o.option = optionName + " " + text;
    const auto eq = text.find('=');
    const auto dot = text.find('.');
    if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq)
        fail("option ", optionName, ": expected PASS.PROPERTY=VALUE (e.g. PathTracer.spp=4), got '", text, "'");
    o.pass = text.substr(0, dot);
    o.property = text.substr(dot + 1, eq - dot - 1);
    if (o.property.find('.') != std::string::npos)
        fail("option ", optionName, ": expected PASS.PROPERTY=VALUE with one '.', got '", text, "'");
    const std::string value = text.substr(eq + 1);
    if (value.empty()) fail("option ", o.option, ": expected a value after '=' (JSON, or a bare word)");
    try {
        o.value = nlohmann::json::parse(value);
    } catch (const nlohmann::json::out_of_range&) {
        fail("option ", o.option, ": the number '", value, "' is out of range (a double holds at most about 1.8e308)");
    } catch (const nlohmann::json::parse_error& e) {
        // Text that starts like a JSON array, object or string must be one; anything else is a bare word.
        if (value.front() == '[' || value.front() == '{' || value.front() == '"')
            fail("option ", o.option, ": the value is not valid JSON: ", e.what());
        o.value = value;
    }
    return o;
}

}  // namespace ghost
