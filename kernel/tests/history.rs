//! The storage history (`kernel/src/history.rs`): the equivalent-time rule
//! against (14) and the constant path, against an independent integration
//! of its kinetics, its composition, continuity at a change, the hold rule,
//! the isotherm against Table 4, and the refusals.

use hygrobond_kernel::history::{
    self, check_below_crh, check_history, continue_growth, equivalent_time_h, HistoryPoint,
    Isotherm, Piece, TABLE_4, UREA_CRH_PCT,
};
use hygrobond_kernel::sizing::{BondInputs, BondSizer, FillingAngleMethod};
use hygrobond_kernel::{bond, moisture, water, Param, Validity};
use proptest::prelude::*;

fn piece(duration_h: f64, t63_h: f64, solubility: f64, r2: f64) -> Piece {
    Piece {
        duration_h,
        t63_h,
        solubility,
        liquid_bridge_radius: r2,
    }
}

/// `dR/dt = max(0, (R_inf - R)/t63)` integrated by classical RK4 with
/// `steps` steps per piece: an integration of the kinetics that the module
/// states, independent of its closed form.
fn rk4(pieces: &[Piece], steps: usize) -> f64 {
    let mut r = 0.0;
    for p in pieces {
        let r_inf = p.solubility * p.liquid_bridge_radius;
        let f = |r: f64| ((r_inf - r) / p.t63_h).max(0.0);
        let h = p.duration_h / steps as f64;
        for _ in 0..steps {
            let k1 = f(r);
            let k2 = f(r + 0.5 * h * k1);
            let k3 = f(r + 0.5 * h * k2);
            let k4 = f(r + h * k3);
            r += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
    }
    r
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    /// One piece from R_B = 0 is the constant path of the DEM
    /// (`BondSizer::pair`) to the last bit, and (14) of `bond::bond_radius`
    /// up to the order of two multiplications.
    #[test]
    fn one_piece_is_the_constant_path(
        t in 0.0f64..100.0, t63 in 0.5f64..50.0, temp in 0.0f64..100.0,
        s in 0.05f64..0.3, eps in 0.35f64..0.5, u in 0.0f64..0.9, cubic in any::<bool>(),
    ) {
        let l = bond::solubility(temp).unwrap();
        let method = if cubic { FillingAngleMethod::Cubic } else { FillingAngleMethod::ExactToroidal };
        let sizer = BondSizer::new(BondInputs {
            saturation: s, porosity: eps, contact_angle_rad: 0.0, storage_time_h: t,
            t63_h: t63, solubility: l, method,
        }, Validity::Strict);
        // Outside the cubic's range (F_pK < 0.1 at high S and eps) there is no constant path.
        prop_assume!(sizer.is_ok());
        let sizer = sizer.unwrap();
        let gap = u * sizer.rupture_gap_ratio;
        let pb = sizer.pair(gap).unwrap().unwrap();
        let r = history::bond_radius([piece(t, t63, l, pb.liquid_bridge_radius_over_dp)]).unwrap();
        prop_assert_eq!(r.to_bits(), pb.bond_radius_over_dp.to_bits());
        let r14 = bond::bond_radius(pb.liquid_bridge_radius_over_dp, t, t63, l).unwrap();
        // (L g) R2 against (L R2) g: two roundings apart at most.
        approx::assert_relative_eq!(r, r14, max_relative = 2.0 * f64::EPSILON);
    }

    /// A constant history cut into pieces gives (14) at the total time:
    /// the exponentials compose. Each piece's step rounds a few times
    /// (expm1, one multiply-add), so the difference grows at most like the
    /// number of pieces times a few ulp.
    #[test]
    fn splitting_a_constant_history_changes_nothing(
        cuts in proptest::collection::vec(0.0f64..1.0, 1..30),
        total in 0.1f64..200.0, t63 in 0.5f64..50.0, l in 0.5f64..7.4, r2 in 1e-3f64..0.5,
    ) {
        let mut times: Vec<f64> = cuts.iter().map(|c| c * total).collect();
        times.push(0.0);
        times.push(total);
        times.sort_by(f64::total_cmp);
        let pieces: Vec<Piece> = times.windows(2).map(|w| piece(w[1] - w[0], t63, l, r2)).collect();
        let split = history::bond_radius(pieces.iter().copied()).unwrap();
        let whole = history::bond_radius([piece(total, t63, l, r2)]).unwrap();
        let n = pieces.len() as f64;
        approx::assert_relative_eq!(split, whole, max_relative = 8.0 * n * f64::EPSILON);
    }

    /// Changing conditions: the closed form against the RK4 integration of
    /// the kinetics (including the hold when the final radius drops). RK4's
    /// error at 2000 steps per piece of at most 20 t63 is below 1e-11
    /// relative (h/t63 <= 0.01, error ~ (h/t63)^4 per unit time); the
    /// kink of the max() at the hold is at a piece boundary, never inside
    /// a step, except when the radius reaches R_inf inside a piece, which
    /// it approaches only exponentially and never crosses.
    #[test]
    fn changing_conditions_follow_the_kinetics(
        ps in proptest::collection::vec(
            (0.0f64..20.0, 1.0f64..20.0, 0.65f64..7.4, 0.0f64..0.3), 1..6),
    ) {
        let pieces: Vec<Piece> = ps.iter().map(|&(d, t, l, r)| piece(d, t, l, r)).collect();
        let closed = history::bond_radius(pieces.iter().copied()).unwrap();
        let ode = rk4(&pieces, 2000);
        approx::assert_relative_eq!(closed, ode, max_relative = 1e-9, epsilon = 1e-15);
    }

    /// A step change of conditions at t_c: R_B just before and just after
    /// differ by no more than the largest rate times the time between,
    /// `max(L R2/t63) 2h` (the kinetics' rate is at most R_inf/t63): no
    /// jump at the change.
    #[test]
    fn a_step_change_is_continuous(
        tc in 0.5f64..50.0, t63a in 1.0f64..30.0, t63b in 1.0f64..30.0,
        la in 0.65f64..7.4, lb in 0.65f64..7.4, ra in 0.01f64..0.3, rb in 0.01f64..0.3,
        h_exp in 1.0f64..9.0,
    ) {
        let h = 10f64.powf(-h_exp);
        let before = history::bond_radius([piece(tc - h, t63a, la, ra)]).unwrap();
        let after = history::bond_radius([piece(tc, t63a, la, ra), piece(h, t63b, lb, rb)]).unwrap();
        let rate = (la * ra / t63a).max(lb * rb / t63b);
        // + a few ulp of the radius for the rounding of the two paths.
        prop_assert!((after - before).abs() <= rate * 2.0 * h + 8.0 * f64::EPSILON * after,
            "{before} -> {after} over 2h = {}", 2.0 * h);
    }

    /// The equivalent time: after a change, R_B is the new conditions'
    /// (14) at the equivalent time of the radius reached plus the piece's
    /// duration. log1p/exp lose up to about 1/(1 - R/R_inf) ulp; R/R_inf is
    /// kept below 0.9 here, so 1e-12 relative holds with margin.
    #[test]
    fn continuing_is_14_at_the_equivalent_time(
        frac in 0.0f64..0.9, d in 0.0f64..40.0, t63 in 0.5f64..30.0, l in 0.65f64..7.4, r2 in 0.01f64..0.3,
    ) {
        let r_inf = l * r2;
        let r0 = frac * r_inf;
        let teq = equivalent_time_h(r0, r_inf, t63).unwrap();
        let r = continue_growth(r0, &piece(d, t63, l, r2)).unwrap();
        let expected = r_inf * (1.0 - (-(teq + d) / t63).exp());
        approx::assert_relative_eq!(r, expected, max_relative = 1e-12, epsilon = 1e-300);
    }
}

/// A drier or colder piece (smaller final radius) holds the radius reached;
/// a wetter one grows it again from there.
#[test]
fn a_smaller_final_radius_holds_the_radius() {
    let wet = piece(24.0, 12.0, 1.07, 0.2);
    let dry = piece(24.0, 12.0, 1.07, 0.05);
    let r1 = continue_growth(0.0, &wet).unwrap();
    assert!(r1 > 1.07 * 0.05, "the test needs R_B above the dry R_inf");
    assert_eq!(continue_growth(r1, &dry).unwrap(), r1);
    let r3 = continue_growth(r1, &wet).unwrap();
    assert!(r3 > r1 && r3 < 1.07 * 0.2);
    // No bridge in a piece (R2 = 0): nothing grows, nothing is lost.
    assert_eq!(
        continue_growth(r1, &piece(5.0, 12.0, 1.0, 0.0)).unwrap(),
        r1
    );
    assert_eq!(
        continue_growth(0.0, &piece(5.0, 12.0, 1.0, 0.0)).unwrap(),
        0.0
    );
}

/// Table 4 through `Isotherm`: its own points exactly, and the same
/// interpolation as `moisture::sorption_moisture_content` between them.
#[test]
fn the_isotherm_reproduces_table_4() {
    let rh = [12.0, 33.0, 53.0, 76.0, 92.0, 97.0];
    let x_pct = [0.09, 0.11, 0.11, 0.67, 49.37, 58.50];
    for (r, x) in rh.iter().zip(x_pct) {
        assert_eq!(TABLE_4.moisture_content(*r).unwrap(), x / 100.0, "RH {r}");
    }
    for k in 0..=170 {
        let r = 12.0 + 0.5 * k as f64;
        assert_eq!(
            TABLE_4.moisture_content(r).unwrap(),
            moisture::sorption_moisture_content(r).unwrap(),
            "RH {r}"
        );
    }
    // Midway between 53 % and 76 %: the mean of 0.11 % and 0.67 %.
    approx::assert_relative_eq!(
        TABLE_4.moisture_content(64.5).unwrap(),
        0.0039,
        max_relative = 1e-14 // one interpolation, a few roundings
    );
    assert!(TABLE_4.moisture_content(11.9).is_err());
    assert!(TABLE_4.moisture_content(97.1).is_err());
}

/// The saturation (16) from the isotherm: X (1 - eps)/eps rho_p/rho_l,
/// written out here with the table's value and water at 25 °C.
#[test]
fn saturation_from_the_isotherm_is_16() {
    let (eps, rho_p) = (0.42, 1330.0);
    let rho_l = water::liquid_density_kg_m3(25.0).unwrap();
    let expected = 0.0067 * (1.0 - eps) / eps * rho_p / rho_l;
    let s = TABLE_4.saturation(76.0, 25.0, eps, rho_p).unwrap();
    approx::assert_relative_eq!(s, expected, max_relative = 4.0 * f64::EPSILON);
    // Below the CRH urea holds little water: S far below the paper's 0.05.
    assert!(TABLE_4.saturation(72.5, 25.0, eps, rho_p).unwrap() < 0.05);
}

#[test]
fn a_user_isotherm_is_checked_and_interpolated() {
    let rh = [0.0, 50.0, 100.0];
    let x = [0.0, 1.0, 3.0];
    let iso = Isotherm::new(&rh, &x).unwrap();
    approx::assert_relative_eq!(
        iso.moisture_content(75.0).unwrap(),
        0.02,
        max_relative = 1e-15
    );
    assert_eq!(iso.moisture_content(50.0).unwrap(), 0.01);
    // Decreasing X, repeated RH, lengths.
    let e = Isotherm::new(&rh, &[0.0, 2.0, 1.0]).unwrap_err();
    assert_eq!((e.param, e.value), (Param::MoistureContent, 1.0));
    let e = Isotherm::new(&[0.0, 50.0, 50.0], &x).unwrap_err();
    assert_eq!((e.param, e.value), (Param::RelativeHumidityPct, 50.0));
    assert!(Isotherm::new(&rh[..1], &x[..1]).is_err());
    assert!(Isotherm::new(&rh, &x[..2]).is_err());
    assert!(Isotherm::new(&[0.0, 120.0], &[0.0, 1.0]).is_err());
}

fn pt(time_h: f64, rh_pct: f64, temperature_c: f64) -> HistoryPoint {
    HistoryPoint {
        time_h,
        rh_pct,
        temperature_c,
    }
}

#[test]
fn histories_are_checked() {
    let crh = UREA_CRH_PCT;
    assert!(check_history(&[pt(0.0, 50.0, 20.0), pt(12.0, 60.0, 30.0)], 24.0, crh).is_ok());
    // Empty; not starting at 0; not increasing; at or past the end.
    assert!(check_history(&[], 24.0, crh).is_err());
    let e = check_history(&[pt(1.0, 50.0, 20.0)], 24.0, crh).unwrap_err();
    assert_eq!((e.param, e.value), (Param::StorageTimeH, 1.0));
    let e = check_history(
        &[
            pt(0.0, 50.0, 20.0),
            pt(6.0, 50.0, 20.0),
            pt(6.0, 50.0, 20.0),
        ],
        24.0,
        crh,
    )
    .unwrap_err();
    assert_eq!((e.param, e.value), (Param::StorageTimeH, 6.0));
    assert!(check_history(&[pt(0.0, 50.0, 20.0), pt(24.0, 50.0, 20.0)], 24.0, crh).is_err());
    // Above the CRH; outside Table 3's temperatures.
    let e = check_history(&[pt(0.0, 80.0, 20.0)], 24.0, crh).unwrap_err();
    assert_eq!(
        (e.param, e.value, e.valid.max),
        (Param::RelativeHumidityPct, 80.0, crh)
    );
    assert!(check_history(&[pt(0.0, 50.0, 101.0)], 24.0, crh).is_err());
    assert!(check_below_crh(72.5, crh).is_ok() && check_below_crh(72.6, crh).is_err());
    // No storage at all: one point at t = 0 = storage time.
    assert!(check_history(&[pt(0.0, 50.0, 20.0)], 0.0, crh).is_ok());
}

#[test]
fn pieces_run_to_the_end_of_storage() {
    let h = [
        pt(0.0, 50.0, 20.0),
        pt(6.0, 60.0, 25.0),
        pt(10.0, 40.0, 15.0),
    ];
    let p: Vec<(f64, HistoryPoint)> = history::pieces(&h, 24.0).collect();
    let d: Vec<f64> = p.iter().map(|x| x.0).collect();
    assert_eq!(d, vec![6.0, 4.0, 14.0]);
    assert_eq!(p[1].1, h[1]);
}
