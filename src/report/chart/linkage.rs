//! Drawings of the linkage: front view (y-z) and side view (x-z), several
//! poses overlaid, as [`LineChart`]s with equal axis scales. The members
//! drawn are the suspension type's (the one place besides the solvers that
//! asks which type a design is).

// `!(a <= b)` is deliberate: NaN bounds skip the fit.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use nalgebra::Vector3;

use super::{LegendPosition, LineChart, LineStyle, Note, Series};

/// Palette index of the ground line (grey).
pub const GROUND_COLOUR: usize = 7;
use crate::kinematics::{Hardpoint, Hardpoints, Pose, SuspensionKind};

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

/// The members of a double-wishbone pose, drawn one by one, with their
/// names.
pub const MEMBERS: [&str; 7] = [
    "lower arm",
    "upper arm",
    "upright",
    "tie rod",
    "spindle",
    "wheel",
    "spring",
];

/// The members of a MacPherson strut's pose: the strut from its lower
/// mount S to the top mount T, the top mount on the body, and the kingpin
/// axis B-T from the ground plane through the contact point up to T
/// (CONVENTIONS §10: not the strut axis).
pub const STRUT_MEMBERS: [&str; 9] = [
    "lower arm",
    "strut",
    "upright",
    "tie rod",
    "spindle",
    "wheel",
    "spring",
    "top mount",
    "kingpin axis",
];

/// Half the width of the top mount's cross, mm.
const TOP_MOUNT_HALF_MM: f64 = 25.0;

/// The segments of one pose, each with its member's name (see
/// [`MEMBERS`], [`STRUT_MEMBERS`]): arms or strut, upright, tie rod, spin
/// axis, wheel outline and spring (when the design has one); a strut's
/// top mount and kingpin axis.
fn segments(hp: &Hardpoints, p: &Pose, radius: f64) -> Vec<(&'static str, Vec<V3>)> {
    match hp.kind() {
        SuspensionKind::DoubleWishbone => double_wishbone_segments(hp, p, radius),
        SuspensionKind::MacPherson => strut_segments(hp, p, radius),
    }
}

fn strut_segments(hp: &Hardpoints, p: &Pose, radius: f64) -> Vec<(&'static str, Vec<V3>)> {
    use Hardpoint::*;
    let (b, s, g, t) = (
        p[LowerBallJoint],
        p[StrutLowerMount],
        p[TieRodOuter],
        hp[StrutTopMount],
    );
    let m = STRUT_MEMBERS;
    let mut out = vec![
        (m[0], vec![hp[LowerFrontPivot], b, hp[LowerRearPivot]]),
        (m[1], vec![s, t]),
        (m[2], vec![b, s, g, b]),
        (m[3], vec![p[TieRodInner], g]),
        (m[4], vec![p[SpindlePoint], p[WheelCenter]]),
        (m[5], wheel_outline(&p[WheelCenter], &p.spin_axis, radius)),
    ];
    if let (Some(l), Some(u)) = (p.points.get(SpringLower), p.points.get(SpringUpper)) {
        out.push((m[6], vec![*l, *u]));
    }
    let (dx, dy) = (V3::x() * TOP_MOUNT_HALF_MM, V3::y() * TOP_MOUNT_HALF_MM);
    out.push((m[7], vec![t - dx, t + dx, t, t - dy, t + dy]));
    // The kingpin axis meets the ground plane through K at g (CONVENTIONS §1).
    let (lower, upper) = p.kingpin_axis();
    let k = upper - lower;
    let ground = lower + k * ((p.contact_point.z - lower.z) / k.z);
    out.push((m[8], vec![ground, upper]));
    out
}

fn double_wishbone_segments(
    hp: &Hardpoints,
    p: &Pose,
    radius: f64,
) -> Vec<(&'static str, Vec<V3>)> {
    use Hardpoint::*;
    let (b, e, g) = (p[LowerBallJoint], p[UpperBallJoint], p[TieRodOuter]);
    let mut out = vec![
        (MEMBERS[0], vec![hp[LowerFrontPivot], b, hp[LowerRearPivot]]),
        (MEMBERS[1], vec![hp[UpperFrontPivot], e, hp[UpperRearPivot]]),
        (MEMBERS[2], vec![b, e, g, b]),
        (MEMBERS[3], vec![p[TieRodInner], g]),
        (MEMBERS[4], vec![p[SpindlePoint], p[WheelCenter]]),
        (
            MEMBERS[5],
            wheel_outline(&p[WheelCenter], &p.spin_axis, radius),
        ),
    ];
    if let (Some(l), Some(u)) = (p.points.get(SpringLower), hp.get(SpringUpper)) {
        out.push((MEMBERS[6], vec![*l, *u]));
    }
    out
}

/// Where a member's name goes: the middle of a link, the middle of an
/// arm's inner pivots and its ball joint, the wheel's top, the kingpin
/// axis's foot on the ground.
fn note_anchor(name: &str, seg: &[V3]) -> V3 {
    if name == "kingpin axis" {
        return seg[0];
    }
    match seg.len() {
        3 if name.ends_with("arm") => (seg[0] + seg[2]) * 0.25 + seg[1] * 0.5,
        n if n > 8 => seg
            .iter()
            .copied()
            .fold(seg[0], |a, p| if p.z > a.z { p } else { a }),
        _ => {
            let sum = seg.iter().fold(V3::zeros(), |a, p| a + p);
            sum / seg.len() as f64
        }
    }
}

/// Axis ranges around all points of `chart` with the same mm per pixel on
/// both axes, for a panel of `panel_px` pixels (the plot area estimated as
/// in [`super::write_panels`]: 110 px less each way).
fn equal_scale_ranges(chart: &mut LineChart, panel_px: (u32, u32)) {
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in chart.series.iter().flat_map(|s| s.points.iter()) {
        x0 = x0.min(*x);
        x1 = x1.max(*x);
        y0 = y0.min(*y);
        y1 = y1.max(*y);
    }
    if !(x0 <= x1 && y0 <= y1) {
        return;
    }
    let pad = 0.05 * (x1 - x0).max(y1 - y0).max(1.0);
    let (x0, x1, y0, y1) = (x0 - pad, x1 + pad, y0 - pad, y1 + pad);
    let ratio = (panel_px.0 as f64 - 110.0).max(1.0) / (panel_px.1 as f64 - 110.0).max(1.0);
    let (xs, ys) = (x1 - x0, y1 - y0);
    let (xs, ys) = if xs / ys < ratio {
        (ys * ratio, ys)
    } else {
        (xs, xs / ratio)
    };
    let (xm, ym) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    chart.x_range = Some((xm - xs / 2.0, xm + xs / 2.0));
    chart.y_range = Some((ym - ys / 2.0, ym + ys / 2.0));
}

/// Front (y-z) and side (x-z) views of `poses` (label, pose), each pose in
/// its own colour; the first is drawn solid, the others dashed. The views
/// are scaled equally on both axes for panels of `panel_px` pixels.
pub fn linkage_views(
    title: &str,
    hp: &Hardpoints,
    radius_mm: f64,
    poses: &[(&str, Pose)],
    panel_px: (u32, u32),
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
        for (i, (member, seg)) in segments(hp, pose, radius_mm).iter().enumerate() {
            let name = if i == 0 {
                label.to_string()
            } else {
                String::new()
            };
            // The kingpin axis with a marker at each end (the ground point
            // and the top mount), the strut and its top mount thick.
            let (style, width) = match *member {
                "kingpin axis" => (LineStyle::LineMarkers, 1),
                "strut" => (style, 2),
                "top mount" => (style, 3),
                _ => (style, 1),
            };
            let series = |name: String, pts: Vec<(f64, f64)>| {
                let s = Series::new(name, pts).color(n).style(style);
                if width > 1 {
                    s.width(width)
                } else {
                    s
                }
            };
            front.series.push(series(
                name.clone(),
                seg.iter().map(|v| (v.y, v.z)).collect(),
            ));
            side.series
                .push(series(name, seg.iter().map(|v| (v.x, v.z)).collect()));
            // The members are named on the first pose (the design), except
            // the spindle (a short stub inside the wheel).
            if n == 0 && *member != "spindle" {
                let a = note_anchor(member, seg);
                let text = member.to_string();
                front.notes.push(Note {
                    x: a.y,
                    y: a.z,
                    text: text.clone(),
                });
                side.notes.push(Note {
                    x: a.x,
                    y: a.z,
                    text,
                });
            }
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
        equal_scale_ranges(chart, panel_px);
        chart.equal_aspect = true;
        chart.legend = LegendPosition::UpperLeft;
    }
    // The ground: a line through the design pose's contact point, across
    // the view (drawn after the ranges are fitted, so it does not widen
    // them).
    if let Some((_, design)) = poses.first() {
        let k = design.contact_point;
        for chart in [&mut front, &mut side] {
            if let Some((x0, x1)) = chart.x_range {
                chart.series.push(
                    Series::new("", vec![(x0, k.z), (x1, k.z)])
                        .color(GROUND_COLOUR)
                        .width(2),
                );
                chart.notes.push(Note {
                    x: x0 + 0.02 * (x1 - x0),
                    y: k.z,
                    text: "ground (design ride height)".into(),
                });
            }
        }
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
