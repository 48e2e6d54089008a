//! The hidden folders ridesim keeps beside an output folder while it
//! writes it (`.ridesim-stage-*`, the new folder; `.ridesim-old-*`, the old
//! one during the swap), named with their owner (`<pid>~<host>~`), and
//! their removal once their owner is gone: a run killed with SIGKILL (or
//! a power cut) cannot remove its own.

use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

use super::{parent_dir, IoError, Notice};

/// The kinds of hidden folder ridesim makes beside an output folder.
const KINDS: [&str; 2] = ["stage", "old"];

/// A hidden folder whose owner cannot be checked (made by another host,
/// or named without an owner by an older ridesim) is taken as stale once
/// untouched this long.
pub const STALE_AFTER: Duration = Duration::from_secs(24 * 3600);

/// This host's name, as `gethostname` gives it ("" where it cannot be told),
/// with any `~` (the owner tag's separator) replaced.
fn host_name() -> String {
    #[cfg(unix)]
    {
        let mut buf = [0u8; 256];
        // SAFETY: `buf` is a valid buffer of the length passed; gethostname
        // writes at most that many bytes.
        let rc = unsafe { libc::gethostname(buf.as_mut_ptr().cast(), buf.len()) };
        if rc == 0 {
            let end = buf.iter().position(|&b| b == 0).unwrap_or(buf.len());
            return String::from_utf8_lossy(&buf[..end]).replace(['~', '/'], "_");
        }
    }
    String::new()
}

/// The owner tag of this process: `<pid>~<host>`.
fn owner_tag() -> String {
    format!("{}~{}", std::process::id(), host_name())
}

/// A hidden folder beside `dest` named `.ridesim-<kind>-<pid>~<host>~<dest
/// name>-XXXXXX`, readable as the umask allows (not tempfile's private
/// 0700: it becomes an output folder).
pub(crate) fn hidden_dir_beside(dest: &Path, kind: &str) -> Result<tempfile::TempDir, IoError> {
    let parent = parent_dir(dest);
    let name = dest
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".to_string());
    let prefix = format!(".ridesim-{kind}-{}~{name}-", owner_tag());
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o777));
    }
    builder
        .tempdir_in(&parent)
        .map_err(|error| IoError::Folder {
            // The folder the user named, not its parent (issue 16 item 18).
            path: dest.to_path_buf(),
            error,
        })
}

/// A hidden folder's kind, owner (pid, host) if its name gives one, and
/// the output folder's name it was made for.
struct Hidden<'a> {
    kind: &'a str,
    owner: Option<(u32, &'a str)>,
    dest_name: &'a str,
}

/// Reads a hidden folder's name (see [`hidden_dir_beside`]); `None` for
/// any other name.
fn parse_hidden(name: &str) -> Option<Hidden<'_>> {
    let rest = name.strip_prefix(".ridesim-")?;
    let (kind, rest) = rest.split_once('-')?;
    let kind = KINDS.iter().find(|k| **k == kind)?;
    // The random suffix tempfile adds: `-XXXXXX`.
    let (body, _) = rest.rsplit_once('-')?;
    let mut fields = body.splitn(3, '~');
    let first = fields.next()?;
    match (fields.next(), fields.next()) {
        (Some(host), Some(dest_name)) => Some(Hidden {
            kind,
            owner: first.parse().ok().map(|pid| (pid, host)),
            dest_name,
        }),
        // An older ridesim's name: `.ridesim-<kind>-<dest name>-XXXXXX`.
        _ => Some(Hidden {
            kind,
            owner: None,
            dest_name: body,
        }),
    }
}

/// Whether process `pid` runs on this host (`kill(pid, 0)`: only
/// "no such process" counts as gone).
fn process_alive(pid: u32) -> bool {
    #[cfg(unix)]
    {
        let Ok(pid) = libc::pid_t::try_from(pid) else {
            return false;
        };
        // SAFETY: signal 0 only checks that the process exists.
        let rc = unsafe { libc::kill(pid, 0) };
        if rc == 0 {
            return true;
        }
        std::io::Error::last_os_error().raw_os_error() != Some(libc::ESRCH)
    }
    #[cfg(not(unix))]
    {
        let _ = pid;
        true
    }
}

/// Why the hidden folder `path` is stale, if it is: its owner on this
/// host is gone, or (owner unknown or elsewhere) it has not been touched
/// for [`STALE_AFTER`].
fn stale_reason(path: &Path, hidden: &Hidden) -> Option<String> {
    if let Some((pid, host)) = hidden.owner {
        if host == host_name() {
            if pid == std::process::id() || process_alive(pid) {
                return None;
            }
            return Some(format!(
                "process {pid}, which made it, is no longer running"
            ));
        }
    }
    let modified = std::fs::symlink_metadata(path)
        .and_then(|m| m.modified())
        .ok()?;
    let age = SystemTime::now().duration_since(modified).ok()?;
    (age >= STALE_AFTER).then(|| {
        format!(
            "untouched for {:.0} hours and made by no process ridesim can check",
            age.as_secs_f64() / 3600.0
        )
    })
}

/// Removes the stale hidden folders beside `dest` (those of any output
/// folder there), saying what each was. An old folder left aside by a run
/// killed during its swap, whose destination is missing, is put back
/// instead of removed.
pub fn clean_stale_beside(dest: &Path) -> Vec<Notice> {
    let parent = parent_dir(dest);
    let Ok(entries) = std::fs::read_dir(&parent) else {
        return Vec::new();
    };
    let mut notices = Vec::new();
    let mut found: Vec<PathBuf> = entries.flatten().map(|e| e.path()).collect();
    found.sort();
    for path in found {
        let Some(name) = path.file_name().and_then(|n| n.to_str()) else {
            continue;
        };
        let Some(hidden) = parse_hidden(name) else {
            continue;
        };
        if !std::fs::symlink_metadata(&path).is_ok_and(|m| m.is_dir()) {
            continue;
        }
        let Some(reason) = stale_reason(&path, &hidden) else {
            continue;
        };
        let target = parent.join(hidden.dest_name);
        let old = path.join("old");
        if hidden.kind == "old" && old.is_dir() && !target.exists() {
            if std::fs::rename(&old, &target).is_ok() {
                let _ = std::fs::remove_dir_all(&path);
                notices.push(Notice::Note(format!(
                    "restored {} from {} (a run was stopped while swapping it in; {reason})",
                    target.display(),
                    path.display()
                )));
            }
            continue;
        }
        let what = if hidden.kind == "stage" {
            "the staging folder of an unfinished run"
        } else {
            "the previous outputs an unfinished run had set aside"
        };
        match std::fs::remove_dir_all(&path) {
            Ok(()) => notices.push(Notice::Note(format!(
                "removed {}, {what} ({reason})",
                path.display()
            ))),
            Err(e) => notices.push(Notice::Warning(format!(
                "{}: {what} ({reason}) could not be removed: {e}",
                path.display()
            ))),
        }
    }
    notices
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hidden_names_read_back() {
        let h = parse_hidden(".ridesim-stage-123~box-1~paper-original-Ab3dEf").unwrap();
        assert_eq!(h.kind, "stage");
        assert_eq!(h.owner, Some((123, "box-1")));
        assert_eq!(h.dest_name, "paper-original");
        let old = parse_hidden(".ridesim-old-results-x9Y8z7").unwrap();
        assert_eq!(old.owner, None);
        assert_eq!(old.dest_name, "results");
        assert!(parse_hidden(".ridesim-abc.tmp").is_none());
        assert!(parse_hidden("paper").is_none());
    }

    #[test]
    fn a_dead_owners_stage_goes_and_a_live_ones_stays() {
        let dir = tempfile::tempdir().unwrap();
        let dest = dir.path().join("out");
        let live = hidden_dir_beside(&dest, "stage").unwrap();
        // pid 0x7fff_fff0 is above any Linux pid_max (at most 2^22).
        let dead = dir.path().join(format!(
            ".ridesim-stage-2147483632~{}~out-aaaaaa",
            host_name()
        ));
        std::fs::create_dir(&dead).unwrap();
        std::fs::write(dead.join("x.csv"), "1").unwrap();
        let notices = clean_stale_beside(&dest);
        assert_eq!(notices.len(), 1, "{notices:?}");
        assert!(!dead.exists());
        assert!(live.path().exists());
    }

    #[test]
    fn an_old_folder_set_aside_is_put_back_when_its_place_is_empty() {
        let dir = tempfile::tempdir().unwrap();
        let dest = dir.path().join("out");
        let aside = dir.path().join(format!(
            ".ridesim-old-2147483632~{}~out-bbbbbb",
            host_name()
        ));
        std::fs::create_dir_all(aside.join("old")).unwrap();
        std::fs::write(aside.join("old/summary.csv"), "kept").unwrap();
        let notices = clean_stale_beside(&dest);
        assert!(
            matches!(&notices[..], [Notice::Note(n)] if n.starts_with("restored")),
            "{notices:?}"
        );
        assert_eq!(
            std::fs::read_to_string(dest.join("summary.csv")).unwrap(),
            "kept"
        );
        assert!(!aside.exists());
    }
}
