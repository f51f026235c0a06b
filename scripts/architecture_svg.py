#!/usr/bin/env python3
"""Draws docs/architecture.svg: seahop's modules and the arrows between them, read from the build files.

Each module is a folder with a CMakeLists.txt whose target_link_libraries name the seahop:: modules it
builds on; this script reads those names (so the picture cannot drift from the build), puts every module on
the floor of its longest chain of dependencies (base at the bottom) and draws one arrow per dependency.

    python3 scripts/architecture_svg.py [OUT.svg]        (default docs/architecture.svg)
"""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The library modules and the two front ends, with what each one owns (one line each).
MODULES = {
    "base": "errors, input files, strict YAML, checks, outputs, Progress",
    "plot": "the SVG layer of every figure",
    "models": "parameters, ALSLIP equations, motions, simulator, Hopper B",
    "region": "CGAL regions: hulls, Booleans, Hausdorff",
    "parallel": "threads, worker processes, the journaled farm, MPI",
    "ocp": "stance OCP: collocation, switching structure, Ipopt",
    "reach": "sampled families, true boundaries",
    "deadbeat": "deadbeat controller, terrain tolerance, runs",
    "symmetry": "enforced-symmetry stance",
    "sysid": "drop logs, Ceres fits",
    "sweep": "design sweeps over parameters",
    "viability": "viability kernels over unsensed terrain, policy",
    "cli": "the seahop command",
    "python": "the Python module",
}


def dependencies():
    deps = {}
    for m in MODULES:
        text = open(os.path.join(ROOT, m, "CMakeLists.txt")).read()
        found = set(re.findall(r"seahop::(\w+)", text)) | set(re.findall(r"\bseahop_(\w+)\b", text))
        deps[m] = sorted(d for d in found if d in MODULES and d != m)
    # The Python module links the command line (seahop_cli): it runs the very same commands.
    return deps


def floors(deps):
    level = {}

    def depth(m):
        if m not in level:
            level[m] = 1 + max((depth(d) for d in deps[m]), default=-1)
        return level[m]

    for m in deps:
        depth(m)
    return level


def transitive(deps):
    """Drops arrows implied by others (a -> c when a -> b -> c), so the picture shows the direct layering."""
    reach = {}

    def below(m):
        if m not in reach:
            reach[m] = set()
            for d in deps[m]:
                reach[m] |= {d} | below(d)
        return reach[m]

    kept = {}
    for m, ds in deps.items():
        kept[m] = [d for d in ds if not any(d in below(o) for o in ds if o != d)]
    return kept


def svg(deps, level):
    W, box_w, box_h, gap_y, margin = 1100, 196, 58, 72, 30
    rows = {}
    for m in MODULES:
        rows.setdefault(level[m], []).append(m)
    top = max(rows)
    H = margin * 2 + (top + 1) * box_h + top * gap_y + 40
    # Order each floor by the mean position of the modules it is joined to (a few barycentre passes up and
    # down), so that few arrows cross and none runs through a box.
    users = {m: [u for u, ds in deps.items() if m in ds] for m in MODULES}
    order = {lv: list(ms) for lv, ms in rows.items()}
    def place():
        at = {}
        for lv, ms in order.items():
            for i, m in enumerate(ms):
                at[m] = (i + 1) / (len(ms) + 1)
        return at
    for _ in range(6):
        for lv in sorted(order):
            at = place()
            order[lv].sort(key=lambda m: sum(at[d] for d in deps[m]) / len(deps[m]) if deps[m] else at[m])
        for lv in sorted(order, reverse=True):
            at = place()
            order[lv].sort(key=lambda m: sum(at[u] for u in users[m]) / len(users[m]) if users[m] else at[m])
    pos = {}
    for lv, ms in order.items():
        y = margin + (top - lv) * (box_h + gap_y)
        step = W / (len(ms) + 1)
        for i, m in enumerate(ms):
            pos[m] = (step * (i + 1) - box_w / 2, y)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" '
           'font-family="DejaVu Sans, sans-serif">',
           '<defs><marker id="arrow" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" '
           'orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="context-stroke"/></marker></defs>',
           f'<rect x="0" y="0" width="{W}" height="{H}" fill="white"/>']
    # Each module's arrows in a colour of its own, leaving its box spread along the bottom edge and arriving
    # spread along the target's top edge: where an arrow passes behind another box, its colour still says
    # whose it is.
    palette = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2",
               "#7f7f7f", "#bcbd22"]
    colour = {m: palette[i % len(palette)] for i, m in enumerate(m for m in MODULES if deps[m])}
    incoming = {m: sorted((u for u, ds in deps.items() if m in ds), key=lambda u: pos[u][0]) for m in MODULES}
    for m, ds in deps.items():
        x0, y0 = pos[m]
        ds = sorted(ds, key=lambda d: pos[d][0])
        for k, d in enumerate(ds):
            x1, y1 = pos[d]
            sx = x0 + box_w * (k + 1) / (len(ds) + 1)
            ins = incoming[d]
            tx = x1 + box_w * (ins.index(m) + 1) / (len(ins) + 1)
            out.append(f'<line x1="{sx:.1f}" y1="{y0 + box_h:.1f}" x2="{tx:.1f}" y2="{y1:.1f}" '
                       f'stroke="{colour[m]}" stroke-width="1.5" marker-end="url(#arrow)"/>')
    for m, (x, y) in pos.items():
        front = m in ("cli", "python")
        fill = "#fde9d9" if front else "#dbe9f6"
        out.append(f'<rect x="{x:.1f}" y="{y:.1f}" width="{box_w}" height="{box_h}" rx="6" fill="{fill}" '
                   'stroke="#333" stroke-width="1.2"/>')
        out.append(f'<text x="{x + box_w / 2:.1f}" y="{y + 20:.1f}" font-size="15" font-weight="bold" '
                   f'text-anchor="middle">{m}/</text>')
        words, lines, line = MODULES[m].split(), [], ""
        for w in words:
            if line and len(line) + len(w) > 34:
                lines.append(line)
                line = ""
            line = (line + " " + w).strip()
        lines.append(line)
        if len(lines) > 2:
            sys.exit(f"{m}: its description takes more than two lines in its box; shorten it")
        for k, text in enumerate(lines):
            out.append(f'<text x="{x + box_w / 2:.1f}" y="{y + 36 + 12 * k:.1f}" font-size="10" '
                       f'text-anchor="middle">{text}</text>')
    out.append(f'<text x="{margin}" y="{H - 14}" font-size="12" fill="#333">An arrow points from a module to one '
               'it builds on (implied arrows left out); every dependency points down.</text>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def main():
    if len(sys.argv) > 2 or (len(sys.argv) == 2 and sys.argv[1].startswith("-")):
        sys.exit(__doc__)
    path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "docs", "architecture.svg")
    deps = dependencies()
    level = floors(deps)
    for m, ds in deps.items():
        for d in ds:
            if level[d] >= level[m]:
                sys.exit(f"{m} -> {d} does not point down")
    with open(path, "w") as f:
        f.write(svg(transitive(deps), level))
    print("wrote", path)


if __name__ == "__main__":
    main()
