#!/usr/bin/env python3
"""Writes the foundation examples in examples/ (scene format v1).

square_vault.json   the README's default example: a 17 x 17 grid of points on
                    [-1, 1]^2 with power weights w = (0.4 h)^2 (1 - x y / 2) (Liu et al. 2013:
                    the weights parameterise the thrust network), supported on
                    its boundary, loads = 3 x its plan cell areas. Passed
                    through `voussoir from-weights`, it gains its regular
                    triangulation, force densities (Hodge stars) and heights,
                    so `equilibrium`, `view` and the weight editing all apply.
circular_vault.json a hexagonal-ring triangulation of the unit disk,
                    supported on its rim, unit force densities, loads =
                    barycentric plan area (a TNA-style network, no weights)
Run from the repository root: python3 scripts/make-examples.py [VOUSSOIR]
where VOUSSOIR is the built executable (default build/bin/voussoir).
"""
import json
import math


def barycentric_loads(vertices, faces, density):
    loads = [0.0] * len(vertices)
    for face in faces:
        a, b, c = (vertices[i] for i in face)
        area = 0.5 * abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
        for i in face:
            loads[i] += density * area / 3.0
    return loads


def edges_of(faces):
    seen, edges = set(), []
    for face in faces:
        for k in range(len(face)):
            a, b = sorted((face[k], face[(k + 1) % len(face)]))
            if (a, b) not in seen:
                seen.add((a, b))
                edges.append((a, b))
    return edges


def square_vault_weights(n=16, density=3.0):
    """Grid points, power weights, boundary supports, loads = density x plan cell area."""
    vertices, weights, supports, loads = [], [], [], []
    h = 2.0 / n
    for y in range(n + 1):
        for x in range(n + 1):
            px, py = -1 + x * h, -1 + y * h
            vertices.append([px, py, 0.0])
            # Power circles of radius about 0.4 h; the xy term breaks the
            # co-circularity of the grid's squares, so the regular
            # triangulation is unique.
            weights.append((0.4 * h) ** 2 * (1 - 0.5 * px * py))
            on_x, on_y = x in (0, n), y in (0, n)
            if on_x or on_y:
                supports.append(y * (n + 1) + x)
            loads.append(density * h * h * (0.5 if on_x else 1.0) * (0.5 if on_y else 1.0))
    return vertices, weights, supports, loads


def circular_vault(rings=8, density=1.0):
    vertices, ring_start = [[0.0, 0.0, 0.0]], [0]
    for k in range(1, rings + 1):
        ring_start.append(len(vertices))
        for m in range(6 * k):
            angle = 2 * math.pi * m / (6 * k)
            vertices.append([k / rings * math.cos(angle), k / rings * math.sin(angle), 0.0])
    faces = []
    for k in range(1, rings + 1):
        inner_count = max(1, 6 * (k - 1))
        outer_count = 6 * k
        i = o = 0
        # Walk both rings by angle, emitting the triangle that advances the lagging one.
        while i < (inner_count if k > 1 else 0) or o < outer_count:
            inner = lambda j: ring_start[k - 1] + (j % inner_count) if k > 1 else 0
            outer = lambda j: ring_start[k] + (j % outer_count)
            if k == 1 or (o + 1) / outer_count <= (i + 1) / inner_count - 1e-12 or i >= inner_count:
                faces.append([inner(i), outer(o), outer(o + 1)])
                o += 1
            else:
                faces.append([inner(i), outer(o), inner(i + 1)])
                i += 1
    supports = list(range(ring_start[rings], len(vertices)))
    return vertices, faces, supports, density


def write(path, vertices, faces, supports, density, description):
    edges = edges_of(faces)
    scene = {
        "description": description,
        "vertices": vertices,
        "faces": faces,
        "supports": supports,
        "loads": barycentric_loads(vertices, faces, density),
        "force_densities": [1.0] * len(edges),
    }
    with open(path, "w") as f:
        json.dump(scene, f, indent=1)
        f.write("\n")
    print(f"wrote {path}: {len(vertices)} vertices, {len(faces)} faces, {len(edges)} edges")


if __name__ == "__main__":
    import subprocess
    import sys
    voussoir = sys.argv[1] if len(sys.argv) > 1 else "build/bin/voussoir"
    vertices, weights, supports, loads = square_vault_weights()
    with open("examples/square_vault.json", "w") as f:
        json.dump({
            "description": "Square vault, the default example: 17 x 17 grid on [-1,1]^2 with power weights "
                           "w = (0.4 h)^2 (1 - x y / 2) with h = 1/8, boundary supported, loads = 3 x plan cell area. Made by "
                           "scripts/make-examples.py through voussoir from-weights.",
            "vertices": vertices, "weights": weights, "supports": supports, "loads": loads}, f, indent=1)
        f.write("\n")
    subprocess.run([voussoir, "from-weights", "examples/square_vault.json", "-o", "examples/square_vault.json"],
                   check=True)
    write("examples/circular_vault.json", *circular_vault(),
          "Circular vault: hexagonal-ring triangulation of the unit disk, rim supported, q = 1, "
          "loads = 1 x barycentric plan area.")
