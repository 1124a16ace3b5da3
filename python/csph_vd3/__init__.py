"""Python side of the CSPH & VD3 LAMMPS plugins: paths of this checkout's build, a LAMMPS
launcher that loads the plugins and checks them, and exact solutions for verification."""
