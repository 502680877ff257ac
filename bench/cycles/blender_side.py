"""Runs inside Blender (`blender -b --factory-startup -noaudio -t N --python blender_side.py -- MODE ARGS`).

MODE render JOB.json OUT.exr RESULT.json: builds the Blender scene of a job written by convert.py plus the render
settings cycles_bench.py adds, renders it with Cycles on the CPU and writes the linear float EXR and the timings.
MODE compare GHOST.exr CYCLES.exr GRID OUT.png RESULT.json: region means of two linear EXRs (a GRID x GRID grid plus
the whole image, luminance) and a side-by-side PNG (ghost | cycles | relative difference).
MODE errors RESULT.json REF_A.exr FRAMES_A REF_B.exr FRAMES_B NAME=IMAGE.exr ...: errors of each image against a
reference given as two partial sums (ghost-render --sample-range), reference = (A + B) / (FRAMES_A + FRAMES_B);
MAPE and relMSE on luminance and per RGB channel (the ErrorMeasure pass's terms), and the reference's own noise
estimated from the difference of its halves.
"""

import json
import math
import sys
import time

import bpy
import numpy as np
from mathutils import Matrix, Vector


def die(message):
    print(f"blender_side: error: {message}", file=sys.stderr)
    sys.stderr.flush()
    sys.exit(1)


def new_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    return bpy.context.scene


def set_render_settings(scene, job):
    r = scene.render
    scene.render.engine = "CYCLES"
    c = scene.cycles
    c.device = "CPU"
    c.samples = job["spp"]
    c.use_adaptive_sampling = False
    c.use_denoising = False
    c.use_preview_denoising = False
    c.sample_clamp_direct = 0.0        # 0 = no clamping
    c.sample_clamp_indirect = 0.0
    c.blur_glossy = 0.0                # filter glossy off
    c.light_sampling_threshold = 0.0   # no light culling
    c.caustics_reflective = True
    c.caustics_refractive = True
    b = job["cycles_bounces"]
    c.max_bounces = b
    c.diffuse_bounces = b
    c.glossy_bounces = b
    c.transmission_bounces = b
    c.volume_bounces = b
    c.transparent_max_bounces = b
    c.min_light_bounces = 0
    c.min_transparent_bounces = 0
    c.volume_step_rate = job["step_rate"]
    c.volume_preview_step_rate = job["step_rate"]
    c.volume_max_steps = job["max_steps"]
    c.seed = job["seed"]
    c.use_animated_seed = False
    c.pixel_filter_type = job["pixel_filter"]
    c.filter_width = job["filter_width"]
    c.film_exposure = 1.0
    c.film_transparent = False
    c.use_auto_tile = False
    r.film_transparent = False
    r.resolution_x, r.resolution_y = job["resolution"]
    r.resolution_percentage = 100
    r.pixel_aspect_x = r.pixel_aspect_y = 1.0
    r.threads_mode = "FIXED"
    r.threads = job["threads"]
    r.use_persistent_data = False
    r.dither_intensity = 0.0
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    scene.display_settings.display_device = "sRGB"
    s = r.image_settings
    s.file_format = "OPEN_EXR"
    s.color_mode = "RGBA"
    s.color_depth = "32"
    s.exr_codec = "ZIP"


def add_world(scene, color):
    world = bpy.data.worlds.new("constant sky")
    world.use_nodes = True
    nodes = world.node_tree.nodes
    bg = nodes.get("Background")
    bg.inputs["Color"].default_value = (color[0], color[1], color[2], 1.0)
    bg.inputs["Strength"].default_value = 1.0  # Color is the radiance
    scene.world = world


def add_camera(scene, cam):
    data = bpy.data.cameras.new("camera")
    data.type = "PERSP"
    data.sensor_fit = "VERTICAL"
    data.angle_y = math.radians(cam["fov_y_degrees"])
    data.clip_start = 1e-4
    data.clip_end = 1e6
    data.shift_x = data.shift_y = 0.0
    obj = bpy.data.objects.new("camera", data)
    obj.matrix_world = Matrix(cam["matrix_world"])
    scene.collection.objects.link(obj)
    scene.camera = obj


def add_volume(scene, v):
    vol = bpy.data.volumes.new(v["name"])
    vol.filepath = v["file"]
    if not vol.grids.load():
        die(f"Blender cannot read VDB '{v['file']}': {vol.grids.error_message}")
    names = [g.name for g in vol.grids]
    if v["grid"] not in names:
        die(f"VDB '{v['file']}' has no grid '{v['grid']}' (grids: {', '.join(names)})")
    vol.render.precision = "FULL"      # default HALF would quantize the density
    vol.render.clipping = 0.0          # default 0.001 treats small densities as empty
    vol.render.space = "WORLD"          # density per world unit, as ours (OBJECT scales it with the object)
    vol.render.step_size = 0.0         # automatic: voxel size / scene step rate
    obj = bpy.data.objects.new(v["name"], vol)
    # Voxel centres: ours (OpenVDB/NanoVDB) puts voxel i's value at indexToWorld(i); Blender/Cycles at
    # indexToWorld(i + 0.5) (the voxel as the cell [i, i+1]). Shift the object by half a voxel back in object
    # space. Measured on the dragon: without it the Cycles image sits 0.25..0.5 px off ours; with it the best-fitting
    # sub-pixel shift is 0 (README).
    grid = vol.grids[v["grid"]]
    half = grid.matrix_object.to_3x3() @ Vector((0.5, 0.5, 0.5))
    obj.matrix_world = Matrix(v["matrix_world"]) @ Matrix.Translation(-half)
    scene.collection.objects.link(obj)

    # sigma_t = densityScale * grid; sigma_s = sigma_t * albedo; sigma_a = sigma_t * (1 - albedo) (per channel):
    # Cycles' Volume Scatter adds density * color to sigma_s, Volume Absorption adds density * (1 - color) to sigma_a.
    mat = bpy.data.materials.new(v["name"] + " medium")
    mat.use_nodes = True
    mat.cycles.homogeneous_volume = False
    mat.cycles.volume_sampling = "MULTIPLE_IMPORTANCE"
    mat.cycles.volume_interpolation = "LINEAR"
    nt = mat.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    attr = nt.nodes.new("ShaderNodeAttribute")
    attr.attribute_name = v["grid"]
    mul = nt.nodes.new("ShaderNodeMath")
    mul.operation = "MULTIPLY"
    mul.inputs[1].default_value = v["density_scale"]
    nt.links.new(attr.outputs["Fac"], mul.inputs[0])
    albedo = (v["albedo"][0], v["albedo"][1], v["albedo"][2], 1.0)
    scatter = nt.nodes.new("ShaderNodeVolumeScatter")
    scatter.inputs["Color"].default_value = albedo
    scatter.inputs["Anisotropy"].default_value = v["anisotropy"]
    absorb = nt.nodes.new("ShaderNodeVolumeAbsorption")
    absorb.inputs["Color"].default_value = albedo
    nt.links.new(mul.outputs[0], scatter.inputs["Density"])
    nt.links.new(mul.outputs[0], absorb.inputs["Density"])
    add = nt.nodes.new("ShaderNodeAddShader")
    nt.links.new(scatter.outputs[0], add.inputs[0])
    nt.links.new(absorb.outputs[0], add.inputs[1])
    nt.links.new(add.outputs[0], out.inputs["Volume"])
    obj.data.materials.append(mat)


def emission_node(nt, radiance, one_sided):
    """An Emission node of `radiance` (strength 1: Cycles' emission is radiance). Cycles emits from both sides;
    one-sided as ours, only from the front: strength = 1 - backfacing."""
    em = nt.nodes.new("ShaderNodeEmission")
    em.inputs["Color"].default_value = (radiance[0], radiance[1], radiance[2], 1.0)
    em.inputs["Strength"].default_value = 1.0
    if one_sided:
        geo = nt.nodes.new("ShaderNodeNewGeometry")
        inv = nt.nodes.new("ShaderNodeMath")
        inv.operation = "SUBTRACT"
        inv.inputs[0].default_value = 1.0
        nt.links.new(geo.outputs["Backfacing"], inv.inputs[1])
        nt.links.new(inv.outputs[0], em.inputs["Strength"])
    return em


def surface_material(name, base, emission, one_sided_emission):
    """Our surface model for metallic 0: Lambert (Diffuse BSDF, roughness 0 = Lambert in Cycles) plus emission."""
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    nt = mat.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    diffuse = nt.nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (base[0], base[1], base[2], 1.0)
    diffuse.inputs["Roughness"].default_value = 0.0
    shader = diffuse.outputs[0]
    if max(emission) > 0.0:
        em = emission_node(nt, emission, one_sided_emission)
        add = nt.nodes.new("ShaderNodeAddShader")
        nt.links.new(diffuse.outputs[0], add.inputs[0])
        nt.links.new(em.outputs[0], add.inputs[1])
        shader = add.outputs[0]
    nt.links.new(shader, out.inputs["Surface"])
    return mat


def principled_inputs(mat):
    """Base colour, metallic, emission (colour times strength) of a material the glTF importer made."""
    if not mat.use_nodes:
        return None
    p = next((n for n in mat.node_tree.nodes if n.type == "BSDF_PRINCIPLED"), None)
    if p is None:
        return None
    for name in ("Base Color", "Emission", "Metallic"):
        if p.inputs[name].is_linked:
            return "textured"  # we read no textures; refuse rather than guess
    base = list(p.inputs["Base Color"].default_value)[:3]
    strength = p.inputs["Emission Strength"].default_value if "Emission Strength" in p.inputs else 1.0
    emission = [x * strength for x in list(p.inputs["Emission"].default_value)[:3]]
    return base, p.inputs["Metallic"].default_value, emission


def add_mesh(scene, m):
    before = set(bpy.data.objects)
    # Debian 12's Blender 3.4.1 glTF importer still uses np.bool, which numpy 1.24 removed (AttributeError).
    if not hasattr(np, "bool"):
        np.bool = bool
    bpy.ops.import_scene.gltf(filepath=m["file"])
    new = [o for o in bpy.data.objects if o not in before]
    matrix = Matrix(m["matrix"])
    for o in new:
        if o.parent is None:
            o.matrix_world = matrix @ o.matrix_world
    replaced = {}
    for o in new:
        if o.type != "MESH":
            continue
        for slot in o.material_slots:
            mat = slot.material
            if mat is None:
                die(f"glTF '{m['file']}': object '{o.name}' has a slot without a material")
            if mat.name not in replaced:
                got = principled_inputs(mat)
                if got is None or got == "textured":
                    die(f"glTF '{m['file']}': material '{mat.name}': expected an untextured Principled BSDF "
                        "from the glTF importer")
                base, metallic, emission = got
                if metallic != 0.0:
                    die(f"glTF '{m['file']}': material '{mat.name}': metallicFactor {metallic}; the Cycles "
                        "benchmark supports metallic 0 only (Lambert plus emission)")
                # The glTF importer maps doubleSided to use_backface_culling = not doubleSided; ours emits from
                # both sides only for doubleSided materials.
                replaced[mat.name] = surface_material(mat.name + " (Lambert)", base, emission,
                                                      mat.use_backface_culling)
            slot.material = replaced[mat.name]


def add_quad(scene, i, q):
    mesh = bpy.data.meshes.new(f"quad light {i}")
    mesh.from_pydata([tuple(c) for c in q["corners"]], [], [(0, 1, 2, 3)])
    mesh.update()
    obj = bpy.data.objects.new(f"quad light {i}", mesh)
    scene.collection.objects.link(obj)
    mat = bpy.data.materials.new(f"quad light {i}")
    mat.use_nodes = True
    nt = mat.node_tree
    nt.nodes.clear()
    out = nt.nodes.new("ShaderNodeOutputMaterial")
    em = emission_node(nt, q["radiance"], not q["two_sided"])
    nt.links.new(em.outputs[0], out.inputs["Surface"])
    mesh.materials.append(mat)


def render(job_file, out_exr, result_file):
    with open(job_file) as f:
        job = json.load(f)
    scene = new_scene()
    set_render_settings(scene, job)
    add_world(scene, job["environment"])
    add_camera(scene, job["camera"])
    for v in job["volumes"]:
        add_volume(scene, v)
    for m in job["meshes"]:
        add_mesh(scene, m)
    for i, q in enumerate(job["quads"]):
        add_quad(scene, i, q)
    if job.get("save_blend"):
        bpy.ops.wm.save_as_mainfile(filepath=job["save_blend"])
    scene.render.filepath = out_exr

    # Timing here: the whole render call (scene sync, BVH, volume load, sampling, EXR write). The sampling alone
    # comes from Cycles' status lines in the log (cycles_bench.py: 'Sample 0/N' to 'Sample N/N').
    t0 = time.perf_counter()
    bpy.ops.render.render(write_still=True)
    t1 = time.perf_counter()
    result = {"render_call_s": t1 - t0, "threads": scene.render.threads, "blender": bpy.app.version_string,
              "cycles_bounces": job["cycles_bounces"], "step_rate": job["step_rate"],
              "pixel_filter": f"{job['pixel_filter']} {job['filter_width']} px"}
    with open(result_file, "w") as f:
        json.dump(result, f, indent=1)


def load_rgb(path):
    img = bpy.data.images.load(path, check_existing=False)
    w, h = img.size
    if w == 0 or h == 0:
        die(f"cannot read image '{path}'")
    px = np.empty(w * h * 4, dtype=np.float32)
    img.pixels.foreach_get(px)
    # Blender's pixels run bottom row first; flip so that row 0 is the top as in the file.
    return px.reshape(h, w, 4)[::-1, :, :3].astype(np.float64)


def luminance(rgb):
    return rgb[..., 0] * 0.2126 + rgb[..., 1] * 0.7152 + rgb[..., 2] * 0.0722


def compare(ghost_exr, cycles_exr, grid, out_png, result_file):
    g, c = load_rgb(ghost_exr), load_rgb(cycles_exr)
    if g.shape != c.shape:
        die(f"image sizes differ: '{ghost_exr}' {g.shape[1]}x{g.shape[0]}, '{cycles_exr}' {c.shape[1]}x{c.shape[0]}")
    h, w, _ = g.shape
    lg, lc = luminance(g), luminance(c)
    regions = []
    for j in range(grid):
        for i in range(grid):
            y0, y1 = j * h // grid, (j + 1) * h // grid
            x0, x1 = i * w // grid, (i + 1) * w // grid
            mg, mc = float(lg[y0:y1, x0:x1].mean()), float(lc[y0:y1, x0:x1].mean())
            regions.append({"row": j, "col": i, "ghost": mg, "cycles": mc,
                            "rel": (mg - mc) / mc if mc > 0 else (0.0 if mg == 0 else float("inf"))})
    whole = {"ghost": float(lg.mean()), "cycles": float(lc.mean()),
             "ghost_rgb": [float(x) for x in g.reshape(-1, 3).mean(0)],
             "cycles_rgb": [float(x) for x in c.reshape(-1, 3).mean(0)]}
    whole["rel"] = (whole["ghost"] - whole["cycles"]) / whole["cycles"] if whole["cycles"] > 0 else float("inf")
    result = {"regions": regions, "whole": whole, "grid": grid, "width": w, "height": h}
    with open(result_file, "w") as f:
        json.dump(result, f, indent=1)

    # Side-by-side PNG: ghost | cycles (both the same simple tone map, exposure by the Cycles mean) | relative
    # difference of 3x3-box-filtered luminance (red: ghost brighter, blue: darker, full at 20%).
    scale = 0.18 / max(whole["cycles"], 1e-8)

    def tone(rgb):
        x = rgb * scale
        x = x / (1.0 + x)
        return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(np.maximum(x, 0.0031308), 1 / 2.4) - 0.055)

    def box(a):
        p = np.pad(a, 1, mode="edge")
        return sum(p[dy:dy + h, dx:dx + w] for dy in range(3) for dx in range(3)) / 9.0

    bg, bc = box(lg), box(lc)
    rel = np.clip((bg - bc) / np.maximum(bc, 1e-8) / 0.2, -1.0, 1.0)
    diff = np.stack([np.clip(rel, 0, 1), np.zeros_like(rel), np.clip(-rel, 0, 1)], axis=-1)
    sep = np.ones((h, 2, 3))
    strip = np.concatenate([tone(g), sep, tone(c), sep, diff], axis=1)
    zoom = max(1, 256 // h)
    strip = np.repeat(np.repeat(strip, zoom, axis=0), zoom, axis=1)
    sh, sw, _ = strip.shape
    rgba = np.concatenate([strip, np.ones((sh, sw, 1))], axis=-1)[::-1].astype(np.float32)
    img = bpy.data.images.new("side by side", sw, sh, alpha=False, float_buffer=False)
    img.colorspace_settings.name = "Non-Color"  # already display-encoded above
    img.pixels.foreach_set(rgba.ravel())
    img.filepath_raw = out_png
    img.file_format = "PNG"
    img.save()


# The error terms of passes/ErrorMeasure/ErrorMeasure.comp: APE = |x - r| / (r + 0.01),
# SE = (x - r)^2 / (r^2 + 0.01); the pass averages them over pixels and RGB channels (non-finite pixels add nothing
# but still count in the mean). Here the same terms, on luminance and on RGB.
ERROR_EPS = 0.01


def error_terms(x, r):
    finite = np.isfinite(x) if x.ndim == 2 else np.isfinite(x).all(axis=-1, keepdims=True)  # per pixel, as the pass
    d = np.where(finite, x - r, 0.0)
    return np.abs(d) / (r + ERROR_EPS), d * d / (r * r + ERROR_EPS), int((~finite).sum())


def errors(result_file, ref_a, frames_a, ref_b, frames_b, *named):
    frames_a, frames_b = int(frames_a), int(frames_b)
    sum_a, sum_b = load_rgb(ref_a), load_rgb(ref_b)
    if sum_a.shape != sum_b.shape:
        die(f"reference halves differ in size: '{ref_a}', '{ref_b}'")
    ref = (sum_a + sum_b) / (frames_a + frames_b)
    half_a, half_b = sum_a / frames_a, sum_b / frames_b
    h, w, _ = ref.shape
    result = {"width": w, "height": h, "eps": ERROR_EPS, "frames": [frames_a, frames_b], "images": {}}
    lref = luminance(ref)
    # The reference's own noise: with equal halves, Var(ref) = Var(a - b) / 4 per pixel, estimated by (a - b)^2 / 4;
    # its relMSE contribution is the mean of that over the same denominator (unbiased for equal halves only).
    if frames_a == frames_b:
        for space, d, r in (("lum", luminance(half_a) - luminance(half_b), lref), ("rgb", half_a - half_b, ref)):
            result[f"reference_relmse_{space}"] = float((d * d / 4.0 / (r * r + ERROR_EPS)).mean())
    result["reference_mean_lum"] = float(lref.mean())
    for item in named:
        name, _, path = item.partition("=")
        x = load_rgb(path)
        if x.shape != ref.shape:
            die(f"'{path}' is {x.shape[1]}x{x.shape[0]}, the reference {w}x{h}")
        ape_l, se_l, bad_l = error_terms(luminance(x), lref)
        ape_c, se_c, bad_c = error_terms(x, ref)
        result["images"][name] = {"file": path, "mape_lum": float(ape_l.mean()), "relmse_lum": float(se_l.mean()),
                                  "mape_rgb": float(ape_c.mean()), "relmse_rgb": float(se_c.mean()),
                                  "nonfinite": bad_c, "mean_lum": float(luminance(x).mean())}
    with open(result_file, "w") as f:
        json.dump(result, f, indent=1)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    if argv[:1] == ["render"] and len(argv) == 4:
        render(*argv[1:])
    elif argv[:1] == ["compare"] and len(argv) == 6:
        compare(argv[1], argv[2], int(argv[3]), argv[4], argv[5])
    elif argv[:1] == ["errors"] and len(argv) >= 7:
        errors(*argv[1:])
    else:
        die("usage: blender -b --python blender_side.py -- render JOB OUT.exr RESULT.json | "
            "compare GHOST.exr CYCLES.exr GRID OUT.png RESULT.json | "
            "errors RESULT.json REF_A.exr FRAMES_A REF_B.exr FRAMES_B NAME=IMAGE.exr ...")


try:
    main()
except SystemExit:
    raise
except Exception as e:  # a Blender API error must fail the run, not leave Blender at exit code 0
    import traceback
    traceback.print_exc()
    die(str(e))
