//! A folder's files shown as they are (issue 16, item 3): its PNG charts
//! embedded in the page (their bytes as a data URL, so the page still
//! refers to nothing outside itself) and its CSV files as tables of their
//! first rows. A road folder's psd.png and profile.png are shown so; a
//! folder made by a command this page does not know shows every CSV and
//! PNG its record lists, since nothing else about it can be sourced.

use std::fmt::Write as _;

use super::super::{csv_table, escape, Table};

/// Rows of each CSV shown for a folder of a kind the page does not know
/// (the table's caption gives the file's total).
pub const SHOWN_ROWS: usize = 20;

/// The 8 bytes that open every PNG file (ISO/IEC 15948, 5.2).
pub const PNG_SIGNATURE: [u8; 8] = [0x89, b'P', b'N', b'G', 0x0D, 0x0A, 0x1A, 0x0A];

/// Whether `bytes` open as a PNG file.
pub fn is_png(bytes: &[u8]) -> bool {
    bytes.starts_with(&PNG_SIGNATURE)
}

/// A PNG file of the folder (`name`, relative to it; `dir` the folder as
/// the page names it, with its `/`) as a figure: the image itself,
/// captioned with its file.
pub fn png_figure(dir: &str, name: &str, bytes: &[u8]) -> String {
    use base64::Engine as _;
    let shown = escape(&format!("{dir}{name}"));
    format!(
        "<figure><img class=\"file\" alt=\"{shown}\" src=\"data:image/png;base64,{}\"><figcaption><code>{shown}</code>, the folder's own file</figcaption></figure>\n",
        base64::engine::general_purpose::STANDARD.encode(bytes)
    )
}

/// The id of a file's table: `file-` and its name, every character but
/// ASCII letters and digits as `-` (`a/b.csv` -> `file-a-b-csv`).
pub fn file_table_id(name: &str) -> String {
    let tail: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '-' })
        .collect();
    format!("file-{tail}")
}

/// A CSV file of the folder: every column of its first [`SHOWN_ROWS`]
/// rows, captioned with its name and how many rows it holds.
pub fn csv_head_table(dir: &str, name: &str, t: &Table) -> String {
    let n = t.rows.len();
    let caption = if n > SHOWN_ROWS {
        format!("{dir}{name}: the first {SHOWN_ROWS} of its {n} rows")
    } else {
        format!("{dir}{name}: its {n} row{}", if n == 1 { "" } else { "s" })
    };
    let head = Table {
        headers: t.headers.clone(),
        rows: t.rows.iter().take(SHOWN_ROWS).cloned().collect(),
    };
    let cols: Vec<&str> = t.headers.iter().map(String::as_str).collect();
    csv_table(&file_table_id(name), &caption, &head, &cols)
}

/// The block of a folder's own files: `tables` (name, CSV), then `images`
/// (name, PNG bytes), under `heading`; notes of the files that could not
/// be shown (`unreadable`, one sentence each). "" when there is none.
pub fn files_block(
    heading: &str,
    dir: &str,
    tables: &[(String, Table)],
    images: &[(String, Vec<u8>)],
    unreadable: &[String],
) -> String {
    if tables.is_empty() && images.is_empty() && unreadable.is_empty() {
        return String::new();
    }
    let mut s = format!("<h3>{}</h3>\n", escape(heading));
    for (name, t) in tables {
        s.push_str(&csv_head_table(dir, name, t));
    }
    for (name, bytes) in images {
        s.push_str(&png_figure(dir, name, bytes));
    }
    for u in unreadable {
        let _ = writeln!(s, "<p class=\"missing\">{}</p>", escape(u));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_long_csv_shows_its_first_rows_and_says_its_total() {
        let t = Table {
            headers: vec!["x_m".into(), "y_m".into()],
            rows: (0..45).map(|i| vec![i.to_string(), "0.5".into()]).collect(),
        };
        let html = csv_head_table("out/", "data.csv", &t);
        assert!(html.contains("<table id=\"file-data-csv\">"));
        assert!(html.contains("out/data.csv: the first 20 of its 45 rows"));
        assert_eq!(html.matches("<tr>").count(), 1 + SHOWN_ROWS);
        assert!(html.contains("<td data-col=\"x_m\">19</td>"));
        assert!(!html.contains("<td data-col=\"x_m\">20</td>"));
        let one = Table {
            rows: vec![vec!["1".into(), "2".into()]],
            ..t
        };
        assert!(csv_head_table("", "a/b.csv", &one).contains("a/b.csv: its 1 row</caption>"));
    }

    #[test]
    fn a_png_is_embedded_as_its_own_bytes() {
        let bytes = [PNG_SIGNATURE.as_slice(), b"rest"].concat();
        assert!(is_png(&bytes) && !is_png(b"GIF89a"));
        let html = png_figure("road/", "psd.png", &bytes);
        use base64::Engine as _;
        let encoded = base64::engine::general_purpose::STANDARD.encode(&bytes);
        assert!(html.contains(&format!("src=\"data:image/png;base64,{encoded}\"")));
        assert!(html.contains("<code>road/psd.png</code>"));
    }
}
