//! One field-error type for every value that cannot be used: the key path
//! (`vehicle.front.spring_rate_n_per_m`, `hardpoints.upper_ball_joint`),
//! the value found and what is expected. The science returns it from its
//! own checks; a file loader adds the file name (`config::InputError`).

/// A value that cannot be used, named by its key path.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{key} = {value}: expected {expected}")]
pub struct FieldError {
    /// Dotted key path, tables first: `vehicle.front.tyre_rate_n_per_m`.
    pub key: String,
    /// The value as found (as the user wrote it, where possible).
    pub value: String,
    /// What would have been accepted.
    pub expected: String,
}

impl FieldError {
    pub fn new(
        key: impl Into<String>,
        value: impl Into<String>,
        expected: impl Into<String>,
    ) -> Self {
        FieldError {
            key: key.into(),
            value: value.into(),
            expected: expected.into(),
        }
    }

    /// The same error one table deeper: `table.key`.
    pub fn within(mut self, table: &str) -> Self {
        if !table.is_empty() {
            self.key = format!("{table}.{}", self.key);
        }
        self
    }
}

/// The one rule for a name that becomes an output folder and is drawn in
/// chart titles (a scenario's, a design's): ASCII letters, digits, `-`,
/// `_`, `.`, not starting with `.`. A path separator or `..` would leave
/// the output folder, and a character outside the embedded font would be
/// drawn as a box.
pub fn check_folder_name(key: &str, name: &str) -> Result<(), FieldError> {
    if name.is_empty()
        || name.starts_with('.')
        || !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c))
    {
        return Err(FieldError::new(
            key,
            format!("{name:?}"),
            "a folder-safe name: letters, digits, '-', '_', '.' (not starting with '.')",
        ));
    }
    Ok(())
}

/// An error and its chain of causes on one line, `error: cause: cause's
/// cause`, as the binary prints every error (anyhow's `{:#}`).
pub fn error_chain_text(e: &(dyn std::error::Error + 'static)) -> String {
    let mut text = e.to_string();
    let mut cur = e.source();
    while let Some(s) = cur {
        text.push_str(": ");
        text.push_str(&s.to_string());
        cur = s.source();
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_key_value_and_expectation_and_nests() {
        let e = FieldError::new("tyre_rate_n_per_m", "-1", "> 0 in N/m").within("vehicle.front");
        assert_eq!(
            e.to_string(),
            "vehicle.front.tyre_rate_n_per_m = -1: expected > 0 in N/m"
        );
        assert_eq!(FieldError::new("a", "1", "b").within("").key, "a");
    }

    #[test]
    fn folder_names_are_ascii_and_stay_inside_the_folder() {
        for ok in ["paper-original", "paper_original.v2", "A1"] {
            assert!(check_folder_name("name", ok).is_ok(), "{ok}");
        }
        for bad in ["", ".hidden", "..", "a/b", "a\\b", "Ω-design", "two words"] {
            let e = check_folder_name("name", bad).unwrap_err();
            assert_eq!(e.key, "name");
            assert!(e.expected.starts_with("a folder-safe name"), "{bad}");
        }
    }
}
