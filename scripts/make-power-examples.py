#!/usr/bin/env python3
"""Writes the power-diagram example scenes in examples/power/ (docs/power-diagrams.md).

Each scene has plan vertices (z = support height), power weights, supports and loads, and where
needed "boundary" polylines; run them with `voussoir from-weights IN.json -o OUT.json`.
Deterministic (fixed seed): rerunning reproduces the committed files.
"""
import json
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "examples", "power")


def square_grid(n, jitter, rng, keep=lambda x, y: True):
    """(n+1)^2 grid on [0,1]^2, interior points jittered; returns vertices, boundary loop (CCW)."""
    index = {}
    vertices = []
    h = 1.0 / n
    for j in range(n + 1):
        for i in range(n + 1):
            interior = 0 < i < n and 0 < j < n
            x, y = i * h, j * h
            if interior:
                x += rng.uniform(-jitter, jitter) * h
                y += rng.uniform(-jitter, jitter) * h
            if not keep(x, y) and interior:
                continue
            index[(i, j)] = len(vertices)
            vertices.append([x, y, 0.0])
    loop = [index[(i, 0)] for i in range(n)] + [index[(n, j)] for j in range(n)] + \
           [index[(i, n)] for i in range(n, 0, -1)] + [index[(0, j)] for j in range(n, 0, -1)]
    return vertices, loop


def write(name, scene):
    path = os.path.join(OUT, name)
    with open(path, "w") as f:
        json.dump(scene, f, indent=None, separators=(",", ":"))
        f.write("\n")
    print("wrote", os.path.relpath(path))


def convex_vault(rng):
    vertices, loop = square_grid(12, 0.25, rng)
    weights = [0.002 * rng.uniform(-1, 1) if k not in loop else 0.0 for k in range(len(vertices))]
    return {"vertices": vertices, "weights": weights, "supports": loop,
            "loads": [1.0 / len(vertices)] * len(vertices)}


def vault_with_supported_hole(rng):
    center, radius, hole_count = (0.5, 0.5), 0.18, 16
    vertices, loop = square_grid(14, 0.25, rng,
                                 keep=lambda x, y: math.hypot(x - center[0], y - center[1]) > radius + 0.04)
    hole = []
    for k in range(hole_count):
        t = 2 * math.pi * k / hole_count
        hole.append(len(vertices))
        vertices.append([center[0] + radius * math.cos(t), center[1] + radius * math.sin(t), 0.1])
    weights = [0.0] * len(vertices)
    for k in range(len(vertices)):
        if k not in loop and k not in hole:
            weights[k] = 0.002 * rng.uniform(-1, 1)
    return {"vertices": vertices, "weights": weights, "supports": loop + hole,
            "loads": [1.0 / len(vertices)] * len(vertices),
            "boundary": {"outer": loop, "holes": [hole]}}


def vault_with_unsupported_concave_segment(rng):
    """Unit square whose top side is replaced by an arc bending into the domain.

    The arc lies on a circle through the top corners with its centre c above the square: with
    weights 0 on the arc, c = (a, b) is the segment's power-diagram vertex (the lifted points lie on
    the plane z = a x + b y + h). The arc's inner vertices are unsupported; the corners support it.
    """
    n, sag = 12, 0.22
    # Circle through (0, 1), (1, 1) and (0.5, 1 - sag).
    cy = 1 - sag + (0.25 + sag * sag) / (2 * sag)
    r = cy - (1 - sag)
    h = 1.0 / n
    vertices, outer, weights, supported = [], [], [], []

    def add(x, y, w=0.0, support=False):
        vertices.append([x, y, 0.0])
        weights.append(w)
        if support:
            supported.append(len(vertices) - 1)
        return len(vertices) - 1

    bottom = [add(i * h, 0.0, support=True) for i in range(n + 1)]
    right = [add(1.0, j * h, support=True) for j in range(1, n)]
    top_right = add(1.0, 1.0, support=True)
    arc = []
    for i in range(n - 1, 0, -1):
        x = i * h
        arc.append(add(x, cy - math.sqrt(r * r - (x - 0.5) ** 2)))
    top_left = add(0.0, 1.0, support=True)
    left = [add(0.0, j * h, support=True) for j in range(n - 1, 0, -1)]
    outer = bottom + right + [top_right] + arc + [top_left] + left
    for j in range(1, n):
        for i in range(1, n):
            x = (i + rng.uniform(-0.25, 0.25)) * h
            y = (j + rng.uniform(-0.25, 0.25)) * h
            if y < cy - math.sqrt(r * r - (x - 0.5) ** 2) - 0.5 * h:
                add(x, y, 0.002 * rng.uniform(-1, 1))
    return {"vertices": vertices, "weights": weights, "supports": supported,
            "loads": [1.0 / len(vertices)] * len(vertices),
            "boundary": {"outer": outer, "holes": []},
            "segments": [{"vertices": [top_right] + arc + [top_left], "a": 0.5, "b": cy,
                          "h": -0.5 * (0.25 + cy * cy - r * r) + 0.0}]}


def vault_with_hidden_vertices(rng):
    scene = convex_vault(rng)
    interior = [k for k in range(len(scene["vertices"])) if k not in scene["supports"]]
    for k in rng.sample(interior, 6):
        scene["weights"][k] = -0.02  # far below the neighbours' lifted plane: empty power cell
    return scene


def main():
    os.makedirs(OUT, exist_ok=True)
    write("convex_vault.json", convex_vault(random.Random(1)))
    write("vault_supported_hole.json", vault_with_supported_hole(random.Random(2)))
    write("vault_unsupported_concave_segment.json", vault_with_unsupported_concave_segment(random.Random(3)))
    write("vault_hidden_vertices.json", vault_with_hidden_vertices(random.Random(4)))


if __name__ == "__main__":
    main()
