//! The study page's full-car section (issue 18): the four designs on the
//! nonlinear full car (scenarios/full-car-nonlinear.toml, the study's
//! step 9) at 40 and 80 km/h, from full-car-designs/compare.csv: the
//! seat's a_v and its ISO 2631-1 parts, the body's roll, and each front
//! wheel's toe and camber change in ride beside the half car's of the
//! same design and speed (ride-designs/compare.csv), and one paragraph on
//! what the roll adds, written from these numbers.

use std::fmt::Write as _;

use super::{csv_table, figure, fmt_num, missing, ReportInput, Table};
use crate::report::chart::{bar_x_range, LegendPosition, LineChart, LineStyle, PlotError, Series};

/// The seat and roll columns of full-car-designs/compare.csv shown.
pub const SEAT_COLUMNS: [&str; 12] = [
    "design",
    "speed_kmh",
    "comfort_total_m_s2",
    "wk_rms_seat_z_m_s2",
    "wd_rms_seat_x_m_s2",
    "wd_rms_seat_y_m_s2",
    "we_rms_roll_rad_s2",
    "we_rms_pitch_rad_s2",
    "comfort",
    "rms_roll_deg",
    "rms_roll_accel_rad_s2",
    "rms_body_accel_m_s2",
];

/// The prefix of the half car's columns in the wheels' table.
pub const HALF_CAR: &str = "half_car_";

/// The wheels' table: per quantity, the full car's front-left and
/// front-right columns (full-car-designs/compare.csv) and the half car's
/// (ride-designs/compare.csv, shown as [`HALF_CAR`] + its name).
pub const WHEEL_QUANTITIES: [[&str; 3]; 3] = [
    [
        "rms_toe_change_front_left_deg",
        "rms_toe_change_front_right_deg",
        "rms_toe_change_front_deg",
    ],
    [
        "rms_camber_change_front_left_deg",
        "rms_camber_change_front_right_deg",
        "rms_camber_change_front_deg",
    ],
    [
        "rms_travel_front_left_m",
        "rms_travel_front_right_m",
        "rms_travel_front_m",
    ],
];

/// The cell of `col` in the row of `design` at `speed` (km/h) of `t`.
fn cell<'a>(t: &'a Table, design: &str, speed: f64, col: &str) -> Option<&'a str> {
    let (d, v, c) = (t.col("design")?, t.col("speed_kmh")?, t.col(col)?);
    t.rows
        .iter()
        .find(|r| {
            r.get(d).map(String::as_str) == Some(design)
                && r.get(v).and_then(|x| x.parse::<f64>().ok()) == Some(speed)
        })
        .and_then(|r| r.get(c))
        .map(String::as_str)
}

fn value(t: &Table, design: &str, speed: f64, col: &str) -> Option<f64> {
    cell(t, design, speed, col)?.parse().ok()
}

/// The rows (design, speed) of `t`, in order.
fn keys(t: &Table) -> Vec<(String, f64)> {
    let designs = t.col("design").map(|d| {
        t.rows
            .iter()
            .map(|r| r.get(d).cloned().unwrap_or_default())
            .collect::<Vec<_>>()
    });
    designs
        .unwrap_or_default()
        .into_iter()
        .zip(t.numbers("speed_kmh"))
        .collect()
}

/// The wheels' table: per design and speed of `car`, the columns of
/// [`WHEEL_QUANTITIES`], the half car's from `half` (empty where it has
/// no such design and speed).
pub fn wheels_table(car: &Table, half: Option<&Table>) -> Table {
    let mut t = Table {
        headers: vec!["design".into(), "speed_kmh".into()],
        rows: Vec::new(),
    };
    for [l, r, h] in WHEEL_QUANTITIES {
        t.headers
            .extend([l.into(), r.into(), format!("{HALF_CAR}{h}")]);
    }
    for (design, speed) in keys(car) {
        let mut row = vec![
            design.clone(),
            cell(car, &design, speed, "speed_kmh")
                .unwrap_or_default()
                .into(),
        ];
        for [l, r, h] in WHEEL_QUANTITIES {
            for (table, col) in [(Some(car), l), (Some(car), r), (half, h)] {
                let c = table.and_then(|t| cell(t, &design, speed, col));
                row.push(c.unwrap_or_default().to_string());
            }
        }
        t.rows.push(row);
    }
    t
}

/// The range of `v` as text: "a" or "a-b" (4 significant digits).
fn span(v: &[f64]) -> String {
    let (lo, hi) = v
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(*x), b.max(*x))
        });
    if !lo.is_finite() {
        return "-".into();
    }
    if fmt_num(lo) == fmt_num(hi) {
        fmt_num(lo)
    } else {
        format!("{}&ndash;{}", fmt_num(lo), fmt_num(hi))
    }
}

/// The shares of a_v² (CONVENTIONS §9: a_v² = a_wx² + a_wy² + a_wz² +
/// (0.63 a_wrx)² + (0.40 a_wry)²) of one row: (vertical, lateral, roll),
/// each a fraction.
pub fn comfort_shares(car: &Table, design: &str, speed: f64) -> Option<(f64, f64, f64)> {
    let v = |c| value(car, design, speed, c);
    let av = v("comfort_total_m_s2")?;
    let sq = |x: f64| x * x / (av * av);
    Some((
        sq(v("wk_rms_seat_z_m_s2")?),
        sq(v("wd_rms_seat_y_m_s2")?),
        sq(0.63 * v("we_rms_roll_rad_s2")?),
    ))
}

/// The paragraph on what the roll adds, from the numbers of `car`
/// (full-car-designs/compare.csv) and `half` (ride-designs/compare.csv).
pub fn roll_paragraph(car: &Table, half: Option<&Table>) -> String {
    let rows = keys(car);
    // Rows come design by design: each speed once, in order.
    let mut speeds: Vec<f64> = rows.iter().map(|r| r.1).collect();
    speeds.sort_by(f64::total_cmp);
    speeds.dedup();
    let of = |col: &str, speed: f64| -> Vec<f64> {
        rows.iter()
            .filter(|r| r.1 == speed)
            .filter_map(|(d, v)| value(car, d, *v, col))
            .collect()
    };
    let mut s = String::from("<p class=\"finding\"><b>What the roll adds.</b> The half car drives one track: its body cannot roll, and both front wheels move as one. On the full car's isotropic two-track road the left and right wheels see different roads, and their difference, the anti-phase input, rolls the body: ");
    let per_speed: Vec<String> = speeds
        .iter()
        .map(|v| {
            format!(
                "{} deg rms ({} rad/s²) at {v} km/h",
                span(&of("rms_roll_deg", *v)),
                span(&of("rms_roll_accel_rad_s2", *v)),
            )
        })
        .collect();
    let mut designs: Vec<&str> = rows.iter().map(|r| r.0.as_str()).collect();
    designs.sort_unstable();
    designs.dedup();
    let _ = write!(
        s,
        "{} over the {} designs. The front wheels travel {} mm rms (left) and {} mm (right)",
        per_speed.join(", "),
        designs.len(),
        span(&scaled(&all(car, &rows, "rms_travel_front_left_m"), 1e3)),
        span(&scaled(&all(car, &rows, "rms_travel_front_right_m"), 1e3)),
    );
    // Each front wheel's toe and camber change against the half car's of
    // the same design and speed: the ratios.
    let ratios = |full: &str, halfc: &str| -> Vec<f64> {
        rows.iter()
            .filter_map(|(d, v)| {
                let h = value(half?, d, *v, halfc)?;
                let f = value(car, d, *v, full)?;
                (h != 0.0).then_some(f / h)
            })
            .collect()
    };
    let mut parts = Vec::new();
    for (what, [l, r, h]) in [
        ("toe", WHEEL_QUANTITIES[0]),
        ("camber", WHEEL_QUANTITIES[1]),
    ] {
        let mut both = ratios(l, h);
        both.extend(ratios(r, h));
        if both.is_empty() {
            continue;
        }
        let larger = both.iter().filter(|x| **x > 1.0).count();
        let verdict = match larger {
            0 => "smaller than the half car's in every case",
            n if n == both.len() => "larger than the half car's in every case",
            _ => "larger than the half car's in some cases and smaller in others",
        };
        parts.push(format!(
            "each front wheel's {what} change in ride is {} times the half car's of the same design and speed ({verdict})",
            span(&both)
        ));
    }
    if parts.is_empty() {
        s.push_str(
            "; the half car's alignment change in ride (ride-designs/compare.csv) is not in this results folder to compare with. ",
        );
    } else {
        let _ = write!(
            s,
            ", against {} mm of the half car's; {}. The two cars differ in mass, wheel rates and road (a two-track road with its own seed), so the ratio is the whole car's answer to its road, not the roll's alone. ",
            span(&scaled(&all_of(half, &rows, "rms_travel_front_m"), 1e3)),
            parts.join(", and ")
        );
    }
    let shares: Vec<(f64, f64, f64)> = rows
        .iter()
        .filter_map(|(d, v)| comfort_shares(car, d, *v))
        .collect();
    if !shares.is_empty() {
        let pct = |f: fn(&(f64, f64, f64)) -> f64| {
            span(&shares.iter().map(|x| 100.0 * f(x)).collect::<Vec<_>>())
        };
        let _ = write!(
            s,
            "At the seat, off the centre line, the roll adds to the vertical acceleration and brings a roll part into a_v, which the half car's vertical Wk value does not have: of a_v² the seat's roll part ((0.63 We roll)²) is {} %, its lateral part (Wd y) {} % and its vertical part (Wk z) {} %.",
            pct(|x| x.2),
            pct(|x| x.1),
            pct(|x| x.0)
        );
        if shares.iter().all(|x| x.1 == 0.0) {
            s.push_str(" (No lateral part: the scenario's seat is at the CG's height, where the roll gives it no lateral acceleration.)");
        }
    }
    s.push_str("</p>\n");
    s
}

fn all(t: &Table, rows: &[(String, f64)], col: &str) -> Vec<f64> {
    all_of(Some(t), rows, col)
}

fn all_of(t: Option<&Table>, rows: &[(String, f64)], col: &str) -> Vec<f64> {
    rows.iter()
        .filter_map(|(d, v)| value(t?, d, *v, col))
        .collect()
}

fn scaled(v: &[f64], k: f64) -> Vec<f64> {
    v.iter().map(|x| x * k).collect()
}

/// The designs of `t`, in the order of their first row.
fn designs(t: &Table) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for (d, _) in keys(t) {
        if !out.contains(&d) {
            out.push(d);
        }
    }
    out
}

/// The speeds of `t` (km/h), ascending, each once.
fn speeds(t: &Table) -> Vec<f64> {
    let mut v: Vec<f64> = keys(t).into_iter().map(|(_, s)| s).collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

/// The seat's a_v (ISO 2631-1 point vibration total value) against
/// speed: a bar per design at each speed.
pub fn comfort_chart(car: &Table) -> LineChart {
    let mut c = LineChart::new(
        "Full car, nonlinear (full-car-nonlinear.toml): comfort at the driver's seat, a_v per design",
        "speed (km/h)",
        "a_v at the seat (m/s²)",
    );
    c.legend = LegendPosition::UpperLeft;
    let at = speeds(car);
    c.x_ticks = Some(at.clone());
    for (i, d) in designs(car).into_iter().enumerate() {
        let points = against_speed(car, &d, &at, "comfort_total_m_s2");
        c.series
            .push(Series::new(d, points).color(i).style(LineStyle::Bars));
    }
    c.y_from_zero(1.35);
    // Each speed's group of bars inside the axis.
    c.x_range = bar_x_range(&at);
    c
}

/// Design `design`'s value of `col` in `t` at each of the speeds `at`
/// that `t` has a row for.
fn against_speed(t: &Table, design: &str, at: &[f64], col: &str) -> Vec<(f64, f64)> {
    at.iter()
        .filter_map(|&v| Some((v, value(t, design, v, col)?)))
        .collect()
}

/// The front-left wheel's rms toe change in ride against speed per
/// design, on the full car (solid) and on the half car (dashed, the same
/// design's colour) where `half` holds the design.
pub fn toe_chart(car: &Table, half: Option<&Table>) -> LineChart {
    let mut c = LineChart::new(
        "Front-left toe change in ride: full car (solid) against half car (dashed), nonlinear, per design",
        "speed (km/h)",
        "toe change rms (deg, log scale)",
    );
    c.legend = LegendPosition::UpperLeft;
    let at = speeds(car);
    c.x_ticks = Some(at.clone());
    for (i, d) in designs(car).into_iter().enumerate() {
        let full = against_speed(car, &d, &at, "rms_toe_change_front_left_deg");
        c.series.push(
            Series::new(format!("{d}, full car"), full)
                .color(i)
                .style(LineStyle::LineMarkers),
        );
        if let Some(h) = half {
            let points = against_speed(h, &d, &at, "rms_toe_change_front_deg");
            if !points.is_empty() {
                c.series.push(
                    Series::new(format!("{d}, half car"), points)
                        .color(i)
                        .style(LineStyle::Dashed),
                );
            }
        }
    }
    // A log axis: the GA designs' toe change is a thousandth of the
    // original's, a line on the floor of a linear one.
    c.log_y = true;
    let (lo, hi) = c
        .series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.1))
        .filter(|v| *v > 0.0)
        .fold((f64::INFINITY, 0.0_f64), |(a, b), v| (a.min(v), b.max(v)));
    if lo.is_finite() {
        c.y_range = Some((lo / 2.0, hi * 2.0));
    }
    c
}

/// The section.
pub fn full_car_section(input: &ReportInput) -> Result<String, PlotError> {
    let mut s = String::from("<section id=\"full-car\"><h2>10. The whole car: roll, both front wheels and comfort at the seat (nonlinear, full-car-nonlinear.toml)</h2>\n<p>The four designs of the study on the nonlinear full car of <code>scenarios/full-car-nonlinear.toml</code> (the study's step 9, its runs shortened to 60 s): each design on both front corners (the left one its mirror image, CONVENTIONS §9), with that scenario's coil-over, digressive damper, stops and front anti-roll bar, on its isotropic class C two-track road. The seat values are ISO 2631-1's at the driver's seat of the scenario's <code>[seat]</code> table, a_v their point vibration total value; the alignment changes are about the static position, each rms holding its mean. Sources: <code>full-car-designs/compare.csv</code> (the runs' summary.csv values, per design in <code>full-car-designs/&lt;design&gt;/</code>) and, for the half car, <code>ride-designs/compare.csv</code> (section 7).</p>\n");
    let Some(car) = &input.full_car_compare else {
        s.push_str(&missing("full-car-designs/compare.csv"));
        s.push_str("</section>\n");
        return Ok(s);
    };
    s.push_str(&csv_table(
        "full-car-seat",
        "full-car-designs/compare.csv: comfort at the seat (a_v and its ISO 2631-1 parts) and the body's roll",
        car,
        &SEAT_COLUMNS,
    ));
    let half = input.ride_compare.as_ref();
    let wheels = wheels_table(car, half);
    let cols: Vec<&str> = wheels.headers.iter().map(String::as_str).collect();
    s.push_str(&csv_table(
        "full-car-wheels",
        "Each front wheel's change in ride (deg, m rms about static): front left and front right from full-car-designs/compare.csv, the half car's (half car ...) from ride-designs/compare.csv",
        &wheels,
        &cols,
    ));
    if half.is_none() {
        s.push_str(&missing("ride-designs/compare.csv"));
    }
    s.push_str(&roll_paragraph(car, half));
    s.push_str("<div class=\"grid\">\n");
    s.push_str(&figure(&comfort_chart(car))?);
    s.push_str(&figure(&toe_chart(car, half))?);
    s.push_str("</div>\n</section>\n");
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A full-car compare.csv of two designs at one speed: a_v's parts
    /// chosen so that a_v² = 0.3² + 0.4² + 1.2² + (0.63 * 1.0)² +
    /// (0.40 * 0.5)² = 0.09 + 0.16 + 1.44 + 0.3969 + 0.04 = 2.1269.
    fn car() -> Table {
        let av = 2.1269_f64.sqrt().to_string();
        let mut h: Vec<&str> = SEAT_COLUMNS.to_vec();
        h.extend(WHEEL_QUANTITIES.iter().flat_map(|q| [q[0], q[1]]));
        let row = |d: &'static str, toe_l: &'static str| -> Vec<String> {
            let mut r: Vec<String> = [
                d, "40", &av, "1.2", "0.3", "0.4", "1.0", "0.5", "x", "0.1", "0.7", "1.1",
            ]
            .iter()
            .map(|s| s.to_string())
            .collect();
            r.extend(
                [toe_l, "0.02", "0.2", "0.3", "0.011", "0.012"]
                    .iter()
                    .map(|s| s.to_string()),
            );
            r
        };
        Table {
            headers: h.iter().map(|s| s.to_string()).collect(),
            rows: vec![row("a", "0.01"), row("b", "0.03")],
        }
    }

    /// The half car's compare.csv: design b only, and at 40 km/h written
    /// "40.0" (joined by number, not text).
    fn half() -> Table {
        Table::of_text(
            &[
                "design",
                "speed_kmh",
                "rms_toe_change_front_deg",
                "rms_camber_change_front_deg",
                "rms_travel_front_m",
            ],
            &[&["b", "40.0", "0.015", "0.25", "0.01"]],
        )
    }

    #[test]
    fn the_charts_show_each_designs_values_from_the_tables() {
        let car = car();
        let c = comfort_chart(&car);
        // One bar series per design, at 40 km/h, of a_v = sqrt(2.1269).
        assert_eq!(c.series.len(), 2);
        assert_eq!(c.series[1].label, "b");
        assert_eq!(c.series[0].points, vec![(40.0, 2.1269_f64.sqrt())]);
        assert_eq!(c.x_ticks, Some(vec![40.0]));
        // The bars (a group of 0.8 x 20 km/h about 40) inside 40 +- 12.
        assert_eq!(c.x_range, Some((28.0, 52.0)));
        // Toe: a's and b's full-car front-left values; only b has a half car.
        let t = toe_chart(&car, Some(&half()));
        let labels: Vec<&str> = t.series.iter().map(|s| s.label.as_str()).collect();
        assert_eq!(labels, ["a, full car", "b, full car", "b, half car"]);
        assert_eq!(t.series[0].points, vec![(40.0, 0.01)]);
        assert_eq!(t.series[2].points, vec![(40.0, 0.015)]);
        // The half car's line has its design's colour.
        assert_eq!(t.series[2].color, t.series[1].color);
        // On a log axis from half the smallest (0.01) to twice the largest (0.03).
        assert!(t.log_y);
        assert_eq!(t.y_range, Some((0.005, 0.06)));
    }

    #[test]
    fn the_wheels_table_joins_each_design_and_speed_with_the_half_cars() {
        let t = wheels_table(&car(), Some(&half()));
        assert_eq!(t.headers.len(), 2 + 9);
        assert_eq!(t.headers[4], "half_car_rms_toe_change_front_deg");
        assert_eq!(t.rows.len(), 2);
        // Design a has no half-car row: empty cells; b's are the half car's.
        assert_eq!(t.rows[0][4], "");
        assert_eq!(t.rows[1][..5], ["b", "40", "0.03", "0.02", "0.015"]);
        assert_eq!(t.rows[1][10], "0.01");
    }

    #[test]
    fn the_shares_of_a_v_add_up_with_the_pitch_part() {
        // Vertical 1.44, lateral 0.16, roll 0.3969 of 2.1269; with the
        // fore-aft 0.09 and pitch 0.04 the five parts make a_v² exactly.
        let (z, y, roll) = comfort_shares(&car(), "a", 40.0).unwrap();
        assert!((z - 1.44 / 2.1269).abs() < 1e-12);
        assert!((y - 0.16 / 2.1269).abs() < 1e-12);
        assert!((roll - 0.3969 / 2.1269).abs() < 1e-12);
        assert!((z + y + roll + (0.09 + 0.04) / 2.1269 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_paragraph_names_each_speed_once() {
        // Design by design at 40 then 80 km/h, as the study writes them.
        let mut t = car();
        let speed = t.headers.iter().position(|h| h == "speed_kmh").unwrap();
        t.rows = t
            .rows
            .iter()
            .flat_map(|r| {
                let mut fast = r.clone();
                fast[speed] = "80".into();
                [r.clone(), fast]
            })
            .collect();
        let p = roll_paragraph(&t, None);
        assert_eq!(p.matches(" at 40 km/h").count(), 1, "{p}");
        assert_eq!(p.matches(" at 80 km/h").count(), 1, "{p}");
    }

    #[test]
    fn the_paragraph_states_the_numbers_of_its_tables() {
        let p = roll_paragraph(&car(), Some(&half()));
        // Roll 0.1 deg rms and 0.7 rad/s² for both designs at 40 km/h.
        assert!(
            p.contains("0.1000 deg rms (0.7000 rad/s²) at 40 km/h"),
            "{p}"
        );
        // Design b: toe 0.03 and 0.02 against 0.015 (2 and 1.333 times);
        // camber 0.2 and 0.3 against 0.25 (0.8 and 1.2 times).
        assert!(
            p.contains("toe change in ride is 1.333&ndash;2.000 times the half car's"),
            "{p}"
        );
        assert!(
            p.contains("(larger than the half car's in every case)"),
            "{p}"
        );
        assert!(
            p.contains("camber change in ride is 0.8000&ndash;1.200 times"),
            "{p}"
        );
        assert!(p.contains("in some cases and smaller in others"), "{p}");
        // Lateral 0.16 / 2.1269 = 7.523 %, roll 18.66 %, vertical 67.70 %.
        assert!(p.contains("(Wd y) 7.523 %"), "{p}");
        assert!(p.contains("((0.63 We roll)²) is 18.66 %"), "{p}");
        assert!(p.contains("(Wk z) 67.70 %"), "{p}");
        // Without the half car, it says so rather than compare.
        let alone = roll_paragraph(&car(), None);
        assert!(alone.contains("is not in this results folder"), "{alone}");
    }
}
