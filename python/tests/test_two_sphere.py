"""two_sphere_bridge (issue 14: the Laplace-Young bridge and the two-radius
toroid) against `hygrobond bridge --geometry ... --json` on random inputs
(the same compiled kernel: equal to the last bit) and against the committed
independent numpy/scipy reference (reference-data/laplace_young_scipy_*.csv,
yade-scripts/laplace_young_scipy.py: a different integration, so agreement to
its accuracy, not to the bit; tolerances as in tests/tests/laplace_young.rs)."""

import math

import numpy as np
import pytest
import hygrobond
from hypothesis import given, settings, strategies as st

from conftest import reference_rows, run_cli

SETTINGS = settings(max_examples=40, deadline=None)
KEYS = ["bridge", "stable", "f_pk", "filling_angle_large_deg", "filling_angle_small_deg",
        "neck_radius_over_dp", "volume_over_dp3", "force_over_pi_gamma_dp", "rupture_gap_ratio"]


def same(a, b):
    """Equal floats (bit for bit: also the sign of zero), or equal non-floats."""
    if isinstance(a, float) and isinstance(b, float):
        return a == b and math.copysign(1, a) == math.copysign(1, b)
    return a == b and type(a) is type(b)


def check_against_cli(args, got):
    want = run_cli("bridge", *args)
    if got is None:
        assert want is None, "the CLI accepted what the package rejected"
        return
    assert want is not None, "the package accepted what the CLI rejected"
    for key in KEYS:
        assert same(got[key], want[key]), (key, got[key], want[key])


@SETTINGS
@given(st.sampled_from(["laplace-young", "toroid"]), st.floats(0.2, 1.0), st.floats(0.0, 45.0),
       st.floats(0.05, 25.0), st.floats(-0.03, 0.25))
def test_pressure_route_is_the_cli_bridge(geometry, q, delta, f, gap):
    args = ["--geometry", geometry, "--radius-ratio", repr(q), "--contact-angle-deg", repr(delta),
            "--f-pk", repr(f), "--gap-ratio", repr(gap)]
    try:
        got = hygrobond.two_sphere_bridge(gap, q, delta, f_pk=f, geometry=geometry)
    except ValueError:
        got = None
    check_against_cli(args, got)
    if got is not None:  # the array call is the scalar call
        arr = hygrobond.two_sphere_bridge([gap, gap], q, delta, f_pk=f, geometry=geometry)
        for key in KEYS[2:]:
            v = got[key]
            assert all(same(float(x), v) if v is not None else math.isnan(x) for x in arr[key])


@settings(max_examples=8, deadline=None)
@given(st.floats(0.25, 1.0), st.floats(0.0, 40.0), st.floats(1e-4, 2e-2), st.floats(-0.01, 0.15))
def test_volume_route_is_the_cli_bridge(q, delta, v, gap):
    args = ["--geometry", "laplace-young", "--radius-ratio", repr(q), "--contact-angle-deg",
            repr(delta), "--volume-over-dp3", repr(v), "--gap-ratio", repr(gap)]
    try:
        got = hygrobond.two_sphere_bridge(gap, q, delta, volume_over_dp3=v)
    except ValueError:
        got = None
    check_against_cli(args, got)


def columns(name):
    rows = reference_rows(name)
    return {k: np.array([r[k] for r in rows]) for k in rows[0]}


def test_stable_bridges_at_gaps_against_the_scipy_reference():
    c = columns("laplace_young_scipy_gap.csv")
    assert len(c["f_pk"]) == 256
    got = hygrobond.two_sphere_bridge(c["gap_ratio"], c["radius_ratio"], c["contact_angle_deg"],
                                      f_pk=c["f_pk"])
    assert got["bridge"].all()
    # Both sides converged to ~1e-12; rows near rupture have d beta/d a ~ 1e2, so the 1e-12
    # gap agreement becomes ~1e-10 in the angle: 1e-8 (as tests/tests/laplace_young.rs).
    for key in ["filling_angle_large_deg", "filling_angle_small_deg"]:
        np.testing.assert_allclose(np.radians(got[key]), np.radians(c[key]), rtol=0, atol=1e-8)
    for key in ["volume_over_dp3", "force_over_pi_gamma_dp", "neck_radius_over_dp"]:
        np.testing.assert_allclose(got[key], c[key], rtol=1e-8, atol=0)


def test_rupture_distances_against_the_scipy_reference():
    c = columns("laplace_young_scipy_rupture.csv")
    assert len(c["f_pk"]) == 64
    got = hygrobond.two_sphere_bridge(0.0, c["radius_ratio"], c["contact_angle_deg"],
                                      f_pk=c["f_pk"])
    # The maximum of a(beta) is flat: a is located to round-off of both integrations (1e-10).
    np.testing.assert_allclose(got["rupture_gap_ratio"], c["rupture_gap_ratio"], rtol=0,
                               atol=1e-10)
    # Just past the rupture distance there is no bridge, just below there is one.
    past = hygrobond.two_sphere_bridge(c["rupture_gap_ratio"] + 1e-6, c["radius_ratio"],
                                       c["contact_angle_deg"], f_pk=c["f_pk"])
    below = hygrobond.two_sphere_bridge(c["rupture_gap_ratio"] - 1e-6, c["radius_ratio"],
                                        c["contact_angle_deg"], f_pk=c["f_pk"])
    assert not past["bridge"].any() and np.isnan(past["force_over_pi_gamma_dp"]).all()
    assert below["bridge"].all()


def test_isobar_points_on_the_stable_branch_against_the_scipy_reference():
    """The grid's points (given the small filling angle) above each isobar's rupture angle are
    stable bridges: at their gap the kernel returns their filling angles."""
    c = columns("laplace_young_scipy_grid.csv")
    r = columns("laplace_young_scipy_rupture.csv")
    rupture = {(q, d, f): b for q, d, f, b in zip(r["radius_ratio"], r["contact_angle_deg"],
                                                   r["f_pk"], r["rupture_filling_angle_small_deg"])}
    keys = list(zip(c["radius_ratio"], c["contact_angle_deg"], c["f_pk"]))
    stable = np.array([k in rupture and b > rupture[k] + 1.0
                       for k, b in zip(keys, c["filling_angle_small_deg"])])
    assert stable.sum() > 50
    got = hygrobond.two_sphere_bridge(c["gap_ratio"][stable], c["radius_ratio"][stable],
                                      c["contact_angle_deg"][stable], f_pk=c["f_pk"][stable])
    assert got["bridge"].all()
    np.testing.assert_allclose(np.radians(got["filling_angle_small_deg"]),
                               np.radians(c["filling_angle_small_deg"][stable]), rtol=0, atol=1e-8)
    np.testing.assert_allclose(got["force_over_pi_gamma_dp"],
                               c["force_over_pi_gamma_dp"][stable], rtol=1e-8, atol=0)


def test_toroid_at_equal_spheres_is_the_exact_toroid():
    """Q = 1: the two-radius toroid is the paper's exact toroid (6)-(8) (an independent code
    path: the equal-sphere closed form). docs/laplace-young.md measures angles to 1e-9 rad and
    volumes to 1e-8 relative (different rounding of different formulas): 1e-6 deg, 1e-7."""
    f = np.array([0.5, 2.0, 8.0, 16.745])
    gap = np.array([0.0, 0.01, 0.02, -0.005])
    two = hygrobond.two_sphere_bridge(gap, 1.0, 10.0, f_pk=f, geometry="toroid")
    one = hygrobond.toroidal_bridge(f, gap, 10.0)
    assert two["bridge"].all() and one["bridge"].all()
    np.testing.assert_allclose(two["filling_angle_large_deg"], one["beta_exact_deg"], atol=1e-6)
    np.testing.assert_allclose(two["filling_angle_small_deg"], one["beta_exact_deg"], atol=1e-6)
    np.testing.assert_allclose(two["volume_over_dp3"], one["volume_over_dp3"], rtol=1e-7)


@pytest.mark.parametrize("kwargs, name", [
    ({"f_pk": 2.0, "radius_ratio": 0.001}, "radius_ratio"),
    ({"f_pk": 2.0, "contact_angle_deg": 95.0}, "contact_angle_deg"),
    ({"f_pk": -1.0}, "f_pk"),
    ({"f_pk": float("nan")}, "f_pk"),
    ({"f_pk": 2.0, "gap_ratio": float("inf")}, "gap_ratio"),
    ({"volume_over_dp3": 1e300}, "volume_over_dp3"),
])
def test_bad_input_is_a_value_error_naming_the_parameter(kwargs, name):
    kwargs = {"gap_ratio": 0.01, **kwargs}
    with pytest.raises(ValueError, match=name):
        hygrobond.two_sphere_bridge(**kwargs)


def test_choices_are_checked():
    with pytest.raises(ValueError, match="geometry"):
        hygrobond.two_sphere_bridge(0.0, f_pk=2.0, geometry="sphere")
    with pytest.raises(ValueError, match="exactly one"):
        hygrobond.two_sphere_bridge(0.0)
    with pytest.raises(ValueError, match="exactly one"):
        hygrobond.two_sphere_bridge(0.0, f_pk=2.0, volume_over_dp3=1e-3)
    with pytest.raises(ValueError, match="laplace-young"):
        hygrobond.two_sphere_bridge(0.0, volume_over_dp3=1e-3, geometry="toroid")


@SETTINGS
@given(st.floats(0.25, 1.0), st.floats(0.0, 40.0), st.floats(0.1, 18.0), st.floats(0.0, 1.0))
def test_table_bridge_is_within_1e_5_rad_of_the_exact_bridge(q, delta, f, frac):
    """The fast path's target (issue 14: 1e-5 rad; measured worst 7.5e-6 rad,
    docs/laplace-young.md), and its bridge / no bridge decision is the exact one."""
    exact = hygrobond.two_sphere_bridge(0.0, q, delta, f_pk=f)
    gap = -0.01 + frac * (exact["rupture_gap_ratio"] + 0.01)
    x = hygrobond.two_sphere_bridge(gap, q, delta, f_pk=f)
    t = hygrobond.laplace_young_table_bridge(gap, q, delta, f)
    assert t["bridge"] == x["bridge"]
    if x["bridge"]:
        for key in ["filling_angle_large_deg", "filling_angle_small_deg"]:
            assert abs(math.radians(t[key] - x[key])) <= 1e-5, (key, t[key], x[key])
    # The rupture distance: interpolated to 2.6e-11 dp measured; 1e-9 dp is where the
    # table hands over to the exact solver (table::NEAR_RUPTURE).
    assert abs(t["rupture_gap_ratio"] - exact["rupture_gap_ratio"]) <= 1e-9


def test_table_bridge_arrays_broadcast_and_reject_out_of_table_inputs():
    gaps = np.linspace(-0.01, 0.2, 7)
    t = hygrobond.laplace_young_table_bridge(gaps[:, None], [0.5, 1.0], 20.0, 4.0)
    assert t["bridge"].shape == (7, 2) and t["bridge"][0].all() and not t["bridge"][-1].any()
    assert np.isnan(t["force_over_pi_gamma_dp"][-1]).all()
    for kwargs, name in [({"radius_ratio": 0.2}, "radius_ratio"),
                         ({"contact_angle_deg": 41.0}, "contact_angle_deg"),
                         ({"f_pk": 20.0}, "f_pk"), ({"gap_ratio": -0.02}, "gap_ratio"),
                         ({"gap_ratio": float("nan")}, "gap_ratio")]:
        with pytest.raises(ValueError, match=name):
            hygrobond.laplace_young_table_bridge(**{"gap_ratio": 0.01, **kwargs})


BOND_KEYS = ["f_pk", "mean_filling_angle_deg", "rupture_gap_ratio", "solubility",
             "crystallisation_progress", "bridge", "filling_angle_deg", "filling_angle_large_deg",
             "filling_angle_small_deg", "liquid_bridge_radius_over_dp", "bond_radius_over_dp",
             "volume_over_dp3", "extrapolated", "geometry", "radius_ratio", "validity"]


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(["laplace-young", "toroid"]), st.booleans(), st.floats(0.2, 1.0),
       st.floats(0.0, 45.0), st.floats(0.005, 0.7), st.floats(0.3, 0.6), st.floats(0.0, 48.0),
       st.floats(0.5, 48.0), st.one_of(st.none(), st.floats(0.2, 1.5)),
       st.one_of(st.none(), st.floats(0.0, 100.0)), st.floats(-0.03, 0.25))
def test_two_sphere_bond_is_the_cli_bond(geometry, permissive, q, delta, s, eps, t, t63, l,
                                         temp, gap):
    if l is not None and temp is not None:
        temp = None
    args = ["--geometry", geometry, "--radius-ratio", repr(q), "--contact-angle-deg", repr(delta),
            "--saturation", repr(s), "--porosity", repr(eps), "--storage-time-h", repr(t),
            "--t63-h", repr(t63), "--gap-ratio", repr(gap)]
    if l is not None:
        args += ["--solubility", repr(l)]
    if temp is not None:
        args += ["--temperature-c", repr(temp)]
    if permissive:
        args += ["--permissive"]
    kw = dict(saturation=s, porosity=eps, gap_ratio=gap, storage_time_h=t, t63_h=t63,
              contact_angle_deg=delta, solubility=l, temperature_c=temp, geometry=geometry,
              radius_ratio=q, validity="permissive" if permissive else "strict")
    try:
        got = hygrobond.two_sphere_bond(**kw)
    except ValueError:
        got = None
    want = run_cli("bond", *args)
    if got is None:
        assert want is None, "the CLI accepted what the package rejected"
        return
    assert want is not None, "the package accepted what the CLI rejected"
    for key in BOND_KEYS:
        assert same(got[key], want[key]), (key, got[key], want[key])
    # The array call (broadcast against a (2, 1) gap array) is the scalar call.
    arr = hygrobond.two_sphere_bond(**{**kw, "gap_ratio": [[gap], [gap]], "radius_ratio": [q]})
    for key in BOND_KEYS[:3] + BOND_KEYS[4:5] + BOND_KEYS[6:12]:
        v = got[key]
        assert arr[key].shape == (2, 1), key
        assert all(same(float(x), v) if v is not None else math.isnan(x)
                   for x in arr[key].ravel()), key
    assert arr["bridge"].dtype == np.bool_ and bool(arr["bridge"][0, 0]) == got["bridge"]


def test_two_sphere_bond_checks_its_choices():
    kw = dict(saturation=0.3, porosity=0.46, gap_ratio=0.01, storage_time_h=12.0, t63_h=12.0)
    with pytest.raises(ValueError, match="geometry"):
        hygrobond.two_sphere_bond(**kw, geometry="sphere")
    with pytest.raises(ValueError, match="exclude"):
        hygrobond.two_sphere_bond(**kw, solubility=1.0, temperature_c=20.0)
    with pytest.raises(ValueError, match="radius_ratio"):
        hygrobond.two_sphere_bond(**kw, radius_ratio=1.5)
