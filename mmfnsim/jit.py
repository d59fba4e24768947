"""Compiled kernels for the per-tick hot loops (numba, nopython mode).

Most of a tick is numpy over a few hundred actors, where each call costs more than its arithmetic;
the few loops that run most often are compiled instead.  Kernels do the same IEEE operations in the
same order as the numpy code they replace (no fast-math, no fused multiply-add), so results stay bit
for bit; ``error_model="numpy"`` keeps numpy's division semantics (inf / nan, no exception).
Compiled code is cached next to the modules (or in numba's user cache when that is read-only), so
only the first run after an install pays the compilation (a few seconds).
"""

from __future__ import annotations

import math

import numba
import numpy as np


def kernel(fn):
    """``@kernel``: compile ``fn`` with the options every kernel of the project shares."""
    return numba.njit(cache=True, error_model="numpy", nogil=True)(fn)


@kernel
def maximum(a, b):
    """``np.maximum`` of two floats inside kernels (nan propagates; of two equal values, ``b``: -0.0 vs 0.0)."""
    return a if a > b or a != a else b


@kernel
def minimum(a, b):
    """``np.minimum`` of two floats inside kernels (nan propagates; of two equal values, ``b``)."""
    return a if a < b or a != a else b


@kernel
def interp(x, xp, fp):
    """``np.interp`` of one float inside kernels (the same arithmetic as numpy's)."""
    n = len(xp)
    if np.isnan(x):
        return x
    if x < xp[0]:
        return fp[0]
    if x >= xp[n - 1]:
        return fp[n - 1]
    j = np.searchsorted(xp, x, side="right") - 1
    if xp[j] == x:
        return fp[j]
    slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j])
    return slope * (x - xp[j]) + fp[j]


@kernel
def _square_split(x):
    """x * x as an exact (hi, lo) pair (Dekker's product with Veltkamp's split)."""
    t = x * 134217729.0                 # 2 ** 27 + 1
    hi = t - (t - x)
    lo = x - hi
    p = hi * hi
    q = hi * lo + lo * hi
    z = p + q
    return z, p - z + q + lo * lo


@kernel
def py_hypot(x, y):
    """``math.hypot(x, y)`` of CPython (3.10+: scaled, compensated, then one differential correction), so that
    a kernel gives the plain-Python result where that matters; libm's ``hypot`` differs in about 0.6 % of
    the last bits."""
    x, y = abs(x), abs(y)
    if np.isinf(x) or np.isinf(y):
        return np.inf
    if np.isnan(x) or np.isnan(y):
        return np.nan
    top = x if x > y else y
    if top == 0.0:
        return top
    _, e = math.frexp(top)
    if e < -1023:                       # subnormal: outside anything this project measures
        return math.hypot(x, y)
    scale = math.ldexp(1.0, -e)
    csum, frac1, frac2 = 1.0, 0.0, 0.0
    for v in (x * scale, y * scale):
        hi, lo = _square_split(v)
        s = csum + hi
        frac2 += hi - (s - csum)
        csum = s
        frac1 += lo
    h = math.sqrt(csum - 1.0 + (frac1 + frac2))
    hi, lo = _square_split(h)
    s = csum - hi
    frac2 += -hi - (s - csum)
    csum = s
    frac1 -= lo
    h += (csum - 1.0 + (frac1 + frac2)) / (2.0 * h)
    return h / scale
