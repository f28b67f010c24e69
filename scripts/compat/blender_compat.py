"""Makes Blender's BVH importer work on a Python that refuses open(path, 'rU').

Debian's Blender 3.4.1 runs io_anim_bvh on Python 3.11+, where the mode 'rU' (read, universal
newlines) was removed: bpy.ops.import_anim.bvh fails on every file ("ValueError: invalid mode:
'rU'"). patch_open_ru() gives the importer module an open() that maps that one mode to 'r' (what
it meant: Python 3 reads universal newlines by default); nothing else of the importer is touched.
It returns whether the importer needed it.
"""
import builtins
import inspect


def patch_open_ru(importer=None):
    """Patches io_anim_bvh.import_bvh (or the module given) when its reader opens files with 'rU'."""
    if importer is None:
        try:
            from io_anim_bvh import import_bvh as importer
        except ImportError:
            return False
    if "'rU'" not in inspect.getsource(importer.read_bvh):
        return False

    def _open(path, mode="r", *args, **kwargs):
        return builtins.open(path, "r" if mode == "rU" else mode, *args, **kwargs)

    importer.open = _open
    return True
