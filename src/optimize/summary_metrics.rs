//! The suspension summary (CONVENTIONS §11) in the hardpoint optimization
//! (issue 19): any summary metric as an objective
//! (`[[objectives]] name = "roll_steer_axle_deg_per_deg"`) or bounded as a
//! constraint (`[constraints] summary = ["anti_dive_pct >= 10"]`). A metric
//! is named as summary.csv names it, or without its unit suffix where that
//! names one metric only (`roll_steer_axle`). Its value is taken from the
//! candidate's own summary, with the design file's `[vehicle]` inputs; the
//! summary is computed only when a summary objective or bound is configured.

use crate::field::significant;
use crate::kinematics::summary::{metric_name, SUMMARY_METRIC_NAMES};
use crate::kinematics::{Design, Summary};

/// The summary's rows that are not properties of the hardpoints: the
/// wheelbase is the vehicle input L, echoed.
const NOT_OPTIMIZABLE: [&str; 1] = ["wheelbase_mm"];

/// The summary metrics an objective or a bound may name, in summary.csv order.
pub fn optimizable_metrics() -> impl Iterator<Item = &'static str> {
    SUMMARY_METRIC_NAMES
        .into_iter()
        .filter(|m| !NOT_OPTIMIZABLE.contains(m))
}

/// The optimizable metric `name` names ([`metric_name`]: a full name, or
/// a name without its unit suffix when exactly one metric has it).
pub fn resolve_metric(name: &str) -> Option<&'static str> {
    metric_name(name).filter(|m| !NOT_OPTIMIZABLE.contains(m))
}

/// The names an objective or a bound may give, for messages.
pub fn metric_names() -> String {
    optimizable_metrics().collect::<Vec<_>>().join(", ")
}

/// Which side of its bound a metric must stay on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BoundOp {
    /// `>=`: at least the bound.
    AtLeast,
    /// `<=`: at most the bound.
    AtMost,
}

impl BoundOp {
    pub fn symbol(self) -> &'static str {
        match self {
            BoundOp::AtLeast => ">=",
            BoundOp::AtMost => "<=",
        }
    }
}

/// One bound on a summary metric, `anti_dive_pct >= 10`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SummaryBound {
    /// The metric's full name.
    pub metric: &'static str,
    pub op: BoundOp,
    pub bound: f64,
}

impl std::fmt::Display for SummaryBound {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} {} {}", self.metric, self.op.symbol(), self.bound)
    }
}

impl SummaryBound {
    /// Parses `"METRIC >= BOUND"` or `"METRIC <= BOUND"`; the error is what
    /// is expected (the caller names the key and the value).
    pub fn parse(text: &str) -> Result<SummaryBound, String> {
        let form = "\"METRIC >= BOUND\" or \"METRIC <= BOUND\" (e.g. \"anti_dive_pct >= 10\")";
        let (name, op, bound) = match (text.split_once(">="), text.split_once("<=")) {
            (Some((n, b)), None) => (n, BoundOp::AtLeast, b),
            (None, Some((n, b))) => (n, BoundOp::AtMost, b),
            _ => return Err(format!("{form}, with one >= or <=")),
        };
        let (name, bound) = (name.trim(), bound.trim());
        let metric = resolve_metric(name).ok_or_else(|| {
            format!(
                "{form}: METRIC (`{name}` is not one) is one of {}",
                metric_names()
            )
        })?;
        let bound = bound
            .parse::<f64>()
            .ok()
            .filter(|b| b.is_finite())
            .ok_or_else(|| {
                format!("{form}: BOUND (`{bound}` is not one) a finite number in the metric's unit")
            })?;
        Ok(SummaryBound { metric, op, bound })
    }

    /// How far `value` lies beyond the bound (> 0 when broken, else <= 0).
    pub fn excess(&self, value: f64) -> f64 {
        match self.op {
            BoundOp::AtLeast => self.bound - value,
            BoundOp::AtMost => value - self.bound,
        }
    }

    /// What a summary that breaks the bound has, and the excess divided by
    /// `scale` (> 0); `None` when the bound holds. A summary without the
    /// metric breaks it by 1.
    pub fn breach(&self, summary: &Summary, scale: f64) -> Option<(String, f64)> {
        let Some(metric) = summary.metric(self.metric) else {
            return Some((format!("{} not in the design's summary", self.metric), 1.0));
        };
        let excess = self.excess(metric.value);
        (excess > 0.0).then(|| {
            let found = format!(
                "{} = {} {}, not {} {}",
                self.metric,
                significant(metric.value),
                metric.unit,
                self.op.symbol(),
                self.bound
            );
            (found, excess / scale)
        })
    }

    /// The scale of the bound's excess for a design whose original value
    /// is `original`: the larger of |bound| and the original's distance to
    /// it (never below 1e-6 of the metric's unit).
    pub fn scale(&self, original: f64) -> f64 {
        self.bound
            .abs()
            .max((original - self.bound).abs())
            .max(1e-6)
    }
}

/// Why `design`, whose summary is `summary`, has no value of `metric`:
/// the vehicle inputs it lacks, or its axle's summary not holding it.
/// `None` when the summary has it. Phrased after "expected ".
pub fn unavailable(design: &Design, summary: &Summary, metric: &str) -> Option<String> {
    if summary.metric(metric).is_some() {
        return None;
    }
    if let Some(m) = summary.missing.iter().find(|m| m.name == metric) {
        return Some(format!(
            "a summary metric design `{}` has: {metric} needs the vehicle input{} {} (add {} to the design file's [vehicle] table)",
            design.name,
            if m.needs.len() > 1 { "s" } else { "" },
            m.needs.join(", "),
            if m.needs.len() > 1 { "them" } else { "it" },
        ));
    }
    Some(format!(
        "a summary metric design `{}` has (a {} axle's summary holds {})",
        design.name,
        design.axle.name(),
        summary
            .metrics
            .iter()
            .map(|m| m.name)
            .filter(|m| !NOT_OPTIMIZABLE.contains(m))
            .collect::<Vec<_>>()
            .join(", ")
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::summary::base_name;

    #[test]
    fn short_names_resolve_only_where_one_metric_has_them() {
        assert_eq!(
            resolve_metric("roll_steer_axle"),
            Some("roll_steer_axle_deg_per_deg")
        );
        assert_eq!(resolve_metric("anti_dive_pct"), Some("anti_dive_pct"));
        assert_eq!(resolve_metric("anti_dive"), Some("anti_dive_pct"));
        assert_eq!(resolve_metric("wheelbase_mm"), None);
        assert_eq!(resolve_metric("roll_steer"), None);
        // Every base name is one metric's: each short name resolves to its own.
        for m in optimizable_metrics() {
            assert_eq!(resolve_metric(base_name(m)), Some(m), "{m}");
        }
    }

    #[test]
    fn bounds_parse_with_either_operator_and_measure_their_excess() {
        let b = SummaryBound::parse("anti_dive_pct >= 10").unwrap();
        assert_eq!(
            (b.metric, b.op, b.bound),
            ("anti_dive_pct", BoundOp::AtLeast, 10.0)
        );
        // -4.0674 % (CHECK-VALUES) is 14.0674 below the bound.
        assert!((b.excess(-4.0674) - 14.0674).abs() < 1e-12);
        assert!(b.excess(12.0) < 0.0);
        assert_eq!(b.scale(-4.0674), 14.0674);
        let b = SummaryBound::parse("  roll_steer_axle<=-0.1 ").unwrap();
        assert_eq!(
            (b.metric, b.op, b.bound),
            ("roll_steer_axle_deg_per_deg", BoundOp::AtMost, -0.1)
        );
        assert_eq!(b.to_string(), "roll_steer_axle_deg_per_deg <= -0.1");
        assert!((b.excess(-0.216997) + 0.116997).abs() < 1e-12);
        for (text, hint) in [
            ("anti_dive_pct > 10", "one >= or <="),
            ("anti_dive_pct >= 10 <= 20", "one >= or <="),
            ("anti_dve_pct >= 10", "`anti_dve_pct` is not one"),
            ("anti_dive_pct >= ten", "`ten` is not one"),
            ("anti_dive_pct >= inf", "`inf` is not one"),
        ] {
            let e = SummaryBound::parse(text).unwrap_err();
            assert!(
                e.contains(hint) && e.contains("METRIC >= BOUND"),
                "{text}: {e}"
            );
        }
    }
}
