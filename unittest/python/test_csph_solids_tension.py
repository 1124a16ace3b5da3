"""A solid that yields in tension: the density of its pairs follows the contact velocity, as
their energy does (pair_csph_flux.h, doc/csph_method.rst, section Solids).

The scene is the hot compressed aluminium disk of csph_vd3.cases.solids.hot_disk (Johnson-Cook,
the pair fracture rule at rho0/1.1, 1.2 rho0 and 1 MJ/kg at the start): it expands, its axis goes
into tension and cavitates. With the density of the particles' positions alone the energy of a
yielding particle in tension ran away (the pressure part of the contact velocity moved energy
to its neighbours at a fixed density: e to -3.7 MJ/kg at step 120, c^2 < 0 at step 145 at 12
particles per radius); now every e stays between the isentrope's value at the cavitation
density (0.41 MJ/kg from 1 MJ/kg; measured 0.29 MJ/kg at the least) and the deposited energy.
"""
from csph_vd3.cases.solids import hot_disk

E0 = 1.0e6


def test_hot_disk_stays_physical(run):
    res = run(hot_disk(n=12, chi=1.2, e0=E0, nsteps=200))
    assert res.ok, res.stdout[-3000:] + res.stderr[-2000:]
    rows = res.thermo[-1]
    emin = min(r["c_emin"] for r in rows)
    emax = max(r["c_emax"] for r in rows)
    etot = [r["c_tot[7]"] for r in rows]
    print(f"\ne within [{emin:.4g}, {emax:.4g}] J/kg over {rows[-1]['Step']:.0f} steps (start "
          f"{E0:g}); smallest density {min(r['c_rmin'] for r in rows):.1f} kg/m^3; largest "
          f"plastic strain {rows[-1]['c_epmax']:.3f}; total energy drift "
          f"{max(etot) / min(etot) - 1:.1e}")
    assert rows[-1]["Step"] == 200
    assert min(r["c_rmin"] for r in rows) < 2700 / 1.1 + 50    # it did cavitate
    assert 0.5 * 0.409e6 < emin and emax < 1.05 * E0    # the converging waves heat the axis a little
    assert max(etot) - min(etot) < 1e-9 * abs(etot[0])
