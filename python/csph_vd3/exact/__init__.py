"""Exact solutions for verification: Riemann (ideal gas, Toro),
Noh (planar / cylindrical / spherical), Sedov-Taylor (shock radius, jump conditions, and the
self-similar profile by integration of the similarity ODEs); the dusty-gas (suspension) shock
relations and relaxation zone (dusty_gas)."""
from csph_vd3.exact import dusty_gas, noh, riemann, sedov  # noqa: F401
