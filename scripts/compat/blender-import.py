"""Imports BVH files into Blender, working around Debian Blender 3.4's 'rU' failure.

usage: blender [-b] --python blender-import.py -- FILE.bvh... [--save OUT.blend] [--up y|z]

Each file is imported with Blender's own importer (bpy.ops.import_anim.bvh) after
blender_compat.patch_open_ru(); --up y (default, as CMU files: the importer's axis_up='Y') or z;
--save writes the scene to a .blend file (for a headless run, -b). Prints one line per file.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bpy  # noqa: E402
from blender_compat import patch_open_ru  # noqa: E402

args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
save = None
up = "Y"
files = []
i = 0
while i < len(args):
    if args[i] == "--save" and i + 1 < len(args):
        save = args[i + 1]
        i += 2
    elif args[i] == "--up" and i + 1 < len(args):
        up = args[i + 1].upper()
        i += 2
    else:
        files.append(args[i])
        i += 1
if not files:
    print("blender-import: give FILE.bvh after --", file=sys.stderr)
    sys.exit(2)
patched = patch_open_ru()
status = 0
for f in files:
    try:
        forward = "-Z" if up == "Y" else "Y"
        result = bpy.ops.import_anim.bvh(filepath=os.path.abspath(f), axis_forward=forward, axis_up=up)
        print("blender-import: %s: %s%s" % (f, ",".join(result), " (importer patched for 'rU')" if patched else ""))
        if "FINISHED" not in result:
            status = 1
    except Exception as e:  # one line per failing file
        print("blender-import: %s: %s" % (f, e), file=sys.stderr)
        status = 1
if save:
    bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(save))
    print("blender-import: saved %s" % save)
sys.exit(status)
