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

/// `v` with `decimals` decimals, never as a negative zero: a value that
/// rounds to zero prints as `0.0000`, not `-0.0000`.
pub fn fixed(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    match s.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => s,
    }
}

/// A value with four decimals right-aligned in `width`, or `-` for none.
pub fn fmt_opt(v: Option<f64>, width: usize) -> String {
    match v {
        Some(v) => format!("{:>width$}", fixed(v, 4)),
        None => format!("{:>width$}", "-"),
    }
}

/// A scaled value with `decimals` decimals, or `-` for none.
pub fn fmt_scaled(v: Option<f64>, scale: f64, decimals: usize) -> String {
    match v {
        Some(x) => fixed(x * scale, decimals),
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

    /// -3e-5 deg of static camber once printed as `-0.0000`.
    #[test]
    fn no_negative_zero() {
        assert_eq!(fmt_opt(Some(-3e-5), 8), "  0.0000");
        assert_eq!(fmt_opt(Some(-0.0), 7), " 0.0000");
        assert_eq!(fmt_scaled(Some(-1e-9), 1e3, 2), "0.00");
        assert_eq!(fmt_opt(Some(-0.00006), 8), " -0.0001");
        assert_eq!(fixed(-1.5, 1), "-1.5");
        assert_eq!(fixed(-0.04, 1), "0.0");
    }
}
