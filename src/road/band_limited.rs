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
/// in space changes with the speed. At a given speed it is anchored like the
/// ISO road: x = 0 is a hold boundary (t = x / v = 0), q(0) ~ N(0, V0) and
/// the future comes from one random stream; the past (x < 0, behind the rear
/// axle) is generated backward from q(0) with another. That is exact: at the
/// hold boundaries q_n is a stationary Gaussian AR(1) process, hence
/// reversible; going back, q_n = phi q_(n+1) + sqrt(V0 (1 - phi^2)) N(0,1) and
/// the held input u_n = (q_(n+1) - phi q_n) / g, g = (beta/alpha)(1 - phi),
/// follows. So q(x >= 0) does not depend on the wheelbase or start index.
#[derive(Debug, Clone)]
pub struct BandLimitedWhiteNoiseRoad {
    speed_m_s: f64,
    noise_power_m3: f64,
    sample_time_s: f64,
    spacing_m: f64,
    alpha: f64,
    beta: f64,
    held_std: f64,
    seed: u64,
    rng: Pcg64,
    /// Samples behind x = 0 still to emit, last element first.
    pending_m: Vec<f64>,
    /// Forward grid index of the next forward sample, counted from x = 0.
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
            seed,
            pending_m: Vec::new(),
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

    fn start_at_index(&mut self, first_index: i64) {
        let (mut forward, mut backward) = seeded_streams(self.seed);
        // Stationary start at the hold boundary x = 0: q ~ N(0, V0), then u_0.
        let v0 = self.boundary_variance_m2();
        let n: f64 = forward.sample(StandardNormal);
        let q0 = v0.sqrt() * n;
        self.rng = forward;
        self.q_m = q0;
        self.draw_input();
        self.sample_index = 0;
        self.hold_index = 0;
        self.pending_m.clear();
        self.started = true;
        if first_index < 0 {
            let te = self.sample_time_s;
            let phi = (-self.alpha * te).exp();
            let g = (self.beta / self.alpha) * (1.0 - phi);
            let innovation_std = (v0 * (1.0 - phi * phi)).sqrt();
            let dt = self.spacing_m / self.speed_m_s;
            // Hold intervals n = -1, -2, ... back to the one holding the first sample:
            // (q_n at its start, u_n), generated backward from q(0).
            let earliest = ((first_index as f64 * dt) / te).floor() as i64;
            let count = earliest.unsigned_abs() as usize;
            // Reserve modestly: `count` follows from user values (tau / Te).
            let mut intervals = Vec::with_capacity(count.min(1 << 20));
            let mut q_next = q0;
            for _ in 0..count {
                let n: f64 = backward.sample(StandardNormal);
                let q_start = phi * q_next + innovation_std * n;
                intervals.push((q_start, (q_next - phi * q_start) / g));
                q_next = q_start;
            }
            let behind = first_index.unsigned_abs() as usize;
            self.pending_m.reserve_exact(behind.min(1 << 24));
            // pending holds index -1 first ... first_index last (popped first).
            for i in (first_index..0).rev() {
                let t = i as f64 * dt;
                let n = ((t / te).floor() as i64).clamp(earliest, -1);
                let (q_start, u) = intervals[(-n - 1) as usize];
                let e = (-self.alpha * (t - n as f64 * te)).exp();
                self.pending_m
                    .push(e * q_start + (self.beta * u / self.alpha) * (1.0 - e));
            }
        } else {
            for _ in 0..first_index {
                self.advance();
            }
        }
    }

    fn next_sample(&mut self) -> f64 {
        if !self.started {
            self.start_at_index(0);
        }
        if let Some(q) = self.pending_m.pop() {
            return q;
        }
        self.advance()
    }
}

impl BandLimitedWhiteNoiseRoad {
    /// Emit the current forward sample and integrate to the next grid point.
    fn advance(&mut self) -> f64 {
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
