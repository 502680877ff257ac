"""Scene file -> Blender job: the pure part of the Cycles benchmark (no Blender, no renderer, stdlib only).

Reads one of our scene files (scenes/README.md) and returns a plain dict that blender_side.py turns into a Blender
scene. Everything that needs a convention is decided here, so that tests can check it without Blender:

- Axes: ours are right-handed +Y up, Blender's right-handed +Z up. A point p = (x, y, z) of ours is
  (x, -z, y) in Blender: the rotation of +90 degrees about X, `C` below.
- Volumes: Blender keeps a VDB grid's own index-to-world map as the volume object's space (its importer turns
  nothing), so the object gets `C * ours`, where `ours` is our scene transform (scale, then rotate about X, Y, Z,
  then translate).
- glTF meshes: Blender's glTF importer already turns the file's +Y up into +Z up (it applies C to the roots), so
  our mesh transform M, which acts on the file's own space, becomes `C * M * C^-1` applied to the imported roots.
- Camera: position, target and up mapped by C; Blender cameras look down their local -Z with +Y up; vertical
  field of view (sensor fit vertical).
- Quad lights: emissive one-sided quads, corners position +- u/2 +- v/2, wound so that the face normal is
  normalize(cross(u, v)) (our emitting side).

Anything the benchmark cannot reproduce in Cycles raises ConversionError naming the scene file, the field and
what is supported; nothing is dropped silently.
"""

import json
import math
import os

SUPPORTED_KEYS = {
    "": {"description", "camera", "volumes", "meshes", "lights", "environment", "render"},
    "camera": {"position", "target", "up", "fovY"},
    "volume": {"name", "file", "densityGrid", "emissionGrid", "temperatureGrid", "densityScale", "albedo",
               "anisotropy", "emissionScale", "emissionColor", "temperatureScale", "temperatureOffset", "transform"},
    "mesh": {"file", "transform"},
    "quad": {"type", "position", "u", "v", "radiance", "twoSided"},
    "environment": {"color"},
    "render": {"resolution", "maxBounces"},
    "transform": {"scale", "rotateDegrees", "translate"},
}


class ConversionError(Exception):
    pass


def fail(scene_file, field, message):
    raise ConversionError(f"scene '{scene_file}': {field}: {message}")


# --- 4x4 matrices as lists of rows ---------------------------------------------------------------------------

def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def mat_apply(m, p):
    """m times the point p (w = 1)."""
    return [sum(m[i][k] * p[k] for k in range(3)) + m[i][3] for i in range(3)]


def identity():
    return [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]


def translate(t):
    m = identity()
    for i in range(3):
        m[i][3] = float(t[i])
    return m


def scale(s):
    m = identity()
    for i in range(3):
        m[i][i] = float(s[i])
    return m


def rotate_axis(axis, degrees):
    """Right-handed rotation about X (0), Y (1) or Z (2), as our SceneFile.cpp's float4x4::rotateAxis."""
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    m = identity()
    m[i][i], m[i][j], m[j][i], m[j][j] = c, -s, s, c
    return m


# Ours (+Y up) -> Blender (+Z up): (x, y, z) -> (x, -z, y), the +90 degree rotation about X.
C = [[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
C_INV = [[1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, -1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]]


def to_blender_point(p):
    return [float(p[0]), -float(p[2]), float(p[1])]


def to_blender_vector(v):
    return to_blender_point(v)


# --- small vector helpers --------------------------------------------------------------------------------------

def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def add(a, b):
    return [a[i] + b[i] for i in range(3)]


def mul(a, k):
    return [x * k for x in a]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def normalize(a):
    n = math.sqrt(dot(a, a))
    return [x / n for x in a]


# --- reading the scene file ------------------------------------------------------------------------------------

class Reader:
    def __init__(self, scene_file, obj, path):
        self.scene_file, self.obj, self.path = scene_file, obj, path

    def field(self, key):
        return f"{self.path}.{key}" if self.path else key

    def check_keys(self, kind, what):
        if not isinstance(self.obj, dict):
            fail(self.scene_file, self.path or "(top level)", "expected an object")
        for key in self.obj:
            if key not in SUPPORTED_KEYS[kind]:
                fail(self.scene_file, self.field(key),
                     f"not supported by the Cycles benchmark ({what}); supported: "
                     + ", ".join(sorted(SUPPORTED_KEYS[kind])))

    def number(self, key, default, lo=None, hi=None, expected="a number"):
        v = self.obj.get(key, default)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or \
                (lo is not None and not v > lo) or (hi is not None and not v < hi):
            fail(self.scene_file, self.field(key), f"expected {expected}, got {json.dumps(v)}")
        return float(v)

    def vec3(self, key, default):
        v = self.obj.get(key, default)
        if not (isinstance(v, list) and len(v) == 3 and all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                                              for x in v)):
            fail(self.scene_file, self.field(key), f"expected an array of 3 numbers, got {json.dumps(v)}")
        return [float(x) for x in v]

    def child(self, key):
        return Reader(self.scene_file, self.obj[key], self.field(key))


def expand_path(scene_file, field, path, shared_dir, generated_dir):
    if not isinstance(path, str) or not path:
        fail(scene_file, field, f"expected a file name, got {json.dumps(path)}")
    path = path.replace("${SHARED}", shared_dir).replace("${GENERATED}", generated_dir)
    if "${" in path:
        fail(scene_file, field, f"unknown variable in '{path}' (supported: ${{SHARED}}, ${{GENERATED}})")
    if not os.path.isabs(path):
        path = os.path.join(os.path.dirname(os.path.abspath(scene_file)), path)
    return os.path.normpath(path)


def read_transform(r, key):
    """Our scene transform (scale, then rotate about X, Y, Z, then translate) as a 4x4 matrix."""
    if key not in r.obj:
        return identity()
    t = r.child(key)
    t.check_keys("transform", "transform keys")
    s = t.obj.get("scale", 1.0)
    if isinstance(s, (int, float)) and not isinstance(s, bool):
        s3 = [float(s)] * 3
    else:
        s3 = t.vec3("scale", [1, 1, 1])
    if any(x == 0 for x in s3):
        fail(r.scene_file, t.field("scale"), "expected non-zero scale factors")
    rot = t.vec3("rotateDegrees", [0, 0, 0])
    tr = t.vec3("translate", [0, 0, 0])
    m = scale(s3)
    for axis in range(3):
        m = mat_mul(rotate_axis(axis, rot[axis]), m)
    return mat_mul(translate(tr), m)


def camera_matrix(position, target, up):
    """Blender camera-to-world matrix (rows) for a camera at `position` looking at `target`, all in Blender space."""
    f = normalize(sub(target, position))
    right = cross(f, up)
    if dot(right, right) < 1e-12:
        raise ValueError("camera up is parallel to the view direction")
    right = normalize(right)
    true_up = cross(right, f)
    back = mul(f, -1.0)
    return [[right[0], true_up[0], back[0], position[0]],
            [right[1], true_up[1], back[1], position[1]],
            [right[2], true_up[2], back[2], position[2]],
            [0.0, 0.0, 0.0, 1.0]]


def quad_corners(center, u, v):
    """Corners of a quad (our space) wound so that (c1 - c0) x (c2 - c1) points along cross(u, v)."""
    hu, hv = mul(u, 0.5), mul(v, 0.5)
    return [sub(sub(center, hu), hv), sub(add(center, hu), hv), add(add(center, hu), hv), add(sub(center, hu), hv)]



def elements(scene_file, scene, key):
    """A Reader per element of the top-level array `key` (absent: none), named key[i] in messages."""
    values = scene.get(key, [])
    if not isinstance(values, list):
        fail(scene_file, key, "expected an array")
    return [Reader(scene_file, v, f"{key}[{i}]") for i, v in enumerate(values)]

def convert(scene_file, shared_dir, generated_dir, resolution=None):
    """Reads `scene_file` and returns the Blender job (a dict of plain values, Blender's axes)."""
    try:
        with open(scene_file) as f:
            scene = json.load(f)
    except OSError as e:
        raise ConversionError(f"scene '{scene_file}': cannot read: {e.strerror}")
    except json.JSONDecodeError as e:
        raise ConversionError(f"scene '{scene_file}': not valid JSON: {e}")
    root = Reader(scene_file, scene, "")
    root.check_keys("", "top-level keys")
    job = {"scene_file": os.path.abspath(scene_file)}

    # Camera
    cam = root.child("camera") if "camera" in scene else Reader(scene_file, {}, "camera")
    if "keyframes" in cam.obj:
        fail(scene_file, "camera.keyframes", "camera animation is not supported by the Cycles benchmark "
             "(one still frame: position, target, up, fovY)")
    cam.check_keys("camera", "a still camera")
    pos, tgt, up = cam.vec3("position", [0, 0, 5]), cam.vec3("target", [0, 0, 0]), cam.vec3("up", [0, 1, 0])
    fov = cam.number("fovY", 45.0, 0.0, 180.0, "a vertical field of view in degrees in (0, 180)")
    try:
        m = camera_matrix(to_blender_point(pos), to_blender_point(tgt), to_blender_vector(up))
    except (ValueError, ZeroDivisionError):
        fail(scene_file, "camera", "position, target and up must give a view direction not parallel to up")
    job["camera"] = {"matrix_world": m, "fov_y_degrees": fov}

    # Volumes
    volumes = elements(scene_file, scene, "volumes")
    if len(volumes) > 1:
        fail(scene_file, "volumes", f"{len(volumes)} volumes; the PathTracer (and so this benchmark) tracks one")
    job["volumes"] = []
    for i, r in enumerate(volumes):
        for key, what in (("firstFrame", "volume sequences"), ("lastFrame", "volume sequences"),
                          ("fps", "volume sequences"), ("loop", "volume sequences")):
            if isinstance(r.obj, dict) and key in r.obj:
                fail(scene_file, r.field(key), f"{what} are not supported by the Cycles benchmark (one VDB file)")
        r.check_keys("volume", "a single VDB with a density grid")
        for key in ("emissionGrid", "temperatureGrid"):
            g = r.obj.get(key, "")
            if g not in ("", None):
                fail(scene_file, r.field(key), f"volume emission is not supported by the Cycles benchmark "
                     f"(got grid {json.dumps(g)}; supported: no {key}, i.e. \"\" or absent)")
        file = expand_path(scene_file, r.field("file"), r.obj.get("file"), shared_dir, generated_dir)
        if "#" in os.path.basename(file):
            fail(scene_file, r.field("file"), "a '#' run names a volume sequence; the Cycles benchmark supports "
                 "one VDB file")
        grid = r.obj.get("densityGrid", "density")
        if not isinstance(grid, str) or not grid:
            fail(scene_file, r.field("densityGrid"), f"expected a grid name (a medium without density has "
                 f"nothing to render), got {json.dumps(grid)}")
        albedo = r.vec3("albedo", [0.8, 0.8, 0.8])
        if any(not 0.0 <= a <= 1.0 for a in albedo):
            fail(scene_file, r.field("albedo"), "expected 3 numbers in [0, 1]")
        job["volumes"].append({
            "name": r.obj.get("name", f"volume{i}"),
            "file": file,
            "grid": grid,
            "density_scale": r.number("densityScale", 1.0, expected="a number"),
            "albedo": albedo,
            "anisotropy": r.number("anisotropy", 0.0, -1.0, 1.0, "a Henyey-Greenstein g in (-1, 1)"),
            "matrix_world": mat_mul(C, read_transform(r, "transform")),
        })

    # Meshes
    job["meshes"] = []
    for r in elements(scene_file, scene, "meshes"):
        r.check_keys("mesh", "a glTF file and a transform")
        file = expand_path(scene_file, r.field("file"), r.obj.get("file"), shared_dir, generated_dir)
        if not file.lower().endswith((".gltf", ".glb")):
            fail(scene_file, r.field("file"), f"expected a .gltf or .glb file, got '{file}'")
        job["meshes"].append({"file": file, "matrix": mat_mul(mat_mul(C, read_transform(r, "transform")), C_INV)})

    # Lights
    job["quads"] = []
    for r in elements(scene_file, scene, "lights"):
        kind = r.obj.get("type") if isinstance(r.obj, dict) else None
        if kind != "quad":
            fail(scene_file, r.field("type"), f"light type {json.dumps(kind)} is not supported by the Cycles "
                 "benchmark (supported: \"quad\", as an emissive one-sided quad)")
        r.check_keys("quad", "quad lights")
        u, v = r.vec3("u", None), r.vec3("v", None)
        corners = quad_corners(r.vec3("position", None), u, v)
        radiance = r.vec3("radiance", None)
        two_sided = r.obj.get("twoSided", False)
        if not isinstance(two_sided, bool):
            fail(scene_file, r.field("twoSided"), "expected true or false")
        job["quads"].append({"corners": [to_blender_point(c) for c in corners], "radiance": radiance,
                             "two_sided": two_sided})

    # Environment
    if "environment" in scene:
        r = root.child("environment")
        if isinstance(r.obj, dict) and "file" in r.obj:
            fail(scene_file, "environment.file", "an environment map is not supported by the Cycles benchmark "
                 "(supported: {\"color\": [r, g, b]}, a constant radiance)")
        r.check_keys("environment", "a constant colour")
        color = r.vec3("color", None)
        if any(c < 0 for c in color):
            fail(scene_file, "environment.color", "expected three numbers >= 0")
        job["environment"] = color
    else:
        job["environment"] = [0.0, 0.0, 0.0]

    # Render settings
    rs = root.child("render") if "render" in scene else Reader(scene_file, {}, "render")
    rs.check_keys("render", "resolution and maxBounces")
    res = rs.obj.get("resolution", [256, 256])
    if not (isinstance(res, list) and len(res) == 2 and all(isinstance(x, int) and x > 0 for x in res)):
        fail(scene_file, "render.resolution", f"expected [width, height], positive integers, got {json.dumps(res)}")
    bounces = rs.obj.get("maxBounces", 8)
    if not isinstance(bounces, int) or isinstance(bounces, bool) or bounces < 1:
        fail(scene_file, "render.maxBounces", f"expected an integer >= 1, got {json.dumps(bounces)}")
    job["resolution"] = list(resolution) if resolution else res
    job["max_bounces"] = bounces
    return job
