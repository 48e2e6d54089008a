//! The suspension types and, per type, its one point table: which
//! hardpoints (CONVENTIONS §2) a design of the type gives, in design-file
//! order, which of them are required, which point is the top of the
//! kingpin axis, and the geometric checks of its design files. In the
//! manner of Chrono::Vehicle's suspension templates, a type is its point
//! table plus its solver; everything else (sweeps, metrics, tables over
//! travel, the optimizer, the ride coupling) reads a design through
//! [`crate::kinematics::Linkage`] and never asks which type it is.
//!
//! The point ids are one enum, [`Hardpoint`] (its key, letter and
//! description in one name table): a point that two types share (the lower
//! arm, the tie rod, the wheel, the spring seats) is one id with one key,
//! so a caller addresses `Hardpoint::WheelCenter` of any design alike.

use super::hardpoint::Hardpoint;

/// A suspension type: the value of a design file's `suspension` key.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SuspensionKind {
    /// Short-long arm (the seed paper's): two wishbones, the kingpin axis
    /// through the two ball joints.
    DoubleWishbone,
    /// MacPherson strut (CONVENTIONS §10): the upper arm replaced by a
    /// strut, rigid with the upright, sliding and turning in a top mount
    /// on the body; the kingpin axis through the lower ball joint and the
    /// top mount.
    MacPherson,
}

/// One row of a type's point table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PointRow {
    pub point: Hardpoint,
    /// Whether every design of the type gives the point (the spring seats
    /// are optional).
    pub required: bool,
}

/// Two points that must not coincide (a zero-length axis or link).
pub(super) struct Distinct {
    pub point: Hardpoint,
    pub other: Hardpoint,
    pub expected: &'static str,
}

/// A point that must lie off the axis through `a` and `b`.
pub(super) struct OffAxis {
    pub point: Hardpoint,
    pub a: Hardpoint,
    pub b: Hardpoint,
    /// The axis's name in the message.
    pub axis: &'static str,
    /// Why, appended to the message ("" or ", so that ...").
    pub why: &'static str,
}

/// A point that must lie above another (z larger).
pub(super) struct Above {
    pub upper: Hardpoint,
    pub lower: Hardpoint,
    pub expected: &'static str,
}

/// Everything a type declares besides its solver and its drawing.
struct Table {
    /// The design-file value of `suspension`.
    name: &'static str,
    /// A human name.
    label: &'static str,
    /// Its points, in design-file order.
    points: &'static [PointRow],
    /// The upper end of the kingpin axis (the lower end is always
    /// `lower_ball_joint`).
    kingpin_upper: Hardpoint,
    /// Whether a `[spring] arm` names the arm carrying `spring_lower`.
    spring_arm: bool,
    distinct: &'static [Distinct],
    off_axis: &'static [OffAxis],
    above: &'static [Above],
}

const fn required(point: Hardpoint) -> PointRow {
    PointRow {
        point,
        required: true,
    }
}

const fn optional(point: Hardpoint) -> PointRow {
    PointRow {
        point,
        required: false,
    }
}

use Hardpoint::*;

/// The double wishbone's points (CONVENTIONS §2), paper letters A, C, B,
/// D, F, E, G, I, H, J, then the optional coil-over ends.
const DOUBLE_WISHBONE_POINTS: [PointRow; 12] = [
    required(LowerFrontPivot),
    required(LowerRearPivot),
    required(LowerBallJoint),
    required(UpperFrontPivot),
    required(UpperRearPivot),
    required(UpperBallJoint),
    required(TieRodOuter),
    required(TieRodInner),
    required(WheelCenter),
    required(SpindlePoint),
    optional(SpringLower),
    optional(SpringUpper),
];

/// The strut's points (CONVENTIONS §10): the double wishbone's with the
/// upper arm replaced by the top mount T and a point S of the strut axis;
/// the spring seats on the strut tube and the top mount.
const MACPHERSON_POINTS: [PointRow; 11] = [
    required(LowerFrontPivot),
    required(LowerRearPivot),
    required(LowerBallJoint),
    required(StrutTopMount),
    required(StrutLowerMount),
    required(TieRodOuter),
    required(TieRodInner),
    required(WheelCenter),
    required(SpindlePoint),
    optional(SpringLower),
    optional(SpringUpper),
];

/// The one table per type, in [`SuspensionKind`] order.
const TABLES: [Table; SuspensionKind::COUNT] = [DOUBLE_WISHBONE, MACPHERSON];

/// A table's rows (each a check of [`super::hardpoints::Design`]'s):
/// two points that must differ, a point off an axis, one point above
/// another.
const fn distinct(point: Hardpoint, other: Hardpoint, expected: &'static str) -> Distinct {
    Distinct {
        point,
        other,
        expected,
    }
}

const fn off_axis(
    point: Hardpoint,
    (a, b): (Hardpoint, Hardpoint),
    axis: &'static str,
    why: &'static str,
) -> OffAxis {
    OffAxis {
        point,
        a,
        b,
        axis,
        why,
    }
}

const fn above(upper: Hardpoint, lower: Hardpoint, expected: &'static str) -> Above {
    Above {
        upper,
        lower,
        expected,
    }
}

/// The checks of what every type has (CONVENTIONS §2, §10): the lower
/// arm, the tie rod and the spin axis; each type's table lists them
/// among its own, in the order its checks run.
const LOWER_PIVOTS_DISTINCT: Distinct = distinct(
    LowerRearPivot,
    LowerFrontPivot,
    "distinct lower pivots (the lower arm's pivot axis has zero length)",
);
const TIE_ROD_DISTINCT: Distinct = distinct(
    TieRodInner,
    TieRodOuter,
    "distinct tie-rod ends (the tie rod has zero length)",
);
const SPIN_AXIS_DISTINCT: Distinct = distinct(
    SpindlePoint,
    WheelCenter,
    "distinct points (the spin axis has zero length)",
);
const LOWER_BALL_JOINT_OFF_AXIS: OffAxis = off_axis(
    LowerBallJoint,
    (LowerFrontPivot, LowerRearPivot),
    "lower pivot",
    "",
);

/// The tie rod's outer end off the kingpin axis `lower_ball_joint` -
/// `upper` (every type's check, with the type's top of the axis).
const fn tie_rod_off_kingpin(upper: Hardpoint) -> OffAxis {
    off_axis(
        TieRodOuter,
        (LowerBallJoint, upper),
        "kingpin",
        ", so that the tie rod can hold the upright",
    )
}

const DOUBLE_WISHBONE: Table = Table {
    name: "double-wishbone",
    label: "double wishbone",
    points: &DOUBLE_WISHBONE_POINTS,
    kingpin_upper: UpperBallJoint,
    spring_arm: true,
    distinct: &[
        LOWER_PIVOTS_DISTINCT,
        distinct(
            UpperRearPivot,
            UpperFrontPivot,
            "distinct upper pivots (the upper arm's pivot axis has zero length)",
        ),
        distinct(
            UpperBallJoint,
            LowerBallJoint,
            "distinct ball joints (the kingpin axis has zero length)",
        ),
        TIE_ROD_DISTINCT,
        SPIN_AXIS_DISTINCT,
    ],
    off_axis: &[
        LOWER_BALL_JOINT_OFF_AXIS,
        off_axis(
            UpperBallJoint,
            (UpperFrontPivot, UpperRearPivot),
            "upper pivot",
            "",
        ),
        tie_rod_off_kingpin(UpperBallJoint),
    ],
    above: &[above(
        UpperBallJoint,
        LowerBallJoint,
        "a point above lower_ball_joint (z larger), so the kingpin axis meets the ground",
    )],
};

const MACPHERSON: Table = Table {
    name: "macpherson",
    label: "MacPherson strut",
    points: &MACPHERSON_POINTS,
    kingpin_upper: StrutTopMount,
    spring_arm: false,
    distinct: &[
        LOWER_PIVOTS_DISTINCT,
        distinct(
            StrutTopMount,
            LowerBallJoint,
            "distinct points (the kingpin axis lower_ball_joint - strut_top_mount has zero length)",
        ),
        distinct(
            StrutLowerMount,
            StrutTopMount,
            "distinct points (the strut axis strut_lower_mount - strut_top_mount has zero length)",
        ),
        TIE_ROD_DISTINCT,
        SPIN_AXIS_DISTINCT,
    ],
    off_axis: &[LOWER_BALL_JOINT_OFF_AXIS, tie_rod_off_kingpin(StrutTopMount)],
    above: &[
        above(
            StrutTopMount,
            LowerBallJoint,
            "a point above lower_ball_joint (z larger): the top mount above the lower ball joint, so the kingpin axis meets the ground",
        ),
        above(
            StrutTopMount,
            StrutLowerMount,
            "a point above strut_lower_mount (z larger), so that the strut axis strut_lower_mount -> strut_top_mount points up",
        ),
    ],
};

impl SuspensionKind {
    /// The number of types.
    pub const COUNT: usize = 2;
    /// Every type, in table order.
    pub const ALL: [SuspensionKind; SuspensionKind::COUNT] =
        [SuspensionKind::DoubleWishbone, SuspensionKind::MacPherson];

    fn table(self) -> &'static Table {
        &TABLES[self as usize]
    }

    /// The design-file value, e.g. `"double-wishbone"`.
    pub fn name(self) -> &'static str {
        self.table().name
    }

    /// The type of a design-file value.
    pub fn from_name(name: &str) -> Option<SuspensionKind> {
        SuspensionKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// A human name, e.g. "double wishbone".
    pub fn label(self) -> &'static str {
        self.table().label
    }

    /// The type's points in design-file order (its point table).
    pub fn points(self) -> &'static [PointRow] {
        self.table().points
    }

    /// Whether a design of the type has `point` (required or optional).
    pub fn has_point(self, point: Hardpoint) -> bool {
        self.points().iter().any(|r| r.point == point)
    }

    /// Whether every design of the type gives `point`.
    pub fn requires(self, point: Hardpoint) -> bool {
        self.points().iter().any(|r| r.point == point && r.required)
    }

    /// The design-file keys of the type, in file order.
    pub fn keys(self) -> Vec<&'static str> {
        self.points().iter().map(|r| r.point.name()).collect()
    }

    /// The top of the kingpin axis (its bottom is `lower_ball_joint`):
    /// the upper ball joint E of a double wishbone, the top mount T of a
    /// strut (CONVENTIONS §10: not the strut axis).
    pub fn kingpin_upper(self) -> Hardpoint {
        self.table().kingpin_upper
    }

    /// Whether a `[spring] arm` names the arm that carries `spring_lower`.
    pub fn takes_spring_arm(self) -> bool {
        self.table().spring_arm
    }

    /// The type a key belongs to when it is not one of `self`'s (for the
    /// message about a key of the other type).
    pub fn other_kind_with(self, point: Hardpoint) -> Option<SuspensionKind> {
        SuspensionKind::ALL
            .into_iter()
            .find(|k| *k != self && k.has_point(point))
    }

    pub(super) fn distinct(self) -> &'static [Distinct] {
        self.table().distinct
    }

    pub(super) fn off_axis(self) -> &'static [OffAxis] {
        self.table().off_axis
    }

    pub(super) fn above(self) -> &'static [Above] {
        self.table().above
    }
}

impl std::fmt::Display for SuspensionKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_are_in_enum_order_and_names_parse_back() {
        for (i, k) in SuspensionKind::ALL.into_iter().enumerate() {
            assert_eq!(k as usize, i);
            assert_eq!(SuspensionKind::from_name(k.name()), Some(k));
            assert_eq!(k.to_string(), k.name());
            // Each point once; the kingpin's top and every checked point
            // are the type's own; the required ones come first.
            let pts = k.points();
            for (j, a) in pts.iter().enumerate() {
                assert!(
                    pts[j + 1..].iter().all(|b| b.point != a.point),
                    "{k}: {a:?}"
                );
            }
            let first_optional = pts.iter().position(|r| !r.required).unwrap_or(pts.len());
            assert!(pts[first_optional..].iter().all(|r| !r.required), "{k}");
            assert!(k.requires(k.kingpin_upper()));
            assert!(k.requires(Hardpoint::LowerBallJoint));
            for d in k.distinct() {
                assert!(k.requires(d.point) && k.requires(d.other));
            }
            for o in k.off_axis() {
                assert!(k.requires(o.point) && k.requires(o.a) && k.requires(o.b));
            }
            for a in k.above() {
                assert!(k.requires(a.upper) && k.requires(a.lower));
            }
        }
        assert_eq!(SuspensionKind::from_name("Double-Wishbone"), None);
    }

    #[test]
    fn the_double_wishbone_table_is_conventions_section_2() {
        let k = SuspensionKind::DoubleWishbone;
        // CONVENTIONS §2: A C B D F E G I H J, then the spring ends.
        let letters: String = k.points().iter().filter_map(|r| r.point.letter()).collect();
        assert_eq!(letters, "ACBDFEGIHJ");
        assert_eq!(k.keys().len(), 12);
        assert!(!k.requires(Hardpoint::SpringLower) && k.has_point(Hardpoint::SpringLower));
        assert_eq!(k.kingpin_upper(), Hardpoint::UpperBallJoint);
        assert!(k.takes_spring_arm());
    }

    #[test]
    fn the_strut_table_is_conventions_section_10() {
        let k = SuspensionKind::MacPherson;
        assert_eq!(
            k.keys(),
            [
                "lower_front_pivot",
                "lower_rear_pivot",
                "lower_ball_joint",
                "strut_top_mount",
                "strut_lower_mount",
                "tie_rod_outer",
                "tie_rod_inner",
                "wheel_center",
                "spindle_point",
                "spring_lower",
                "spring_upper"
            ]
        );
        assert_eq!(k.kingpin_upper(), Hardpoint::StrutTopMount);
        assert!(!k.takes_spring_arm());
        assert!(!k.has_point(Hardpoint::UpperBallJoint));
        // A key of the other type names that type.
        assert_eq!(
            k.other_kind_with(Hardpoint::UpperFrontPivot),
            Some(SuspensionKind::DoubleWishbone)
        );
        assert_eq!(
            SuspensionKind::DoubleWishbone.other_kind_with(Hardpoint::StrutTopMount),
            Some(k)
        );
    }
}
