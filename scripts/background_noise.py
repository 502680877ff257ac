#!/usr/bin/env python3
"""What reuse does to pixels whose own estimate is exact (README "Reuse ablation", "No new noise where there was none").

For a scene under a constant sky, renders graphs/ghost_restir.json with Accumulate off: Initial alone (Temporal and
Spatial off) with three seeds, and the whole graph with each GBuffer.background rule (bounds: the old one, density:
the default). A pixel-frame is "Initial exact" when Initial alone gives the sky colour in all three runs; it is
"background" when the G-buffer marks it so (posW.w = -1 with the density rule). Over the second half of the frames it
prints, as a Markdown table, the share of those pixel-frames where the whole graph's frame differs from Initial
alone's (same seed) by more than 1% of the sky, and the largest difference, per rule and per group, for a static
camera (the scene's keyframes removed) and the scene's own (moving) camera.

With --check it exits 1 when any background pixel-frame changed by more than 1% under the density rule (the rule's
promise; CTest background_noise_script runs it small).

  usage: PYTHONPATH=build/python /usr/bin/python3 scripts/background_noise.py [--scene scenes/smoke_pan.json]
         [--res 64x64] [--frames 16] [--check]
"""
import argparse
import json
import sys

import numpy as np

import ghost


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scene", default="scenes/smoke_pan.json")
    ap.add_argument("--res", default="64x64")
    ap.add_argument("--frames", type=int, default=16)
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args()
    try:
        res = tuple(int(v) for v in a.res.split("x"))
        assert len(res) == 2 and min(res) > 0
    except (ValueError, AssertionError):
        sys.exit(f"background_noise: --res: expected WxH with positive integers, got '{a.res}'")
    if a.frames < 2:
        sys.exit(f"background_noise: --frames: expected at least 2, got {a.frames}")
    device = ghost.Device()
    colour = None
    try:
        with open(a.scene) as f:
            colour = json.load(f).get("environment", {}).get("color")
    except (OSError, ValueError) as e:
        sys.exit(f"background_noise: {a.scene}: {e}")
    if not colour or len(colour) != 3:
        sys.exit(f"background_noise: {a.scene}: environment.color: expected a constant sky [r, g, b] "
                 "(a sky map has no exact pixels)")
    env = np.array(colour, np.float32)
    half = a.frames // 2

    def run(static, sets, seed=1, posw=False):
        scene = ghost.Scene.load(a.scene)
        if static:
            cam = dict(scene.camera)
            cam.pop("keyframes", None)
            scene.camera = cam
        g = ghost.Graph.load("graphs/ghost_restir.json")
        if posw:
            g.mark_output("GBuffer.posW")
        r = ghost.Renderer(device, scene, g, resolution=res, seed=seed)
        r.set("Accumulate.mode", "off")
        for k, v in sets.items():
            r.set(k, v)
        out, pw = [], []
        for _ in range(a.frames):
            r.render(frames=1, progress=False)
            out.append(r.output("Accumulate.output")[..., :3].copy())
            if posw:
                pw.append(r.output("GBuffer.posW")[..., 3].copy())
        return np.stack(out), (np.stack(pw) if posw else None)

    def share(rel, mask):
        z = rel[half:][mask[half:]]
        return "-" if z.size == 0 else f"{(z > 0.01).mean() * 100:.2f}% ({z.max():.2g}x)"

    off = {"Temporal.enabled": False, "Spatial.enabled": False}
    print(f"{a.scene}, {res[0]}x{res[1]}, frames {half}-{a.frames - 1} of {a.frames}:\n")
    print("| camera | Initial exact | of them background | changed, bounds | changed, density | background ones, "
          "bounds | background ones, density | the others, density |")
    print("|---|---|---|---|---|---|---|---|")
    broken = []
    for static in (True, False):
        inits = [run(static, off, seed=s)[0] for s in (1, 2, 3)]
        exact = np.all([np.abs(i - env).max(axis=3) <= 1e-5 * env.max() for i in inits], axis=0)
        rel, background = {}, None
        for rule in ("bounds", "density"):
            full, pw = run(static, {"GBuffer.background": rule}, posw=True)
            rel[rule] = np.abs(full - inits[0]).max(axis=3) / env.max()
            if rule == "density":
                background = pw == -1.0
        row = ["static" if static else "scene's camera", str(int(exact[half:].sum())),
               str(int((exact & background)[half:].sum())), share(rel["bounds"], exact), share(rel["density"], exact),
               share(rel["bounds"], exact & background), share(rel["density"], exact & background),
               share(rel["density"], exact & ~background)]
        print("| " + " | ".join(row) + " |")
        kept = (exact & background)[half:]
        if not kept.any() or (rel["density"][half:][kept] > 0.01).any():
            broken.append(row[0])
    if a.check and broken:
        sys.exit(f"background_noise: reuse changed background pixels (or there were none) with the density rule: "
                 f"{', '.join(broken)}")


if __name__ == "__main__":
    main()
