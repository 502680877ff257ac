#!/usr/bin/env python3
"""Formats ghost-compare's results.json as the README's Results table: per scene, each method's mean MAPE and
relMSE over the frames and its median GPU ms per frame, the best MAPE in bold, then Ghost ReSTIR's speed against
the Baseline and what the paper reports (Ghost lowest MAPE everywhere; 1.10x faster than the Baseline on the bunny
cloud, 1.26x on Bistro smoke, slightly slower on the small plume).

  usage: scripts/paper_table.py RESULTS.json [--grid SCENE OUT.png]

--grid draws one scene's last frame for the reference and every method side by side, with the methods' error
maps below (the report's PNGs, tone-mapped as the editor shows them) and each method's MAPE, with matplotlib.
"""
import os
import json
import sys

PAPER = {
    "cloud": "bunny cloud: Ghost 1.10x faster than Baseline, lowest MAPE",
    "street_smoke": "Bistro smoke: Ghost 1.26x faster, lowest MAPE",
    "plume": "small plume: Ghost slightly slower, lowest MAPE",
}


def grid(results_path, results, scene, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.image as mpimg
    import matplotlib.pyplot as plt
    base = os.path.dirname(os.path.abspath(results_path))
    s = next((x for x in results["scenes"] if x["name"] == scene), None)
    if s is None:
        sys.exit(f"paper_table: --grid: no scene '{scene}' in {results_path} "
                 f"(scenes: {', '.join(x['name'] for x in results['scenes'])})")
    methods = s["methods"]
    cols = 1 + len(methods)
    fig, axes = plt.subplots(2, cols, figsize=(2.6 * cols, 3.6), squeeze=False)
    images = [("reference", os.path.join(base, scene, "reference.png"), None)]
    images += [(m["name"], os.path.join(base, scene, "methods", m["name"] + ".png"),
                os.path.join(base, scene, "methods", m["name"] + "_error.png")) for m in methods]
    by = {m["name"]: m for m in methods}
    for c, (name, png, err) in enumerate(images):
        top, bottom = axes[0][c], axes[1][c]
        top.imshow(mpimg.imread(png))
        title = name.replace("null_scattering@", "NS @ ")
        if name in by:
            title += f"\nMAPE {by[name]['mape']:.3f}, {by[name]['gpu_ms_median']:.0f} ms"
        top.set_title(title, fontsize=8)
        if err:
            bottom.imshow(mpimg.imread(err))
            bottom.set_title("error (MAPE per pixel)", fontsize=7)
        for ax in (top, bottom):
            ax.set_xticks([]), ax.set_yticks([])
        if not err:
            bottom.axis("off")
    fig.suptitle(f"{scene}: last frame at equal time ({results.get('device', '?')})", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    print(f"wrote {out}")


def main():
    if len(sys.argv) not in (2, 5) or (len(sys.argv) == 5 and sys.argv[2] != "--grid"):
        sys.exit(__doc__)
    try:
        with open(sys.argv[1]) as f:
            results = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        sys.exit(f"paper_table: '{sys.argv[1]}': {e}")
    print(f"Device: {results.get('device', '?')} ({results.get('driver', '?')}), mode {results.get('mode', '?')}, "
          f"{results.get('frames', '?')} frames at {results.get('resolution', '?')}.\n")
    print("| scene | method | MAPE | relMSE | GPU ms/frame | paths/px |")
    print("|---|---|---|---|---|---|")
    ratios = []
    for s in results["scenes"]:
        methods = s["methods"]
        best = min(m["mape"] for m in methods)
        for i, m in enumerate(methods):
            mape = f"{m['mape']:.4f}"
            if m["mape"] == best:
                mape = f"**{mape}**"
            spp = str(m.get("spp", "")) if m["name"].startswith("null_scattering") else ""
            note = " (note)" if m.get("notes") else ""
            print(f"| {s['name'] if i == 0 else ''} | {m['name']}{note} | {mape} | {m['relmse']:.4f} | "
                  f"{m['gpu_ms_median']:.1f} | {spp} |")
        by = {m["name"]: m for m in methods}
        if "ghost_restir" in by and "baseline" in by and by["ghost_restir"]["gpu_ms_median"] > 0:
            ratios.append((s["name"], by["baseline"]["gpu_ms_median"] / by["ghost_restir"]["gpu_ms_median"],
                           by["ghost_restir"]["mape"], by["baseline"]["mape"], best))
    print("\n| scene | Ghost speed vs Baseline (Baseline ms / Ghost ms) | Ghost MAPE lowest? | paper |")
    print("|---|---|---|---|")
    for name, ratio, ghost, baseline, best in ratios:
        lowest = "yes" if ghost == best else f"no ({ghost:.4f} vs best {best:.4f})"
        print(f"| {name} | {ratio:.2f}x | {lowest} | {PAPER.get(name, '')} |")
    if len(sys.argv) == 5:
        grid(sys.argv[1], results, sys.argv[3], sys.argv[4])


if __name__ == "__main__":
    main()
