//! ISO 8608 random road: the first-order shaping filter in space
//! (CONVENTIONS §5), stepped exactly over the grid spacing.

use super::{require_positive, seeded_streams, ProfileGenerator, RoadError};
use rand::RngExt;
use rand_distr::StandardNormal;
use rand_pcg::Pcg64;

/// Reference spatial frequency n0 of ISO 8608 (cycle/m).
pub const ISO8608_N0_CYCLE_PER_M: f64 = 0.1;
/// Cut-off spatial frequency n00 of the first-order road model (cycle/m).
pub const ISO8608_N00_CYCLE_PER_M: f64 = 0.011;

/// ISO 8608 class letters with their geometric-mean G_d(n0) (m^3).
pub const ISO8608_CLASSES: [(&str, f64); 8] = [
    ("A", 16e-6),
    ("B", 64e-6),
    ("C", 256e-6),
    ("D", 1024e-6),
    ("E", 4096e-6),
    ("F", 16384e-6),
    ("G", 65536e-6),
    ("H", 262144e-6),
];

/// G_d(n0) (m^3) of an ISO 8608 class "A".."H" (case-insensitive), `None` otherwise.
pub fn iso8608_class_gd_n0_m3(class: &str) -> Option<f64> {
    let c = class.trim();
    ISO8608_CLASSES
        .iter()
        .find(|(name, _)| name.eq_ignore_ascii_case(c))
        .map(|&(_, g)| g)
}

/// One-sided displacement PSD of the first-order road model (m^3, per cycle/m):
/// G(n) = G_d(n0) n0^2 / (n^2 + n00^2). For n >> n00 this is ISO 8608's
/// G_d(n) = G_d(n0) (n / n0)^-2 (1.2 % lower at n = n0).
pub fn iso8608_psd_m3(gd_n0_m3: f64, n_cycle_per_m: f64) -> f64 {
    let n0 = ISO8608_N0_CYCLE_PER_M;
    let n00 = ISO8608_N00_CYCLE_PER_M;
    gd_n0_m3 * n0 * n0 / (n_cycle_per_m * n_cycle_per_m + n00 * n00)
}

/// Stationary rms (m) of the first-order model: sqrt(pi n0^2 G_d(n0) / (2 n00))
/// (CONVENTIONS §5; 19.12 mm for class C).
pub fn iso8608_stationary_rms_m(gd_n0_m3: f64) -> f64 {
    let n0 = ISO8608_N0_CYCLE_PER_M;
    (std::f64::consts::PI * n0 * n0 * gd_n0_m3 / (2.0 * ISO8608_N00_CYCLE_PER_M)).sqrt()
}

/// ISO 8608 road from the shaping filter dq/dx = -a q + b w(x),
/// a = 2 pi n00, b = 2 pi n0 sqrt(G_d(n0)), w of one-sided PSD 1,
/// discretised exactly (an AR(1) process on the grid):
/// q[k+1] = e^(-a dx) q[k] + sqrt(b^2 (1 - e^(-2 a dx)) / (4 a)) N(0,1).
///
/// q(0) is drawn from the stationary law N(0, b^2 / (4 a)), so the profile is
/// stationary from its first sample. x >= 0 is generated forward from q(0)
/// with one random stream; x < 0 (needed behind the rear axle) backward from
/// q(0) with another, which is exact because a stationary Gaussian AR(1)
/// process is time-reversible. Hence q(x) depends only on the seed, G_d(n0)
/// and the spacing, never on the speed, the wheelbase or the start index.
#[derive(Debug, Clone)]
pub struct Iso8608Road {
    gd_n0_m3: f64,
    spacing_m: f64,
    seed: u64,
    phi: f64,
    innovation_std_m: f64,
    stationary_std_m: f64,
    forward: Pcg64,
    /// Next forward sample to emit (q at the current forward index).
    next_forward_m: f64,
    /// Samples behind x = 0 still to emit, last element first.
    pending_m: Vec<f64>,
    started: bool,
}

impl Iso8608Road {
    /// Road of roughness `gd_n0_m3` = G_d(n0) (m^3) on a grid of `spacing_m`, seeded.
    pub fn new(gd_n0_m3: f64, spacing_m: f64, seed: u64) -> Result<Self, RoadError> {
        require_positive("gd_n0_m3", gd_n0_m3)?;
        require_positive("spacing_m", spacing_m)?;
        let a = 2.0 * std::f64::consts::PI * ISO8608_N00_CYCLE_PER_M;
        let b = 2.0 * std::f64::consts::PI * ISO8608_N0_CYCLE_PER_M * gd_n0_m3.sqrt();
        let phi = (-a * spacing_m).exp();
        // 1 - e^(-2 a dx) via exp_m1 keeps precision for tiny dx.
        let innovation_var = b * b * (-(-2.0 * a * spacing_m).exp_m1()) / (4.0 * a);
        let (forward, _) = seeded_streams(seed);
        Ok(Self {
            gd_n0_m3,
            spacing_m,
            seed,
            phi,
            innovation_std_m: innovation_var.sqrt(),
            stationary_std_m: (b * b / (4.0 * a)).sqrt(),
            forward,
            next_forward_m: 0.0,
            pending_m: Vec::new(),
            started: false,
        })
    }

    /// G_d(n0) (m^3).
    pub fn gd_n0_m3(&self) -> f64 {
        self.gd_n0_m3
    }

    /// The AR(1) coefficient e^(-a dx).
    pub fn ar_coefficient(&self) -> f64 {
        self.phi
    }

    /// Stationary standard deviation sqrt(b^2 / (4 a)) (m).
    pub fn stationary_std_m(&self) -> f64 {
        self.stationary_std_m
    }
}

impl ProfileGenerator for Iso8608Road {
    fn spacing_m(&self) -> f64 {
        self.spacing_m
    }

    fn next_sample(&mut self) -> f64 {
        if !self.started {
            self.start_at_index(0);
        }
        if let Some(q) = self.pending_m.pop() {
            return q;
        }
        let q = self.next_forward_m;
        let n: f64 = self.forward.sample(StandardNormal);
        self.next_forward_m = self.phi * q + self.innovation_std_m * n;
        q
    }

    fn start_at_index(&mut self, first_index: i64) {
        let (mut forward, mut backward) = seeded_streams(self.seed);
        let n: f64 = forward.sample(StandardNormal);
        let q0 = self.stationary_std_m * n;
        self.pending_m.clear();
        if first_index < 0 {
            let behind = first_index.unsigned_abs() as usize;
            self.pending_m.reserve_exact(behind);
            let mut q = q0;
            for _ in 0..behind {
                let n: f64 = backward.sample(StandardNormal);
                q = self.phi * q + self.innovation_std_m * n;
                self.pending_m.push(q);
            }
        }
        self.forward = forward;
        self.next_forward_m = q0;
        self.started = true;
        if first_index < 0 {
            // q(0) is emitted after the backlog.
            self.pending_m.insert(0, q0);
            let n: f64 = self.forward.sample(StandardNormal);
            self.next_forward_m = self.phi * q0 + self.innovation_std_m * n;
        } else {
            for _ in 0..first_index {
                let n: f64 = self.forward.sample(StandardNormal);
                self.next_forward_m = self.phi * self.next_forward_m + self.innovation_std_m * n;
            }
        }
    }
}
