// PropertyList: one declaration reads, checks, writes and draws a pass's properties; PropertyOverride parses --set.
#include <gtest/gtest.h>

#include <map>

#include "core/Error.h"
#include "core/PropertyList.h"
#include "core/PropertyOverride.h"

using namespace ghost;

namespace {

// Settings of a pass-like object, declared the way a pass declares them.
struct Settings {
    uint32_t spp = 1;
    std::string mis = "mis";
    bool enabled = true;
    float radius = 8.f;
    float scale = 1.f;
    int32_t offset = -2;
    std::string file;
    std::optional<uint32_t> maxBounces;
    std::string mode = "infinite";
    uint32_t frames = 64;
    PropertyList list;

    Settings() {
        list.add("spp", spp, "paths per pixel per frame").range(1, 4096).slider(1, 64);
        list.add("mis", mis, {"nee", "phase", "mis"}, "strategies");
        list.add("enabled", enabled);
        list.add("radius", radius).positive().slider(1.0, 64.0, true);
        list.add("scale", scale).drag(0.5f);
        list.add("offset", offset).min(-8).max(8);
        list.add("file", file, "an EXR");
        list.add("maxBounces", maxBounces).max(1024).slider(0, 128).shownAs([] { return 8.0; });
        list.add("mode", mode, {"infinite", "fixed"});
        list.add("frames", frames).positive().visibleIf([this] { return mode == "fixed"; });
    }
};

Properties props(const nlohmann::json& j) {
    return Properties(j);
}

std::string readError(const nlohmann::json& j) {
    Settings s;
    try {
        s.list.read(props(j));
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "expected an error for " << j.dump();
    return "";
}

// A Ui that records what was drawn and applies scripted edits by label.
class ScriptedUi : public Ui {
public:
    std::map<std::string, nlohmann::json> edits;
    std::vector<std::string> drawn;  // "kind label"
    std::map<std::string, std::pair<double, double>> ranges;

    bool checkbox(const std::string& label, bool& v) override { return apply("checkbox", label, v); }
    bool sliderFloat(const std::string& label, float& v, float lo, float hi, bool) override {
        ranges[label] = {lo, hi};
        return apply("sliderFloat", label, v);
    }
    bool sliderInt(const std::string& label, int& v, int lo, int hi) override {
        ranges[label] = {lo, hi};
        return apply("sliderInt", label, v);
    }
    bool dragFloat(const std::string& label, float& v, float, float, float) override {
        return apply("dragFloat", label, v);
    }
    bool dragInt(const std::string& label, int& v, float, int, int) override { return apply("dragInt", label, v); }
    bool combo(const std::string& label, std::string& v, const std::vector<std::string>&) override {
        return apply("combo", label, v);
    }
    bool color(const std::string&, float*) override { return false; }
    void text(const std::string& t) override { drawn.push_back("text " + t); }
    void tooltip(const std::string& t) override { tooltips[drawn.empty() ? "" : drawn.back()] = t; }
    std::map<std::string, std::string> tooltips;  // by the widget drawn last ("kind label")

private:
    template <typename T>
    bool apply(const char* kind, const std::string& label, T& v) {
        drawn.push_back(std::string(kind) + " " + label);
        auto it = edits.find(label);
        if (it == edits.end()) return false;
        v = it->second.get<T>();
        return true;
    }
};

bool drawn(const ScriptedUi& ui, const std::string& what) {
    return std::find(ui.drawn.begin(), ui.drawn.end(), what) != ui.drawn.end();
}

}  // namespace

TEST(PropertyList, DefaultsAreTheMembersAndWriteRoundTrips) {
    Settings s;
    s.list.read(Properties());
    const nlohmann::json defaults = s.list.write().json();
    EXPECT_EQ(defaults, nlohmann::json::parse(R"({"spp": 1, "mis": "mis", "enabled": true, "radius": 8.0,
        "scale": 1.0, "offset": -2, "file": "", "mode": "infinite", "frames": 64})"))
        << "an unset optional is not written";

    const nlohmann::json given = nlohmann::json::parse(R"({"spp": 16, "mis": "nee", "enabled": false,
        "radius": 2.5, "scale": -3.0, "offset": 7, "file": "ref.exr", "maxBounces": 3, "mode": "fixed", "frames": 5})");
    Settings t;
    Properties p = props(given);
    t.list.read(p);
    EXPECT_EQ(t.spp, 16u);
    EXPECT_EQ(t.mis, "nee");
    EXPECT_FALSE(t.enabled);
    EXPECT_EQ(t.radius, 2.5f);
    EXPECT_EQ(t.offset, 7);
    EXPECT_EQ(t.file, "ref.exr");
    EXPECT_EQ(t.maxBounces, 3u);
    EXPECT_TRUE(p.unreadKeys().empty()) << "every declared key counts as read";
    EXPECT_EQ(t.list.write().json(), given) << "write() must give back exactly what was read";
}

TEST(PropertyList, BadValuesNameThePropertyAndWhatWasExpected) {
    EXPECT_EQ(readError({{"spp", 0}}), "property 'spp': expected 1 to 4096, got 0");
    EXPECT_EQ(readError({{"spp", 5000}}), "property 'spp': expected 1 to 4096, got 5000");
    EXPECT_EQ(readError({{"spp", -1}}), "property 'spp': expected a non-negative integer, got -1");
    EXPECT_EQ(readError({{"mis", "both"}}), "property 'mis': expected nee, phase or mis, got \"both\"");
    EXPECT_EQ(readError({{"mode", 3}}), "property 'mode': expected a string, got 3");
    EXPECT_EQ(readError({{"enabled", 1}}), "property 'enabled': expected true or false, got 1");
    EXPECT_EQ(readError({{"radius", 0}}), "property 'radius': expected a positive number, got 0");
    EXPECT_EQ(readError({{"offset", 9}}), "property 'offset': expected -8 to 8, got 9");
    EXPECT_EQ(readError({{"maxBounces", 2000}}), "property 'maxBounces': expected at most 1024, got 2000");
    EXPECT_EQ(readError({{"frames", 0}}), "property 'frames': expected a positive integer, got 0");
    // Beyond the member's type: a uint32 would wrap, a float would become infinite on the GPU.
    EXPECT_EQ(readError({{"spp", 4294967297ull}}),
              "property 'spp': expected a non-negative integer within range, got 4294967297");
    EXPECT_EQ(readError({{"offset", 3000000000ll}}), "property 'offset': expected an integer within range, got 3000000000");
    EXPECT_EQ(readError({{"scale", 1e39}}),
              "property 'scale': expected a number within float's range (magnitude at most about 3.4e38), got 1e+39");
}

TEST(PropertyList, UnknownKeysAreRejectedListingTheDeclaredNames) {
    Settings s;
    Properties p = props({{"sp", 4}});
    s.list.read(p);
    EXPECT_EQ(s.list.names(), (std::vector<std::string>{"spp", "mis", "enabled", "radius", "scale", "offset", "file",
                                                        "maxBounces", "mode", "frames"}));
    try {
        p.rejectUnread("pass 'PT' (PathTracer)", s.list.names());
        FAIL() << "an unknown key must be refused";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "pass 'PT' (PathTracer): unknown property 'sp' (properties: spp, mis, enabled, "
                  "radius, scale, offset, file, maxBounces, mode, frames)");
    }
}

TEST(PropertyList, DrawsEachKindAndReportsChanges) {
    Settings s;
    ScriptedUi ui;
    EXPECT_FALSE(s.list.renderUI(ui)) << "nothing edited";
    for (const char* w : {"sliderInt spp", "combo mis", "checkbox enabled", "sliderFloat radius", "dragFloat scale",
                          "sliderInt offset", "text file: (none)", "sliderInt maxBounces", "combo mode"})
        EXPECT_TRUE(drawn(ui, w)) << w;
    EXPECT_FALSE(drawn(ui, "dragInt frames")) << "hidden while mode is not fixed";
    EXPECT_EQ(ui.ranges["spp"], (std::pair<double, double>{1, 64})) << "the slider range, not the bounds";
    EXPECT_EQ(ui.ranges["offset"], (std::pair<double, double>{-8, 8})) << "no slider range: the bounds";

    ScriptedUi edit;
    edit.edits = {{"spp", 4}, {"mis", "nee"}, {"maxBounces", 12}, {"mode", "fixed"}};
    EXPECT_TRUE(s.list.renderUI(edit));
    EXPECT_EQ(s.spp, 4u);
    EXPECT_EQ(s.mis, "nee");
    EXPECT_EQ(s.maxBounces, 12u) << "an edit sets the optional";
    EXPECT_EQ(s.list.write().json()["maxBounces"], 12);
    ScriptedUi after;
    s.list.renderUI(after);
    EXPECT_TRUE(drawn(after, "dragInt frames")) << "shown once mode is fixed (a drag box: no upper bound)";
}

TEST(PropertyList, EditsOutsideTheBoundsAreRefused) {
    Settings s;
    ScriptedUi ui;
    ui.edits = {{"spp", 0}, {"radius", -1.f}, {"offset", 20}};
    EXPECT_FALSE(s.list.renderUI(ui));
    EXPECT_EQ(s.spp, 1u);
    EXPECT_EQ(s.radius, 8.f);
    EXPECT_EQ(s.offset, -2);
}

TEST(PropertyList, DescribesTypeDefaultAndAllowedValues) {
    Settings s;
    s.list.read(props({{"spp", 16}, {"mis", "nee"}, {"maxBounces", 3}}));
    struct Expected {
        const char *name, *type, *def, *allowed;
    };
    for (const Expected& e :
         {Expected{"spp", "uint", "1", "1 to 4096"}, Expected{"mis", "string", "\"mis\"", "nee, phase, mis"},
          Expected{"enabled", "bool", "true", ""}, Expected{"radius", "float", "8.0", "a positive number"},
          Expected{"scale", "float", "1.0", ""}, Expected{"offset", "int", "-2", "-8 to 8"},
          Expected{"file", "string", "\"\"", ""}, Expected{"maxBounces", "uint (optional)", "", "at most 1024"},
          Expected{"frames", "uint", "64", "a positive integer"}}) {
        const PropertyList::Property* p = s.list.find(e.name);
        ASSERT_TRUE(p) << e.name;
        EXPECT_EQ(p->typeName(), e.type) << e.name;
        EXPECT_EQ(p->defaultValue(), e.def) << e.name << ": the value at declaration, not the one read";
        EXPECT_EQ(p->allowed(), e.allowed) << e.name;
    }
    EXPECT_EQ(s.list.find("spp")->help(), "paths per pixel per frame\nuint, default 1; 1 to 4096");
    EXPECT_EQ(s.list.find("maxBounces")->help(), "uint (optional), unset by default; at most 1024");
}

TEST(PropertyList, EachWidgetCarriesItsHelpAsATooltip) {
    Settings s;
    ScriptedUi ui;
    s.list.renderUI(ui);
    EXPECT_EQ(ui.tooltips["sliderInt spp"], "paths per pixel per frame\nuint, default 1; 1 to 4096");
    EXPECT_EQ(ui.tooltips["combo mis"], "strategies\nstring, default \"mis\"; nee, phase, mis");
    EXPECT_EQ(ui.tooltips["text file: (none)"], "an EXR\nstring, default \"\"");
    EXPECT_EQ(ui.tooltips.count("dragInt frames"), 0u) << "a hidden property has no widget to explain";
    EXPECT_EQ(ui.tooltips.size(), 9u) << "one per visible property";
}

TEST(PropertyOverride, ParsesJsonValuesAndBareWords) {
    auto o = parsePropertyOverride("PathTracer.spp=4");
    EXPECT_EQ(o.pass, "PathTracer");
    EXPECT_EQ(o.property, "spp");
    EXPECT_EQ(o.value, 4);
    EXPECT_EQ(o.option, "--set PathTracer.spp=4");
    EXPECT_EQ(parsePropertyOverride("Temporal.enabled=false").value, false);
    EXPECT_EQ(parsePropertyOverride("T.exposure=-1.5").value, -1.5);
    EXPECT_EQ(parsePropertyOverride("PathTracer.mis=nee").value, "nee") << "a bare word is a string";
    EXPECT_EQ(parsePropertyOverride("E.referenceFile=\"a b.exr\"").value, "a b.exr");
    EXPECT_EQ(parsePropertyOverride("E.file=out/ref=1.exr").value, "out/ref=1.exr") << "only the first '=' splits";
    EXPECT_EQ(parsePropertyOverride("P.list=[1, 2]").value, nlohmann::json::parse("[1, 2]"));
}

TEST(PropertyOverride, BadTextNamesTheOption) {
    auto error = [](const std::string& text) {
        try {
            parsePropertyOverride(text);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        ADD_FAILURE() << "expected an error for " << text;
        return std::string();
    };
    for (const char* t : {"spp=4", "PathTracer.spp", ".spp=4", "PathTracer.=4", "a.b.c=1"})
        EXPECT_NE(error(t).find("PASS.PROPERTY=VALUE"), std::string::npos) << t;
    EXPECT_NE(error("P.spp=").find("--set P.spp=: expected a value"), std::string::npos);
    EXPECT_NE(error("P.list=[1,").find("not valid JSON"), std::string::npos);
    EXPECT_NE(error("P.spp=1e400").find("--set P.spp=1e400: the number '1e400' is out of range"), std::string::npos);
}
