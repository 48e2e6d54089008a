//! The names of a corner's points (CONVENTIONS §2 and §10), kept in one
//! table, in the manner of Chrono::Vehicle's suspension templates (an enum
//! of point ids, one name per id): every design-file key, letter and
//! description is read from [`Hardpoint`]'s table, nowhere else. Which
//! points a suspension type has is its own point table
//! ([`super::suspension`]); a point two types share is one id.

use std::fmt;

/// A hardpoint of a front-right corner: the double wishbone's ten
/// required points (paper letters A, C, B, D, F, E, G, I, H, J), the two
/// optional spring ends, then the strut's top and lower mounts (§10's T
/// and S). The order is the double-wishbone design file's, the strut's
/// points last.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Hardpoint {
    LowerFrontPivot,
    LowerRearPivot,
    LowerBallJoint,
    UpperFrontPivot,
    UpperRearPivot,
    UpperBallJoint,
    TieRodOuter,
    TieRodInner,
    WheelCenter,
    SpindlePoint,
    SpringLower,
    SpringUpper,
    StrutTopMount,
    StrutLowerMount,
}

/// One row of the name table.
struct Names {
    point: Hardpoint,
    /// The design-file key (and the name in messages, variables, columns).
    key: &'static str,
    /// The seed paper's letter (CONVENTIONS §10's for the strut's mounts);
    /// `None` for the spring ends.
    letter: Option<char>,
    description: &'static str,
}

/// The one name table, in [`Hardpoint`] order.
const TABLE: [Names; Hardpoint::COUNT] = [
    Names {
        point: Hardpoint::LowerFrontPivot,
        key: "lower_front_pivot",
        letter: Some('A'),
        description: "lower arm, front pivot (body)",
    },
    Names {
        point: Hardpoint::LowerRearPivot,
        key: "lower_rear_pivot",
        letter: Some('C'),
        description: "lower arm, rear pivot (body)",
    },
    Names {
        point: Hardpoint::LowerBallJoint,
        key: "lower_ball_joint",
        letter: Some('B'),
        description: "lower ball joint (lower arm / upright)",
    },
    Names {
        point: Hardpoint::UpperFrontPivot,
        key: "upper_front_pivot",
        letter: Some('D'),
        description: "upper arm, front pivot (body)",
    },
    Names {
        point: Hardpoint::UpperRearPivot,
        key: "upper_rear_pivot",
        letter: Some('F'),
        description: "upper arm, rear pivot (body)",
    },
    Names {
        point: Hardpoint::UpperBallJoint,
        key: "upper_ball_joint",
        letter: Some('E'),
        description: "upper ball joint (upper arm / upright)",
    },
    Names {
        point: Hardpoint::TieRodOuter,
        key: "tie_rod_outer",
        letter: Some('G'),
        description: "outer tie-rod end (upright)",
    },
    Names {
        point: Hardpoint::TieRodInner,
        key: "tie_rod_inner",
        letter: Some('I'),
        description: "inner tie-rod end (rack; body on a rear toe link)",
    },
    Names {
        point: Hardpoint::WheelCenter,
        key: "wheel_center",
        letter: Some('H'),
        description: "wheel centre (upright)",
    },
    Names {
        point: Hardpoint::SpindlePoint,
        key: "spindle_point",
        letter: Some('J'),
        description: "inboard point on the spin axis, H - J gives s (upright)",
    },
    Names {
        point: Hardpoint::SpringLower,
        key: "spring_lower",
        letter: None,
        description: "spring (coil-over) end on the arm named by the spring's arm; a strut's lower spring seat, on the strut tube (upright)",
    },
    Names {
        point: Hardpoint::SpringUpper,
        key: "spring_upper",
        letter: None,
        description: "spring (coil-over) end on the body; a strut's upper spring seat, carried by the top mount",
    },
    Names {
        point: Hardpoint::StrutTopMount,
        key: "strut_top_mount",
        letter: Some('T'),
        description: "strut top mount, its centre on the strut axis (body)",
    },
    Names {
        point: Hardpoint::StrutLowerMount,
        key: "strut_lower_mount",
        letter: Some('S'),
        description: "a point of the strut axis fixed in the upright (strut tube)",
    },
];

impl Hardpoint {
    /// Every hardpoint.
    pub const COUNT: usize = 14;
    /// A double wishbone's required ones (A..J), which come first.
    pub const REQUIRED_COUNT: usize = 10;

    /// Every hardpoint, in enum order (a double wishbone's required points,
    /// the spring ends, the strut's mounts).
    pub const ALL: [Hardpoint; Hardpoint::COUNT] = {
        let mut all = [Hardpoint::LowerFrontPivot; Hardpoint::COUNT];
        let mut i = 0;
        while i < Hardpoint::COUNT {
            all[i] = TABLE[i].point;
            i += 1;
        }
        all
    };

    /// The design-file keys, in [`Hardpoint::ALL`] order.
    pub const NAMES: [&'static str; Hardpoint::COUNT] = {
        let mut names = [""; Hardpoint::COUNT];
        let mut i = 0;
        while i < Hardpoint::COUNT {
            names[i] = TABLE[i].key;
            i += 1;
        }
        names
    };

    /// The design-file key, e.g. `lower_front_pivot`.
    pub fn name(self) -> &'static str {
        TABLE[self as usize].key
    }

    /// The seed paper's letter (A..J), §10's T and S for the strut's
    /// mounts; `None` for the spring ends.
    pub fn letter(self) -> Option<char> {
        TABLE[self as usize].letter
    }

    /// What the point is and which body carries it.
    pub fn description(self) -> &'static str {
        TABLE[self as usize].description
    }

    /// The hardpoint of a design-file key.
    pub fn from_name(name: &str) -> Option<Hardpoint> {
        Hardpoint::ALL.into_iter().find(|p| p.name() == name)
    }

    /// Whether a double-wishbone design must give the point (the first
    /// ten); any type's rule is [`super::SuspensionKind::requires`].
    pub fn is_required(self) -> bool {
        (self as usize) < Hardpoint::REQUIRED_COUNT
    }
}

impl fmt::Display for Hardpoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A coordinate axis (CONVENTIONS §1: x rearward, y outboard, z up).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    pub fn name(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Z => "z",
        }
    }

    pub fn from_name(s: &str) -> Option<Axis> {
        Axis::ALL.into_iter().find(|a| a.name() == s)
    }

    /// The index of the coordinate in a point vector.
    pub fn index(self) -> usize {
        self as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn name_table_is_in_enum_order_and_every_name_parses_back() {
        for (i, p) in Hardpoint::ALL.into_iter().enumerate() {
            assert_eq!(p as usize, i, "{p:?}");
            assert_eq!(Hardpoint::from_name(p.name()), Some(p));
            assert_eq!(Hardpoint::NAMES[i], p.name());
            assert_eq!(p.to_string(), p.name());
            assert!(!p.description().is_empty());
            // The ten required points of a double wishbone and the strut's
            // two mounts carry letters; the spring ends do not.
            assert_eq!(
                p.is_required()
                    || matches!(p, Hardpoint::StrutTopMount | Hardpoint::StrutLowerMount),
                p.letter().is_some(),
                "{p:?}"
            );
        }
        assert_eq!(Hardpoint::from_name("nonsense"), None);
        assert_eq!(Hardpoint::from_name("Lower_front_pivot"), None);
    }

    #[test]
    fn names_and_letters_are_unique_and_match_the_conventions() {
        for a in Hardpoint::ALL {
            for b in Hardpoint::ALL {
                if a != b {
                    assert_ne!(a.name(), b.name());
                    if a.letter().is_some() {
                        assert_ne!(a.letter(), b.letter());
                    }
                }
            }
        }
        // CONVENTIONS §2: the paper letters in design-file order; §10's
        // T and S after them.
        let letters: String = Hardpoint::ALL.iter().filter_map(|p| p.letter()).collect();
        assert_eq!(letters, "ACBDFEGIHJTS");
        assert_eq!(Hardpoint::UpperBallJoint.name(), "upper_ball_joint");
        assert_eq!(Hardpoint::UpperBallJoint.letter(), Some('E'));
    }

    #[test]
    fn axes_parse_back_and_index_a_vector() {
        for (i, a) in Axis::ALL.into_iter().enumerate() {
            assert_eq!(Axis::from_name(a.name()), Some(a));
            assert_eq!(a.index(), i);
        }
        assert_eq!(Axis::from_name("w"), None);
    }
}
