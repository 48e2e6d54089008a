//! `ridesim sensitivity` as data: sensitivity.csv, the effect and
//! derivative heat maps (the paper's Table 2 as a picture) and the printed
//! tables.

use std::path::Path;

use crate::kinematics::SweepRange;
use crate::optimize::sensitivity::{SensitivityTable, KINK_REL_TOL, NEAR_ZERO, UNMOVED_PER_MM};
use crate::report::chart::heatmap::HeatMap;
use crate::report::chart::Figure;
use crate::report::output::Output;
use crate::report::table::{csv_number, Table};
use crate::report::text::{fixed, outln};

/// File names of the heat maps.
pub const EFFECT_PNG: &str = "sensitivity.png";
pub const DERIVATIVE_PNG: &str = "sensitivity_derivative.png";
pub const TABLE_CSV: &str = "sensitivity.csv";

/// sensitivity.csv: one row per (variable, response), the central
/// derivative per mm and the effect of +1 mm in % of the nominal value,
/// then the one-sided (backward, forward) derivatives and effects and
/// whether the response is differentiable there (`false` at a kink: the
/// one-sided values are the ones to read).
pub fn table(t: &SensitivityTable) -> Table {
    let mut table = Table::new(&[
        "variable",
        "response",
        "derivative_per_mm",
        "effect_pct",
        "derivative_minus_per_mm",
        "derivative_plus_per_mm",
        "effect_minus_pct",
        "effect_plus_pct",
        "differentiable",
    ]);
    for (i, v) in t.variables.iter().enumerate() {
        for (j, r) in t.responses.iter().enumerate() {
            let (dm, dp) = (
                t.derivative_minus_per_mm[i][j],
                t.derivative_plus_per_mm[i][j],
            );
            table.rows.push(vec![
                v.clone(),
                r.name(),
                csv_number(Some(t.derivative_per_mm[i][j])),
                csv_number(t.effect_pct[i][j]),
                csv_number(Some(dm)),
                csv_number(Some(dp)),
                csv_number(t.percent(j, dm)),
                csv_number(t.percent(j, dp)),
                t.differentiable[i][j].to_string(),
            ]);
        }
    }
    table
}

/// Why some entries carry a `*` (not differentiable); empty when none do.
pub fn kink_note(t: &SensitivityTable) -> String {
    let n = t.kinks();
    if n == 0 {
        return String::new();
    }
    format!(
        "*: not differentiable ({n} of {}): the backward and forward differences over {} mm disagree \
         by more than {}% (a range whose max or min changes sweep point), so the central value is the \
         mean of two slopes; sensitivity.csv gives both (effect_minus_pct, effect_plus_pct)",
        t.variables.len() * t.responses.len(),
        t.step_mm,
        100.0 * KINK_REL_TOL,
    )
}

/// The one definition of the effect, as the CLI, the PNG, the page and
/// docs/optimize.md state it.
pub const EFFECT_DEFINITION: &str =
    "effect of +1 mm, % of the nominal value: 100 x derivative x 1 mm / nominal (the paper's Table 2)";

/// The responses shown in the tables and heat maps: all but those zero by
/// construction ([`SensitivityTable::zero_by_construction`]), which
/// sensitivity.csv keeps and [`left_out_note`] names.
pub fn shown_responses(t: &SensitivityTable) -> Vec<usize> {
    t.zero_by_construction()
        .iter()
        .enumerate()
        .filter(|(_, zero)| !**zero)
        .map(|(j, _)| j)
        .collect()
}

/// Which responses are left out of the tables and heat maps, and why;
/// empty when none are.
pub fn left_out_note(t: &SensitivityTable) -> String {
    let out: Vec<String> = t
        .zero_by_construction()
        .iter()
        .zip(&t.responses)
        .filter(|(zero, _)| **zero)
        .map(|(_, r)| r.name())
        .collect();
    if out.is_empty() {
        return String::new();
    }
    format!(
        "left out, zero by construction (no variable moves them: every difference below {UNMOVED_PER_MM:e} per mm, the solver's round-off; sensitivity.csv keeps them):\n  {}",
        out.join(", ")
    )
}

/// Why some effects are n/a (responses whose nominal value is about zero)
/// among the shown ones; empty when all are defined.
pub fn undefined_note(t: &SensitivityTable) -> String {
    let undefined: Vec<String> = shown_responses(t)
        .into_iter()
        .filter(|&j| t.nominal[j].abs() < NEAR_ZERO)
        .map(|j| t.responses[j].name())
        .collect();
    if undefined.is_empty() {
        String::new()
    } else {
        format!(
            "n/a: nominal value below {NEAR_ZERO} ({}), so a percentage is undefined",
            undefined.join(", ")
        )
    }
}

/// A column header of two lines: `toe\nrange (deg)`.
fn two_line(label: &str) -> String {
    match label.split_once(' ') {
        Some((a, b)) => format!("{a}\n{b}"),
        None => label.to_string(),
    }
}

fn columns(t: &SensitivityTable) -> Vec<String> {
    shown_responses(t)
        .into_iter()
        .map(|j| two_line(&t.responses[j].label()))
        .collect()
}

/// The shown columns of one row of a per-(variable, response) table.
fn shown<T: Clone>(t: &SensitivityTable, rows: &[Vec<T>]) -> Vec<Vec<T>> {
    let cols = shown_responses(t);
    rows.iter()
        .map(|r| cols.iter().map(|&j| r[j].clone()).collect())
        .collect()
}

/// The heat maps' note: the `*` cells, the n/a cells, the left-out
/// columns, one line each.
fn heatmap_note(t: &SensitivityTable) -> String {
    let kinks = t.kinks();
    let mut lines = vec![capitalised(EFFECT_DEFINITION)];
    if kinks > 0 {
        lines.push(format!(
            "*: not differentiable ({kinks} cells): the one-sided differences disagree; read effect_minus_pct / effect_plus_pct in sensitivity.csv"
        ));
    }
    lines.extend([undefined_note(t), left_out_note(t)]);
    lines.retain(|l| !l.is_empty());
    lines.join("\n")
}

/// The effect of +1 mm on each response, % of nominal (sensitivity.png).
pub fn effect_heatmap(design_name: &str, t: &SensitivityTable) -> HeatMap {
    HeatMap {
        title: format!(
            "{design_name}: effect of +1 mm, % of the nominal value (central difference +-{} mm)",
            t.step_mm
        ),
        row_labels: t.variables.clone(),
        column_labels: columns(t),
        values: shown(t, &t.effect_pct),
        value_label: "effect (%)".into(),
        decimals: 2,
        note: heatmap_note(t),
        log_colour: true,
        marked: shown(t, &not_differentiable(t)),
    }
}

/// `true` where a cell is not differentiable.
fn not_differentiable(t: &SensitivityTable) -> Vec<Vec<bool>> {
    t.differentiable
        .iter()
        .map(|r| r.iter().map(|ok| !ok).collect())
        .collect()
}

/// The derivative of each response per mm (sensitivity_derivative.png).
pub fn derivative_heatmap(design_name: &str, t: &SensitivityTable) -> HeatMap {
    let values: Vec<Vec<Option<f64>>> = t
        .derivative_per_mm
        .iter()
        .map(|r| r.iter().map(|v| Some(*v)).collect())
        .collect();
    let mut note = heatmap_note(t);
    // The derivative is defined where the percentage is not; the effect's
    // definition is not this map's.
    note = note
        .lines()
        .filter(|l| !l.starts_with("n/a") && !l.starts_with("Effect"))
        .collect::<Vec<_>>()
        .join("\n");
    HeatMap {
        title: format!(
            "{design_name}: derivative of each response per mm of hardpoint motion (central difference +-{} mm)",
            t.step_mm
        ),
        row_labels: t.variables.clone(),
        column_labels: columns(t),
        values: shown(t, &values),
        value_label: "deg/mm".into(),
        decimals: 4,
        note,
        log_colour: true,
        marked: shown(t, &not_differentiable(t)),
    }
}

/// The files of `ridesim sensitivity`, in writing order.
pub fn outputs(design_name: &str, t: &SensitivityTable) -> Vec<Output> {
    vec![
        Output::table(TABLE_CSV, table(t)),
        Output::figure(EFFECT_PNG, Figure::HeatMap(effect_heatmap(design_name, t)))
            .drawing("drawing the sensitivity heat map"),
        Output::figure(
            DERIVATIVE_PNG,
            Figure::HeatMap(derivative_heatmap(design_name, t)),
        )
        .drawing("drawing the derivative heat map"),
    ]
}

/// `text` with its first letter upper case.
fn capitalised(text: &str) -> String {
    let mut c = text.chars();
    c.next()
        .map(|f| f.to_uppercase().chain(c).collect())
        .unwrap_or_default()
}

/// `*` after a cell that is not differentiable, a space otherwise (so the
/// columns stay aligned).
fn mark(t: &SensitivityTable, i: usize, j: usize) -> &'static str {
    if t.differentiable[i][j] {
        " "
    } else {
        "*"
    }
}

fn push_table(
    s: &mut String,
    t: &SensitivityTable,
    title: &str,
    cell: impl Fn(usize, usize) -> String,
) {
    outln!(s, "{title}");
    let w0 = t
        .variables
        .iter()
        .map(|v| v.len())
        .max()
        .unwrap_or(8)
        .max(8);
    let cols = shown_responses(t);
    let headers: Vec<String> = cols.iter().map(|&j| t.responses[j].name()).collect();
    let widths: Vec<usize> = headers.iter().map(|h| h.len().max(10)).collect();
    s.push_str(&format!("{:<w0$}", "variable"));
    for (h, w) in headers.iter().zip(&widths) {
        s.push_str(&format!("  {h:>w$}"));
    }
    outln!(s);
    for (i, v) in t.variables.iter().enumerate() {
        s.push_str(&format!("{v:<w0$}"));
        for (&j, w) in cols.iter().zip(&widths) {
            s.push_str(&format!("  {:>w$}", cell(i, j)));
        }
        outln!(s);
    }
    outln!(s);
}

/// The printed report: the nominal values, the effect and derivative
/// tables, the n/a note and the files written below `out`.
pub fn summary(design_name: &str, bump: &SweepRange, t: &SensitivityTable, out: &Path) -> String {
    let mut s = String::new();
    outln!(
        s,
        "Sensitivity of `{design_name}` over bump {bump} mm (central difference +-{} mm)\n",
        t.step_mm
    );
    s.push_str("nominal:");
    for (r, n) in t.responses.iter().zip(&t.nominal) {
        s.push_str(&format!("  {} = {}", r.name(), fixed(*n, 4)));
    }
    s.push_str("\n\n");
    push_table(
        &mut s,
        t,
        &format!("{}:", capitalised(EFFECT_DEFINITION)),
        |i, j| t.effect_pct[i][j].map_or("n/a".to_string(), |v| fixed(v, 2)) + mark(t, i, j),
    );
    push_table(
        &mut s,
        t,
        "Derivative per mm (deg/mm for angles):",
        |i, j| fixed(t.derivative_per_mm[i][j], 5) + mark(t, i, j),
    );
    for note in [undefined_note(t), kink_note(t), left_out_note(t)] {
        if !note.is_empty() {
            outln!(s, "{note}\n");
        }
    }
    for name in [TABLE_CSV, EFFECT_PNG, DERIVATIVE_PNG] {
        outln!(s, "wrote {}", out.join(name).display());
    }
    s
}
