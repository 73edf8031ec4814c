#!/usr/bin/env python3
"""Writes a small weighted-grid vault scene for the viewer tests and benchmarks.

An n x n grid on [-1, 1]^2, supported on its boundary, with power weights
w = h^2 (0.16 - 0.12 x y): the stress potential |p|^2 - w is strictly convex
with a positive xy term, so the regular triangulation splits every grid cell
along its (x1, y0)-(x0, y1) diagonal (written here as the faces). Heights
come from `voussoir equilibrium` with the force densities written here: the
Hodge stars (c_left - c_right) . e_perp / |e|^2 of the weighted circumcentres
(Liu et al. 2013 Eq. 4), loads 2 h^2.

usage: make_power_grid_vault.py N OUT.json
       voussoir equilibrium OUT.json -o OUT.json
"""
import json
import sys


def circumcentre(p, w, f):
    (x1, y1), (x2, y2), (x3, y3) = (p[f[0]][:2], p[f[1]][:2], p[f[2]][:2])
    w1, w2, w3 = w[f[0]], w[f[1]], w[f[2]]
    a11, a12, a21, a22 = 2 * (x2 - x1), 2 * (y2 - y1), 2 * (x3 - x1), 2 * (y3 - y1)
    r1 = x2 * x2 + y2 * y2 - x1 * x1 - y1 * y1 - (w2 - w1)
    r2 = x3 * x3 + y3 * y3 - x1 * x1 - y1 * y1 - (w3 - w1)
    det = a11 * a22 - a12 * a21
    return ((r1 * a22 - a12 * r2) / det, (a11 * r2 - a21 * r1) / det)


def hodge_stars(p, w, faces, edges):
    left, right = {}, {}
    for fi, f in enumerate(faces):
        for k in range(3):
            a, b = f[k], f[(k + 1) % 3]
            left[(a, b)] = fi
    q = []
    for a, b in edges:
        fl, fr = left.get((a, b)), left.get((b, a))
        if fl is None or fr is None:
            q.append(1.0)  # boundary edge between supports: carries no load
            continue
        cl, cr = circumcentre(p, w, faces[fl]), circumcentre(p, w, faces[fr])
        dx, dy = p[b][0] - p[a][0], p[b][1] - p[a][1]
        q.append(((cl[0] - cr[0]) * -dy + (cl[1] - cr[1]) * dx) / (dx * dx + dy * dy))
    return q


def main():
    n = int(sys.argv[1])
    out = sys.argv[2]
    h = 2.0 / (n - 1)
    vertices, weights, supports, loads = [], [], [], []
    for j in range(n):
        for i in range(n):
            x, y = -1 + i * h, -1 + j * h
            vertices.append([x, y, 0.0])
            weights.append(h * h * (0.16 - 0.12 * x * y))
            boundary = i in (0, n - 1) or j in (0, n - 1)
            if boundary:
                supports.append(j * n + i)
            loads.append(0.0 if boundary else 2.0 * h * h)
    faces = []
    for j in range(n - 1):
        for i in range(n - 1):
            a, b, c, d = j * n + i, j * n + i + 1, (j + 1) * n + i + 1, (j + 1) * n + i
            faces.append([a, b, d])  # CCW, split along b-d = (x1, y0)-(x0, y1)
            faces.append([b, c, d])
    edges, seen = [], set()
    for f in faces:
        for k in range(3):
            a, b = f[k], f[(k + 1) % 3]
            if (min(a, b), max(a, b)) not in seen:
                seen.add((min(a, b), max(a, b)))
                edges.append([min(a, b), max(a, b)])
    q = hodge_stars(vertices, weights, faces, edges)
    scene = {"vertices": vertices, "faces": faces, "supports": supports, "loads": loads, "weights": weights,
             "edges": edges, "force_densities": q}
    with open(out, "w") as f:
        json.dump(scene, f)


if __name__ == "__main__":
    main()
