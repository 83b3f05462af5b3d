"""Statistics through numpy: percentiles, bootstrap 95 % intervals (fixed
seed: the chapter is the same every time it is made), Wilson intervals,
correlations. No percentile is quoted from fewer than MIN_CASES cases."""
import functools
import math

import numpy as np

MIN_CASES = 100
SEED = 20261220  # any fixed number: the bootstrap draws are then reproducible
RESAMPLES = 2000
CHUNK = 100  # draws gathered at a time: 100 x 10,000 cases is 8 MB, where all 2000 at once were a new
# 160 MB array a call; each draw's figure comes from its own row alone, so chunking changes no digit


def percentile(xs, q):
    """The q-th percentile [0..100] (numpy's linear interpolation)."""
    return float(np.percentile(np.asarray(xs, dtype=float), q))


@functools.lru_cache(maxsize=4)
def resamples(n, count=RESAMPLES):
    """count bootstrap draws (with replacement) of n indices, the same each run
    (so made once for each n: read-only)."""
    idx = np.random.default_rng(SEED).integers(0, n, size=(count, n))
    idx.setflags(write=False)
    return idx


def percentile_ci(xs, q):
    """The 95 % percentile-bootstrap interval of the q-th percentile."""
    vals = _over_draws(lambda x: np.percentile(x, q, axis=1), xs)
    return float(np.percentile(vals, 2.5)), float(np.percentile(vals, 97.5))


def wilson(successes, n, z=1.959964):
    """The Wilson score 95 % interval of a binomial proportion."""
    if n == 0:
        return None, None
    p = successes / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, c - h), min(1.0, c + h)


def correlation(a, b):
    """Pearson's r, or None where a column does not vary."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if len(a) < 3 or np.std(a) == 0 or np.std(b) == 0:
        return None
    return float(np.corrcoef(a, b)[0, 1])


def share_ci(a, b):
    """The 95 % bootstrap interval of r^2 of b on a (paired resampling)."""
    r2 = _over_draws(_r2_of_draws, a, b)
    return (float(np.percentile(r2, 2.5)), float(np.percentile(r2, 97.5))) if len(r2) else (None, None)


def _over_draws(f, *columns):
    """f of the bootstrap draws of the columns (paired: the same draws of each; a row a draw), CHUNK
    draws at a time, the results in draw order."""
    idx = resamples(len(columns[0]))
    cols = [np.asarray(c, dtype=float) for c in columns]
    return np.concatenate([f(*(c[idx[i:i + CHUNK]] for c in cols)) for i in range(0, len(idx), CHUNK)])


def _r2_of_draws(x, y):
    """r^2 of each row's pairs (a row: one bootstrap draw); rows where a side does not vary are left out."""
    x, y = x - x.mean(axis=1, keepdims=True), y - y.mean(axis=1, keepdims=True)
    sxx, syy = (x * x).sum(axis=1), (y * y).sum(axis=1)
    keep = (sxx > 0) & (syy > 0)
    return (x * y).sum(axis=1)[keep] ** 2 / (sxx[keep] * syy[keep])


def joint_r2(columns, y):
    """R^2 of the least-squares fit of y on the columns and a constant."""
    y = np.asarray(y, dtype=float)
    if len(y) <= len(columns) + 1 or np.std(y) == 0:
        return None
    a = np.column_stack([np.asarray(c, dtype=float) for c in columns] + [np.ones(len(y))])
    beta, *_ = np.linalg.lstsq(a, y, rcond=None)
    res = y - a @ beta
    return float(1 - np.sum(res ** 2) / np.sum((y - y.mean()) ** 2))
