#!/usr/bin/env python3
"""Cycles comparison benchmark (issue 13, goal 1): our PathTracer against Blender Cycles (CPU) on the same scene,
cores, samples per pixel, bounces and resolution; prints both times, the ratio and the region means. With
--equal-error also both images' errors against a high-spp reference of ours and the time each renderer needs for
a common error.

Stdlib only on the host. Blender does the image work (blender_side.py: EXR reading, region means, the PNG).
Set-up: bench/cycles/setup.sh installs Debian's blender. See bench/cycles/README.md for the conventions.
"""

import argparse
import hashlib
import json
import math
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import convert  # noqa: E402

REPO = os.path.dirname(os.path.dirname(HERE))
DEFAULT_SCENES = ["dragon_sky", "cloud_sky", "default_surfaces"]


def cycles_bounces(max_bounces):
    """Cycles' bounce limit for our maxBounces (scattering vertices per path, each with next-event estimation).

    Cycles counts bounces after the first hit: max_bounces = 0 is direct lighting only, one scattering vertex
    (Blender manual, Light Paths), so B vertices are Cycles' B - 1. Measured (README): on the cloud at 8 vertices
    Cycles 7 agrees and Cycles 8 is brighter.
    """
    return max_bounces - 1


def scene_path(name):
    if os.path.sep in name or name.endswith(".json"):
        return os.path.abspath(name)
    return os.path.join(HERE, "scenes", name + ".json")


def run(cmd, log, env=None, what=""):
    with open(log, "w") as f:
        f.write("$ " + " ".join(cmd) + "\n")
        f.flush()
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
        f.write(p.stdout)
    if p.returncode != 0:
        tail = "\n".join(p.stdout.splitlines()[-15:])
        raise RuntimeError(f"{what} failed (exit {p.returncode}); log {log}:\n{tail}")
    return p.stdout


def blender_cmd(args, *script_args):
    return [args.blender, "-b", "--factory-startup", "-noaudio", "-t", str(args.threads), "--python-exit-code", "1",
            "--python", os.path.join(HERE, "blender_side.py"), "--", *script_args]


def cycles_log_times(log, spp):
    """Sampling time from Blender's status lines: 'Time:MM:SS.ss' of 'Sample 0/N' to that of 'Sample N/N'
    (10 ms resolution), and Blender's own final 'Time' (the render as Blender reports it)."""
    def secs(m, s, h="0"):
        return int(h or 0) * 3600 + int(m) * 60 + float(s)
    t = r"Time:\s*(?:(\d+):)?(\d+):(\d+\.\d+)"
    start = re.search(t + r".*\| Sample 0/" + str(spp) + r"\b", log)
    end = re.search(t + r".*\| Sample " + str(spp) + "/" + str(spp) + r"\b", log)
    out = {}
    if start and end:
        out["sampling_s"] = secs(end.group(2), end.group(3), end.group(1)) - \
            secs(start.group(2), start.group(3), start.group(1))
        out["setup_s"] = secs(start.group(2), start.group(3), start.group(1))
    final = re.findall(r"^ Time:\s*(?:(\d+):)?(\d+):(\d+\.\d+)", log, re.M)
    if final:
        h, m, s = final[-1]
        out["blender_time_s"] = secs(m, s, h)
    return out


def run_cycles(args, job, out):
    job = dict(job)
    job.update({"spp": args.spp, "cycles_bounces": args.cycles_bounces if args.cycles_bounces is not None
                else cycles_bounces(job["max_bounces"]), "step_rate": args.step_rate, "max_steps": args.max_steps,
                "seed": args.seed, "threads": args.threads, "pixel_filter": "BOX", "filter_width": 1.0,
                "save_blend": os.path.join(out, "scene.blend")})
    job_file = os.path.join(out, "blender_job.json")
    with open(job_file, "w") as f:
        json.dump(job, f, indent=1)
    exr, res_file = os.path.join(out, "cycles.exr"), os.path.join(out, "cycles_result.json")
    t0 = time.perf_counter()
    log = run(blender_cmd(args, "render", job_file, exr, res_file), os.path.join(out, "cycles.log"),
              what="Blender/Cycles")
    process_s = time.perf_counter() - t0
    with open(res_file) as f:
        r = json.load(f)
    r["process_s"] = process_s
    r.update(cycles_log_times(log, job["spp"]))
    r["exr"] = exr
    return r


def parse_ghost_sets(items):
    """--ghost-set PASS.PROPERTY=VALUE (repeatable) as ghost-render arguments: ['--set', 'PASS.PROPERTY=VALUE', ...].
    Raises ValueError on an item that is not of that form."""
    out = []
    for item in items or []:
        if not re.fullmatch(r"[^\s=.]+\.[^\s=]+=\S.*", item):
            raise ValueError(f"--ghost-set: expected PASS.PROPERTY=VALUE, got '{item}'")
        out += ["--set", item]
    return out


def ghost_frames(spp, spp_per_frame):
    """(spp per frame, frames) of a ghost-render run of `spp` samples per pixel in frames of at most spp_per_frame."""
    per = min(spp, spp_per_frame)
    if spp % per:
        raise RuntimeError(f"{spp} spp is not a multiple of --ghost-spp-per-frame {per}")
    return per, spp // per


def reference_plan(spp, spp_per_frame):
    """The reference as two halves of one frame sequence (ghost-render --sample-range): (spp per frame, frames,
    [(0, F/2), (F/2, F)]). Merged they are the F-frame render; their difference estimates the reference's noise."""
    per, frames = ghost_frames(spp, spp_per_frame)
    if frames % 2:
        raise RuntimeError(f"--reference-spp {spp}: {frames} frames of {per} spp, not an even number (two halves)")
    return per, frames, [(0, frames // 2), (frames // 2, frames)]


def reference_key(label, resolution, spp, seed, max_bounces):
    """The reference's cache folder name: what decides its image (the scene file's hash is checked as well)."""
    w, h = resolution
    return f"reference_{label}_{w}x{h}_{spp}spp_seed{seed}_b{max_bounces}"


def equal_error(ghost_s, ghost_spp, ghost_relmse, cycles_s, cycles_spp, cycles_relmse, target=None):
    """Equal-error comparison under relMSE = c / spp (independent samples, no bias): each side's c from its
    measured relMSE at its spp, the spp each needs for the common relMSE `target` (default ours as measured), the
    time that takes at its measured time per sample, and the ratio ours / Cycles (> 1: Cycles is faster at equal
    error; the target cancels in it). None when a relMSE is not positive (nothing to scale)."""
    if min(ghost_relmse, cycles_relmse) <= 0 or min(ghost_s, cycles_s, ghost_spp, cycles_spp) <= 0:
        return None
    target = ghost_relmse if target is None else target
    need_g, need_c = ghost_spp * ghost_relmse / target, cycles_spp * cycles_relmse / target
    tte_g, tte_c = ghost_s * need_g / ghost_spp, cycles_s * need_c / cycles_spp
    return {"target_relmse": target, "ghost_spp_needed": need_g, "cycles_spp_needed": need_c,
            "ghost_time_s": tte_g, "cycles_time_s": tte_c, "time_ratio": tte_g / tte_c, "ours_speed": tte_c / tte_g}


def ghost_env(args):
    env = dict(os.environ)
    env["LP_NUM_THREADS"] = str(args.threads)  # lavapipe's worker threads: the same cores as Cycles' -t
    return env


def ghost_common(args, scene_file, resolution, seed):
    w, h = resolution
    return [args.ghost_render, "--graph", os.path.join(args.repo, "graphs", "null_scattering.json"),
            "--scene", scene_file, "--res", f"{w}x{h}", "--seed", str(seed)]


def ghost_figures(log, profile, frames, expected_paths):
    """PathTracer GPU time (profile, every frame), frame loop time and path metrics of one ghost-render run."""
    with open(profile) as f:
        prof = json.load(f)
    keys = [k for k in prof["events"] if k.endswith("/PathTracer/gpu_time")]
    if len(keys) != 1:
        raise RuntimeError(f"profile {profile}: expected one PathTracer gpu_time event, found {keys}")
    records = prof["events"][keys[0]]["records"]
    if len(records) != frames:
        raise RuntimeError(f"profile {profile}: {len(records)} PathTracer records for {frames} frames")
    r = {"gpu_s": sum(records) / 1000.0, "frames": frames}
    done = re.search(r"done: (\d+) frames in ([\d.]+) ms", log)
    if done:
        r["wall_s"] = float(done.group(2)) / 1000.0
    metrics = dict((k, float(v)) for k, v in re.findall(r"^(\S+) = (\S+)$", log, re.M))
    r["collisions_per_path"] = metrics.get("PathTracer.collisionsPerPath")
    r["paths"] = metrics.get("PathTracer.paths")
    r["truncated_paths"] = metrics.get("PathTracer.truncatedPaths")
    r["discarded_paths"] = metrics.get("PathTracer.discardedPaths")
    # ghost-render prints metrics with 6 significant digits.
    if r["paths"] is None or abs(r["paths"] - expected_paths) > 1e-5 * expected_paths:
        raise RuntimeError(f"ghost-render traced {r['paths']} paths, expected {expected_paths}")
    return r


def run_ghost(args, scene_file, job, out):
    """Warm-up run (kernel compile, cached on disk), then the timed run: spp as frames of spp_per_frame, with the
    --ghost-set properties (both runs)."""
    w, h = job["resolution"]
    per, frames = ghost_frames(args.spp, args.ghost_spp_per_frame)
    env = ghost_env(args)
    common = ghost_common(args, scene_file, job["resolution"], args.seed) + args.ghost_set_args
    warm = os.path.join(out, "ghost_warmup")
    run(common + ["--frames", "1", "--spp", "1", "--out", warm], os.path.join(out, "ghost_warmup.log"), env,
        "ghost-render (warm-up)")
    gdir = os.path.join(out, "ghost")
    profile = os.path.join(out, "ghost_profile.json")
    t0 = time.perf_counter()
    log = run(common + ["--frames", str(frames), "--spp", str(per), "--warmup", "0", "--out", gdir,
                        "--profile", profile], os.path.join(out, "ghost.log"), env, "ghost-render")
    process_s = time.perf_counter() - t0
    r = ghost_figures(log, profile, frames, w * h * args.spp)
    r.update({"spp_per_frame": per, "process_s": process_s, "sets": list(args.ghost_set)})
    r["exr"] = os.path.join(gdir, "Accumulate.output.exr")
    return r


def file_sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def renderer_sha256(ghost_render, repo):
    """What decides our image besides the scene and the settings: the ghost-render binary, the graph it renders and
    every kernel source it compiles at run time (repo/shaders and repo/passes, *.glsl and *.comp), hashed with their
    paths relative to the repository. A cached reference made by another renderer is stale."""
    graph = os.path.join(repo, "graphs", "null_scattering.json")
    files = [("bin/ghost-render", ghost_render), ("graphs/null_scattering.json", graph)]
    for top in ("shaders", "passes"):
        for d, _, names in os.walk(os.path.join(repo, top)):
            for n in names:
                if n.endswith((".glsl", ".comp")):
                    full = os.path.join(d, n)
                    files.append((os.path.relpath(full, repo), full))
    h = hashlib.sha256()
    for rel, full in sorted(files):
        h.update(rel.encode() + b"\0")
        with open(full, "rb") as f:
            h.update(hashlib.sha256(f.read()).digest())
    return h.hexdigest()


def run_reference(args, scene_file, job, label, out):
    """Our high-spp reference (no --ghost-set, seed --reference-seed): two halves of one frame sequence, cached in
    out/<reference_key>/ and reused while the key, the scene file's hash and the renderer's (renderer_sha256) match."""
    w, h = job["resolution"]
    spp, seed = args.reference_spp, args.reference_seed
    per, frames, halves = reference_plan(spp, args.ghost_spp_per_frame)
    rdir = os.path.join(out, reference_key(label, job["resolution"], spp, seed, job["max_bounces"]))
    meta_file = os.path.join(rdir, "reference.json")
    ident = {"scene_file": scene_file, "scene_sha256": file_sha256(scene_file), "resolution": [w, h], "spp": spp,
             "seed": seed, "max_bounces": job["max_bounces"], "spp_per_frame": per, "frames": frames,
             "renderer_sha256": renderer_sha256(args.ghost_render, args.repo)}
    if os.path.exists(meta_file):
        with open(meta_file) as f:
            meta = json.load(f)
        if {k: meta.get(k) for k in ident} == ident and all(os.path.exists(p["exr"]) for p in meta["halves"]):
            meta.update(cached=True, dir=rdir)
            return meta
        print(f"[{label}] cached reference {rdir} is stale (scene, renderer or settings changed): rendering again",
              flush=True)
    os.makedirs(rdir, exist_ok=True)
    env = ghost_env(args)
    common = ghost_common(args, scene_file, job["resolution"], seed)
    parts = []
    for i, (a, b) in enumerate(halves):
        profile = os.path.join(rdir, f"half{i}_profile.json")
        t0 = time.perf_counter()
        log = run(common + ["--spp", str(per), "--sample-range", f"{a}:{b}", "--warmup", "0",
                            "--out", os.path.join(rdir, f"half{i}"), "--profile", profile],
                  os.path.join(rdir, f"half{i}.log"), env, "ghost-render (reference)")
        r = ghost_figures(log, profile, b - a, w * h * per * (b - a))
        r.update({"process_s": time.perf_counter() - t0, "range": [a, b],
                  "exr": os.path.join(rdir, f"half{i}", "Accumulate.output.exr")})
        parts.append(r)
    meta = dict(ident, halves=parts, gpu_s=sum(p["gpu_s"] for p in parts),
                process_s=sum(p["process_s"] for p in parts))
    merge = os.path.join(os.path.dirname(os.path.abspath(args.ghost_render)), "ghost-merge")
    if os.access(merge, os.X_OK):  # the merged EXR, for ghost-compare --reference and for looking at
        meta["exr"] = os.path.join(rdir, "reference.exr")
        run([merge] + [p["exr"] for p in parts] + ["--out", meta["exr"]], os.path.join(rdir, "merge.log"),
            what="ghost-merge")
    with open(meta_file, "w") as f:
        json.dump(meta, f, indent=1)
    meta.update(cached=False, dir=rdir)
    return meta


def measure_errors(args, ref, images, out):
    res_file = os.path.join(out, "errors.json")
    a, b = ref["halves"]
    run(blender_cmd(args, "errors", res_file, a["exr"], str(a["frames"]), b["exr"], str(b["frames"]),
                    *[f"{k}={v}" for k, v in images.items()]), os.path.join(out, "errors.log"),
        what="Blender (errors against the reference)")
    with open(res_file) as f:
        return json.load(f)


def compare(args, ghost_exr, cycles_exr, out):
    res_file, png = os.path.join(out, "compare.json"), os.path.join(out, "ghost_cycles_diff.png")
    run(blender_cmd(args, "compare", ghost_exr, cycles_exr, str(args.grid), png, res_file),
        os.path.join(out, "compare.log"), what="Blender (image compare)")
    with open(res_file) as f:
        r = json.load(f)
    r["png"] = png
    return r


def bench_scene(args, name):
    scene_file = scene_path(name)
    job = convert.convert(scene_file, args.shared, args.generated, args.res)
    label = os.path.splitext(os.path.basename(scene_file))[0]
    out = os.path.join(args.out, label)
    os.makedirs(out, exist_ok=True)
    w, h = job["resolution"]
    print(f"[{label}] {w}x{h}, {args.spp} spp, {job['max_bounces']} bounces: Cycles ...", flush=True)
    cy = run_cycles(args, job, out)
    print(f"[{label}] Cycles sampling {cy.get('sampling_s', float('nan')):.2f} s; ghost-render ...", flush=True)
    gh = run_ghost(args, scene_file, job, out)
    print(f"[{label}] ghost PathTracer GPU {gh['gpu_s']:.2f} s; comparing ...", flush=True)
    cmp = compare(args, gh["exr"], cy["exr"], out)
    samples = w * h * args.spp
    cycles_s = cy.get("sampling_s", cy["render_call_s"])
    worst = max(cmp["regions"], key=lambda r: abs(r["rel"]))
    mean_abs = sum(abs(r["rel"]) for r in cmp["regions"]) / len(cmp["regions"])
    ok = abs(worst["rel"]) <= args.bound and abs(cmp["whole"]["rel"]) <= args.bound
    eq = None
    if args.equal_error:
        eq = equal_error_scene(args, scene_file, job, label, out, gh, cy, cycles_s)
    return {"equal_error": eq, "scene": label, "scene_file": scene_file, "resolution": [w, h], "spp": args.spp,
            "max_bounces": job["max_bounces"], "cycles_bounces": cy["cycles_bounces"], "step_rate": args.step_rate,
            "threads": args.threads, "ghost": gh, "cycles": cy, "compare": cmp,
            "ghost_s": gh["gpu_s"], "cycles_s": cycles_s,
            "ghost_samples_per_s": samples / gh["gpu_s"], "cycles_samples_per_s": samples / cycles_s,
            "ratio": cycles_s / gh["gpu_s"], "region_mean_abs_rel": mean_abs, "worst_region": worst,
            "whole_rel": cmp["whole"]["rel"], "pass": ok}


def equal_error_scene(args, scene_file, job, label, out, gh, cy, cycles_s):
    print(f"[{label}] reference {args.reference_spp} spp, seed {args.reference_seed} ...", flush=True)
    ref = run_reference(args, scene_file, job, label, out)
    print(f"[{label}] reference {'cached, rendered' if ref['cached'] else 'rendered'} in {ref['gpu_s']:.1f} s "
          f"PathTracer GPU ({ref['process_s']:.1f} s processes); errors ...", flush=True)
    err = measure_errors(args, ref, {"ghost": gh["exr"], "cycles": cy["exr"]}, out)
    g, c = err["images"]["ghost"], err["images"]["cycles"]
    ref_relmse = err.get("reference_relmse_lum")
    eq = {"reference": {k: ref.get(k) for k in ("spp", "seed", "gpu_s", "process_s", "cached", "exr", "frames",
                                                 "dir")},
          "errors": err, "target": args.target_relmse,
          "raw": equal_error(gh["gpu_s"], args.spp, g["relmse_lum"], cycles_s, args.spp, c["relmse_lum"],
                             args.target_relmse)}
    if ref_relmse is not None:  # the reference's noise taken out of both (a rough correction: see the README)
        eq["ref_removed"] = equal_error(gh["gpu_s"], args.spp, g["relmse_lum"] - ref_relmse, cycles_s, args.spp,
                                        c["relmse_lum"] - ref_relmse, args.target_relmse)
    return eq


def fmt(x, spec):
    return "n/a" if x is None else format(x, spec)


def print_equal_error_table(results, args):
    head = ("scene", "spp", "ref spp", "ref s", "ghost s", "cycles s", "S/s ratio", "ghost MAPE", "cycles MAPE",
            "ghost relMSE", "cycles relMSE", "ref relMSE", "target relMSE", "ghost spp", "cycles spp",
            "time ours/Cycles", "ours speed", "ours speed (ref removed)")
    rows = []
    for r in results:
        eq = r.get("equal_error")
        if not eq:
            continue
        e, raw, rm = eq["errors"], eq["raw"] or {}, eq.get("ref_removed") or {}
        g, c = e["images"]["ghost"], e["images"]["cycles"]
        rows.append((r["scene"], str(r["spp"]), str(eq["reference"]["spp"]),
                     f"{eq['reference']['gpu_s']:.1f}" + (" (cached)" if eq["reference"]["cached"] else ""),
                     f"{r['ghost_s']:.2f}", f"{r['cycles_s']:.2f}", f"{r['ratio']:.3f}",
                     f"{g['mape_lum']:.4f}", f"{c['mape_lum']:.4f}", f"{g['relmse_lum']:.3g}",
                     f"{c['relmse_lum']:.3g}", fmt(e.get("reference_relmse_lum"), ".2g"),
                     fmt(raw.get("target_relmse"), ".3g"), fmt(raw.get("ghost_spp_needed"), ".0f"),
                     fmt(raw.get("cycles_spp_needed"), ".0f"), fmt(raw.get("time_ratio"), ".2f"),
                     fmt(raw.get("ours_speed"), ".3f"), fmt(rm.get("ours_speed"), ".3f")))
    if not rows:
        return
    widths = [max(len(x) for x in col) for col in zip(head, *rows)]
    line = lambda cells: "| " + " | ".join(c.ljust(wd) for c, wd in zip(cells, widths)) + " |"  # noqa: E731
    print()
    print(f"Equal error (reference: ours, {args.reference_spp} spp, seed {args.reference_seed}, no --ghost-set):")
    print(line(head))
    print("|" + "|".join("-" * (wd + 2) for wd in widths) + "|")
    for row in rows:
        print(line(row))
    for r in results:
        eq = r.get("equal_error")
        if eq:
            g, c = eq["errors"]["images"]["ghost"], eq["errors"]["images"]["cycles"]
            print(f"  {r['scene']}: RGB (ErrorMeasure's mean over channels) MAPE ghost {g['mape_rgb']:.4f} cycles "
                  f"{c['mape_rgb']:.4f}, relMSE ghost {g['relmse_rgb']:.3g} cycles {c['relmse_rgb']:.3g}, reference "
                  f"{fmt(eq['errors'].get('reference_relmse_rgb'), '.2g')}; reference {eq['reference']['dir']}")
    print("Errors of luminance against the reference r (ErrorMeasure's terms): MAPE = mean(|x - r| / (r + 0.01)), "
          "relMSE = mean((x - r)^2 / (r^2 + 0.01)). ref s: the reference's PathTracer GPU time. ref relMSE: the "
          "reference's own noise, mean((a - b)^2 / 4 / (r^2 + 0.01)) over its two halves a, b; it is in both "
          "errors. Cycles' error includes its ray-marching bias (the reference is ours). ghost spp / cycles spp: "
          "samples each needs for the target relMSE (ours as measured unless --target-relmse) under relMSE ~ "
          "1/spp; time ours/Cycles: time to that error, ours over Cycles (> 1: Cycles is faster at equal error); "
          "ours speed = its inverse; (ref removed): the same with ref relMSE subtracted from both errors (n/a if "
          "an error drops to <= 0). The reference noise and Cycles' bias both make the raw figure understate "
          "Cycles' lead when ours is the noisier.")


def print_table(results, bound):
    head = ("scene", "spp", "res", "bounces", "ghost s", "(wall)", "cycles s", "(call)", "ratio", "ghost S/s",
            "cycles S/s", "coll/path", "whole", "mean|reg|", "worst reg", "agree")
    rows = []
    for r in results:
        wr = r["worst_region"]
        rows.append((r["scene"], str(r["spp"]), "%dx%d" % tuple(r["resolution"]),
                     f"{r['max_bounces']} (C {r['cycles_bounces']})", f"{r['ghost_s']:.2f}",
                     f"{r['ghost'].get('wall_s', float('nan')):.2f}", f"{r['cycles_s']:.2f}",
                     f"{r['cycles']['render_call_s']:.2f}", f"{r['ratio']:.3f}",
                     f"{r['ghost_samples_per_s']:.3g}", f"{r['cycles_samples_per_s']:.3g}",
                     f"{r['ghost']['collisions_per_path']:.2f}", f"{100 * r['whole_rel']:+.2f}%",
                     f"{100 * r['region_mean_abs_rel']:.2f}%",
                     f"{100 * wr['rel']:+.2f}% (r{wr['row']}c{wr['col']})",
                     "PASS" if r["pass"] else "FAIL"))
    widths = [max(len(x) for x in col) for col in zip(head, *rows)]
    line = lambda cells: "| " + " | ".join(c.ljust(wd) for c, wd in zip(cells, widths)) + " |"  # noqa: E731
    print(line(head))
    print("|" + "|".join("-" * (wd + 2) for wd in widths) + "|")
    for row in rows:
        print(line(row))
    print(f"ghost s: sum of the PathTracer's GPU time over the rendering frames (profile), after a warm-up run; "
          f"(wall): ghost-render's frame loop. cycles s: sampling, first 'Sample' status to render_post; (call): "
          f"the whole bpy.ops.render.render (sync, BVH, volume load, sampling, EXR write). ratio = ghost samples/s "
          f"over Cycles samples/s (>= 1: at or above Cycles). whole / regions: relative difference of mean "
          f"luminance, ghost vs Cycles; agree: every region and the whole within {100 * bound:g}%.")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", default=",".join(DEFAULT_SCENES),
                    help="comma-separated names in bench/cycles/scenes/ or scene file paths (default: %(default)s)")
    ap.add_argument("--spp", type=int, default=1024, help="samples per pixel on both sides (default 1024)")
    ap.add_argument("--res", help="WxH, overrides the scenes' render.resolution")
    ap.add_argument("--threads", type=int, default=os.cpu_count(), help="CPU threads for both (default: all)")
    ap.add_argument("--step-rate", type=float, default=1.0,
                    help="Cycles volume step rate (step = voxel size times this; default 1.0)")
    ap.add_argument("--max-steps", type=int, default=100000, help="Cycles volume_max_steps (default 100000)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--grid", type=int, default=4, help="regions per side for the region means (default 4)")
    ap.add_argument("--bound", type=float, default=0.02, help="agreement bound on region means (default 0.02)")
    ap.add_argument("--cycles-bounces", type=int, help="override Cycles' bounce limit (convention checks)")
    ap.add_argument("--ghost-spp-per-frame", type=int, default=64,
                    help="PathTracer spp per frame (frames = spp / this; default 64)")
    ap.add_argument("--out", default="build/bench-cycles", help="output folder (default %(default)s)")
    ap.add_argument("--ghost-render", default=os.path.join(REPO, "build", "bin", "ghost-render"))
    ap.add_argument("--blender", default="blender")
    ap.add_argument("--repo", default=REPO, help="repository root (graphs/) (default: this checkout)")
    ap.add_argument("--shared", default=os.environ.get("GHOST_SHARED_DIR", os.path.join(os.path.dirname(REPO),
                                                                                          "shared")))
    ap.add_argument("--generated", default=os.environ.get("GHOST_GENERATED_DIR"),
                    help="${GENERATED} (default: the ghost-render's build/generated)")
    ap.add_argument("--keep-going", action="store_true", help="go on with the next scene after a failure")
    ap.add_argument("--ghost-set", action="append", default=[], metavar="PASS.PROPERTY=VALUE",
                    help="ghost-render --set for the timed run (and its warm-up) only, not the reference "
                         "(repeatable), e.g. --ghost-set PathTracer.lookup=trilinear")
    ap.add_argument("--equal-error", action="store_true",
                    help="also errors against a high-spp reference of ours and the equal-error time ratio")
    ap.add_argument("--reference-spp", type=int, default=8192, help="the reference's spp (default 8192)")
    ap.add_argument("--reference-seed", type=int, default=77,
                    help="the reference's seed, not --seed (default 77)")
    ap.add_argument("--target-relmse", type=float,
                    help="common relMSE for the samples-needed columns (default: ours as measured)")
    args = ap.parse_args(argv)
    try:
        args.ghost_set_args = parse_ghost_sets(args.ghost_set)
    except ValueError as e:
        ap.error(str(e))
    if args.equal_error:
        if args.reference_seed == args.seed:
            ap.error("--reference-seed must differ from --seed (the reference's noise must be independent)")
        if args.reference_spp < 1 or (args.target_relmse is not None and args.target_relmse <= 0):
            ap.error("--reference-spp and --target-relmse must be positive")
        try:
            reference_plan(args.reference_spp, args.ghost_spp_per_frame)
        except RuntimeError as e:
            ap.error(str(e))
    if args.res:
        m = re.fullmatch(r"(\d+)x(\d+)", args.res)
        if not m:
            ap.error(f"--res: expected WxH, got '{args.res}'")
        args.res = [int(m.group(1)), int(m.group(2))]
    if args.spp < 1 or args.threads < 1 or args.ghost_spp_per_frame < 1:
        ap.error("--spp, --threads and --ghost-spp-per-frame must be positive")
    if args.generated is None:
        args.generated = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(args.ghost_render))),
                                      "generated")
    # Relative folders are the caller's, not the scene file's (the converter resolves ${GENERATED} and ${SHARED}).
    args.generated, args.shared = os.path.abspath(args.generated), os.path.abspath(args.shared)
    if not os.access(args.ghost_render, os.X_OK):
        ap.error(f"--ghost-render: '{args.ghost_render}' is not an executable (build the project first)")
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)

    print(f"cycles_bench: {args.spp} spp, {args.threads} threads, seed {args.seed}, ghost-render --set: "
          f"{' '.join(args.ghost_set) if args.ghost_set else '(none)'}"
          + (f"; equal error: reference {args.reference_spp} spp, seed {args.reference_seed}, without the sets"
             if args.equal_error else ""), flush=True)
    results, failures = [], []
    for name in [s for s in args.scenes.split(",") if s]:
        try:
            results.append(bench_scene(args, name))
        except (convert.ConversionError, RuntimeError, OSError) as e:
            print(f"cycles_bench: {e}", file=sys.stderr)
            failures.append(name)
            if not args.keep_going:
                break
    if results:
        print()
        if args.ghost_set:
            print(f"ghost-render --set (timed run): {' '.join(args.ghost_set)}")
        print_table(results, args.bound)
        print_equal_error_table(results, args)
        for r in results:
            print(f"  {r['scene']}: side by side {r['compare']['png']}")
    summary = os.path.join(args.out, "summary.json")
    with open(summary, "w") as f:
        json.dump({"results": results, "failed": failures,
                   "settings": {k: v for k, v in vars(args).items() if k not in ("res", "ghost_set_args")}
                   | {"res": args.res}}, f, indent=1)
    print(f"wrote {summary}")
    if failures:
        return 1
    return 0 if all(r["pass"] for r in results) else 3


if __name__ == "__main__":
    sys.exit(main())
