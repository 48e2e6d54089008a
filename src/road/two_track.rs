//! Roads of several parallel tracks (CONVENTIONS §9): the wheel paths of
//! a full car, each track the single-track ISO 8608 road of §5, correlated
//! like a homogeneous isotropic surface.
//!
//! The coherency of two tracks B apart is rho(n) = kappa K1(kappa), kappa =
//! 2 pi B sqrt(n^2 + n00^2) (Dodds and Robson 1973; Kamash and Robson
//! 1978), K1 the modified Bessel function of the second kind. K tracks at
//! lateral positions y_i have the cross-spectral matrix G(n) R(n), R_ij =
//! rho(n, |y_i - y_j|) (`isotropic`) or the identity (`independent`).
//!
//! [`CorrelatedTracks`] makes them by filtering K independent unit white
//! noises w_j on the road grid: q_i = sum_j h_ij * w_j, where the filters
//! are zero-phase with H_ij(n) = sqrt(G(n) / (2 dx)) (R(n)^(1/2))_ij (the
//! symmetric square root), so that the one-sided cross-spectra are exactly
//! G R. The filters are truncated to +-[`FILTER_HALF_LENGTH_M`] (the
//! first-order road's impulse response decays as exp(-2 pi n00 |x|): beyond
//! 100 m the truncation leaves 1e-7 of the variance) and applied by
//! overlap-save FFT convolution, block by block. Each noise sample belongs
//! to its grid index (a forward stream for x >= 0, a backward one for x <
//! 0, as the single-track road), so q(x) depends only on the seed, the
//! road and the grid, never on the speed, the run's length or where the
//! stream starts.

use std::sync::Arc;

use rand::RngExt;
use rand_distr::StandardNormal;
use rand_pcg::Pcg64;
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};

use super::ISO8608_N00_CYCLE_PER_M;
use super::{iso8608_psd_m3, require_positive, seeded_streams, ProfileGenerator, RoadError};

/// How the tracks of a random road are correlated (`[road]
/// track_coherence`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum TrackCoherence {
    /// The homogeneous isotropic surface (the full car's default).
    #[default]
    Isotropic,
    /// Every track the same: §5's single track (the half car's road).
    Identical,
    /// Uncorrelated tracks (rho = 0).
    Independent,
}

impl TrackCoherence {
    pub const EXPECTED: &'static str =
        "\"isotropic\" (the default), \"identical\" or \"independent\"";

    pub fn as_str(self) -> &'static str {
        match self {
            TrackCoherence::Isotropic => "isotropic",
            TrackCoherence::Identical => "identical",
            TrackCoherence::Independent => "independent",
        }
    }

    pub fn from_name(name: &str) -> Option<TrackCoherence> {
        match name {
            "isotropic" => Some(TrackCoherence::Isotropic),
            "identical" => Some(TrackCoherence::Identical),
            "independent" => Some(TrackCoherence::Independent),
            _ => None,
        }
    }
}

/// The filters' half-length (m): see the module doc.
pub const FILTER_HALF_LENGTH_M: f64 = 100.0;

/// The modified Bessel function of the second kind of order one, K1(x),
/// x > 0 (Abramowitz and Stegun 9.8.7 and 9.8.8, with I1 from 9.8.3 and
/// 9.8.4: relative error below 3e-7).
pub fn bessel_k1(x: f64) -> f64 {
    if x <= 2.0 {
        let t = x / 3.75;
        let t2 = t * t;
        // A&S 9.8.3: x^-1 I1(x), |x| <= 3.75.
        let i1 = x
            * (0.5
                + t2 * (0.878_905_94
                    + t2 * (0.514_988_69
                        + t2 * (0.150_849_34
                            + t2 * (0.026_587_33 + t2 * (0.003_015_32 + t2 * 0.000_324_11))))));
        let y = x * x / 4.0;
        // A&S 9.8.7: x K1(x).
        let xk1 = x * (x / 2.0).ln() * i1
            + 1.0
            + y * (0.154_431_44
                + y * (-0.672_785_79
                    + y * (-0.181_568_97
                        + y * (-0.019_194_02 + y * (-0.001_104_04 + y * (-0.000_046_86))))));
        xk1 / x
    } else {
        let y = 2.0 / x;
        // A&S 9.8.8: x^(1/2) e^x K1(x).
        let p = 1.253_314_14
            + y * (0.234_986_19
                + y * (-0.036_556_20
                    + y * (0.015_042_68
                        + y * (-0.007_803_53 + y * (0.003_256_14 + y * (-0.000_682_45))))));
        p * (-x).exp() / x.sqrt()
    }
}

/// The isotropic coherency rho = kappa K1(kappa) of two tracks
/// `separation_m` apart at the spatial frequency `n_cycle_per_m`, kappa =
/// 2 pi B sqrt(n^2 + n00^2) (CONVENTIONS §9; 1 for B = 0). At B = 1.5 m:
/// 0.84, 0.63, 0.31, 0.026 at n = 0.05, 0.1, 0.2, 0.5.
pub fn isotropic_coherency(n_cycle_per_m: f64, separation_m: f64) -> f64 {
    let n00 = ISO8608_N00_CYCLE_PER_M;
    let kappa = 2.0 * std::f64::consts::PI * separation_m * (n_cycle_per_m.hypot(n00));
    if kappa <= 0.0 {
        1.0
    } else {
        kappa * bessel_k1(kappa)
    }
}

/// Several road tracks sampled together on one grid: each call gives the
/// next sample of every track (the multi-track form of
/// [`ProfileGenerator`], which [`super::AxleInputs`] reads).
pub trait TrackGenerator: Send {
    /// Grid spacing dx (m).
    fn spacing_m(&self) -> f64;
    /// How many tracks.
    fn tracks(&self) -> usize;
    /// The next sample of each track into `out` (one per track).
    fn next_samples(&mut self, out: &mut [f64]);
    /// The first sample at grid index `first_index` (before any sample).
    fn start_at_index(&mut self, first_index: i64);
}

/// Parallel single-track profiles as one [`TrackGenerator`]: the tracks of
/// a measured or deterministic road (a profile per track).
pub struct ParallelProfiles {
    profiles: Vec<Box<dyn ProfileGenerator>>,
}

impl ParallelProfiles {
    /// The tracks `profiles` (at least one, one spacing).
    pub fn new(profiles: Vec<Box<dyn ProfileGenerator>>) -> Result<Self, RoadError> {
        let dx = profiles
            .first()
            .map(|p| p.spacing_m())
            .ok_or_else(|| super::invalid("tracks", 0.0, "at least one track"))?;
        if let Some(p) = profiles.iter().find(|p| p.spacing_m() != dx) {
            return Err(super::invalid(
                "spacing_m",
                p.spacing_m(),
                format!("the same spacing on every track ({dx} m)"),
            ));
        }
        Ok(ParallelProfiles { profiles })
    }
}

impl TrackGenerator for ParallelProfiles {
    fn spacing_m(&self) -> f64 {
        self.profiles[0].spacing_m()
    }
    fn tracks(&self) -> usize {
        self.profiles.len()
    }
    fn next_samples(&mut self, out: &mut [f64]) {
        for (o, p) in out.iter_mut().zip(&mut self.profiles) {
            *o = p.next_sample();
        }
    }
    fn start_at_index(&mut self, first_index: i64) {
        for p in &mut self.profiles {
            p.start_at_index(first_index);
        }
    }
}

/// A profile times a constant: a deterministic input's other track (0 for
/// one side only, -1 for opposite).
pub struct Scaled {
    pub profile: Box<dyn ProfileGenerator>,
    pub factor: f64,
}

impl ProfileGenerator for Scaled {
    fn spacing_m(&self) -> f64 {
        self.profile.spacing_m()
    }
    fn next_sample(&mut self) -> f64 {
        self.factor * self.profile.next_sample()
    }
    fn start_at_index(&mut self, first_index: i64) {
        self.profile.start_at_index(first_index)
    }
}

/// One track's seeded unit white noise, sample k of grid index k: the
/// forward stream for k >= 0, the backward one for k < 0.
struct Noise {
    forward: Pcg64,
    /// Samples behind index 0 still to give, the next last.
    pending: Vec<f64>,
}

impl Noise {
    fn starting_at(seed: u64, first_index: i64) -> Noise {
        let (mut forward, mut backward) = seeded_streams(seed);
        let mut pending = Vec::new();
        if first_index < 0 {
            let behind = first_index.unsigned_abs() as usize;
            pending.reserve_exact(behind);
            for _ in 0..behind {
                pending.push(backward.sample(StandardNormal));
            }
            // pending[i] is index -(i + 1): the next (the lowest) last.
        } else {
            for _ in 0..first_index {
                let _: f64 = forward.sample(StandardNormal);
            }
        }
        Noise { forward, pending }
    }

    #[inline]
    fn next(&mut self) -> f64 {
        match self.pending.pop() {
            Some(w) => w,
            None => self.forward.sample(StandardNormal),
        }
    }
}

/// K correlated ISO 8608 tracks (see the module doc).
pub struct CorrelatedTracks {
    spacing_m: f64,
    seed: u64,
    k: usize,
    half: usize,
    fft_len: usize,
    /// Per (i, j): the block filter's (real, even) spectrum, row-major.
    filters: Vec<Vec<f64>>,
    forward: Arc<dyn Fft<f64>>,
    inverse: Arc<dyn Fft<f64>>,
    scratch: Vec<Complex<f64>>,
    /// One FFT's buffer (fft_len) and each track's noise spectrum, kept
    /// from block to block (no allocation, no page faults per block).
    work: Vec<Complex<f64>>,
    spectra: Vec<Vec<Complex<f64>>>,
    noise: Vec<Noise>,
    /// Per track: the noise of the current block window (fft_len samples).
    window: Vec<Vec<f64>>,
    /// Per track: the block's outputs, the next at `next`.
    block: Vec<Vec<f64>>,
    next: usize,
    started: bool,
}

impl CorrelatedTracks {
    /// Tracks at the lateral positions `lateral_m` (m) of an ISO 8608
    /// road of G_d(n0) = `gd_n0_m3` on a grid of `spacing_m`, correlated by
    /// `coherence` (isotropic or independent), seeded.
    pub fn new(
        gd_n0_m3: f64,
        spacing_m: f64,
        seed: u64,
        lateral_m: &[f64],
        coherence: TrackCoherence,
    ) -> Result<Self, RoadError> {
        require_positive("gd_n0_m3", gd_n0_m3)?;
        require_positive("spacing_m", spacing_m)?;
        let k = lateral_m.len();
        if k == 0 || lateral_m.iter().any(|y| !y.is_finite()) {
            return Err(super::invalid(
                "track_m",
                f64::NAN,
                "finite lateral track positions",
            ));
        }
        let half = (FILTER_HALF_LENGTH_M / spacing_m).ceil();
        if half > 4e6 {
            return Err(super::invalid(
                "spacing_m",
                spacing_m,
                format!(
                    ">= {} m: a two-track road's filters span +-{FILTER_HALF_LENGTH_M} m, at most 4e6 samples each side",
                    FILTER_HALF_LENGTH_M / 4e6
                ),
            ));
        }
        let half = half as usize;
        let fft_len = (2 * (2 * half + 1)).next_power_of_two().max(1024);
        let mut planner = FftPlanner::new();
        let forward = planner.plan_fft_forward(fft_len);
        let inverse = planner.plan_fft_inverse(fft_len);
        let filters = design_filters(
            gd_n0_m3, spacing_m, lateral_m, coherence, half, fft_len, &forward, &inverse,
        );
        let scratch_len = forward
            .get_inplace_scratch_len()
            .max(inverse.get_inplace_scratch_len());
        Ok(CorrelatedTracks {
            spacing_m,
            seed,
            k,
            half,
            fft_len,
            filters,
            forward,
            inverse,
            scratch: vec![Complex::new(0.0, 0.0); scratch_len],
            work: vec![Complex::new(0.0, 0.0); fft_len],
            spectra: vec![vec![Complex::new(0.0, 0.0); fft_len]; k],
            noise: Vec::new(),
            window: vec![Vec::new(); k],
            block: vec![Vec::new(); k],
            next: 0,
            started: false,
        })
    }

    /// The seed of track j's noise: the road's seed mixed with j (track 0
    /// the seed itself).
    fn track_seed(&self, j: usize) -> u64 {
        self.seed ^ (j as u64).wrapping_mul(0xD1B5_4A32_D192_ED03)
    }

    /// The next block of outputs (fft_len - 2 half samples per track).
    fn fill_block(&mut self) {
        let (n, h) = (self.fft_len, self.half);
        let fresh = n - 2 * h;
        // Slide the window: keep its last 2 half samples, add fresh ones.
        for (w, noise) in self.window.iter_mut().zip(&mut self.noise) {
            if w.is_empty() {
                w.extend((0..n).map(|_| noise.next()));
            } else {
                w.copy_within(fresh.., 0);
                for v in &mut w[2 * h..] {
                    *v = noise.next();
                }
            }
        }
        // The tracks' noise spectra, two per complex FFT: Z = W_a + i W_b,
        // W_a = (Z_k + conj Z_(n-k)) / 2, W_b = -i (Z_k - conj Z_(n-k)) / 2.
        let z = &mut self.work;
        for pair in (0..self.k).step_by(2) {
            let second = pair + 1 < self.k;
            for (i, zi) in z.iter_mut().enumerate() {
                let b = if second {
                    self.window[pair + 1][i]
                } else {
                    0.0
                };
                *zi = Complex::new(self.window[pair][i], b);
            }
            self.forward.process_with_scratch(z, &mut self.scratch);
            let (first, rest) = self.spectra[pair..].split_at_mut(1);
            let a = &mut first[0];
            for i in 0..n {
                let zc = z[if i == 0 { 0 } else { n - i }].conj();
                a[i] = (z[i] + zc) * 0.5;
                if second {
                    rest[0][i] = (z[i] - zc) * Complex::new(0.0, -0.5);
                }
            }
        }
        // Y_i = sum_j H_ij W_j, two outputs per inverse FFT.
        let scale = 1.0 / n as f64;
        let spectra = &self.spectra;
        for pair in (0..self.k).step_by(2) {
            let second = pair + 1 < self.k;
            for (i, yi) in z.iter_mut().enumerate() {
                let mut a = Complex::new(0.0, 0.0);
                let mut b = Complex::new(0.0, 0.0);
                for (j, s) in spectra.iter().enumerate() {
                    a += s[i] * self.filters[pair * self.k + j][i];
                    if second {
                        b += s[i] * self.filters[(pair + 1) * self.k + j][i];
                    }
                }
                *yi = a + Complex::new(0.0, 1.0) * b;
            }
            self.inverse.process_with_scratch(z, &mut self.scratch);
            self.block[pair].clear();
            self.block[pair].extend(z[h..n - h].iter().map(|c| c.re * scale));
            if second {
                self.block[pair + 1].clear();
                self.block[pair + 1].extend(z[h..n - h].iter().map(|c| c.im * scale));
            }
        }
        self.next = 0;
    }
}

/// The block filters' spectra (see the module doc), per (i, j).
#[allow(clippy::too_many_arguments)]
fn design_filters(
    gd_n0_m3: f64,
    spacing_m: f64,
    lateral_m: &[f64],
    coherence: TrackCoherence,
    half: usize,
    n: usize,
    forward: &Arc<dyn Fft<f64>>,
    inverse: &Arc<dyn Fft<f64>>,
) -> Vec<Vec<f64>> {
    let k = lateral_m.len();
    let mut target = vec![vec![Complex::new(0.0, 0.0); n]; k * k];
    for bin in 0..=n / 2 {
        let f = bin as f64 / (n as f64 * spacing_m);
        let amplitude = (iso8608_psd_m3(gd_n0_m3, f) / (2.0 * spacing_m)).sqrt();
        let r = nalgebra::DMatrix::from_fn(k, k, |i, j| match coherence {
            TrackCoherence::Independent => f64::from(u8::from(i == j)),
            _ => isotropic_coherency(f, (lateral_m[i] - lateral_m[j]).abs()),
        });
        let eig = r.symmetric_eigen();
        let sqrt_l = eig.eigenvalues.map(|l| l.max(0.0).sqrt());
        let root = &eig.eigenvectors
            * nalgebra::DMatrix::from_diagonal(&sqrt_l)
            * eig.eigenvectors.transpose();
        for i in 0..k {
            for j in 0..k {
                let v = Complex::new(amplitude * 0.5 * (root[(i, j)] + root[(j, i)]), 0.0);
                target[i * k + j][bin] = v;
                target[i * k + j][(n - bin) % n] = v;
            }
        }
    }
    let mut scratch = vec![Complex::new(0.0, 0.0); n];
    target
        .into_iter()
        .map(|mut spectrum| {
            // The impulse response, truncated to +-half with a cosine taper
            // over its outer tenth, then back to a spectrum.
            inverse.process_with_scratch(&mut spectrum, &mut scratch);
            let taper_from = half - half / 10;
            for (m, v) in spectrum.iter_mut().enumerate() {
                let d = m.min(n - m);
                let w = if d > half {
                    0.0
                } else if d > taper_from && half > taper_from {
                    let u = (d - taper_from) as f64 / (half - taper_from) as f64;
                    0.5 * (1.0 + (std::f64::consts::PI * u).cos())
                } else {
                    1.0
                };
                *v = Complex::new(v.re * w / n as f64, 0.0);
            }
            forward.process_with_scratch(&mut spectrum, &mut scratch);
            spectrum.iter().map(|c| c.re).collect()
        })
        .collect()
}

impl TrackGenerator for CorrelatedTracks {
    fn spacing_m(&self) -> f64 {
        self.spacing_m
    }
    fn tracks(&self) -> usize {
        self.k
    }
    fn next_samples(&mut self, out: &mut [f64]) {
        if !self.started {
            self.start_at_index(0);
        }
        if self.next >= self.block[0].len() {
            self.fill_block();
        }
        for (o, b) in out.iter_mut().zip(&self.block) {
            *o = b[self.next];
        }
        self.next += 1;
    }
    fn start_at_index(&mut self, first_index: i64) {
        // The first output at first_index needs the noise from half before.
        let first_noise = first_index - self.half as i64;
        self.noise = (0..self.k)
            .map(|j| Noise::starting_at(self.track_seed(j), first_noise))
            .collect();
        for w in &mut self.window {
            w.clear();
        }
        for b in &mut self.block {
            b.clear();
        }
        self.next = 0;
        self.started = true;
    }
}

/// Which tracks a deterministic input (bump, step, sine) lies on
/// (`[road] side`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum InputSide {
    /// Both tracks alike (the default).
    #[default]
    Both,
    Left,
    Right,
    /// The right track is minus the left.
    Opposite,
}

impl InputSide {
    pub const EXPECTED: &'static str =
        "\"both\" (the default), \"left\", \"right\" or \"opposite\" (the right track minus the left)";

    pub fn as_str(self) -> &'static str {
        match self {
            InputSide::Both => "both",
            InputSide::Left => "left",
            InputSide::Right => "right",
            InputSide::Opposite => "opposite",
        }
    }

    pub fn from_name(name: &str) -> Option<InputSide> {
        match name {
            "both" => Some(InputSide::Both),
            "left" => Some(InputSide::Left),
            "right" => Some(InputSide::Right),
            "opposite" => Some(InputSide::Opposite),
            _ => None,
        }
    }

    /// The factors of the left and the right track.
    pub fn factors(self) -> (f64, f64) {
        match self {
            InputSide::Both => (1.0, 1.0),
            InputSide::Left => (1.0, 0.0),
            InputSide::Right => (0.0, 1.0),
            InputSide::Opposite => (1.0, -1.0),
        }
    }
}

/// How a road is laid under a full car's two wheel paths per axle: the
/// random road's coherence and the side of a deterministic input. A
/// quarter or half car reads one track whatever these say.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RoadTracks {
    pub coherence: TrackCoherence,
    pub side: InputSide,
}
