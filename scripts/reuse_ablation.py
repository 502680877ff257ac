#!/usr/bin/env python3
"""Reuse ablation of Ghost ReSTIR (issue 23): what each stage of the graph buys, in paths per pixel of the path
tracer, and how its shifts end.

For every scene it renders, with ghost-compare --equal-frames (per-frame estimates, Accumulate off, against one
cached reference per frame time):
  ghost_initial   graphs/ghost_restir.json with Temporal and Spatial switched off (enabled: false)
  ghost_temporal  Spatial off
  ghost_spatial   Temporal off
  ghost_restir    the whole graph
  ns_N            graphs/null_scattering.json at N paths per pixel (--ns-spp, default 1,2,4,8,16,32)
  plus baseline (--baseline) and variants of the whole graph (--variant NAME:PASS.PROP=V[,PASS.PROP=V...]; the
  item history=spatial|temporal takes the next frame's temporal history from the Spatial pass's output or from the
  Temporal pass's own copy, whichever graphs/ghost_restir.json does; movingHistory=spatial|temporal|none feeds
  Temporal.prevReservoirsMoving, the history read in frames whose camera moved or medium changed, from the Spatial
  pass, the Temporal pass, or nothing (those frames then read prevReservoirs too).
Then it reports, over the frames of --window (default: the second half):
  - each method's mean per-frame MAPE and relMSE;
  - each ReSTIR method's effective paths per pixel: the Null-Scattering path count of equal MAPE, interpolated in
    log-log between the two ns_N that bracket it (">32" / "<1" outside the measured range);
  - every Temporal and Spatial pass's shift outcomes by cause (GhostReSTIR metrics shift.*: success, offset path
    ended before the event, another event there, the reconnection rule picks another vertex, blocked, x_k no longer
    scatters, Jacobian zero or non-finite, no neighbour) over all frames, for the samples shifted in (forward) and
    for the MIS weights' inverse shifts, and how far successful shifts moved the target (|log2 p_offset|J|/p_base|);
  - the stage rule of issue 23: + Temporal below Initial alone, the whole graph below + Temporal.
Writes OUT/ablation.json, OUT/ablation.md (the tables), OUT/ablation.html (tables and a stacked bar of shift
outcomes per pass and scene, OUT/<scene>_shifts.png), beside ghost-compare's own report in OUT/compare/.

  usage: scripts/reuse_ablation.py --scene FILE [--scene FILE ...] [--res 64x64] [--frames 32] [--window A:B]
         [--reference-spp 1024] [--ns-spp 1,2,4,...] [--baseline] [--variant NAME:PASS.PROP=V,...]
         [--set PASS.PROP=V ...] [--seed N] [--out DIR] [--build DIR]
"""
import argparse
import html
import json
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUTCOMES = ["success", "endedEarly", "otherEvent", "ruleChanged", "blocked", "notScatter", "badJacobian",
            "noNeighbour"]
OUTCOME_TEXT = {"success": "success", "endedEarly": "offset path ended before the event",
                "otherEvent": "another event there", "ruleChanged": "rule picks another x_k",
                "blocked": "reconnection blocked", "notScatter": "x_k no longer scatters",
                "badJacobian": "Jacobian zero / non-finite", "noNeighbour": "no neighbour (off image, background)"}
RATIO_BINS = ["lt0.0625", "lt0.25", "lt1", "lt2", "lt4", "ge4"]
STAGES = ["ghost_initial", "ghost_temporal", "ghost_spatial", "ghost_restir"]


def fail(msg):
    sys.exit(f"reuse_ablation: {msg}")


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0], usage=__doc__.split("usage: ")[1])
    ap.add_argument("--scene", action="append", required=True)
    ap.add_argument("--res", default="64x64")
    ap.add_argument("--frames", type=int, default=32)
    ap.add_argument("--window", default="")
    ap.add_argument("--reference-spp", type=int, default=1024)
    ap.add_argument("--ns-spp", default="1,2,4,8,16,32")
    ap.add_argument("--baseline", action="store_true")
    ap.add_argument("--no-stages", action="store_true", help="only the whole graph and the variants")
    ap.add_argument("--variant", action="append", default=[])
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--seed", default="")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "ablation"))
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    a = ap.parse_args(argv)
    if a.frames < 2:
        fail(f"--frames: expected at least 2, got {a.frames}")
    if a.window:
        try:
            lo, hi = (int(x) for x in a.window.split(":"))
        except ValueError:
            fail(f"--window: expected A:B (frames A .. B-1), got '{a.window}'")
        if not (0 <= lo < hi <= a.frames):
            fail(f"--window: expected 0 <= A < B <= --frames ({a.frames}), got '{a.window}'")
        a.window = (lo, hi)
    else:
        a.window = (a.frames // 2, a.frames)
    try:
        a.ns_spp = sorted({int(x) for x in a.ns_spp.split(",")})
    except ValueError:
        fail(f"--ns-spp: expected a comma-separated list of positive integers, got '{a.ns_spp}'")
    if not a.ns_spp or a.ns_spp[0] < 1:
        fail(f"--ns-spp: expected positive integers, got {a.ns_spp}")
    variants = []
    for v in a.variant:
        name, sep, sets = v.partition(":")
        if not sep or not name or not sets or "/" in name:
            fail(f"--variant: expected NAME:PASS.PROP=V[,PASS.PROP=V...], got '{v}'")
        variants.append((name, [parse_set(s, "--variant") for s in sets.split(",")]))
    a.variant = variants
    a.set = [parse_set(s, "--set") for s in a.set]
    for s in a.scene:
        if not os.path.isfile(s):
            fail(f"--scene: scene file '{s}' not found")
    return a


def parse_set(text, option):
    key, sep, value = text.partition("=")
    if key == "history":
        if value not in ("spatial", "temporal"):
            fail(f"{option}: history=spatial|temporal, got '{text}'")
        return "@history", "", value
    if key == "movingHistory":
        if value not in ("spatial", "temporal", "none"):
            fail(f"{option}: movingHistory=spatial|temporal|none, got '{text}'")
        return "@movingHistory", "", value
    p, dot, prop = key.partition(".")
    if not sep or not dot or not p or not prop:
        fail(f"{option}: expected PASS.PROPERTY=VALUE, got '{text}'")
    try:
        value = json.loads(value)
    except json.JSONDecodeError:
        pass  # a bare word is a string, as ghost-render's --set reads it
    return p, prop, value


def load_graph(name):
    path = os.path.join(ROOT, "graphs", name + ".json")
    with open(path) as f:
        return json.load(f)


def apply_sets(graph, sets, what):
    for p, prop, value in sets:
        if p == "@history":
            edge = next((e for e in graph["edges"] if e.get("history") and e["to"] == "Temporal.prevReservoirs"), None)
            if edge is None:
                fail(f"{what}: graph '{graph['name']}' has no history edge into Temporal.prevReservoirs")
            edge["from"] = "Spatial.reused" if value == "spatial" else "Temporal.history"
            continue
        if p == "@movingHistory":
            graph["edges"] = [e for e in graph["edges"] if e["to"] != "Temporal.prevReservoirsMoving"]
            if value != "none":
                graph["edges"].append({"from": "Spatial.reused" if value == "spatial" else "Temporal.history",
                                       "history": True, "to": "Temporal.prevReservoirsMoving"})
            continue
        node = next((n for n in graph["passes"] if n["name"] == p), None)
        if node is None:
            fail(f"{what}: graph '{graph['name']}' has no pass '{p}' "
                 f"(passes: {', '.join(n['name'] for n in graph['passes'])})")
        node.setdefault("properties", {})[prop] = value
    return graph


def write_graphs(a, gdir):
    os.makedirs(gdir, exist_ok=True)
    methods = []

    def put(name, graph):
        graph["name"] = name
        path = os.path.join(gdir, name + ".json")
        with open(path, "w") as f:
            json.dump(graph, f, indent=2)
        methods.append(path)

    stage_sets = {"ghost_initial": [("Temporal", "enabled", False), ("Spatial", "enabled", False)],
                  "ghost_temporal": [("Spatial", "enabled", False)],
                  "ghost_spatial": [("Temporal", "enabled", False)], "ghost_restir": []}
    for name in STAGES:
        if a.no_stages and name != "ghost_restir":
            continue
        put(name, apply_sets(load_graph("ghost_restir"), stage_sets[name] + a.set, name))
    for name, sets in a.variant:
        put(name, apply_sets(load_graph("ghost_restir"), a.set + sets, f"--variant {name}"))
    if a.baseline:
        put("baseline", apply_sets(load_graph("baseline"), [], "baseline"))
    for n in a.ns_spp:
        put(f"ns_{n}", apply_sets(load_graph("null_scattering"), [("PathTracer", "spp", n)], f"ns_{n}"))
    return methods


def effective_spp(mape, ns):
    """The Null-Scattering paths per pixel whose MAPE equals `mape`, interpolated in log-log; (value, text)."""
    pts = sorted(ns)
    if not pts or not (mape > 0):
        return None, "-"
    if mape >= pts[0][1]:
        # Worse than the fewest paths measured: extrapolate only down from the first pair's slope, report below it.
        return None, f"<{pts[0][0]}"
    for (s0, e0), (s1, e1) in zip(pts, pts[1:]):
        if e1 <= mape <= e0 and e0 > 0 and e1 > 0 and e0 != e1:
            t = (math.log(mape) - math.log(e0)) / (math.log(e1) - math.log(e0))
            v = math.exp(math.log(s0) + t * (math.log(s1) - math.log(s0)))
            return v, f"{v:.1f}"
    return None, f">{pts[-1][0]}"


def window_mean(frames, key, window):
    vals = [f[key] for f in frames if window[0] <= f["frame"] < window[1] and f.get(key) is not None]
    return sum(vals) / len(vals) if vals else float("nan")


def summarize(results, a):
    out = {"device": results.get("device"), "driver": results.get("driver"), "commit": results.get("commit"),
           "resolution": results.get("resolution"), "frames": results.get("frames"), "window": list(a.window),
           "scenes": []}
    for s in results["scenes"]:
        ms = {m["name"]: m for m in s["methods"]}
        rows = {}
        for name, m in ms.items():
            rows[name] = {"mape": window_mean(m["frames"], "mape", a.window),
                          "relmse": window_mean(m["frames"], "relmse", a.window),
                          "gpu_ms": m.get("gpu_ms_median"),
                          "pass_gpu_ms": m.get("pass_gpu_ms_median", {})}
        ns = [(int(n[3:]), r["mape"]) for n, r in rows.items() if n.startswith("ns_")]
        ns_rel = [(int(n[3:]), r["relmse"]) for n, r in rows.items() if n.startswith("ns_")]
        for name, r in rows.items():
            if not name.startswith("ns_"):
                r["effective_spp"], r["effective_spp_text"] = effective_spp(r["mape"], ns)
                r["effective_spp_relmse"], _ = effective_spp(r["relmse"], ns_rel)
        shifts = {}
        for name, m in ms.items():
            met = m.get("metrics", {})
            for p in ("Temporal", "Spatial"):
                for direction in ("shift", "inverseShift"):
                    counts = {o: met.get(f"{p}.{direction}.{o}") for o in OUTCOMES}
                    if all(v is None for v in counts.values()) or not any(counts.values()):
                        continue
                    ratio = {kind: {b: met.get(f"{p}.{direction}Ratio.{kind}.{b}", 0) for b in RATIO_BINS}
                             for kind in ("replay", "mapped")}
                    shifts.setdefault(name, {})[f"{p}.{direction}"] = {"outcomes": counts, "target_ratio": ratio}
        kinds = {}
        for name, m in ms.items():
            met = m.get("metrics", {})
            keys = ["samplesK0", "samplesK2", "samplesK3", "samplesK4Plus", "samplesCameraReplay",
                    "samplesCameraToVolume", "samplesCameraThrough"]
            if any(met.get(f"Initial.{k}") for k in keys):
                kinds[name] = {k: met.get(f"Initial.{k}", 0) for k in keys}
        checks = []
        if all(n in rows for n in ("ghost_initial", "ghost_temporal", "ghost_restir")):
            i, t, f = (rows[n]["mape"] for n in ("ghost_initial", "ghost_temporal", "ghost_restir"))
            checks.append({"rule": "+ Temporal below Initial alone", "holds": t < i, "values": [t, i]})
            checks.append({"rule": "whole graph below + Temporal", "holds": f < t, "values": [f, t]})
        if "ghost_restir" in rows:
            # Target (b), in both of the forms: 8 effective paths against this run's Null-Scattering
            # ladder, and about 0.35x (1 / sqrt(8)) the per-frame MAPE of one path per pixel. They differ where
            # the path tracer does not converge as 1 / sqrt(paths) (its sobol sampler converges faster on some
            # scenes, dark pixels slower: MAPE's denominator is the reference + 0.01).
            r = rows["ghost_restir"]
            if ns:
                checks.append({"rule": "whole graph at 8 effective paths or more", "holds":
                               r["effective_spp"] is not None and r["effective_spp"] >= 8.0
                               or r["effective_spp_text"].startswith(">"),
                               "values": [r["effective_spp"], 8.0], "text": r["effective_spp_text"]})
            if "ns_1" in rows:
                checks.append({"rule": "whole graph at or below 0.35x Null-Scattering at 1 path", "holds":
                               r["mape"] <= 0.35 * rows["ns_1"]["mape"],
                               "values": [r["mape"], 0.35 * rows["ns_1"]["mape"]]})
        if "baseline" in rows and "ghost_restir" in rows:
            checks.append({"rule": "Ghost ReSTIR below the Baseline", "holds":
                           rows["ghost_restir"]["mape"] < rows["baseline"]["mape"],
                           "values": [rows["ghost_restir"]["mape"], rows["baseline"]["mape"]]})
        out["scenes"].append({"name": s["name"], "file": s.get("file"), "methods": rows, "shifts": shifts,
                              "samples": kinds, "checks": checks})
    return out


def fmt(x, spec=".4f"):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def markdown(summary):
    lines = [f"Reuse ablation on {summary['device']} ({summary['driver']}), commit {summary['commit']}, "
             f"{summary['resolution'][0]}x{summary['resolution'][1]}, frames {summary['window'][0]}.."
             f"{summary['window'][1] - 1} of {summary['frames']}: mean per-frame MAPE / relMSE, effective paths per "
             f"pixel (Null-Scattering paths of equal MAPE).", ""]
    for s in summary["scenes"]:
        lines += [f"### {s['name']}", "", "| method | MAPE | relMSE | eff. paths/px (MAPE) | eff. (relMSE) | GPU ms |",
                  "|---|---|---|---|---|---|"]
        for name, r in s["methods"].items():
            lines.append(f"| {name} | {fmt(r['mape'])} | {fmt(r['relmse'])} | {r.get('effective_spp_text', '')} | "
                         f"{fmt(r.get('effective_spp_relmse'), '.1f') if not name.startswith('ns_') else ''} | "
                         f"{fmt(r['gpu_ms'], '.1f')} |")
        for c in s["checks"]:
            first = c["text"] if "text" in c else fmt(c["values"][0])
            second = fmt(c["values"][1], ".1f" if "text" in c else ".4f")
            lines.append(f"- {c['rule']}: {'holds' if c['holds'] else 'FAILS'} ({first} vs {second})")
        if s["shifts"]:
            lines += ["", "| method | pass.shifts | " + " | ".join(OUTCOMES) + " | target within 2x: replay | mapped |",
                      "|---|---|" + "---|" * (len(OUTCOMES) + 2)]
            for name, per in s["shifts"].items():
                for key, d in per.items():
                    total = sum(v or 0 for v in d["outcomes"].values()) or 1
                    cells = [f"{100.0 * (d['outcomes'][o] or 0) / total:.1f}%" for o in OUTCOMES]
                    near = []
                    for kind in ("replay", "mapped"):
                        bins = d["target_ratio"][kind]
                        n = sum(bins.values())
                        near.append(f"{100.0 * sum(bins[b] for b in RATIO_BINS[:4]) / n:.0f}% of {int(n)}" if n else "-")
                    lines.append(f"| {name} | {key} ({int(total)}) | " + " | ".join(cells) + " | " + " | ".join(near) + " |")
        if s.get("samples"):
            lines += ["", "Kept samples (Initial) by reconnection index k and by how the camera segment shifts:", "",
                      "| method | k = 0 | k = 2 | k = 3 | k >= 4 | camera replay | to a medium x_1 | through |",
                      "|---|---|---|---|---|---|---|---|"]
            for name, k in s["samples"].items():
                nk = sum(k[x] for x in ("samplesK0", "samplesK2", "samplesK3", "samplesK4Plus")) or 1
                nc = sum(k[x] for x in ("samplesCameraReplay", "samplesCameraToVolume", "samplesCameraThrough")) or 1
                cells = [f"{100.0 * k[x] / nk:.0f}%" for x in ("samplesK0", "samplesK2", "samplesK3", "samplesK4Plus")]
                cells += [f"{100.0 * k[x] / nc:.0f}%" for x in ("samplesCameraReplay", "samplesCameraToVolume",
                                                               "samplesCameraThrough")]
                lines.append(f"| {name} | " + " | ".join(cells) + " |")
        lines.append("")
    return "\n".join(lines)


def plot_shifts(scene, out_png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    bars = [(f"{name}\n{key}", d["outcomes"]) for name, per in scene["shifts"].items() for key, d in per.items()]
    if not bars:
        return False
    fig, ax = plt.subplots(figsize=(max(4.0, 1.1 * len(bars) + 2.5), 3.6))
    bottom = [0.0] * len(bars)
    colors = plt.cm.tab10.colors
    for i, o in enumerate(OUTCOMES):
        vals = []
        for _, c in bars:
            total = sum(v or 0 for v in c.values()) or 1
            vals.append(100.0 * (c[o] or 0) / total)
        ax.bar(range(len(bars)), vals, bottom=bottom, color=colors[i % len(colors)], label=OUTCOME_TEXT[o])
        bottom = [b + v for b, v in zip(bottom, vals)]
    ax.set_xticks(range(len(bars)))
    ax.set_xticklabels([b[0] for b in bars], fontsize=6)
    ax.set_ylabel("% of shifts")
    ax.set_title(f"{scene['name']}: shift outcomes per pass", fontsize=9)
    ax.legend(fontsize=6, loc="center left", bbox_to_anchor=(1.0, 0.5))
    fig.tight_layout()
    fig.savefig(out_png, dpi=120)
    plt.close(fig)
    return True


def write_html(summary, md, out_dir):
    parts = ["<!doctype html><meta charset=utf-8><title>Ghost ReSTIR reuse ablation</title>",
             "<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto}table{border-collapse:collapse}"
             "td,th{border:1px solid #ccc;padding:2px 6px;font-size:13px}</style>",
             "<h1>Ghost ReSTIR reuse ablation</h1>"]
    in_table = False
    for line in md.split("\n"):
        if line.startswith("|"):
            cells = [c.strip() for c in line.strip("|").split("|")]
            if all(set(c) <= {"-"} for c in cells):
                continue
            if not in_table:
                parts.append("<table>")
                in_table = True
            parts.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in cells) + "</tr>")
            continue
        if in_table:
            parts.append("</table>")
            in_table = False
        if line.startswith("### "):
            name = line[4:]
            parts.append(f"<h2>{html.escape(name)}</h2>")
            if os.path.exists(os.path.join(out_dir, f"{name}_shifts.png")):
                parts.append(f"<img src='{html.escape(name)}_shifts.png'>")
        elif line:
            parts.append(f"<p>{html.escape(line)}</p>")
    if in_table:
        parts.append("</table>")
    parts.append("<p>ghost-compare's report of the same run (images, error maps): "
                 "<a href='compare/report.html'>compare/report.html</a></p>")
    return "\n".join(parts)


def main(argv):
    a = parse_args(argv)
    compare = os.path.join(a.build, "bin", "ghost-compare")
    if not os.access(compare, os.X_OK):
        fail(f"'{compare}' not found: build first (bash scripts/setup.sh) or pass --build DIR")
    os.makedirs(a.out, exist_ok=True)
    methods = write_graphs(a, os.path.join(a.out, "graphs"))
    cmd = [compare, "--equal-frames", "--res", a.res, "--frames", str(a.frames), "--reference-spp",
           str(a.reference_spp), "--graphs", ",".join(methods), "--out", os.path.join(a.out, "compare")]
    for s in a.scene:
        cmd += ["--scene", s]
    if a.seed:
        cmd += ["--seed", a.seed]
    print("reuse_ablation: " + " ".join(cmd), file=sys.stderr, flush=True)
    rc = subprocess.call(cmd)
    if rc != 0:
        fail(f"ghost-compare exited with {rc}")
    with open(os.path.join(a.out, "compare", "results.json")) as f:
        results = json.load(f)
    summary = summarize(results, a)
    md = markdown(summary)
    with open(os.path.join(a.out, "ablation.json"), "w") as f:
        json.dump(summary, f, indent=1)
    with open(os.path.join(a.out, "ablation.md"), "w") as f:
        f.write(md + "\n")
    for s in summary["scenes"]:
        try:
            plot_shifts(s, os.path.join(a.out, f"{s['name']}_shifts.png"))
        except ImportError:
            print("reuse_ablation: matplotlib missing, no plots", file=sys.stderr)
            break
    with open(os.path.join(a.out, "ablation.html"), "w") as f:
        f.write(write_html(summary, md, a.out))
    print(md)
    print(f"reuse_ablation: wrote {a.out}/ablation.md, ablation.json, ablation.html", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1:])
