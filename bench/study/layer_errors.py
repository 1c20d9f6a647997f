#!/usr/bin/python3
"""Error of runs' layer mean diameters against any reference run (docs/flow2d.md).

Usage: layer_errors.py REFERENCE_DIR RUN_DIR [RUN_DIR ...]
       layer_errors.py --self-test

Reads layers.csv of each folder and prints, per run, the largest relative deviation of a
layer's d = M1/M0 from the reference's over the output times t > 0 and layers present in
both: the measure of `polyseg study` (study/src/study_layers.cpp, compare_layers), for a
reference the study does not run itself (e.g. the 10 classes on the finest grid).
"""
import csv
import os
import sys


def layer_sizes(path):
    """{(t, layer): (M0, M1)} of a layers.csv."""
    out = {}
    with open(path, newline="") as handle:
        for row in csv.reader(handle):
            if not row or row[0].startswith("#") or row[0] == "t":
                continue
            out[(float(row[0]), row[1])] = (float(row[2]), float(row[3]))
    return out


def worst_error(run, reference):
    """(max |d - d_ref| / d_ref, pairs compared) over the (t > 0, layer) pairs in both."""
    worst, compared = 0.0, 0
    for key, (m0, m1) in run.items():
        if key[0] <= 0.0 or key not in reference:
            continue
        r0, r1 = reference[key]
        worst = max(worst, abs(m1 / m0 - r1 / r0) / (r1 / r0))
        compared += 1
    return worst, compared


def self_test():
    reference = {(0.0, "top"): (1.0, 2.0), (1.0, "top"): (1.0, 2.0), (1.0, "bottom"): (2.0, 2.0)}
    run = {(0.0, "top"): (1.0, 9.0), (1.0, "top"): (2.0, 4.2), (1.0, "bottom"): (1.0, 0.9),
           (2.0, "top"): (1.0, 5.0)}
    worst, compared = worst_error(run, reference)
    assert compared == 2, compared
    assert abs(worst - 0.1) < 1e-15, worst  # bottom: d = 0.9 against 1.0; t = 0 is left out
    print("layer_errors.py self-test passed")


def main(argv):
    if argv[1:] == ["--self-test"]:
        self_test()
        return 0
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    reference = layer_sizes(os.path.join(argv[1], "layers.csv"))
    for folder in argv[2:]:
        worst, compared = worst_error(layer_sizes(os.path.join(folder, "layers.csv")), reference)
        if compared == 0:
            print(f"{folder}: no output time and layer in common with {argv[1]}", file=sys.stderr)
            return 1
        print(f"{folder}\t{worst:.3e}\t({compared} compared)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
