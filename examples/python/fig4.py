"""Fig. 4 from Python: the reachable next-apex regions of the unit, ramp and accelerated actuator steps
(initial parameter set, apex 1 m/s at 0.7 m, neutral touchdown angle), drawn with matplotlib from
seahop.reach. Dashed: without the spring-travel limit; filled: with it.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/fig4.py [OUT.png] [--grid 41x41]
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import seahop

COLORS = {"unit": "#1f5fbf", "ramp": "#2e9e44", "accel": "#d62728"}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", nargs="?", default="fig4.png")
    ap.add_argument("--grid", default="41x41", help="N_T0xN_A samples per actuator class")
    a = ap.parse_args()

    r = seahop.reach(preset="initial", method="sample", motion="all", grid=a.grid)
    fig, ax = plt.subplots(figsize=(7, 5.5))
    for family in ("unit", "ramp", "accel"):  # the largest first
        regions = r["families"][family]
        c = COLORS[family]
        ok = regions["no_limit"]["points"]["status"] == "ok"
        pts = regions["no_limit"]["points"]
        ax.plot(pts["xdot"][ok], pts["y"][ok], ".", ms=2, color=c, alpha=0.4)
        for limit, fill, ls in (("no_limit", 0.08, "--"), ("limit", 0.3, "-")):
            v = regions[limit]["concave_hull"]["vertices"]
            if len(v):
                label = "%s step%s" % (family, "" if limit == "limit" else " (no spring limit)")
                ax.add_patch(plt.Polygon(v, closed=True, facecolor=c, alpha=fill, lw=0))
                ax.add_patch(plt.Polygon(v, closed=True, fill=False, edgecolor=c, ls=ls, lw=1.2, label=label))
    start = r["apex_in"]
    ax.plot([start["xdot"]], [start["y"]], "k+", ms=10, label="apex start")
    ax.set_xlabel("apex speed xdot [m/s]")
    ax.set_ylabel("apex height y [m]")
    ax.set_title("Reachable next apex states (initial set, alpha_td = %.1f deg)" % r["alpha_td_deg"])
    ax.autoscale_view()
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)
    print("wrote", a.out)


if __name__ == "__main__":
    main()
