#!/usr/bin/python3
"""PSD class tables of the stiff/extreme suite (cases/stiff/), written next to this script.

- mono_1class.csv: one size, 1.25 mm (a monodisperse bed).
- near_mono_2class.csv: two sizes 1.25 mm and 1.25 mm (1 + 1e-8), equal volume fractions.
- wide_fine.csv / wide_coarse.csv: ten log-spaced classes 0.25 .. 5 mm (size ratio 20) with
  volume fractions ~ exp(-3 x) and exp(3 x), x = i/9 - 1/2: a fine-rich and a coarse-rich PSD
  on the same classes, for a stratified start.
- tiny_weight_10class.csv: the Table 5.1 PSD with its largest class (1.77 mm) at 1e-14.
Usage: make_stiff_psd.py
"""
import os

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))


def write(name, comment, diameters, fractions):
    with open(os.path.join(here, name), "w") as out:
        out.write(f"# {comment} (made by cases/stiff/psd/make_stiff_psd.py)\n")
        out.write("diameter_m,volume_fraction\n")
        for d, f in zip(diameters, fractions):
            out.write(f"{d:.17g},{f:.17g}\n")


write("mono_1class.csv", "monodisperse: one size class", [1.25e-3], [1.0])
write("near_mono_2class.csv", "near-monodisperse: xi2/xi1 = 1 + 1e-8", [1.25e-3, 1.25e-3 * (1 + 1e-8)],
      [0.5, 0.5])

d = 0.25e-3 * 20.0 ** (np.arange(10) / 9.0)
x = np.arange(10) / 9.0 - 0.5
for name, sign in (("wide_fine.csv", -1.0), ("wide_coarse.csv", 1.0)):
    f = np.exp(sign * 3.0 * x)
    write(name, f"size ratio 20 (0.25 .. 5 mm), {'fine' if sign < 0 else 'coarse'}-rich", d, f / f.sum())

table = np.loadtxt(os.path.join(here, "..", "..", "psd", "table51_10class.csv"), delimiter=",",
                   comments="#", skiprows=5)
fractions = table[:, 1].copy()
fractions[-1] = 0.0
fractions *= (1.0 - 1e-14) / fractions.sum()
fractions[-1] = 1e-14
write("tiny_weight_10class.csv", "Table 5.1 classes, the 1.77 mm class at volume fraction 1e-14",
      table[:, 0], fractions)
