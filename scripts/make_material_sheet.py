#!/usr/bin/env python3
"""Write the material sheet (data/scenes/material_sheet.json) and its sphere (data/meshes/sphere.obj).

    python3 scripts/make_material_sheet.py [DATA_DIR]

The sheet shows every lighting model and texture of the raster back end side by side (docs/render.md):
row 1 the models (ambient only, diffuse, Phong m = 10, Phong m = 100 with Fresnel k(psi),
Torrance-Sparrow rough 0.15 and 0.4), row 2 the textures (image, checker, bricks with bumps, wood,
marble), row 3 glass, a bump-mapped noise sphere, a mirror-like Schlick sphere, a box casting a shadow;
a ground with a checker texture; a sun and a point light. Render it with each shading method:
    sciagraph render data/scenes/material_sheet.json --shading flat|gouraud|phong -o out
The sphere: a UV sphere of radius 1, 32 x 16 segments as triangles, with spherical texture
coordinates (vt) so that image textures map without a mapping rule.
"""
import json
import math
import os
import sys


def sphere_obj(path, nu=32, nv=16):
    lines = ["# UV sphere, radius 1, %d x %d, made by scripts/make_material_sheet.py" % (nu, nv)]
    idx = {}
    verts, uvs = [], []
    for iv in range(nv + 1):
        for iu in range(nu + 1):
            th = math.pi * iv / nv
            ph = 2 * math.pi * iu / nu
            x, y, z = math.sin(th) * math.cos(ph), math.sin(th) * math.sin(ph), math.cos(th)
            idx[(iu, iv)] = len(verts) + 1
            verts.append((x, y, z))
            uvs.append((iu / nu, 1 - iv / nv))
    for v in verts:
        lines.append("v %.9f %.9f %.9f" % v)
    for t in uvs:
        lines.append("vt %.6f %.6f" % t)

    def c(iu, iv):
        k = idx[(iu, iv)]
        return "%d/%d" % (k, k)

    for iv in range(nv):
        for iu in range(nu):
            # counter-clockwise seen from outside: (iu, iv) -> (iu, iv+1) -> (iu+1, iv+1) -> (iu+1, iv)
            if iv == 0:
                lines.append("f %s %s %s" % (c(iu, 0), c(iu, 1), c(iu + 1, 1)))
            elif iv == nv - 1:
                lines.append("f %s %s %s" % (c(iu, iv), c(iu, iv + 1), c(iu + 1, iv)))
            else:  # two triangles: a quad with rounded coordinates is not exactly planar
                lines.append("f %s %s %s" % (c(iu, iv), c(iu, iv + 1), c(iu + 1, iv + 1)))
                lines.append("f %s %s %s" % (c(iu, iv), c(iu + 1, iv + 1), c(iu + 1, iv)))
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    data = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "data")
    sphere_obj(os.path.join(data, "meshes", "sphere.obj"))
    base = {"kt": 0.15, "kr": 0.7, "color": [0.75, 0.3, 0.2]}
    M = lambda **kw: dict(base, **kw)
    materials = {
        "ambient only": M(kr=0.0, kt=0.6),
        "diffuse": M(),
        "phong m10": M(kz=0.5, m=10),
        "phong m100 fresnel": M(kz=0.8, m=100, k_psi="fresnel", refractive_index=1.5),
        "torrance-sparrow 0.15": M(kz=0.6, specular="torrance-sparrow", roughness=0.15, refractive_index=1.5),
        "torrance-sparrow 0.4": M(kz=0.6, specular="torrance-sparrow", roughness=0.4, refractive_index=1.5),
        "image": M(color=[1, 1, 1], kz=0.2, m=20,
                   textures=[{"target": "color", "source": "../textures/bricks_color.png", "mapping": "uv",
                              "scale": [4, 2]}]),
        "checker": M(color=[1, 1, 1], textures=[{"target": "color", "source": "checker", "mapping": "uv",
                                                  "scale": [8, 4], "color_a": [0.9, 0.9, 0.85],
                                                  "color_b": [0.1, 0.15, 0.4]}]),
        "bricks bump": M(color=[1, 1, 1], textures=[
            {"target": "color", "source": "bricks", "mapping": "uv", "scale": [6, 6],
             "color_a": [0.62, 0.25, 0.16], "color_b": [0.8, 0.78, 0.72]},
            {"target": "bump", "source": "bricks", "mapping": "uv", "scale": [6, 6], "strength": 0.02}]),
        "wood": M(color=[1, 1, 1], kz=0.3, m=30, textures=[
            {"target": "color", "source": "wood", "mapping": "solid", "scale": [3, 3],
             "color_a": [0.75, 0.52, 0.3], "color_b": [0.45, 0.27, 0.12]}]),
        "marble": M(color=[1, 1, 1], kz=0.4, m=60, textures=[
            {"target": "color", "source": "marble", "mapping": "solid", "scale": [2, 2],
             "color_a": [0.93, 0.93, 0.9], "color_b": [0.25, 0.27, 0.3]}]),
        "glass": {"kt": 0.05, "kr": 0.1, "kz": 0.9, "m": 150, "kp": 0.7, "refractive_index": 1.5,
                  "k_psi": "schlick", "color": [0.7, 0.85, 0.9]},
        "noise bump": M(color=[0.3, 0.55, 0.35], kz=0.3, m=20, textures=[
            {"target": "bump", "source": "noise", "mapping": "solid", "scale": [6, 6], "strength": 0.05}]),
        "schlick metal": M(color=[0.9, 0.75, 0.4], kr=0.3, kz=0.9, m=200, k_psi="schlick",
                           refractive_index=3.0, specular_color=[0.95, 0.8, 0.5]),
        "ground": {"kt": 0.25, "kr": 0.6, "color": [1, 1, 1],
                   "textures": [{"target": "color", "source": "checker", "mapping": "planar", "scale": [0.5, 0.5],
                                 "color_a": [0.8, 0.8, 0.78], "color_b": [0.55, 0.55, 0.52]}]},
        "stone": {"kt": 0.2, "kr": 0.7, "color": [0.82, 0.78, 0.7]},
    }
    rows = [["ambient only", "diffuse", "phong m10", "phong m100 fresnel", "torrance-sparrow 0.15",
             "torrance-sparrow 0.4"],
            ["image", "checker", "bricks bump", "wood", "marble"],
            ["glass", "noise bump", "schlick metal"]]
    meshes = [{"name": "ground", "material": "ground",
               "vertices": [[-2, -2, 0], [14, -2, 0], [14, 9, 0], [-2, 9, 0]], "faces": [[0, 1, 2, 3]]}]
    for r, row in enumerate(rows):
        for k, name in enumerate(row):
            x, y = 1 + 2.4 * k, 1 + 3 * (2 - r)
            meshes.append({"name": name, "file": "../meshes/sphere.obj", "material": name,
                           "transform": {"scale": 0.9, "translate": [x, y, 1.0]}})
    meshes.append({"name": "block", "material": "stone",
                   "file": "../meshes/cube.obj", "transform": {"scale": 1.2, "translate": [10.5, 1.0, 0.0]}})
    scene = {
        "version": 1,
        "comment": "The material sheet (scripts/make_material_sheet.py): row 1 the lighting models, row 2 the "
                   "textures, row 3 glass, bumps and a Schlick metal; render with --shading flat, gouraud, phong.",
        "materials": materials,
        "meshes": meshes,
        "shading": {"ambient": 1.0, "d0": 2.0},
        "lights": [{"type": "sun", "azimuth_deg": 150, "altitude_deg": 40, "name": "sun"},
                   {"type": "point", "position": [6, -4, 6], "intensity": 4, "name": "lamp"}],
        "camera": {"type": "perspective", "eye": [6, -8.5, 6.5], "target": [6, 4.2, 0.6], "up": [0, 0, 1],
                   "fov_deg": 38, "width": 1200, "height": 700},
    }
    with open(os.path.join(data, "scenes", "material_sheet.json"), "w") as f:
        json.dump(scene, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
