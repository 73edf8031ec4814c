#!/usr/bin/env python3
"""Writes the block-assembly test scenes of the viewer, renderer and export tests:

  tests/data/blocks_square_vault.json  examples/square_vault.json (solved by `voussoir from-weights`)
                                       with one block per face: the face extruded +-t/2 along z
  tests/data/blocks_barrel.json        a parabolic barrel vault z = h (1 - (x/L)^2) on a 6 x 3 quad
                                       grid, supported along x = +-L, one block per quad face

Stand-in data until `voussoir blocks` (Panozzo Sec. 6) writes real assemblies: each block is a
prism between a face lifted by +t/2 and lowered by -t/2 in z, so it is closed and its volume is
exactly t times the face's plan area, its centroid the mean of its six (or eight) corners.
Interfaces are the shared side quads, ordered counter-clockwise seen from block b (normal from a
into b). A block is a support block when one of its face's vertices is supported.

usage: scripts/make-block-test-scenes.py [REPO_ROOT]
"""
import json
import os
import sys


def plan_area(points):
    area = 0.0
    for k in range(len(points)):
        x0, y0 = points[k][:2]
        x1, y1 = points[(k + 1) % len(points)][:2]
        area += x0 * y1 - x1 * y0
    return 0.5 * area


def extrude_blocks(vertices, faces, supports, thickness, density):
    """Blocks of faces (counter-clockwise in plan) extruded +-thickness/2 along z."""
    n = len(vertices)
    half = 0.5 * thickness
    # Point i: vertex i lowered (intrados), point n + i: raised (extrados).
    points = [[x, y, z - half] for x, y, z in vertices] + [[x, y, z + half] for x, y, z in vertices]
    supported = set(supports)
    blocks = []
    side_of = {}  # directed plan edge (i, j) -> (block, side polygon as seen from outside that block)
    for b, face in enumerate(faces):
        top = [n + i for i in face]                  # counter-clockwise seen from above: outward up
        bottom = list(reversed(face))                # clockwise from above: outward down
        polygons = [top, bottom]
        for k in range(len(face)):
            i, j = face[k], face[(k + 1) % len(face)]
            side = [i, j, n + j, n + i]              # outward for a counter-clockwise face
            polygons.append(side)
            side_of[(i, j)] = (b, side)
        corners = face + [n + i for i in face]
        centroid = [sum(points[p][c] for p in corners) / len(corners) for c in range(3)]
        volume = thickness * plan_area([vertices[i] for i in face])
        blocks.append({"faces": polygons, "cells": [b], "support": any(i in supported for i in face),
                       "volume": volume, "mass": density * volume, "centroid": centroid})
    interfaces = []
    for (i, j), (a, side) in side_of.items():
        if (j, i) not in side_of:
            continue
        other, _ = side_of[(j, i)]
        if a < other:
            # `side` is outward from a, i.e. its normal points from a into `other`.
            interfaces.append({"a": a, "b": other, "polygon": side})
    interfaces.sort(key=lambda f: (f["a"], f["b"]))
    return {"points": points, "blocks": blocks, "interfaces": interfaces, "thickness": thickness,
            "density": density, "pattern": "quads"}


def barrel(nx=6, ny=3, span=2.0, depth=1.5, rise=0.8):
    vertices = []
    for j in range(ny + 1):
        for i in range(nx + 1):
            x = -span / 2 + span * i / nx
            y = -depth / 2 + depth * j / ny
            vertices.append([x, y, rise * (1 - (2 * x / span) ** 2)])
    faces = [[j * (nx + 1) + i, j * (nx + 1) + i + 1, (j + 1) * (nx + 1) + i + 1, (j + 1) * (nx + 1) + i]
             for j in range(ny) for i in range(nx)]
    supports = [j * (nx + 1) + i for j in range(ny + 1) for i in (0, nx)]
    return vertices, faces, supports


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    with open(os.path.join(root, "examples", "square_vault.json")) as f:
        vault = json.load(f)
    vault["description"] = ("Test scene: " + vault["description"] + " Blocks: every face extruded +-0.04 along z "
                            "(scripts/make-block-test-scenes.py).")
    vault["blocks"] = extrude_blocks(vault["vertices"], vault["faces"], vault["supports"], 0.08, 2.4)
    vertices, faces, supports = barrel()
    barrel_scene = {
        "description": "Test scene: parabolic barrel vault on a 6 x 3 quad grid, supported along x = +-1, one "
                       "block per face extruded +-0.06 along z (scripts/make-block-test-scenes.py).",
        "vertices": vertices, "faces": faces, "supports": supports,
        "blocks": extrude_blocks(vertices, faces, supports, 0.12, 2.4)}
    for name, scene in (("blocks_square_vault.json", vault), ("blocks_barrel.json", barrel_scene)):
        path = os.path.join(root, "tests", "data", name)
        with open(path, "w") as f:
            json.dump(scene, f, separators=(",", ":"))
            f.write("\n")
        print("wrote", path, len(scene["blocks"]["blocks"]), "blocks")


if __name__ == "__main__":
    main()
