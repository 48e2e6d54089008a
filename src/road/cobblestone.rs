//! A seeded cobblestone (setts) pavement as a road surface grid: the road
//! the project ships in `scenarios/roads/cobblestone.crg`, written by its
//! own OpenCRG writer (`config::crg`) from [`cobblestone_surface`].
//!
//! Stones of [`STONE_LENGTH_M`] along u and [`STONE_WIDTH_M`] across, laid
//! in courses across the road with every other course shifted by half a
//! stone (a running bond), [`JOINT_M`] joints between them. Each stone is
//! a dome: its own random level (uniform within +-[`LEVEL_M`]) plus a
//! crown rising [`CROWN_M`] from its edges to its middle,
//! crown * (1 - (2 s_u / l)^2) (1 - (2 s_v / w)^2) with s the offsets from
//! the stone's centre; a joint lies [`JOINT_DEPTH_M`] below the mean
//! stone level. The stones are laid on a settled base: the crate's ISO
//! 8608 road of G_d(n0) = [`BASE_GD_N0_M3`] (class A/B border, about 5 mm
//! rms, seeded from the same seed), the same across the road, which gives
//! the long waves a worn sett pavement has and the golden car (IRI) feels.
//! The grid is [`U_INCREMENT_M`] along u (two samples per
//! joint width would need 7 mm; 2 cm keeps every joint as one dip of the
//! profile) and [`V_INCREMENT_M`] across.

use rand::RngExt;
use rand::SeedableRng;
use rand_pcg::Pcg64;

use super::surface::{RoadSurface, UAxis};
use super::{Iso8608Road, ProfileGenerator};

/// Stone length along the road (m).
pub const STONE_LENGTH_M: f64 = 0.16;
/// Stone width across the road (m).
pub const STONE_WIDTH_M: f64 = 0.15;
/// Joint width (m).
pub const JOINT_M: f64 = 0.02;
/// Joint depth below the mean stone level (m).
pub const JOINT_DEPTH_M: f64 = 0.01;
/// Crown height of a stone above its edges (m).
pub const CROWN_M: f64 = 0.004;
/// Half range of a stone's random level (m).
pub const LEVEL_M: f64 = 0.006;
/// G_d(n0) of the base's unevenness (m^3).
pub const BASE_GD_N0_M3: f64 = 32e-6;
/// Grid spacing along u (m).
pub const U_INCREMENT_M: f64 = 0.02;
/// Grid spacing across (m).
pub const V_INCREMENT_M: f64 = 0.1;
/// The shipped road's seed, length (m) and half width (m).
pub const SHIPPED_SEED: u64 = 8608;
pub const SHIPPED_LENGTH_M: f64 = 60.0;
pub const SHIPPED_HALF_WIDTH_M: f64 = 1.0;
/// The `$CT` comment of the shipped file.
pub const SHIPPED_COMMENT: &str = "ridesim cobblestone road: setts 160 x 150 mm, 20 mm joints 10 mm deep, 4 mm crown, levels +-6 mm, on an ISO 8608 base of G_d(n0) = 32e-6 m^3, seed 8608 (ridesim::road::cobblestone::shipped_cobblestone)";

/// A cobblestone surface from u = 0 to `length_m` and v = -`half_width_m`
/// to +`half_width_m`, its stones' levels drawn from `seed` (see the
/// module documentation). Panics on a length or width that is not a
/// positive whole number of grid steps (the shipped values are).
pub fn cobblestone_surface(seed: u64, length_m: f64, half_width_m: f64) -> RoadSurface {
    let nu = (length_m / U_INCREMENT_M).round() as usize + 1;
    let nv = (2.0 * half_width_m / V_INCREMENT_M).round() as usize + 1;
    assert!(nu >= 2 && nv >= 2, "a road of at least one grid cell");
    let v_m: Vec<f64> = (0..nv)
        .map(|j| -half_width_m + j as f64 * V_INCREMENT_M)
        .collect();
    let courses = (length_m / STONE_LENGTH_M).ceil() as usize + 1;
    let across = (2.0 * half_width_m / STONE_WIDTH_M).ceil() as usize + 2;
    let mut rng = Pcg64::seed_from_u64(seed);
    let levels: Vec<f64> = (0..courses * across)
        .map(|_| LEVEL_M * (2.0 * rng.random::<f64>() - 1.0))
        .collect();
    let mut base = Iso8608Road::new(BASE_GD_N0_M3, U_INCREMENT_M, seed)
        .expect("the base road's parameters are valid");
    base.start_at_index(0);
    let mut z_m = Vec::with_capacity(nu * nv);
    for i in 0..nu {
        let u = i as f64 * U_INCREMENT_M;
        let base_z = base.next_sample();
        let course = ((u / STONE_LENGTH_M).floor() as usize).min(courses - 1);
        let su = u - (course as f64 + 0.5) * STONE_LENGTH_M;
        for &v in &v_m {
            // Every other course shifted by half a stone.
            let shift = if course % 2 == 1 {
                0.5 * STONE_WIDTH_M
            } else {
                0.0
            };
            let w = v + half_width_m + shift;
            let stone = ((w / STONE_WIDTH_M).floor() as usize).min(across - 1);
            let sv = w - (stone as f64 + 0.5) * STONE_WIDTH_M;
            let (half_l, half_w) = (
                0.5 * (STONE_LENGTH_M - JOINT_M),
                0.5 * (STONE_WIDTH_M - JOINT_M),
            );
            let z = if su.abs() > half_l || sv.abs() > half_w {
                -JOINT_DEPTH_M
            } else {
                let crown = CROWN_M * (1.0 - (su / half_l).powi(2)) * (1.0 - (sv / half_w).powi(2));
                levels[course * across + stone] + crown - 0.5 * CROWN_M
            };
            z_m.push(base_z + z);
        }
    }
    RoadSurface::new(
        UAxis::Uniform {
            start_m: 0.0,
            increment_m: U_INCREMENT_M,
            count: nu,
        },
        v_m,
        z_m,
    )
    .expect("the cobblestone grid is finite and increasing")
}

/// The road shipped as `scenarios/roads/cobblestone.crg`.
pub fn shipped_cobblestone() -> RoadSurface {
    cobblestone_surface(SHIPPED_SEED, SHIPPED_LENGTH_M, SHIPPED_HALF_WIDTH_M)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stones_joints_and_seed() {
        let s = cobblestone_surface(1, 2.0, 0.5);
        assert_eq!(s.u_axis().len(), 101);
        assert_eq!(s.v_m().len(), 11);
        // Across a cross section the base is the same: at u = 0 (a joint,
        // the first course's edge) every long section is at the joint depth
        // below the base.
        let base = s.grid_z_m(0, 0) + JOINT_DEPTH_M;
        for j in 0..11 {
            assert!((s.grid_z_m(0, j) - (base - JOINT_DEPTH_M)).abs() < 1e-15);
        }
        assert_eq!(s, cobblestone_surface(1, 2.0, 0.5));
        assert_ne!(s, cobblestone_surface(2, 2.0, 0.5));
    }
}
