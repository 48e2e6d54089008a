//! Design constraints of the hardpoint optimization (`[constraints]`): the
//! seed paper optimizes "based on structural limitations and constraint
//! equations of alignment parameters" (its abstract and section 2.2) but
//! gives no numbers; its equations (1)-(4) (rigid links, the spin axis
//! normal to the wheel plane) hold by construction in the kinematic
//! solver. The structural limits and alignment limits below are checked
//! on every candidate that assembles; a design that breaks one is
//! infeasible, with a violation in (0, 1e-3) (below every assembly failure,
//! whose violations start at 1e-3), so the GA ranks it below every feasible
//! design and NSGA-II's constrained domination (Deb et al. 2002) prefers
//! the smaller violation.
//!
//! Defaults (`Constraints::paper`), each derived from the paper design
//! (paper-original, over the paper's bump sweep -30..30 mm) and its
//! optimized design (Table 3), and loose enough for the paper's +-10 mm
//! bounds:
//! - inner points (the four arm pivots, the inner tie-rod point) at y > 0
//!   (CONVENTIONS §1: y outboard, 0 on the centre line) and inboard of the
//!   outer point of their link (y below the ball joint's / outer tie-rod
//!   point's y);
//! - every link (the four arm legs, the tie rod) at least 100 mm long (the
//!   paper's are 301-400 mm; +-10 mm bounds change them by < 15 mm);
//! - |wheelbase change| over the sweep <= 5 mm (paper-original 0.66 mm,
//!   paper-optimized 1.33 mm);
//! - caster range <= 1 deg (paper-original 0.006 deg) and KPI range
//!   <= 3 deg (paper-original 1.00 deg, paper-optimized 1.23 deg) over the
//!   sweep;
//! - |static scrub radius| <= 80 mm (paper-original 38.9 mm);
//! - static toe, camber, caster and KPI within 0.5 deg of the original's.
//!
//! Bounds on suspension-summary metrics (`summary = ["anti_dive_pct >= 10"]`,
//! [`super::summary_metrics`]) are none by default. Unlike the limits
//! above, the original design need not meet them: a bound it breaks is
//! what the search is asked to reach.

use crate::field::FieldError;
use crate::kinematics::{BumpSweep, Design, Hardpoint, Quantity, Summary};

use super::summary_metrics::SummaryBound;

/// The limits (see the module docs for the defaults and why).
#[derive(Debug, Clone, PartialEq)]
pub struct Constraints {
    /// Inner points at y > 0 and inboard (smaller y) of their link's outer point.
    pub inner_points_inboard: bool,
    /// Shortest allowed link (arm leg, tie rod), mm.
    pub min_link_length_mm: f64,
    /// Largest allowed |wheelbase change| over the bump sweep, mm.
    pub max_wheelbase_change_mm: f64,
    /// Largest allowed caster range over the bump sweep, deg.
    pub max_caster_range_deg: f64,
    /// Largest allowed KPI range over the bump sweep, deg.
    pub max_kpi_range_deg: f64,
    /// Largest allowed |static scrub radius|, mm.
    pub max_scrub_radius_mm: f64,
    /// Static toe, camber, caster and KPI within +- this of the original's, deg.
    pub static_tolerance_deg: f64,
    /// Bounds on suspension-summary metrics (CONVENTIONS §11).
    pub summary: Vec<SummaryBound>,
}

impl Default for Constraints {
    fn default() -> Self {
        Self::paper()
    }
}

/// The links checked: (inner point, outer point, name).
const LINKS: [(Hardpoint, Hardpoint, &str); 5] = [
    (
        Hardpoint::LowerFrontPivot,
        Hardpoint::LowerBallJoint,
        "lower front leg",
    ),
    (
        Hardpoint::LowerRearPivot,
        Hardpoint::LowerBallJoint,
        "lower rear leg",
    ),
    (
        Hardpoint::UpperFrontPivot,
        Hardpoint::UpperBallJoint,
        "upper front leg",
    ),
    (
        Hardpoint::UpperRearPivot,
        Hardpoint::UpperBallJoint,
        "upper rear leg",
    ),
    (Hardpoint::TieRodInner, Hardpoint::TieRodOuter, "tie rod"),
];

/// The static alignment kept near the original's.
const STATIC: [(Quantity, &str); 4] = [
    (Quantity::Toe, "toe"),
    (Quantity::Camber, "camber"),
    (Quantity::Caster, "caster"),
    (Quantity::Kpi, "KPI"),
];

/// The original design's static alignment (toe, camber, caster, KPI, deg),
/// the reference of `static_tolerance_deg`.
pub fn static_alignment(sweep: &BumpSweep) -> Vec<Option<f64>> {
    STATIC.iter().map(|(q, _)| sweep.static_value(*q)).collect()
}

/// One broken limit: its key, what was found, and the excess relative to
/// the limit's scale (> 0).
#[derive(Debug, Clone, PartialEq)]
pub struct Breach {
    pub key: &'static str,
    pub found: String,
    pub excess: f64,
}

impl Constraints {
    /// The defaults of the module docs.
    pub fn paper() -> Constraints {
        Constraints {
            inner_points_inboard: true,
            min_link_length_mm: 100.0,
            max_wheelbase_change_mm: 5.0,
            max_caster_range_deg: 1.0,
            max_kpi_range_deg: 3.0,
            max_scrub_radius_mm: 80.0,
            static_tolerance_deg: 0.5,
            summary: Vec::new(),
        }
    }

    /// Every limit finite and > 0 (a limit of 0 no design meets). The
    /// error's key is the limit's name.
    pub fn validate(&self) -> Result<(), FieldError> {
        for (key, v) in [
            ("min_link_length_mm", self.min_link_length_mm),
            ("max_wheelbase_change_mm", self.max_wheelbase_change_mm),
            ("max_caster_range_deg", self.max_caster_range_deg),
            ("max_kpi_range_deg", self.max_kpi_range_deg),
            ("max_scrub_radius_mm", self.max_scrub_radius_mm),
            ("static_tolerance_deg", self.static_tolerance_deg),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(FieldError::new(key, v.to_string(), "a finite number > 0"));
            }
        }
        for (i, b) in self.summary.iter().enumerate() {
            if !b.bound.is_finite() {
                return Err(FieldError::new(
                    format!("summary[{i}]"),
                    format!("\"{b}\""),
                    "a finite bound",
                ));
            }
        }
        Ok(())
    }

    /// The limits `design` (with its bump sweep) breaks; empty when it
    /// meets them all. `original_static` is [`static_alignment`] of the
    /// original design.
    pub fn breaches(
        &self,
        design: &Design,
        sweep: &BumpSweep,
        original_static: &[Option<f64>],
    ) -> Vec<Breach> {
        let mut out = Vec::new();
        fn over(out: &mut Vec<Breach>, key: &'static str, found: String, value: f64, limit: f64) {
            if value > limit {
                out.push(Breach {
                    key,
                    found,
                    excess: (value - limit) / limit,
                });
            }
        }
        let hp = &design.hardpoints;
        for (inner, outer, name) in LINKS {
            let (Some(a), Some(b)) = (hp.get(inner), hp.get(outer)) else {
                continue;
            };
            let length = (b - a).norm();
            let min = self.min_link_length_mm;
            if length < min {
                out.push(Breach {
                    key: "min_link_length_mm",
                    found: format!("{name} {length:.1} mm < {min} mm"),
                    excess: (min - length) / min,
                });
            }
            if self.inner_points_inboard {
                // y > 0: scale 1 mm beyond the centre line.
                if a.y <= 0.0 {
                    out.push(Breach {
                        key: "inner_points_inboard",
                        found: format!(
                            "{} at y = {:.1} mm, not outboard of the centre line",
                            inner.name(),
                            a.y
                        ),
                        excess: 1.0 - a.y.min(0.0) / 100.0,
                    });
                }
                if a.y >= b.y {
                    out.push(Breach {
                        key: "inner_points_inboard",
                        found: format!(
                            "{} at y = {:.1} mm, not inboard of {} (y = {:.1} mm)",
                            inner.name(),
                            a.y,
                            outer.name(),
                            b.y
                        ),
                        excess: 1.0 + (a.y - b.y) / 100.0,
                    });
                }
            }
        }
        let abs_max =
            |q: Quantity| -> Option<f64> { Some(sweep.max(q)?.abs().max(sweep.min(q)?.abs())) };
        if let Some(w) = abs_max(Quantity::WheelbaseChange) {
            let l = self.max_wheelbase_change_mm;
            over(
                &mut out,
                "max_wheelbase_change_mm",
                format!("wheelbase change {w:.2} mm > {l} mm"),
                w,
                l,
            );
        }
        if let Some(r) = sweep.range(Quantity::Caster) {
            let l = self.max_caster_range_deg;
            over(
                &mut out,
                "max_caster_range_deg",
                format!("caster range {r:.3} deg > {l} deg"),
                r,
                l,
            );
        }
        if let Some(r) = sweep.range(Quantity::Kpi) {
            let l = self.max_kpi_range_deg;
            over(
                &mut out,
                "max_kpi_range_deg",
                format!("KPI range {r:.3} deg > {l} deg"),
                r,
                l,
            );
        }
        if let Some(s) = sweep.static_value(Quantity::ScrubRadius) {
            let l = self.max_scrub_radius_mm;
            over(
                &mut out,
                "max_scrub_radius_mm",
                format!("scrub radius {s:.1} mm beyond +-{l} mm"),
                s.abs(),
                l,
            );
        }
        for ((q, label), o) in STATIC.iter().zip(original_static) {
            if let (Some(v), Some(o)) = (sweep.static_value(*q), o) {
                let (d, l) = ((v - o).abs(), self.static_tolerance_deg);
                over(
                    &mut out,
                    "static_tolerance_deg",
                    format!("static {label} {v:.3} deg, {d:.3} deg from the original's {o:.3}"),
                    d,
                    l,
                );
            }
        }
        out
    }

    /// The summary bounds `summary` breaks, each excess divided by its
    /// bound's scale (`scales`, one per bound: [`SummaryBound::scale`] of
    /// the original design's value).
    pub fn summary_breaches(&self, summary: &Summary, scales: &[f64]) -> Vec<Breach> {
        self.summary
            .iter()
            .zip(scales)
            .filter_map(|(b, &scale)| b.breach(summary, scale))
            .map(|(found, excess)| Breach {
                key: "summary",
                found,
                excess,
            })
            .collect()
    }

    /// The violation of a set of breaches for the engine: in (0, 1e-3),
    /// growing with the summed relative excess. A design that assembles but
    /// breaks a limit is thus closer to feasible than any design that fails
    /// to assemble (violations >= 1e-3). `None` when nothing is broken.
    pub fn violation(breaches: &[Breach]) -> Option<(f64, String)> {
        if breaches.is_empty() {
            return None;
        }
        let v: f64 = breaches.iter().map(|b| b.excess.max(1e-12)).sum();
        let reason = breaches
            .iter()
            .map(|b| format!("constraints.{}: {}", b.key, b.found))
            .collect::<Vec<_>>()
            .join("; ");
        Some((1e-3 * (v / (1.0 + v)).max(1e-12), reason))
    }
}
