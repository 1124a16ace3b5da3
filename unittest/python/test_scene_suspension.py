"""The suspension scene (examples/csph_suspension, ./run.sh csph_suspension) at the size of its
quick regression input (2.5 SPH particles per diameter, 16 d of gas, 32 d of suspension, 150 ns
after arrival; 3 600 particles, both cases, ~10 s): two materials (ideal gas, Tait water disks)
on one lattice, the piston shock in the gas-only run on its exact speed, a reflected shock from
the suspension above the incident pressure and below the equilibrium dusty-gas estimate, a
transmitted front between the equilibrium and the frozen speeds with the gas behind it
compressed above the incident pressure, and gas and water filling the space they are in."""
from csph_vd3 import scenes

QUICK = {"res": 2, "L1": 16, "Ls": 32, "tafter": 1.5e-7, "nprof": 20, "dump": 1}


def test_suspension_scene():
    r = scenes.run_scene("csph_suspension", nprocs=1, variables=QUICK, timeout=600)
    assert r["ok"], r["stdout"][-3000:] + r["stderr"][-2000:]
    print("\n" + "\n".join(r["lines"]))
    setup = next(ln for ln in r["lines"] if ln.startswith("SUSP case 1 particles"))
    assert "disks 24 of 5 SPH particles" in setup and "phi 0.05000" in setup
    speed, ref = r["gas-only shock speed"]
    assert abs(ref - 851.5) < 0.1                  # piston 600 m/s into gas at 334.7 m/s
    assert abs(speed / ref - 1.0) < 0.03
    p_refl, p3 = r["reflected pressure"]
    assert abs(p3 - 51.41) < 0.01                  # equilibrium mixture; the incident is 41.36 MPa
    # the window (arrival to the piston's return) is ~120 ns at this gap, about the time the
    # reflection takes to rise from the frozen (incident) value: measured 45.3 MPa; at the
    # default gap it reaches the plateau, -2.8 % of p3 (README)
    assert 1.05 * 41.36 < p_refl < 1.05 * p3
    front, u_eq = r["transmitted front speed"]
    assert abs(u_eq - 753.4) < 0.1
    # 120 ns after arrival the front still runs near the frozen (incident) speed, not slower
    # than the equilibrium shock
    assert 0.95 * u_eq < front < 1.05 * ref
    p_back, p3_again = r["pressure behind the zone"]
    assert p3_again == p3
    assert p_back > 1.1 * 41.36                    # the drag of the particles compresses the gas
    # gas and water fill the space they are in, at the disks too: the particles' sum of m/rho
    # over the area of the bands behind the front (1.013 here; 1.047 when a gas particle next to
    # a disk summed its own material only and took too much volume: README, "What the change of
    # the closure did")
    fill, one = r["volume filling"]
    assert one == 1.0 and abs(fill - 1.0) < 0.03
