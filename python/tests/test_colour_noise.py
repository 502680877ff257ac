"""scripts/colour_noise.py on a made-up ghost-compare output: a method whose frames have the reference's luminance
in another colour has a luminance MAPE of zero and an RGB MAPE that is not; --check compares the script's RGB MAPE
with the one results.json states and fails when they disagree. Run by CTest (python_module)."""
import json
import os
import pathlib
import subprocess
import sys

import numpy as np

import ghost

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "colour_noise.py"
LUMA = np.array([0.2126, 0.7152, 0.0722])


def rgba(rgb, n=4):
    img = np.ones((n, n, 4), dtype=np.float32)
    img[..., :3] = rgb
    return img


def mape(x, r):
    return float(np.mean(np.abs(x[..., :3].astype(np.float64) - r[..., :3]) / (r[..., :3] + 0.01)))


def write_run(tmp, stated_mape=None):
    ref = rgba([0.5, 0.5, 0.5])
    # Same luminance (0.5), another colour: R up, B down, G from the luminance.
    r, b = 0.8, 0.2
    g = (0.5 - LUMA[0] * r - LUMA[2] * b) / LUMA[1]
    colour = rgba([r, g, b])
    (tmp / "s" / "reference").mkdir(parents=True)
    (tmp / "s" / "methods" / "m").mkdir(parents=True)
    ghost.write_exr(tmp / "s" / "reference" / "frame_000.exr", ref)
    frames = []
    for f in range(2):
        path = f"s/methods/m/frame_{f:03d}.exr"
        ghost.write_exr(tmp / path, colour)
        frames.append({"exr": path, "frame": f, "reference": 0,
                       "mape": mape(colour, ref) if stated_mape is None else stated_mape})
    results = {"scenes": [{"file": "scenes/s.json", "methods": [{"name": "m", "frames": frames}]}]}
    (tmp / "results.json").write_text(json.dumps(results))
    return mape(colour, ref)


def run(tmp, *args):
    env = dict(os.environ)
    return subprocess.run([sys.executable, str(SCRIPT), str(tmp / "results.json"), *args], capture_output=True,
                          text=True, env=env)


def test_colour_only_error_has_zero_luminance_mape(tmp_path):
    expected = write_run(tmp_path)
    p = run(tmp_path, "--window", "0:2", "--check")
    assert p.returncode == 0, p.stderr
    row = [line for line in p.stdout.splitlines() if line.startswith("| s | m |")]
    assert len(row) == 1, p.stdout
    cells = [c.strip() for c in row[0].split("|")]
    assert abs(float(cells[3]) - expected) < 1e-4 and expected > 0.1
    assert float(cells[4]) < 1e-4


def test_check_fails_when_results_state_another_mape(tmp_path):
    write_run(tmp_path, stated_mape=0.05)
    p = run(tmp_path, "--window", "0:2", "--check")
    assert p.returncode != 0
    assert "differs from results.json" in p.stderr


def test_missing_results_file_is_named(tmp_path):
    p = run(tmp_path)
    assert p.returncode != 0
    assert "results.json" in p.stderr and "no such file" in p.stderr
