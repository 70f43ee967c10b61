#!/usr/bin/env python3
"""Expected counts for tests/io/test_cityjson.cpp, derived from the JSON independently of the
C++ reader (same rules, written again): python3 count_expected.py FILE[@LOD] ...

Rules: the highest LoD per CityObject among its surface geometries (or exactly LOD); vertices
with equal coordinates map to the first; per ring, repeated consecutive and closing vertices are
removed; a ring with < 3 distinct vertices or an exactly zero Newell vector (rationals) is
dropped, a dropped exterior drops the surface. Diagnostics: one per dropped ring, one per kept
ring with repeats removed, one per kept ring visiting a vertex twice, one per non-surface
geometry, one per object without the asked LoD, one for "appearance", one for a missing
transform (version >= 1.1), one for merged vertices, one per Solid shell whose kept rings have
the wrong orientation (signed volume, relative to the shell's first vertex, times the sign of the
scale product: negative for an exterior shell, positive for an interior one), and one per
MultiSurface / CompositeSurface geometry whose kept rings are closed by their vertex indices
(every directed edge once, its reverse once) with a negative signed volume."""
import collections
import json
import sys
from fractions import Fraction as F

LEVELS = {"Solid": 4, "CompositeSolid": 5, "MultiSolid": 5, "MultiSurface": 3, "CompositeSurface": 3}


def zero_vector_area(pts):
    n = [F(0)] * 3
    for i, a in enumerate(pts):
        b = pts[(i + 1) % len(pts)]
        n[0] += (a[1] - b[1]) * (a[2] + b[2])
        n[1] += (a[2] - b[2]) * (a[0] + b[0])
        n[2] += (a[0] - b[0]) * (a[1] + b[1])
    return all(x == 0 for x in n)


def surfaces_of(g):
    """(rings, semantic index or None, shell key) per surface; values sit two levels above the
    rings; the shell key is the index path above the surface (None for a MultiSurface)."""
    sem = g.get("semantics")
    vals = sem.get("values") if sem else None
    solid = g["type"] in ("Solid", "CompositeSolid", "MultiSolid")

    def walk(node, v, depth, at):
        if depth == 2:
            yield node, v, tuple(at[:-1]) if solid else None
            return
        for i, c in enumerate(node):
            yield from walk(c, None if v is None else v[i], depth - 1, at + [i])

    yield from walk(g["boundaries"], vals, LEVELS[g["type"]], [])


def closed_by_indices(rings):
    edges = collections.Counter((r[k], r[(k + 1) % len(r)]) for r in rings for k in range(len(r)))
    return bool(edges) and all(n == 1 and edges[(b, a)] == 1 for (a, b), n in edges.items())


def signed_volume(rings, P):
    """6 × the signed volume of the rings' fans, relative to the first vertex (exact)."""
    o = P[rings[0][0]]
    vol = F(0)
    for r in rings:
        q = [tuple(P[i][k] - o[k] for k in range(3)) for i in r]
        for t in range(1, len(q) - 1):
            a, b, c = q[0], q[t], q[t + 1]
            vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                    + a[2] * (b[0] * c[1] - b[1] * c[0]))
    return vol


def clean(ring, canon, P, res, diag):
    c = [canon[i] for i in ring]
    out = []
    for x in c:
        if not out or out[-1] != x:
            out.append(x)
    while len(out) > 1 and out[0] == out[-1]:
        out.pop()
    if len(set(out)) < 3:
        diag["ring_lt3"] += 1
        return None
    if zero_vector_area([P[i] for i in out]):
        diag["ring_zero_area"] += 1
        return None
    if len(out) < len(c):
        diag["ring_repeats_removed"] += 1
    if len(set(out)) < len(out):
        diag["ring_touches_itself"] += 1
    return out


def analyse(fn, lod=None):
    d = json.load(open(fn))
    V = d["vertices"]
    first, canon = {}, []
    for i, v in enumerate(V):
        canon.append(first.setdefault(tuple(v), i))
    dup = sum(1 for i, c in enumerate(canon) if c != i)
    P = [tuple(F(c) for c in v) for v in V]
    sc = d.get("transform", {}).get("scale", [1, 1, 1])
    scale_sign = -1 if sum(x < 0 for x in sc) % 2 else 1
    res, sem, diag = collections.Counter(), collections.Counter(), collections.Counter()
    objverts = {}
    for oid, o in d["CityObjects"].items():
        geoms = o.get("geometry", [])
        surf = [g for g in geoms if g["type"] in LEVELS]
        diag["nonsurface_geometry"] += len(geoms) - len(surf)
        if not surf:
            continue
        want = max(float(g["lod"]) for g in surf) if lod is None else float(lod)
        sel = [g for g in surf if float(g["lod"]) == want]
        if not sel:
            diag["no_lod"] += 1
        for g in sel:
            labels = g["semantics"]["surfaces"] if g.get("semantics") else None
            shells = collections.OrderedDict()
            for rings, sv, key in surfaces_of(g):
                kept = []
                for ri, r in enumerate(rings):
                    out = clean(r, canon, P, res, diag)
                    if out is None and ri == 0:
                        break
                    if out is not None:
                        kept.append(out)
                if not kept:
                    continue
                res["surfaces"] += 1
                res["holes"] += len(kept) - 1
                res["surfaces_with_holes"] += len(kept) > 1
                res["vertex_refs"] += sum(len(r) for r in kept)
                objverts.setdefault(oid, set()).update(x for r in kept for x in r)
                sem[labels[sv]["type"] if sv is not None else ""] += 1
                shells.setdefault(key, []).extend(kept)
            for key, rings in shells.items():
                if key is None and not closed_by_indices(rings):
                    continue
                v = signed_volume(rings, P) * scale_sign
                if ((key is None or key[-1] == 0) and v < 0) or (key is not None and key[-1] > 0 and v > 0):
                    diag["shell_reversed"] += 1
    diag["appearance"] += "appearance" in d
    diag["no_transform"] += "transform" not in d and not d["version"].startswith("1.0")
    diag["merged"] += dup > 0
    res["objects"] = len(d["CityObjects"])
    res["objects_with_surfaces"] = len(objverts)
    res["mesh_vertices"] = sum(len(v) for v in objverts.values())
    res["one_mesh_vertices"] = len(set().union(*objverts.values())) if objverts else 0
    res["diagnostics"] = sum(diag.values())
    types = collections.Counter(o["type"] for o in d["CityObjects"].values())
    return dict(types), dict(res), dict(sem), {k: v for k, v in diag.items() if v}


if __name__ == "__main__":
    for arg in sys.argv[1:]:
        fn, _, lod = arg.partition("@")
        print("==", fn, lod or "(highest)")
        for part in analyse(fn, lod or None):
            print("  ", part)
