//! The seed paper's road source: band-limited white noise through the
//! time-domain first-order road filter (CONVENTIONS §5).

use super::{require_positive, seeded_streams, ProfileGenerator, RoadError};
use super::{ISO8608_N00_CYCLE_PER_M, ISO8608_N0_CYCLE_PER_M};
use rand::RngExt;
use rand_distr::StandardNormal;
use rand_pcg::Pcg64;
use std::f64::consts::PI;

/// Band-limited white noise road (the paper's Simulink source).
///
/// A zero-order-held input u(t), a new N(0, P / Te) value every `Te` seconds
/// of time (P = height of the two-sided noise PSD), drives
/// dq/dt = -alpha q + beta u(t), alpha = 2 pi n00 v, beta = 2 pi n0 sqrt(v).
/// Between grid points (dt = dx / v) the filter is integrated exactly with
/// the held input, splitting the step at hold boundaries:
/// q(t + h) = e^(-alpha h) q(t) + (beta u / alpha)(1 - e^(-alpha h)).
///
/// Mapping to ISO 8608: as Te -> 0 the variance tends to beta^2 P / (2 alpha)
/// = pi n0^2 P / n00, which equals the ISO model's pi n0^2 G_d(n0) / (2 n00)
/// when P = G_d(n0) / 2. The paper's P = 256e-6 is therefore a road with
/// G_d(n0) = 512e-6, sqrt(2) rougher (in rms) than class C.
///
/// Unlike [`super::Iso8608Road`] this source is defined in time: its profile
/// in space changes with the speed. Its hold clock starts at the first sample
/// of the stream (translation invariant, so the start index is ignored).
#[derive(Debug, Clone)]
pub struct BandLimitedWhiteNoiseRoad {
    speed_m_s: f64,
    noise_power_m3: f64,
    sample_time_s: f64,
    spacing_m: f64,
    alpha: f64,
    beta: f64,
    held_std: f64,
    rng: Pcg64,
    sample_index: u64,
    hold_index: u64,
    q_m: f64,
    u: f64,
    started: bool,
}

impl BandLimitedWhiteNoiseRoad {
    /// Road at `speed_m_s` from noise power `noise_power_m3` = P (two-sided PSD
    /// height, same units as G_d(n0)), hold time `sample_time_s` = Te (the
    /// paper: 0.01 s), grid `spacing_m`, seeded.
    pub fn new(
        speed_m_s: f64,
        noise_power_m3: f64,
        sample_time_s: f64,
        spacing_m: f64,
        seed: u64,
    ) -> Result<Self, RoadError> {
        require_positive("speed_m_s", speed_m_s)?;
        require_positive("noise_power_m3", noise_power_m3)?;
        require_positive("sample_time_s", sample_time_s)?;
        require_positive("spacing_m", spacing_m)?;
        let (rng, _) = seeded_streams(seed);
        Ok(Self {
            speed_m_s,
            noise_power_m3,
            sample_time_s,
            spacing_m,
            alpha: 2.0 * PI * ISO8608_N00_CYCLE_PER_M * speed_m_s,
            beta: 2.0 * PI * ISO8608_N0_CYCLE_PER_M * speed_m_s.sqrt(),
            held_std: (noise_power_m3 / sample_time_s).sqrt(),
            rng,
            sample_index: 0,
            hold_index: 0,
            q_m: 0.0,
            u: 0.0,
            started: false,
        })
    }

    /// Variance (m^2) at the hold boundaries (the AR(1) process q_n sampled
    /// every Te): V0 = (beta/alpha)^2 (P/Te) (1 - phi) / (1 + phi), phi = e^(-alpha Te).
    pub fn boundary_variance_m2(&self) -> f64 {
        let phi = (-self.alpha * self.sample_time_s).exp();
        let g = self.beta / self.alpha;
        g * g * (self.noise_power_m3 / self.sample_time_s) * (1.0 - phi) / (1.0 + phi)
    }

    /// Variance (m^2) averaged over the phase within a hold interval, what a
    /// long rms measures: (beta/alpha)^2 (P/Te) [1 - (1 - phi)/(alpha Te)].
    /// Derivation: inside an interval, q(s) = e^(-alpha s) q_n + (beta u_n/alpha)(1 - e^(-alpha s))
    /// with q_n, u_n independent, so Var(s) = e^(-2 alpha s) V0 + (beta/alpha)^2 (P/Te)(1 - e^(-alpha s))^2;
    /// its mean over s in [0, Te) simplifies to the expression above. It tends
    /// to beta^2 P / (2 alpha) = pi n0^2 P / n00 as Te -> 0.
    pub fn mean_variance_m2(&self) -> f64 {
        let x = self.alpha * self.sample_time_s;
        let g = self.beta / self.alpha;
        // 1 - (1 - e^-x)/x, with exp_m1 for precision at small x.
        let bracket = 1.0 - (-(-x).exp_m1()) / x;
        g * g * (self.noise_power_m3 / self.sample_time_s) * bracket
    }

    /// The white-noise (Te -> 0) variance pi n0^2 P / n00 (m^2).
    pub fn white_noise_limit_variance_m2(&self) -> f64 {
        PI * ISO8608_N0_CYCLE_PER_M.powi(2) * self.noise_power_m3 / ISO8608_N00_CYCLE_PER_M
    }

    /// Speed (m/s) the time-domain filter was built for.
    pub fn speed_m_s(&self) -> f64 {
        self.speed_m_s
    }

    fn integrate(&mut self, h_s: f64) {
        let e = (-self.alpha * h_s).exp();
        self.q_m = e * self.q_m + (self.beta * self.u / self.alpha) * (1.0 - e);
    }

    fn draw_input(&mut self) {
        let n: f64 = self.rng.sample(StandardNormal);
        self.u = self.held_std * n;
    }
}

impl ProfileGenerator for BandLimitedWhiteNoiseRoad {
    fn spacing_m(&self) -> f64 {
        self.spacing_m
    }

    fn next_sample(&mut self) -> f64 {
        if !self.started {
            // Stationary start at a hold boundary: q ~ N(0, V0), then the first held input.
            let n: f64 = self.rng.sample(StandardNormal);
            self.q_m = self.boundary_variance_m2().sqrt() * n;
            self.draw_input();
            self.started = true;
        }
        let out = self.q_m;
        let dt = self.spacing_m / self.speed_m_s;
        let mut t = self.sample_index as f64 * dt;
        let t_end = (self.sample_index + 1) as f64 * dt;
        loop {
            let boundary = (self.hold_index + 1) as f64 * self.sample_time_s;
            if boundary <= t_end {
                self.integrate(boundary - t);
                t = boundary;
                self.hold_index += 1;
                self.draw_input();
            } else {
                self.integrate(t_end - t);
                break;
            }
        }
        self.sample_index += 1;
        out
    }
}
