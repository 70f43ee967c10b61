#!/usr/bin/env python3
"""Write the ray tracer's bundled scenes (issue 13, data/scenes/README.md):

    python3 scripts/make_trace_scenes.py [DATA_DIR]

gallery.json   the algebraic surfaces: sphere, cylinder and cone (with bounds), a tilted torus,
               Steiner's Roman surface, a user polynomial of degree 6 (a "tooth"), on a ground plane
glass.json     a glass slab (r = 1.5, kp 0.9) and a glass sphere over a checker floor
water.json     a pool: a water surface (r = 1.33, kp 0.85) over a tiled floor and walls
mirrors.json   two facing mirrors (mirror 0.9) and objects between them
Each has a sun, a point light and a camera, and stays under 2,000 faces once its surfaces are
tessellated ("tessellation" keeps the marching-tetrahedra grids coarse: the tracer intersects the
polynomials themselves, the tessellations only feed view / render / shadows).
"""
import json
import os
import sys


def box(name, lo, hi, material):
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    v = [[x0, y0, z0], [x1, y0, z0], [x1, y1, z0], [x0, y1, z0],
         [x0, y0, z1], [x1, y0, z1], [x1, y1, z1], [x0, y1, z1]]
    # bottom, top, -y, +x, +y, -x; counter-clockwise seen from outside
    f = [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]]
    return {"name": name, "vertices": v, "faces": f, "closed": True, "material": material}


def quad(name, corners, material):
    return {"name": name, "vertices": corners, "faces": [[0, 1, 2, 3]], "material": material}


def plane(name, x0, y0, x1, y1, z, material):
    return quad(name, [[x0, y0, z], [x1, y0, z], [x1, y1, z], [x0, y1, z]], material)


def checker(scale, a, b):
    return {"source": "checker", "mapping": "planar", "scale": [scale, scale], "color_a": a, "color_b": b}


def lights(sun_az, sun_alt, point):
    return [{"type": "sun", "azimuth_deg": sun_az, "altitude_deg": sun_alt, "name": "sun"},
            {"type": "point", "position": point, "intensity": 0.6, "name": "lamp"}]


def camera(eye, target, w=480, h=360, fov=45):
    return {"type": "perspective", "eye": eye, "target": target, "up": [0, 0, 1], "fov_deg": fov,
            "width": w, "height": h}


def gallery():
    return {
        "version": 1,
        "comment": "The algebraic gallery (issue 13): sphere, bounded cylinder and cone, a tilted torus, "
                   "Steiner's Roman surface and a degree-6 'tooth' x^6 + y^6 + z^6 - (x^2 + y^2 + z^2) - 0.05 "
                   "on a ground plane; made by scripts/make_trace_scenes.py.",
        "materials": {
            "ground": {"kt": 0.25, "kr": 0.6, "color": [0.55, 0.6, 0.5]},
            "red": {"kt": 0.15, "kr": 0.7, "kz": 0.4, "m": 40, "color": [0.8, 0.25, 0.2]},
            "blue": {"kt": 0.15, "kr": 0.7, "kz": 0.4, "m": 40, "color": [0.25, 0.4, 0.8]},
            "gold": {"kt": 0.15, "kr": 0.6, "kz": 0.6, "m": 80, "color": [0.85, 0.7, 0.3], "mirror": 0.3},
            "ivory": {"kt": 0.2, "kr": 0.7, "kz": 0.3, "m": 20, "color": [0.9, 0.88, 0.8]},
        },
        "meshes": [plane("ground", -6, -4.5, 6, 4.5, -1.2, "ground")],
        "surfaces": [
            {"name": "sphere", "type": "sphere", "centre": [-3.2, -2, -0.4], "radius": 0.8, "material": "red",
             "tessellation": 12},
            {"name": "cylinder", "type": "cylinder", "centre": [-3.2, 1.5, 0], "axis": [0, 0, 1], "radius": 0.6,
             "bound": {"box": [[-3.9, 0.8, -1.2], [-2.5, 2.2, 0.6]]}, "material": "blue", "tessellation": 4},
            {"name": "cone", "type": "cone", "apex": [3.2, -2, 0.8], "axis": [0, 0, 1], "half_angle_deg": 25,
             "bound": {"box": [[2.2, -3, -1.2], [4.2, -1, 0.8]]}, "material": "gold", "tessellation": 5},
            {"name": "torus", "type": "torus", "centre": [3.2, 1.8, -0.45], "axis": [0.5, 0, 1],
             "major_radius": 0.8, "minor_radius": 0.3, "material": "red", "tessellation": 16},
            {"name": "steiner", "type": "steiner", "centre": [0, -2.8, -0.3], "scale": 1.8, "material": "ivory",
             "tessellation": 5},
            {"name": "tooth", "type": "polynomial",
             "comment": "degree 6: x^6 + y^6 + z^6 - x^2 - y^2 - z^2 - 0.05, a rounded cube with cusps toward its corners",
             "terms": [[6, 0, 0, 1], [0, 6, 0, 1], [0, 0, 6, 1], [2, 0, 0, -1], [0, 2, 0, -1], [0, 0, 2, -1],
                       [0, 0, 0, -0.05]],
             "bound": {"box": [[-1.1, -1.1, -1.1], [1.1, 1.1, 1.1]]}, "material": "ivory", "tessellation": 4},
        ],
        "lights": lights(150, 45, [2, -5, 5]),
        "camera": camera([0, -10.5, 5], [0, 0, -0.4]),
    }


def glass():
    return {
        "version": 1,
        "comment": "A glass slab (r = 1.5, kp 0.9) and a glass sphere over a checker floor; made by "
                   "scripts/make_trace_scenes.py.",
        "materials": {
            "floor": {"kt": 0.25, "kr": 0.65, "textures": [checker(1, [0.9, 0.9, 0.85], [0.15, 0.15, 0.2])]},
            "glass": {"kt": 0.02, "kr": 0.05, "kz": 0.8, "m": 150, "kp": 0.9, "refractive_index": 1.5,
                      "k_psi": "fresnel", "color": [0.85, 0.95, 0.9]},
        },
        "meshes": [plane("floor", -5, -4, 5, 5, 0, "floor"),
                   # 2 cm above the floor: a glass face coincident with the floor would leave the
                   # order of the two hits to rounding (docs/trace.md, "Coincident faces").
                   box("slab", [-3, -0.2, 0.02], [-0.5, 0.2, 2], "glass")],
        "surfaces": [{"name": "glass sphere", "type": "sphere", "centre": [1.8, 0.5, 1.0], "radius": 1.0,
                      "material": "glass", "tessellation": 16}],
        "lights": lights(160, 50, [0, -4, 4]),
        "camera": camera([0.5, -8, 3.5], [0, 0.5, 0.8]),
    }


def water():
    # Pool [-3, 3] x [-2, 2], floor at z = -1.2, water surface at z = -0.2, rim at z = 0.
    tiles = {"kt": 0.25, "kr": 0.65, "textures": [checker(2, [0.85, 0.92, 0.95], [0.2, 0.45, 0.6])]}
    x0, x1, y0, y1, zf, zw = -3, 3, -2, 2, -1.2, -0.2
    walls = [  # inward-facing (seen from inside the pool)
        quad("wall south", [[x0, y0, zf], [x1, y0, zf], [x1, y0, 0], [x0, y0, 0]], "tiles"),
        quad("wall east", [[x1, y0, zf], [x1, y1, zf], [x1, y1, 0], [x1, y0, 0]], "tiles"),
        quad("wall north", [[x1, y1, zf], [x0, y1, zf], [x0, y1, 0], [x1, y1, 0]], "tiles"),
        quad("wall west", [[x0, y1, zf], [x0, y0, zf], [x0, y0, 0], [x0, y1, 0]], "tiles"),
    ]
    # Reverse the walls so that their fronts face the pool's inside.
    for w in walls:
        w["faces"] = [list(reversed(w["faces"][0]))]
    deck = {"name": "deck", "vertices": [[-5, -4, 0], [5, -4, 0], [5, 4, 0], [-5, 4, 0],
                                          [x0, y0, 0], [x1, y0, 0], [x1, y1, 0], [x0, y1, 0]],
            "faces": [[0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]], "material": "stone"}
    return {
        "version": 1,
        "comment": "A pool: a water surface (r = 1.33, kp 0.85) over a tiled floor and walls, a deck around it and "
                   "a ball on the floor; made by scripts/make_trace_scenes.py.",
        "materials": {
            "tiles": tiles,
            "stone": {"kt": 0.25, "kr": 0.6, "color": [0.75, 0.72, 0.65]},
            "water": {"kt": 0.02, "kr": 0.05, "kz": 0.7, "m": 120, "kp": 0.85, "refractive_index": 1.33,
                      "k_psi": "fresnel", "color": [0.7, 0.85, 0.95], "two_sided": True},
            "ball": {"kt": 0.15, "kr": 0.7, "kz": 0.4, "m": 40, "color": [0.9, 0.5, 0.1]},
        },
        "meshes": [plane("pool floor", x0, y0, x1, y1, zf, "tiles")] + walls + [
            deck, plane("water", x0, y0, x1, y1, zw, "water")],
        "surfaces": [{"name": "ball", "type": "sphere", "centre": [1, 0.5, -0.8], "radius": 0.4,
                      "material": "ball", "tessellation": 12}],
        "lights": lights(140, 55, [-2, -3, 3]),
        "camera": camera([0, -7, 4], [0, 0, -0.8]),
    }


def mirrors():
    mirror = {"kt": 0.02, "kr": 0.05, "kz": 0.5, "m": 150, "mirror": 0.9, "color": [0.9, 0.92, 0.95]}
    return {
        "version": 1,
        "comment": "Two facing mirrors (mirror 0.9) with a box, a torus and a sphere between them: the ray tree's "
                   "reflections repeat them; made by scripts/make_trace_scenes.py.",
        "materials": {
            "floor": {"kt": 0.25, "kr": 0.6, "textures": [checker(1, [0.8, 0.8, 0.8], [0.3, 0.3, 0.3])]},
            "mirror": mirror,
            "green": {"kt": 0.15, "kr": 0.7, "kz": 0.3, "m": 30, "color": [0.3, 0.7, 0.35]},
            "red": {"kt": 0.15, "kr": 0.7, "kz": 0.4, "m": 40, "color": [0.8, 0.25, 0.2]},
        },
        "meshes": [
            plane("floor", -4, -3, 4, 3, 0, "floor"),
            # Mirrors at x = -3 (facing +x) and x = 3 (facing -x), on the floor.
            quad("mirror west", [[-3, -2, 0], [-3, 2, 0], [-3, 2, 2.5], [-3, -2, 2.5]], "mirror"),
            quad("mirror east", [[3, 2, 0], [3, -2, 0], [3, -2, 2.5], [3, 2, 2.5]], "mirror"),
            box("box", [-1.5, -0.5, 0], [-0.5, 0.5, 1], "green"),
        ],
        "surfaces": [
            {"name": "torus", "type": "torus", "centre": [1, 0, 0.35], "axis": [0, 0, 1], "major_radius": 0.6,
             "minor_radius": 0.25, "material": "red", "tessellation": 16},
            {"name": "sphere", "type": "sphere", "centre": [1, 0, 1.0], "radius": 0.35, "material": "green",
             "tessellation": 12},
        ],
        "lights": lights(200, 50, [0, -2.5, 3]),
        # From beside the west mirror toward the east one: the reflections of reflections show.
        "camera": camera([-2.4, -4.6, 1.7], [2.6, 0.6, 1.0]),
    }


def main():
    data = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "data")
    for name, scene in [("gallery", gallery()), ("glass", glass()), ("water", water()), ("mirrors", mirrors())]:
        with open(os.path.join(data, "scenes", name + ".json"), "w") as f:
            json.dump(scene, f, indent=1)
            f.write("\n")


if __name__ == "__main__":
    main()
