#!/usr/bin/env python3
"""The README tour's depth frame: a sensor's view of a table with a mug and a box on it.

Writes a scene mesh (the bundled MuJoCo mug in its canonical frame, turned 90 deg about +z; a
0.6 m square table plane at z = 0; a 6 x 6 x 10 cm box beside the mug), then asks `semgrasp
render` for a 640 x 640 Kinect-like frame of it (fields of view 58 x 45 deg, the Kinect noise
model) from lat 35, lon 90. Run by hand from the checkout, after a build:
    python3 scripts/make-tour-frame.py
Standard library only.
"""
import json
import os
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MUG = os.path.join(ROOT, "models", "objects", "mujoco_mug")
OUT = os.path.join(ROOT, "resources", "frames")
SEMGRASP = os.path.join(ROOT, "build", "release", "app", "semgrasp")


def mug_vertices_and_faces():
    meta = json.load(open(os.path.join(MUG, "object.json")))
    assert meta["rotation_rpy_deg"] == [90.0, 0.0, 0.0], "the canonical transform below is rx(90)"
    verts, faces = [], []
    for line in open(os.path.join(MUG, meta["mesh"])):
        if line.startswith("v "):
            x, y, z = (float(a) * meta["scale"] for a in line.split()[1:4])
            verts.append((x, -z, y))  # rx(90): +y up in the file becomes +z
        elif line.startswith("f "):
            faces.append([int(t.split("/")[0]) for t in line.split()[1:]])
    lo = [min(v[i] for v in verts) for i in range(3)]
    hi = [max(v[i] for v in verts) for i in range(3)]
    shift = (-(lo[0] + hi[0]) / 2, -(lo[1] + hi[1]) / 2, -lo[2])  # canonical: box centre on z, base at 0
    verts = [(v[0] + shift[0], v[1] + shift[1], v[2] + shift[2]) for v in verts]
    verts = [(-v[1], v[0], v[2]) for v in verts]  # turned 90 deg about +z
    return verts, faces


def main():
    verts, faces = mug_vertices_and_faces()
    lines = ["v %.6f %.6f %.6f" % v for v in verts]
    for f in faces:
        lines += ["f %d %d %d" % (f[0], f[i], f[i + 1]) for i in range(1, len(f) - 1)]
    n = len(verts)

    def quad(*corners):
        nonlocal n
        lines.extend("v %.6f %.6f %.6f" % c for c in corners)
        lines.extend(["f %d %d %d" % (n + 1, n + 2, n + 3), "f %d %d %d" % (n + 1, n + 3, n + 4)])
        n += 4

    quad((-0.3, -0.3, 0), (0.3, -0.3, 0), (0.3, 0.3, 0), (-0.3, 0.3, 0))  # the table
    x0, y0, x1, y1, h = 0.13, 0.04, 0.19, 0.10, 0.10  # the box
    quad((x0, y0, h), (x1, y0, h), (x1, y1, h), (x0, y1, h))
    for (a, b), (c, d) in (((x0, y0), (x1, y0)), ((x1, y0), (x1, y1)), ((x1, y1), (x0, y1)), ((x0, y1), (x0, y0))):
        quad((a, b, 0), (c, d, 0), (c, d, h), (a, b, h))
    with tempfile.TemporaryDirectory() as tmp:
        scene = os.path.join(tmp, "scene.obj")
        open(scene, "w").write("\n".join(lines) + "\n")
        subprocess.run([SEMGRASP, "render", "--object", scene, "--view", "35,90", "--resolution", "640", "--fov-x", "58",
                        "--fov-y", "45", "--noise", "kinect", "-o", os.path.join(OUT, "mug_on_table_view.png"),
                        "--depth-raw", os.path.join(OUT, "mug_on_table.png"), "--camera-out",
                        os.path.join(OUT, "mug_on_table.json")], check=True)


if __name__ == "__main__":
    main()
