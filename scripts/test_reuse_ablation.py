#!/usr/bin/env python3
"""Tests of scripts/reuse_ablation.py without a device: the effective-paths interpolation, the window means, the
stage rules, the shift-outcome table and the graph variants it writes, and its refusals of bad arguments."""
import io
import json
import math
import os
import sys
import tempfile
import unittest
from contextlib import redirect_stderr

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import reuse_ablation as ra  # noqa: E402


def frames(values):
    return [{"frame": i, "mape": v, "relmse": v * v} for i, v in enumerate(values)]


def load(path):
    with open(path) as f:
        return json.load(f)


def results():
    shift = {f"Spatial.shift.{o}": n for o, n in zip(ra.OUTCOMES, [60, 10, 5, 5, 5, 5, 0, 10])}
    shift.update({f"Spatial.shiftRatio.replay.{b}": n for b, n in zip(ra.RATIO_BINS, [30, 10, 5, 3, 1, 1])})
    shift.update({f"Spatial.shiftRatio.mapped.{b}": 2 for b in ra.RATIO_BINS})
    return {"device": "test", "driver": "t", "commit": "abc", "resolution": [8, 8], "frames": 4, "scenes": [{
        "name": "s", "file": "s.json", "methods": [
            {"name": "ghost_initial", "frames": frames([0.9, 0.9, 0.5, 0.5]), "metrics": {}},
            {"name": "ghost_temporal", "frames": frames([0.9, 0.9, 0.3, 0.3]), "metrics": {}},
            {"name": "ghost_restir", "frames": frames([0.1, 0.1, 0.35, 0.35]), "metrics": shift},
            {"name": "ns_1", "frames": frames([0.5] * 4), "metrics": {}},
            {"name": "ns_4", "frames": frames([0.25] * 4), "metrics": {}},
            {"name": "ns_16", "frames": frames([0.125] * 4), "metrics": {}}]}]}


class Args:
    window = (2, 4)


class AblationTest(unittest.TestCase):
    def test_effective_spp_interpolates_in_log_log(self):
        ns = [(1, 0.5), (4, 0.25), (16, 0.125)]
        v, text = ra.effective_spp(0.25 / 2 ** 0.5, ns)  # halfway between 4 and 16 in log MAPE
        self.assertAlmostEqual(v, 8.0, places=6)
        self.assertEqual(text, "8.0")
        self.assertEqual(ra.effective_spp(0.6, ns), (None, "<1"))
        self.assertEqual(ra.effective_spp(0.1, ns), (None, ">16"))
        self.assertAlmostEqual(ra.effective_spp(0.25, ns)[0], 4.0)

    def test_window_means_and_stage_rules(self):
        s = ra.summarize(results(), Args())["scenes"][0]
        rows = s["methods"]
        self.assertAlmostEqual(rows["ghost_restir"]["mape"], 0.35)  # frames 2 and 3 only
        # 0.3 lies between ns_1 (0.5) and ns_4 (0.25): log-log, 4 ** (ln(0.3 / 0.5) / ln(0.25 / 0.5)) = 2.78
        self.assertAlmostEqual(rows["ghost_temporal"]["effective_spp"], 4 ** (math.log(0.6) / math.log(0.5)), 6)
        rules = {c["rule"]: c["holds"] for c in s["checks"]}
        self.assertTrue(rules["+ Temporal below Initial alone"])
        self.assertFalse(rules["whole graph below + Temporal"])  # 0.35 > 0.30
        # Target (b): 0.35 lies between ns_1 and ns_4 (2.0 effective paths), and above 0.35 x 0.5 = 0.175.
        self.assertFalse(rules["whole graph at 8 effective paths or more"])
        self.assertFalse(rules["whole graph at or below 0.35x Null-Scattering at 1 path"])
        good = results()
        good["scenes"][0]["methods"][2]["frames"] = frames([0.1, 0.1, 0.17, 0.17])  # 0.17: 8.65 paths, 0.34x
        rules = {c["rule"]: c["holds"] for c in ra.summarize(good, Args())["scenes"][0]["checks"]}
        self.assertTrue(rules["whole graph at 8 effective paths or more"])
        self.assertTrue(rules["whole graph at or below 0.35x Null-Scattering at 1 path"])
        md = ra.markdown(ra.summarize(good, Args()))
        self.assertIn("- whole graph at 8 effective paths or more: holds (8.7 vs 8.0)", md)
        self.assertIn("- whole graph at or below 0.35x Null-Scattering at 1 path: holds (0.1700 vs 0.1750)", md)

    def test_shift_outcomes_and_ratios(self):
        s = ra.summarize(results(), Args())["scenes"][0]
        d = s["shifts"]["ghost_restir"]["Spatial.shift"]
        self.assertEqual(d["outcomes"]["success"], 60)
        self.assertEqual(sum(d["target_ratio"]["replay"].values()), 50)
        md = ra.markdown(ra.summarize(results(), Args()))
        self.assertIn("| ghost_restir | Spatial.shift (100) | 60.0% | 10.0% |", md)
        self.assertIn("96% of 50", md)  # 48 of 50 replayed targets within 2x
        self.assertIn("whole graph below + Temporal: FAILS", md)

    def test_graph_variants(self):
        with tempfile.TemporaryDirectory() as d:
            a = ra.parse_args(["--scene", os.path.join(ra.ROOT, "scenes", "default.json"), "--ns-spp", "1,4",
                               "--variant", "nf:history=temporal,Spatial.radius=4"])
            paths = ra.write_graphs(a, d)
            names = [os.path.basename(p)[:-5] for p in paths]
            self.assertEqual(names, ra.STAGES + ["nf", "ns_1", "ns_4"])
            g = load(os.path.join(d, "nf.json"))
            self.assertEqual(next(p for p in g["passes"] if p["name"] == "Spatial")["properties"]["radius"], 4)
            self.assertEqual(next(e for e in g["edges"] if e.get("history"))["from"], "Temporal.history")
            g = load(os.path.join(d, "ghost_initial.json"))
            props = {p["name"]: p.get("properties", {}) for p in g["passes"]}
            self.assertFalse(props["Temporal"]["enabled"])
            self.assertFalse(props["Spatial"]["enabled"])
            self.assertEqual(load(os.path.join(d, "ns_4.json"))["passes"][0]["properties"]["spp"], 4)

    def test_bad_arguments_name_the_option(self):
        scene = os.path.join(ra.ROOT, "scenes", "default.json")
        for argv, words in [(["--scene", "missing.json"], "scene file 'missing.json' not found"),
                            (["--scene", scene, "--window", "5:3"], "--window"),
                            (["--scene", scene, "--ns-spp", "0,2"], "--ns-spp"),
                            (["--scene", scene, "--variant", "novalue"], "--variant"),
                            (["--scene", scene, "--variant", "v:history=later"], "history=spatial|temporal")]:
            with self.assertRaises(SystemExit) as e, redirect_stderr(io.StringIO()):
                a = ra.parse_args(argv)
                ra.write_graphs(a, tempfile.mkdtemp())
            self.assertIn(words, str(e.exception))
        with self.assertRaises(SystemExit) as e:
            ra.apply_sets(ra.load_graph("ghost_restir"), [("Nope", "x", 1)], "--set")
        self.assertIn("no pass 'Nope'", str(e.exception))


if __name__ == "__main__":
    unittest.main()
