//! Piecewise-linear characteristics (CONVENTIONS §7): a damper's force
//! against its velocity along the coil-over axis, a stop's force against
//! its compression. Linear through the points, extended beyond the first
//! and the last point with the first and the last segment's slope.

use crate::field::FieldError;

/// A piecewise-linear curve through points of strictly increasing x.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// The points, each with the line of the segment it starts (the last
    /// point: the last segment's), one allocation for [`Curve::at`].
    nodes: Vec<Node>,
}

/// A point of a curve and the line y = intercept + slope x of the segment
/// from it to the next point (the last point repeats the last segment's).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Node {
    x: f64,
    y: f64,
    slope: f64,
    intercept: f64,
}

/// The largest number of points a curve may have.
pub const MAX_CURVE_POINTS: usize = 10_000;

/// A list of points as a message shows it: `[[0, 0], [1, 500]]`.
pub fn points_text(points: &[(f64, f64)]) -> String {
    let inner: Vec<String> = points.iter().map(|(x, y)| format!("[{x}, {y}]")).collect();
    format!("[{}]", inner.join(", "))
}

impl Curve {
    /// A curve through `points` (x strictly increasing, all finite, at least
    /// two); the error names `key`.
    pub fn new(key: &str, points: &[(f64, f64)]) -> Result<Curve, FieldError> {
        let bad = |expected: String| FieldError::new(key, points_text(points), expected);
        if points.len() < 2 || points.len() > MAX_CURVE_POINTS {
            return Err(bad(format!(
                "2 to {MAX_CURVE_POINTS} points [x, y] (piecewise linear through them)"
            )));
        }
        if let Some(p) = points
            .iter()
            .find(|(x, y)| !(x.is_finite() && y.is_finite()))
        {
            return Err(bad(format!("finite numbers ([{}, {}] is not)", p.0, p.1)));
        }
        if let Some(w) = points.windows(2).find(|w| w[1].0 <= w[0].0) {
            return Err(bad(format!(
                "points sorted by strictly increasing first value ({} is followed by {})",
                w[0].0, w[1].0
            )));
        }
        Ok(Curve::from_xy(
            points.iter().map(|p| p.0).collect(),
            points.iter().map(|p| p.1).collect(),
        ))
    }

    /// A damper characteristic: force (N, + compression) against velocity
    /// (m/s, + compression) through (0, 0), never falling as V rises.
    pub fn damper(key: &str, points: &[(f64, f64)]) -> Result<Curve, FieldError> {
        let c = Curve::new(key, points)?;
        let bad = |expected: &str| FieldError::new(key, points_text(points), expected);
        if !points.contains(&(0.0, 0.0)) {
            return Err(bad(
                "a damper curve through [0, 0] (no force at rest), velocity in m/s and force in N, + in compression",
            ));
        }
        if let Some(w) = points.windows(2).find(|w| w[1].1 < w[0].1) {
            return Err(bad(&format!(
                "a force that never falls as the velocity rises ({} N at {} m/s, then {} N at {} m/s)",
                w[0].1, w[0].0, w[1].1, w[1].0
            )));
        }
        Ok(c)
    }

    /// A linear damper of `rate` (N s/m) as a curve.
    pub fn linear(rate: f64) -> Curve {
        Curve::from_xy(vec![-1.0, 0.0, 1.0], vec![-rate, 0.0, rate])
    }

    /// From at least two points of strictly increasing `x`.
    fn from_xy(x: Vec<f64>, y: Vec<f64>) -> Curve {
        let n = x.len();
        let nodes = (0..n)
            .map(|i| {
                let j = i.min(n - 2);
                let slope = (y[j + 1] - y[j]) / (x[j + 1] - x[j]);
                Node {
                    x: x[i],
                    y: y[i],
                    slope,
                    intercept: y[j] - x[j] * slope,
                }
            })
            .collect();
        Curve { nodes }
    }

    /// A stop characteristic: force (N) against compression (mm) starting
    /// at (0, 0), compressions >= 0, force never falling.
    pub fn stop(key: &str, points: &[(f64, f64)]) -> Result<Curve, FieldError> {
        let c = Curve::new(key, points)?;
        let bad = |expected: &str| FieldError::new(key, points_text(points), expected);
        if points[0] != (0.0, 0.0) {
            return Err(bad(
                "a stop curve starting at [0, 0] (no force at first contact), compression in mm and force in N",
            ));
        }
        if let Some(w) = points.windows(2).find(|w| w[1].1 < w[0].1) {
            return Err(bad(&format!(
                "a force that never falls as the compression rises ({} N at {} mm, then {} N at {} mm)",
                w[0].1, w[0].0, w[1].1, w[1].0
            )));
        }
        Ok(c)
    }

    /// The curve at `x`: linear between points, the end segments' slopes beyond.
    #[inline]
    pub fn at(&self, x: f64) -> f64 {
        let nodes = &self.nodes;
        let n = nodes.len();
        // Few points: a linear scan is faster than a binary search; its
        // branches are predicted (a run stays in a segment for many
        // steps), so the segment's line is loaded before x is known.
        let mut i = 0;
        while i + 2 < n && x > nodes[i + 1].x {
            i += 1;
        }
        nodes[i].intercept + x * nodes[i].slope
    }

    /// The slopes of the segments.
    pub fn slopes(&self) -> impl Iterator<Item = f64> + '_ {
        self.nodes[..self.nodes.len() - 1].iter().map(|p| p.slope)
    }

    /// The steepest segment's slope.
    pub fn max_slope(&self) -> f64 {
        self.slopes().fold(0.0, f64::max)
    }

    /// The slope at x = 0: the mean of the two segments' slopes when 0 is a
    /// point (a damper's bump and rebound sides), the equivalent linear
    /// rate for a small symmetric motion.
    pub fn slope_at_zero(&self) -> f64 {
        let slopes: Vec<f64> = self.slopes().collect();
        let x: Vec<f64> = self.nodes.iter().map(|p| p.x).collect();
        match x.iter().position(|x| *x == 0.0) {
            Some(0) => slopes[0],
            Some(i) if i == x.len() - 1 => slopes[i - 1],
            Some(i) => 0.5 * (slopes[i - 1] + slopes[i]),
            None => {
                let i = x.partition_point(|x| *x < 0.0).clamp(1, x.len() - 1);
                slopes[i - 1]
            }
        }
    }

    /// The points, as given.
    pub fn points(&self) -> Vec<(f64, f64)> {
        self.nodes.iter().map(|p| (p.x, p.y)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_and_extends_with_the_end_slopes() {
        let c = Curve::damper(
            "d",
            &[(-1.0, -3000.0), (0.0, 0.0), (0.1, 150.0), (1.0, 600.0)],
        )
        .unwrap();
        assert_eq!(c.at(0.05), 75.0);
        assert_eq!(c.at(-0.5), -1500.0);
        // Beyond the ends: slope 500 N s/m above 1 m/s, 3000 below -1.
        assert!((c.at(2.0) - 1100.0).abs() < 1e-9);
        assert!((c.at(-2.0) + 6000.0).abs() < 1e-9);
        assert_eq!(c.slope_at_zero(), 0.5 * (3000.0 + 1500.0));
        assert_eq!(c.max_slope(), 3000.0);
    }

    #[test]
    fn bad_curves_name_the_key_and_the_rule() {
        let e =
            Curve::damper("vehicle.front.damper_curve", &[(0.1, 100.0), (1.0, 500.0)]).unwrap_err();
        assert_eq!(e.key, "vehicle.front.damper_curve");
        assert!(e.expected.contains("through [0, 0]"), "{e}");
        let e = Curve::damper("k", &[(0.0, 0.0), (0.5, 400.0), (1.0, 300.0)]).unwrap_err();
        assert!(e.expected.contains("never falls"), "{e}");
        let e = Curve::stop("k", &[(1.0, 0.0), (2.0, 300.0)]).unwrap_err();
        assert!(e.expected.contains("starting at [0, 0]"), "{e}");
        let e = Curve::new("k", &[(0.0, 0.0), (2.0, 1.0), (1.0, 3.0)]).unwrap_err();
        assert!(e.expected.contains("sorted"), "{e}");
        assert_eq!(e.value, "[[0, 0], [2, 1], [1, 3]]");
    }
}
