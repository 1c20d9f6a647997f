#!/usr/bin/python3
"""Work-precision of the pbe core alone: digits of accuracy vs time per inversion, n = 1..10,
product-difference and Wheeler, on the classical quadratures (docs/study.md).

Combines the two existing measurements instead of repeating them: the accuracy table of
bench/pbe/accuracy_table.cpp (max relative node/weight error against the long-double Gauss
quadrature of the analytic recurrence, per distribution, method and n; docs/pbe.md) and the
inversion benchmarks of bench/pbe/inversion_benchmark.cpp (BM_InvertWheeler/n,
BM_InvertProductDifference/n: CPU time per inversion, median of repetitions). The time per
inversion does not depend on the distribution (same operations), so one time per (method, n)
serves every row.

Usage: pbe_work_precision.py [--build DIR] [--out DIR] [--repetitions N]
  DIR/bench/pbe/pbe_accuracy_table and DIR/bench/pbe/pbe_benchmarks must be built
  (cmake --build DIR --target pbe_accuracy_table pbe_benchmarks); writes OUT/pbe_work_precision.csv
  and OUT/pbe_work_precision.png (default OUT = bench/study/results).
"""
import argparse
import csv
import io
import math
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
METHODS = {"pd": "BM_InvertProductDifference", "wheeler": "BM_InvertWheeler"}


def accuracy_rows(executable):
    """(distribution, method, n, error or None for 'fail') from the accuracy table."""
    text = subprocess.run([executable], check=True, capture_output=True, text=True).stdout
    rows, distribution = [], None
    for line in text.splitlines():
        fields = line.split()
        if not fields or fields[0] in ("max", "moments"):
            continue
        if fields[0] not in ("pd", "wheeler", "floor"):
            distribution, fields = fields[0], fields[1:]
        method, values = fields[0], fields[1:]
        for n, value in enumerate(values, start=1):
            rows.append((distribution, method, n, None if value == "fail" else float(value)))
    return rows


def inversion_times(executable, repetitions):
    """{(method, n): median CPU ns per inversion}."""
    result = subprocess.run(
        [executable, "--benchmark_filter=BM_Invert(ProductDifference|Wheeler)/",
         "--benchmark_format=csv", f"--benchmark_repetitions={repetitions}",
         "--benchmark_report_aggregates_only=true"],
        check=True, capture_output=True, text=True)
    text = result.stdout[result.stdout.index("name,"):]
    times = {}
    for row in csv.DictReader(io.StringIO(text)):
        name = row["name"]
        if not name.endswith("_median"):
            continue
        base, n = name[:-len("_median")].split("/")[:2]
        method = next(m for m, bench in METHODS.items() if bench == base)
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6}[row["time_unit"]]
        times[(method, int(n))] = float(row["cpu_time"]) * scale
    return times


def digits(error):
    if error is None:
        return 0.0
    return 16.0 if error <= 1e-16 else -math.log10(error)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default="build")
    parser.add_argument("--out", default=os.path.join(HERE, "results"))
    parser.add_argument("--repetitions", type=int, default=5)
    args = parser.parse_args()
    bench = os.path.join(args.build, "bench", "pbe")
    accuracy = accuracy_rows(os.path.join(bench, "pbe_accuracy_table"))
    times = inversion_times(os.path.join(bench, "pbe_benchmarks"), args.repetitions)
    os.makedirs(args.out, exist_ok=True)
    table = os.path.join(args.out, "pbe_work_precision.csv")
    with open(table, "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["distribution", "method", "n", "max_relative_error", "digits",
                         "ns_per_inversion"])
        for distribution, method, n, error in accuracy:
            if method in METHODS:
                writer.writerow([distribution, method, n, "fail" if error is None else error,
                                 f"{digits(error):.2f}", f"{times[(method, n)]:.1f}"])

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    distributions = []
    for distribution, _, _, _ in accuracy:
        if distribution not in distributions:
            distributions.append(distribution)
    fig, axes = plt.subplots(1, len(distributions), figsize=(3.2 * len(distributions), 3.6),
                             sharey=True)
    for ax, distribution in zip(axes, distributions):
        for method, marker in (("wheeler", "o"), ("pd", "s")):
            points = [(times[(method, n)], digits(e), n) for d, m, n, e in accuracy
                      if d == distribution and m == method]
            xs, ys, ns = zip(*points)
            ax.semilogx(xs, ys, marker=marker, label=method)
            for x, y, n in points:
                ax.annotate(str(n), (x, y), textcoords="offset points", xytext=(2, 2), fontsize=7)
        ax.set_title(distribution, fontsize=10)
        ax.set_xlabel("ns per inversion")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("digits (-log10 max rel. error)")
    axes[0].legend(fontsize=8)
    fig.suptitle("pbe inversion: digits vs time, n = 1..10 (labels)", fontsize=10)
    fig.tight_layout()
    png = os.path.join(args.out, "pbe_work_precision.png")
    fig.savefig(png, dpi=110)
    print(f"wrote {table} and {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
