"""Exact solutions for verification: Riemann (ideal gas, Toro),
Noh (planar / cylindrical / spherical), Sedov-Taylor (shock radius, jump conditions, and the
self-similar profile by integration of the similarity ODEs)."""
from csph_vd3.exact import noh, riemann, sedov  # noqa: F401
