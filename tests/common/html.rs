//! Helpers shared by the tests of `ridesim report`'s pages: a page's table
//! against the CSV file it came from, and headless Chromium's rendering.

use std::path::Path;
use std::process::Command;

use super::{assert_success, read_csv};

/// The rows of the page's table `id`, each as (data-col, cell text).
pub fn table_cells(html: &str, id: &str) -> Vec<Vec<(String, String)>> {
    let start = html
        .find(&format!("<table id=\"{id}\">"))
        .unwrap_or_else(|| panic!("no table {id}"));
    let end = start + html[start..].find("</table>").unwrap();
    let body = &html[start..end];
    let body = &body[body.find("<tbody>").unwrap()..];
    body.split("<tr>")
        .skip(1)
        .map(|row| {
            row.split("<td")
                .skip(1)
                .filter_map(|td| {
                    let col = td.strip_prefix(" data-col=\"")?;
                    let (col, rest) = col.split_once('"')?;
                    let text = &rest[rest.find('>')? + 1..rest.find("</td>")?];
                    Some((col.to_string(), text.to_string()))
                })
                .collect()
        })
        .collect()
}

/// `s` with the page's HTML escapes undone.
pub fn unescape(s: &str) -> String {
    s.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&amp;", "&")
}

/// A shown cell against its CSV value: equal as numbers to the 4
/// significant digits shown (half a unit of the 4th digit), or equal text.
pub fn assert_cell(shown: &str, csv: &str, what: &str) {
    match (shown.parse::<f64>(), csv.parse::<f64>()) {
        (Ok(a), Ok(b)) => assert!(
            (a - b).abs() <= 5e-4 * b.abs() + 1e-300,
            "{what}: shown {shown}, csv {csv}"
        ),
        _ => assert_eq!(unescape(shown), csv, "{what}"),
    }
}

/// Every cell of table `id` (cells carry their CSV column in data-col)
/// equals its value in `file`, row by row, and every row is shown; returns
/// the number of cells compared.
pub fn check_table(html: &str, id: &str, file: &Path) -> usize {
    let (h, rows) = read_csv(file);
    let shown = table_cells(html, id);
    assert_eq!(shown.len(), rows.len(), "{id}: rows of {}", file.display());
    let mut n = 0;
    for (srow, crow) in shown.iter().zip(&rows) {
        assert!(!srow.is_empty(), "{id}: an empty row");
        for (col, text) in srow {
            let i = h.iter().position(|x| x == col).unwrap();
            assert_cell(text, &crow[i], &format!("{id} {col}"));
            n += 1;
        }
    }
    n
}

/// Headless Chromium, where it is installed (`None`: the test is skipped,
/// and says so).
pub fn chromium() -> Option<&'static Path> {
    let chromium = Path::new("/usr/bin/chromium");
    if chromium.exists() {
        Some(chromium)
    } else {
        println!("skipped: chromium not installed");
        None
    }
}

/// Chromium renders `page` in a window of `width` x `height` px into
/// `target` (a `--screenshot=FILE` or `--print-to-pdf=FILE` argument),
/// with a fresh profile, and succeeds.
pub fn chromium_renders(chromium: &Path, page: &Path, (width, height): (u32, u32), target: &str) {
    let profile = tempfile::tempdir().unwrap();
    let st = Command::new(chromium)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
        ])
        .arg(format!("--window-size={width},{height}"))
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .arg(target)
        .arg(format!("file://{}", page.display()))
        .output()
        .unwrap();
    assert_success(&st);
}

/// The screenshot `shot` is `width` x `height` px and not blank: more
/// than one pixel in 50 is not white.
pub fn assert_inked(shot: &Path, (width, height): (u32, u32)) {
    let img = image::open(shot).unwrap().to_rgb8();
    assert_eq!(img.dimensions(), (width, height));
    let ink = img.pixels().filter(|p| p.0 != [255, 255, 255]).count();
    assert!(
        ink > (width * height / 50) as usize,
        "{ink} non-white pixels"
    );
}
