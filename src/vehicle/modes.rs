//! Undamped natural frequencies and mode shapes: the eigenproblem
//! `K phi = w^2 M phi`, solved symmetrically as `L^-1 K L^-T` with the
//! Cholesky factor `M = L L^T`.

use super::LinearModel;

/// One undamped mode.
#[derive(Debug, Clone, PartialEq)]
pub struct NaturalMode {
    pub frequency_hz: f64,
    /// Mode shape in the model's coordinates, scaled so that its largest
    /// component is +1.
    pub shape: Vec<f64>,
}

/// The undamped modes, lowest frequency first; `None` if M is not
/// positive definite.
pub fn natural_modes(model: &LinearModel) -> Option<Vec<NaturalMode>> {
    let chol = model.mass.clone().cholesky()?;
    let l = chol.l();
    let l_inv = l.clone().try_inverse()?;
    let sym = &l_inv * &model.stiffness * l_inv.transpose();
    let sym = (&sym + sym.transpose()) * 0.5;
    let eig = sym.symmetric_eigen();
    let lt_inv = l_inv.transpose();
    let mut modes: Vec<NaturalMode> = (0..eig.eigenvalues.len())
        .map(|i| {
            let lambda = eig.eigenvalues[i].max(0.0);
            let phi = &lt_inv * eig.eigenvectors.column(i);
            let big = phi
                .iter()
                .copied()
                .fold(0.0f64, |m, v| if v.abs() > m.abs() { v } else { m });
            let scale = if big != 0.0 { 1.0 / big } else { 1.0 };
            NaturalMode {
                frequency_hz: lambda.sqrt() / (2.0 * std::f64::consts::PI),
                shape: phi.iter().map(|v| v * scale).collect(),
            }
        })
        .collect();
    modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    Some(modes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::{HalfCar, QuarterCar};

    #[test]
    fn quarter_car_natural_frequencies_match_check_values() {
        // CHECK-VALUES.md: 1.2382 Hz (body), 11.1352 Hz (wheel hop).
        let modes = natural_modes(&QuarterCar::paper().linear_model()).unwrap();
        assert!((modes[0].frequency_hz - 1.2382).abs() < 1e-4);
        assert!((modes[1].frequency_hz - 11.1352).abs() < 1e-4);
        // Body mode: body moves most; wheel-hop mode: wheel moves most.
        assert_eq!(modes[0].shape[0], 1.0);
        assert_eq!(modes[1].shape[1], 1.0);
    }

    #[test]
    fn half_car_unit_dynamic_index_modes_are_the_corners() {
        // With I = M a b the body splits into M b/(a+b) = 249.6 kg over the
        // front axle and M a/(a+b) = 230.4 kg over the rear one: the four
        // modes are those of two quarter cars with these masses.
        let h = HalfCar::paper();
        let modes = natural_modes(&h.linear_model()).unwrap();
        let mut expect: Vec<f64> = [249.6, 230.4]
            .iter()
            .flat_map(|&ms| {
                let q = QuarterCar {
                    sprung_mass_kg: ms,
                    axle: h.front,
                };
                natural_modes(&q.linear_model())
                    .unwrap()
                    .into_iter()
                    .map(|m| m.frequency_hz)
            })
            .collect();
        expect.sort_by(f64::total_cmp);
        for (m, e) in modes.iter().zip(&expect) {
            assert!(
                (m.frequency_hz - e).abs() < 1e-9,
                "{} vs {e}",
                m.frequency_hz
            );
        }
        // Lowest mode: the heavier front body point bounces alone (the
        // rear body point z_r = z - b theta stays still).
        let s = &modes[0].shape;
        assert!((s[0] - 1.3 * s[1]).abs() < 1e-9 && s[0].abs() > 0.1);
    }
}
