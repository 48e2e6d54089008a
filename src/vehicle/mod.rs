//! Linear ride models about static equilibrium (CONVENTIONS §4): the
//! quarter car (2 DOF) and the pitch-plane half car (4 DOF: heave, pitch,
//! front and rear wheel hop), with Table 4 of the seed paper as the
//! scenario defaults.
//!
//! Each model is assembled as a second-order system
//! `M q'' + C q' + K q = F u` (u = road displacements under the tyres) and a
//! set of outputs ([`Channel`]s) that are linear in q, q', q'' and u, with
//! one road input per [`Wheel`] ([`LinearModel`]). From it follow the analytic frequency response with
//! the rear input delayed by tau = (a+b)/v ([`frf`]), the natural
//! frequencies and modes ([`modes`]) and the first-order state-space form
//! used for exact stepping ([`state_space`]).

pub mod channel;
pub mod coil_over_corner;
pub mod coupling;
pub mod curve;
pub mod frf;
pub mod full_car;
pub mod modes;
pub mod nonlinear;
pub mod nonlinear_full;
pub mod plausibility;
pub mod state_space;

use nalgebra::DMatrix;

use crate::field::FieldError;
use crate::kinematics::Axle;

pub use channel::{Channel, Corner, Side, Wheel, WheelQuantity};
pub use frf::{frequency_response, FrequencyResponse};
pub use full_car::{FullAxle, FullCar, Seat, TrackInput};
pub use modes::{natural_modes, NaturalMode};
pub use plausibility::{AxleKeys, KeyName, VehicleKeys};
pub use state_space::StateSpace;

/// Standard gravity (m/s^2), for the static axle loads.
pub const GRAVITY_M_S2: f64 = 9.806_65;

/// The range every vehicle parameter (SI: kg, kg m^2, m, N/m, N s/m) must
/// lie in: wide enough for any road vehicle or test rig, narrow enough that
/// the model's matrices stay well conditioned (a 1e300 kg body would stall
/// the eigenvalue solve of the step check).
pub const PARAMETER_RANGE_SI: (f64, f64) = (1e-6, 1e12);

/// Checks a parameter lies in [`PARAMETER_RANGE_SI`]; the error names it by
/// its scenario key within `[vehicle]` (e.g. `front.spring_rate_n_per_m`).
fn positive(key: &str, value: f64) -> Result<(), FieldError> {
    let (lo, hi) = PARAMETER_RANGE_SI;
    if value.is_finite() && (lo..=hi).contains(&value) {
        Ok(())
    } else {
        Err(FieldError::new(
            key,
            value.to_string(),
            "a positive finite number from 1e-6 to 1e12 (SI units)",
        ))
    }
}

/// What one axle (one corner of a quarter car) contributes: its unsprung
/// mass, and the spring, damper and tyre as wheel rates (Table 4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxleParams {
    pub unsprung_mass_kg: f64,
    /// Suspension spring, as a wheel rate.
    pub spring_rate_n_per_m: f64,
    /// Suspension damper, as a wheel rate (linear).
    pub damping_n_s_per_m: f64,
    /// Tyre vertical stiffness (no tyre damping).
    pub tyre_rate_n_per_m: f64,
}

impl AxleParams {
    /// Table 4 of the seed paper: m_u 36 kg, k_s 16000 N/m, c_s 1400 N s/m,
    /// k_t 160000 N/m.
    pub fn paper() -> Self {
        AxleParams {
            unsprung_mass_kg: 36.0,
            spring_rate_n_per_m: 16_000.0,
            damping_n_s_per_m: 1_400.0,
            tyre_rate_n_per_m: 160_000.0,
        }
    }

    /// Checks every value is positive; `prefix` names the axle in errors
    /// (e.g. `"front."`).
    pub fn validate(&self, prefix: &str) -> Result<(), FieldError> {
        positive(&format!("{prefix}unsprung_mass_kg"), self.unsprung_mass_kg)?;
        positive(
            &format!("{prefix}spring_rate_n_per_m"),
            self.spring_rate_n_per_m,
        )?;
        positive(
            &format!("{prefix}damping_n_s_per_m"),
            self.damping_n_s_per_m,
        )?;
        positive(
            &format!("{prefix}tyre_rate_n_per_m"),
            self.tyre_rate_n_per_m,
        )
    }
}

/// The 2-DOF quarter car: coordinates [z_s, z_u] (+ up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuarterCar {
    /// The corner's sprung mass (Table 4: 240 kg).
    pub sprung_mass_kg: f64,
    pub axle: AxleParams,
}

impl QuarterCar {
    /// States [z_s, z_u, z_s', z_u'], road inputs and outputs of
    /// [`QuarterCar::linear_model`]: the sizes of its stepper.
    pub const STATES: usize = 4;
    pub const INPUTS: usize = 1;
    pub const OUTPUTS: usize = 3;

    /// Table 4 of the seed paper.
    pub fn paper() -> Self {
        QuarterCar {
            sprung_mass_kg: 240.0,
            axle: AxleParams::paper(),
        }
    }

    pub fn validate(&self) -> Result<(), FieldError> {
        positive("sprung_mass_kg", self.sprung_mass_kg)?;
        self.axle.validate("")
    }

    /// Static tyre load (N): (m_s + m_u) g.
    pub fn static_tyre_load_n(&self) -> f64 {
        (self.sprung_mass_kg + self.axle.unsprung_mass_kg) * GRAVITY_M_S2
    }

    /// `M q'' + C q' + K q = F q_road` with q = [z_s, z_u], its one wheel
    /// on the front axle; outputs the body acceleration z_s'', the travel
    /// z_u - z_s (+ bump) and the dynamic tyre force k_t (q - z_u)
    /// (+ compression).
    pub fn linear_model(&self) -> LinearModel {
        let ms = self.sprung_mass_kg;
        let AxleParams {
            unsprung_mass_kg: mu,
            spring_rate_n_per_m: ks,
            damping_n_s_per_m: cs,
            tyre_rate_n_per_m: kt,
        } = self.axle;
        let mass = DMatrix::from_row_slice(2, 2, &[ms, 0.0, 0.0, mu]);
        let damping = DMatrix::from_row_slice(2, 2, &[cs, -cs, -cs, cs]);
        let stiffness = DMatrix::from_row_slice(2, 2, &[ks, -ks, -ks, ks + kt]);
        let forcing = DMatrix::from_row_slice(2, 1, &[0.0, kt]);
        let mut outputs = OutputMap::zeros(3, 2, 1);
        outputs.acceleration[(0, 0)] = 1.0;
        outputs.displacement[(1, 0)] = -1.0;
        outputs.displacement[(1, 1)] = 1.0;
        outputs.displacement[(2, 1)] = -kt;
        outputs.input[(2, 0)] = kt;
        LinearModel {
            coordinate_names: vec!["z_s_m", "z_u_m"],
            wheels: vec![Wheel {
                axle: Axle::Front,
                behind_front_axle_m: 0.0,
                static_tyre_load_n: self.static_tyre_load_n(),
                side: None,
                lateral_m: 0.0,
            }],
            channels: vec![
                Channel::BodyAccel,
                Channel::Travel(Axle::Front),
                Channel::TyreForce(Axle::Front),
            ],
            mass,
            damping,
            stiffness,
            forcing,
            outputs,
        }
    }
}

/// The 4-DOF pitch-plane half car: coordinates [z, theta, z_uf, z_ur]
/// (CG heave + up, pitch + nose up, wheel hops + up). Body points
/// z_f = z + a theta, z_r = z - b theta (CONVENTIONS §4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfCar {
    /// Body mass M (both corners: 2 x 240 kg in the paper).
    pub sprung_mass_kg: f64,
    /// I_y; the dynamic index I_y / (M a b) = 1 decouples front and rear.
    pub pitch_inertia_kg_m2: f64,
    /// a: CG to front axle.
    pub cg_to_front_axle_m: f64,
    /// b: CG to rear axle.
    pub cg_to_rear_axle_m: f64,
    pub front: AxleParams,
    pub rear: AxleParams,
}

impl HalfCar {
    /// States [z, theta, z_uf, z_ur and their rates], road inputs and
    /// outputs of [`HalfCar::linear_model`]: the sizes of its stepper.
    pub const STATES: usize = 8;
    pub const INPUTS: usize = 2;
    pub const OUTPUTS: usize = 6;

    /// Table 4 of the seed paper with M = 2 x 240 kg and I_y = M a b.
    pub fn paper() -> Self {
        let (m, a, b) = (480.0, 1.2, 1.3);
        HalfCar {
            sprung_mass_kg: m,
            pitch_inertia_kg_m2: m * a * b,
            cg_to_front_axle_m: a,
            cg_to_rear_axle_m: b,
            front: AxleParams::paper(),
            rear: AxleParams::paper(),
        }
    }

    /// The pitch inertia of dynamic index 1: M a b.
    pub fn unit_dynamic_index_inertia_kg_m2(&self) -> f64 {
        self.sprung_mass_kg * self.cg_to_front_axle_m * self.cg_to_rear_axle_m
    }

    /// Wheelbase a + b.
    pub fn wheelbase_m(&self) -> f64 {
        self.cg_to_front_axle_m + self.cg_to_rear_axle_m
    }

    /// The front-to-rear input delay tau = (a + b) / v (paper eq. 7).
    pub fn delay_s(&self, speed_m_s: f64) -> f64 {
        self.wheelbase_m() / speed_m_s
    }

    /// Static sprung loads W (N) the front and the rear suspension carry:
    /// M g b/(a+b) and M g a/(a+b).
    pub fn static_sprung_loads_n(&self) -> (f64, f64) {
        let l = self.wheelbase_m();
        let w = self.sprung_mass_kg * GRAVITY_M_S2;
        (
            w * self.cg_to_rear_axle_m / l,
            w * self.cg_to_front_axle_m / l,
        )
    }

    /// Static tyre loads (N), front and rear, from the mass distribution:
    /// front (M b/(a+b) + m_uf) g, rear (M a/(a+b) + m_ur) g.
    pub fn static_tyre_loads_n(&self) -> (f64, f64) {
        let l = self.wheelbase_m();
        let m = self.sprung_mass_kg;
        (
            (m * self.cg_to_rear_axle_m / l + self.front.unsprung_mass_kg) * GRAVITY_M_S2,
            (m * self.cg_to_front_axle_m / l + self.rear.unsprung_mass_kg) * GRAVITY_M_S2,
        )
    }

    pub fn validate(&self) -> Result<(), FieldError> {
        positive("sprung_mass_kg", self.sprung_mass_kg)?;
        positive("pitch_inertia_kg_m2", self.pitch_inertia_kg_m2)?;
        positive("cg_to_front_axle_m", self.cg_to_front_axle_m)?;
        positive("cg_to_rear_axle_m", self.cg_to_rear_axle_m)?;
        self.front.validate("front.")?;
        self.rear.validate("rear.")
    }

    /// `M q'' + C q' + K q = F [q_f, q_r]` with q = [z, theta, z_uf, z_ur],
    /// the rear wheel a + b behind the front one. Outputs: the body
    /// acceleration z'', the pitch acceleration theta'', the travels
    /// z_uf - z - a theta and z_ur - z + b theta, and the dynamic tyre
    /// forces k_t (q - z_u) (+ compression), front then rear.
    pub fn linear_model(&self) -> LinearModel {
        let (a, b) = (self.cg_to_front_axle_m, self.cg_to_rear_axle_m);
        let (kf, kr) = (
            self.front.spring_rate_n_per_m,
            self.rear.spring_rate_n_per_m,
        );
        let (cf, cr) = (self.front.damping_n_s_per_m, self.rear.damping_n_s_per_m);
        let (ktf, ktr) = (self.front.tyre_rate_n_per_m, self.rear.tyre_rate_n_per_m);
        let mass = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![
            self.sprung_mass_kg,
            self.pitch_inertia_kg_m2,
            self.front.unsprung_mass_kg,
            self.rear.unsprung_mass_kg,
        ]));
        // The suspension of each axle acts on the relative displacement
        // z_u - (z + x theta), x = +a (front) or -b (rear): its matrix is
        // k g g^T with g = [-1, -x, 1 (at that wheel)].
        let suspension = |kf: f64, kr: f64| {
            let mut m = DMatrix::<f64>::zeros(4, 4);
            for (k, x, wheel) in [(kf, a, 2usize), (kr, -b, 3usize)] {
                let mut g = [0.0; 4];
                g[0] = -1.0;
                g[1] = -x;
                g[wheel] = 1.0;
                for i in 0..4 {
                    for j in 0..4 {
                        m[(i, j)] += k * g[i] * g[j];
                    }
                }
            }
            m
        };
        let damping = suspension(cf, cr);
        let mut stiffness = suspension(kf, kr);
        stiffness[(2, 2)] += ktf;
        stiffness[(3, 3)] += ktr;
        let mut forcing = DMatrix::zeros(4, 2);
        forcing[(2, 0)] = ktf;
        forcing[(3, 1)] = ktr;
        let mut outputs = OutputMap::zeros(6, 4, 2);
        outputs.acceleration[(0, 0)] = 1.0;
        outputs.acceleration[(1, 1)] = 1.0;
        // travel_front = z_uf - z - a theta
        outputs.displacement[(2, 0)] = -1.0;
        outputs.displacement[(2, 1)] = -a;
        outputs.displacement[(2, 2)] = 1.0;
        // travel_rear = z_ur - z + b theta
        outputs.displacement[(3, 0)] = -1.0;
        outputs.displacement[(3, 1)] = b;
        outputs.displacement[(3, 3)] = 1.0;
        outputs.displacement[(4, 2)] = -ktf;
        outputs.input[(4, 0)] = ktf;
        outputs.displacement[(5, 3)] = -ktr;
        outputs.input[(5, 1)] = ktr;
        let (load_front_n, load_rear_n) = self.static_tyre_loads_n();
        LinearModel {
            coordinate_names: vec!["z_m", "theta_rad", "z_uf_m", "z_ur_m"],
            wheels: vec![
                Wheel {
                    axle: Axle::Front,
                    behind_front_axle_m: 0.0,
                    static_tyre_load_n: load_front_n,
                    side: None,
                    lateral_m: 0.0,
                },
                Wheel {
                    axle: Axle::Rear,
                    behind_front_axle_m: self.wheelbase_m(),
                    static_tyre_load_n: load_rear_n,
                    side: None,
                    lateral_m: 0.0,
                },
            ],
            channels: vec![
                Channel::BodyAccel,
                Channel::PitchAccel,
                Channel::Travel(Axle::Front),
                Channel::Travel(Axle::Rear),
                Channel::TyreForce(Axle::Front),
                Channel::TyreForce(Axle::Rear),
            ],
            mass,
            damping,
            stiffness,
            forcing,
            outputs,
        }
    }
}

/// The ride models.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Vehicle {
    Quarter(QuarterCar),
    Half(HalfCar),
    /// The 7-DOF full car (CONVENTIONS §9).
    Full(FullCar),
}

/// Work done with a model's sizes as compile-time constants (states, road
/// inputs, outputs), e.g. on a fixed-size stepper: the model chooses them
/// ([`Vehicle::with_sizes`]), so a new model plugs into such work unchanged.
pub trait SizedWork {
    type Output;
    fn run<const STATES: usize, const INPUTS: usize, const OUTPUTS: usize>(self) -> Self::Output;
}

impl Vehicle {
    /// Runs `work` with this model's sizes.
    pub fn with_sizes<W: SizedWork>(&self, work: W) -> W::Output {
        match self {
            Vehicle::Quarter(_) => work
                .run::<{ QuarterCar::STATES }, { QuarterCar::INPUTS }, { QuarterCar::OUTPUTS }>(),
            Vehicle::Half(_) => {
                work.run::<{ HalfCar::STATES }, { HalfCar::INPUTS }, { HalfCar::OUTPUTS }>()
            }
            Vehicle::Full(_) => {
                work.run::<{ FullCar::STATES }, { FullCar::INPUTS }, { FullCar::OUTPUTS }>()
            }
        }
    }

    pub fn validate(&self) -> Result<(), FieldError> {
        match self {
            Vehicle::Quarter(q) => q.validate(),
            Vehicle::Half(h) => h.validate(),
            Vehicle::Full(f) => f.validate(),
        }
    }

    pub fn linear_model(&self) -> LinearModel {
        match self {
            Vehicle::Quarter(q) => q.linear_model(),
            Vehicle::Half(h) => h.linear_model(),
            Vehicle::Full(f) => f.linear_model(),
        }
    }

    /// The rear input delay at `speed_m_s`; `None` for the quarter car.
    pub fn delay_s(&self, speed_m_s: f64) -> Option<f64> {
        match self {
            Vehicle::Quarter(_) => None,
            Vehicle::Half(h) => Some(h.delay_s(speed_m_s)),
            Vehicle::Full(f) => Some(f.delay_s(speed_m_s)),
        }
    }

    /// The static sprung load W each suspension carries (N), front first:
    /// the quarter car's m_s g, the half car's M g b/(a+b) and M g a/(a+b),
    /// the full car's per corner (FL, FR, RL, RR).
    pub fn static_sprung_loads_n(&self) -> Vec<f64> {
        match self {
            Vehicle::Quarter(q) => vec![q.sprung_mass_kg * GRAVITY_M_S2],
            Vehicle::Half(h) => {
                let (front, rear) = h.static_sprung_loads_n();
                vec![front, rear]
            }
            Vehicle::Full(f) => f.static_sprung_loads_n().to_vec(),
        }
    }

    /// Wheelbase; `None` for the quarter car.
    pub fn wheelbase_m(&self) -> Option<f64> {
        match self {
            Vehicle::Quarter(_) => None,
            Vehicle::Half(h) => Some(h.wheelbase_m()),
            Vehicle::Full(f) => Some(f.wheelbase_m()),
        }
    }
}

/// Outputs linear in the coordinates, their rates and accelerations and
/// the road input: `y = Cq q + Cv q' + Ca q'' + Du u`.
#[derive(Debug, Clone, PartialEq)]
pub struct OutputMap {
    pub displacement: DMatrix<f64>,
    pub velocity: DMatrix<f64>,
    pub acceleration: DMatrix<f64>,
    pub input: DMatrix<f64>,
}

impl OutputMap {
    /// All-zero maps for `outputs` outputs of `coordinates` coordinates and
    /// `inputs` inputs.
    pub fn zeros(outputs: usize, coordinates: usize, inputs: usize) -> Self {
        OutputMap {
            displacement: DMatrix::zeros(outputs, coordinates),
            velocity: DMatrix::zeros(outputs, coordinates),
            acceleration: DMatrix::zeros(outputs, coordinates),
            input: DMatrix::zeros(outputs, inputs),
        }
    }
}

/// A linear second-order model `M q'' + C q' + K q = F u` with named
/// coordinates, one road input (m) per wheel and typed outputs.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearModel {
    pub coordinate_names: Vec<&'static str>,
    /// The wheels, one per input (column of `forcing`).
    pub wheels: Vec<Wheel>,
    /// The outputs, one per row of `outputs`.
    pub channels: Vec<Channel>,
    pub mass: DMatrix<f64>,
    pub damping: DMatrix<f64>,
    pub stiffness: DMatrix<f64>,
    /// Generalized force per unit road displacement, one column per input.
    pub forcing: DMatrix<f64>,
    pub outputs: OutputMap,
}

impl LinearModel {
    pub fn n_coordinates(&self) -> usize {
        self.mass.nrows()
    }
    pub fn n_inputs(&self) -> usize {
        self.forcing.ncols()
    }
    pub fn n_outputs(&self) -> usize {
        self.channels.len()
    }
    /// Index of the output `channel`.
    pub fn channel_index(&self, channel: Channel) -> Option<usize> {
        self.channels.iter().position(|c| *c == channel)
    }
    /// CSV column names of the inputs, e.g. `road_front_m`.
    pub fn input_names(&self) -> Vec<&'static str> {
        self.wheels.iter().map(Wheel::input_name).collect()
    }
    /// CSV column names of the outputs, e.g. `body_accel_m_s2`.
    pub fn output_names(&self) -> Vec<&'static str> {
        self.channels.iter().map(|c| c.name()).collect()
    }
    /// Each input's delay behind the front one at `speed_m_s` (s): its
    /// wheel's distance behind the front axle over the speed (paper eq. 7).
    pub fn input_delays_s(&self, speed_m_s: f64) -> Vec<f64> {
        self.wheels
            .iter()
            .map(|w| w.behind_front_axle_m / speed_m_s)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_car_matrices_are_symmetric_and_match_hand_expansion() {
        let h = HalfCar::paper();
        let m = h.linear_model();
        assert_eq!(m.stiffness, m.stiffness.transpose());
        assert_eq!(m.damping, m.damping.transpose());
        let (a, b, k, kt) = (1.2, 1.3, 16000.0, 160000.0);
        // Row z: [kf + kr, a kf - b kr, -kf, -kr]; row theta:
        // [a kf - b kr, a^2 kf + b^2 kr, -a kf, b kr] (by hand from the
        // suspension forces k (z_u - z - x theta)).
        let expect = [
            [2.0 * k, (a - b) * k, -k, -k],
            [(a - b) * k, (a * a + b * b) * k, -a * k, b * k],
            [-k, -a * k, k + kt, 0.0],
            [-k, b * k, 0.0, k + kt],
        ];
        for (i, row) in expect.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                assert!((m.stiffness[(i, j)] - v).abs() < 1e-9, "K[{i}][{j}]");
            }
        }
    }

    #[test]
    fn static_loads_split_by_lever_arms() {
        // front: 480 * 1.3 / 2.5 + 36 = 285.6 kg; rear 480 * 1.2/2.5 + 36 = 266.4 kg.
        let (f, r) = HalfCar::paper().static_tyre_loads_n();
        assert!((f - 285.6 * GRAVITY_M_S2).abs() < 1e-9);
        assert!((r - 266.4 * GRAVITY_M_S2).abs() < 1e-9);
        assert!((HalfCar::paper().delay_s(40.0 / 3.6) - 0.225).abs() < 1e-12);
        assert!((HalfCar::paper().delay_s(80.0 / 3.6) - 0.1125).abs() < 1e-12);
    }

    #[test]
    fn models_declare_their_sizes_and_name_their_channels_once() {
        let sizes = |m: &LinearModel| {
            let ss = StateSpace::from_model(m).unwrap();
            (ss.n_states(), ss.n_inputs(), ss.n_outputs())
        };
        let q = QuarterCar::paper().linear_model();
        let h = HalfCar::paper().linear_model();
        assert_eq!(
            sizes(&q),
            (QuarterCar::STATES, QuarterCar::INPUTS, QuarterCar::OUTPUTS)
        );
        assert_eq!(
            sizes(&h),
            (HalfCar::STATES, HalfCar::INPUTS, HalfCar::OUTPUTS)
        );
        // The time-history columns of docs/ride.md.
        assert_eq!(
            h.input_names()
                .iter()
                .chain(&h.output_names())
                .copied()
                .collect::<Vec<_>>(),
            [
                "road_front_m",
                "road_rear_m",
                "body_accel_m_s2",
                "pitch_accel_rad_s2",
                "travel_front_m",
                "travel_rear_m",
                "tyre_force_front_n",
                "tyre_force_rear_n"
            ]
        );
        assert_eq!(
            q.output_names(),
            ["body_accel_m_s2", "travel_front_m", "tyre_force_front_n"]
        );
        // The rear wheel reads the road a + b = 2.5 m behind the front one:
        // 0.225 s later at 40 km/h.
        assert_eq!(h.wheels[1].behind_front_axle_m, 2.5);
        assert!((h.input_delays_s(40.0 / 3.6)[1] - 0.225).abs() < 1e-15);
    }

    #[test]
    fn validation_names_the_key() {
        let mut h = HalfCar::paper();
        h.rear.spring_rate_n_per_m = -1.0;
        let e = h.validate().unwrap_err();
        assert_eq!(e.key, "rear.spring_rate_n_per_m");
        assert_eq!(e.value, "-1");
        let mut q = QuarterCar::paper();
        q.sprung_mass_kg = 0.0;
        assert_eq!(q.validate().unwrap_err().key, "sprung_mass_kg");
    }
}
