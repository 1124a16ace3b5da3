"""Exact solutions for verification: Riemann (ideal gas, re-exported from riemann_exact),
Noh (planar / cylindrical / spherical), Sedov-Taylor (shock radius, jump conditions, and the
self-similar profile by integration of the similarity ODEs)."""
from csph_vd3.exact import noh, sedov  # noqa: F401
from csph_vd3 import riemann_exact as riemann  # noqa: F401
