#!/usr/bin/env python3
"""Writes the foundation examples in examples/ (scene format v1).

square_vault.json   a 17 x 17 triangulated grid on [-1, 1]^2, supported on its
                    boundary, unit force densities, loads = density x
                    barycentric plan area (the README's default example)
circular_vault.json a hexagonal-ring triangulation of the unit disk,
                    supported on its rim, unit force densities, same loads
Run from the repository root: python3 scripts/make-examples.py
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


def square_vault(n=16, density=1.0):
    vertices, faces, supports = [], [], []
    for y in range(n + 1):
        for x in range(n + 1):
            vertices.append([-1 + 2 * x / n, -1 + 2 * y / n, 0.0])
            if x in (0, n) or y in (0, n):
                supports.append(y * (n + 1) + x)
    for y in range(n):
        for x in range(n):
            a = y * (n + 1) + x
            b, c, d = a + 1, a + n + 2, a + n + 1
            # Diagonals alternate with the quadrant so the pattern is symmetric.
            if (x < n // 2) == (y < n // 2):
                faces += [[a, b, c], [a, c, d]]
            else:
                faces += [[a, b, d], [b, c, d]]
    return vertices, faces, supports, density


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
    write("examples/square_vault.json", *square_vault(),
          "Square vault: 17 x 17 triangulated grid on [-1,1]^2, boundary supported, q = 1, "
          "loads = 1 x barycentric plan area. Solve: voussoir equilibrium examples/square_vault.json -o out.json")
    write("examples/circular_vault.json", *circular_vault(),
          "Circular vault: hexagonal-ring triangulation of the unit disk, rim supported, q = 1, "
          "loads = 1 x barycentric plan area.")
