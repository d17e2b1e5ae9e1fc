"""The package against the `hygrobond` CLI on random inputs: the same compiled
kernel, so every number must be equal to the last bit (JSON floats are
shortest round-trip, so parsing them gives the CLI's float64 exactly)."""

import math

import hygrobond
from hypothesis import given, settings, strategies as st

from conftest import run_cli

# Per test, not a global profile (profiles loaded by two modules override each other).
SETTINGS = settings(max_examples=60, deadline=None)

saturation = st.floats(0.05, 0.3)
porosity = st.floats(0.3, 0.5)
gap = st.floats(-0.02, 0.16)


def same(a, b):
    """Equal floats (bit for bit: also the sign of zero), or equal non-floats."""
    if isinstance(a, float) and isinstance(b, float):
        return a == b and math.copysign(1, a) == math.copysign(1, b)
    return a == b and type(a) is type(b)


@SETTINGS
@given(saturation, porosity, gap, st.floats(0.0, 48.0), st.floats(0.5, 24.0),
       st.sampled_from(["cubic", "exact"]), st.floats(0.0, 40.0),
       st.one_of(st.none(), st.floats(0.3, 8.0)), st.one_of(st.none(), st.floats(0.0, 100.0)))
def test_bond_sizer_pair_is_the_cli_bond(s, eps, g, t, t63, method, delta, sol, temp):
    if method == "cubic":
        delta = 0.0
    if sol is not None:
        temp = None
    args = ["bond", "--saturation", repr(s), "--porosity", repr(eps), "--gap-ratio", repr(g),
            "--storage-time-h", repr(t), "--t63-h", repr(t63), "--method", method,
            "--contact-angle-deg", repr(delta)]
    if sol is not None:
        args += ["--solubility", repr(sol)]
    if temp is not None:
        args += ["--temperature-c", repr(temp)]
    want = run_cli(*args)
    try:
        sizer = hygrobond.BondSizer(saturation=s, porosity=eps, storage_time_h=t, t63_h=t63,
                                    contact_angle_deg=delta, solubility=sol, temperature_c=temp,
                                    method=method)
        got = sizer.pair(g)
    except ValueError:
        assert want is None, "the CLI accepted what the package rejected"
        return
    assert want is not None, "the package accepted what the CLI rejected"
    assert set(want) <= set(got), set(want) - set(got)
    for key, value in want.items():
        assert same(got[key], value), (key, got[key], value)
    arrays = sizer.pairs([g, g])
    for key in ("filling_angle_deg", "liquid_bridge_radius_over_dp", "bond_radius_over_dp"):
        v = want[key]
        assert all(same(float(x), v) if v is not None else math.isnan(x) for x in arrays[key])


@SETTINGS
@given(saturation, porosity, gap, st.sampled_from([0.0, 0.0, 5.0, 30.0]))
def test_bridge_functions_are_the_cli_bridge(s, eps, g, delta):
    permissive = delta > 0.0  # the cubic is valid at delta = 0 only
    args = ["bridge", "--saturation", repr(s), "--porosity", repr(eps), "--gap-ratio", repr(g),
            "--contact-angle-deg", repr(delta)] + (["--permissive"] if permissive else [])
    want = run_cli(*args)
    validity = "permissive" if permissive else "strict"
    try:
        bulk = hygrobond.bulk_state(s, eps, delta, validity)
        exact = hygrobond.toroidal_bridge(bulk["f_pk"], g, delta)
        rupture = hygrobond.toroidal_rupture(bulk["f_pk"], delta)
        cubic = hygrobond.cubic_filling_angle(bulk["f_pk"], g, delta, validity)
    except ValueError:
        assert want is None, "the CLI accepted what the package rejected"
        return
    assert want is not None, "the package accepted what the CLI rejected"
    got = {**bulk, **exact, **rupture, **cubic}
    got["extrapolated"] = bulk["extrapolated"] or cubic["extrapolated"]
    for key in ["mean_filling_angle_deg", "f_pk", "bridge", "beta_exact_deg", "r1_over_dp",
                "r2_over_dp", "volume_over_dp3", "force_over_pi_gamma_dp", "rupture_gap_ratio",
                "rupture_beta_deg", "bridge_cubic", "beta_cubic_deg", "rupture_gap_ratio_cubic",
                "r2_over_dp_cubic", "extrapolated"]:
        assert same(got[key], want[key]), (key, got[key], want[key])


@SETTINGS
@given(st.floats(12.0, 97.0), st.floats(0.3, 0.6), st.floats(1000.0, 2000.0))
def test_moisture_functions_are_the_cli_moisture(rh, eps, rho_p):
    want = run_cli("moisture", "--relative-humidity-pct", repr(rh), "--porosity", repr(eps),
                   "--particle-density", repr(rho_p), "--permissive")
    x = hygrobond.sorption_moisture_content(rh)
    assert same(x, want["moisture_content"])
    assert same(hygrobond.water_density(25.0), want["liquid_density_kg_m3"])
    assert same(hygrobond.saturation_from_moisture(x, eps, rho_p), want["saturation"])
