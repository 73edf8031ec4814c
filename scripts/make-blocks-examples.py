#!/usr/bin/env python3
"""Writes examples/blocks/barrel_vault.json: the form diagram of a barrel vault
for `voussoir blocks` (Panozzo et al. 2013 Sec. 6, Fig. 10), solved by
`voussoir equilibrium`.

A 24 x 16 grid of quads over [0, 6] x [0, 4] (spacing 0.25), supported along
y = 0 and y = 4 (the springings), open along x = 0 and x = 6 (the arch
ends). Every vertex carries the same load 0.0625 (unit density over its plan
cell) and the arch edges (along y) a force density 1.25, so every arch is
the same parabola of rise 4^2 / (8 x 1.25) = 1.6 (the axial edges, q = 0.5,
then carry no force difference): a parabolic barrel.

Run from the repository root: python3 scripts/make-blocks-examples.py [VOUSSOIR]
where VOUSSOIR is the built executable (default build/bin/voussoir).
"""
import json
import os
import subprocess
import sys
import tempfile

N, M, H = 24, 16, 0.25
LOAD, Q_ARCH, Q_AXIAL = H * H, 1.25, 0.5


def vertex(i, j):
    return i + (N + 1) * j


def barrel_vault():
    vertices = [[i * H, j * H, 0.0] for j in range(M + 1) for i in range(N + 1)]
    faces = [[vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)]
             for j in range(M) for i in range(N)]
    edges, densities = [], []
    for j in range(M + 1):
        for i in range(N):
            edges.append([vertex(i, j), vertex(i + 1, j)])
            densities.append(Q_AXIAL)
    for j in range(M):
        for i in range(N + 1):
            edges.append([vertex(i, j), vertex(i, j + 1)])
            densities.append(Q_ARCH)
    supports = [vertex(i, j) for j in (0, M) for i in range(N + 1)]
    return {
        "description": "Barrel vault, supported along y = 0 and y = 4, open at x = 0 and x = 6 "
                       "(scripts/make-blocks-examples.py)",
        "vertices": vertices,
        "faces": faces,
        "edges": edges,
        "supports": supports,
        "loads": [LOAD] * len(vertices),
        "force_densities": densities,
    }


def main():
    voussoir = sys.argv[1] if len(sys.argv) > 1 else "build/bin/voussoir"
    os.makedirs("examples/blocks", exist_ok=True)
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as raw:
        json.dump(barrel_vault(), raw)
    try:
        subprocess.run([voussoir, "equilibrium", raw.name, "-o", "examples/blocks/barrel_vault.json"], check=True)
    finally:
        os.unlink(raw.name)


if __name__ == "__main__":
    main()
