//! time_history.csv: the decimated time history of one speed, streamed
//! row by row from the run loop (a [`HistorySink`]).

use std::io::Write;

use crate::report::table::push_field;
use crate::simulate::run::HistorySink;

/// Writes CSV rows `t_s, inputs..., outputs...` to a writer.
pub struct CsvHistory<W: Write> {
    out: W,
    time_decimals: usize,
    line: String,
}

impl<W: Write> CsvHistory<W> {
    /// A sink writing `header` first; times printed with enough decimals
    /// for `step_s`.
    pub fn new(mut out: W, header: &[&str], step_s: f64) -> std::io::Result<Self> {
        writeln!(out, "{}", header.join(","))?;
        Ok(CsvHistory {
            out,
            time_decimals: decimals_of(step_s),
            line: String::with_capacity(256),
        })
    }

    pub fn into_inner(self) -> W {
        self.out
    }
}

/// The fewest decimals (<= 12) that print `step` exactly as a decimal.
fn decimals_of(step: f64) -> usize {
    (0..=12)
        .find(|&p| {
            let s = step * 10f64.powi(p as i32);
            (s - s.round()).abs() < 1e-6
        })
        .unwrap_or(12)
}

impl<W: Write> HistorySink for CsvHistory<W> {
    fn row(&mut self, t_s: f64, inputs: &[f64], outputs: &[f64]) -> std::io::Result<()> {
        use std::fmt::Write as _;
        self.line.clear();
        let _ = write!(self.line, "{t_s:.*}", self.time_decimals);
        for v in inputs.iter().chain(outputs) {
            self.line.push(',');
            push_field(&mut self.line, *v);
        }
        self.line.push('\n');
        self.out.write_all(self.line.as_bytes())
    }
}

/// The time history held in memory as columns (the Python API): the
/// values time_history.csv prints, as numbers. Times are those printed
/// (`t_s` to the decimals of the step), a non-finite value (an empty
/// field) is NaN; every other value is the very f64 the CSV's shortest
/// round-trip text reads back as.
#[derive(Debug, Clone, PartialEq)]
pub struct ColumnHistory {
    pub header: Vec<String>,
    pub columns: Vec<Vec<f64>>,
    time_decimals: usize,
}

impl ColumnHistory {
    /// An empty history of the columns `header` (`t_s` first), times
    /// rounded as [`CsvHistory`] prints them for `step_s`.
    pub fn new(header: &[&str], step_s: f64) -> Self {
        ColumnHistory {
            header: header.iter().map(|h| h.to_string()).collect(),
            columns: vec![Vec::new(); header.len()],
            time_decimals: decimals_of(step_s),
        }
    }
}

impl HistorySink for ColumnHistory {
    fn row(&mut self, t_s: f64, inputs: &[f64], outputs: &[f64]) -> std::io::Result<()> {
        let printed = format!("{t_s:.*}", self.time_decimals);
        self.columns[0].push(printed.parse().unwrap_or(t_s));
        for (column, v) in self.columns[1..]
            .iter_mut()
            .zip(inputs.iter().chain(outputs))
        {
            column.push(if v.is_finite() { *v } else { f64::NAN });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn history_rows_print_exact_times() {
        assert_eq!(decimals_of(0.001), 3);
        assert_eq!(decimals_of(0.0005), 4);
        assert_eq!(decimals_of(0.01), 2);
        let mut sink = CsvHistory::new(Vec::new(), &["t_s", "a", "b"], 0.001).unwrap();
        sink.row(0.005 * 3.0, &[1.0], &[2.5e-6]).unwrap();
        let text = String::from_utf8(sink.into_inner()).unwrap();
        assert_eq!(text, "t_s,a,b\n0.015,1,2.5e-6\n");
    }

    /// The columns hold what the CSV prints: 0.005 * 3 is
    /// 0.015000000000000001 in f64, printed (and held) as 0.015.
    #[test]
    fn column_history_holds_the_printed_values() {
        let mut sink = ColumnHistory::new(&["t_s", "a", "b"], 0.001);
        sink.row(0.005 * 3.0, &[1.0], &[f64::NAN]).unwrap();
        assert_eq!(sink.columns[0], vec![0.015]);
        assert_eq!(sink.columns[1], vec![1.0]);
        assert!(sink.columns[2][0].is_nan());
    }
}
