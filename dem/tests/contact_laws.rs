//! Contact laws against analytic solutions: Hertz duration and overlap,
//! restitution, energy conservation, sliding and rolling friction.

mod common;
use common::*;
use hygrobond_dem::law::{ContactModel, NormalLaw, RollingLaw, TangentialLaw};
use hygrobond_dem::state::{Wall, WallMotion, WallShape};
use hygrobond_dem::Vec3;

/// Two equal spheres approaching head-on at relative speed `v`; returns
/// (contact duration, maximum overlap, relative speed after).
fn head_on(model: ContactModel, e: f64, v: f64, dt: f64) -> (f64, f64, f64) {
    let mut w = world(material(e, 0.5, 0.0), model, dt, Vec3::zeros());
    let a = w.add_sphere(Vec3::new(-R - 1e-6, 0.0, 0.0), R, 0);
    let b = w.add_sphere(Vec3::new(R + 1e-6, 0.0, 0.0), R, 0);
    w.particles.vel[a] = Vec3::new(0.5 * v, 0.0, 0.0);
    w.particles.vel[b] = Vec3::new(-0.5 * v, 0.0, 0.0);
    let (mut t_in, mut t_out, mut max_overlap) = (None, None, 0.0f64);
    for _ in 0..2_000_000 {
        w.step();
        let overlap = 2.0 * R - (w.particles.pos[b] - w.particles.pos[a]).norm();
        if overlap > 0.0 && t_in.is_none() {
            t_in = Some(w.time);
        }
        max_overlap = max_overlap.max(overlap);
        if overlap <= 0.0 && t_in.is_some() {
            t_out = Some(w.time);
            break;
        }
    }
    let v_after = (w.particles.vel[b] - w.particles.vel[a]).x;
    (t_out.unwrap() - t_in.unwrap(), max_overlap, v_after)
}

/// Undamped Hertz collision: contact time and maximum overlap of the
/// analytic solution (Johnson 1985, sec. 11.4):
/// `delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5)`,
/// `t_c = 2 delta_max/v * integral_0^1 du / sqrt(1 - u^(5/2))`.
#[test]
fn hertz_contact_time_and_overlap() {
    let m = material(1.0, 0.5, 0.0);
    let mass = 1330.0 * 4.0 / 3.0 * std::f64::consts::PI * R.powi(3);
    let (m_eff, r_eff) = (0.5 * mass, 0.5 * R);
    let e_star = m.youngs_modulus / (2.0 * (1.0 - m.poisson_ratio.powi(2)));
    let v = 0.5;
    let delta_max = (15.0 * m_eff * v * v / (16.0 * e_star * r_eff.sqrt())).powf(0.4);
    // integral_0^1 (1 - u^2.5)^-1/2 du by substitution u = 1 - s^2 (smooth), Simpson.
    let n = 20_000;
    let f = |s: f64| {
        let u = 1.0 - s * s;
        if s == 0.0 {
            2.0 / 2.5f64.sqrt()
        } else {
            2.0 * s / (1.0 - u.powf(2.5)).sqrt()
        }
    };
    let h = 1.0 / n as f64;
    let integral: f64 = (0..=n)
        .map(|k| {
            let w = if k == 0 || k == n {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            w * f(k as f64 * h)
        })
        .sum::<f64>()
        * h
        / 3.0;
    let t_c = 2.0 * delta_max / v * integral;
    let dt = t_c / 2000.0;
    let (t, overlap, v_after) = head_on(ContactModel { ..hertz_only() }, 1.0, v, dt);
    // Time resolution: the contact is detected to within one step at each end.
    assert!((t - t_c).abs() <= 2.5 * dt, "t {t} vs {t_c}");
    // Leap-frog with 2000 steps per contact: overlap to ~1e-5 relative.
    assert!(
        (overlap / delta_max - 1.0).abs() < 1e-4,
        "overlap {overlap} vs {delta_max}"
    );
    // Energy conserved without damping: the rebound speed equals the approach speed.
    assert!((v_after / v - 1.0).abs() < 1e-5, "v after {v_after}");
}

#[test]
fn hertz_restitution_matches_target() {
    for e in [0.1, 0.3, 0.5, 0.7, 0.9] {
        for v in [0.1, 1.0] {
            let (t, _, v_after) = head_on(hertz_only(), e, v, 1e-7);
            let measured = v_after / v;
            // 1e-7 s against a contact of ~1e-4 s: time-step error below 0.5 %.
            assert!(
                (measured - e).abs() < 0.005,
                "e {e}, v {v}: measured {measured} (contact {t} s)"
            );
        }
    }
}

#[test]
fn linear_restitution_matches_target() {
    let model = ContactModel {
        normal: NormalLaw::LinearSpringDashpot {
            stiffness_n_m: 1.0e4,
        },
        tangential: TangentialLaw::None,
        rolling: RollingLaw::None,
    };
    for e in [0.2, 0.5, 0.8] {
        let (_, _, v_after) = head_on(model, e, 0.5, 2e-7);
        assert!(
            (v_after / 0.5 - e).abs() < 0.005,
            "e {e}: {}",
            v_after / 0.5
        );
    }
}

fn floor() -> Wall {
    Wall::new(
        WallShape::Plane {
            point: Vec3::zeros(),
            normal: Vec3::z(),
        },
        WallMotion::Fixed,
        0,
    )
}

/// A sphere launched without spin slides on a plane and decelerates at
/// `mu g` until it rolls (at `t = 2 v0 / (7 mu g)`).
#[test]
fn sliding_sphere_decelerates_at_mu_g() {
    let mu = 0.3;
    let g = 9.81;
    let model = ContactModel {
        normal: NormalLaw::Hertz,
        tangential: TangentialLaw::Mindlin,
        rolling: RollingLaw::None,
    };
    let mut w = world(material(0.3, mu, 0.0), model, 2e-6, Vec3::new(0.0, 0.0, -g));
    w.add_wall(floor());
    let s = w.add_sphere(Vec3::new(0.0, 0.0, R), R, 0);
    // Settle on the floor first.
    for _ in 0..50_000 {
        w.step();
    }
    let v0 = 1.0;
    w.particles.vel[s] = Vec3::new(v0, 0.0, 0.0);
    w.particles.omega[s] = Vec3::zeros();
    let t_roll = 2.0 * v0 / (7.0 * mu * g);
    let steps = (0.5 * t_roll / w.params.dt) as usize;
    let t0 = w.time;
    for _ in 0..steps {
        w.step();
    }
    let decel = (v0 - w.particles.vel[s].x) / (w.time - t0);
    // The normal force fluctuates slightly around m g after the reset; 1 %.
    assert!(
        (decel / (mu * g) - 1.0).abs() < 0.01,
        "deceleration {decel} vs {}",
        mu * g
    );
}

/// A sphere rolling on a plane with its rolling torque fully mobilised
/// (`mu_r R m g`) decelerates at `5/7 mu_r g` (solid sphere, no slip).
#[test]
fn rolling_sphere_decelerates_as_the_rolling_law_says() {
    let mu_r = 0.05;
    let g = 9.81;
    let mut w = world(
        material(0.3, 0.8, mu_r),
        ContactModel::hertz_mindlin(),
        2e-6,
        Vec3::new(0.0, 0.0, -g),
    );
    w.add_wall(floor());
    let s = w.add_sphere(Vec3::new(0.0, 0.0, R), R, 0);
    for _ in 0..50_000 {
        w.step();
    }
    let v0 = 0.5;
    // Rolling without slip: omega = v/R about -y for motion along +x... (omega x (-R z) = v x).
    w.particles.vel[s] = Vec3::new(v0, 0.0, 0.0);
    w.particles.omega[s] = Vec3::new(0.0, v0 / R, 0.0);
    // Let the rolling spring reach its limit, then measure over 0.2 s.
    for _ in 0..5_000 {
        w.step();
    }
    let (t0, v1) = (w.time, w.particles.vel[s].x);
    for _ in 0..100_000 {
        w.step();
    }
    let decel = (v1 - w.particles.vel[s].x) / (w.time - t0);
    let expected = 5.0 / 7.0 * mu_r * g;
    assert!(
        (decel / expected - 1.0).abs() < 0.02,
        "deceleration {decel} vs {expected}"
    );
}
