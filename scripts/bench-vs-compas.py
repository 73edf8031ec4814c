#!/usr/bin/env python3
"""Voussoir beside COMPAS TNA on the same form diagrams (docs/compas.md).

Run by scripts/bench-vs-compas.sh in a Python environment with compas_tna 0.9.0.
For each square grid (boundary supported, compas_tna's update_boundaries, loads
pz = the plan tributary areas compas_tna's LoadUpdater gives at z = 0, q = 1)
and the dome (create_circular_radial_spaced, rim supported, same loads):

  vertical: compas_tna's vertical_from_q(form, density=0) (fixed loads) against
  `voussoir equilibrium` on the scene import-compas made of the same file; "own"
  is the solver's time (COMPAS: the vertical_from_q call; Voussoir:
  report.seconds), "process" a whole process that reads the file, solves and
  writes the result. Best of REPEATS, in wall seconds and (a second table) in
  CPU seconds, which load from other work disturbs less. dz is the largest |z|
  difference, by key.

  horizontal: compas_tna's horizontal_nodal (100 iterations, alpha 100) on the
  same grids (their cut corners make the first force diagram not parallel),
  against `voussoir horizontal --tolerance-deg 0.01`, when this build has that
  command; Voussoir's own time is report.horizontal.seconds. (A grid with its
  free vertices moved off the lines by 0.1 of a cell has no parallel
  reciprocal at alpha 100: compas_tna stops at 2.5 degrees.)
"""

import argparse
import json
import os
import resource
import subprocess
import sys
import time

import compas
import compas_tna
import numpy
from compas_tna.diagrams import ForceDiagram
from compas_tna.diagrams import FormDiagram
from compas_tna.equilibrium import horizontal_nodal
from compas_tna.equilibrium import vertical_from_q
from compas_tna.loads import LoadUpdater

VERTICAL_PROCESS = """
import sys, compas
from compas_tna.equilibrium import vertical_from_q
form = compas.json_load(sys.argv[1])
vertical_from_q(form, density=0.0)
compas.json_dump(form, sys.argv[2])
"""


def plan_tributary_loads(form):
    xyz = numpy.array(form.vertices_attributes("xyz"), dtype=float)
    p = numpy.zeros((len(xyz), 3))
    LoadUpdater(form, p.copy(), thickness=1.0, density=1.0)(p, xyz)
    for index, vertex in enumerate(form.vertices()):
        form.vertex_attribute(vertex, "pz", float(p[index, 2]))


def grid_form(n):
    form = FormDiagram.from_meshgrid(dx=10.0, nx=n)
    form.vertices_attribute("is_support", True, keys=list(form.vertices_on_boundary()))
    form.update_boundaries()
    plan_tributary_loads(form)
    return form


def dome_form(hoops, parallels):
    form = FormDiagram.create_circular_radial_spaced(n_hoops=hoops, n_parallels=parallels)
    form.update_boundaries()
    plan_tributary_loads(form)
    return form


def children_cpu():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run_timed(command):
    """(wall seconds, CPU seconds: user + system of the process and its threads)."""
    start, cpu = time.perf_counter(), children_cpu()
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    seconds, cpu = time.perf_counter() - start, children_cpu() - cpu
    if done.returncode != 0:
        sys.exit("failed (%d): %s\n%s" % (done.returncode, " ".join(command), done.stdout))
    return seconds, cpu


def run(command):
    return run_timed(command)[0]


def best(repeats, function):
    return min(function() for _ in range(repeats))


def best_pair(repeats, function):
    """The smallest wall time and the smallest CPU time over the repeats."""
    pairs = [function() for _ in range(repeats)]
    return min(p[0] for p in pairs), min(p[1] for p in pairs)


def compas_vertical_own(path):
    form = compas.json_load(path)
    start, cpu = time.perf_counter(), time.process_time()
    vertical_from_q(form, density=0.0)
    return time.perf_counter() - start, time.process_time() - cpu


def vertical_row(name, form, args):
    base = os.path.join(args.work, name)
    compas.json_dump(form, base + ".json")
    import_seconds = run([args.voussoir, "import-compas", base + ".json", "-o", base + "_scene.json"])
    own_c, own_c_cpu = best_pair(args.repeats, lambda: compas_vertical_own(base + ".json"))
    process_c, process_c_cpu = best_pair(
        args.repeats, lambda: run_timed([sys.executable, "-c", VERTICAL_PROCESS, base + ".json", base + "_compas.json"]))
    own_v = process_v = own_v_cpu = process_v_cpu = float("inf")
    for _ in range(args.repeats):
        wall, cpu = run_timed([args.voussoir, "equilibrium", base + "_scene.json", "-o", base + "_voussoir.json"])
        process_v, process_v_cpu = min(process_v, wall), min(process_v_cpu, cpu)
        with open(base + "_voussoir.json") as file:
            ours = json.load(file)
        own_v = min(own_v, ours["report"]["seconds"])
        own_v_cpu = min(own_v_cpu, ours["report"].get("cpu_seconds", float("nan")))
    with open(base + "_compas.json") as file:
        theirs = json.load(file)["data"]["vertex"]
    keys = ours["compas"]["vertex_keys"]
    dz = max(abs(ours["vertices"][i][2] - theirs[str(key)]["z"]) for i, key in enumerate(keys))
    zmax = max(v[2] for v in ours["vertices"])
    export_seconds = run([args.voussoir, "export-compas", base + "_voussoir.json", "-o", base + "_back.json"])
    args.cpu_rows.append("| %s | %.3f | %.4f | %.0f | %.2f | %.3f | %.1f |" % (
        name, own_c_cpu, own_v_cpu, own_c_cpu / own_v_cpu, process_c_cpu, process_v_cpu, process_c_cpu / process_v_cpu))
    print(
        "| %s | %d | %d | %.3f | %.4f | %.0f | %.2f | %.3f | %.1f | %.1e | %.3f | %.2f / %.2f |"
        % (name, len(keys), len(ours["edges"]), own_c, own_v, own_c / own_v, process_c, process_v, process_c / process_v,
           dz, zmax, import_seconds, export_seconds),
        flush=True,
    )
    return base


def horizontal_row(name, form, args):
    base = os.path.join(args.work, name + "_h")
    compas.json_dump(form, base + ".json")
    force = ForceDiagram.from_formdiagram(form)
    start = time.perf_counter()
    horizontal_nodal(form, force, alpha=100, kmax=100)
    own_c = time.perf_counter() - start
    angle_c = max(form.edges_attribute("_a", keys=list(form.edges_where(_is_edge=True))))
    line = "| %s | %d | %.2f | %.3f |" % (name, form.number_of_vertices(), own_c, angle_c)
    if not args.horizontal:
        print(line + " n/a | n/a | n/a | n/a |", flush=True)
        return
    run([args.voussoir, "import-compas", base + ".json", "-o", base + "_scene.json"])
    process_v = run([args.voussoir, "horizontal", base + "_scene.json", "-o", base + "_voussoir.json", "--tolerance-deg", "0.01"])
    with open(base + "_voussoir.json") as file:
        report = json.load(file)["report"]["horizontal"]
    own_v = report["seconds"]
    print(line + " %.4f | %.0f | %.3f | %.1e (%d iterations) |"
          % (own_v, own_c / own_v, process_v, report["max_angle_deg"], report["iterations"]), flush=True)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--voussoir", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--sizes", type=int, nargs="*", default=[20, 40, 80, 160, 320])
    parser.add_argument("--dome", type=int, nargs=2, default=[100, 256], metavar=("HOOPS", "PARALLELS"))
    parser.add_argument("--horizontal-sizes", type=int, nargs="*", default=[20, 40, 80])
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    listing = subprocess.run([args.voussoir, "--help"], capture_output=True, text=True).stdout
    args.horizontal = any(line.split()[:1] == ["horizontal"] for line in listing.splitlines())
    print("compas %s, compas_tna %s, numpy %s, Python %s; best of %d" % (
        compas.__version__, compas_tna.__version__, numpy.__version__, sys.version.split()[0], args.repeats))
    print()
    print("Vertical, fixed loads: compas_tna vertical_from_q(density=0) / voussoir equilibrium")
    print()
    print("| case | vertices | edges | COMPAS own (s) | Voussoir own (s) | own ratio | COMPAS process (s) "
          "| Voussoir process (s) | process ratio | max dz | max z | import / export (s) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    args.cpu_rows = []
    for n in args.sizes:
        vertical_row("grid%d" % n, grid_form(n), args)
    vertical_row("dome%dx%d" % tuple(args.dome), dome_form(*args.dome), args)
    print()
    print("The same runs in CPU seconds (user + system; COMPAS own: time.process_time of the call, Voussoir own: "
          "report.cpu_seconds; processes: getrusage of the children), each the smallest of the repeats")
    print()
    print("| case | COMPAS own CPU (s) | Voussoir own CPU (s) | own ratio | COMPAS process CPU (s) "
          "| Voussoir process CPU (s) | process ratio |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for row in args.cpu_rows:
        print(row)
    print()
    print("Horizontal: compas_tna horizontal_nodal(alpha=100, kmax=100) / voussoir horizontal --tolerance-deg 0.01"
          + ("" if args.horizontal else " (voussoir horizontal: not in this build)"))
    print()
    print("| case | vertices | COMPAS own (s) | COMPAS max angle (deg) | Voussoir own (s) | own ratio "
          "| Voussoir process (s) | Voussoir max angle (deg) |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for n in args.horizontal_sizes:
        horizontal_row("grid%d" % n, grid_form(n), args)


if __name__ == "__main__":
    main()
