//! Damping that gives a target coefficient of restitution: the dashpots
//! of Tsuji, Tanaka & Ishida (1992) and of the linear spring, and the exact
//! map from restitution to their coefficients.
//!
//! For Hertz contacts with damping force `-eta sqrt(K m*) delta^(1/4) d(delta)/dt`
//! (`K = 4/3 E* sqrt(R*)`, Tsuji et al. 1992) and for linear springs with
//! `-2 zeta sqrt(k m*) d(delta)/dt`, the restitution coefficient does not
//! depend on impact velocity, masses or stiffness: in dimensionless form a
//! collision is `X'' = -X^p - c X^q X'` with `X(0) = 0`, `X'(0) = 1`, the
//! total force clamped at zero (no attraction from the dashpot), and
//! `e = -X'` when `X` returns to 0. `c(e)` is found once by bisection on a
//! fourth-order Runge-Kutta solution of that equation, so the simulated
//! restitution equals the target (to the collision's time-step error),
//! rather than the approximate closed forms used by many codes.

/// The Hertz dashpot of Tsuji et al. (1992),
/// `eta sqrt(K m*) delta^(1/4) d(delta)/dt` (N), with `root_delta = sqrt(delta)`
/// and `K = 4/3 E* sqrt(R*)`.
#[inline(always)]
pub fn hertz_dashpot(eta: f64, k: f64, m_eff: f64, root_delta: f64, rate: f64) -> f64 {
    eta * (k * m_eff).sqrt() * root_delta.sqrt() * rate
}

/// The linear dashpot `2 zeta sqrt(k m*) d(delta)/dt` (N).
#[inline(always)]
pub fn linear_dashpot(two_zeta: f64, k: f64, m_eff: f64, rate: f64) -> f64 {
    two_zeta * (k * m_eff).sqrt() * rate
}

/// Exponents `(p, q)` of the dimensionless collision.
#[derive(Debug, Clone, Copy)]
pub enum Law {
    /// Hertz: `p = 3/2`, `q = 1/4`; returns `eta`.
    Hertz,
    /// Linear: `p = 1`, `q = 0`; returns `2 zeta`.
    Linear,
}

fn accel(law: Law, c: f64, x: f64, v: f64) -> f64 {
    let x = x.max(0.0);
    let (elastic, visc) = match law {
        Law::Hertz => (x * x.sqrt(), c * x.sqrt().sqrt() * v),
        Law::Linear => (x, c * v),
    };
    -(elastic + visc).max(0.0)
}

/// One fourth-order Runge-Kutta step of length `h` from `(x, v)`.
fn rk4(law: Law, c: f64, x: f64, v: f64, h: f64) -> (f64, f64) {
    let (k1x, k1v) = (v, accel(law, c, x, v));
    let (k2x, k2v) = (
        v + 0.5 * h * k1v,
        accel(law, c, x + 0.5 * h * k1x, v + 0.5 * h * k1v),
    );
    let (k3x, k3v) = (
        v + 0.5 * h * k2v,
        accel(law, c, x + 0.5 * h * k2x, v + 0.5 * h * k2v),
    );
    let (k4x, k4v) = (v + h * k3v, accel(law, c, x + h * k3x, v + h * k3v));
    (
        x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x),
        v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v),
    )
}

/// Restitution coefficient of the dimensionless collision with damping `c`.
pub fn restitution_of(law: Law, c: f64) -> f64 {
    let h = 1.0e-3;
    let (mut x, mut v) = (0.0f64, 1.0f64);
    for _ in 0..200_000 {
        let (xn, vn) = rk4(law, c, x, v, h);
        if xn <= 0.0 && vn < 0.0 {
            // Contact ends inside this step: find the partial step that
            // lands on X = 0 by bisection, and take the velocity there.
            let (mut a, mut b) = (0.0, h);
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                if rk4(law, c, x, v, m).0 > 0.0 {
                    a = m;
                } else {
                    b = m;
                }
            }
            return -rk4(law, c, x, v, 0.5 * (a + b)).1;
        }
        x = xn;
        v = vn;
    }
    0.0
}

/// Damping coefficient `c` (`eta` for Hertz, `2 zeta` for linear) that gives
/// restitution `e` in `(0, 1]`. `e = 1` gives 0.
pub fn damping_for(law: Law, e: f64) -> f64 {
    if e >= 1.0 {
        return 0.0;
    }
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    while restitution_of(law, hi) > e {
        hi *= 2.0;
        if hi > 1e3 {
            break;
        }
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if restitution_of(law, mid) > e {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn undamped_collision_is_elastic() {
        // RK4 with h = 1e-3 over a contact of duration ~3.2: error ~1e-12.
        assert!((restitution_of(Law::Hertz, 0.0) - 1.0).abs() < 1e-9);
        assert!((restitution_of(Law::Linear, 0.0) - 1.0).abs() < 1e-9);
    }

    #[test]
    fn linear_matches_closed_form_without_clamp_effect_at_light_damping() {
        // For the linear spring-dashpot the unclamped solution is
        // e = exp(-zeta pi / sqrt(1 - zeta^2)); the clamp changes it only
        // slightly at light damping (the force turns attractive late).
        let e = 0.9;
        let zeta = -f64::ln(e) / (std::f64::consts::PI.powi(2) + f64::ln(e).powi(2)).sqrt();
        let c = damping_for(Law::Linear, e);
        assert!(
            (c / (2.0 * zeta) - 1.0).abs() < 0.05,
            "c {c} vs 2 zeta {}",
            2.0 * zeta
        );
        assert!((restitution_of(Law::Linear, c) - e).abs() < 1e-9);
    }
}
