#!/usr/bin/env python3
"""The paper's three methods on a scene at equal time (README "Scripting in Python"): Ghost ReSTIR and the
Baseline render, Null-Scattering gets the paths per pixel that match Ghost ReSTIR's GPU time, and each last
frame's per-frame estimate is measured against a reference. GPU times leave out the first frame (warmup=1), whose
kernels compile on some drivers.  Usage: equal_time.py [SCENE] [FRAMES] [W H]"""
import sys, ghost

scene_file, frames = (sys.argv[1:2] or ["scenes/default.json"])[0], int((sys.argv[2:3] or [8])[0])
res = tuple(int(v) for v in sys.argv[3:5]) or (160, 90)
device, scene = ghost.Device(), ghost.Scene.load(scene_file)
def run(method, frames, **sets):
    r = ghost.Renderer(device, scene, ghost.Graph.load(f"graphs/{method}.json"), resolution=res, seed=1, warmup=1)
    for key, value in {"Accumulate.mode": "infinite" if method == "reference" else "off", **sets}.items():
        r.set(key, value)
    r.render(frames=frames, progress=False)
    ms = sum(t["gpu_time"]["stats"]["median"] for t in r.profile()["passes"].values())
    return r.output("Accumulate.output"), ms
reference, _ = run("reference", 16)
results = {m: run(m, frames) for m in ("ghost_restir", "baseline")}
spp = max(1, round(results["ghost_restir"][1] / run("null_scattering", 4)[1]))
results[f"null_scattering ({spp} spp)"] = run("null_scattering", frames, **{"PathTracer.spp": spp})
for method, (image, ms) in results.items():
    print(f"{method:28s} MAPE {ghost.mape(image, reference, device):.4f}  {ms:7.2f} ms GPU per frame")
