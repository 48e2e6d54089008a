//! The 7-DOF full car (CONVENTIONS §9): body heave z, pitch theta (+ nose
//! up) and roll phi (+ right side down), and the four wheels' contact
//! points z_FL, z_FR, z_RL, z_RR (+ up), about static equilibrium.
//!
//! Vehicle axes x forward, y left, z up, origin at the CG. The corners sit
//! at FL (a, +t_f/2), FR (a, -t_f/2), RL (-b, +t_r/2), RR (-b, -t_r/2); a
//! body point (x, y) moves up by z + x theta + y phi, so the travels are
//! s = D q with D = [-T_b | I_4], T_b's rows [1, x_i, y_i]. With the wheel
//! rates K_s, the anti-roll bars K_arb (per axle k_arb [[1, -1], [-1, 1]]
//! on the axle's two travels: the energy 1/2 k_arb (s_L - s_R)^2) and the
//! dampers C_s, all per wheel:
//! - M = diag(m_s, I_y, I_x, m_uf, m_uf, m_ur, m_ur),
//! - K = D^T (K_s + K_arb) D + diag(0, 0, 0, k_t, ...), C = D^T C_s D,
//! - the road forces F u with F = [0; diag(k_t)], u the road at the four
//!   contact points (FL, FR, RL, RR).
//!
//! The seat at (x_s, y_s), h above the CG, feels z'' + x_s theta'' + y_s
//! phi'' vertically, -h theta'' fore-aft and -h phi'' laterally
//! (kinematic: no gravity tilt); its rotations are phi'' (rx) and
//! theta'' (ry).

use nalgebra::{Complex, DMatrix};

use crate::field::FieldError;
use crate::kinematics::Axle;

use super::channel::{Corner, WheelQuantity};
use super::modes::NaturalMode;
use super::{positive, AxleParams, Channel, LinearModel, OutputMap, Wheel, GRAVITY_M_S2};

/// One axle of the full car: each of its two wheels' parameters (wheel
/// rates, unsprung mass, tyre), its track and its anti-roll bar.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullAxle {
    /// Per wheel.
    pub wheel: AxleParams,
    /// t: the lateral distance between the axle's two contact points (m).
    pub track_m: f64,
    /// k_arb: the bar as its wheel-rate equivalent (N/m; 0 for none). Its
    /// roll stiffness is k_arb t^2 (N m/rad).
    pub anti_roll_bar_n_per_m: f64,
}

/// The seat surface's point (CONVENTIONS §9), from the CG.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Seat {
    pub forward_of_cg_m: f64,
    pub left_of_centre_m: f64,
    pub height_above_cg_m: f64,
}

/// The full car (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullCar {
    /// m_s: the whole body.
    pub sprung_mass_kg: f64,
    /// I_y.
    pub pitch_inertia_kg_m2: f64,
    /// I_x.
    pub roll_inertia_kg_m2: f64,
    /// a: CG to front axle.
    pub cg_to_front_axle_m: f64,
    /// b: CG to rear axle.
    pub cg_to_rear_axle_m: f64,
    pub front: FullAxle,
    pub rear: FullAxle,
    /// The seat; `None`: at the CG (the run header says so).
    pub seat: Option<Seat>,
}

/// The full car's body outputs, linear and nonlinear: the CG's heave,
/// pitch and roll accelerations, roll (deg), the seat's vertical, fore-aft
/// and lateral accelerations.
pub(super) const BODY_CHANNELS: [Channel; 7] = [
    Channel::BodyAccel,
    Channel::PitchAccel,
    Channel::RollAccel,
    Channel::RollAngle,
    Channel::SeatAccelZ,
    Channel::SeatAccelX,
    Channel::SeatAccelY,
];

/// Coordinate names of the full car, in its order.
const COORDINATES: [&str; 7] = [
    "z_m",
    "theta_rad",
    "phi_rad",
    "z_ufl_m",
    "z_ufr_m",
    "z_url_m",
    "z_urr_m",
];

impl FullCar {
    /// States (7 coordinates and their rates), road inputs (one per wheel)
    /// and outputs of [`FullCar::linear_model`]: the sizes of its stepper.
    pub const STATES: usize = 14;
    pub const INPUTS: usize = 4;
    pub const OUTPUTS: usize = 15;

    /// The car of CHECK-VALUES' full-car section: m_s 1400 kg, I_y 2100,
    /// I_x 500 kg m^2, a 1.1 m, b 1.4 m, tracks 1.5 m; per wheel m_u 40 / 35
    /// kg, wheel rate 24000 / 22000 N/m, damping 1500 / 1400 N s/m, tyre
    /// 200000 N/m; bars 12000 / 4000 N/m; the seat 0.3 m forward, 0.35 m
    /// left, h = 0.
    pub fn check_values_car() -> FullCar {
        let axle = |m_u: f64, k: f64, c: f64, k_arb: f64| FullAxle {
            wheel: AxleParams {
                unsprung_mass_kg: m_u,
                spring_rate_n_per_m: k,
                damping_n_s_per_m: c,
                tyre_rate_n_per_m: 200_000.0,
            },
            track_m: 1.5,
            anti_roll_bar_n_per_m: k_arb,
        };
        FullCar {
            sprung_mass_kg: 1400.0,
            pitch_inertia_kg_m2: 2100.0,
            roll_inertia_kg_m2: 500.0,
            cg_to_front_axle_m: 1.1,
            cg_to_rear_axle_m: 1.4,
            front: axle(40.0, 24_000.0, 1500.0, 12_000.0),
            rear: axle(35.0, 22_000.0, 1400.0, 4_000.0),
            seat: Some(Seat {
                forward_of_cg_m: 0.3,
                left_of_centre_m: 0.35,
                height_above_cg_m: 0.0,
            }),
        }
    }

    /// Wheelbase a + b.
    pub fn wheelbase_m(&self) -> f64 {
        self.cg_to_front_axle_m + self.cg_to_rear_axle_m
    }

    /// The front-to-rear input delay tau = (a + b) / v.
    pub fn delay_s(&self, speed_m_s: f64) -> f64 {
        self.wheelbase_m() / speed_m_s
    }

    /// The seat, the CG when none is given.
    pub fn seat_or_cg(&self) -> Seat {
        self.seat.unwrap_or_default()
    }

    /// The axle of a corner.
    pub fn axle(&self, axle: Axle) -> &FullAxle {
        match axle {
            Axle::Front => &self.front,
            Axle::Rear => &self.rear,
        }
    }

    /// A corner's position (x forward, y left) from the CG (m).
    pub fn corner_position_m(&self, c: Corner) -> (f64, f64) {
        let x = match c.axle {
            Axle::Front => self.cg_to_front_axle_m,
            Axle::Rear => -self.cg_to_rear_axle_m,
        };
        (x, c.side.sign() * 0.5 * self.axle(c.axle).track_m)
    }

    /// The static sprung load W each corner's suspension carries (N), in
    /// [`Corner::ALL`] order: m_s g b / (2 (a+b)) front, m_s g a / (2 (a+b))
    /// rear (the static distribution of m_s g, CONVENTIONS §9).
    pub fn static_sprung_loads_n(&self) -> [f64; 4] {
        let l = self.wheelbase_m();
        let w = self.sprung_mass_kg * GRAVITY_M_S2;
        let front = 0.5 * w * self.cg_to_rear_axle_m / l;
        let rear = 0.5 * w * self.cg_to_front_axle_m / l;
        [front, front, rear, rear]
    }

    /// Static tyre loads (N) per corner: W + m_u g.
    pub fn static_tyre_loads_n(&self) -> [f64; 4] {
        let w = self.static_sprung_loads_n();
        Corner::ALL.map(|c| w[c.index()] + self.axle(c.axle).wheel.unsprung_mass_kg * GRAVITY_M_S2)
    }

    /// Every value positive (bars >= 0, seat finite); keys as within
    /// `[vehicle]` (`front.track_m`).
    pub fn validate(&self) -> Result<(), FieldError> {
        positive("sprung_mass_kg", self.sprung_mass_kg)?;
        positive("pitch_inertia_kg_m2", self.pitch_inertia_kg_m2)?;
        positive("roll_inertia_kg_m2", self.roll_inertia_kg_m2)?;
        positive("cg_to_front_axle_m", self.cg_to_front_axle_m)?;
        positive("cg_to_rear_axle_m", self.cg_to_rear_axle_m)?;
        for (name, a) in [("front", &self.front), ("rear", &self.rear)] {
            a.wheel.validate(&format!("{name}."))?;
            positive(&format!("{name}.track_m"), a.track_m)?;
            let k = a.anti_roll_bar_n_per_m;
            if !(k.is_finite() && (0.0..=super::PARAMETER_RANGE_SI.1).contains(&k)) {
                return Err(FieldError::new(
                    format!("{name}.anti_roll_bar_n_per_m"),
                    k.to_string(),
                    "a finite wheel-rate equivalent >= 0 in N/m (0: no bar)",
                ));
            }
        }
        if let Some(s) = self.seat {
            for (key, v) in [
                ("seat.forward_of_cg_m", s.forward_of_cg_m),
                ("seat.left_of_centre_m", s.left_of_centre_m),
                ("seat.height_above_cg_m", s.height_above_cg_m),
            ] {
                if !(v.is_finite() && v.abs() <= 100.0) {
                    return Err(FieldError::new(
                        key,
                        v.to_string(),
                        "a finite distance in m (|value| <= 100)",
                    ));
                }
            }
        }
        Ok(())
    }

    /// D (4 x 7): the travels s = D q of the corners, FL, FR, RL, RR.
    pub fn travel_map(&self) -> DMatrix<f64> {
        let mut d = DMatrix::zeros(4, 7);
        for c in Corner::ALL {
            let i = c.index();
            let (x, y) = self.corner_position_m(c);
            d[(i, 0)] = -1.0;
            d[(i, 1)] = -x;
            d[(i, 2)] = -y;
            d[(i, 3 + i)] = 1.0;
        }
        d
    }

    /// `M q'' + C q' + K q = F u` (module doc). Outputs: the CG's heave,
    /// pitch and roll accelerations, the roll angle (deg), the seat's
    /// vertical, fore-aft and lateral accelerations, the four travels and
    /// the four dynamic tyre forces k_t (q - z_u) (+ compression).
    pub fn linear_model(&self) -> LinearModel {
        let d = self.travel_map();
        let per_wheel = |f: fn(&FullAxle) -> f64| Corner::ALL.map(|c| f(self.axle(c.axle)));
        let k_s = per_wheel(|a| a.wheel.spring_rate_n_per_m);
        let c_s = per_wheel(|a| a.wheel.damping_n_s_per_m);
        let k_t = per_wheel(|a| a.wheel.tyre_rate_n_per_m);
        let m_u = per_wheel(|a| a.wheel.unsprung_mass_kg);
        let mut suspension_k = DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&k_s));
        for (axle, first) in [(&self.front, 0), (&self.rear, 2)] {
            let k = axle.anti_roll_bar_n_per_m;
            suspension_k[(first, first)] += k;
            suspension_k[(first + 1, first + 1)] += k;
            suspension_k[(first, first + 1)] -= k;
            suspension_k[(first + 1, first)] -= k;
        }
        let suspension_c = DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&c_s));
        // D^T S D, symmetrized (its round-off is not).
        let congruent = |s: &DMatrix<f64>| {
            let m = d.transpose() * s * &d;
            (&m + m.transpose()) * 0.5
        };
        let mut stiffness = congruent(&suspension_k);
        let damping = congruent(&suspension_c);
        let mut forcing = DMatrix::zeros(7, 4);
        for i in 0..4 {
            stiffness[(3 + i, 3 + i)] += k_t[i];
            forcing[(3 + i, i)] = k_t[i];
        }
        let mass = DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&[
            self.sprung_mass_kg,
            self.pitch_inertia_kg_m2,
            self.roll_inertia_kg_m2,
            m_u[0],
            m_u[1],
            m_u[2],
            m_u[3],
        ]));
        let seat = self.seat_or_cg();
        let mut outputs = OutputMap::zeros(Self::OUTPUTS, 7, 4);
        outputs.acceleration[(0, 0)] = 1.0;
        outputs.acceleration[(1, 1)] = 1.0;
        outputs.acceleration[(2, 2)] = 1.0;
        outputs.displacement[(3, 2)] = 180.0 / std::f64::consts::PI;
        outputs.acceleration[(4, 0)] = 1.0;
        outputs.acceleration[(4, 1)] = seat.forward_of_cg_m;
        outputs.acceleration[(4, 2)] = seat.left_of_centre_m;
        outputs.acceleration[(5, 1)] = -seat.height_above_cg_m;
        outputs.acceleration[(6, 2)] = -seat.height_above_cg_m;
        for i in 0..4 {
            for j in 0..7 {
                outputs.displacement[(7 + i, j)] = d[(i, j)];
            }
            outputs.displacement[(11 + i, 3 + i)] = -k_t[i];
            outputs.input[(11 + i, i)] = k_t[i];
        }
        let loads = self.static_tyre_loads_n();
        let wheels: Vec<Wheel> = Corner::ALL
            .iter()
            .map(|&c| Wheel {
                axle: c.axle,
                behind_front_axle_m: match c.axle {
                    Axle::Front => 0.0,
                    Axle::Rear => self.wheelbase_m(),
                },
                static_tyre_load_n: loads[c.index()],
                side: Some(c.side),
                lateral_m: self.corner_position_m(c).1,
            })
            .collect();
        let mut channels = BODY_CHANNELS.to_vec();
        channels.extend(wheels.iter().map(|w| w.channel(WheelQuantity::Travel)));
        channels.extend(wheels.iter().map(|w| w.channel(WheelQuantity::TyreForce)));
        LinearModel {
            coordinate_names: COORDINATES.to_vec(),
            wheels,
            channels,
            mass,
            damping,
            stiffness,
            forcing,
            outputs,
        }
    }
}

/// The two independent inputs of a two-track road (CONVENTIONS §9): the
/// tracks' mean q_avg = (q_L + q_R)/2 (in phase) and half-difference q_hd =
/// (q_L - q_R)/2 (anti-phase), at the front axle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrackInput {
    /// q_L = q_R = 1.
    InPhase,
    /// q_L = +1, q_R = -1.
    AntiPhase,
}

impl TrackInput {
    pub const BOTH: [TrackInput; 2] = [TrackInput::InPhase, TrackInput::AntiPhase];

    /// `in_phase`, `anti_phase`, as column names carry it.
    pub fn name(self) -> &'static str {
        match self {
            TrackInput::InPhase => "in_phase",
            TrackInput::AntiPhase => "anti_phase",
        }
    }

    /// The road phasor under each wheel of `wheels` per unit of this input
    /// at `omega_rad_s`: the side's sign (anti-phase) times exp(-j w tau_i),
    /// tau_i = the wheel's delay `input_delays_s[i]`. A centre-line wheel
    /// (half car) takes the in-phase value.
    pub fn phasors(
        self,
        wheels: &[Wheel],
        input_delays_s: &[f64],
        omega_rad_s: f64,
    ) -> Vec<Complex<f64>> {
        super::frf::delayed_inputs(input_delays_s, omega_rad_s)
            .into_iter()
            .zip(wheels)
            .map(|(p, w)| match (self, w.side) {
                (TrackInput::AntiPhase, Some(side)) => p * side.sign(),
                _ => p,
            })
            .collect()
    }
}

/// The names of the full car's seven undamped modes, from their shapes:
/// a mode is the body's when the body holds most of its kinetic energy
/// (m_i phi_i^2 summed), then `heave`, `pitch` or `roll` by the largest of
/// the three; else the hop of the axle holding most, `in phase` when its
/// two wheels move together, `anti-phase` otherwise.
pub fn mode_name(model: &LinearModel, mode: &NaturalMode) -> &'static str {
    let e: Vec<f64> = (0..7)
        .map(|i| model.mass[(i, i)] * mode.shape[i] * mode.shape[i])
        .collect();
    let body = e[0] + e[1] + e[2];
    let front = e[3] + e[4];
    let rear = e[5] + e[6];
    if body >= front.max(rear) {
        if e[0] >= e[1].max(e[2]) {
            "heave"
        } else if e[1] >= e[2] {
            "pitch"
        } else {
            "roll"
        }
    } else {
        let (l, r) = if front >= rear {
            (mode.shape[3], mode.shape[4])
        } else {
            (mode.shape[5], mode.shape[6])
        };
        let in_phase = l * r >= 0.0;
        match (front >= rear, in_phase) {
            (true, true) => "front hop in phase",
            (true, false) => "front hop anti-phase",
            (false, true) => "rear hop in phase",
            (false, false) => "rear hop anti-phase",
        }
    }
}
