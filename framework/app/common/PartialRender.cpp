#include "app/common/PartialRender.h"

#include <algorithm>
#include <charconv>

#include "core/Error.h"

namespace ghost::app {

namespace fs = std::filesystem;

namespace {

bool parseUint(const std::string& s, uint64_t& v) {
    if (s.empty()) return false;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

SampleRange parseSampleRange(const std::string& text, const std::string& option) {
    const size_t colon = text.find(':');
    SampleRange r;
    if (colon == std::string::npos || !parseUint(text.substr(0, colon), r.begin) || !parseUint(text.substr(colon + 1), r.end))
        fail(option, ": '", text, "': expected A:B, two non-negative integers (frames A .. B-1)");
    if (r.end <= r.begin) fail(option, ": '", text, "': expected A < B (the range [A, B) would be empty)");
    if (r.end > uint64_t(UINT32_MAX)) fail(option, ": '", text, "': B is out of range (at most ", UINT32_MAX, ")");
    return r;
}

ExrAttributes partialAttributes(const SampleRange& range, const std::string& kind, const std::string& run) {
    return {{kPartialKind, kind},
            {kPartialBegin, std::to_string(range.begin)},
            {kPartialEnd, std::to_string(range.end)},
            {kPartialRun, run}};
}

Partial readPartial(const fs::path& file) {
    const ExrAttributes a = readExrAttributes(file);
    const std::string where = "EXR '" + file.string() + "'";
    auto get = [&](const char* key) -> const std::string& {
        auto it = a.find(key);
        if (it == a.end())
            fail(where, ": no '", key, "' attribute: not a partial render (expected a file ghost-render --sample-range wrote)");
        return it->second;
    };
    const std::string& kind = get(kPartialKind);
    if (kind != "sum")
        fail(where, ": '", kPartialKind, "' is '", kind, "' (expected 'sum': a merged mean cannot be merged again)");
    Partial p;
    p.file = file;
    if (!parseUint(get(kPartialBegin), p.range.begin) || !parseUint(get(kPartialEnd), p.range.end) ||
        p.range.end <= p.range.begin)
        fail(where, ": the sample range '", get(kPartialBegin), ":", get(kPartialEnd), "' is not A:B with A < B");
    p.run = get(kPartialRun);
    p.sum = readExr(file);
    return p;
}

Image mergePartials(std::vector<Partial> partials, SampleRange& covered) {
    if (partials.empty()) fail("nothing to merge");
    std::sort(partials.begin(), partials.end(), [](const Partial& a, const Partial& b) { return a.range.begin < b.range.begin; });
    const Partial& first = partials.front();
    for (const Partial& p : partials) {
        if (p.run != first.run)
            fail("'", p.file.string(), "' is from another run than '", first.file.string(), "' (", kPartialRun, " '",
                 p.run, "' vs '", first.run, "'): partials must share graph, scene, seed, time, resolution and output");
        if (p.sum.width != first.sum.width || p.sum.height != first.sum.height)
            fail("'", p.file.string(), "' is ", p.sum.width, "x", p.sum.height, ", '", first.file.string(), "' is ",
                 first.sum.width, "x", first.sum.height);
    }
    for (size_t i = 1; i < partials.size(); ++i) {
        const Partial &a = partials[i - 1], &b = partials[i];
        if (b.range.begin < a.range.end)
            fail("the ranges overlap: '", a.file.string(), "' holds ", a.range.str(), " and '", b.file.string(),
                 "' holds ", b.range.str(), " (frames ", b.range.begin, " .. ", std::min(a.range.end, b.range.end) - 1,
                 " would count twice)");
        if (b.range.begin > a.range.end)
            fail("frames ", a.range.end, ":", b.range.begin, " are missing between '", a.file.string(), "' (",
                 a.range.str(), ") and '", b.file.string(), "' (", b.range.str(), ")");
    }
    covered = {first.range.begin, partials.back().range.end};
    // Sum in double, then divide: the merge itself adds no rounding beyond the final float conversion.
    std::vector<double> acc(first.sum.rgba.size(), 0.0);
    for (const Partial& p : partials)
        for (size_t i = 0; i < acc.size(); ++i) acc[i] += double(p.sum.rgba[i]);
    Image mean = first.sum;
    const double n = double(covered.count());
    for (size_t i = 0; i < acc.size(); ++i) mean.rgba[i] = float(acc[i] / n);
    return mean;
}

}  // namespace ghost::app
