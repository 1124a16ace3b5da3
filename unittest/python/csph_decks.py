"""Input snippets shared by the CSPH tests."""

# a periodic 2-D square of side L = 12 spacings dx = 0.1 (variables dx, L), one atom type
PERIODIC_SQUARE_2D = """
units lj
dimension 2
atom_style atomic
boundary p p p
variable dx equal 0.1
variable L equal 12*v_dx
region box block 0 $(v_L) 0 $(v_L) -0.5 0.5 units box
create_box 1 box
"""

# a smooth, non-uniform periodic state on the 2-D unit cell of side L (variables dx, L set by the
# deck): density, energy and velocity vary in both directions, so every pair term is exercised
SMOOTH_STATE = """variable rho atom 1.0+0.2*sin(2*PI*x/v_L)*cos(2*PI*y/v_L)
variable e atom 2.5+0.4*cos(2*PI*x/v_L)
variable vx atom 0.3*sin(2*PI*y/v_L)
variable vy atom 0.2*cos(2*PI*x/v_L)*sin(4*PI*y/v_L)
set type 1 d_csph_rho v_rho
set type 1 d_csph_e v_e
velocity all set v_vx v_vy 0.0
"""
