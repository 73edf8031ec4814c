"""Checks a saved scene stands at a height: the relative residual of
sum_j q_ij (z_i - z_j) = F_i at the free vertices is at most 1e-9 and the
highest free vertex is at ZMAX (relative 1e-9). Exits non-zero otherwise.
usage: check_scene_at_zmax.py SCENE.json ZMAX NAME"""
import json
import sys

scene_path, zmax, name = sys.argv[1], float(sys.argv[2]), sys.argv[3]
scene = json.load(open(scene_path))
v, e, q, F = scene["vertices"], scene["edges"], scene["force_densities"], scene["loads"]
supported = set(scene["supports"])
residual = [0.0] * len(v)
for (i, j), qe in zip(e, q):
    residual[i] += qe * (v[i][2] - v[j][2])
    residual[j] += qe * (v[j][2] - v[i][2])
free = [i for i in range(len(v)) if i not in supported]
worst = max(abs(residual[i] - F[i]) for i in free) / max(abs(F[i]) for i in free)
top = max(v[i][2] for i in free)
print(f"{name}: {len(v)} vertices, highest z {top!r}, relative residual {worst:.3g}")
assert abs(top - zmax) <= 1e-9 * zmax, top
assert worst <= 1e-9, worst
