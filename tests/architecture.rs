//! The floor plan of docs/ARCHITECTURE.md, enforced: every module imports
//! only from lower floors (or the few same-floor neighbours listed there),
//! no two files import each other in a circle, and no source file grows
//! past 700 lines (the kinematic solver excepted).
//!
//! The imports are read from the source text: every `crate::<module>` path
//! (`ridesim::<module>` in the binary) and, inside a module, every
//! `super::<file>` path, outside comments, string literals and the
//! `#[cfg(test)]` unit tests at a file's end (tests may use any floor).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Each top-level module and its floor (docs/ARCHITECTURE.md).
const FLOORS: [(&str, u8); 12] = [
    ("kinematics", 1),
    ("road", 1),
    ("analysis", 1),
    ("progress", 0),
    ("field", 0),
    ("vehicle", 2),
    ("simulate", 3),
    ("optimize", 3),
    ("io", 4),
    ("config", 4),
    ("report", 4),
    ("cli", 5),
];

/// Same-floor imports that are allowed (importer, imported): the file
/// formats and the reports both write through `io`; a road's roughness
/// (IRI, the ISO 8608 class fit) reads the class table that `road` owns.
const SAME_FLOOR: [(&str, &str); 3] = [("config", "io"), ("report", "io"), ("analysis", "road")];

/// The longest source file allowed, and the one file excepted.
const MAX_LINES: usize = 700;
const LONG_FILE_EXCEPTION: &str = "src/kinematics/solver.rs";

fn floor(module: &str) -> Option<u8> {
    FLOORS.iter().find(|(m, _)| *m == module).map(|(_, f)| *f)
}

fn source_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            source_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The source with comments, string and char literals blanked and the
/// trailing `#[cfg(test)]` module cut off.
fn code_of(text: &str) -> String {
    let text = match text.find("#[cfg(test)]") {
        Some(i) => &text[..i],
        None => text,
    };
    let b = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'/' && b.get(i + 1) == Some(&b'/') {
            while i < b.len() && b[i] != b'\n' {
                i += 1;
            }
        } else if b[i] == b'/' && b.get(i + 1) == Some(&b'*') {
            i += 2;
            while i + 1 < b.len() && !(b[i] == b'*' && b[i + 1] == b'/') {
                i += 1;
            }
            i += 2;
        } else if b[i] == b'r' && matches!(b.get(i + 1), Some(b'"') | Some(b'#')) {
            // Raw string r"..." or r#"..."#.
            let mut j = i + 1;
            let mut hashes = 0;
            while b.get(j) == Some(&b'#') {
                hashes += 1;
                j += 1;
            }
            if b.get(j) != Some(&b'"') {
                out.push('r');
                i += 1;
                continue;
            }
            j += 1;
            loop {
                if j >= b.len() {
                    break;
                }
                if b[j] == b'"'
                    && b[j + 1..]
                        .iter()
                        .take(hashes)
                        .filter(|c| **c == b'#')
                        .count()
                        == hashes
                {
                    j += 1 + hashes;
                    break;
                }
                j += 1;
            }
            out.push_str("\"\"");
            i = j;
        } else if b[i] == b'"' {
            i += 1;
            while i < b.len() && b[i] != b'"' {
                if b[i] == b'\\' {
                    i += 1;
                }
                i += 1;
            }
            i += 1;
            out.push_str("\"\"");
        } else if b[i] == b'\'' && i + 2 < b.len() && (b[i + 2] == b'\'' || b[i + 1] == b'\\') {
            // A char literal ('x', '\n'); lifetimes ('a) are kept.
            let mut j = i + 1;
            if b[j] == b'\\' {
                j += 1;
            }
            while j < b.len() && b[j] != b'\'' {
                j += 1;
            }
            i = j + 1;
            out.push_str("' '");
        } else {
            out.push(b[i] as char);
            i += 1;
        }
    }
    out
}

fn ident_at(s: &str) -> &str {
    let end = s
        .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .unwrap_or(s.len());
    &s[..end]
}

/// The first path segment after each `root::` in `code` (`crate::road::X`
/// gives "road"; `crate::{road::X, vehicle}` gives "road" and "vehicle").
fn segments_after(code: &str, root: &str) -> Vec<String> {
    let pat = format!("{root}::");
    let mut found = Vec::new();
    let mut rest = code;
    while let Some(i) = rest.find(&pat) {
        let before_ok = i == 0 || {
            let c = rest.as_bytes()[i - 1];
            !(c.is_ascii_alphanumeric() || c == b'_')
        };
        let after = &rest[i + pat.len()..];
        if before_ok {
            if let Some(group) = after.strip_prefix('{') {
                // The brace group's items at depth 1.
                let mut depth = 1;
                let mut start = true;
                for (k, c) in group.char_indices() {
                    match c {
                        '{' => depth += 1,
                        '}' => {
                            depth -= 1;
                            if depth == 0 {
                                break;
                            }
                        }
                        ',' if depth == 1 => {
                            start = true;
                            continue;
                        }
                        _ => {}
                    }
                    if start && depth == 1 && (c.is_ascii_alphanumeric() || c == '_') {
                        found.push(ident_at(&group[k..]).to_string());
                        start = false;
                    }
                }
            } else {
                let id = ident_at(after);
                if !id.is_empty() {
                    found.push(id.to_string());
                }
            }
        }
        rest = &rest[i + pat.len()..];
    }
    found
}

/// The top-level module a source file belongs to (`src/road/axle.rs` ->
/// "road", `src/io.rs` -> "io", `src/main.rs` -> "cli").
fn module_of(root: &Path, file: &Path) -> Option<String> {
    let rel = file.strip_prefix(root.join("src")).ok()?;
    let first = rel
        .components()
        .next()?
        .as_os_str()
        .to_string_lossy()
        .to_string();
    let name = first.trim_end_matches(".rs").to_string();
    match name.as_str() {
        "main" => Some("cli".into()),
        "lib" => None,
        _ => Some(name),
    }
}

struct Source {
    rel: String,
    module: String,
    dir: PathBuf,
    is_mod_file: bool,
    code: String,
    lines: usize,
}

fn sources() -> Vec<Source> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    source_files(&root.join("src"), &mut files);
    files
        .iter()
        .filter_map(|f| {
            let module = module_of(root, f)?;
            let text = std::fs::read_to_string(f).unwrap();
            Some(Source {
                rel: f
                    .strip_prefix(root)
                    .unwrap()
                    .to_string_lossy()
                    .replace('\\', "/"),
                module,
                dir: f.parent().unwrap().to_path_buf(),
                is_mod_file: f.file_name().is_some_and(|n| n == "mod.rs"),
                lines: text.lines().count(),
                code: code_of(&text),
            })
        })
        .collect()
}

#[test]
fn every_module_imports_only_from_lower_floors() {
    let mut violations = Vec::new();
    for s in sources() {
        let own = floor(&s.module)
            .unwrap_or_else(|| panic!("{}: module `{}` has no floor in FLOORS", s.rel, s.module));
        let root = if s.module == "cli" {
            "ridesim"
        } else {
            "crate"
        };
        let mut imported: BTreeSet<String> = segments_after(&s.code, root).into_iter().collect();
        if s.module == "cli" {
            // The binary's own modules are `crate::cli::...`.
            imported.extend(
                segments_after(&s.code, "crate")
                    .into_iter()
                    .filter(|m| m != "cli"),
            );
        }
        for m in imported {
            if m == s.module || m == "self" {
                continue;
            }
            let Some(theirs) = floor(&m) else {
                continue; // crate-root items (none today) or macros
            };
            let allowed = theirs < own
                || (theirs == own && SAME_FLOOR.contains(&(s.module.as_str(), m.as_str())));
            if !allowed {
                violations.push(format!(
                    "{} (`{}`, floor {own}) imports `{m}` (floor {theirs})",
                    s.rel, s.module
                ));
            }
        }
    }
    assert!(
        violations.is_empty(),
        "imports that do not run downward (docs/ARCHITECTURE.md):\n{}",
        violations.join("\n")
    );
}

#[test]
fn no_two_files_import_each_other_in_a_circle() {
    let all = sources();
    let by_path: BTreeMap<PathBuf, usize> = all
        .iter()
        .enumerate()
        .map(|(i, s)| (Path::new(env!("CARGO_MANIFEST_DIR")).join(&s.rel), i))
        .collect();
    // The file a `super::name` (or `crate::module::name`) path lands in:
    // the sibling file `name.rs` / `name/mod.rs` if there is one, else the
    // module's mod.rs, or the file that mod.rs re-exports `name` from.
    let reexports = |dir: &Path| -> BTreeMap<String, PathBuf> {
        let mut map = BTreeMap::new();
        if let Some(&i) = by_path.get(&dir.join("mod.rs")) {
            for line in all[i].code.split(';') {
                let line = line.trim();
                if let Some(rest) = line.strip_prefix("pub use ") {
                    let child = ident_at(rest).to_string();
                    let file = [
                        dir.join(format!("{child}.rs")),
                        dir.join(&child).join("mod.rs"),
                    ]
                    .into_iter()
                    .find(|p| by_path.contains_key(p));
                    if let Some(file) = file {
                        for item in rest[child.len()..]
                            .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                        {
                            if !item.is_empty() {
                                map.insert(item.to_string(), file.clone());
                            }
                        }
                    }
                }
            }
        }
        map
    };
    let resolve = |dir: &Path, name: &str| -> Option<usize> {
        for p in [
            dir.join(format!("{name}.rs")),
            dir.join(name).join("mod.rs"),
        ] {
            if let Some(&i) = by_path.get(&p) {
                return Some(i);
            }
        }
        if let Some(p) = reexports(dir).get(name) {
            return by_path.get(p).copied();
        }
        by_path.get(&dir.join("mod.rs")).copied()
    };
    let mut edges: BTreeMap<usize, BTreeSet<usize>> = BTreeMap::new();
    for (i, s) in all.iter().enumerate() {
        // `super::` of a mod.rs is the parent module; of a file, its folder's mod.rs.
        let super_dir = if s.is_mod_file {
            s.dir.parent().unwrap().to_path_buf()
        } else {
            s.dir.clone()
        };
        let code: String = if s.is_mod_file {
            // A mod.rs's own `pub use child::...` re-exports are not imports.
            s.code
                .split(';')
                .filter(|l| !l.trim().starts_with("pub use ") && !l.trim().starts_with("pub mod "))
                .collect::<Vec<_>>()
                .join(";")
        } else {
            s.code.clone()
        };
        for name in segments_after(&code, "super") {
            if let Some(j) = resolve(&super_dir, &name) {
                if j != i {
                    edges.entry(i).or_default().insert(j);
                }
            }
        }
    }
    // Depth-first search for a cycle.
    fn visit(
        n: usize,
        edges: &BTreeMap<usize, BTreeSet<usize>>,
        state: &mut Vec<u8>,
        stack: &mut Vec<usize>,
    ) -> Option<Vec<usize>> {
        state[n] = 1;
        stack.push(n);
        for &m in edges.get(&n).into_iter().flatten() {
            if state[m] == 1 {
                let at = stack.iter().position(|&x| x == m).unwrap();
                return Some(stack[at..].to_vec());
            }
            if state[m] == 0 {
                if let Some(c) = visit(m, edges, state, stack) {
                    return Some(c);
                }
            }
        }
        stack.pop();
        state[n] = 2;
        None
    }
    let mut state = vec![0u8; all.len()];
    for n in 0..all.len() {
        if state[n] == 0 {
            let mut stack = Vec::new();
            if let Some(cycle) = visit(n, &edges, &mut state, &mut stack) {
                let names: Vec<&str> = cycle.iter().map(|&i| all[i].rel.as_str()).collect();
                panic!(
                    "files importing each other in a circle: {}",
                    names.join(" -> ")
                );
            }
        }
    }
}

#[test]
fn no_source_file_is_over_700_lines() {
    let long: Vec<String> = sources()
        .iter()
        .filter(|s| s.lines > MAX_LINES && s.rel != LONG_FILE_EXCEPTION)
        .map(|s| format!("{} ({} lines)", s.rel, s.lines))
        .collect();
    assert!(
        long.is_empty(),
        "files over {MAX_LINES} lines: {}",
        long.join(", ")
    );
}

#[test]
fn the_reader_finds_imports_and_ignores_comments_and_strings() {
    // The checks above are only as good as this reader: it must see a
    // grouped import and skip what is not code.
    let code = code_of(
        "use crate::{road::RoadSpec, vehicle};\n// crate::cli in a comment\nlet s = \"crate::report\";\nlet c = '{';\nfn f<'a>(x: &'a crate::simulate::Stepper) {}\n#[cfg(test)]\nmod tests { use crate::config; }",
    );
    let found = segments_after(&code, "crate");
    assert_eq!(found, vec!["road", "vehicle", "simulate"]);
}
