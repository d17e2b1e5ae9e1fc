"""Every function against the committed reference CSVs of the independent
numpy/scipy implementation (yade-scripts/python_crosscheck.py), one array
call per file, with the tolerances of reference-data/MANIFEST.toml (the two
implementations use different algorithms, e.g. quadrature against the closed
form for the volume, so they agree to rounding, not to the bit)."""

import numpy as np
import hygrobond

from conftest import manifest_tolerance, reference_rows


def columns(name):
    rows = reference_rows(name)
    return {k: np.array([r[k] for r in rows]) for k in rows[0]}


def close(got, want, name):
    rtol, atol = manifest_tolerance(name)
    np.testing.assert_allclose(got, want, rtol=rtol, atol=atol, equal_nan=True)


def test_mean_filling_angle_and_bulk_pressure():
    name = "crosscheck_mean_filling.csv"
    c = columns(name)
    got = hygrobond.bulk_state(c["saturation"], c["porosity"], c["contact_angle_deg"],
                               validity="permissive")
    close(got["mean_filling_angle_deg"], c["mean_filling_angle_deg"], name)
    close(got["f_pk"], c["f_pk"], name)
    assert len(c["f_pk"]) == 72


def test_exact_toroidal_bridge():
    name = "crosscheck_toroidal.csv"
    c = columns(name)
    got = hygrobond.toroidal_bridge(c["f_pk"], c["gap_ratio"])
    np.testing.assert_array_equal(got["bridge"], c["bridge"] == 1)
    for key, col in [("beta_exact_deg", "beta_deg"), ("r1_over_dp", "r1_over_dp"),
                     ("r2_over_dp", "r2_over_dp"), ("volume_over_dp3", "volume_over_dp3"),
                     ("force_over_pi_gamma_dp", "force_over_pi_gamma_dp")]:
        close(got[key], c[col], name)
    r1, r2 = hygrobond.bridge_radii(c["beta_deg"][c["bridge"] == 1], c["gap_ratio"][c["bridge"] == 1])
    close(r2, c["r2_over_dp"][c["bridge"] == 1], name)


def test_rupture():
    name = "crosscheck_rupture.csv"
    c = columns(name)
    got = hygrobond.toroidal_rupture(c["f_pk"])
    close(got["rupture_gap_ratio"], c["rupture_gap_ratio"], name)
    close(got["rupture_beta_deg"], c["rupture_beta_deg"], name)


def test_bond_radius_with_the_exact_method_and_urea_solubility():
    name = "crosscheck_bond_radius.csv"
    rows = reference_rows(name)
    assert len(rows) == 300
    for r in rows:
        sizer = hygrobond.BondSizer(saturation=r["saturation"], porosity=r["porosity"],
                                    storage_time_h=r["storage_time_h"], t63_h=r["t63_h"],
                                    temperature_c=r["temperature_c"], method="exact")
        p = sizer.pair(r["gap_ratio"])
        assert p["bridge"] == (r["bridge"] == 1)
        close(sizer.solubility, r["solubility"], name)
        close(p["liquid_bridge_radius_over_dp"], r["liquid_bridge_radius_over_dp"], name)
        close(p["bond_radius_over_dp"], r["bond_radius_over_dp"], name)
    c = columns(name)
    close(hygrobond.solubility(c["temperature_c"]), c["solubility"], name)
    close(hygrobond.bond_radius(c["liquid_bridge_radius_over_dp"], c["storage_time_h"], c["t63_h"],
                                c["solubility"]), c["bond_radius_over_dp"], name)


def test_moisture_chain_rh_to_x_to_s():
    name = "crosscheck_moisture.csv"
    c = columns(name)
    x = hygrobond.sorption_moisture_content(c["relative_humidity_pct"])
    close(x, c["moisture_content"], name)
    rho_l = hygrobond.water_density(c["temperature_c"])
    close(rho_l, c["liquid_density_kg_m3"], name)
    close(hygrobond.saturation_from_moisture(x, c["porosity"], c["particle_density_kg_m3"], rho_l),
          c["saturation"], name)


def test_water_properties():
    name = "crosscheck_water.csv"
    c = columns(name)
    close(hygrobond.water_surface_tension(c["temperature_c"]), c["surface_tension_n_m"], name)
    close(hygrobond.water_density(c["temperature_c"]), c["liquid_density_kg_m3"], name)


def test_stiffness_and_volume_relations_by_hand():
    # (17)-(19) are single divisions: the kernel's results equal numpy's exactly.
    e = np.array([1e8, 5e7, 2.5e9])
    dp = np.array([0.006, 0.001, 0.01])
    np.testing.assert_array_equal(hygrobond.normal_stiffness_per_area(e, dp), e / dp)
    np.testing.assert_array_equal(hygrobond.shear_stiffness_per_area(e, 0.2 * dp), e / (2 * 0.2 * dp))
    # (1) and (15) likewise.
    assert hygrobond.saturation_from_volumes(1e-7, 0.4, 1e-6) == 1e-7 / (0.4 * 1e-6)
    assert hygrobond.moisture_content(0.01, 2.0) == 0.01 / 2.0
