"""Error norms against exact solutions, one definition for tests, benchmarks and the main job."""
import numpy as np


def l1(values, exact, weights=None):
    """Discrete L1 error: the (weighted) mean of |values - exact|, i.e. ∫|f - f_exact| dx / length
    for particles that sample a window uniformly in mass-free space."""
    values, exact = np.asarray(values, float), np.asarray(exact, float)
    if weights is None:
        return float(np.mean(np.abs(values - exact)))
    w = np.asarray(weights, float)
    return float(np.sum(w * np.abs(values - exact)) / np.sum(w))


def l1_profile(x, rho, u, p, exact_fn, window, volume=None):
    """L1 errors of ρ, u, p of the particles with window[0] <= x <= window[1] against
    exact_fn(x) -> (ρ, u, p), weighted by particle volume m/ρ when given (then the error is
    ∫|f - f_exact| dx over the window divided by its length)."""
    x = np.asarray(x, float)
    sel = (x >= window[0]) & (x <= window[1])
    w = None if volume is None else np.asarray(volume, float)[sel]
    er, eu, ep = exact_fn(x[sel])
    return {"rho": l1(np.asarray(rho)[sel], er, w), "u": l1(np.asarray(u)[sel], eu, w),
            "p": l1(np.asarray(p)[sel], ep, w), "n": int(sel.sum())}
