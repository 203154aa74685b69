"""Plots perf/results/{gas,granular}.csv to PNGs beside them.
usage: tools/gs_python perf/plot_perf.py [results_dir]"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def rows(path):
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    return list(csv.DictReader(lines)), [l.strip("# \n") for l in open(path) if l.startswith("# machine")]


def main(d):
    gas, machine = rows(os.path.join(d, "gas.csv"))
    cases = list(dict.fromkeys((r["dim"], r["cells"], r["block"], r["threads"]) for r in gas))
    builds = list(dict.fromkeys(r["build"] for r in gas))
    fig, ax = plt.subplots(figsize=(7, 3.5))
    width = 0.8 / len(builds)
    for k, build in enumerate(builds):
        rate = {(r["dim"], r["cells"], r["block"], r["threads"]): float(r["median_cell_updates_per_s"])
                for r in gas if r["build"] == build}
        ax.bar([c + k * width for c in range(len(cases))], [rate.get(c, 0) for c in cases], width, label=build)
    labels = []
    for dim, cells, block, threads in cases:
        n = round(int(cells) ** (1 / int(dim)))
        labels.append(f"{dim}D {n}, blk {block}\n{threads} thr")
    ax.set_xticks([c + 0.4 - width / 2 for c in range(len(cases))])
    ax.set_xticklabels(labels, fontsize=7)
    ax.set_ylabel("cell updates / s")
    ax.set_title("gas only, HLLC + MUSCL + SSP-RK3", fontsize=9)
    ax.legend(fontsize=7)
    fig.text(0.01, 0.01, machine[0] if machine else "", fontsize=6)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(os.path.join(d, "gas.png"), dpi=120)

    gran, machine = rows(os.path.join(d, "granular.csv"))
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9, 3.5))
    builds = list(dict.fromkeys(r.get("build", "current") for r in gran))
    width = 0.8 / len(builds)
    for k, build in enumerate(builds):
        mine = [r for r in gran if r.get("build", "current") == build]
        allr = [r for r in mine if r["terms"] == "all"]
        a1.plot([int(r["bins"]) for r in allr], [float(r["ns_per_cell_update"]) for r in allr], "o-", label=build)
        two = [r for r in mine if r["bins"] == "2"]
        a2.bar([t + k * width for t in range(len(two))], [float(r["ns_per_cell_update"]) for r in two], width,
               label=build)
        a2.set_xticks([t + 0.4 - width / 2 for t in range(len(two))])
        a2.set_xticklabels([r["terms"] for r in two])
    a1.set_xlabel("particle bins M")
    a1.set_ylabel("ns per cell update")
    a1.set_title("cost against bins (all terms on)", fontsize=9)
    a1.legend(fontsize=7)
    a2.set_ylabel("ns per cell update (M = 2)")
    a2.set_title("cost against coupling terms", fontsize=9)
    a2.tick_params(axis="x", labelsize=7, rotation=30)
    fig.text(0.01, 0.01, machine[0] if machine else "", fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(d, "granular.png"), dpi=120)
    print("wrote", os.path.join(d, "gas.png"), os.path.join(d, "granular.png"))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "results"))
