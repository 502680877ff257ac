// SceneFile: scene JSON -> SceneDesc, with every key checked (see scenes/README.md for the format).
#include "scene/SceneFile.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>

#include "core/Error.h"
#include "core/File.h"
#include "core/JsonReader.h"

namespace ghost {

namespace fs = std::filesystem;

float4x4 TransformDesc::matrix() const {
    return float4x4::translate(translate) * float4x4::rotateAxis(2, rotateDegrees.z) *
           float4x4::rotateAxis(1, rotateDegrees.y) * float4x4::rotateAxis(0, rotateDegrees.x) * float4x4::scale(scale);
}

fs::path VolumeDesc::framePath(int frame) const {
    if (!isSequence) return file;
    std::string s = file.string();
    size_t first = s.rfind('#');
    size_t begin = first;
    while (begin > 0 && s[begin - 1] == '#') --begin;
    std::string digits = std::to_string(frame);
    size_t width = first - begin + 1;
    if (digits.size() < width) digits.insert(0, width - digits.size(), '0');
    return s.substr(0, begin) + digits + s.substr(first + 1);
}

fs::path defaultGeneratedDir() {
    if (const char* env = std::getenv("GHOST_GENERATED_DIR"); env && *env) return env;
    return GHOST_GENERATED_DIR;
}

fs::path defaultSharedDir() {
    if (const char* env = std::getenv("GHOST_SHARED_DIR"); env && *env) return env;
    return fs::path(GHOST_SHARED_DIR).lexically_normal();
}

namespace {

struct Parser {
    fs::path baseDir;
    fs::path generatedDir;
    fs::path sharedDir;

    fs::path resolvePath(JsonReader& r, const std::string& key) {
        std::string s = r.requireString(key);
        r.check(!s.empty(), key, "a non-empty path");
        // ${GENERATED}/... and ${SHARED}/... name folders outside the repository; nothing else is substituted.
        for (const auto& [name, dir] : {std::pair<std::string, const fs::path*>{"${GENERATED}", &generatedDir},
                                        std::pair<std::string, const fs::path*>{"${SHARED}", &sharedDir}}) {
            if (s.rfind(name, 0) != 0) continue;
            std::string rest = s.substr(name.size());
            while (!rest.empty() && (rest[0] == '/' || rest[0] == '\\')) rest.erase(0, 1);
            return (*dir / rest).lexically_normal();
        }
        if (s.find("${") != std::string::npos)
            r.failAt(key, "unknown variable in '" + s + "' (expected a path, or one starting with ${GENERATED}/ or ${SHARED}/)");
        fs::path p(s);
        return p.is_absolute() ? p : (baseDir / p).lexically_normal();
    }

    TransformDesc transform(JsonReader& parent) {
        TransformDesc t;
        if (!parent.has("transform")) return t;
        JsonReader r = parent.object("transform");
        t.translate = r.getFloat3("translate", t.translate);
        t.rotateDegrees = r.getFloat3("rotateDegrees", t.rotateDegrees);
        // "scale": s (uniform) or [sx, sy, sz]
        const nlohmann::json* scale = r.raw("scale");
        if (scale && scale->is_number()) {
            float k = r.getFloat("scale", 1.f);
            t.scale = {k, k, k};
        } else {
            t.scale = r.getFloat3("scale", t.scale);
        }
        r.check(t.scale.x != 0 && t.scale.y != 0 && t.scale.z != 0, "scale", "non-zero scale factors");
        r.finish();
        return t;
    }

    CameraDesc camera(JsonReader& root) {
        CameraDesc c;
        if (!root.has("camera")) return c;
        JsonReader r = root.object("camera");
        c.position = r.getFloat3("position", c.position);
        c.target = r.getFloat3("target", c.target);
        c.up = r.getFloat3("up", c.up);
        c.fovY = r.getFloat("fovY", c.fovY);
        r.check(c.fovY > 0 && c.fovY < 180, "fovY", "a vertical field of view in degrees in (0, 180)");
        r.check(length(c.up) > 0, "up", "a non-zero up vector");
        r.check(length(c.target - c.position) > 0, "target", "a target different from the position");
        if (const nlohmann::json* keys = r.array("keyframes")) {
            for (size_t i = 0; i < keys->size(); ++i) {
                JsonReader k = r.element("keyframes", i);
                CameraKeyframe kf;
                kf.time = k.requireFloat("time");
                kf.position = k.getFloat3("position", c.position);
                kf.target = k.getFloat3("target", c.target);
                if (!c.keyframes.empty() && kf.time <= c.keyframes.back().time)
                    k.failAt("time", "expected keyframe times in increasing order");
                k.finish();
                c.keyframes.push_back(kf);
            }
        }
        r.finish();
        return c;
    }

    VolumeDesc volume(JsonReader r, size_t index) {
        VolumeDesc v;
        v.name = r.getString("name", "volume" + std::to_string(index));
        v.file = resolvePath(r, "file");
        v.isSequence = v.file.filename().string().find('#') != std::string::npos;
        if (v.isSequence) {
            v.firstFrame = r.requireInt("firstFrame");
            v.lastFrame = r.requireInt("lastFrame");
            r.check(v.lastFrame >= v.firstFrame, "lastFrame", "lastFrame >= firstFrame");
            v.fps = r.getFloat("fps", v.fps);
            r.check(v.fps > 0, "fps", "a positive frame rate");
            v.loop = r.getBool("loop", v.loop);
        } else {
            for (const char* key : {"firstFrame", "lastFrame", "fps", "loop"})
                if (r.has(key)) r.failAt(key, "only valid with a file pattern (a run of '#' in the file name)");
        }
        // Grid names: a string, or "" / null for none.
        auto grid = [&](const char* key, const std::string& fallback) {
            const nlohmann::json* raw = r.raw(key);
            return raw && raw->is_null() ? std::string() : r.getString(key, fallback);
        };
        v.densityGrid = grid("densityGrid", v.densityGrid);
        v.emissionGrid = grid("emissionGrid", v.emissionGrid);
        v.temperatureGrid = grid("temperatureGrid", v.temperatureGrid);
        v.densityScale = r.getFloat("densityScale", v.densityScale);
        r.check(v.densityScale >= 0, "densityScale", "a number >= 0");
        v.albedo = r.getFloat3("albedo", v.albedo);
        r.check(v.albedo.x >= 0 && v.albedo.y >= 0 && v.albedo.z >= 0 && maxComponent(v.albedo) <= 1, "albedo",
                "three numbers in [0, 1]");
        v.anisotropy = r.getFloat("anisotropy", v.anisotropy);
        r.check(v.anisotropy > -1 && v.anisotropy < 1, "anisotropy", "a Henyey-Greenstein g in (-1, 1)");
        v.emissionScale = r.getFloat("emissionScale", v.emissionScale);
        r.check(v.emissionScale >= 0, "emissionScale", "a number >= 0");
        v.emissionColor = r.getFloat3("emissionColor", v.emissionColor);
        v.temperatureScale = r.getFloat("temperatureScale", v.temperatureScale);
        v.temperatureOffset = r.getFloat("temperatureOffset", v.temperatureOffset);
        if (v.densityGrid.empty() && v.emissionGrid.empty() && v.temperatureGrid.empty())
            r.failAt("densityGrid", "expected at least one of densityGrid, emissionGrid, temperatureGrid");
        v.transform = transform(r);
        r.finish();
        return v;
    }

    MeshDesc mesh(JsonReader r) {
        MeshDesc m;
        m.file = resolvePath(r, "file");
        std::string ext = m.file.extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
        r.check(ext == ".gltf" || ext == ".glb", "file", "a .gltf or .glb file");
        m.transform = transform(r);
        r.finish();
        return m;
    }

    LightDesc light(JsonReader r) {
        LightDesc l;
        std::string type = r.requireString("type");
        if (type == "quad") {
            l.type = LightType::Quad;
            l.position = r.requireFloat3<float3>("position");
            l.u = r.requireFloat3<float3>("u");
            l.v = r.requireFloat3<float3>("v");
            r.check(length(l.u) > 0, "u", "a non-zero edge vector");
            r.check(length(cross(l.u, l.v)) > 0, "v",
                    "an edge vector that is non-zero and not parallel to u (the quad must span a non-zero area)");
            l.twoSided = r.getBool("twoSided", false);
            l.emission = r.requireFloat3<float3>("radiance");
        } else if (type == "point" || type == "spot") {
            l.type = type == "point" ? LightType::Point : LightType::Spot;
            l.position = r.requireFloat3<float3>("position");
            l.emission = r.requireFloat3<float3>("intensity");
            if (l.type == LightType::Spot) {
                l.direction = r.requireFloat3<float3>("direction");
                r.check(length(l.direction) > 0, "direction", "a non-zero direction");
                l.direction = normalize(l.direction);
                l.coneAngle = r.getFloat("coneAngle", l.coneAngle);
                l.falloffAngle = r.getFloat("falloffAngle", std::min(l.falloffAngle, l.coneAngle));
                r.check(l.coneAngle > 0 && l.coneAngle <= 90, "coneAngle", "a half-angle in (0, 90] degrees");
                r.check(l.falloffAngle >= 0 && l.falloffAngle <= l.coneAngle, "falloffAngle",
                        "a half-angle in [0, coneAngle] degrees");
            }
        } else {
            r.failAt("type", "expected \"quad\", \"point\" or \"spot\" (got \"" + type + "\")");
        }
        r.check(l.emission.x >= 0 && l.emission.y >= 0 && l.emission.z >= 0,
                l.type == LightType::Quad ? "radiance" : "intensity", "three numbers >= 0");
        r.finish();
        return l;
    }

    EnvironmentDesc environment(JsonReader& root) {
        EnvironmentDesc e;
        if (!root.has("environment")) return e;
        JsonReader r = root.object("environment");
        bool hasFile = r.has("file"), hasColor = r.has("color");
        if (hasFile == hasColor) r.failAt("file", "expected exactly one of \"file\" (an EXR) or \"color\" [r,g,b]");
        if (hasFile) {
            e.kind = EnvironmentDesc::Kind::File;
            e.file = resolvePath(r, "file");
            e.intensity = r.getFloat("intensity", e.intensity);
            r.check(e.intensity >= 0, "intensity", "a number >= 0");
            e.rotateDegrees = r.getFloat("rotateDegrees", e.rotateDegrees);
        } else {
            e.kind = EnvironmentDesc::Kind::Color;
            e.color = r.requireFloat3<float3>("color");
            r.check(e.color.x >= 0 && e.color.y >= 0 && e.color.z >= 0, "color", "three numbers >= 0");
        }
        r.finish();
        return e;
    }

    RenderDesc render(JsonReader& root) {
        RenderDesc d;
        if (!root.has("render")) return d;
        JsonReader r = root.object("render");
        if (const nlohmann::json* res = r.array("resolution")) {
            bool ok = res->size() == 2 && (*res)[0].is_number_integer() && (*res)[1].is_number_integer() &&
                      (*res)[0].get<int64_t>() > 0 && (*res)[1].get<int64_t>() > 0 && (*res)[0].get<int64_t>() <= 16384 &&
                      (*res)[1].get<int64_t>() <= 16384;
            r.check(ok, "resolution", "[width, height] with integers in 1..16384");
            d.width = (*res)[0].get<uint32_t>();
            d.height = (*res)[1].get<uint32_t>();
        }
        int bounces = r.getInt("maxBounces", int(d.maxBounces));
        r.check(bounces >= 0 && bounces <= 1024, "maxBounces", "an integer in 0..1024");
        d.maxBounces = uint32_t(bounces);
        r.finish();
        return d;
    }
};

}  // namespace

SceneDesc parseSceneJson(const std::string& text, const fs::path& path, const SceneFileOptions& options) {
    const std::string context = "scene '" + path.string() + "'";
    const nlohmann::json j = parseJsonText(text, context);
    Parser p;
    p.baseDir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    p.generatedDir = options.generatedDir.empty() ? defaultGeneratedDir() : options.generatedDir;
    p.sharedDir = options.sharedDir.empty() ? defaultSharedDir() : options.sharedDir;

    JsonReader root(j, context, "");
    SceneDesc s;
    s.sourceFile = path;
    s.description = root.getString("description", "");
    s.camera = p.camera(root);
    if (const nlohmann::json* vols = root.array("volumes"))
        for (size_t i = 0; i < vols->size(); ++i) s.volumes.push_back(p.volume(root.element("volumes", i), i));
    if (const nlohmann::json* meshes = root.array("meshes"))
        for (size_t i = 0; i < meshes->size(); ++i) s.meshes.push_back(p.mesh(root.element("meshes", i)));
    if (const nlohmann::json* lights = root.array("lights"))
        for (size_t i = 0; i < lights->size(); ++i) s.lights.push_back(p.light(root.element("lights", i)));
    s.environment = p.environment(root);
    s.render = p.render(root);
    root.finish();
    return s;
}

CameraDesc parseCameraJson(const nlohmann::json& camera, const std::string& context) {
    const nlohmann::json wrapped = {{"camera", camera}};
    JsonReader root(wrapped, context, "");
    return Parser().camera(root);
}

nlohmann::json cameraToJson(const CameraDesc& c) {
    auto v3 = [](const float3& v) { return nlohmann::json::array({v.x, v.y, v.z}); };
    nlohmann::json j = {{"position", v3(c.position)}, {"target", v3(c.target)}, {"up", v3(c.up)}, {"fovY", c.fovY}};
    if (!c.keyframes.empty()) {
        j["keyframes"] = nlohmann::json::array();
        for (const auto& k : c.keyframes)
            j["keyframes"].push_back({{"time", k.time}, {"position", v3(k.position)}, {"target", v3(k.target)}});
    }
    return j;
}

SceneDesc loadSceneFile(const fs::path& path, const SceneFileOptions& options) {
    if (!fs::exists(path)) fail("scene '", path.string(), "': file not found");
    return parseSceneJson(readTextFile(path), path, options);
}

}  // namespace ghost
