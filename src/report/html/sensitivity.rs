//! The sensitivity section of the page (the paper's Table 2 as a heat
//! map of sensitivity.csv's `effect_pct`), and its table for any folder.

use std::fmt::Write as _;

use super::{escape, fmt_cell, missing, ReportInput, Table};

/// A heat-map colour for `v` against the largest magnitude `max`: blue
/// for negative, red for positive, white at zero.
fn heat(v: f64, max: f64) -> String {
    let f = if max > 0.0 {
        (v.abs() / max).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let k = (255.0 - 150.0 * f).round() as u8;
    if v >= 0.0 {
        format!("rgb(255,{k},{k})")
    } else {
        format!("rgb({k},{k},255)")
    }
}

pub(super) fn sensitivity_section(input: &ReportInput) -> String {
    let mut s = String::from(
        "<section id=\"sensitivity\"><h2>3. Hardpoint sensitivity (the paper's Table 2)</h2>\n",
    );
    match &input.sensitivity {
        Some(t) => s.push_str(&sensitivity_block(t)),
        None => s.push_str(&missing("sensitivity/<design>/sensitivity.csv")),
    }
    s.push_str("</section>\n");
    s
}

/// The effect table of one sensitivity.csv (a heat map of `effect_pct`,
/// variables by responses), with what it shows and leaves out.
pub fn sensitivity_block(t: &Table) -> String {
    let mut s = String::new();
    let (Some(vi), Some(ri), Some(ei)) =
        (t.col("variable"), t.col("response"), t.col("effect_pct"))
    else {
        s.push_str(&missing(
            "the variable, response and effect_pct columns of sensitivity.csv",
        ));
        return s;
    };
    let mut vars: Vec<&str> = Vec::new();
    let mut all: Vec<&str> = Vec::new();
    for r in &t.rows {
        let (v, q) = (r[vi].as_str(), r[ri].as_str());
        if !vars.contains(&v) {
            vars.push(v);
        }
        if !all.contains(&q) {
            all.push(q);
        }
    }
    // A response whose differences are exactly 0 for every variable is
    // zero by construction: left out, and named.
    let zero = |q: &str| {
        let cols: Vec<usize> = [
            "derivative_per_mm",
            "derivative_minus_per_mm",
            "derivative_plus_per_mm",
        ]
        .iter()
        .filter_map(|c| t.col(c))
        .collect();
        !cols.is_empty()
            && t.rows
                .iter()
                .filter(|r| r[ri] == q)
                .all(|r| cols.iter().all(|&c| r[c].parse::<f64>() == Ok(0.0)))
    };
    let (left_out, resps): (Vec<&str>, Vec<&str>) = all.iter().partition(|q| zero(q));
    let di = t.col("differentiable");
    let max = t
        .rows
        .iter()
        .filter(|r| resps.contains(&r[ri].as_str()))
        .filter_map(|r| r[ei].parse::<f64>().ok())
        .filter(|x| x.is_finite())
        .fold(0.0f64, |m, x| m.max(x.abs()));
    let _ = writeln!(
        s,
        "<p>Each design variable's effect on each response, the {} (effect_pct of sensitivity.csv, from the central difference); the colour grows with the magnitude (red +, blue -); n/a where the nominal value is below 0.001 (a percentage of about zero is undefined); * where the response is not differentiable (its backward and forward differences disagree: read effect_minus_pct and effect_plus_pct of sensitivity.csv).{}</p>",
        crate::report::sensitivity::EFFECT_DEFINITION,
        if left_out.is_empty() {
            String::new()
        } else {
            format!(
                " Left out: {}, zero by construction (no variable moves them: every difference in sensitivity.csv is 0); sensitivity.csv keeps them.",
                escape(&left_out.join(", "))
            )
        }
    );
    s.push_str("<div class=\"scroll\"><table id=\"sensitivity-table\"><caption>Effect (%)</caption><thead><tr><th>variable</th>");
    for q in &resps {
        let _ = write!(s, "<th>{} (%)</th>", escape(q));
    }
    s.push_str("</tr></thead><tbody>");
    for v in &vars {
        let _ = write!(s, "<tr><td>{}</td>", escape(v));
        for q in &resps {
            let row = t.rows.iter().find(|r| r[vi] == *v && r[ri] == *q);
            match row.map(|r| (r[ei].as_str(), r)) {
                Some((c, r)) => {
                    let x: f64 = c.parse().unwrap_or(f64::NAN);
                    let bg = if x.is_finite() {
                        heat(x, max)
                    } else {
                        "#f4f4f4".into()
                    };
                    let mark = if di.is_some_and(|d| r[d] == "false") {
                        "*"
                    } else {
                        ""
                    };
                    let text = if c.is_empty() {
                        "n/a".into()
                    } else {
                        fmt_cell(c)
                    };
                    let _ = write!(
                        s,
                        "<td data-col=\"effect_pct\" style=\"background:{bg}\">{text}{mark}</td>"
                    );
                }
                None => s.push_str("<td>-</td>"),
            }
        }
        s.push_str("</tr>");
    }
    s.push_str("</tbody></table></div>\n");
    s
}
