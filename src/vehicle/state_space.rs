//! First-order form of a [`LinearModel`]: state x = [q; q'],
//! `x' = A x + B u`, outputs `y = C x + D u`, with
//! A = [[0, I], [-M^-1 K, -M^-1 C]], B = [[0], [M^-1 F]] and the
//! accelerations in the outputs replaced by q'' = M^-1 (F u - K q - C q').

use nalgebra::{Complex, DMatrix, DVector};

use super::LinearModel;

/// `x' = A x + B u`, `y = C x + D u`: the inputs and outputs those of the
/// [`LinearModel`] it came from, in its order.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub d: DMatrix<f64>,
}

impl StateSpace {
    /// The state-space form of `model`; `None` if M is singular.
    pub fn from_model(model: &LinearModel) -> Option<Self> {
        let n = model.n_coordinates();
        let p = model.n_inputs();
        let m_inv = model.mass.clone().try_inverse()?;
        let mk = &m_inv * &model.stiffness;
        let mc = &m_inv * &model.damping;
        let mf = &m_inv * &model.forcing;
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        a.view_mut((0, n), (n, n))
            .copy_from(&DMatrix::identity(n, n));
        a.view_mut((n, 0), (n, n)).copy_from(&(-&mk));
        a.view_mut((n, n), (n, n)).copy_from(&(-&mc));
        let mut b = DMatrix::zeros(2 * n, p);
        b.view_mut((n, 0), (n, p)).copy_from(&mf);
        let o = &model.outputs;
        let q = model.n_outputs();
        let mut c = DMatrix::zeros(q, 2 * n);
        c.view_mut((0, 0), (q, n))
            .copy_from(&(&o.displacement - &o.acceleration * &mk));
        c.view_mut((0, n), (q, n))
            .copy_from(&(&o.velocity - &o.acceleration * &mc));
        let d = &o.input + &o.acceleration * &mf;
        Some(StateSpace { a, b, c, d })
    }

    pub fn n_states(&self) -> usize {
        self.a.nrows()
    }
    pub fn n_inputs(&self) -> usize {
        self.b.ncols()
    }
    pub fn n_outputs(&self) -> usize {
        self.c.nrows()
    }

    /// The largest |eigenvalue| of A (rad/s): the fastest mode, which
    /// bounds the time step.
    pub fn fastest_mode_rad_s(&self) -> f64 {
        self.a
            .complex_eigenvalues()
            .iter()
            .map(|l| l.norm())
            .fold(0.0, f64::max)
    }

    /// The equilibrium under a constant input: x = -A^-1 B u (the static
    /// deflection, zero rates). `None` if A is singular.
    pub fn steady_state(&self, input: &[f64]) -> Option<DVector<f64>> {
        let u = DVector::from_column_slice(input);
        let rhs = -(&self.b * u);
        self.a.clone().lu().solve(&rhs)
    }

    /// `C (j w I - A)^-1 B + D`: the outputs per unit of each input (one
    /// column per input) at `frequency_hz`; `None` at an undamped pole.
    pub fn transfer_matrix(&self, frequency_hz: f64) -> Option<DMatrix<Complex<f64>>> {
        let jw = Complex::new(0.0, 2.0 * std::f64::consts::PI * frequency_hz);
        let c = |m: &DMatrix<f64>| m.map(|v| Complex::new(v, 0.0));
        let n = self.n_states();
        let sys = DMatrix::<Complex<f64>>::identity(n, n) * jw - c(&self.a);
        let x = sys.lu().solve(&c(&self.b))?;
        Some(c(&self.c) * x + c(&self.d))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::{frf::frequency_response, HalfCar};

    #[test]
    fn state_space_transfer_equals_second_order_frf_with_delay() {
        // Two independent routes to the same response: (jwI - A)^-1 and the
        // second-order dynamic stiffness; the rear column weighted by
        // exp(-j w tau).
        let mut h = HalfCar::paper();
        h.pitch_inertia_kg_m2 *= 1.3;
        h.rear.spring_rate_n_per_m = 19000.0;
        let m = h.linear_model();
        let ss = StateSpace::from_model(&m).unwrap();
        let tau = h.delay_s(17.0);
        for f in [0.4, 1.7, 6.0, 14.0] {
            let t = ss.transfer_matrix(f).unwrap();
            let w = 2.0 * std::f64::consts::PI * f;
            let e = Complex::from_polar(1.0, -w * tau);
            let r = frequency_response(&m, f, &m.input_delays_s(17.0)).unwrap();
            for k in 0..ss.n_outputs() {
                let y = t[(k, 0)] + t[(k, 1)] * e;
                assert!(
                    (y - r.outputs[k]).norm() < 1e-9 * y.norm().max(1.0),
                    "{f} Hz out {k}"
                );
            }
        }
    }

    #[test]
    fn steady_state_under_equal_inputs_is_rigid_lift() {
        // A constant 10 mm under both tyres lifts everything 10 mm: no
        // travel, no pitch, no dynamic tyre force.
        let ss = StateSpace::from_model(&HalfCar::paper().linear_model()).unwrap();
        let x = ss.steady_state(&[0.01, 0.01]).unwrap();
        let expect = [0.01, 0.0, 0.01, 0.01, 0.0, 0.0, 0.0, 0.0];
        for (v, e) in x.iter().zip(expect) {
            assert!((v - e).abs() < 1e-12);
        }
        let y = &ss.c * &x + &ss.d * DVector::from_vec(vec![0.01, 0.01]);
        assert!(y.iter().all(|v| v.abs() < 1e-9));
    }
}
