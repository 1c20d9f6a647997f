#!/usr/bin/python3
"""Fine and coarse PSDs for the stratified chute, on the classes of table51_10class.csv.

The Table 5.1 fractions f_i are split by a linear ramp s_i = i / 9 over the ten classes:
fine_i ~ f_i (1 - s_i), coarse_i ~ f_i s_i (each renormalised). Both use the same ten sizes,
so the 10-class transport is the exact reference for n-node DQMOM on this scene too.
Usage: make_stratified_psd.py   (writes fine_10class.csv and coarse_10class.csv here)
"""
import os

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
d, f = np.loadtxt(os.path.join(here, "table51_10class.csv"), delimiter=",", comments="#",
                  skiprows=5, unpack=True)
ramp = np.arange(10) / 9.0
for name, weights in (("fine", f * (1.0 - ramp)), ("coarse", f * ramp)):
    weights = weights / weights.sum()
    mean = (weights * d).sum()
    with open(os.path.join(here, f"{name}_10class.csv"), "w") as out:
        out.write(f"# {name} half of the Table 5.1 PSD (made by cases/psd/make_stratified_psd.py);"
                  f" M1 = {mean * 1e3:.4f} mm\n")
        out.write("diameter_m,volume_fraction\n")
        for di, wi in zip(d, weights):
            out.write(f"{di:.3e},{wi:.17g}\n")
