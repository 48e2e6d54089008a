//! Wheel-alignment metrics of CONVENTIONS §1, as pure functions of the
//! solved geometry (mm, deg). Signs are those of industry suspension
//! reports: camber + top out, toe + toe-in, caster + top rearward,
//! KPI + top inboard.

use nalgebra::Vector3;

/// Contact point K = H - R d, d = unit(z - (z.s) s): the lowest point of
/// the wheel circle of centre `h`, spin axis `s` (unit) and radius `r`.
/// It satisfies the paper's eq. (1), (H - J).(K - H) = 0.
pub fn contact_point(h: &Vector3<f64>, s: &Vector3<f64>, r: f64) -> Vector3<f64> {
    let n = Vector3::new(-s.z * s.x, -s.z * s.y, 1.0 - s.z * s.z);
    h - n * (r / n.norm())
}

/// The wheel circle's lowest point along a ground normal `normal` (unit):
/// H - R d, d = unit(n - (n.s) s) (CONVENTIONS §11's roll, where the
/// ground tilts against the body); [`contact_point`] for n = z.
pub fn contact_point_along(
    h: &Vector3<f64>,
    s: &Vector3<f64>,
    r: f64,
    normal: &Vector3<f64>,
) -> Vector3<f64> {
    let d = normal - s * normal.dot(s);
    h - d * (r / d.norm())
}

/// Camber = atan(-s_z / s_y), + = top of wheel outboard.
pub fn camber_deg(s: &Vector3<f64>) -> f64 {
    (-s.z / s.y).atan().to_degrees()
}

/// Toe = atan(-s_x / s_y), + = toe-in (front of the wheel toward the
/// centre line; x points rearward).
pub fn toe_deg(s: &Vector3<f64>) -> f64 {
    (-s.x / s.y).atan().to_degrees()
}

/// Caster = atan2(k_x, k_z) of the kingpin axis k (E - B; a strut's
/// T - B), + = top rearward.
pub fn caster_deg(k: &Vector3<f64>) -> f64 {
    k.x.atan2(k.z).to_degrees()
}

/// Kingpin inclination (SAI) = atan2(-k_y, k_z), + = top inboard.
pub fn kpi_deg(k: &Vector3<f64>) -> f64 {
    (-k.y).atan2(k.z).to_degrees()
}

/// Ground offsets of the kingpin axis through `b` along `k`, at the
/// horizontal plane through the contact point `kp`: returns
/// (scrub radius K_y - g_y, caster offset K_x - g_x), mm.
pub fn ground_offsets_mm(b: &Vector3<f64>, k: &Vector3<f64>, kp: &Vector3<f64>) -> (f64, f64) {
    let t = (kp.z - b.z) / k.z;
    let g = b + k * t;
    (kp.y - g.y, kp.x - g.x)
}

/// Mechanical trail = caster offset * cos(caster).
pub fn mechanical_trail_mm(caster_offset_mm: f64, caster_deg: f64) -> f64 {
    caster_offset_mm * caster_deg.to_radians().cos()
}

/// Kinematic roll-centre height above ground, K_y v_y / v_z: the front-view
/// line through K perpendicular to the velocity v of the wheel's material
/// point at K, met at the centre line y = 0.
pub fn roll_center_height_ground_mm(k: &Vector3<f64>, v: &Vector3<f64>) -> f64 {
    k.y * v.y / v.z
}

/// All metrics at one bump-travel point (CONVENTIONS §1), the columns of
/// `bump.csv`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BumpPoint {
    pub travel_mm: f64,
    pub wheel_center_travel_mm: f64,
    pub camber_deg: f64,
    pub toe_deg: f64,
    pub caster_deg: f64,
    pub kpi_deg: f64,
    pub scrub_radius_mm: f64,
    pub caster_offset_mm: f64,
    pub mechanical_trail_mm: f64,
    pub half_track_change_mm: f64,
    pub wheelbase_change_mm: f64,
    pub roll_center_height_ground_mm: f64,
    pub roll_center_height_body_mm: f64,
    /// L - L0, + = extension; `None` without a spring.
    pub spring_travel_mm: Option<f64>,
    /// -dL/d(travel); `None` without a spring.
    pub motion_ratio: Option<f64>,
    /// A strut's length L = |T - S| (CONVENTIONS §10); `None` for a type
    /// without a strut.
    pub strut_length_mm: Option<f64>,
    /// L - L0, + = extension.
    pub strut_travel_mm: Option<f64>,
    /// -dL/d(travel) of the strut (the spring's is `motion_ratio`).
    pub strut_motion_ratio: Option<f64>,
    /// atan2(-u_y, u_z) of the strut axis, + = top inboard.
    pub strut_inclination_deg: Option<f64>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;
    use nalgebra::{Rotation3, Unit};

    #[test]
    fn camber_of_a_rotated_spin_axis() {
        // s = +y rotated about +x by 2 deg: y goes toward +z, the outboard
        // end of the axle up, the top of the wheel inboard: camber -2 deg.
        let r = Rotation3::from_axis_angle(&Vector3::x_axis(), 2f64.to_radians());
        let s = r * Vector3::y();
        assert_abs_diff_eq!(camber_deg(&s), -2.0, epsilon = 1e-12);
        assert_abs_diff_eq!(toe_deg(&s), 0.0, epsilon = 1e-12);
    }

    #[test]
    fn toe_of_a_rotated_spin_axis() {
        // Rotation about +z by +1.5 deg takes +y toward -x: the outboard end
        // of the axle forward, so the front of the wheel points inboard:
        // toe-in +1.5 deg.
        let r = Rotation3::from_axis_angle(&Vector3::z_axis(), 1.5f64.to_radians());
        let s = r * Vector3::y();
        assert!(s.x < 0.0);
        assert_abs_diff_eq!(toe_deg(&s), 1.5, epsilon = 1e-12);
        assert_abs_diff_eq!(camber_deg(&s), 0.0, epsilon = 1e-12);
    }

    #[test]
    fn caster_and_kpi_of_the_paper_kingpin() {
        // Paper B = (-10.2, 571.2, -129.3), E = (7.8, 555.2, 99.5):
        // k = (18, -16, 228.8): caster atan(18/228.8) = 4.4982 deg,
        // KPI atan(16/228.8) = 4.0001 deg.
        let k = Vector3::new(18.0, -16.0, 228.8);
        assert_abs_diff_eq!(
            caster_deg(&k),
            (18.0f64 / 228.8).atan().to_degrees(),
            epsilon = 1e-12
        );
        assert_abs_diff_eq!(caster_deg(&k), 4.4982, epsilon = 1e-4);
        assert_abs_diff_eq!(kpi_deg(&k), 4.0001, epsilon = 1e-4);
    }

    #[test]
    fn contact_point_of_a_cambered_wheel() {
        // A wheel cambered +3 deg (top out, s rotated about x by -3 deg): K
        // lies R from H in the wheel plane, its bottom R sin(3 deg) inboard
        // and R cos(3 deg) below H, and satisfies (H-J).(K-H) = 0.
        let r = Rotation3::from_axis_angle(&Vector3::x_axis(), -3f64.to_radians());
        let s = r * Vector3::y();
        assert_abs_diff_eq!(camber_deg(&s), 3.0, epsilon = 1e-12);
        let h = Vector3::new(0.0, 622.0, 0.0);
        let k = contact_point(&h, &s, 300.0);
        assert_abs_diff_eq!((k - h).dot(&s), 0.0, epsilon = 1e-12);
        assert_abs_diff_eq!((k - h).norm(), 300.0, epsilon = 1e-12);
        assert_abs_diff_eq!(k.z, -300.0 * 3f64.to_radians().cos(), epsilon = 1e-9);
        assert_abs_diff_eq!(k.y, 622.0 - 300.0 * 3f64.to_radians().sin(), epsilon = 1e-9);
        // K is the lowest point: any other rim point is higher.
        let axis = Unit::new_normalize(s);
        for i in 1..36 {
            let p = h + Rotation3::from_axis_angle(&axis, i as f64 * 0.17) * (k - h);
            assert!(p.z > k.z);
        }
    }

    #[test]
    fn ground_offsets_of_a_known_axis() {
        // Axis through B = (0, 600, -100) with 45 deg KPI and 0 caster:
        // k = (0, -1, 1). At K_z = -300 (200 below B), g_y = 600 + 200 = 800;
        // K = (10, 650, -300): scrub 650 - 800 = -150, caster offset 10.
        let b = Vector3::new(0.0, 600.0, -100.0);
        let k = Vector3::new(0.0, -1.0, 1.0);
        let kp = Vector3::new(10.0, 650.0, -300.0);
        let (scrub, offset) = ground_offsets_mm(&b, &k, &kp);
        assert_abs_diff_eq!(scrub, -150.0, epsilon = 1e-12);
        assert_abs_diff_eq!(offset, 10.0, epsilon = 1e-12);
        assert_abs_diff_eq!(mechanical_trail_mm(10.0, 60.0), 5.0, epsilon = 1e-12);
    }

    #[test]
    fn roll_center_of_a_swing_axle() {
        // A swing axle pivoting at (y, z) = (0, 100) above a ground point
        // K = (0, 600, -300): v is perpendicular to the radius (600, -400),
        // v = (400, 600)/|..|, so the line through K perpendicular to v is
        // the radius itself and meets y = 0 at the pivot: height above
        // ground 400 = 600 * 400 / 600.
        let k = Vector3::new(0.0, 600.0, -300.0);
        let v = Vector3::new(0.0, 400.0, 600.0);
        assert_abs_diff_eq!(roll_center_height_ground_mm(&k, &v), 400.0, epsilon = 1e-12);
    }
}
