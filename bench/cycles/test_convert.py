#!/usr/bin/env python3
"""Tests of the Cycles benchmark's pure parts (convert.py, the bounce mapping): axes, transforms, camera, quads,
and the refusal of everything the benchmark cannot reproduce. No Blender, no renderer: runs under CTest
(bench_cycles_convert) and by hand: python3 bench/cycles/test_convert.py."""

import json
import math
import os
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import convert  # noqa: E402
import cycles_bench  # noqa: E402


def close(a, b, eps=1e-9):
    return all(abs(x - y) <= eps for x, y in zip(a, b)) and len(a) == len(b)


def column(m, j):
    return [m[i][j] for i in range(3)]


class Scenes(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def write(self, scene, name="scene.json"):
        path = os.path.join(self.dir.name, name)
        with open(path, "w") as f:
            json.dump(scene, f)
        return path

    def convert(self, scene):
        return convert.convert(self.write(scene), "/shared", "/generated")

    def refused(self, scene, field, *words):
        path = self.write(scene)
        with self.assertRaises(convert.ConversionError) as cm:
            convert.convert(path, "/shared", "/generated")
        msg = str(cm.exception)
        self.assertIn(f"scene '{path}'", msg)
        self.assertIn(field + ":", msg)
        for w in words:
            self.assertIn(w, msg)
        return msg


class Axes(unittest.TestCase):
    def test_y_up_becomes_z_up(self):
        self.assertEqual(convert.to_blender_point([1, 2, 3]), [1.0, -3.0, 2.0])
        self.assertEqual(convert.to_blender_point([0, 1, 0]), [0.0, 0.0, 1.0])  # up
        self.assertEqual(convert.to_blender_point([0, 0, -1]), [0.0, 1.0, 0.0])  # our forward: Blender +Y

    def test_c_is_plus_90_about_x_and_proper(self):
        r = convert.rotate_axis(0, 90)
        for i in range(4):
            self.assertTrue(close(r[i], convert.C[i], 1e-12))
        self.assertTrue(close(convert.mat_apply(convert.C, [1, 2, 3]), convert.to_blender_point([1, 2, 3])))
        ident = convert.mat_mul(convert.C, convert.C_INV)
        for i in range(4):
            self.assertTrue(close(ident[i], convert.identity()[i]))

    def test_transform_order_scale_rotate_xyz_translate(self):
        r = convert.Reader("s.json", {"transform": {"scale": 2, "rotateDegrees": [90, 0, 0], "translate": [1, 0, 0]}},
                           "volumes[0]")
        m = convert.read_transform(r, "transform")
        # (0,1,0) -> scale (0,2,0) -> about X by 90 (0,0,2) -> translate (1,0,2)
        self.assertTrue(close(convert.mat_apply(m, [0, 1, 0]), [1, 0, 2], 1e-12))
        r = convert.Reader("s.json", {"transform": {"rotateDegrees": [90, 90, 0]}}, "v")
        m = convert.read_transform(r, "transform")
        # X first: (0,1,0) -> (0,0,1); then Y by 90: (0,0,1) -> (1,0,0)
        self.assertTrue(close(convert.mat_apply(m, [0, 1, 0]), [1, 0, 0], 1e-12))

    def test_bounces_cycles_counts_after_the_first_vertex(self):
        self.assertEqual(cycles_bench.cycles_bounces(8), 7)
        self.assertEqual(cycles_bench.cycles_bounces(1), 0)


class Conversion(Scenes):
    def test_camera_looks_at_target_with_up(self):
        job = self.convert({"camera": {"position": [0, 0, 5], "target": [0, 0, 0], "fovY": 30}})
        m = job["camera"]["matrix_world"]
        self.assertTrue(close(column(m, 3), [0, -5, 0]))      # position mapped
        self.assertTrue(close(column(m, 2), [0, -1, 0]))      # Blender cameras look down local -Z: toward +Y
        self.assertTrue(close(column(m, 1), [0, 0, 1]))       # local +Y is up (+Z)
        self.assertTrue(close(column(m, 0), [1, 0, 0]))       # right-handed: local +X is right
        self.assertEqual(job["camera"]["fov_y_degrees"], 30.0)

    def test_volume_gets_c_times_our_transform(self):
        job = self.convert({"volumes": [{"file": "${SHARED}/a.vdb", "densityScale": 3, "albedo": [0.5, 0.6, 0.7],
                                         "anisotropy": 0.4, "transform": {"scale": 0.5, "translate": [1, 2, 3]}}]})
        v = job["volumes"][0]
        self.assertEqual(v["file"], "/shared/a.vdb")
        self.assertEqual((v["density_scale"], v["albedo"], v["anisotropy"]), (3.0, [0.5, 0.6, 0.7], 0.4))
        # grid-world (0, 2, 0) -> ours (1, 3, 3) -> Blender (1, -3, 3)
        self.assertTrue(close(convert.mat_apply(v["matrix_world"], [0, 2, 0]), [1, -3, 3]))

    def test_mesh_matrix_acts_on_the_imported_z_up_data(self):
        job = self.convert({"meshes": [{"file": "box.gltf", "transform": {"rotateDegrees": [0, 90, 0],
                                                                          "translate": [0, 1, 0]}}]})
        m = job["meshes"][0]
        self.assertEqual(m["file"], os.path.join(self.dir.name, "box.gltf"))  # relative to the scene file
        ours = convert.read_transform(convert.Reader("s", {"t": {"rotateDegrees": [0, 90, 0],
                                                               "translate": [0, 1, 0]}}, ""), "t")
        p = [0.3, -0.2, 0.7]  # a vertex in the glTF file's +Y-up space
        imported = convert.to_blender_point(p)  # where Blender's importer puts it
        self.assertTrue(close(convert.mat_apply(m["matrix"], imported),
                              convert.to_blender_point(convert.mat_apply(ours, p))))

    def test_quad_faces_along_u_cross_v(self):
        u, v = [1, 0, 0], [0, 0, -1]  # emits toward cross(u, v) = +Y (down-facing lamp would be the reverse)
        job = self.convert({"lights": [{"type": "quad", "position": [0, 2, 0], "u": u, "v": v,
                                        "radiance": [5, 5, 5]}]})
        q = job["quads"][0]
        c = q["corners"]
        n = convert.normalize(convert.cross(convert.sub(c[1], c[0]), convert.sub(c[2], c[1])))
        self.assertTrue(close(n, convert.to_blender_vector(convert.normalize(convert.cross(u, v)))))
        centre = [sum(p[i] for p in c) / 4 for i in range(3)]
        self.assertTrue(close(centre, [0, 0, 2]))
        self.assertFalse(q["two_sided"])

    def test_defaults(self):
        job = self.convert({})
        self.assertEqual(job["environment"], [0.0, 0.0, 0.0])
        self.assertEqual((job["resolution"], job["max_bounces"]), ([256, 256], 8))
        self.assertEqual((job["volumes"], job["meshes"], job["quads"]), ([], [], []))

    def test_shipped_benchmark_scenes_convert(self):
        for name in cycles_bench.DEFAULT_SCENES:
            job = convert.convert(cycles_bench.scene_path(name), "/shared", "/generated")
            self.assertLessEqual(max(job["resolution"]), 96, name)  # small images: the benchmark runs on 2 cores
            self.assertEqual(job["max_bounces"], 8, name)
            self.assertEqual(len(job["volumes"]), 1, name)
        surfaces = convert.convert(cycles_bench.scene_path("default_surfaces"), "/shared", "/generated")
        self.assertEqual((len(surfaces["meshes"]), len(surfaces["quads"])), (1, 1))


class Refusals(Scenes):
    def test_environment_map(self):
        self.refused({"environment": {"file": "sky.exr"}}, "environment.file", "not supported", "color")

    def test_point_and_spot_lights(self):
        self.refused({"lights": [{"type": "point", "position": [0, 0, 0], "intensity": [1, 1, 1]}]},
                     "lights[0].type", "\"point\"", "supported: \"quad\"")
        self.refused({"lights": [{"type": "spot"}]}, "lights[0].type", "\"spot\"")

    def test_camera_keyframes(self):
        self.refused({"camera": {"keyframes": [{"time": 0}]}}, "camera.keyframes", "animation")

    def test_volume_emission_and_sequences(self):
        self.refused({"volumes": [{"file": "a.vdb", "emissionGrid": "heat"}]}, "volumes[0].emissionGrid",
                     "emission", "\"heat\"")
        self.refused({"volumes": [{"file": "a.vdb", "temperatureGrid": "t"}]}, "volumes[0].temperatureGrid")
        self.refused({"volumes": [{"file": "fire_##.vdb", "firstFrame": 1, "lastFrame": 2}]},
                     "volumes[0].firstFrame", "sequences")
        self.refused({"volumes": [{"file": "fire_##.vdb"}]}, "volumes[0].file", "sequence")

    def test_two_volumes(self):
        self.refused({"volumes": [{"file": "a.vdb"}, {"file": "b.vdb"}]}, "volumes", "2 volumes")

    def test_unknown_and_bad_values(self):
        self.refused({"fog": 1}, "fog", "supported:")
        self.refused({"volumes": [{"file": "a.vdb", "albedo": [1, 1]}]}, "volumes[0].albedo", "3 numbers")
        self.refused({"volumes": [{"file": "a.vdb", "anisotropy": 1.0}]}, "volumes[0].anisotropy", "(-1, 1)")
        self.refused({"meshes": [{"file": "a.obj"}]}, "meshes[0].file", ".gltf or .glb")
        self.refused({"render": {"maxBounces": 0}}, "render.maxBounces", "integer >= 1")
        self.refused({"camera": {"position": [0, 5, 0], "target": [0, 0, 0]}}, "camera", "parallel")

    def test_unreadable_file(self):
        path = os.path.join(self.dir.name, "missing.json")
        with self.assertRaises(convert.ConversionError) as cm:
            convert.convert(path, "/s", "/g")
        self.assertIn(path, str(cm.exception))


if __name__ == "__main__":
    unittest.main(verbosity=1)
