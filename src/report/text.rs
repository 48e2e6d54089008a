//! Helpers for the printed tables the report builds as strings.

/// Appends a formatted line to a report string (`outln!(s)`: an empty line).
macro_rules! outln {
    ($buf:expr) => {{ $buf.push('\n'); }};
    ($buf:expr, $($arg:tt)*) => {{
        use std::fmt::Write as _;
        let _ = writeln!($buf, $($arg)*);
    }};
}
pub(crate) use outln;

/// A value with four decimals right-aligned in `width`, or `-` for none.
pub fn fmt_opt(v: Option<f64>, width: usize) -> String {
    match v {
        Some(v) => format!("{v:>width$.4}"),
        None => format!("{:>width$}", "-"),
    }
}

/// A scaled value with `decimals` decimals, or `-` for none.
pub fn fmt_scaled(v: Option<f64>, scale: f64, decimals: usize) -> String {
    match v {
        Some(x) => format!("{:.*}", decimals, x * scale),
        None => "-".to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_values_print_as_a_dash() {
        assert_eq!(fmt_opt(Some(1.23456), 8), "  1.2346");
        assert_eq!(fmt_opt(None, 3), "  -");
        assert_eq!(fmt_scaled(Some(0.01234), 1e3, 2), "12.34");
        assert_eq!(fmt_scaled(None, 1.0, 3), "-");
    }
}
