"""Verification decks of the JH-2 ceramic model (strength jh2, damage jh2, the polynomial
equation of state), shared by unittest/python/test_csph_jh2.py and bench/csph_solids: the
elastic precursor of a B4C plate impact against the model's own uniaxial-strain elastic limit,
and the entries of potentials/ they read."""
import math

from csph_vd3.exact.roots import rising_root
from csph_vd3.paths import POTENTIALS


# the B4C entry's strength without its rate term (C = 0): its precursor has one elastic limit
B4C_RATE_FREE = "jh2 197e9 0.927 0.7 0 0.85 0.67 0.26e9 0.2 19.0e9 8.71e9 1.0"


def material_entries(file):
    """the entries of a CSPH material file of potentials/: (words, comment) per entry line"""
    out = []
    for line in (POTENTIALS / file).read_text().splitlines():
        body, _, comment = line.partition("#")
        if body.split():
            out.append((body.split(), comment.strip()))
    return out


def entry(file, name):
    """the words of entry `name` of a CSPH material file of potentials/ (after the name)"""
    for words, _ in material_entries(file):
        if words[0] == name:
            return words[1:]
    raise KeyError(f"{file} has no entry {name}")


def linear_hel(name):
    """(HEL, nu) of a metal entry in uniaxial strain, HEL = Y (1 - nu)/(1 - 2 nu), with Y the
    strength entry's yield stress at zero plastic strain (von Mises Y, Johnson-Cook A) and nu
    from K = rho0 c0^2 (Mie-Grueneisen) and G"""
    eos, st = entry("csph.eos", name), entry("csph.strength", name)
    assert eos[0] == "mie/gruneisen" and st[0] in ("von/mises", "johnson/cook"), (eos, st)
    rho0, c0, g, y = float(eos[1]), float(eos[2]), float(st[1]), float(st[2])
    k = rho0 * c0 * c0
    nu = (3 * k - 2 * g) / (2 * (3 * k + g))
    return y * (1 - nu) / (1 - 2 * nu), nu


def jh2_parameters(name="B4C"):
    """the polynomial EOS and jh2 strength of an entry as floats: dict"""
    eos, st = entry("csph.eos", name), entry("csph.strength", name)
    assert eos[0] == "polynomial" and st[0] == "jh2", (eos, st)
    rho0, k1, k2, k3 = (float(w) for w in eos[1:5])
    g, a, b, c, m, n, t, sfmax, hel, phel, epsdot0 = (float(w) for w in st[1:12])
    return dict(rho0=rho0, k1=k1, k2=k2, k3=k3, g=g, a=a, b=b, c=c, m=m, n=n, t=t, sfmax=sfmax,
                hel=hel, phel=phel, epsdot0=epsdot0)


def polynomial_pressure(p, mu):
    return p["k1"] * mu + (p["k2"] * mu * mu + p["k3"] * mu ** 3 if mu > 0 else 0.0)


def intact_yield(p, pressure):
    """Y of the intact (D = 0) material at the reference strain rate"""
    x = (pressure + p["t"]) / p["phel"]
    return 1.5 * (p["hel"] - p["phel"]) * p["a"] * x ** p["n"] if x > 0 else 0.0


def uniaxial_elastic_limit(p):
    """the model's elastic limit in uniaxial strain at the reference rate: the compression
    mu where 2 G ln(1 + mu) (the von Mises stress of the Jaumann-integrated S) reaches Y(P(mu));
    returns (mu, P, normal stress P + 2/3 Y)"""
    def f(mu):
        return 2.0 * p["g"] * math.log1p(mu) - intact_yield(p, polynomial_pressure(p, mu))
    mu = rising_root(f, 0.0, 0.5)
    pr = polynomial_pressure(p, mu)
    return mu, pr, pr + 2.0 / 3.0 * intact_yield(p, pr)


def plate_impact(up, dx=5e-5, length=0.006, t_end=0.4e-6, name="B4C", damage="", rows=10):
    """symmetric impact of two plates of entry `name` of the material files (each `length`
    long, at +-up; a ceramic or a metal) in a strip of
    `rows` rows with free ends; writes final.dump (x, normal stress sx = -P + S_xx, damage,
    pressure) at t_end"""
    return f"""units si
dimension 2
atom_style atomic
boundary f p p
atom_modify map array
variable dx equal {dx:g}
lattice sq ${{dx}} origin 0.5 0.5 0
region box block {-length - 2 * dx:.10g} {length + 2 * dx:.10g} 0 $({rows}*v_dx) -1e-5 1e-5 units box
create_box 2 box
region a block {-length:.10g} 0 0 1 -1 1 units box
region b block 0 {length:.10g} 0 1 -1 1 units box
create_atoms 1 region a
create_atoms 2 region b
variable rho0 equal {float(entry("csph.eos", name)[1]):g}
mass * $(v_rho0*v_dx^2)
fix hub all csph
fix eos all csph/eos 1*2 file csph.eos {name}
fix str all csph/strength 1*2 file csph.strength {name}
{damage}
set group all d_csph_rho ${{rho0}}
set group all d_csph_e 0
group a type 1
group b type 2
velocity a set {up} 0 0 units box
velocity b set -{up} 0 0 units box
pair_style csph
pair_coeff * * $(1.6*v_dx)
neighbor $(0.3*v_dx) bin
compute p all csph/atom p
variable sx atom -c_p+d2_csph_S[1]
variable dm atom {"d_csph_damage" if damage else "0"}
compute dmax all reduce max v_dm
thermo 50
thermo_style custom step time c_dmax
thermo_modify format float %.8g
run 0
variable n equal ceil({t_end:g}/dt)
run ${{n}}
write_dump all custom final.dump id type x y vx c_p v_sx v_dm modify format float %.10g
"""


def column_profile(dump, dx, side=1):
    """the column means of the normal stress sx (x > 0: the target plate for side 1) of
    final.dump, ordered in x: (x, sx)"""
    import numpy as np
    from csph_vd3.cases.measure import read_dump
    d = read_dump(dump)
    col = np.round(d["x"] / dx).astype(int)
    keep = col * side >= 0
    cols = np.unique(col[keep])
    sx = np.array([d["v_sx"][col == c].mean() for c in cols])
    return cols * dx, sx


def precursor_stress(x, sx, p_final, width=0.02):
    """the elastic precursor's normal stress of a two-wave profile: the most frequent column
    stress (bins `width` p_final wide) between 0.3 and 0.95 of the final stress p_final, where
    the ramps of the two fronts are thin and the plateau between them gathers columns"""
    import numpy as np
    s = -np.asarray(sx)
    band = s[(s > 0.3 * p_final) & (s < 0.95 * p_final)]
    if band.size == 0:
        return float("nan")
    bins = np.arange(0.3 * p_final, 0.95 * p_final + width * p_final, width * p_final)
    counts, edges = np.histogram(band, bins=bins)
    k = int(np.argmax(counts))
    inbin = band[(band >= edges[k]) & (band < edges[k + 1])]
    return float(np.median(inbin))
