#!/usr/bin/env python3
"""Self-weight that follows the surface on COMPAS's square grids (docs/tna.md).

Not a test (it needs compas_tna): run it with a Python that has compas_tna 0.9.0,
    ~/.cache/voussoir-venv/bin/python scripts/bench-self-weight.py --voussoir build/bin/voussoir --work out/sw
(the environment scripts/bench-vs-compas.sh makes).
For each grid (FormDiagram.from_meshgrid(dx=10, nx=N), boundary supported,
update_boundaries, q = 1, pz = 0) it writes the COMPAS file, imports it, and runs
  equilibrium --self-weight 1            (loads = the surface's dual areas)
  vertical --zmax 3 --self-weight 1      (the scale found again at every solve)
printing the solves, Newton steps, load residual, report.seconds (the job) and the
whole process, best of --repeats (3).
"""

import argparse
import json
import os
import subprocess
import time

import compas
from compas_tna.diagrams import FormDiagram


def grid_form(n):
    form = FormDiagram.from_meshgrid(dx=10.0, nx=n)
    form.vertices_attribute("is_support", True, keys=list(form.vertices_on_boundary()))
    form.update_boundaries()
    return form


def run(command):
    """Seconds of the whole process; a failure stops the script with its output."""
    start = time.perf_counter()
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--voussoir", required=True)
    parser.add_argument("--work", required=True, help="a folder for the grids' files")
    parser.add_argument("--sizes", type=int, nargs="+", default=[20, 40, 80, 160, 320])
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    print("| grid | vertices | command | solves | Newton steps | load residual | job s | process s |")
    print("|---|---:|---|---:|---:|---:|---:|---:|")
    for n in args.sizes:
        base = os.path.join(args.work, "grid%d" % n)
        compas.json_dump(grid_form(n), base + ".json")
        run([args.voussoir, "import-compas", base + ".json", "-o", base + "_scene.json"])
        commands = {
            "equilibrium --self-weight 1": ["equilibrium", "--self-weight", "1"],
            "vertical --zmax 3 --self-weight 1": ["vertical", "--zmax", "3", "--self-weight", "1"],
        }
        for name, arguments in commands.items():
            job, process = float("inf"), float("inf")
            for _ in range(args.repeats):
                out = base + "_out.json"
                process = min(process, run([args.voussoir, arguments[0], base + "_scene.json", "-o", out] + arguments[1:]))
                with open(out) as file:
                    solved = json.load(file)
                job = min(job, solved["report"]["seconds"])
            report = solved["report"]["self_weight"]
            print("| grid%d | %d | `%s` | %d | %d | %.1e | %.3f | %.3f |"
                  % (n, len(solved["vertices"]), name, report["iterations"], report["newton_steps"],
                     report["load_residual"], job, process), flush=True)


if __name__ == "__main__":
    main()
