//! Exact stepping of a linear state-space model with the input
//! first-order-held (linear) over each step.
//!
//! Over one step h with u(t) = u_k + (u_{k+1} - u_k) t/h,
//! x(h) = e^{Ah} x_k + Ga u_k + Gb (u_{k+1} - u_k), where
//! Ga = int_0^h e^{As} ds B and Gb = int_0^h e^{A(h-t)} B t/h dt.
//! Both come from one matrix exponential of the augmented matrix
//! `[[A h, B h, 0], [0, 0, I], [0, 0, 0]]` (Van Loan's block form), whose
//! top row of blocks is [Phi, Ga, Gb]. Hence
//! x[k+1] = Phi x[k] + Gamma0 u[k] + Gamma1 u[k+1], Gamma0 = Ga - Gb,
//! Gamma1 = Gb: exact for a piecewise-linear input, at any step.

use nalgebra::{DMatrix, SMatrix, SVector};

use super::{SimError, Stepper};
use crate::vehicle::StateSpace;

/// Phi, Gamma0, Gamma1 of the first-order-hold discretization of
/// `x' = A x + B u` over `step_s` (module docs).
pub fn foh_discretize(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    step_s: f64,
) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let n = a.nrows();
    let p = b.ncols();
    let mut z = DMatrix::zeros(n + 2 * p, n + 2 * p);
    z.view_mut((0, 0), (n, n)).copy_from(&(a * step_s));
    z.view_mut((0, n), (n, p)).copy_from(&(b * step_s));
    z.view_mut((n, n + p), (p, p))
        .copy_from(&DMatrix::identity(p, p));
    let e = z.exp();
    let phi = e.view((0, 0), (n, n)).into_owned();
    let ga = e.view((0, n), (n, p)).into_owned();
    let gb = e.view((0, n + p), (n, p)).into_owned();
    (phi, &ga - &gb, gb)
}

/// Exact first-order-hold stepper for a linear model of `S` states, `P`
/// inputs and `O` outputs, on fixed-size matrices (the half car is
/// `ExactStepper<8, 2, 6>`, the quarter car `ExactStepper<4, 1, 3>`).
#[derive(Debug, Clone)]
pub struct ExactStepper<const S: usize, const P: usize, const O: usize> {
    phi: SMatrix<f64, S, S>,
    gamma0: SMatrix<f64, S, P>,
    gamma1: SMatrix<f64, S, P>,
    c: SMatrix<f64, O, S>,
    d: SMatrix<f64, O, P>,
    x: SVector<f64, S>,
    u: SVector<f64, P>,
    step_s: f64,
    /// The CPU has AVX (x86-64): the products run on its wider vectors.
    avx: bool,
}

fn fixed<const R: usize, const C: usize>(
    m: &DMatrix<f64>,
    what: &'static str,
) -> Result<SMatrix<f64, R, C>, SimError> {
    if m.nrows() != R {
        return Err(SimError::Dimension {
            what,
            got: m.nrows(),
            expected: R,
        });
    }
    if m.ncols() != C {
        return Err(SimError::Dimension {
            what,
            got: m.ncols(),
            expected: C,
        });
    }
    Ok(SMatrix::from_fn(|i, j| m[(i, j)]))
}

/// Whether the CPU has AVX (checked once per stepper).
fn has_avx() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

impl<const S: usize, const P: usize, const O: usize> ExactStepper<S, P, O> {
    /// Discretizes `ss` over `step_s` (rejecting a step too large for the
    /// fastest mode, see [`super::check_step`]). The state starts at zero.
    pub fn new(ss: &StateSpace, step_s: f64) -> Result<Self, SimError> {
        super::check_step(ss, step_s)?;
        let (phi, g0, g1) = foh_discretize(&ss.a, &ss.b, step_s);
        Ok(ExactStepper {
            phi: fixed(&phi, "states")?,
            gamma0: fixed(&g0, "inputs")?,
            gamma1: fixed(&g1, "inputs")?,
            c: fixed(&ss.c, "outputs")?,
            d: fixed(&ss.d, "outputs")?,
            x: SVector::zeros(),
            u: SVector::zeros(),
            step_s,
            avx: has_avx(),
        })
    }

    /// One step to the input `u_next` (fixed-size, no checks).
    #[inline]
    pub fn step_fixed(&mut self, u_next: &SVector<f64, P>) {
        #[cfg(target_arch = "x86_64")]
        if self.avx {
            // SAFETY: `avx` is set only where the CPU reports AVX.
            unsafe { self.step_avx(u_next) };
            return;
        }
        self.step_portable(u_next);
    }

    /// [`Self::step_fixed`]'s arithmetic: Phi x + Gamma0 u + Gamma1 u_next.
    #[inline(always)]
    fn step_portable(&mut self, u_next: &SVector<f64, P>) {
        // Column sweeps (axpy) vectorize better than row dot products.
        let mut next = self.gamma1 * u_next;
        for j in 0..P {
            next.axpy(self.u[j], &self.gamma0.column(j), 1.0);
        }
        for j in 0..S {
            next.axpy(self.x[j], &self.phi.column(j), 1.0);
        }
        self.x = next;
        self.u = *u_next;
    }

    /// The same operations, in the same order (no fused multiply-add: the
    /// same bits), on 4-wide AVX vectors rather than SSE2's 2-wide ones.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    unsafe fn step_avx(&mut self, u_next: &SVector<f64, P>) {
        self.step_portable(u_next)
    }

    /// The outputs C x + D u (fixed-size).
    #[inline]
    pub fn outputs_fixed(&self) -> SVector<f64, O> {
        #[cfg(target_arch = "x86_64")]
        if self.avx {
            // SAFETY: as in `step_fixed`.
            return unsafe { self.outputs_avx() };
        }
        self.outputs_portable()
    }

    #[inline(always)]
    fn outputs_portable(&self) -> SVector<f64, O> {
        self.c * self.x + self.d * self.u
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx")]
    unsafe fn outputs_avx(&self) -> SVector<f64, O> {
        self.outputs_portable()
    }

    pub fn state_fixed(&self) -> &SVector<f64, S> {
        &self.x
    }

    /// Phi = e^{A h}.
    pub fn phi(&self) -> &SMatrix<f64, S, S> {
        &self.phi
    }
    pub fn gamma0(&self) -> &SMatrix<f64, S, P> {
        &self.gamma0
    }
    pub fn gamma1(&self) -> &SMatrix<f64, S, P> {
        &self.gamma1
    }
}

impl<const S: usize, const P: usize, const O: usize> Stepper for ExactStepper<S, P, O> {
    fn n_states(&self) -> usize {
        S
    }
    fn n_inputs(&self) -> usize {
        P
    }
    fn n_outputs(&self) -> usize {
        O
    }
    fn step_s(&self) -> f64 {
        self.step_s
    }
    fn reset(&mut self, state: &[f64], input: &[f64]) {
        self.x = SVector::from_fn(|i, _| state[i]);
        self.u = SVector::from_fn(|i, _| input[i]);
    }
    #[inline]
    fn step(&mut self, input_next: &[f64]) -> Result<(), SimError> {
        if input_next.len() != P {
            return Err(SimError::Dimension {
                what: "inputs",
                got: input_next.len(),
                expected: P,
            });
        }
        let u = SVector::from_fn(|i, _| input_next[i]);
        self.step_fixed(&u);
        Ok(())
    }
    fn state(&self) -> &[f64] {
        self.x.as_slice()
    }
    #[inline]
    fn outputs(&self, out: &mut [f64]) {
        let y = self.outputs_fixed();
        out.copy_from_slice(y.as_slice());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::HalfCar;

    /// An independent matrix exponential: scaling and squaring with a
    /// 30-term Taylor series (the norm is scaled below 0.5 first).
    fn expm_taylor(m: &DMatrix<f64>) -> DMatrix<f64> {
        let norm = m.abs().row_sum().max();
        let s = (norm / 0.5).log2().ceil().max(0.0) as i32;
        let a = m / 2f64.powi(s);
        let n = m.nrows();
        let mut term = DMatrix::identity(n, n);
        let mut sum = term.clone();
        for k in 1..30 {
            term = &term * &a / k as f64;
            sum += &term;
        }
        for _ in 0..s {
            sum = &sum * &sum;
        }
        sum
    }

    #[test]
    fn scalar_system_matches_closed_form() {
        // x' = -a x + u: Phi = e^{-ah}, Ga = (1 - e^{-ah})/a,
        // Gb = 1/a - (1 - e^{-ah})/(a^2 h).
        let (a, h) = (3.0, 0.2);
        let (phi, g0, g1) = foh_discretize(
            &DMatrix::from_element(1, 1, -a),
            &DMatrix::from_element(1, 1, 1.0),
            h,
        );
        let e = (-a * h).exp();
        let ga = (1.0 - e) / a;
        let gb = 1.0 / a - (1.0 - e) / (a * a * h);
        assert!((phi[(0, 0)] - e).abs() < 1e-14);
        assert!((g0[(0, 0)] - (ga - gb)).abs() < 1e-14);
        assert!((g1[(0, 0)] - gb).abs() < 1e-14);
    }

    #[test]
    fn half_car_discretization_matches_taylor_exponential() {
        let ss = StateSpace::from_model(&HalfCar::paper().linear_model()).unwrap();
        let h = 0.004;
        let (phi, g0, g1) = foh_discretize(&ss.a, &ss.b, h);
        let n = 8;
        let mut z = DMatrix::zeros(12, 12);
        z.view_mut((0, 0), (n, n)).copy_from(&(&ss.a * h));
        z.view_mut((0, n), (n, 2)).copy_from(&(&ss.b * h));
        z.view_mut((n, n + 2), (2, 2))
            .copy_from(&DMatrix::identity(2, 2));
        let e = expm_taylor(&z);
        let scale = phi.abs().max();
        assert!((&phi - e.view((0, 0), (n, n))).abs().max() < 1e-12 * scale);
        let gb = e.view((0, n + 2), (n, 2)).into_owned();
        let ga = e.view((0, n), (n, 2)).into_owned();
        assert!((&g1 - &gb).abs().max() < 1e-12 * gb.abs().max());
        assert!((&g0 - (&ga - &gb)).abs().max() < 1e-12 * ga.abs().max());
    }

    #[test]
    fn equilibrium_under_constant_input_is_kept() {
        // Phi x* + (Gamma0 + Gamma1) u = x* for x* = -A^-1 B u.
        let ss = StateSpace::from_model(&HalfCar::paper().linear_model()).unwrap();
        let mut st = ExactStepper::<8, 2, 6>::new(&ss, 0.001).unwrap();
        let u = [0.02, -0.01];
        let x = ss.steady_state(&u).unwrap();
        st.reset(x.as_slice(), &u);
        for _ in 0..1000 {
            st.step(&u).unwrap();
        }
        for (a, b) in st.state().iter().zip(x.iter()) {
            assert!((a - b).abs() < 1e-13, "{a} vs {b}");
        }
    }

    #[test]
    fn too_large_step_and_wrong_sizes_are_rejected() {
        let ss = StateSpace::from_model(&HalfCar::paper().linear_model()).unwrap();
        // Fastest mode of the paper half car: |lambda| ~ 72 rad/s (wheel
        // hop, 11.1 Hz undamped), so the limit is ~ 8.7 ms.
        let max = super::super::max_step_s(&ss);
        assert!(max > 0.008 && max < 0.0095, "{max}");
        assert!(matches!(
            ExactStepper::<8, 2, 6>::new(&ss, 0.01),
            Err(SimError::StepTooLarge { .. })
        ));
        assert!(matches!(
            ExactStepper::<8, 2, 6>::new(&ss, -0.001),
            Err(SimError::BadStep(_))
        ));
        assert!(matches!(
            ExactStepper::<4, 1, 3>::new(&ss, 0.001),
            Err(SimError::Dimension { .. })
        ));
    }
}
