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
    /// Per (i, j): the block filter's (real, even) spectrum, row-major
    /// (shared by the generators of one road).
    filters: Arc<Vec<Vec<f64>>>,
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
        let design = designed(gd_n0_m3, spacing_m, lateral_m, coherence, half, fft_len);
        let (forward, inverse) = (design.forward.clone(), design.inverse.clone());
        let filters = design.filters.clone();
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
            match self.window.get(pair + 1) {
                Some(wb) => {
                    for ((zi, &a), &b) in z.iter_mut().zip(&self.window[pair]).zip(wb) {
                        *zi = Complex::new(a, b);
                    }
                }
                None => {
                    for (zi, &a) in z.iter_mut().zip(&self.window[pair]) {
                        *zi = Complex::new(a, 0.0);
                    }
                }
            }
            self.forward.process_with_scratch(z, &mut self.scratch);
            let (first, rest) = self.spectra[pair..].split_at_mut(1);
            let a = &mut first[0];
            // Bin i with its mirror n - i (bin 0 with itself).
            let mirror = |i: usize| if i == 0 { 0 } else { n - i };
            if second {
                let b = &mut rest[0];
                for (i, (ai, bi)) in a.iter_mut().zip(b.iter_mut()).enumerate() {
                    let (zi, zc) = (z[i], z[mirror(i)].conj());
                    *ai = (zi + zc) * 0.5;
                    *bi = (zi - zc) * Complex::new(0.0, -0.5);
                }
            } else {
                for (i, ai) in a.iter_mut().enumerate() {
                    *ai = (z[i] + z[mirror(i)].conj()) * 0.5;
                }
            }
        }
        // Y_i = sum_j H_ij W_j, two outputs per inverse FFT.
        let scale = 1.0 / n as f64;
        let spectra = &self.spectra;
        for pair in (0..self.k).step_by(2) {
            let second = pair + 1 < self.k;
            if self.k == 2 {
                // Two tracks: the 2 x 2 filter matrix, without the loops.
                let [f00, f01, f10, f11] = [0, 1, 2, 3].map(|i| &self.filters[i][..n]);
                let (s0, s1) = (&spectra[0][..n], &spectra[1][..n]);
                for i in 0..n {
                    let a = Complex::new(0.0, 0.0) + s0[i] * f00[i] + s1[i] * f01[i];
                    let b = Complex::new(0.0, 0.0) + s0[i] * f10[i] + s1[i] * f11[i];
                    z[i] = a + Complex::new(0.0, 1.0) * b;
                }
            } else {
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

/// A road's block filters with the FFTs they were made with.
struct Design {
    key: DesignKey,
    forward: Arc<dyn Fft<f64>>,
    inverse: Arc<dyn Fft<f64>>,
    filters: Arc<Vec<Vec<f64>>>,
}

/// What the filters depend on, to the bit: G_d(n0), the spacing, the
/// tracks' lateral positions and the coherence.
#[derive(PartialEq)]
struct DesignKey {
    gd_n0_m3: u64,
    spacing_m: u64,
    lateral_m: Vec<u64>,
    coherence: TrackCoherence,
}

/// The filters of the last few roads designed in this process, shared:
/// a speed sweep or a comparison of designs drives one road many times,
/// and its filters (two FFTs per filter of 2^16 points at 1 cm) are the
/// same bits each time.
static DESIGNS: std::sync::Mutex<Vec<Arc<Design>>> = std::sync::Mutex::new(Vec::new());

/// The roads' designs kept (about 2 MB each for two tracks at 1 cm).
const DESIGNS_KEPT: usize = 4;

/// The design of these filters: the one made before, or made now.
fn designed(
    gd_n0_m3: f64,
    spacing_m: f64,
    lateral_m: &[f64],
    coherence: TrackCoherence,
    half: usize,
    fft_len: usize,
) -> Arc<Design> {
    let key = DesignKey {
        gd_n0_m3: gd_n0_m3.to_bits(),
        spacing_m: spacing_m.to_bits(),
        lateral_m: lateral_m.iter().map(|y| y.to_bits()).collect(),
        coherence,
    };
    let kept = |designs: &Vec<Arc<Design>>| designs.iter().find(|d| d.key == key).cloned();
    if let Some(d) = DESIGNS.lock().ok().and_then(|d| kept(&d)) {
        return d;
    }
    let mut planner = FftPlanner::new();
    let forward = planner.plan_fft_forward(fft_len);
    let inverse = planner.plan_fft_inverse(fft_len);
    let filters = design_filters(
        gd_n0_m3, spacing_m, lateral_m, coherence, half, fft_len, &forward, &inverse,
    );
    let design = Arc::new(Design {
        key,
        forward,
        inverse,
        filters: Arc::new(filters),
    });
    if let Ok(mut designs) = DESIGNS.lock() {
        if designs.len() >= DESIGNS_KEPT {
            designs.remove(0);
        }
        designs.push(design.clone());
    }
    design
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
        let coherency = |i: usize, j: usize| match coherence {
            TrackCoherence::Independent => f64::from(u8::from(i == j)),
            _ => isotropic_coherency(f, (lateral_m[i] - lateral_m[j]).abs()),
        };
        let root = if k == 2 {
            // R = [[1, c], [c, 1]]: eigenvectors (1, 1)/sqrt 2 and
            // (1, -1)/sqrt 2 of 1 + c and 1 - c, so R^1/2 = [[p, m], [m, p]]
            // with p, m = (sqrt(1 + c) +- sqrt(1 - c)) / 2.
            let c = coherency(0, 1);
            let (a, b) = ((1.0 + c).max(0.0).sqrt(), (1.0 - c).max(0.0).sqrt());
            let (p, m) = (0.5 * (a + b), 0.5 * (a - b));
            nalgebra::DMatrix::from_row_slice(2, 2, &[p, m, m, p])
        } else {
            let eig = nalgebra::DMatrix::from_fn(k, k, coherency).symmetric_eigen();
            let sqrt_l = eig.eigenvalues.map(|l| l.max(0.0).sqrt());
            &eig.eigenvectors
                * nalgebra::DMatrix::from_diagonal(&sqrt_l)
                * eig.eigenvectors.transpose()
        };
        for i in 0..k {
            for j in 0..k {
                let v = Complex::new(amplitude * 0.5 * (root[(i, j)] + root[(j, i)]), 0.0);
                target[i * k + j][bin] = v;
                target[i * k + j][(n - bin) % n] = v;
            }
        }
    }
    let mut scratch = vec![Complex::new(0.0, 0.0); n];
    // A filter whose target is an earlier one's (R^1/2 is symmetric, and
    // two tracks share the diagonal) is that filter: designed once.
    let mut designed: Vec<(Vec<Complex<f64>>, Vec<f64>)> = Vec::new();
    target
        .into_iter()
        .map(|mut spectrum| {
            if let Some((_, filter)) = designed.iter().find(|(t, _)| *t == spectrum) {
                return filter.clone();
            }
            let target = spectrum.clone();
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
            let filter: Vec<f64> = spectrum.iter().map(|c| c.re).collect();
            designed.push((target, filter.clone()));
            filter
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

#[cfg(test)]
mod tests {
    use super::*;

    /// 2000 samples of both tracks of a class C road at 1 cm, seed `seed`.
    fn samples(generator: &mut CorrelatedTracks) -> Vec<[f64; 2]> {
        (0..2000)
            .map(|_| {
                let mut row = [0.0; 2];
                generator.next_samples(&mut row);
                row
            })
            .collect()
    }

    #[test]
    fn one_road_designs_its_filters_once_and_gives_the_same_bits() {
        let road = |seed: u64, gd: f64| {
            CorrelatedTracks::new(gd, 0.01, seed, &[0.75, -0.75], TrackCoherence::Isotropic)
                .unwrap()
        };
        let (mut a, mut b) = (road(3, 256e-6), road(3, 256e-6));
        assert!(Arc::ptr_eq(&a.filters, &b.filters), "one design, shared");
        assert_eq!(samples(&mut a), samples(&mut b));
        // Another seed drives the same filters with other noise; another
        // class (G_d four times) has its own filters: twice the heights.
        let mut c = road(4, 256e-6);
        assert!(Arc::ptr_eq(&a.filters, &c.filters));
        assert_ne!(samples(&mut road(3, 256e-6)), samples(&mut c));
        let mut d = road(3, 4.0 * 256e-6);
        assert!(!Arc::ptr_eq(&a.filters, &d.filters));
        for (x, y) in samples(&mut road(3, 256e-6)).iter().zip(samples(&mut d)) {
            assert!(
                (2.0 * x[0] - y[0]).abs() <= 1e-12 * y[0].abs().max(1e-9),
                "{x:?} {y:?}"
            );
        }
    }
}
