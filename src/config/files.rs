//! Input files held in memory: the contents of design and road files a
//! scenario names, served instead of the disk. The Python API uses them to
//! run a design built in memory, and to send a scenario with the files it
//! names to a worker on another machine, where the same paths name the
//! same bytes (messages and summary.csv name each file by its path, as a
//! run from disk does).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::config::crg::{parse_crg, read_crg, CrgError};
use crate::config::design::{load_design, parse_design};
use crate::config::profile::{
    parse_profile_csv, parse_profile_tracks_csv, read_profile_csv, read_profile_tracks_csv,
    ProfileFileError, ProfileTracks,
};
use crate::config::InputError;
use crate::kinematics::Design;
use crate::road::profile::Profile;
use crate::road::surface::RoadSurface;

/// File contents by path; a path not held is read from the disk.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct InputFiles {
    files: BTreeMap<PathBuf, Arc<Vec<u8>>>,
}

impl InputFiles {
    /// No file held: everything is read from the disk.
    pub fn none() -> InputFiles {
        InputFiles::default()
    }

    /// Holds `bytes` as the content of `path`.
    pub fn insert(&mut self, path: impl Into<PathBuf>, bytes: Vec<u8>) {
        self.files.insert(path.into(), Arc::new(bytes));
    }

    /// The content held for `path`, if any.
    pub fn get(&self, path: &Path) -> Option<&[u8]> {
        self.files.get(path).map(|b| b.as_slice())
    }

    /// Every file held, by path.
    pub fn iter(&self) -> impl Iterator<Item = (&Path, &[u8])> {
        self.files.iter().map(|(p, b)| (p.as_path(), b.as_slice()))
    }

    /// The design at `path`: held, else [`load_design`].
    pub fn design(&self, path: &Path) -> Result<Design, InputError> {
        match self.get(path) {
            Some(bytes) => {
                let text = std::str::from_utf8(bytes).map_err(|_| {
                    InputError::read(
                        "design",
                        path,
                        crate::io::IoError::at(
                            path,
                            std::io::Error::new(
                                std::io::ErrorKind::InvalidData,
                                "stream did not contain valid UTF-8",
                            ),
                        ),
                    )
                })?;
                parse_design(text, &path.display().to_string())
            }
            None => load_design(path),
        }
    }

    /// The OpenCRG surface at `path`: held, else [`read_crg`].
    pub fn crg(&self, path: &Path) -> Result<RoadSurface, CrgError> {
        match self.get(path) {
            Some(bytes) => parse_crg(bytes, &path.display().to_string()),
            None => read_crg(path),
        }
    }

    /// The profile CSV at `path`: held, else [`read_profile_csv`].
    pub fn profile(&self, path: &Path) -> Result<Profile, ProfileFileError> {
        match self.get(path) {
            Some(bytes) => parse_profile_csv(bytes, &path.display().to_string()),
            None => read_profile_csv(path),
        }
    }

    /// The one- or two-track profile CSV at `path` (a full car's, CONVENTIONS
    /// §9): held, else [`read_profile_tracks_csv`].
    pub fn profile_tracks(&self, path: &Path) -> Result<ProfileTracks, ProfileFileError> {
        match self.get(path) {
            Some(bytes) => parse_profile_tracks_csv(bytes, &path.display().to_string()),
            None => read_profile_tracks_csv(path),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A held design is parsed from its bytes and named by its path; a
    /// path not held is read from the disk as ever.
    #[test]
    fn held_files_are_served_by_path() {
        let shipped = Path::new("scenarios/designs/paper-original.toml");
        let text = std::fs::read_to_string(shipped).unwrap();
        let mut files = InputFiles::none();
        let held = Path::new("/nowhere/held.toml");
        files.insert(
            held,
            text.replace("paper-original", "held-copy").into_bytes(),
        );
        assert_eq!(files.design(held).unwrap().name, "held-copy");
        assert_eq!(files.design(shipped).unwrap().name, "paper-original");
        files.insert("/nowhere/bad.toml", b"name = 1".to_vec());
        let e = files.design(Path::new("/nowhere/bad.toml")).unwrap_err();
        assert!(e.to_string().starts_with("/nowhere/bad.toml: "), "{e}");
    }
}
