#!/usr/bin/python3
"""Work-precision diagrams of `polyseg study` (docs/study.md).

Usage: plot_study.py STUDY_CSV [STUDY_CSV ...] [--out DIR] [--time wall|cpu]
       (DIR defaults to the CSV's folder; --time cpu: the runs' CPU time, robust on a shared
       machine, from the study.csv column cpu_seconds)
       plot_study.py --self-test

Per scene: study_<scene>.png with two log-log panels, error of the layer mean diameter
d = M1/M0 against wall (or CPU) time, one curve per family: (left) against the discretisation reference,
(right) against the 10-class PSD reference. Prints, as markdown, the observed orders of the
families that vary geometry.cells_z and the Pareto front (runs no other run beats in both
time and PSD error). Debian's /usr/bin/python3 carries matplotlib.
"""
import argparse
import csv
import math
import os
import sys

MARKERS = "osD^vP*X<>"
LINE_STYLES = ("-", "--", ":")


def read_rows(path):
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    for row in rows:
        for key in ("wall_seconds", "cpu_seconds", "error_disc_d", "error_disc_moments", "error_psd_d",
                    "error_psd_moments"):
            row[key] = float(row[key]) if row.get(key) not in (None, "") else math.nan
        row["cells_z"] = int(row["cells_z"])
        row["completed"] = row["completed"] == "1"
    return rows


def families(rows):
    order = []
    for row in rows:
        if row["family"] not in order:
            order.append(row["family"])
    return {name: [r for r in rows if r["family"] == name and r["completed"]] for name in order}


def observed_orders(rows):
    """(family, cells pair, order) of the cells families, from the discretisation error of d."""
    out = []
    for name, members in families(rows).items():
        if not members or "geometry.cells_z=" + members[0]["value"] not in members[0]["settings"]:
            continue
        points = sorted((r["cells_z"], r["error_disc_d"]) for r in members
                        if r["error_disc_d"] > 0)
        for (n1, e1), (n2, e2) in zip(points, points[1:]):
            out.append((name, n1, n2, math.log(e1 / e2) / math.log(n2 / n1)))
    return out


def pareto_front(rows, key, time="wall_seconds"):
    done = [r for r in rows if r["completed"] and r[key] > 0 and r[time] > 0]
    front = []
    for r in sorted(done, key=lambda r: (r[time], r[key])):
        if not front or r[key] < front[-1][key]:
            front.append(r)
    return front


def plot(rows, out_png, time="wall_seconds"):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scene = rows[0]["scene"]
    fig, axes = plt.subplots(1, 2, figsize=(13, 5.2))
    for panel, (key, title) in enumerate((("error_disc_d", "against the discretisation reference"),
                                          ("error_psd_d", "against the 10-class PSD reference"))):
        ax = axes[panel]
        for index, (name, members) in enumerate(families(rows).items()):
            points = [(r[time], r[key], r["value"]) for r in members
                      if r[key] > 0 and r[time] > 0]
            if not points:
                continue
            xs, ys, labels = zip(*points)
            # Ten colours; families beyond ten are told apart by line style and marker.
            ax.loglog(xs, ys, color=f"C{index % 10}", linestyle=LINE_STYLES[index // 10 % 3],
                      marker=MARKERS[(index + index // 10) % len(MARKERS)], label=name)
            for x, y, label in points:
                ax.annotate(label, (x, y), textcoords="offset points", xytext=(3, 3), fontsize=7)
        ax.set_xlabel(("CPU" if time == "cpu_seconds" else "wall") + " time [s]")
        ax.set_ylabel("max relative error of layer d = M1/M0")
        ax.set_title(f"{scene}: {title}", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    plt.close(fig)


def report(rows, time="wall_seconds"):
    scene = rows[0]["scene"]
    lines = [f"### {scene}", "", "Observed orders (discretisation error of d, cells n1 -> n2):", "",
             "| family | n1 -> n2 | order |", "|---|---|---|"]
    for name, n1, n2, order in observed_orders(rows):
        lines.append(f"| {name} | {n1} -> {n2} | {order:.2f} |")
    for key, what in (("error_disc_d", "discretisation"), ("error_psd_d", "PSD")):
        label = "CPU" if time == "cpu_seconds" else "wall"
        lines += ["", f"Pareto front ({label} time vs {what} error of d):", "",
                  f"| family | value | {label} [s] | error |", "|---|---|---|---|"]
        for r in pareto_front(rows, key, time):
            lines.append(f"| {r['family']} | {r['value']} | {r[time]:.3g} | {r[key]:.2e} |")
    return "\n".join(lines) + "\n"


def self_test():
    rows = []
    for cells, error in ((25, 4e-3), (50, 1e-3), (100, 2.5e-4)):
        rows.append({"scene": "s", "family": "f", "value": str(cells), "cells_z": cells,
                     "settings": f"a=1;geometry.cells_z={cells}", "completed": True,
                     "wall_seconds": cells / 100.0, "error_disc_d": error, "error_psd_d": 0.05})
    orders = [o for _, _, _, o in observed_orders(rows)]
    assert all(abs(o - 2.0) < 1e-12 for o in orders), orders
    front = pareto_front(rows, "error_disc_d")
    assert [r["cells_z"] for r in front] == [25, 50, 100], front
    assert [r["cells_z"] for r in pareto_front(rows, "error_psd_d")] == [25]
    print("plot_study.py self-test passed")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", nargs="*")
    parser.add_argument("--out")
    parser.add_argument("--self-test", action="store_true")
    parser.add_argument("--time", choices=("wall", "cpu"), default="wall")
    args = parser.parse_args()
    if args.self_test:
        self_test()
        return 0
    if not args.csv:
        parser.error("give at least one study.csv")
    for path in args.csv:
        rows = read_rows(path)
        if not rows:
            print(f"{path}: no rows", file=sys.stderr)
            return 1
        time = args.time + "_seconds"
        if not all(r[time] > 0 for r in rows if r["completed"]):
            print(f"{path}: --time {args.time}: the column {time} is missing or zero (study.csv "
                  "files before the CPU column have only wall_seconds)", file=sys.stderr)
            return 1
        out = args.out or os.path.dirname(os.path.abspath(path))
        os.makedirs(out, exist_ok=True)
        png = os.path.join(out, f"study_{rows[0]['scene']}.png")
        plot(rows, png, time)
        print(report(rows, time))
        print(f"wrote {png}\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
