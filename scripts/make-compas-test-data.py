#!/usr/bin/env python3
"""Writes the COMPAS files of tests/data/compas/ with compas_tna itself.

Run it in a Python environment with compas 2.16 and compas_tna 0.9.0:

    python -m venv ~/.cache/voussoir-venv
    ~/.cache/voussoir-venv/bin/pip install compas_tna==0.9.0
    ~/.cache/voussoir-venv/bin/python scripts/make-compas-test-data.py [OUT_DIR]

Every file is what compas.json_dump writes. The *_solved files hold COMPAS's
own heights: vertical_from_q with density 0 (fixed loads pz, no self-weight),
which solves the same linear system as `voussoir equilibrium`. The pattern_*
files are compas_tna's FormDiagram.create_* layouts, untouched.
"""

import math
import os
import sys

import compas
import compas_tna
from compas_tna.diagrams import ForceDiagram
from compas_tna.diagrams import FormDiagram
from compas_tna.equilibrium import horizontal_nodal
from compas_tna.equilibrium import vertical_from_q

OUT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "tests", "data", "compas")


def dump(data, name):
    path = os.path.join(OUT, name)
    compas.json_dump(data, path)
    print("wrote", path, os.path.getsize(path), "bytes")


def grid_solved():
    """A 6 x 4 grid with its boundary supported, through update_boundaries:
    the four corners are deleted (keys with gaps), their quads split into
    triangles, supported boundary edges marked _is_edge false. Loads and
    force densities vary from vertex to vertex and edge to edge."""
    form = FormDiagram.from_meshgrid(dx=6.0, nx=6, dy=4.0, ny=4)
    form.vertices_attribute("is_support", True, keys=list(form.vertices_on_boundary()))
    form.update_boundaries()
    for vertex in form.vertices():
        x, y = form.vertex_attributes(vertex, "xy")
        form.vertex_attribute(vertex, "pz", 1.0 + 0.1 * x + 0.05 * y * y)
    for index, edge in enumerate(form.edges_where(_is_edge=True)):
        form.edge_attribute(edge, "q", 1.0 + 0.25 * (index % 5))
    form.vertex_attribute(next(iter(form.vertices_where(is_support=True))), "z", 0.5)  # one raised support
    vertical_from_q(form, density=0.0)
    dump(form, "grid_solved.json")


def grid_thickness_solved():
    """The grid of grid_solved with a thickness t and fixed loads pz varying
    from vertex to vertex, solved with self-weight: vertical_from_q with
    density 2 (loads pz + 2 t A, A compas_tna's tributary areas on the surface)
    run until its residual is below 1e-12 (its plain loop converges here)."""
    form = FormDiagram.from_meshgrid(dx=6.0, nx=6, dy=4.0, ny=4)
    form.vertices_attribute("is_support", True, keys=list(form.vertices_on_boundary()))
    form.update_boundaries()
    for vertex in form.vertices():
        x, y = form.vertex_attributes(vertex, "xy")
        form.vertex_attribute(vertex, "pz", 0.2 + 0.02 * x)
        form.vertex_attribute(vertex, "t", 0.5 + 0.1 * x + 0.05 * y)
    for index, edge in enumerate(form.edges_where(_is_edge=True)):
        form.edge_attribute(edge, "q", 2.0 + 0.25 * (index % 5))
    vertical_from_q(form, density=2.0, kmax=10000, tol=1e-12)
    # _rz: C^T Q C z - p at the surface's loads, so the loads' residual against the surface
    residual = max(abs(form.vertex_attribute(vertex, "_rz")) for vertex in form.vertices_where(is_support=False))
    print("grid_thickness_solved: largest |_rz| at a free vertex", residual)
    dump(form, "grid_thickness_solved.json")


def grid20_self_weight():
    """COMPAS's self-weight surface of a 20 x 20 square grid (437 vertices after
    update_boundaries), boundary supported, q = 1: vertical_from_q with
    density 1 (self-weight on the surface) to 1e-12. Best-fit fits its surface
    on the grid split into triangles (issue 17 item 3)."""
    form = FormDiagram.from_meshgrid(dx=10.0, nx=20, dy=10.0, ny=20)
    form.vertices_attribute("is_support", True, keys=list(form.vertices_on_boundary()))
    form.update_boundaries()
    form.edges_attribute("q", 1.0)
    vertical_from_q(form, density=1.0, kmax=10000, tol=1e-12)
    dump(form, "grid20_self_weight.json")


def dome_oculus_solved():
    """A circular radial dome with an oculus: the rim supported, the oculus an
    opening that update_boundaries closes with a face of _is_loaded false."""
    form = FormDiagram.create_circular_radial(n_hoops=4, n_parallels=12, r_oculus=1.0)
    form.update_boundaries()
    for vertex in form.vertices():
        x, y = form.vertex_attributes(vertex, "xy")
        form.vertex_attribute(vertex, "pz", 0.5 + 0.02 * ((x - 5) ** 2 + (y - 5) ** 2))
    for u, v in form.edges_where(_is_edge=True):
        (xu, yu), (xv, yv) = form.vertex_attributes(u, "xy"), form.vertex_attributes(v, "xy")
        radial = abs(math.atan2(yu - 5, xu - 5) - math.atan2(yv - 5, xv - 5)) < 1e-9
        form.edge_attribute((u, v), "q", 1.0 if radial else 2.5)
    vertical_from_q(form, density=0.0)
    dump(form, "dome_oculus_solved.json")


def arch_solved():
    """compas_tna's arch: a chain of lines stored as one face that walks it both ways."""
    form = FormDiagram.create_arch(H=1.0, L=2.0, n=7)
    form.vertices_attribute("pz", 1.0)
    vertical_from_q(form, density=0.0)
    dump(form, "arch_solved.json")


def patterns():
    dump(FormDiagram.create_ortho(x_span=(0.0, 6.0), y_span=(1.0, 5.0), nx=3, ny=2), "pattern_ortho.json")
    dump(FormDiagram.create_ortho(nx=2, ny=3, supports="all"), "pattern_ortho_all.json")
    dump(FormDiagram.create_cross(n=4), "pattern_cross.json")
    dump(FormDiagram.create_fan(x_span=(0.0, 8.0), y_span=(0.0, 6.0), n_fans=4, n_hoops=6), "pattern_fan.json")
    dump(FormDiagram.create_circular_radial(n_hoops=3, n_parallels=6), "pattern_circular.json")
    dump(
        FormDiagram.create_circular_radial_spaced(center=(1.0, 2.0), radius=4.0, n_hoops=3, n_parallels=8, r_oculus=1.5),
        "pattern_circular_sphere_oculus.json",
    )
    dump(FormDiagram.create_arch_equally_spaced(L=3.0, x0=1.0, n=5), "pattern_arch_equal.json")


def force_diagram():
    """A force diagram, which import-compas refuses as a form (another dtype)
    and reads with --force beside its form."""
    form = FormDiagram.create_ortho(nx=2, ny=2, supports="all")
    dump(form, "force_diagram_form.json")
    dump(ForceDiagram.from_formdiagram(form), "force_diagram.json")


def horizontal_pair():
    """A dome with an oculus (closed by update_boundaries' unloaded face) and
    its force diagram after compas_tna's horizontal_nodal: the pair as
    compas_tna leaves it, for import-compas --force."""
    form = FormDiagram.create_circular_radial(n_hoops=4, n_parallels=12, r_oculus=1.0)
    form.update_boundaries()
    force = ForceDiagram.from_formdiagram(form)
    horizontal_nodal(form, force, alpha=100, kmax=100)
    print("horizontal_nodal: max angle", max(form.edges_attribute("_a", keys=list(form.edges_where(_is_edge=True)))))
    dump(form, "horizontal_form.json")
    dump(force, "horizontal_force.json")


def voussoir_export():
    """Loads the pair `voussoir export-compas --force` wrote
    (voussoir_ortho_form.json, voussoir_ortho_force.json; see README.md) in
    compas_tna, pairs its edges with ForceDiagram.ordered_edges, runs
    horizontal_nodal on it and writes the force diagram compas_tna leaves."""
    form = compas.json_load(os.path.join(OUT, "voussoir_ortho_form.json"))
    force = compas.json_load(os.path.join(OUT, "voussoir_ortho_force.json"))
    edges = list(form.edges_where(_is_edge=True))
    assert len(force.ordered_edges(form)) == len(edges)
    horizontal_nodal(form, force, alpha=100, kmax=100)
    print("voussoir export through horizontal_nodal: max angle", max(form.edges_attribute("_a", keys=edges)))
    dump(force, "voussoir_ortho_force_compas.json")


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    print("compas", compas.__version__, "compas_tna", compas_tna.__version__)
    grid_solved()
    grid_thickness_solved()
    grid20_self_weight()
    dome_oculus_solved()
    arch_solved()
    patterns()
    force_diagram()
    horizontal_pair()
    if os.path.exists(os.path.join(OUT, "voussoir_ortho_form.json")):
        voussoir_export()
