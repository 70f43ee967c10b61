#!/usr/bin/env python3
"""Write a box city as ONE OBJ mesh (the shape of converted city models: one file, one object).

    bench/city_obj.py N [--seed S] [--shared] > city.obj
    bench/city_obj.py N [--seed S] --meshes > city.json   # the same boxes, one mesh each (a scene file)

A ground quad (the first face, normal +z) and N boxes without bottoms (roof + 4 walls, outward
normals), sizes 4..20, heights 3..40, spread over 30·sqrt(N) × 30·sqrt(N), every coordinate a
multiple of 1/64 (exact in binary) — the distribution of core/generate.h's generate_city, drawn
from Python's generator (so not the same boxes). Each box has its own 8 vertices unless --shared,
which writes each distinct point once (boxes that touch at a corner then share an index).
"""
import argparse
import math
import random
import sys


def grid(v):
    return round(v * 64.0) / 64.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("n", type=int)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--shared", action="store_true", help="one index per distinct point")
    ap.add_argument("--meshes", action="store_true", help="a scene file with one mesh per box instead")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    extent = 30.0 * math.sqrt(max(a.n, 1))
    verts, index, faces = [], {}, []

    def vid(p):
        if a.shared and p in index:
            return index[p]
        verts.append(p)
        index.setdefault(p, len(verts))
        return len(verts)  # OBJ indices are 1-based

    g = grid(extent + 70)
    faces.append([vid(p) for p in [(-50, -50, 0), (g, -50, 0), (g, g, 0), (-50, g, 0)]])
    for _ in range(a.n):
        x, y = grid(rng.uniform(0, extent)), grid(rng.uniform(0, extent))
        w, d, h = grid(rng.uniform(4, 20)), grid(rng.uniform(4, 20)), grid(rng.uniform(3, 40))
        x1, y1 = x + w, y + d
        c = [(x, y, 0), (x1, y, 0), (x1, y1, 0), (x, y1, 0), (x, y, h), (x1, y, h), (x1, y1, h), (x, y1, h)]
        v = [vid(p) for p in c]
        for f in ([4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]):
            faces.append([v[k] for k in f])
    out = sys.stdout
    if a.meshes:
        import json
        meshes = []
        for k, f in enumerate(faces):
            first = 0 if k == 0 else 1 + 5 * ((k - 1) // 5)  # the ground, then 5 faces per box
            if k != first:
                continue
            group = faces[first:first + (1 if k == 0 else 5)]
            ids = sorted({v for g in group for v in g})
            local = {v: i for i, v in enumerate(ids)}
            meshes.append({"name": "ground" if k == 0 else f"b{(k - 1) // 5}",
                           "vertices": [list(verts[v - 1]) for v in ids],
                           "faces": [[local[v] for v in g] for g in group]})
        json.dump({"version": 1, "meshes": meshes}, out)
        out.write("\n")
        return
    out.write(f"# box city, {a.n} boxes, seed {a.seed}, one mesh\no city\n")
    for p in verts:
        out.write("v %r %r %r\n" % p)
    for f in faces:
        out.write("f " + " ".join(map(str, f)) + "\n")


if __name__ == "__main__":
    main()
