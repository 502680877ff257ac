#!/usr/bin/env python3
"""Tests of scripts/scene_variants.py without a device: the three files it writes from the shipped explosion (only
the camera's keyframes or the sequences' last frames change), the variants of a scene with one kind of motion,
and its refusals (no motion, not JSON, a firstFrame that is not an integer)."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SCRIPT = os.path.join(HERE, "scene_variants.py")


def run(*args):
    return subprocess.run([sys.executable, SCRIPT, *args], capture_output=True, text=True)


def load(path):
    with open(path) as f:
        return json.load(f)


def without_description(scene):
    s = dict(scene)
    s.pop("description", None)
    return s


class SceneVariants(unittest.TestCase):
    def test_explosion_gets_three_variants_that_change_only_the_motion(self):
        src = os.path.join(ROOT, "scenes", "explosion.json")
        scene = load(src)
        with tempfile.TemporaryDirectory() as d:
            r = run(src, "--out", d)
            self.assertEqual(r.returncode, 0, r.stderr)
            names = sorted(os.listdir(d))
            self.assertEqual(names, ["explosion_frozen.json", "explosion_still_camera.json",
                                     "explosion_still_frozen.json"])
            still = load(os.path.join(d, "explosion_still_camera.json"))
            frozen = load(os.path.join(d, "explosion_frozen.json"))
            both = load(os.path.join(d, "explosion_still_frozen.json"))
        self.assertNotIn("keyframes", still["camera"])
        self.assertEqual(still["volumes"], scene["volumes"])
        self.assertEqual(frozen["camera"], scene["camera"])
        self.assertEqual(frozen["volumes"][0]["lastFrame"], scene["volumes"][0]["firstFrame"])
        self.assertNotIn("keyframes", both["camera"])
        self.assertEqual(both["volumes"], frozen["volumes"])
        # Nothing else changed: put the motion back and the scene is the shipped one.
        both["camera"]["keyframes"] = scene["camera"]["keyframes"]
        both["volumes"][0]["lastFrame"] = scene["volumes"][0]["lastFrame"]
        self.assertEqual(without_description(both), without_description(scene))
        self.assertIn("scene_variants.py", frozen["description"])

    def test_a_scene_with_one_kind_of_motion_gets_one_variant(self):
        with tempfile.TemporaryDirectory() as d:
            src = os.path.join(d, "pan.json")
            with open(src, "w") as f:
                json.dump({"camera": {"position": [0, 0, 3], "target": [0, 0, 0],
                                      "keyframes": [{"time": 0, "position": [0, 0, 3]}]}}, f)
            out = os.path.join(d, "out")
            r = run(src, "--out", out)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(os.listdir(out), ["pan_still_camera.json"])

    def refused(self, path, *words):
        r = run(path, "--out", os.path.dirname(path))
        self.assertNotEqual(r.returncode, 0)
        for w in words:
            self.assertIn(w, r.stderr)

    def test_refusals_name_the_file_and_the_field(self):
        with tempfile.TemporaryDirectory() as d:
            def write(name, text):
                path = os.path.join(d, name)
                with open(path, "w") as f:
                    f.write(text)
                return path

            still = json.dumps({"camera": {"position": [0, 0, 3]}, "volumes": [{"name": "v", "file": "v.vdb"}]})
            self.refused(write("still.json", still), "still.json", "nothing moves")
            self.refused(write("bad.json", "{not json"), "bad.json", "not JSON")
            seq = json.dumps({"volumes": [{"name": "fire", "file": "f_##.vdb", "firstFrame": "24"}]})
            self.refused(write("seq.json", seq), "seq.json", "firstFrame", "fire")
            self.refused(os.path.join(d, "missing.json"), "missing.json")

if __name__ == "__main__":
    unittest.main()
