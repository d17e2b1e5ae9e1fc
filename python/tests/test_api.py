"""The Python layer itself: broadcasting and scalars, the array calls against
the scalar call (bit for bit), errors as ValueError naming parameter, value
and range, and hypothesis properties (any float input: a finite result or a
ValueError, never a crash; physics: R_B grows with storage time up to L R2)."""

import math

import numpy as np
import pytest
import hygrobond
from hypothesis import given, settings, strategies as st

# Per test, not a global profile (profiles loaded by two modules override each other).
SETTINGS = settings(max_examples=200, deadline=None)

any_float = st.floats(allow_nan=True, allow_infinity=True)
DEFAULT = dict(saturation=0.3, porosity=0.46, storage_time_h=12.0, t63_h=12.0)


def test_scalars_give_python_scalars_and_arrays_broadcast():
    b = hygrobond.bulk_state(0.2, 0.4)
    assert type(b["f_pk"]) is float and type(b["extrapolated"]) is bool
    s = np.array([[0.05], [0.1], [0.3]])
    eps = np.array([0.35, 0.4, 0.45, 0.5])
    grid = hygrobond.bulk_state(s, eps)
    assert grid["f_pk"].shape == (3, 4) and grid["f_pk"].dtype == np.float64
    for i in range(3):
        for j in range(4):
            assert grid["f_pk"][i, j] == hygrobond.bulk_state(s[i, 0], eps[j])["f_pk"]
    assert hygrobond.solubility([20, 40]).tolist() == [1.07, 1.65]  # Table 3, exact at its points
    assert hygrobond.solubility(np.int64(20)) == 1.07


@SETTINGS
@given(st.lists(st.floats(-0.01, 0.3), min_size=1, max_size=50),
       st.sampled_from(["cubic", "exact"]))
def test_pairs_and_bond_radii_are_the_scalar_pair(gaps, method):
    sizer = hygrobond.BondSizer(**DEFAULT, method=method)
    many = sizer.pairs(gaps)
    radii = sizer.bond_radii(gaps)
    for k, g in enumerate(gaps):
        one = sizer.pair(g)
        assert bool(many["bridge"][k]) == one["bridge"]
        for key in ("filling_angle_deg", "liquid_bridge_radius_over_dp", "bond_radius_over_dp",
                    "liquid_volume_over_dp3"):
            v = many[key][k]
            assert (math.isnan(v) and one[key] is None) or v == one[key]
        assert radii[k] == (one["bond_radius_over_dp"] if one["bridge"] else 0.0)
        assert one["bridge"] == (g <= sizer.rupture_gap_ratio)


def test_errors_name_parameter_value_and_range():
    with pytest.raises(ValueError, match=r"porosity = 1.5 is out of range; valid: 0 < porosity < 1"):
        hygrobond.BondSizer(**{**DEFAULT, "porosity": 1.5})
    with pytest.raises(ValueError, match=r"contact_angle_deg = 5 is outside the model's validity"
                                         r" range; valid: contact_angle_deg = 0"):
        hygrobond.BondSizer(**DEFAULT, contact_angle_deg=5.0)  # the cubic holds at delta = 0
    with pytest.raises(ValueError, match=r"saturation = 0.4 is outside the model's validity range"):
        hygrobond.BondSizer(**{**DEFAULT, "saturation": 0.4})
    assert hygrobond.BondSizer(**{**DEFAULT, "saturation": 0.4, "porosity": 0.4},
                               validity="permissive").extrapolated
    with pytest.raises(ValueError, match=r"temperature_c = 120 is out of range; valid: 0 <= temperature_c <= 100"):
        hygrobond.BondSizer(**DEFAULT, temperature_c=120.0)
    with pytest.raises(ValueError, match=r"gap_ratio = nan is out of range|gap_ratio = NaN is out of range"):
        hygrobond.BondSizer(**DEFAULT).pair(float("nan"))
    with pytest.raises(ValueError, match=r"relative_humidity_pct = 99 is out of range.*\(element 2\)"):
        hygrobond.sorption_moisture_content([50, 60, 99, 70])
    with pytest.raises(ValueError, match="method = 'toroid' is invalid"):
        hygrobond.BondSizer(**DEFAULT, method="toroid")
    with pytest.raises(ValueError, match="validity = 'lax' is invalid"):
        hygrobond.bulk_state(0.1, 0.4, validity="lax")
    with pytest.raises(ValueError, match="exclude each other"):
        hygrobond.BondSizer(**DEFAULT, solubility=1.2, temperature_c=20.0)
    with pytest.raises(ValueError, match="not a number"):
        hygrobond.BondSizer(**{**DEFAULT, "t63_h": "twelve"})
    with pytest.raises(ValueError, match="shape mismatch|broadcast"):
        hygrobond.bulk_state([0.1, 0.2], [0.3, 0.4, 0.5])


def finite_or_value_error(f, *args):
    """f(*args) returns only finite numbers (and bools), or raises ValueError."""
    try:
        out = f(*args)
    except ValueError:
        return False
    values = out.values() if isinstance(out, dict) else (out if isinstance(out, tuple) else [out])
    for v in values:
        if v is None or isinstance(v, (bool, np.ndarray)) and np.asarray(v).dtype == bool:
            continue
        assert np.all(np.isfinite(v)), (f.__name__, args, out)
    assert not any(isinstance(a, float) and math.isnan(a) for a in args), (f.__name__, args)
    return True


@SETTINGS
@given(any_float, any_float, any_float, any_float)
def test_any_float_input_gives_a_finite_result_or_value_error(a, b, c, d):
    for f, n in [(hygrobond.bulk_state, 3), (hygrobond.toroidal_bridge, 3),
                 (hygrobond.toroidal_rupture, 2), (hygrobond.cubic_filling_angle, 3),
                 (hygrobond.bridge_radii, 3), (hygrobond.sorption_moisture_content, 1),
                 (hygrobond.saturation_from_moisture, 4), (hygrobond.saturation_from_volumes, 3),
                 (hygrobond.moisture_content, 2), (hygrobond.water_density, 1),
                 (hygrobond.water_surface_tension, 1), (hygrobond.solubility, 1),
                 (hygrobond.bond_radius, 4), (hygrobond.normal_stiffness_per_area, 2),
                 (hygrobond.shear_stiffness_per_area, 2)]:
        finite_or_value_error(f, *(a, b, c, d)[:n])
    try:
        sizer = hygrobond.BondSizer(saturation=a, porosity=b, storage_time_h=c, t63_h=d)
    except ValueError:
        return
    finite_or_value_error(sizer.pair, a)


@SETTINGS
@given(st.floats(0.05, 0.3), st.floats(0.3, 0.45), st.floats(-0.005, 0.1),
       st.floats(0.0, 100.0), st.floats(0.0, 100.0), st.floats(0.5, 24.0))
def test_bond_radius_grows_with_storage_time_towards_l_r2(s, eps, g, t1, t2, t63):
    (t1, t2) = sorted((t1, t2))
    a = hygrobond.BondSizer(saturation=s, porosity=eps, storage_time_h=t1, t63_h=t63,
                            temperature_c=20.0, method="exact")
    b = hygrobond.BondSizer(saturation=s, porosity=eps, storage_time_h=t2, t63_h=t63,
                            temperature_c=20.0, method="exact")
    pa, pb = a.pair(g), b.pair(g)
    assert pa["bridge"] == pb["bridge"]
    if pa["bridge"]:
        assert 0.0 <= pa["bond_radius_over_dp"] <= pb["bond_radius_over_dp"]
        assert pb["bond_radius_over_dp"] <= 1.07 * pb["liquid_bridge_radius_over_dp"]  # L(20 °C)


def test_abi_version_is_semantic():
    major, minor, patch = hygrobond.ABI_VERSION
    assert major >= 1 and minor >= 0 and patch >= 0
