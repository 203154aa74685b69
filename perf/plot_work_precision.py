"""Plots perf/results/work_precision.csv: error against wall time, one panel
per problem, one line per scheme (limiter, integrator, CFL) over resolutions.
usage: tools/gs_python perf/plot_work_precision.py CSV [PNG]"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

TITLES = {
    "sod": "Sod tube, L1(rho) vs exact",
    "vortex": "isentropic vortex, L1(rho) vs exact",
    "dusty": "dusty shock, plateau vs equilibrium",
    "dense": "HO16 dense tube, L1(alpha) vs 4x finer",
}


def main(path, png):
    lines = open(path).read().splitlines()
    machine = next((l.strip("# ") for l in lines if l.startswith("# machine")), "")
    rows = list(csv.DictReader(l for l in lines if not l.startswith("#")))
    problems = [p for p in TITLES if any(r["problem"] == p for r in rows)]
    if not problems:
        sys.exit(f"plot_work_precision: no rows in {path}")
    fig, axes = plt.subplots(1, len(problems), figsize=(4.2 * len(problems), 3.8), squeeze=False)
    for ax, problem in zip(axes[0], problems):
        sel = [r for r in rows if r["problem"] == problem]
        for scheme in dict.fromkeys((r["limiter"], r["integrator"], r["cfl"]) for r in sel):
            pts = sorted((float(r["seconds"]), float(r["error"]), int(r["cells"])) for r in sel
                         if (r["limiter"], r["integrator"], r["cfl"]) == scheme)
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", ms=3,
                      label=f"{scheme[0]}, {scheme[1]}, CFL {float(scheme[2]):g}")
        ax.set_title(TITLES[problem], fontsize=9)
        ax.set_xlabel("wall time of the steps [s], 1 thread")
        ax.set_ylabel("error")
        ax.grid(True, which="both", lw=0.3)
        ax.legend(fontsize=6)
    fig.text(0.01, 0.01, machine, fontsize=6)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(png, dpi=120)
    print("wrote", png)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    csv_path = sys.argv[1]
    main(csv_path, sys.argv[2] if len(sys.argv) > 2 else csv_path.rsplit(".", 1)[0] + ".png")
