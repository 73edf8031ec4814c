#!/usr/bin/env python3
"""Self-weight that follows the surface: Voussoir's `equilibrium --self-weight` beside
COMPAS TNA's vertical_from_q(density=1) on COMPAS's own 20 x 20 grid
(FormDiagram.create_ortho, span 10, force densities 1, thickness 1).

Not a test (it needs compas_tna): run it with a Python that has compas_tna,
    /tmp/compas-venv/bin/python scripts/compare-compas-self-weight.py build/bin/voussoir
It prints one row per case: COMPAS's iterations, residual and time with its
defaults (kmax 100, tol 1e-3) and run to tol 1e-9, Voussoir's solves, load
residual and time, and the largest height difference (docs/tna.md)."""

import contextlib
import io
import json
import subprocess
import sys
import tempfile
import time

import numpy
from compas_tna.diagrams import FormDiagram
from compas_tna.equilibrium import vertical_from_q


def compas_grid(supports, triangulated):
    form = FormDiagram.create_ortho(nx=20, ny=20, supports=supports)
    if triangulated:  # split every quad on its diagonal from its first corner, as Voussoir's fan
        vertices = [form.vertex_coordinates(v) for v in form.vertices()]
        faces = []
        for f in form.faces():
            a, b, c, d = form.face_vertices(f)
            faces += [[a, b, c], [a, c, d]]
        fixed = list(form.supports())
        form = FormDiagram.from_vertices_and_faces(vertices, faces)
        form.vertices_attribute("is_support", True, keys=fixed)
    return form


def compas_run(form, tol, kmax):
    # display=True prints one line per iteration of its loop: count them
    printed = io.StringIO()
    start = time.perf_counter()
    with contextlib.redirect_stdout(printed):
        vertical_from_q(form, scale=1.0, density=1.0, kmax=kmax, tol=tol, display=True)
    seconds = time.perf_counter() - start
    return numpy.array(form.vertices_attribute("z")), seconds, len(printed.getvalue().split())


def voussoir_run(binary, form, area, method):
    index = {v: i for i, v in enumerate(form.vertices())}
    scene = {
        "vertices": [form.vertex_coordinates(v)[:2] + [0.0] for v in form.vertices()],
        "faces": [[index[v] for v in form.face_vertices(f)] for f in form.faces()],
        "supports": [index[v] for v in form.supports()],
        "loads": [0.0] * form.number_of_vertices(),
    }
    with tempfile.TemporaryDirectory() as folder:
        source, target = folder + "/in.json", folder + "/out.json"
        json.dump(scene, open(source, "w"))
        command = [binary, "equilibrium", source, "-o", target, "--uniform-force-density", "1", "--self-weight", "1",
                   "--area", area, "--self-weight-method", method, "--max-iterations", "1000"]
        start = time.perf_counter()
        run = subprocess.run(command, capture_output=True, text=True)
        seconds = time.perf_counter() - start
        if run.returncode != 0:
            return None, "exit %d (did not converge)" % run.returncode, seconds
        solved = json.load(open(target))
        report = solved["report"]["self_weight"]
        figures = "%d solves, residual %.1e" % (report["iterations"], report["load_residual"])
        return numpy.array([v[2] for v in solved["vertices"]]), figures, seconds


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else "build/bin/voussoir"
    print("| grid | supports | COMPAS kmax 100, tol 1e-3 | COMPAS tol 1e-9 | Voussoir (area, method) | solves, load residual | "
          "Voussoir s (process) | max z | max abs z difference to COMPAS tol 1e-9 |")
    print("|---|---|---|---|---|---|---:|---:|---:|")
    for triangulated in (False, True):
        for supports in ("all", "corners"):
            form = compas_grid(supports, triangulated)
            z_default, t_default, k_default = compas_run(form, 1e-3, 100)
            form = compas_grid(supports, triangulated)
            z_tight, t_tight, k_tight = compas_run(form, 1e-9, 10000)
            for area, method in (("barycentric", "newton"), ("voronoi", "newton"), ("voronoi", "plain")):
                z, figures, seconds = voussoir_run(binary, form, area, method)
                difference = "-" if z is None else "%.1e" % numpy.abs(z - z_tight).max()
                top = "-" if z is None else "%.4f" % z.max()
                print("| %s | %s | %d it, %.3f s, max z %.4f | %d it, %.3f s, max z %.4f | %s, %s | %s | %.3f | %s | %s |" % (
                    "triangles" if triangulated else "quads", supports, k_default, t_default, z_default.max(), k_tight,
                    t_tight, z_tight.max(), area, method, figures, seconds, top, difference))


if __name__ == "__main__":
    main()
