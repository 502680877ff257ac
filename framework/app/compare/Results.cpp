#include "Results.h"

#include <cstdio>
#include <sstream>

namespace ghost::compare {

namespace {

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), f, v);
    return buf;
}

std::string sppText(const MethodResult& m) {
    return m.spp ? std::to_string(m.spp) : "-";
}

}  // namespace

double meanMapeOf(const MethodResult& m) {
    return m.meanMape;
}
double meanRelMseOf(const MethodResult& m) {
    return m.meanRelMse;
}
double gpuMsOf(const MethodResult& m) {
    return m.medianGpuMs;
}

size_t bestMethod(const SceneResult& s, double (*value)(const MethodResult&)) {
    size_t best = 0;
    for (size_t i = 1; i < s.methods.size(); ++i)
        if (value(s.methods[i]) < value(s.methods[best])) best = i;
    return best;
}

nlohmann::json resultsJson(const CompareOptions& o, const RunInfo& info, const std::vector<SceneResult>& scenes) {
    nlohmann::json j;
    j["device"] = info.device;
    j["driver"] = info.driver;
    j["commit"] = info.commit;
    j["mode"] = info.mode;
    j["resolution"] = {o.res.width, o.res.height};
    j["frames"] = o.frames;
    j["seed"] = o.seed;
    j["measured"] = "per-frame estimate (Accumulate passes off), against the reference at the frame's time";
    j["metrics"] = {{"mape", "mean over pixels and RGB of |x - r| / (r + 0.01)"},
                    {"relmse", "mean over pixels and RGB of (x - r)^2 / (r^2 + 0.01)"}};
    j["display"] = {{"tone_curve", "aces"}, {"srgb", true}, {"exposure", info.exposure}};
    j["reference"] = {{"source", o.reference}, {"spp_requested", o.referenceSpp}};
    j["scenes"] = nlohmann::json::array();
    for (const auto& s : scenes) {
        nlohmann::json js = {{"name", s.name}, {"file", s.file}, {"times", s.times}};
        js["references"] = nlohmann::json::array();
        for (size_t r = 0; r < s.references.size(); ++r)
            js["references"].push_back({{"time", s.references[r].time},
                                        {"spp", s.references[r].spp},
                                        {"cached", s.references[r].cached},
                                        {"key", s.references[r].key},
                                        {"exr", s.referenceExrs[r].string()}});
        auto choiceJson = [](const EqualTimeChoice& e, const MethodResult& m) {
            nlohmann::json cal = nlohmann::json::array();
            for (const auto& c : e.calibrations)
                cal.push_back({{"spp", c.spp}, {"sampler_ms", c.samplerMs}, {"overhead_ms", c.overheadMs},
                               {"times", c.times}});
            return nlohmann::json{{"method", m.name},      {"matched", e.matched},         {"target_gpu_ms", e.targetMs},
                                  {"calibrations", cal},   {"spp", e.spp},                 {"measured_gpu_ms", m.medianGpuMs}};
        };
        // "equal_time": the first Null-Scattering entry's choice; "equal_times": every entry's (one per method
        // matched when there are several).
        js["equal_times"] = nlohmann::json::array();
        for (const auto& m : s.methods)
            if (!m.equalTime.matched.empty()) {
                js["equal_times"].push_back(choiceJson(m.equalTime, m));
                if (!js.contains("equal_time")) js["equal_time"] = js["equal_times"].back();
            }
        js["methods"] = nlohmann::json::array();
        for (const auto& m : s.methods) {
            nlohmann::json jm = {{"name", m.name},
                                 {"graph", m.graphFile},
                                 {"mape", m.meanMape},
                                 {"relmse", m.meanRelMse},
                                 {"gpu_ms_median", m.medianGpuMs},
                                 {"wall_ms_median", m.medianWallMs},
                                 {"pass_gpu_ms_median", m.passMedianMs},
                                 {"metrics", m.metrics},
                                 {"notes", m.notes}};
            if (m.spp) jm["spp"] = m.spp;
            if (!m.equalTime.matched.empty()) jm["equal_time_with"] = m.equalTime.matched;
            jm["frames"] = nlohmann::json::array();
            for (size_t f = 0; f < m.frames.size(); ++f) {
                const auto& fr = m.frames[f];
                jm["frames"].push_back({{"frame", fr.frame},
                                        {"time", fr.time},
                                        {"mape", fr.mape},
                                        {"relmse", fr.relMse},
                                        {"gpu_ms", fr.timing.gpuMs},
                                        {"wall_ms", fr.timing.wallMs},
                                        {"pass_gpu_ms", fr.timing.passMs},
                                        {"reference", fr.reference},
                                        {"exr", m.exrs[f].string()}});
            }
            js["methods"].push_back(jm);
        }
        j["scenes"].push_back(js);
    }
    return j;
}

std::string resultsCsv(const std::vector<SceneResult>& scenes) {
    std::ostringstream os;
    os << "scene,method,frame,time,mape,relmse,gpu_ms,wall_ms,spp\n";
    for (const auto& s : scenes)
        for (const auto& m : s.methods)
            for (const auto& f : m.frames)
                os << s.name << ',' << m.name << ',' << f.frame << ',' << fmt("%.6f", f.time) << ','
                   << fmt("%.9g", f.mape) << ',' << fmt("%.9g", f.relMse) << ',' << fmt("%.6g", f.timing.gpuMs) << ','
                   << fmt("%.6g", f.timing.wallMs) << ',' << (m.spp ? std::to_string(m.spp) : "") << '\n';
    return os.str();
}

std::string summaryTable(const std::vector<SceneResult>& scenes, const std::string& marker) {
    std::ostringstream os;
    os << "| scene | method | paths/px | MAPE | relMSE | GPU ms/frame |\n|---|---|---|---|---|---|\n";
    for (const auto& s : scenes) {
        const size_t bMape = bestMethod(s, meanMapeOf), bRel = bestMethod(s, meanRelMseOf),
                     bMs = bestMethod(s, gpuMsOf);
        for (size_t i = 0; i < s.methods.size(); ++i) {
            const auto& m = s.methods[i];
            auto mark = [&](size_t best, const std::string& text) { return i == best ? marker + text + marker : text; };
            os << "| " << s.name << " | " << m.name << (m.notes.empty() ? "" : " (note)") << " | " << sppText(m) << " | "
               << mark(bMape, fmt("%.4f", m.meanMape)) << " | " << mark(bRel, fmt("%.4f", m.meanRelMse)) << " | "
               << mark(bMs, fmt("%.2f", m.medianGpuMs)) << " |\n";
        }
    }
    return os.str();
}

std::string equalTimeSentence(const MethodResult& m) {
    const EqualTimeChoice& e = m.equalTime;
    if (e.matched.empty()) return "";
    std::string text = m.name + " at " + std::to_string(e.spp) + " paths per pixel matches " + e.matched + " (" +
                       fmt("%.2f", e.targetMs) + " ms GPU per frame";
    if (e.targetMs > 0)
        text += "; measured " + fmt("%.2f", m.medianGpuMs) + " ms, " + fmt("%.2f", m.medianGpuMs / e.targetMs) + "x";
    text += "); calibrations:";
    for (const auto& c : e.calibrations)
        text += " " + std::to_string(c.spp) + " spp -> sampler " + fmt("%.2f", c.samplerMs) + " ms + other " +
                fmt("%.2f", c.overheadMs) + " ms;";
    return text;
}

std::string equalTimeSentence(const SceneResult& s) {
    std::string text;
    for (const auto& m : s.methods) {
        const std::string one = equalTimeSentence(m);
        if (!one.empty()) text += (text.empty() ? "" : " ") + one;
    }
    return text;
}

std::string reportMarkdown(const CompareOptions& o, const RunInfo& info, const std::vector<SceneResult>& scenes) {
    std::ostringstream os;
    os << "# ghost-compare report\n\n"
       << "Device: " << info.device << " (" << info.driver << "), commit " << info.commit << ". Mode: " << info.mode
       << ", " << o.frames << " frames at " << o.res.width << "x" << o.res.height << ".\n\n"
       << "MAPE and relMSE are means over the frames of each frame's per-frame estimate (Accumulate passes off) "
       << "against the reference at that frame's time; GPU ms is the median over frames (the first left out when "
       << "there are more than two) of the sum of the passes' GPU times. Best entries in bold.\n\n"
       << summaryTable(scenes, "**") << "\n";
    for (const auto& s : scenes) {
        os << "## " << s.name << "\n\n";
        for (const auto& r : s.references)
            if (r.key.empty())  // --reference FILE: the reference of every frame, of unknown paths per pixel
                os << "- reference: the given EXR " << r.file.string() << ", for every frame\n";
            else
                os << "- reference at t = " << fmt("%.3f", r.time) << " s: " << r.spp << " paths per pixel"
                   << (r.cached ? " (cached)" : "") << "\n";
        if (!s.equalTime.matched.empty()) os << "- equal time: " << equalTimeSentence(s) << "\n";
        for (const auto& m : s.methods)
            for (const auto& note : m.notes) os << "- **" << m.name << "**: " << note << "\n";
        os << "\n![MAPE per frame](" << s.name << "/mape_per_frame.png) ![MAPE vs time](" << s.name
           << "/mape_vs_time.png)\n\n";
    }
    os << "Images: `report.html` (tone-mapped PNGs: ACES, sRGB, exposure " << fmt("%.2f", info.exposure)
       << " stops) and the linear EXRs under each scene's folder.\n";
    return os.str();
}

}  // namespace ghost::compare
