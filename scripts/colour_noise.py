#!/usr/bin/env python3
"""How much of a method's per-frame error is colour: the MAPE of its frames in RGB (as ghost-compare measures it)
beside the MAPE of their luminance, from a ghost-compare (or reuse_ablation.py) run's results.json and its EXRs.

  usage: PYTHONPATH=build/python /usr/bin/python3 scripts/colour_noise.py RESULTS_JSON [--window A:B]
             [--scene NAME ...] [--check]

RGB MAPE is ErrorMeasure's: the mean over pixels and channels of |x - r| / (r + 0.01); luminance MAPE the same of
L(x) against L(r), L = 0.2126 R + 0.7152 G + 0.0722 B (scene/Math.h). Ghost ReSTIR's target is the luminance of
F, so its reservoirs average luminance over their candidates but keep one sample's colour: where the
candidates' colours differ, the RGB error stays above the luminance error, while a path tracer's paths add colour
and luminance alike. Effective paths per pixel are given for both (Null-Scattering methods `ns_K` or
`null_scattering@K` in the same run, interpolated in log-log as reuse_ablation.py does). With --check the script
fails when its RGB MAPE differs from results.json's by more than 1e-4 relative on any frame (the same measure).
"""
import argparse
import json
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from reuse_ablation import effective_spp  # noqa: E402

try:
    import ghost
except ImportError as e:  # the module lives in the build tree
    sys.exit(f"colour_noise: cannot import the ghost module ({e}); run with PYTHONPATH=build/python")

LUMA = np.array([0.2126, 0.7152, 0.0722])


def fail(msg):
    sys.exit(f"colour_noise: {msg}")


def parse_window(text, frames):
    m = re.fullmatch(r"(\d+):(\d+)", text or "")
    if text is None:
        return frames // 2, frames
    if not m or int(m.group(1)) >= int(m.group(2)):
        fail(f"--window '{text}': expected A:B with A < B (frame indices)")
    return int(m.group(1)), int(m.group(2))


def load_rgb(path):
    if not os.path.isfile(path):
        fail(f"'{path}': no such EXR (results.json names it)")
    return np.asarray(ghost.read_exr(path), dtype=np.float64)[..., :3]


def mapes(image, reference):
    rgb = np.mean(np.abs(image - reference) / (reference + 0.01))
    li, lr = image @ LUMA, reference @ LUMA
    return float(rgb), float(np.mean(np.abs(li - lr) / (lr + 0.01)))


def ns_paths(name):
    m = re.fullmatch(r"(?:ns_|null_scattering@)(\d+)", name)
    return int(m.group(1)) if m else None


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("results")
    p.add_argument("--window", help="frames A:B (default: the second half)")
    p.add_argument("--scene", action="append", help="only these scenes (names as in results.json)")
    p.add_argument("--check", action="store_true", help="fail unless the RGB MAPE matches results.json's")
    a = p.parse_args(argv)
    if not os.path.isfile(a.results):
        fail(f"'{a.results}': no such file (a ghost-compare results.json)")
    try:
        with open(a.results) as f:
            results = json.load(f)
    except json.JSONDecodeError as e:
        fail(f"'{a.results}': not JSON ({e})")
    if not isinstance(results.get("scenes"), list):
        fail(f"'{a.results}': field 'scenes' missing or not a list (expected ghost-compare's results.json)")
    root = os.path.dirname(os.path.abspath(a.results))
    worst = 0.0
    print("| scene | method | MAPE, RGB | MAPE, luminance | eff. paths, RGB | eff. paths, luminance |")
    print("|---|---|---|---|---|---|")
    for scene in results["scenes"]:
        name = os.path.splitext(os.path.basename(scene.get("file", "")))[0]
        if a.scene and name not in a.scene:
            continue
        refs = {}
        rows = []
        for method in scene.get("methods", []):
            frames = method.get("frames", [])
            lo, hi = parse_window(a.window, len(frames))
            rgb, lum = [], []
            for fr in frames[lo:hi]:
                ri = fr.get("reference", 0)
                if ri not in refs:
                    refs[ri] = load_rgb(os.path.join(root, name, "reference", f"frame_{ri:03d}.exr"))
                x, y = mapes(load_rgb(os.path.join(root, fr["exr"])), refs[ri])
                worst = max(worst, abs(x - fr["mape"]) / max(fr["mape"], 1e-12))
                rgb.append(x)
                lum.append(y)
            if rgb:
                rows.append((method["name"], float(np.mean(rgb)), float(np.mean(lum))))
        ns_rgb = [(ns_paths(m), r) for m, r, _ in rows if ns_paths(m)]
        ns_lum = [(ns_paths(m), l) for m, _, l in rows if ns_paths(m)]
        for m, r, l in rows:
            er = effective_spp(r, ns_rgb)[1] if not ns_paths(m) else ""
            el = effective_spp(l, ns_lum)[1] if not ns_paths(m) else ""
            print(f"| {name} | {m} | {r:.4f} | {l:.4f} | {er} | {el} |")
    print(f"\nlargest relative difference from results.json's per-frame MAPE: {worst:.2e}")
    if a.check and worst > 1e-4:
        fail(f"the RGB MAPE differs from results.json's by {worst:.2e} relative (more than 1e-4)")


if __name__ == "__main__":
    main(sys.argv[1:])
