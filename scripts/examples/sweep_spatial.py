#!/usr/bin/env python3
"""A parameter sweep: Ghost ReSTIR's spatial reuse (Spatial.neighbours 1..8, and Spatial.radius) on a scene,
measured against a converged reference: MAPE of the per-frame estimate and GPU ms per frame for each setting, as a
table and, with matplotlib, a plot (sweep.png).

    PYTHONPATH=build/python python3 scripts/examples/sweep_spatial.py [--scene S] [--res W H] [--frames N]
"""
import argparse
import pathlib

import ghost

ROOT = pathlib.Path(__file__).resolve().parents[2]

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--scene", default=str(ROOT / "scenes/default.json"))
ap.add_argument("--res", type=int, nargs=2, default=(160, 90), metavar=("W", "H"))
ap.add_argument("--frames", type=int, default=8, help="frames per setting (the MAPE of the last one is kept)")
ap.add_argument("--neighbours", type=int, nargs="+", default=list(range(1, 9)))
ap.add_argument("--radii", type=float, nargs="+", default=[4.0, 16.0])
ap.add_argument("--reference-frames", type=int, default=16, help="frames of graphs/reference.json (16 paths each)")
ap.add_argument("--out", default="out/sweep_spatial")
args = ap.parse_args()

device = ghost.Device()
scene = ghost.Scene.load(args.scene)
res = tuple(args.res)
ref = ghost.Renderer(device, scene, ghost.Graph.load(str(ROOT / "graphs/reference.json")), resolution=res, seed=99)
ref.render(frames=args.reference_frames, progress=False)
reference = ref.output("Accumulate.output")

r = ghost.Renderer(device, scene, ghost.Graph.load(str(ROOT / "graphs/ghost_restir.json")), resolution=res, seed=1)
r.set("Accumulate.mode", "off")  # the per-frame estimate, as ghost-compare measures it
rows = []
for radius in args.radii:
    for n in args.neighbours:
        r.set("Spatial.radius", radius)
        r.set("Spatial.neighbours", n)  # also starts the frame sequence over
        r.render(frames=args.frames, progress=False)
        passes = r.profile()["passes"]
        ms = sum(t["gpu_time"]["records"][-1] for t in passes.values())  # the last frame's GPU time
        rows.append((radius, n, ghost.mape(r.output("Accumulate.output"), reference, device), ms))
        print(f"radius {radius:5.1f}  neighbours {n}  MAPE {rows[-1][2]:.4f}  {ms:8.2f} ms GPU per frame")

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("(matplotlib is not installed: no plot)")
else:
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for radius in args.radii:
        sel = [row for row in rows if row[0] == radius]
        a.plot([s[1] for s in sel], [s[2] for s in sel], "o-", label=f"radius {radius:g}")
        b.plot([s[1] for s in sel], [s[3] for s in sel], "o-", label=f"radius {radius:g}")
    a.set(xlabel="Spatial.neighbours", ylabel="MAPE (per-frame estimate)")
    b.set(xlabel="Spatial.neighbours", ylabel="GPU ms per frame")
    a.legend(), b.legend()
    pathlib.Path(args.out).mkdir(parents=True, exist_ok=True)
    fig.savefig(pathlib.Path(args.out) / "sweep.png", dpi=100, bbox_inches="tight")
    print("wrote", pathlib.Path(args.out) / "sweep.png")
