//! The safeguarded secant search of the calibration, in logarithms: find
//! `x` in `[lo, hi]` with `f(x)` within a relative `tol` of a target, where
//! `ln f` is close to linear in `ln x` (a power law) but each evaluation is
//! a whole simulation.
//!
//! The first step uses a model slope `d ln f / d ln x`; later steps the
//! secant of the last two probes (the model's slope where the secant has the
//! wrong sign or is flat). Once the target has been straddled the search
//! keeps the bracket and bisects (in the log) whenever the secant step
//! leaves it; before that a step is at most a factor 100. A step that lands
//! on a probe already made at `lo` or `hi` means the target is beyond the
//! range there: the caller's error for that side.

use crate::error::CliError;

struct Probe {
    u: f64,
    g: f64,
}

/// What a search looks for and how it reports failures.
pub struct Search<'a> {
    pub target: f64,
    pub lo: f64,
    pub hi: f64,
    pub tol: f64,
    pub max_iter: usize,
    /// Error text when the target lies beyond `lo` or `hi`.
    pub beyond_lo: &'a dyn Fn(f64, f64) -> CliError,
    pub beyond_hi: &'a dyn Fn(f64, f64) -> CliError,
}

impl Search<'_> {
    fn g(&self, f: f64) -> f64 {
        (f.max(1e-9 * self.target) / self.target).ln()
    }

    fn done(&self, f: f64) -> bool {
        (f / self.target - 1.0).abs() <= self.tol
    }

    /// Find x with `eval(x)` within `tol` of the target, starting at `x0`
    /// (already evaluated to `f0`) with the assumed slope
    /// `d ln f / d ln x` for the first step. Returns `(x, f)`.
    pub fn run(
        &self,
        x0: f64,
        f0: f64,
        slope0: f64,
        eval: &mut dyn FnMut(f64) -> Result<f64, CliError>,
    ) -> Result<(f64, f64), CliError> {
        if self.done(f0) {
            return Ok((x0, f0));
        }
        let (ulo, uhi) = (self.lo.ln(), self.hi.ln());
        let max_step = 100f64.ln();
        let mut probes = vec![Probe {
            u: x0.ln(),
            g: self.g(f0),
        }];
        let mut best = (x0, f0);
        for _ in 0..self.max_iter {
            let last = &probes[probes.len() - 1];
            // Bracket: the closest probes on either side of the target.
            let below = probes
                .iter()
                .filter(|p| p.g < 0.0)
                .max_by(|a, b| a.g.total_cmp(&b.g));
            let above = probes
                .iter()
                .filter(|p| p.g > 0.0)
                .min_by(|a, b| a.g.total_cmp(&b.g));
            let slope = if probes.len() >= 2 {
                let prev = &probes[probes.len() - 2];
                let s = (last.g - prev.g) / (last.u - prev.u);
                // A secant with the wrong sign (or flat) is noise: keep the model's.
                if s.is_finite() && s * slope0 > 0.0 {
                    s
                } else {
                    slope0
                }
            } else {
                slope0
            };
            let mut u = last.u - last.g / slope;
            match (below, above) {
                (Some(a), Some(b)) => {
                    let (l, h) = (a.u.min(b.u), a.u.max(b.u));
                    if !(u > l && u < h) {
                        u = 0.5 * (l + h);
                    }
                }
                _ => {
                    u = u.clamp(last.u - max_step, last.u + max_step);
                }
            }
            let u = u.clamp(ulo, uhi);
            if probes.iter().any(|p| (p.u - u).abs() < 1e-12) {
                // The step lands on a probe already made: the target is
                // beyond the search range on that side.
                let f = self.target * last.g.exp();
                return Err(if (u - ulo).abs() < 1e-12 {
                    (self.beyond_lo)(u.exp(), f)
                } else if (u - uhi).abs() < 1e-12 {
                    (self.beyond_hi)(u.exp(), f)
                } else {
                    CliError::new(format!(
                        "the search stalled at {} (strength {f} Pa, target {} Pa)",
                        u.exp(),
                        self.target
                    ))
                });
            }
            let x = u.exp();
            let f = eval(x)?;
            if (f / self.target - 1.0).abs() < (best.1 / self.target - 1.0).abs() {
                best = (x, f);
            }
            if self.done(f) {
                return Ok((x, f));
            }
            probes.push(Probe { u, g: self.g(f) });
        }
        Err(CliError::new(format!(
            "no parameter within --rel-tol {} after --max-iterations {} simulations; best: {} gives {} Pa for a target of {} Pa",
            self.tol, self.max_iter, best.0, best.1, self.target
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn beyond(side: &'static str) -> impl Fn(f64, f64) -> CliError {
        move |x, f| CliError::new(format!("beyond {side}: x {x}, f {f}"))
    }

    fn search<'a>(
        target: f64,
        lo: &'a dyn Fn(f64, f64) -> CliError,
        hi: &'a dyn Fn(f64, f64) -> CliError,
    ) -> Search<'a> {
        Search {
            target,
            lo: 1e-3,
            hi: 1e3,
            tol: 1e-3,
            max_iter: 12,
            beyond_lo: lo,
            beyond_hi: hi,
        }
    }

    #[test]
    fn an_exact_power_law_is_solved_in_one_step_with_its_slope() {
        let (lo, hi) = (beyond("lo"), beyond("hi"));
        let s = search(8.0, &lo, &hi);
        let mut calls = 0;
        let f = |x: f64| 2.0 * x.powf(1.5);
        let (x, fx) = s
            .run(1.0, f(1.0), 1.5, &mut |x| {
                calls += 1;
                Ok(f(x))
            })
            .unwrap();
        // x = (8/2)^(1/1.5); one step with the exact slope lands on it.
        assert_eq!(calls, 1);
        assert!((x / 4f64.powf(1.0 / 1.5) - 1.0).abs() < 1e-12);
        assert!((fx / 8.0 - 1.0).abs() <= 1e-3);
    }

    #[test]
    fn a_wrong_model_slope_still_converges_by_secant_and_bisection() {
        let (lo, hi) = (beyond("lo"), beyond("hi"));
        let s = search(50.0, &lo, &hi);
        // Saturating response, far from the model's slope of 3.
        let f = |x: f64| 100.0 * x / (1.0 + x);
        let mut calls = 0;
        let (x, fx) = s
            .run(0.1, f(0.1), 3.0, &mut |x| {
                calls += 1;
                Ok(f(x))
            })
            .unwrap();
        assert!((fx / 50.0 - 1.0).abs() <= 1e-3, "f = {fx} at x = {x}");
        assert!(calls <= 12);
    }

    #[test]
    fn a_target_already_met_costs_no_evaluation() {
        let (lo, hi) = (beyond("lo"), beyond("hi"));
        let s = search(10.0, &lo, &hi);
        let r = s.run(2.0, 10.005, 1.0, &mut |_| panic!("no evaluation"));
        assert_eq!(r.unwrap(), (2.0, 10.005));
    }

    #[test]
    fn an_unreachable_target_names_the_side_it_lies_beyond() {
        let (lo, hi) = (beyond("lo"), beyond("hi"));
        let s = search(1e6, &lo, &hi);
        // f is capped at 10: no x up to hi = 1e3 reaches 1e6.
        let f = |x: f64| x.min(10.0);
        let e = s.run(1.0, f(1.0), 1.0, &mut |x| Ok(f(x))).unwrap_err();
        assert!(e.to_string().starts_with("beyond hi"), "{e}");
        let s = search(1e-9, &lo, &hi);
        let f = |x: f64| x.max(0.5);
        let e = s.run(1.0, f(1.0), 1.0, &mut |x| Ok(f(x))).unwrap_err();
        assert!(e.to_string().starts_with("beyond lo"), "{e}");
    }

    #[test]
    fn the_iteration_limit_reports_the_best_probe() {
        let (lo, hi) = (beyond("lo"), beyond("hi"));
        let mut s = search(50.0, &lo, &hi);
        s.max_iter = 1;
        let f = |x: f64| 100.0 * x / (1.0 + x);
        let e = s.run(0.1, f(0.1), 3.0, &mut |x| Ok(f(x))).unwrap_err();
        assert!(e.to_string().contains("--max-iterations 1"), "{e}");
    }
}
