//! `ridesim sensitivity` as data: sensitivity.csv, the effect and
//! derivative heat maps (the paper's Table 2 as a picture) and the printed
//! tables.

use std::path::Path;

use crate::kinematics::SweepRange;
use crate::optimize::sensitivity::{SensitivityTable, KINK_REL_TOL, NEAR_ZERO};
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

/// Why some effects are n/a (responses whose nominal value is about zero);
/// empty when all are defined.
pub fn undefined_note(t: &SensitivityTable) -> String {
    let undefined: Vec<String> = t
        .responses
        .iter()
        .zip(&t.nominal)
        .filter(|(_, n)| n.abs() < NEAR_ZERO)
        .map(|(r, _)| r.name())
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
    t.responses.iter().map(|r| two_line(&r.label())).collect()
}

/// The effect of +1 mm on each response, % of nominal (sensitivity.png).
pub fn effect_heatmap(design_name: &str, t: &SensitivityTable) -> HeatMap {
    HeatMap {
        title: format!(
            "{design_name}: effect of +1 mm on each response, % of nominal (central difference +-{} mm)",
            t.step_mm
        ),
        row_labels: t.variables.clone(),
        column_labels: columns(t),
        values: t.effect_pct.clone(),
        value_label: "effect (%)".into(),
        decimals: 2,
        note: undefined_note(t),
        log_colour: true,
    }
}

/// The derivative of each response per mm (sensitivity_derivative.png).
pub fn derivative_heatmap(design_name: &str, t: &SensitivityTable) -> HeatMap {
    HeatMap {
        title: format!(
            "{design_name}: derivative of each response per mm of hardpoint motion (central difference +-{} mm)",
            t.step_mm
        ),
        row_labels: t.variables.clone(),
        column_labels: columns(t),
        values: t
            .derivative_per_mm
            .iter()
            .map(|r| r.iter().map(|v| Some(*v)).collect())
            .collect(),
        value_label: "deg/mm".into(),
        decimals: 4,
        note: String::new(),
        log_colour: true,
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
    let headers: Vec<String> = t.responses.iter().map(|r| r.name()).collect();
    let widths: Vec<usize> = headers.iter().map(|h| h.len().max(10)).collect();
    s.push_str(&format!("{:<w0$}", "variable"));
    for (h, w) in headers.iter().zip(&widths) {
        s.push_str(&format!("  {h:>w$}"));
    }
    outln!(s);
    for (i, v) in t.variables.iter().enumerate() {
        s.push_str(&format!("{v:<w0$}"));
        for (j, w) in widths.iter().enumerate() {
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
        "Effect of +1 mm, % of the nominal value (as the paper's Table 2):",
        |i, j| t.effect_pct[i][j].map_or("n/a".to_string(), |v| fixed(v, 2)) + mark(t, i, j),
    );
    push_table(
        &mut s,
        t,
        "Derivative per mm (deg/mm for angles):",
        |i, j| fixed(t.derivative_per_mm[i][j], 5) + mark(t, i, j),
    );
    for note in [undefined_note(t), kink_note(t)] {
        if !note.is_empty() {
            outln!(s, "{note}\n");
        }
    }
    for name in [TABLE_CSV, EFFECT_PNG, DERIVATIVE_PNG] {
        outln!(s, "wrote {}", out.join(name).display());
    }
    s
}
