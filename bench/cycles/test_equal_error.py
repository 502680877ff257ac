#!/usr/bin/env python3
"""Tests of the Cycles benchmark's equal-error mode, pure parts (cycles_bench.py): the equal-error arithmetic, the
reference's halves and cache key, --ghost-set and the argument checks. No Blender, no renderer: runs under CTest
(bench_cycles_equal_error) and by hand: python3 bench/cycles/test_equal_error.py."""

import contextlib
import io
import os
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import cycles_bench  # noqa: E402


class EqualError(unittest.TestCase):
    def test_hand_measurement(self):
        # default_surfaces, 1024 spp both (README): ours relMSE 0.00085, Cycles 0.00012; Cycles 2.31x faster per
        # sample (ghost 10.38 s, Cycles 4.49 s). Cycles needs 1024 * 0.00012 / 0.00085 = 144.6 spp for our error.
        e = cycles_bench.equal_error(10.38, 1024, 0.00085, 4.49, 1024, 0.00012)
        self.assertAlmostEqual(e["target_relmse"], 0.00085)
        self.assertAlmostEqual(e["ghost_spp_needed"], 1024.0)
        self.assertAlmostEqual(e["cycles_spp_needed"], 1024 * 0.00012 / 0.00085)
        self.assertAlmostEqual(e["ghost_time_s"], 10.38)
        self.assertAlmostEqual(e["cycles_time_s"], 4.49 * 0.00012 / 0.00085)
        self.assertAlmostEqual(e["time_ratio"], 10.38 * 0.00085 / (4.49 * 0.00012))  # 16.4
        self.assertAlmostEqual(e["time_ratio"] * e["ours_speed"], 1.0)
        self.assertGreater(e["time_ratio"], 16.0)
        self.assertLess(e["time_ratio"], 16.6)

    def test_ratio_is_the_ratio_of_time_times_error(self):
        # relMSE = c / spp: the efficiency 1 / (time * relMSE) does not depend on spp or on the target.
        for target in (None, 1e-3, 1e-5):
            e = cycles_bench.equal_error(2.0, 256, 0.004, 8.0, 2048, 0.0005, target)
            self.assertAlmostEqual(e["time_ratio"], (2.0 * 0.004) / (8.0 * 0.0005))
        e = cycles_bench.equal_error(2.0, 256, 0.004, 8.0, 2048, 0.0005, 1e-3)
        self.assertAlmostEqual(e["ghost_spp_needed"], 1024.0)  # four times the error: four times the samples
        self.assertAlmostEqual(e["cycles_spp_needed"], 1024.0)
        self.assertAlmostEqual(e["ghost_time_s"], 8.0)          # 2 s for 256 spp
        self.assertAlmostEqual(e["cycles_time_s"], 4.0)         # 8 s for 2048 spp

    def test_equal_images_equal_speed(self):
        e = cycles_bench.equal_error(3.0, 1024, 0.001, 3.0, 1024, 0.001)
        self.assertAlmostEqual(e["time_ratio"], 1.0)
        self.assertAlmostEqual(e["cycles_spp_needed"], 1024.0)

    def test_no_positive_error_no_ratio(self):
        self.assertIsNone(cycles_bench.equal_error(1.0, 64, 0.01, 1.0, 64, 0.0))
        self.assertIsNone(cycles_bench.equal_error(1.0, 64, -1e-4, 1.0, 64, 0.01))  # reference noise removed: < 0
        self.assertIsNone(cycles_bench.equal_error(0.0, 64, 0.01, 1.0, 64, 0.01))


class Reference(unittest.TestCase):
    def test_two_halves_of_one_sequence(self):
        self.assertEqual(cycles_bench.reference_plan(8192, 64), (64, 128, [(0, 64), (64, 128)]))
        self.assertEqual(cycles_bench.reference_plan(128, 64), (64, 2, [(0, 1), (1, 2)]))
        self.assertEqual(cycles_bench.reference_plan(64, 32), (32, 2, [(0, 1), (1, 2)]))
        with self.assertRaises(RuntimeError):
            cycles_bench.reference_plan(192, 64)  # 3 frames: no equal halves
        with self.assertRaises(RuntimeError):
            cycles_bench.reference_plan(64, 64)   # 1 frame
        with self.assertRaises(RuntimeError):
            cycles_bench.reference_plan(100, 64)  # not whole frames

    def test_frames(self):
        self.assertEqual(cycles_bench.ghost_frames(1024, 64), (64, 16))
        self.assertEqual(cycles_bench.ghost_frames(16, 64), (16, 1))
        with self.assertRaises(RuntimeError):
            cycles_bench.ghost_frames(100, 64)

    def test_cache_key_names_what_decides_the_image(self):
        k = cycles_bench.reference_key("default_surfaces", [96, 54], 8192, 77, 8)
        self.assertEqual(k, "reference_default_surfaces_96x54_8192spp_seed77_b8")
        others = [cycles_bench.reference_key("dragon_sky", [96, 54], 8192, 77, 8),
                  cycles_bench.reference_key("default_surfaces", [54, 96], 8192, 77, 8),
                  cycles_bench.reference_key("default_surfaces", [96, 54], 4096, 77, 8),
                  cycles_bench.reference_key("default_surfaces", [96, 54], 8192, 78, 8),
                  cycles_bench.reference_key("default_surfaces", [96, 54], 8192, 77, 4)]
        self.assertEqual(len(set(others + [k])), 6)


class Arguments(unittest.TestCase):
    def test_renderer_hash_follows_binary_graph_and_kernels(self):
        import tempfile
        with tempfile.TemporaryDirectory() as repo:
            files = {"bin": "ghost-render", "graphs/null_scattering.json": "{}", "shaders/rng.glsl": "a",
                     "passes/PathTracer/PathTracer.comp": "b", "passes/PathTracer/PathTracer.cpp": "c"}
            for rel, text in files.items():
                os.makedirs(os.path.dirname(os.path.join(repo, rel)), exist_ok=True)
                with open(os.path.join(repo, rel), "w") as f:
                    f.write(text)
            binary = os.path.join(repo, "bin")
            base = cycles_bench.renderer_sha256(binary, repo)
            self.assertEqual(base, cycles_bench.renderer_sha256(binary, repo))
            for rel, changes in (("shaders/rng.glsl", True), ("passes/PathTracer/PathTracer.comp", True),
                                 ("graphs/null_scattering.json", True), ("bin", True),
                                 ("passes/PathTracer/PathTracer.cpp", False)):  # host code reaches us via the binary
                with open(os.path.join(repo, rel), "a") as f:
                    f.write("x")
                now = cycles_bench.renderer_sha256(binary, repo)
                (self.assertNotEqual if changes else self.assertEqual)(now, base, rel)
                base = now

    def test_ghost_set_passes_through_as_set(self):
        self.assertEqual(cycles_bench.parse_ghost_sets([]), [])
        self.assertEqual(cycles_bench.parse_ghost_sets(["PathTracer.lookup=trilinear", "PathTracer.sampler=sobol"]),
                         ["--set", "PathTracer.lookup=trilinear", "--set", "PathTracer.sampler=sobol"])
        self.assertEqual(cycles_bench.parse_ghost_sets(['Blur.radius={"a": 1}']), ["--set", 'Blur.radius={"a": 1}'])
        for bad in ("PathTracer.lookup", "lookup=trilinear", "PathTracer.lookup=", ".lookup=x", "Path Tracer.a=1"):
            with self.assertRaises(ValueError, msg=bad):
                cycles_bench.parse_ghost_sets([bad])

    def refused(self, argv, *words):
        err = io.StringIO()
        with contextlib.redirect_stderr(err), self.assertRaises(SystemExit) as cm:
            cycles_bench.main(argv)
        self.assertEqual(cm.exception.code, 2)
        for w in words:
            self.assertIn(w, err.getvalue())

    def test_refusals_before_any_rendering(self):
        exe = sys.executable  # an executable stands in for ghost-render; nothing reaches it
        base = ["--ghost-render", exe, "--out", os.devnull + "-unused"]
        self.refused(base + ["--ghost-set", "lookup=trilinear"], "--ghost-set", "PASS.PROPERTY=VALUE")
        self.refused(base + ["--equal-error", "--reference-seed", "1"], "--reference-seed must differ")
        self.refused(base + ["--equal-error", "--reference-spp", "192"], "--reference-spp 192", "even")
        self.refused(base + ["--equal-error", "--target-relmse", "0"], "positive")


if __name__ == "__main__":
    unittest.main(verbosity=1)
