"""Imports a BVH into Blender (headless) and writes what compare.py compares with our FK.

usage: blender -b --factory-startup --python-exit-code 1 --python blender-load.py -- FILE.bvh REFERENCE.ours.json OUT.json

The importer (io_anim_bvh, bpy.ops.import_anim.bvh) is called with axis_forward='Y', axis_up='Z':
Blender's own axes, so axis_conversion is the identity and no rotation is applied; global_scale=1,
no fps scaling (BVH frame i is Blender frame 1 + i). World positions are Blender's own: the
armature is posed at each sample frame (scene.frame_set) and every pose bone's head (a joint) is
read in world space; the tail of a bone without child bones is the End Site (the importer puts it
there), compared too. Blender joins a joint name's spaces with '_'.

Debian's Blender 3.4.1 runs its importer on a Python (3.11+) that refuses open(path, 'rU'), so
import_anim.bvh fails on every file there ("ValueError: invalid mode: 'rU'"; Blender's own 3.4
builds bundle Python 3.10, where the mode still worked). This script gives the importer module an
open() that maps that one mode to 'r' (what it meant; nothing else of the importer is touched),
and says so in its output ("patchedOpenRU").
"""
import json
import sys
import traceback

import bpy

import os

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_compat import patch_open_ru  # noqa: E402

PATCHED = patch_open_ru()

file, ref_path, out_path = sys.argv[sys.argv.index("--") + 1:][:3]
with open(ref_path) as f:
    ref = json.load(f)
out = {"loader": "Blender %s" % bpy.app.version_string, "fk": "library", "ok": False, "messages": [],
       "python": sys.version.split()[0], "patchedOpenRU": PATCHED}
try:
    bpy.ops.wm.read_factory_settings(use_empty=True)
    result = bpy.ops.import_anim.bvh(
        filepath=file, axis_forward="Y", axis_up="Z", global_scale=1.0, rotate_mode="NATIVE",
        use_fps_scale=False, update_scene_fps=True, update_scene_duration=True, frame_start=1)
    if "FINISHED" not in result:
        raise RuntimeError("import_anim.bvh returned %s" % result)
    scene = bpy.context.scene
    arm = [o for o in scene.objects if o.type == "ARMATURE"]
    if len(arm) != 1:
        raise RuntimeError("expected one armature, found %d" % len(arm))
    obj = arm[0]
    out["matrixWorldIdentity"] = all(
        abs(obj.matrix_world[i][j] - (1.0 if i == j else 0.0)) < 1e-12 for i in range(4) for j in range(4))
    bones = list(obj.data.bones)
    vertices = []
    for b in bones:
        vertices.append({"name": b.name, "parent": b.parent.name if b.parent else None, "endSite": False})
    leaves = [b for b in bones if not b.children]
    for b in leaves:
        vertices.append({"name": b.name + "/End", "parent": b.name, "endSite": True})
    out["vertices"] = vertices
    action = obj.animation_data.action if obj.animation_data else None
    keys = 0
    if action is not None:
        keys = max(len(c.keyframe_points) for c in action.fcurves)
    out["frames"] = keys
    out["sceneFrames"] = scene.frame_end - scene.frame_start + 1
    out["frameTime"] = scene.render.fps_base / scene.render.fps
    positions = []
    for f in ref["sampleFrames"]:
        scene.frame_set(1 + f)
        pose = obj.pose.bones
        mw = obj.matrix_world
        row = [list(mw @ pose[b.name].head) for b in bones]
        row += [list(mw @ pose[b.name].tail) for b in leaves]
        positions.append(row)
    out["positions"] = positions
    out["ok"] = True
except Exception as e:
    out["error"] = "%s: %s" % (type(e).__name__, e)
    out["trace"] = traceback.format_exc(limit=3)
with open(out_path, "w") as f:
    json.dump(out, f)
