#!/usr/bin/env python3
# plot_results.py: the plots of a ghost-compare report, drawn with matplotlib from results.json. Per scene:
#   <scene>/mape_per_frame.png  MAPE of each frame's estimate against the frame index, one line per method
#   <scene>/mape_vs_time.png    the same MAPE against the GPU time spent so far (cumulative ms), so methods
#                               are compared at equal time
# usage: plot_results.py RESULTS.json OUT_DIR
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402


def plot_scene(scene, out_dir):
    folder = os.path.join(out_dir, scene["name"])
    os.makedirs(folder, exist_ok=True)
    for kind in ("per_frame", "vs_time"):
        fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=100)
        for method in scene["methods"]:
            frames = method["frames"]
            mape = [f["mape"] for f in frames]
            if kind == "per_frame":
                x = [f["frame"] for f in frames]
            else:
                x, total = [], 0.0
                for f in frames:
                    total += f["gpu_ms"]
                    x.append(total)
            label = method["name"] + (f" ({method['spp']} spp)" if "spp" in method else "")
            ax.plot(x, mape, marker="o", markersize=3, label=label)
        ax.set_xlabel("frame" if kind == "per_frame" else "cumulative GPU time (ms)")
        ax.set_ylabel("MAPE")
        ax.set_title(f"{scene['name']}: MAPE " + ("per frame" if kind == "per_frame" else "vs GPU time"))
        ax.set_ylim(bottom=0)
        ax.grid(True, alpha=0.3)
        ax.legend()
        fig.tight_layout()
        # Published whole, as every output of ghost-compare: a unique temporary beside it, then a rename.
        path = os.path.join(folder, f"mape_{kind}.png")
        tmp = os.path.join(folder, f".mape_{kind}.png.tmp-{os.getpid()}")
        fig.savefig(tmp, format="png")
        os.replace(tmp, path)
        plt.close(fig)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: plot_results.py RESULTS.json OUT_DIR")
    with open(sys.argv[1]) as f:
        results = json.load(f)
    for scene in results["scenes"]:
        plot_scene(scene, sys.argv[2])


if __name__ == "__main__":
    main()
