//! The suspension summary (CONVENTIONS §11) on the pages: the study's
//! designs side by side (each design's `kinematics/<design>/summary.csv`)
//! and a kinematics folder's own summary with its roll curves (its
//! `summary.csv` and `roll.csv`, drawn as `roll.png` draws them).

use std::fmt::Write as _;

use super::super::chart::{LegendPosition, LineChart, PlotError};
use super::super::summary::roll_charts;
use super::{escape, figure, fmt_cell, Table};

/// The metric names of several summary.csv tables, in the order they first
/// appear, each with its unit and definition.
fn union_rows(summaries: &[(String, Table)]) -> Vec<(String, String, String)> {
    let mut rows: Vec<(String, String, String)> = Vec::new();
    for (_, t) in summaries {
        let (Some(m), Some(u)) = (t.col("metric"), t.col("unit")) else {
            continue;
        };
        let d = t.col("definition");
        for r in &t.rows {
            let cell = |i: usize| r.get(i).cloned().unwrap_or_default();
            if !rows.iter().any(|(name, _, _)| *name == cell(m)) {
                rows.push((cell(m), cell(u), d.map(cell).unwrap_or_default()));
            }
        }
    }
    rows
}

/// A summary.csv's value of `metric` (its `value` cell), if it has the row.
fn value_of<'a>(t: &'a Table, metric: &str) -> Option<&'a str> {
    let (m, v) = (t.col("metric")?, t.col("value")?);
    t.rows
        .iter()
        .find(|r| r.get(m).map(String::as_str) == Some(metric))
        .and_then(|r| r.get(v))
        .map(String::as_str)
}

/// The summaries of `summaries` (design name, its summary.csv) side by
/// side: metric, unit, one column per design, the definition. A design
/// without a metric (its vehicle input not given, or another axle's)
/// shows "–".
pub fn summary_table(id: &str, caption: &str, summaries: &[(String, Table)]) -> String {
    let mut s = format!(
        "<div class=\"scroll\"><table id=\"{id}\"><caption>{}</caption><thead><tr><th>metric</th><th>unit</th>",
        escape(caption)
    );
    for (name, _) in summaries {
        let _ = write!(s, "<th>{}</th>", escape(name));
    }
    s.push_str("<th class=\"definition\">definition</th></tr></thead><tbody>");
    for (metric, unit, definition) in union_rows(summaries) {
        let _ = write!(
            s,
            "<tr><td><code>{}</code></td><td>{}</td>",
            escape(&metric),
            escape(&unit)
        );
        for (name, t) in summaries {
            let cell = value_of(t, &metric).map_or("–".to_string(), fmt_cell);
            let _ = write!(
                s,
                "<td data-design=\"{}\" data-metric=\"{}\">{cell}</td>",
                escape(name),
                escape(&metric)
            );
        }
        let _ = write!(
            s,
            "<td class=\"definition\">{}</td></tr>",
            escape(&definition)
        );
    }
    s.push_str("</tbody></table></div>\n");
    s
}

/// The study's block: each design's summary side by side; nothing when no
/// design's kinematics folder holds a summary.csv.
pub fn study_summary_block(summaries: &[(String, Table)]) -> String {
    if summaries.is_empty() {
        return String::new();
    }
    let mut s = String::from("<h3>Suspension summary (CONVENTIONS §11)</h3>\n");
    s.push_str(&summary_table(
        "suspension-summary",
        "Each design's kinematics/<design>/summary.csv: gradients at design, roll coefficients, anti-features, steering",
        summaries,
    ));
    s.push_str("<p>A metric a design lacks (–) needs a vehicle input its design file's <code>[vehicle]</code> does not give (the kinematics run names it), or belongs to the other axle.</p>\n");
    s
}

/// Camber (to ground and to body) and toe of both wheels against roll,
/// from roll.csv: the two panels of roll.png ([`roll_charts`]), the
/// columns the file lacks left out.
fn roll_chart_panels(roll: &Table) -> Vec<LineChart> {
    let mut charts = roll_charts("", |column| roll.xy("roll_deg", column, 1.0));
    for c in &mut charts {
        c.series.retain(|s| !s.points.is_empty());
        c.legend = LegendPosition::UpperLeft;
    }
    charts.into()
}

/// A kinematics folder's block (`dir` its path on the page, with a
/// trailing `/` or empty): its summary.csv as a table and its roll.csv as
/// roll.png's charts; each only where the folder holds the file.
pub fn folder_summary_block(
    design: &str,
    summary: Option<&Table>,
    roll: Option<&Table>,
    dir: &str,
) -> Result<String, PlotError> {
    let mut s = String::new();
    if let Some(t) = summary {
        s.push_str("<h3>Suspension summary (summary.csv)</h3>\n");
        s.push_str(&summary_table(
            "suspension-summary",
            &format!("{dir}summary.csv (CONVENTIONS §11)"),
            &[(design.to_string(), t.clone())],
        ));
    }
    if let Some(t) = roll {
        let charts: Vec<LineChart> = roll_chart_panels(t)
            .into_iter()
            .filter(|c| !c.series.is_empty())
            .collect();
        if !charts.is_empty() {
            let _ = writeln!(
                s,
                "<h3>Roll (roll.csv, as {}roll.png draws it)</h3>\n<div class=\"grid\">",
                escape(dir)
            );
            for c in &charts {
                s.push_str(&figure(c)?);
            }
            s.push_str("</div>\n");
        }
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn designs_side_by_side_keep_each_value_and_mark_a_missing_metric() {
        let h = ["metric", "value", "unit", "definition"];
        let a = Table::of_text(
            &h,
            &[
                &[
                    "camber_gain_deg_per_mm",
                    "-0.015065",
                    "deg/mm",
                    "d camber / d travel",
                ],
                &["anti_dive_pct", "-4.0674", "%", "anti-dive"],
            ],
        );
        let b = Table::of_text(
            &h,
            &[&[
                "camber_gain_deg_per_mm",
                "-0.012",
                "deg/mm",
                "d camber / d travel",
            ]],
        );
        let html = summary_table("t", "c", &[("a".into(), a), ("b".into(), b)]);
        assert!(html.contains(
            "<td data-design=\"a\" data-metric=\"camber_gain_deg_per_mm\">-0.01507</td>"
        ));
        assert!(html.contains(
            "<td data-design=\"b\" data-metric=\"camber_gain_deg_per_mm\">-0.01200</td>"
        ));
        assert!(html.contains("<td data-design=\"a\" data-metric=\"anti_dive_pct\">-4.067</td>"));
        assert!(html.contains("<td data-design=\"b\" data-metric=\"anti_dive_pct\">–</td>"));
        assert_eq!(
            html.matches("<tr><td><code>").count(),
            2,
            "one row per metric"
        );
        assert_eq!(study_summary_block(&[]), "");
    }
}
