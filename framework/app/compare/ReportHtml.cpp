#include "ReportHtml.h"

#include <cstdio>
#include <sstream>

#include "ReportImages.h"
#include "core/File.h"

namespace ghost::compare {

namespace fs = std::filesystem;

namespace {

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), f, v);
    return buf;
}

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else if (c == '"')
            out += "&quot;";
        else
            out += c;
    }
    return out;
}

const char* kStyle = R"(body{font-family:sans-serif;margin:1.5em;background:#fafafa;color:#222}
table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}
td.name,th{text-align:left}.best{font-weight:bold;background:#d9f2d9}
.grid{display:flex;flex-wrap:wrap;gap:12px}.cell{text-align:center}.cell img.main{width:256px}
img{image-rendering:pixelated}.crops img{width:124px;margin:2px}
.legend{display:flex;align-items:center;gap:6px;margin:4px 0}.legend .bar{width:256px;height:14px}
.flipper img{width:512px;border:1px solid #888}.flipper .label{font-weight:bold}
.plots img{width:480px;image-rendering:auto})";

// Key handler shared by every flipper on the page; #selftest drives it with synthetic key events.
const char* kScript = R"(<script>
const errors = [];
window.addEventListener('error', e => errors.push(String(e.message)));
function show(flipper, index) {
  const items = JSON.parse(flipper.dataset.items);
  if (index < 0 || index >= items.length) return;
  flipper.querySelector('img').src = items[index].src;
  flipper.querySelector('.label').textContent = items[index].label;
}
function onKey(key) {
  document.querySelectorAll('.flipper').forEach(f => {
    const n = JSON.parse(f.dataset.items).length;
    if (key === 'r' || key === 'R') show(f, n - 1);  // the reference is the last item
    else if (key >= '1' && key <= '9') show(f, Number(key) - 1);
  });
}
document.addEventListener('keydown', e => onKey(e.key));
window.addEventListener('load', () => {
  if (location.hash !== '#selftest') return;
  const b = document.body.dataset, f = document.querySelector('.flipper img');
  const broken = [...document.images].filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.getAttribute('src'));
  b.selftestImages = document.images.length;
  b.selftestBroken = broken.join(' ');
  b.selftestInitial = f.getAttribute('src');
  document.dispatchEvent(new KeyboardEvent('keydown', {key: '2'}));
  b.selftestAfter2 = f.getAttribute('src');
  document.dispatchEvent(new KeyboardEvent('keydown', {key: 'r'}));
  b.selftestAfterR = f.getAttribute('src');
  document.dispatchEvent(new KeyboardEvent('keydown', {key: '1'}));
  b.selftestAfter1 = f.getAttribute('src');
  b.selftestErrors = errors.join(' | ');
  b.selftestDone = 'yes';
});
</script>)";

struct SceneImages {
    std::vector<std::string> method, error;       // per method, paths relative to the page
    std::vector<std::vector<std::string>> crops;  // per method then the reference: two each
    std::string reference;
};

SceneImages writeSceneImages(const fs::path& dir, const SceneResult& s) {
    SceneImages im;
    const fs::path sub = s.name;
    ensureDirectory(dir / sub);
    std::vector<const Image*> errors;
    for (const auto& m : s.methods) errors.push_back(&m.last.error);
    const auto windows = chooseCrops(errors);
    ensureDirectory(dir / sub / "methods");
    auto save = [&](const std::string& name, const Image& img) {
        writePng(dir / sub / name, img);
        return (sub / name).string();
    };
    auto crops = [&](const std::string& stem, const Image& img) {
        std::vector<std::string> out;
        for (size_t c = 0; c < windows.size(); ++c)
            out.push_back(save(stem + "_crop" + std::to_string(c) + ".png", crop(img, windows[c])));
        return out;
    };
    for (const auto& m : s.methods) {
        const std::string stem = "methods/" + m.name;  // apart from the reference's files, whatever the names
        im.method.push_back(save(stem + ".png", m.last.display));
        im.error.push_back(save(stem + "_error.png", falseColour(m.last.error)));
        im.crops.push_back(crops(stem, m.last.display));
    }
    im.reference = save("reference.png", s.referenceDisplay);
    im.crops.push_back(crops("reference", s.referenceDisplay));
    return im;
}

void writeTable(std::ostringstream& os, const SceneResult& s) {
    const size_t bMape = bestMethod(s, meanMapeOf), bRel = bestMethod(s, meanRelMseOf), bMs = bestMethod(s, gpuMsOf);
    os << "<table class=\"summary\"><tr><th>method</th><th>paths/px</th><th>MAPE</th><th>relMSE</th>"
       << "<th>GPU ms/frame</th><th>wall ms/frame</th></tr>\n";
    for (size_t i = 0; i < s.methods.size(); ++i) {
        const auto& m = s.methods[i];
        auto td = [&](size_t best, const std::string& text) {
            return std::string(i == best ? "<td class=\"best\">" : "<td>") + text + (i == best ? " &#9733;" : "") +
                   "</td>";
        };
        os << "<tr><td class=\"name\">" << escape(m.name) << "</td><td>" << (m.spp ? std::to_string(m.spp) : "-")
           << "</td>" << td(bMape, fmt("%.4f", m.meanMape)) << td(bRel, fmt("%.4f", m.meanRelMse))
           << td(bMs, fmt("%.2f", m.medianGpuMs)) << "<td>" << fmt("%.1f", m.medianWallMs) << "</td></tr>\n";
    }
    os << "</table>\n";
}

void writeScene(std::ostringstream& os, const fs::path& dir, const SceneResult& s) {
    const SceneImages im = writeSceneImages(dir, s);
    os << "<section class=\"scene\" id=\"" << escape(s.name) << "\"><h2>" << escape(s.name) << "</h2>\n<p>"
       << escape(s.file) << "; reference: " << s.references.size() << " image(s), "
       << (s.references.front().spp ? std::to_string(s.references.front().spp) + " paths per pixel" : "given EXR");
    if (!s.equalTime.matched.empty()) os << "; equal time: " << escape(equalTimeSentence(s));
    os << "</p>\n";
    for (const auto& m : s.methods)
        for (const auto& note : m.notes) os << "<p class=\"note\"><b>" << escape(m.name) << "</b>: " << escape(note) << "</p>\n";
    writeTable(os, s);

    // Image grid: every method, then the reference, with their crops; the last frame.
    os << "<h3>Last frame</h3><div class=\"grid\">\n";
    for (size_t i = 0; i <= s.methods.size(); ++i) {
        const bool ref = i == s.methods.size();
        os << "<div class=\"cell\"><img class=\"main\" src=\"" << (ref ? im.reference : im.method[i]) << "\" alt=\""
           << (ref ? "reference" : escape(s.methods[i].name)) << "\"><div>"
           << (ref ? std::string("reference")
                   : escape(s.methods[i].name) + " (this frame's MAPE " + fmt("%.4f", s.methods[i].last.mape) + ")")
           << "</div><div class=\"crops\">";
        for (const auto& c : im.crops[i]) os << "<img src=\"" << c << "\" alt=\"crop\">";
        os << "</div></div>\n";
    }
    os << "</div>\n<h3>Relative error |x - r| / (r + 0.01), mean over RGB</h3><div class=\"grid\">\n";
    for (size_t i = 0; i < s.methods.size(); ++i)
        os << "<div class=\"cell\"><img class=\"main\" src=\"" << im.error[i] << "\" alt=\"error map\"><div>"
           << escape(s.methods[i].name) << "</div></div>\n";
    os << "</div><div class=\"legend\"><span>0</span><div class=\"bar\" style=\"background:" << colourMapCss()
       << "\"></div><span>&ge; " << fmt("%.2g", kErrorMapMax) << "</span></div>\n";

    // Flipper: the items are the methods in order, then the reference (key R).
    std::string items = "[";
    for (size_t i = 0; i < s.methods.size(); ++i)
        items += "{\"src\":\"" + im.method[i] + "\",\"label\":\"" + std::to_string(i + 1) + ": " + s.methods[i].name +
                 "\"},";
    items += "{\"src\":\"" + im.reference + "\",\"label\":\"R: reference\"}]";
    os << "<h3>Flipper (keys 1-" << s.methods.size() << ": methods, R: reference)</h3>\n<div class=\"flipper\" "
       << "data-items='" << items << "'><div class=\"label\">1: " << escape(s.methods[0].name) << "</div><img src=\""
       << im.method[0] << "\" alt=\"flipper\"></div>\n";
    os << "<h3>Plots</h3><div class=\"plots\"><img src=\"" << s.name << "/mape_per_frame.png\" alt=\"MAPE per frame\">"
       << "<img src=\"" << s.name << "/mape_vs_time.png\" alt=\"MAPE vs time\"></div></section>\n";
}

}  // namespace

void writeReportHtml(const fs::path& dir, const CompareOptions& o, const RunInfo& info,
                     const std::vector<SceneResult>& scenes) {
    std::ostringstream os;
    os << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>ghost-compare report</title><style>" << kStyle
       << "</style></head>\n<body>\n<h1>ghost-compare report</h1>\n<p>Device: " << escape(info.device) << " ("
       << escape(info.driver) << "), commit " << escape(info.commit) << ". Mode: " << escape(info.mode) << ", "
       << o.frames << " frames at " << o.res.width << "x" << o.res.height << ". Errors are of each frame's "
       << "estimate (Accumulate off) against the reference at its time; MAPE and relMSE are means over frames, "
       << "GPU ms the median. Images: the last frame, tone-mapped with the ToneMapper (ACES, sRGB) at exposure "
       << fmt("%.2f", info.exposure) << " stops; linear EXRs beside this page. Data: "
       << "<a href=\"results.json\">results.json</a>, <a href=\"results.csv\">results.csv</a>.</p>\n";
    for (const auto& s : scenes) writeScene(os, dir, s);
    os << kScript << "\n</body></html>\n";
    writeTextFile(dir / "report.html", os.str());
}

}  // namespace ghost::compare
