#!/usr/bin/python3
"""Reference values for tests/sim/test_stats.cc, computed independently with SciPy/NumPy.

Prints, per data set, the two conditions' values and SciPy's summary and paired statistics, one
`key value...` line each (floats as repr, which round-trips). Data sets: no ties (exact Wilcoxon),
zeros and ties (normal approximation with tie correction), n > 50 (normal approximation), and
a negative-mean case.
"""
import warnings

import numpy as np
from scipy import special, stats

warnings.simplefilter("ignore")  # SciPy says when it switches to the normal approximation
rng = np.random.default_rng(20260101)
sets = {
    "six": (np.array([20.1, 31.4, 12.9, 44.0, 27.3, 18.8]), np.array([38.2, 40.1, 25.5, 71.3, 30.0, 36.6])),
    "ties_zero": (np.array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0]),
                  np.array([1.0, 3.0, 4.0, 2.0, 7.0, 8.0, 6.0, 10.0, 12.0, 8.0, 13.0, 14.0])),
    "eighteen": (rng.normal(10.0, 3.0, 18), rng.normal(11.5, 3.0, 18)),
    "sixty": (rng.normal(0.0, 1.0, 60), rng.normal(-0.3, 1.2, 60)),
}
for name, (a, b) in sets.items():
    d = b - a
    print("set", name)
    print("a", *map(repr, a.tolist()))
    print("b", *map(repr, b.tolist()))
    print("mean", repr(float(np.mean(b))))
    print("sd", repr(float(np.std(b, ddof=1))))
    print("median", repr(float(np.median(b))))
    print("iqr", repr(float(np.percentile(b, 75) - np.percentile(b, 25))))
    t = stats.ttest_rel(b, a)
    print("t", repr(float(t.statistic)))
    print("t_p", repr(float(t.pvalue)))
    n = len(d)
    se = np.std(d, ddof=1) / np.sqrt(n)
    q = stats.t.ppf(0.975, n - 1)
    print("ci_low", repr(float(np.mean(d) - q * se)))
    print("ci_high", repr(float(np.mean(d) + q * se)))
    print("dz", repr(float(np.mean(d) / np.std(d, ddof=1))))
    w = stats.wilcoxon(d)
    print("wilcoxon_T", repr(float(w.statistic)))
    print("wilcoxon_p", repr(float(w.pvalue)))
print("set functions")
for dof in (1.0, 2.5, 5.0, 17.0, 59.0):
    for x in (-3.7, -0.4, 0.0, 1.3, 8.0):
        print("tcdf", repr(x), repr(dof), repr(float(stats.t.cdf(x, dof))))
    for p in (0.025, 0.3, 0.975, 0.999):
        print("tq", repr(p), repr(dof), repr(float(stats.t.ppf(p, dof))))
for a, b, x in ((0.5, 0.5, 0.3), (2.0, 3.0, 0.9), (8.5, 0.5, 0.6), (30.0, 0.5, 0.99), (1.0, 1.0, 0.25)):
    print("betainc", repr(a), repr(b), repr(x), repr(float(special.betainc(a, b, x))))
