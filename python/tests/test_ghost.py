"""The Python module `ghost` on the device present (lavapipe in CI), validation layers on: graphs and scenes round
trip, bad input raises ghost.Error with the programs' messages, a Renderer's images are ghost-render's bit for bit,
the profile has every pass, a sweep changes the images where the property matters. Run by CTest (python_module)
with PYTHONPATH=<build>/python and GHOST_BUILD_DIR=<build>; small images and the null_scattering graph keep it short.
"""
import json
import os
import pathlib
import subprocess
import sys
import threading

import numpy as np
import pytest

import ghost

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("GHOST_BUILD_DIR", ROOT / "build"))
GRAPH = ROOT / "graphs" / "null_scattering.json"
SCENE = ROOT / "scenes" / "default.json"
RES = (16, 16)


@pytest.fixture(scope="module")
def device():
    d = ghost.Device(validation=True)
    yield d
    assert d.validation_messages == 0


@pytest.fixture(scope="module")
def scene():
    return ghost.Scene.load(str(SCENE))


@pytest.fixture(scope="module")
def graph():
    return ghost.Graph.load(str(GRAPH))


def error_text(call):
    with pytest.raises(ghost.Error) as e:
        call()
    return str(e.value)


def render(device, scene, graph, frames=2, seed=7, **kw):
    r = ghost.Renderer(device, scene, graph, resolution=RES, seed=seed, **kw)
    assert r.render(frames=frames, progress=False) == frames
    return r


# ---- what there is ------------------------------------------------------------------------------------------------

def test_devices_and_pass_types(device):
    names = ghost.devices()
    assert names and all(isinstance(n, str) for n in names)
    assert any(device.name in n for n in names)
    types = ghost.pass_types(device)
    assert {"PathTracer", "Accumulate", "ToneMapper", "ErrorMeasure"} <= set(types)
    spp = types["PathTracer"]["properties"]["spp"]
    assert spp["default"] == 1 and spp["doc"]
    assert "infinite" in types["Accumulate"]["properties"]["mode"]["choices"]
    assert types["ToneMapper"]["description"]


# ---- round trips --------------------------------------------------------------------------------------------------

def test_shipped_graph_saves_as_its_file(graph, tmp_path):
    graph.save(str(tmp_path / "g.json"))
    assert (tmp_path / "g.json").read_text() == GRAPH.read_text()


def test_graph_built_in_code_equals_the_shipped_one(graph, tmp_path):
    g = ghost.Graph("null_scattering")
    g.description = graph.description
    for p in graph.passes:
        g.add_pass(p["type"], p["name"], **p["properties"])
    g.add_edge("PathTracer.color", "Accumulate.input")
    g.add_edge("Accumulate.output", "ToneMapper.input")
    g.mark_output("ToneMapper.output")
    g.mark_output("Accumulate.output")
    assert g.to_json() == graph.to_json()
    g.save(str(tmp_path / "built.json"))
    assert ghost.Graph.load(str(tmp_path / "built.json")).to_json() == graph.to_json()


def test_history_edges_round_trip(tmp_path):
    g = ghost.Graph("history")
    g.add_pass("Accumulate", "A", mode="infinite")
    g.add_pass("Accumulate", "B")
    g.add_edge("A.output", "B.input")
    g.add_history_edge("B.output", "A.input")
    g.save(str(tmp_path / "h.json"))
    back = ghost.Graph.load(str(tmp_path / "h.json"))
    assert back.edges == [{"from": "A.output", "to": "B.input", "history": False},
                          {"from": "B.output", "to": "A.input", "history": True}]
    assert back.passes[0]["properties"] == {"mode": "infinite"}


def test_scene_camera_and_keyframes_round_trip():
    s = ghost.Scene.load(str(SCENE))
    cam = s.camera
    assert set(cam) >= {"position", "target", "up", "fovY"}
    cam["fovY"] = 30.0
    cam["keyframes"] = [{"time": 0.0, "position": [0, 1, 6], "target": [0, 0.5, 0]},
                        {"time": 1.0, "position": [1, 1, 6], "target": [0, 0.5, 0]}]
    s.camera = cam
    assert s.camera["fovY"] == 30.0
    assert s.keyframes == cam["keyframes"]
    s.keyframes = []
    assert "keyframes" not in s.camera
    assert s.time is None
    s.time = 0.5
    assert s.time == 0.5


# ---- errors: ghost.Error with the programs' messages, nothing crashes --------------------------------------------

def test_bad_files_and_graphs_raise(device, tmp_path):
    assert "nope.json" in error_text(lambda: ghost.Graph.load(str(tmp_path / "nope.json")))
    assert "nope.json': file not found" in error_text(lambda: ghost.Scene.load(str(tmp_path / "nope.json")))
    bad = tmp_path / "bad.json"
    bad.write_text('{"camera": {"fovY": 200}}')
    assert "camera.fovY" in error_text(lambda: ghost.Scene.load(str(bad)))
    assert "name: missing (expected a string)" in error_text(lambda: ghost.Graph.load(str(bad)))
    bad.write_text('{"name": "bad", "passes": [{"name": "P", "type": "PathTracer", "properties": {"spq": 1}}]}')
    text = error_text(lambda: ghost.Renderer(device, None, ghost.Graph.load(str(bad)), resolution=RES))
    assert "unknown property 'spq'" in text
    g = ghost.Graph()
    assert "unknown type 'Nope'" in error_text(lambda: g.add_pass("Nope", "X"))
    g.add_pass("Accumulate", "A")
    assert "already exists" in error_text(lambda: g.add_pass("Accumulate", "A"))
    assert "expected a number, bool, string" in error_text(lambda: g.add_pass("Blur", "B", radius=object()))


def test_bad_camera_and_time_raise():
    s = ghost.Scene.load(str(SCENE))
    before = s.camera
    assert "camera.fovY" in error_text(lambda: s.__setattr__("camera", dict(before, fovY=500)))
    assert "increasing order" in error_text(lambda: s.__setattr__(
        "keyframes", [{"time": 1, "position": [0, 1, 5]}, {"time": 0, "position": [0, 1, 5]}]))
    assert "camera.nope" in error_text(lambda: s.__setattr__("camera", dict(before, nope=1)))
    assert "non-negative number of seconds" in error_text(lambda: s.__setattr__("time", -1.0))
    assert s.camera == before


def test_set_checks_and_messages_are_ghost_renders(device, scene, graph):
    r = ghost.Renderer(device, scene, graph, resolution=RES)
    ours = error_text(lambda: r.set("Nope.x", 1))
    cli = subprocess.run([str(BUILD / "bin" / "ghost-render"), "--graph", str(GRAPH), "--set", "Nope.x=1"],
                         capture_output=True, text=True)
    assert cli.returncode == 1 and ours in cli.stderr
    assert ours.startswith("--set Nope.x=1: graph ") and "has no pass 'Nope'" in ours
    assert "expected PASS.PROPERTY=VALUE" in error_text(lambda: r.set("PathTracer", 1))
    assert "property 'spp'" in error_text(lambda: r.set("PathTracer.spp", 0))
    assert "--set PathTracer.mis=\"nope\"" in error_text(lambda: r.set("PathTracer.mis", "nope"))
    assert "out of range (64 bits)" in error_text(lambda: r.set("PathTracer.spp", 2 ** 70))
    assert "expected a finite number, got nan" in error_text(lambda: r.set("ToneMapper.exposure", float("nan")))
    assert r.get("PathTracer.spp") == 1  # the refused values left the properties as they were
    assert "no frame rendered yet" in error_text(lambda: r.output("Accumulate.output"))
    r.render(frames=1, progress=False)
    assert "is not a marked output" in error_text(lambda: r.output("Nope.x"))
    assert "is a file" in error_text(lambda: r.save_outputs(str(SCENE)))
    assert "frames: expected a positive integer" in error_text(lambda: r.render(frames=0))


def test_bad_renderer_arguments_raise(device, scene, graph):
    assert "resolution" in error_text(lambda: ghost.Renderer(device, scene, graph, resolution=(0, 4)))
    assert "fps" in error_text(lambda: ghost.Renderer(device, scene, graph, resolution=RES, fps=0))
    assert "device" in error_text(lambda: ghost.Renderer(None, scene, graph, resolution=RES))
    assert "no-such-device" in error_text(lambda: ghost.Device(name="no-such-device"))
    a = np.zeros((4, 4, 4), np.float32)
    assert "shape (4, 4)" in error_text(lambda: ghost.mape(a[..., 0], a, device))
    assert "the same size" in error_text(lambda: ghost.mape(a, np.zeros((4, 5, 4)), device))


# ---- renders --------------------------------------------------------------------------------------------------------

def test_output_is_ghost_renders_exr_bit_for_bit(device, scene, graph, tmp_path):
    cli = subprocess.run([str(BUILD / "bin" / "ghost-render"), "--graph", str(GRAPH), "--scene", str(SCENE),
                          "--res", "16x16", "--frames", "3", "--seed", "7", "--validation", "--out", str(tmp_path / "cli")],
                         capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    r = render(device, scene, graph, frames=3, seed=7)
    for name in ("Accumulate.output", "ToneMapper.output"):
        ours = r.output(name)
        assert ours.dtype == np.float32 and ours.shape == (16, 16, 4)
        theirs = ghost.read_exr(str(tmp_path / "cli" / (name + ".exr")))
        assert np.array_equal(ours.view(np.uint32), theirs.view(np.uint32)), name
    written = r.save_outputs(str(tmp_path / "py"))
    assert [pathlib.Path(p).name for p in written] == ["ToneMapper.output.exr", "ToneMapper.output.png",
                                                        "Accumulate.output.exr"]
    for p in written:
        assert pathlib.Path(p).read_bytes() == (tmp_path / "cli" / pathlib.Path(p).name).read_bytes()
    assert r.output("Accumulate.output").mean() > 0  # the scene is lit


def test_profile_and_metrics(device, scene, graph):
    r = render(device, scene, graph, frames=3)
    p = r.profile()
    assert set(p["passes"]) == {"PathTracer", "Accumulate", "ToneMapper"}
    for timings in p["passes"].values():
        assert len(timings["gpu_time"]["records"]) == 3 and len(timings["cpu_time"]["records"]) == 3
        assert set(timings["gpu_time"]["stats"]) == {"min", "max", "mean", "median", "std_dev"}
    assert p["frame_count"] == 3 and p["metadata"]["seed"] == 7 and p["metadata"]["resolution"] == [16, 16]
    m = r.metrics()
    assert m["Accumulate.frames"] == 3


def test_reset_and_set_start_the_sequence_over(device, scene, graph):
    r = render(device, scene, graph, frames=2)
    first = r.output("Accumulate.output")
    r.render(frames=1, progress=False)
    assert r.frame == 3 and not np.array_equal(r.output("Accumulate.output"), first)
    r.reset()
    r.render(frames=2, progress=False)
    assert np.array_equal(r.output("Accumulate.output"), first)
    r.set("PathTracer.spp", 2)
    r.set("PathTracer.spp", 1)
    r.render(frames=2, progress=False)
    assert np.array_equal(r.output("Accumulate.output"), first)


def test_sweep_changes_the_images_where_the_property_matters(device, scene, graph):
    r = ghost.Renderer(device, scene, graph, resolution=RES, seed=3)
    images = {}
    for spp in (1, 2):
        for exposure in (0.0, 1.0):
            r.set("PathTracer.spp", spp)
            r.set("ToneMapper.exposure", exposure)
            r.render(frames=1, progress=False)
            images[spp, exposure] = (r.output("Accumulate.output"), r.output("ToneMapper.output"))
    # spp changes the radiance estimate; exposure only the tone-mapped display.
    assert not np.array_equal(images[1, 0.0][0], images[2, 0.0][0])
    assert np.array_equal(images[1, 0.0][0], images[1, 1.0][0])
    assert not np.array_equal(images[1, 0.0][1], images[1, 1.0][1])
    assert images[1, 1.0][1][..., :3].mean() > images[1, 0.0][1][..., :3].mean()


def test_camera_and_time_reach_the_render(device, graph):
    s = ghost.Scene.load(str(SCENE))
    r = ghost.Renderer(device, s, graph, resolution=RES)
    r.render(frames=1, progress=False)
    wide = r.output("Accumulate.output")
    assert r.time == 0.0
    s.camera = dict(s.camera, fovY=10.0)
    s.time = 0.25
    r.reset()
    r.render(frames=1, progress=False)
    assert r.time == 0.25 and not np.array_equal(r.output("Accumulate.output"), wide)


def test_mape_and_relmse_are_the_error_measures(device):
    rng = np.random.default_rng(1)
    x = rng.random((8, 12, 4), dtype=np.float32)
    ref = rng.random((8, 12, 4), dtype=np.float32)
    want_mape = np.mean(np.abs(x - ref)[..., :3] / (ref[..., :3] + 0.01))
    want_rel = np.mean(((x - ref) ** 2)[..., :3] / (ref[..., :3] ** 2 + 0.01))
    assert ghost.mape(x, ref, device) == pytest.approx(want_mape, rel=1e-4)
    assert ghost.relmse(x, ref, device) == pytest.approx(want_rel, rel=1e-4)
    assert ghost.mape(ref, ref, device) == 0.0
    assert ghost.mape(x[..., :3], ref, device) == pytest.approx(want_mape, rel=1e-4)  # RGB only is accepted


def test_compare_returns_results_json(tmp_path):
    out = tmp_path / "cmp"
    results = ghost.compare([str(SCENE)], ["null_scattering"], out=str(out), resolution=RES, frames=2,
                            equal_time=False, reference_spp=2, cache=str(tmp_path / "cache"))
    assert results == json.loads((out / "results.json").read_text())
    method = results["scenes"][0]["methods"][0]
    assert results["mode"] == "equal frames" and method["name"] == "null_scattering"
    assert len(method["frames"]) == 2 and method["mape"] > 0
    assert "no method graph has a pass 'Nope'" in error_text(lambda: ghost.compare(
        [str(SCENE)], ["null_scattering"], out=str(out), resolution=RES, frames=1, sets=["Nope.x=1"]))


# ---- the GIL and Ctrl-C -------------------------------------------------------------------------------------------

def test_gil_is_released_while_rendering(device, scene, graph):
    import time
    r = render(device, scene, graph, frames=1)

    def spin(seconds):  # Python work: how many loop turns this thread gets
        turns, end = 0, time.perf_counter() + seconds
        while time.perf_counter() < end:
            turns += 1
        return turns

    alone = spin(0.05) / 0.05
    t = threading.Thread(target=lambda: r.render(frames=40, progress=False))
    start = time.perf_counter()
    t.start()
    turns = 0
    while t.is_alive():
        turns += 1
        time.perf_counter()
    seconds = time.perf_counter() - start
    assert r.frame == 41
    # Holding the GIL in C++ would stop this loop for the whole render; released, it runs (lavapipe's threads share
    # the cores, hence the margin).
    assert seconds > 0.02 and turns > 0.05 * alone * seconds, (turns, alone, seconds)


CTRL_C = """
import os, signal, sys, threading, ghost
d = ghost.Device()
r = ghost.Renderer(d, ghost.Scene.load(sys.argv[1]), ghost.Graph.load(sys.argv[2]), resolution=(16, 16))
r.render(frames=1, progress=False)
threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
try:
    r.render(frames=1000000, progress=False)
    print("not interrupted")
except KeyboardInterrupt:
    print("interrupted after", r.frame, "frames")
    assert 1 < r.frame < 1000001
    assert r.output("Accumulate.output").shape == (16, 16, 4)
    r.render(frames=1, progress=False)
    print("renders again")
"""


def test_ctrl_c_stops_between_frames():
    p = subprocess.run([sys.executable, "-c", CTRL_C, str(SCENE), str(GRAPH)], capture_output=True, text=True,
                       timeout=300, env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    assert "interrupted after" in p.stdout and "renders again" in p.stdout, p.stdout
