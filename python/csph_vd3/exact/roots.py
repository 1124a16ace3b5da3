"""The root finder of the exact and reference solutions: bisection of a function that rises
through zero on a bracket (falling ones are passed negated)."""


def rising_root(f, lo, hi, halvings=200):
    """the root of f, rising on [lo, hi], by bisection"""
    for _ in range(halvings):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if f(mid) > 0 else (mid, hi)
    return 0.5 * (lo + hi)
