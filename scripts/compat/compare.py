"""Compares what third-party loaders made of our BVH files with our own reader and FK.

usage: python3 compare.py WORKDIR LABELS.tsv [--markdown OUT.md]; exit code 1 on a regression
WORKDIR holds ref/<file>.ours.json (ReferencePositions) and out/<file>.<loader>.json (the loader
scripts); LABELS.tsv has one line per file: file name, path, label, role (tab-separated; role
"output", "output:<control file name>" or "control").

Per file and loader: loaded (yes/no and the loader's error), joint names (the joints' names in file
order equal ours; Blender joins spaces with '_', so that is undone first), hierarchy (every joint's
parent, and the End Sites where the loader has them), frame count, frame time (relative
difference), the number of vertices compared, and the largest distance between the loader's
world position of a vertex and ours over the sample frames, in % of the skeleton height (ours:
highest minus lowest rest point). For three.js, also against our FK under its own reading of
position channels (added to OFFSET): "add-FK"; and three.js after the workaround (the OFFSET
subtracted from the position track of each bone with position channels), against ours: "fixed-up".

Verdict: a *regression* is a loader doing worse on one of our outputs than on the original input
it came from (its control): not loading it, a names/hierarchy/frames/frame-time/messages flag the
control has not, or a position difference above both 0.01 % of the height and 10 times the
control's. An output without a control must load, carry no flag and stay within 0.01 %.
"""
import json
import math
import os
import sys

LOADERS = ["three", "blender", "bvh", "bvhio", "pybvh", "bvhtoolbox"]


def load(path):
    with open(path) as f:
        return json.load(f)


def max_diff(ref_positions, ref_index, out, height):
    names = [v["name"] for v in out["vertices"]]
    common = [(i, ref_index[n]) for i, n in enumerate(names) if n in ref_index]
    worst = 0.0
    for frame, (theirs, ours) in enumerate(zip(out["positions"], ref_positions)):
        for i, j in common:
            d = math.dist(theirs[i], ours[j])
            worst = max(worst, d)
    return 100.0 * worst / height, len(common)


def compare(ref, out, loader, path):
    row = {"loader": out.get("loader", loader), "loaded": bool(out.get("ok"))}
    if not row["loaded"]:
        error = (out.get("error") or "failed").splitlines()[0].split(" | ")[0]
        row["error"] = error.replace(path, os.path.basename(path))[:300]
        return row
    # what the loader printed while loading (three.js reports problems on the console and goes on)
    row["messages"] = out.get("messages") or []
    ref_vertices = ref["vertices"]
    vertices = out["vertices"]
    if loader == "blender":
        # Blender's importer joins the words of a joint name with '_'
        fix = {"_".join(v["name"].split()): v["name"] for v in ref_vertices}
        for v in vertices:
            for key in ("name", "parent"):
                if v[key] is not None:
                    base, sep, rest = v[key].partition("/End")
                    v[key] = fix.get(base, base) + sep + rest
    ref_joints = [v["name"] for v in ref_vertices if not v["endSite"]]
    joints = [v["name"] for v in vertices if not v["endSite"]]
    row["names"] = joints == ref_joints
    ref_parent = {v["name"]: v["parent"] for v in ref_vertices}
    has_end = any(v["endSite"] for v in vertices)
    hierarchy = all(ref_parent.get(v["name"], "?") == v["parent"] for v in vertices)
    if has_end and loader != "blender":
        # every End Site must be there (Blender shows only the End Sites of leaf bones)
        ref_ends = sorted(v["name"] for v in ref_vertices if v["endSite"])
        hierarchy = hierarchy and sorted(v["name"] for v in vertices if v["endSite"]) == ref_ends
    row["hierarchy"] = hierarchy
    row["frames"] = out.get("frames") == ref["frames"]
    row["framesValue"] = out.get("frames")
    ft = out.get("frameTime")
    row["frameTimeRel"] = abs(ft - ref["frameTime"]) / ref["frameTime"] if ft else None
    index = {v["name"]: i for i, v in enumerate(ref_vertices)}
    row["maxDiff"], row["compared"] = max_diff(ref["positions"], index, out, ref["height"])
    if loader == "three":
        row["maxDiffAdd"], _ = max_diff(ref["positionsAdd"], index, out, ref["height"])
        if "positionsFixedUp" in out:
            fixed = dict(out, positions=out["positionsFixedUp"])
            row["maxDiffFixedUp"], _ = max_diff(ref["positions"], index, fixed, ref["height"])
    row["fk"] = out.get("fk")
    return row


def fmt_pct(x):
    if x is None:
        return "-"
    if x == 0:
        return "0"
    return "%.2g" % x if x < 0.01 else "%.3f" % x


COLUMNS = {"three": "three.js", "blender": "Blender", "bvh": "bvh", "bvhio": "bvhio",
           "pybvh": "pybvh", "bvhtoolbox": "bvhtoolbox"}


def cell_flags(row):
    """The checks other than positions that failed, as a set of words."""
    if not row["loaded"]:
        return set()
    flags = {k for k in ("names", "hierarchy", "frames") if not row[k]}
    if row["frameTimeRel"] is None or row["frameTimeRel"] > 1e-5:
        flags.add("frame time")
    if row["messages"]:
        flags.add("messages")
    return flags


def regression(row, base):
    """Why a loader does worse on an output than on its control (None if it does not)."""
    limit = 0.01
    if base is not None and not base["loaded"]:
        return None  # the loader cannot read the original either: nothing to compare with
    if not row["loaded"]:
        return "not loaded: " + row["error"]
    new_flags = row["flags"] - (base["flags"] if base is not None else set())
    if new_flags:
        return ", ".join(sorted(new_flags)) + " differ"
    if base is not None:
        limit = max(limit, 10 * base["maxDiff"])
    if row["maxDiff"] > limit:
        return "positions off by %s %% of the height (limit %s)" % (fmt_pct(row["maxDiff"]), fmt_pct(limit))
    return None


def cell(row, ref, loader, note):
    """One cell of the file x loader table: loaded, max difference, flags of any other mismatch."""
    if not row["loaded"]:
        return "no [%d]" % note(row["error"])
    text = "yes " + fmt_pct(row["maxDiff"])
    if loader == "three" and ref["nonRootJointsWithPositionChannels"] > 0:
        text += " (add-FK: %s" % fmt_pct(row["maxDiffAdd"])
        if "maxDiffFixedUp" in row:
            text += "; fixed-up: %s" % fmt_pct(row["maxDiffFixedUp"])
        text += ")"
    bad = [k for k in ("names", "hierarchy", "frames") if not row[k]]
    if row["messages"]:
        bad.append("messages: " + "; ".join(row["messages"])[:200])
    if row["frameTimeRel"] is None or row["frameTimeRel"] > 1e-5:
        bad.append("frame time")
    if bad:
        text += " [%d]" % note(", ".join(bad) + " differ")
    return text


def table(header, rows):
    widths = [max(len(str(r[i])) for r in rows + [header]) for i in range(len(header))]
    text = "  ".join(h.ljust(w) for h, w in zip(header, widths)).rstrip() + "\n"
    for r in rows:
        text += "  ".join(str(c).ljust(w) for c, w in zip(r, widths)).rstrip() + "\n"
    return text


def markdown(header, rows):
    text = "| " + " | ".join(header) + " |\n|" + "---|" * len(header) + "\n"
    for r in rows:
        text += "| " + " | ".join(str(c).replace("|", "/") for c in r) + " |\n"
    return text


def main():
    work, labels_path = sys.argv[1], sys.argv[2]
    md_path = sys.argv[sys.argv.index("--markdown") + 1] if "--markdown" in sys.argv else None
    labels = []
    with open(labels_path) as f:
        for line in f:
            if line.strip():
                name, path, label, role = line.rstrip("\n").split("\t", 3)
                labels.append((name, path, label, role))
    notes = []

    def note(text):
        if text not in notes:
            notes.append(text)
        return notes.index(text) + 1

    loaders = [l for l in LOADERS if any(
        os.path.exists(os.path.join(work, "out", "%s.%s.json" % (n, l))) for n, _, _, _ in labels)]
    versions, fks = {}, {}
    matrix, details = [], []
    results = {}
    for name, bvh_path, label, _ in labels:
        ref = load(os.path.join(work, "ref", name + ".ours.json"))
        cells = [label]
        for loader in loaders:
            path = os.path.join(work, "out", "%s.%s.json" % (name, loader))
            if not os.path.exists(path):
                cells.append("-")
                continue
            row = compare(ref, load(path), loader, bvh_path)
            versions[loader] = row["loader"]
            row["flags"] = cell_flags(row)
            results[(name, loader)] = row
            cells.append(cell(row, ref, loader, note))
            if row["loaded"]:
                fks[row["loader"]] = row["fk"]
                ftr = row["frameTimeRel"]
                details.append([label, row["loader"], "ok" if row["names"] else "DIFFER",
                                "ok" if row["hierarchy"] else "DIFFER",
                                "ok" if row["frames"] else "%s vs %d" % (row["framesValue"], ref["frames"]),
                                "-" if ftr is None else ("exact" if ftr == 0 else "%.1e" % ftr),
                                row["compared"], fmt_pct(row["maxDiff"])])
        matrix.append(cells)
    header = ["file \\ loader"] + [versions.get(l, COLUMNS[l]) for l in loaders]
    legend = "".join("[%d] %s\n" % (i + 1, n) for i, n in enumerate(notes))
    fk_line = "World positions by: " + "; ".join("%s: %s" % kv for kv in fks.items()) + "."
    print("Loaded (yes/no) and max position difference to our FK, % of skeleton height, over the sample frames")
    print(table(header, matrix) + legend + fk_line)
    detail_header = ["file", "loader", "names", "hierarchy", "frames", "frame time (rel)", "vertices", "max diff %"]
    with open(os.path.join(work, "details.txt"), "w") as f:
        f.write(table(detail_header, details))
    regressions = []
    for name, _, label, role in labels:
        if not role.startswith("output"):
            continue
        control = role.split(":", 1)[1] if ":" in role else None
        for loader in loaders:
            row = results.get((name, loader))
            base = results.get((control, loader)) if control else None
            if row is None:
                continue
            why = regression(row, base)
            if why:
                regressions.append("%s, %s: %s" % (label, row["loader"], why))
    print("verdict: %d regression(s)%s" % (len(regressions), "".join("\n  " + r for r in regressions)))
    if md_path:
        with open(md_path, "w") as f:
            f.write(markdown(header, matrix) + "\n")
            f.write("".join("[%d] %s  \n" % (i + 1, n.replace("|", "/")) for i, n in enumerate(notes)))
            f.write("\n" + fk_line + "\n")
    sys.exit(1 if regressions else 0)


if __name__ == "__main__":
    main()
