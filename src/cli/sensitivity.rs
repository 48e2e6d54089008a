//! `ridesim sensitivity DESIGN [--config FILE] [--out DIR]`: the paper's
//! Table 2 for any design: sensitivity.csv, a printed table and heat maps.

use std::path::PathBuf;

use anyhow::Context;
use clap::Args;

use ridesim::config::design::load_design;
use ridesim::config::optimize::load_study_config;
use ridesim::io::{csv_number, write_csv};
use ridesim::optimize::config::StudyConfig;
use ridesim::optimize::sensitivity::{sensitivity, SensitivityTable, NEAR_ZERO};
use ridesim::report::chart::heatmap::{write_heatmap, HeatMap};

use super::TerminalProgress;

#[derive(Args, Debug, Clone)]
pub struct SensitivityArgs {
    /// Design file (TOML, scenarios/designs/*.toml).
    pub design: PathBuf,
    /// Study configuration (variables, responses, bump sweep, step);
    /// default: the paper's ten variables and eight responses.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Output folder; default results/sensitivity/<design name>.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// A column header of two lines: `toe\nrange (deg)`.
fn two_line(label: &str) -> String {
    match label.split_once(' ') {
        Some((a, b)) => format!("{a}\n{b}"),
        None => label.to_string(),
    }
}

fn print_table(t: &SensitivityTable, title: &str, cell: impl Fn(usize, usize) -> String) {
    println!("{title}");
    let w0 = t
        .variables
        .iter()
        .map(|v| v.len())
        .max()
        .unwrap_or(8)
        .max(8);
    let headers: Vec<String> = t.responses.iter().map(|r| r.name()).collect();
    let widths: Vec<usize> = headers.iter().map(|h| h.len().max(10)).collect();
    print!("{:<w0$}", "variable");
    for (h, w) in headers.iter().zip(&widths) {
        print!("  {h:>w$}");
    }
    println!();
    for (i, v) in t.variables.iter().enumerate() {
        print!("{v:<w0$}");
        for (j, w) in widths.iter().enumerate() {
            print!("  {:>w$}", cell(i, j));
        }
        println!();
    }
    println!();
}

pub fn run(args: SensitivityArgs) -> anyhow::Result<()> {
    let design = load_design(&args.design)?;
    let config = match &args.config {
        Some(p) => load_study_config(p)?,
        None => StudyConfig::paper(),
    };
    let progress = TerminalProgress::new(args.quiet);
    let t = sensitivity(
        &design,
        &config.variables,
        &config.sensitivity_responses,
        &config.bump,
        config.sensitivity_step_mm,
        &progress,
    )
    .map_err(|e| super::optimize::study_error(args.config.as_deref(), e))?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("results/sensitivity").join(&design.name));

    let mut rows = Vec::new();
    for (i, v) in t.variables.iter().enumerate() {
        for (j, r) in t.responses.iter().enumerate() {
            rows.push(vec![
                v.clone(),
                r.name(),
                csv_number(Some(t.derivative_per_mm[i][j])),
                csv_number(t.effect_pct[i][j]),
            ]);
        }
    }
    let csv = out.join("sensitivity.csv");
    write_csv(
        &csv,
        &["variable", "response", "derivative_per_mm", "effect_pct"],
        rows,
    )?;

    let undefined: Vec<String> = t
        .responses
        .iter()
        .zip(&t.nominal)
        .filter(|(_, n)| n.abs() < NEAR_ZERO)
        .map(|(r, _)| r.name())
        .collect();
    let note = if undefined.is_empty() {
        String::new()
    } else {
        format!(
            "n/a: nominal value below {NEAR_ZERO} ({}), so a percentage is undefined",
            undefined.join(", ")
        )
    };
    let columns: Vec<String> = t.responses.iter().map(|r| two_line(&r.label())).collect();
    let effect = HeatMap {
        title: format!(
            "{}: effect of +1 mm on each response, % of nominal (central difference +-{} mm)",
            design.name, t.step_mm
        ),
        row_labels: t.variables.clone(),
        column_labels: columns.clone(),
        values: t.effect_pct.clone(),
        value_label: "effect (%)".into(),
        decimals: 2,
        note: note.clone(),
        log_colour: true,
    };
    let effect_png = out.join("sensitivity.png");
    write_heatmap(&effect, &effect_png).context("drawing the sensitivity heat map")?;
    let derivative = HeatMap {
        title: format!(
            "{}: derivative of each response per mm of hardpoint motion (central difference +-{} mm)",
            design.name, t.step_mm
        ),
        row_labels: t.variables.clone(),
        column_labels: columns,
        values: t
            .derivative_per_mm
            .iter()
            .map(|r| r.iter().map(|v| Some(*v)).collect())
            .collect(),
        value_label: "deg/mm".into(),
        decimals: 4,
        note: String::new(),
        log_colour: true,
    };
    let derivative_png = out.join("sensitivity_derivative.png");
    write_heatmap(&derivative, &derivative_png).context("drawing the derivative heat map")?;

    println!(
        "Sensitivity of `{}` over bump {} mm (central difference +-{} mm)\n",
        design.name, config.bump, t.step_mm
    );
    print!("nominal:");
    for (r, n) in t.responses.iter().zip(&t.nominal) {
        print!("  {} = {:.4}", r.name(), n);
    }
    println!("\n");
    print_table(
        &t,
        "Effect of +1 mm, % of the nominal value (as the paper's Table 2):",
        |i, j| t.effect_pct[i][j].map_or("n/a".to_string(), |v| format!("{v:.2}")),
    );
    print_table(&t, "Derivative per mm (deg/mm for angles):", |i, j| {
        format!("{:.5}", t.derivative_per_mm[i][j])
    });
    if !note.is_empty() {
        println!("{note}\n");
    }
    println!("wrote {}", csv.display());
    println!("wrote {}", effect_png.display());
    println!("wrote {}", derivative_png.display());
    Ok(())
}
