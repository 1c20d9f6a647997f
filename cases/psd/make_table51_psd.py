#!/usr/bin/python3
"""Constructs the 10-class PSD of the thesis chute (Fig. 5.3) from the moments of Table 5.1.

The thesis gives only the moments M1..M3 of its 10-class volume-based PSD and a figure. We
take ten equally spaced sieve classes 0.60, 0.73, ..., 1.77 mm (mean +- 2.3 standard
deviations; a narrower range such as 0.8-1.7 mm forces a bimodal PSD, because the Table 5.1
variance is then close to that of a uniform spread over the classes) and the smoothest
(maximum-entropy) volume fractions with those moments: f_i ~ exp(l1 x_i + l2 x_i^2 + l3 x_i^3),
x_i = (d_i - 1.25 mm) / 0.3 mm, with (l1, l2, l3) solved by Newton's method on the convex dual
so that the normalised moments equal Table 5.1 exactly (M0 = 1, M1 = 1.2535 mm,
M2 = 1.6440 mm^2, M3 = 2.2346 mm^3). Usage: make_table51_psd.py > table51_10class.csv
"""
import numpy as np

TARGET_MM = np.array([1.2535, 1.6440, 2.2346])
diameters_mm = 0.60 + 0.13 * np.arange(10)
centre, scale = 1.25, 0.3
x = (diameters_mm - centre) / scale
features = np.vstack([x, x**2, x**3])

# Target moments of x follow from those of d by the binomial transform.
md = np.concatenate([[1.0], TARGET_MM])
mx = np.array([sum(np.math.comb(k, j) * md[j] * (-centre) ** (k - j) for j in range(k + 1)) / scale**k
               for k in (1, 2, 3)])


def fractions(lam):
    e = lam @ features
    f = np.exp(e - e.max())
    return f / f.sum()


lam = np.zeros(3)
for _ in range(200):
    f = fractions(lam)
    mean = features @ f
    gradient = mean - mx
    if np.max(np.abs(gradient)) < 1e-15:
        break
    hessian = (features * f) @ features.T - np.outer(mean, mean)
    step = np.linalg.solve(hessian, gradient)
    lam -= step if np.max(np.abs(step)) < 1.0 else step / np.max(np.abs(step))

f = fractions(lam)
moments = [float((f * diameters_mm**k).sum()) for k in range(4)]
assert np.allclose(moments[1:], TARGET_MM, rtol=1e-13, atol=0), moments
print("# 10-class volume-based PSD with the moments of thesis Table 5.1: M0 = 1, M1 = 1.2535 mm,")
print("# M2 = 1.6440 mm^2, M3 = 2.2346 mm^3. Maximum-entropy (smoothest) unimodal fractions on classes 0.60..1.77 mm,")
print(f"# f_i ~ exp(l1 x + l2 x^2 + l3 x^3), x = (d - 1.25 mm)/0.3 mm, l = {lam[0]:.12g}, {lam[1]:.12g}, {lam[2]:.12g}")
print("# made by cases/psd/make_table51_psd.py")
print("diameter_m,volume_fraction")
for d, w in zip(diameters_mm, f):
    print(f"{d * 1e-3:.3e},{w:.17g}")
