#!/usr/bin/env python3
"""Scene files that take one kind of motion out of a shipped scene, to tell apart what each costs reuse
(README, "The explosion's temporal loss is the camera's motion over an emitting medium").

  usage: scripts/scene_variants.py SCENE_JSON --out DIR

Writes, next to each other in DIR (named after the scene):
  <name>_still_camera.json   the camera's keyframes removed (it stays at its first position)
  <name>_frozen.json         every volume sequence cut to its first frame (lastFrame = firstFrame)
  <name>_still_frozen.json   both
Everything else is the scene's own; ${SHARED} and ${GENERATED} paths stay as they are (the loader substitutes
them), so the files work from any folder. A scene with neither motion is refused: there is nothing to take out.
"""
import argparse
import copy
import json
import os
import sys


def fail(msg):
    sys.exit(f"scene_variants: {msg}")


def main():
    ap = argparse.ArgumentParser(description="scene files with the camera's or the media's motion taken out")
    ap.add_argument("scene")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    try:
        with open(a.scene) as f:
            scene = json.load(f)
    except OSError as e:
        fail(f"cannot read '{a.scene}': {e.strerror}")
    except json.JSONDecodeError as e:
        fail(f"'{a.scene}' is not JSON: {e}")
    if not isinstance(scene, dict):
        fail(f"'{a.scene}': expected a JSON object (a scene file)")
    camera = scene.get("camera", {})
    moving_camera = isinstance(camera, dict) and bool(camera.get("keyframes"))
    sequences = [v for v in scene.get("volumes", []) if isinstance(v, dict) and "firstFrame" in v]
    if not moving_camera and not sequences:
        fail(f"'{a.scene}': neither camera.keyframes nor a volume with firstFrame: nothing moves")
    for v in sequences:
        if not isinstance(v["firstFrame"], int):
            fail(f"'{a.scene}': volume '{v.get('name', '?')}' field firstFrame: expected an integer")

    def still_camera(s):
        s.get("camera", {}).pop("keyframes", None)

    def frozen(s):
        for v in s.get("volumes", []):
            if isinstance(v, dict) and "firstFrame" in v:
                v["lastFrame"] = v["firstFrame"]

    name = os.path.splitext(os.path.basename(a.scene))[0]
    os.makedirs(a.out, exist_ok=True)
    variants = []
    if moving_camera:
        variants.append(("still_camera", [still_camera], "its camera keyframes removed"))
    if sequences:
        variants.append(("frozen", [frozen], "its volume sequences cut to their first frame"))
    if moving_camera and sequences:
        variants.append(("still_frozen", [still_camera, frozen], "camera keyframes removed and sequences frozen"))
    for suffix, edits, what in variants:
        s = copy.deepcopy(scene)
        for edit in edits:
            edit(s)
        s["description"] = f"{scene.get('description', name)} [scene_variants.py: {what}]"
        path = os.path.join(a.out, f"{name}_{suffix}.json")
        with open(path, "w") as f:
            json.dump(s, f, indent=1)
            f.write("\n")
        print(path)


if __name__ == "__main__":
    main()
