//! Drawings of the linkage: front view (y-z) and side view (x-z), several
//! poses overlaid, as [`LineChart`]s with equal axis scales.

use nalgebra::Vector3;

use super::{LegendPosition, LineChart, LineStyle, Series};
use crate::kinematics::{Hardpoints, Pose};

type V3 = Vector3<f64>;

/// Points of the wheel circle (centre H, unit spin axis s, radius r).
fn wheel_outline(h: &V3, s: &V3, r: f64) -> Vec<V3> {
    // Two unit vectors spanning the wheel plane.
    let helper = if s.z.abs() < 0.9 { V3::z() } else { V3::x() };
    let u = (helper - s * helper.dot(s)).normalize();
    let w = s.cross(&u);
    (0..=72)
        .map(|i| {
            let a = i as f64 / 72.0 * std::f64::consts::TAU;
            h + (u * a.cos() + w * a.sin()) * r
        })
        .collect()
}

/// The segments of one pose: arms, upright, tie rod, spin axis, spring
/// and the wheel outline.
fn segments(hp: &Hardpoints, p: &Pose, radius: f64) -> Vec<Vec<V3>> {
    let (b, e, g) = (p.lower_ball_joint, p.upper_ball_joint, p.tie_rod_outer);
    let mut out = vec![
        vec![hp.lower_front_pivot, b, hp.lower_rear_pivot],
        vec![hp.upper_front_pivot, e, hp.upper_rear_pivot],
        vec![b, e, g, b],
        vec![p.tie_rod_inner, g],
        vec![p.spindle_point, p.wheel_center],
        wheel_outline(&p.wheel_center, &p.spin_axis, radius),
    ];
    if let (Some(l), Some(u)) = (p.spring_lower, hp.spring_upper) {
        out.push(vec![l, u]);
    }
    out
}

/// Front (y-z) and side (x-z) views of `poses` (label, pose), each pose in
/// its own colour; the first is drawn solid, the others dashed.
pub fn linkage_views(
    title: &str,
    hp: &Hardpoints,
    radius_mm: f64,
    poses: &[(&str, Pose)],
) -> [LineChart; 2] {
    let mut front = LineChart::new(
        format!("{title}: front view"),
        "y (mm, outboard)",
        "z (mm, up)",
    );
    let mut side = LineChart::new(
        format!("{title}: side view"),
        "x (mm, rearward)",
        "z (mm, up)",
    );
    for (n, (label, pose)) in poses.iter().enumerate() {
        let style = if n == 0 {
            LineStyle::Solid
        } else {
            LineStyle::Dashed
        };
        for (i, seg) in segments(hp, pose, radius_mm).iter().enumerate() {
            let name = if i == 0 {
                label.to_string()
            } else {
                String::new()
            };
            front.series.push(
                Series::new(name.clone(), seg.iter().map(|v| (v.y, v.z)).collect())
                    .color(n)
                    .style(style),
            );
            side.series.push(
                Series::new(name, seg.iter().map(|v| (v.x, v.z)).collect())
                    .color(n)
                    .style(style),
            );
        }
        // The contact point.
        let k = pose.contact_point;
        front.series.push(
            Series::new("", vec![(k.y, k.z)])
                .color(n)
                .style(LineStyle::Markers),
        );
        side.series.push(
            Series::new("", vec![(k.x, k.z)])
                .color(n)
                .style(LineStyle::Markers),
        );
    }
    for chart in [&mut front, &mut side] {
        chart.equal_aspect = true;
        chart.legend = LegendPosition::UpperLeft;
    }
    [front, side]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wheel_outline_is_a_circle_in_the_wheel_plane() {
        let h = V3::new(0.0, 622.0, 0.0);
        let s = V3::new(0.1, 1.0, -0.05).normalize();
        for p in wheel_outline(&h, &s, 300.0) {
            assert!(((p - h).norm() - 300.0).abs() < 1e-9);
            assert!((p - h).dot(&s).abs() < 1e-9);
        }
    }
}
