#!/usr/bin/env python3
"""Renders a graph on a scene with the Python module and shows the result with matplotlib; without a display (or
without matplotlib) it writes the outputs to a folder instead, as ghost-render would.

    PYTHONPATH=build/python python3 scripts/examples/render_and_show.py [--graph G] [--scene S] [--frames N]
"""
import argparse
import pathlib

import ghost

ROOT = pathlib.Path(__file__).resolve().parents[2]

ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
ap.add_argument("--graph", default=str(ROOT / "graphs/null_scattering.json"))
ap.add_argument("--scene", default=str(ROOT / "scenes/default.json"))
ap.add_argument("--frames", type=int, default=16)
ap.add_argument("--res", type=int, nargs=2, default=(256, 256), metavar=("W", "H"))
ap.add_argument("--out", default="out/render_and_show", help="where the outputs go without a display")
args = ap.parse_args()

device = ghost.Device()
r = ghost.Renderer(device, ghost.Scene.load(args.scene), ghost.Graph.load(args.graph), resolution=tuple(args.res))
r.render(frames=args.frames)
display = r.outputs[0]                # the first marked output is the display one (ToneMapper.output)
image = r.output(display)             # float32 (height, width, 4), no file round trip
gpu = {p: t["gpu_time"]["stats"]["median"] for p, t in r.profile()["passes"].items()}
print(f"{display}: {image.shape}, mean {image[..., :3].mean():.4f}; GPU ms per pass: {gpu}")

try:
    import matplotlib
    import matplotlib.pyplot as plt
except ImportError:
    plt = None
if plt is not None and matplotlib.get_backend().lower() not in ("agg", "pdf", "svg", "ps", "cairo", "template"):
    plt.imshow(image[..., :3].clip(0, 1))
    plt.title(f"{pathlib.Path(args.graph).stem} on {pathlib.Path(args.scene).stem}, {args.frames} frames")
    plt.axis("off")
    plt.show()
else:  # no display: the files ghost-render writes
    for f in r.save_outputs(args.out):
        print("wrote", f)
