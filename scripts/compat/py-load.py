"""Loads a BVH with one Python BVH library and writes what compare.py compares with our FK.

usage: python3 py-load.py LIBRARY FILE.bvh REFERENCE.ours.json OUT.json
LIBRARY: bvh (bvh-python), bvhio, pybvh, bvhtoolbox. The libraries come from PYTHONPATH
(scripts/check-loaders installs them with pip --target into its cache folder).

World positions: bvhio, pybvh and bvhtoolbox compute them with their own forward kinematics;
bvh (bvh-python) has none, so they are computed here from the offsets and channel values it
parsed (fk: "script-from-parsed-channels", position channels replacing the OFFSET as ours do):
that checks its parse, not a semantics.
"""
import importlib.metadata
import json
import math
import sys
import traceback


def end_name(parent, k):
    return parent + "/End" + ("#%d" % k if k > 0 else "")


def load_bvh_python(path, ref, out):
    from bvh import Bvh

    with open(path) as f:
        mocap = Bvh(f.read())
    vertices, offsets, channels = [], {}, {}

    def walk(node, parent):
        name = node.value[1]
        vertices.append({"name": name, "parent": parent, "endSite": False})
        offsets[name] = [float(x) for x in node["OFFSET"]]
        channels[name] = node["CHANNELS"][1:]
        k = 0
        for child in node.children:
            if child.value and child.value[0] == "End":
                en = end_name(name, k)
                k += 1
                vertices.append({"name": en, "parent": name, "endSite": True})
                offsets[en] = [float(x) for x in child["OFFSET"]]
                channels[en] = []
            elif child.value and child.value[0] == "JOINT":
                walk(child, name)

    walk(next(mocap.root.filter("ROOT")), None)
    out["vertices"] = vertices
    out["frames"] = mocap.nframes
    out["frameTime"] = mocap.frame_time
    out["rowsParsed"] = len(mocap.frames)
    out["fk"] = "script-from-parsed-channels"
    positions = []
    for f in ref["sampleFrames"]:
        world = {}
        for v in vertices:
            name = v["name"]
            t = list(offsets[name])
            r = [[1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]]
            if channels[name]:
                values = mocap.frame_joint_channels(f, name, channels[name])
                for ch, val in zip(channels[name], values):
                    axis = "XYZ".index(ch[0].upper())
                    if ch[1:].lower() == "position":
                        t[axis] = val
                    else:
                        r = matmul(r, axis_rotation(axis, math.radians(val)))
            if v["parent"] is None:
                world[name] = (t, r)
            else:
                pp, pr = world[v["parent"]]
                world[name] = ([pp[i] + sum(pr[i][j] * t[j] for j in range(3)) for i in range(3)], matmul(pr, r))
        positions.append([world[v["name"]][0] for v in vertices])
    out["positions"] = positions


def axis_rotation(axis, a):
    c, s = math.cos(a), math.sin(a)
    if axis == 0:
        return [[1, 0, 0], [0, c, -s], [0, s, c]]
    if axis == 1:
        return [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def load_bvhio(path, ref, out):
    import bvhio

    container = bvhio.readAsBvh(path)
    out["frames"] = container.FrameCount
    out["frameTime"] = container.FrameTime
    root = bvhio.readAsHierarchy(path)
    layout = root.layout()
    # bvhio keeps End Sites only as a tip offset, not as joints: joints only
    out["vertices"] = [
        {"name": j.Name, "parent": j.Parent.Name if j.Parent is not None else None, "endSite": False}
        for j, _, _ in layout
    ]
    out["fk"] = "library"
    positions = []
    for f in ref["sampleFrames"]:
        root.loadPose(f)
        positions.append([list(map(float, j.PositionWorld)) for j, _, _ in layout])
    out["positions"] = positions


def load_pybvh(path, ref, out):
    import warnings

    import pybvh

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        b = pybvh.read_bvh_file(path, world_up="+y")
    out["messages"] = [str(w.message) for w in caught]
    nodes = b.nodes
    names = []
    k_of = {}
    for n in nodes:
        if n.is_end_site():
            k = k_of.get(n.parent.name, 0)
            k_of[n.parent.name] = k + 1
            names.append(end_name(n.parent.name, k))
        else:
            names.append(n.name)
    index = {id(n): i for i, n in enumerate(nodes)}
    out["vertices"] = [
        {"name": names[i], "parent": names[index[id(n.parent)]] if n.parent is not None else None,
         "endSite": bool(n.is_end_site())}
        for i, n in enumerate(nodes)
    ]
    out["frames"] = int(b.frame_count)
    out["frameTime"] = float(b.frame_time)
    out["fk"] = "library"
    out["positions"] = [b.node_positions(frame=f).tolist() for f in ref["sampleFrames"]]


def load_bvhtoolbox(path, ref, out):
    import csv
    import os
    import tempfile

    from bvhtoolbox import BvhTree
    from bvhtoolbox.convert.bvh2csv import write_joint_positions

    with open(path) as f:
        tree = BvhTree(f.read())
    joints = tree.get_joints(end_sites=True)
    vertices = []
    k_of = {}
    for j in joints:
        if j.value[0] == "End":
            pn = j.parent.name
            k = k_of.get(pn, 0)
            k_of[pn] = k + 1
            vertices.append({"name": end_name(pn, k), "parent": pn, "endSite": True})
        else:
            parent = tree.joint_parent(j.name)
            vertices.append({"name": j.name, "parent": parent.name if parent is not None else None, "endSite": False})
    out["vertices"] = vertices
    out["frames"] = tree.nframes
    out["frameTime"] = tree.frame_time
    out["fk"] = "library (bvh2csv.write_joint_positions, 5 decimals)"
    fd, tmp = tempfile.mkstemp(suffix=".csv")
    os.close(fd)
    try:
        if not write_joint_positions(tree, tmp, end_sites=True):
            raise RuntimeError("write_joint_positions failed")
        with open(tmp) as f:
            rows = list(csv.reader(f))
    finally:
        os.remove(tmp)
    header = rows[0]
    # columns NAME.x NAME.y NAME.z in the library's vertex order; End Sites are named End Site
    # there, so map by position in that order
    data = rows[1:]
    if len(header) != 1 + 3 * len(vertices):
        raise RuntimeError("CSV has %d columns for %d vertices" % (len(header), len(vertices)))
    positions = []
    for f in ref["sampleFrames"]:
        row = [float(x) for x in data[f][1:]]
        positions.append([row[3 * i:3 * i + 3] for i in range(len(vertices))])
    out["positions"] = positions


LOADERS = {
    "bvh": (load_bvh_python, "bvh"),
    "bvhio": (load_bvhio, "bvhio"),
    "pybvh": (load_pybvh, "pybvh"),
    "bvhtoolbox": (load_bvhtoolbox, "bvhtoolbox"),
}


def main():
    lib, path, ref_path, out_path = sys.argv[1:5]
    with open(ref_path) as f:
        ref = json.load(f)
    load, dist = LOADERS[lib]
    try:
        version = importlib.metadata.version(dist)
    except importlib.metadata.PackageNotFoundError:
        version = "?"
    out = {"loader": "%s %s" % (lib, version), "ok": False}
    try:
        load(path, ref, out)
        out["ok"] = True
    except Exception as e:  # a loader failing is a result, not a crash of the check
        out["error"] = "%s: %s" % (type(e).__name__, e)
        out["trace"] = traceback.format_exc(limit=3)
    with open(out_path, "w") as f:
        json.dump(out, f)


if __name__ == "__main__":
    main()
