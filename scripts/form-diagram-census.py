#!/usr/bin/env python3
"""Census of the faces of a force-flow form diagram Gamma_+ and of its field's singularities
(issue 12 item 7; docs/form-diagrams.md, Quad share census).

usage: scripts/form-diagram-census.py GAMMA.json [GAMMA.json ...]

GAMMA.json is what `voussoir form-diagram` writes (vertices, faces, field, report.form_diagram, bestfit).
Per file one row:
  faces, quads, quad share; non-quads by kind:
    bnd tri / bnd pent / bnd other   faces with an edge on the boundary of Gamma_+ (3, 5, other corner counts)
    sing                             interior faces within h of a singularity of the field
    T                                other interior faces with a straight corner (a T-junction: angle > 165 deg)
    other                            the remaining interior non-quads
  the share over the faces with no supported edge (both ends supported, as core/bestfit/force_diagram.h):
  Panozzo Sec. 4.2 removes the supported edges from Gamma_+ (they are not in Gamma, Sec. 3), and a cell that
  loses an edge is no longer a face of Gamma; and the share over the faces with no edge on the boundary;
  singularities: all, in a +-1/4 pair (the opposite index within h: a dipole, which the curvature does not ask
  for), on anticlastic ground (K < 0 at the point, where the minimal-curvature direction is defined and smooth),
  the rest (isolated, on synclastic ground or near an umbilic).
Then per file a row of edge lengths L / h (h = report.form_diagram.edge_length, every edge of the diagram):
  share in [0.6 h, 1.5 h], short (< 0.6 h), long (> 1.5 h), median; the short edges by where they are, first
  match: on a supported boundary, on an open edge, touching the boundary (an interior edge with an end on it),
  at a T-junction (an end has a straight corner in one of its faces), within h of a singularity, other.
The target must be a formula (all the bestfit examples are).
"""
import json
import math
import sys


def formula_function(text):
    expr = text.replace("^", "**")
    names = {"exp": math.exp, "sin": math.sin, "cos": math.cos, "tan": math.tan, "atan2": math.atan2,
             "atan": math.atan, "hypot": math.hypot, "abs": abs, "sqrt": math.sqrt, "pi": math.pi,
             "log": math.log, "tanh": math.tanh, "cosh": math.cosh, "sinh": math.sinh}
    code = compile(expr, "<target>", "eval")
    return lambda x, y: eval(code, {"__builtins__": {}}, dict(names, x=x, y=y))


def gaussian_curvature(h, x, y, d):
    hx = (h(x + d, y) - h(x - d, y)) / (2 * d)
    hy = (h(x, y + d) - h(x, y - d)) / (2 * d)
    hxx = (h(x + d, y) - 2 * h(x, y) + h(x - d, y)) / (d * d)
    hyy = (h(x, y + d) - 2 * h(x, y) + h(x, y - d)) / (d * d)
    hxy = (h(x + d, y + d) - h(x + d, y - d) - h(x - d, y + d) + h(x - d, y - d)) / (4 * d * d)
    return (hxx * hyy - hxy * hxy) / (1 + hx * hx + hy * hy) ** 2


def straight_corners(points):
    """Corners of a polygon whose angle is above 165 degrees (a T-junction's straight corner)."""
    n = len(points)
    straight = 0
    for k in range(n):
        ax, ay = points[k - 1]
        bx, by = points[k]
        cx, cy = points[(k + 1) % n]
        u = (ax - bx, ay - by)
        v = (cx - bx, cy - by)
        if abs(math.degrees(math.atan2(u[0] * v[1] - u[1] * v[0], u[0] * v[0] + u[1] * v[1]))) > 165:
            straight += 1
    return straight


def census(path):
    scene = json.load(open(path))
    report = scene["report"]["form_diagram"]
    h = report["edge_length"]
    xy = [(v[0], v[1]) for v in scene["vertices"]]
    faces = scene["faces"]
    supported = set(scene.get("supports", []))
    edge_faces = {}
    for f, face in enumerate(faces):
        for k in range(len(face)):
            a, b = face[k], face[(k + 1) % len(face)]
            edge_faces.setdefault((min(a, b), max(a, b)), []).append(f)
    boundary_edges = {e for e, fs in edge_faces.items() if len(fs) == 1}
    singular = [(s["point"][0], s["point"][1], s["index"]) for s in scene["field"]["singularities"]]

    kinds = {"bnd tri": 0, "bnd pent": 0, "bnd other": 0, "sing": 0, "T": 0, "other": 0}
    quads = 0
    supported_faces = supported_quads = 0
    interior_faces = interior_quads = 0
    for face in faces:
        n = len(face)
        edges = [(min(face[k], face[(k + 1) % n]), max(face[k], face[(k + 1) % n])) for k in range(n)]
        on_boundary = any(e in boundary_edges for e in edges)
        on_support = any(e[0] in supported and e[1] in supported for e in edges)
        if on_support:
            supported_faces += 1
            supported_quads += n == 4
        if not on_boundary:
            interior_faces += 1
            interior_quads += n == 4
        if n == 4:
            quads += 1
            continue
        points = [xy[i] for i in face]
        if on_boundary:
            kinds["bnd tri" if n == 3 else "bnd pent" if n == 5 else "bnd other"] += 1
            continue
        cx = sum(p[0] for p in points) / n
        cy = sum(p[1] for p in points) / n
        near = any(math.hypot(cx - sx, cy - sy) < h for sx, sy, _ in singular)
        if near:
            kinds["sing"] += 1
        elif straight_corners(points) > 0:
            kinds["T"] += 1
        else:
            kinds["other"] += 1

    pairs = 0
    for i, (x, y, index) in enumerate(singular):
        if any(j != i and sj * index < 0 and math.hypot(x - xj, y - yj) < h for j, (xj, yj, sj) in enumerate(singular)):
            pairs += 1
    target = scene["bestfit"]["target"]
    anticlastic = 0
    if "formula" in target:
        hfun = formula_function(target["formula"])
        for x, y, _ in singular:
            try:
                if gaussian_curvature(hfun, x, y, 1e-3 * h) < 0:
                    anticlastic += 1
            except (ValueError, ZeroDivisionError):
                pass
    count = len(faces)
    share_without_supported = (quads - supported_quads) / max(1, count - supported_faces)
    return dict(faces=count, quads=quads, share=quads / count, kinds=kinds,
                without_supported=share_without_supported, interior=interior_quads / max(1, interior_faces),
                singular=len(singular), pairs=pairs, anticlastic=anticlastic)


def edge_census(path):
    scene = json.load(open(path))
    h = scene["report"]["form_diagram"]["edge_length"]
    xy = [(v[0], v[1]) for v in scene["vertices"]]
    faces = scene["faces"]
    supported = set(scene.get("supports", []))
    singular = [(s["point"][0], s["point"][1]) for s in scene["field"]["singularities"]]
    edge_faces = {}
    straight = set()
    for f, face in enumerate(faces):
        n = len(face)
        for k in range(n):
            a, b = face[k], face[(k + 1) % n]
            edge_faces.setdefault((min(a, b), max(a, b)), []).append(f)
            if straight_corners([xy[face[k - 1]], xy[a], xy[b]]) and n > 3:
                straight.add(a)
    on_boundary = set()
    for (a, b), fs in edge_faces.items():
        if len(fs) == 1:
            on_boundary.update((a, b))
    kinds = {"supported": 0, "open": 0, "touching": 0, "T": 0, "sing": 0, "other": 0}
    ratios = []
    for (a, b), fs in edge_faces.items():
        r = math.hypot(xy[a][0] - xy[b][0], xy[a][1] - xy[b][1]) / h
        ratios.append(r)
        if r >= 0.6:
            continue
        mx, my = (xy[a][0] + xy[b][0]) / 2, (xy[a][1] + xy[b][1]) / 2
        if len(fs) == 1:
            kinds["supported" if a in supported and b in supported else "open"] += 1
        elif a in on_boundary or b in on_boundary:
            kinds["touching"] += 1
        elif a in straight or b in straight:
            kinds["T"] += 1
        elif any(math.hypot(mx - sx, my - sy) < h for sx, sy in singular):
            kinds["sing"] += 1
        else:
            kinds["other"] += 1
    ratios.sort()
    n = len(ratios)
    return dict(edges=n, in_range=sum(0.6 <= r <= 1.5 for r in ratios) / n, short=sum(r < 0.6 for r in ratios) / n,
                long=sum(r > 1.5 for r in ratios) / n, median=ratios[n // 2], kinds=kinds)


def face_row(c):
    k = c["kinds"]
    return [c["faces"], f"{100 * c['share']:.1f} %", k["bnd tri"], k["bnd pent"], k["bnd other"], k["sing"], k["T"],
            k["other"], f"{100 * c['without_supported']:.1f} %", f"{100 * c['interior']:.1f} %", c["singular"],
            c["pairs"], c["anticlastic"]]


def edge_row(c):
    k = c["kinds"]
    return [c["edges"], f"{c['in_range']:.3f}", f"{c['short']:.3f}", f"{c['long']:.3f}", f"{c['median']:.2f}",
            k["supported"], k["open"], k["touching"], k["T"], k["sing"], k["other"]]


def print_table(columns, rows):
    print("| " + " | ".join(columns) + " |")
    print("|---|" + "---:|" * (len(columns) - 1))
    for name, cells in rows:
        print(f"| {name} | " + " | ".join(str(cell) for cell in cells) + " |")


def main():
    paths = sys.argv[1:]
    names = [path.split("/")[-1] for path in paths]
    print_table(["diagram", "faces", "quads", "bnd tri", "bnd pent", "bnd other", "sing", "T", "other",
                 "quads w/o supported-edge faces", "interior quads", "singularities", "in +-1/4 pairs", "on K < 0"],
                [(name, face_row(census(path))) for name, path in zip(names, paths)])
    print()
    print_table(["diagram", "edges", "in [0.6h, 1.5h]", "short", "long", "median L/h", "short: supported", "open edge",
                 "touching the boundary", "T-junction", "singularity", "other"],
                [(name, edge_row(edge_census(path))) for name, path in zip(names, paths)])


if __name__ == "__main__":
    main()
