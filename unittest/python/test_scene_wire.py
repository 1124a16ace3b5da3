"""The wire explosion (examples/csph_wire, ./run.sh csph_wire) at 20 particles per radius
(1 459 particles, ~2 s): the hot compressed aluminium wire cavitates at its axis and breaks
into fragments under the pair fracture rule; its rms radial speed is within 10 % of the energy
balance (735 m/s; -3.5 % at the default 60 per radius) and the run prints its lines."""
from csph_vd3 import scenes


def test_wire_scene():
    r = scenes.run_scene("csph_wire", nprocs=1, variables={"n": 20}, timeout=300)
    assert r["ok"], r["stdout"][-3000:] + r["stderr"][-2000:]
    print("\n" + "\n".join(r["lines"]))
    speed, ref = r["rms radial speed"]
    assert abs(ref - 734.6) < 1.0
    assert abs(speed / ref - 1.0) < 0.10
    assert r["fragments"] >= 10                    # clusters of two or more particles
    line = next(ln for ln in r["lines"] if ln.startswith("WIRE fragments"))
    singles = int(line.split("(and ")[1].split()[0])
    assert singles > 0                             # the cavitated axis: particles alone
    assert any(ln.startswith("WIRE fragment sizes") for ln in r["lines"])
