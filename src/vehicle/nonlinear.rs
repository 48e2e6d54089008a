//! The nonlinear ride model (CONVENTIONS §7): absolute, with gravity,
//! stated about the design position (travel s = 0 on every axle, road
//! q = 0). A design-coupled axle carries its kinematics as a
//! [`CornerTable`](crate::kinematics::CornerTable): coil spring with a free length, damper curve, bump and
//! rebound stops, all along the coil-over axis and projected to the wheel
//! by MR(s); an axle given by wheel rates keeps its linear spring and
//! damper. Every tyre is a unilateral point follower.
//!
//! Coordinates: the body's heave z (and pitch theta for the half car,
//! pitch theta and roll phi for the full car), the wheels' z_u (the
//! contact point's height); the state is the positions, then the
//! velocities. With the wheel's arm x (+a front, -b rear, 0 for the
//! quarter car) and lateral position y (+ left, 0 on the centre line),
//! s = z_u - (z + x theta + y phi) and
//! - m_u z_u'' = F_t - F_w - m_u g,
//! - M z'' = sum F_w - M g, I_y theta'' = sum x F_w, I_x phi'' = sum y F_w,
//!
//! F_w = MR(s) F_axis the suspension's vertical force (on the body, up; on
//! the wheel, down) plus the anti-roll bar's k_arb (s_L - s_R) on the
//! axle's left wheel and minus it on the right (CONVENTIONS §9, the full
//! car: [`AntiRollBar`]), F_t = max(0, F_t0 + k_t (q - z_u)), F_t0 = W +
//! m_u g. A full car's left corner reads the same tables as the right
//! one: the left corner is the mirror image, and its travel, camber and
//! toe keep the wheel's own signs (§9).

use crate::field::FieldError;
use crate::kinematics::Axle;

use super::full_car::Seat;
use super::{Channel, Side, Wheel, WheelQuantity, GRAVITY_M_S2};

pub use super::coil_over_corner::{
    motion_ratio_slope_per_m, table_geometric_stiffness_n_per_m, AxisForces, CoilOverCorner, Stop,
};
pub use super::nonlinear_full::{AntiRollBar, MAX_WHEELS};

/// How an axle's suspension is modelled.
#[derive(Debug, Clone, PartialEq)]
pub enum Suspension {
    /// Linear wheel rates: F_w = W + k s + c s'.
    WheelRates {
        spring_rate_n_per_m: f64,
        damping_n_s_per_m: f64,
    },
    /// A design-coupled coil-over.
    CoilOver(CoilOverCorner),
}

/// One axle of the nonlinear model.
#[derive(Debug, Clone, PartialEq)]
pub struct NonlinearAxle {
    pub axle: Axle,
    pub unsprung_mass_kg: f64,
    pub tyre_rate_n_per_m: f64,
    /// The static sprung load W this axle carries (N).
    pub static_sprung_load_n: f64,
    /// The axle's arm x from the CG (m): +a front, -b rear, 0 quarter car.
    pub arm_m: f64,
    /// How far behind the front axle its wheel meets the road (m).
    pub behind_front_axle_m: f64,
    /// The wheel's lateral position y (m, + left; 0 on the centre line:
    /// the quarter and half car).
    pub lateral_m: f64,
    /// The full car's wheels: the side (`None` on the centre line).
    pub side: Option<Side>,
    pub suspension: Suspension,
}

/// A travel outside a corner's table during a run.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("the {} travel reached {travel_mm:.3} mm, outside the tabulated range {:.3}..{:.3} mm (widen travel_range_mm, add a stop, or soften the road)", wheel_label(*axle, *side), range_mm.0, range_mm.1)]
pub struct OutOfTable {
    pub axle: Axle,
    pub travel_mm: f64,
    pub range_mm: (f64, f64),
    /// The full car's corner side (`None` on the centre line).
    pub side: Option<Side>,
}

/// `front`, `front left`: how a wheel is named in text.
fn wheel_label(axle: Axle, side: Option<Side>) -> &'static str {
    NonlinearAxle::wheel_of(axle, side, 0.0).label()
}

impl NonlinearAxle {
    fn wheel_of(axle: Axle, side: Option<Side>, lateral_m: f64) -> Wheel {
        Wheel {
            axle,
            behind_front_axle_m: 0.0,
            static_tyre_load_n: 0.0,
            side,
            lateral_m,
        }
    }

    /// The channel of quantity `q` at this wheel: its axle's (quarter and
    /// half car) or its corner's (full car).
    pub fn channel(&self, q: WheelQuantity) -> Channel {
        Self::wheel_of(self.axle, self.side, self.lateral_m).channel(q)
    }

    /// How it is named in text: `front`, `front left`.
    pub fn label(&self) -> &'static str {
        wheel_label(self.axle, self.side)
    }

    /// F_t0 = W + m_u g.
    pub fn static_tyre_load_n(&self) -> f64 {
        self.static_sprung_load_n + self.unsprung_mass_kg * GRAVITY_M_S2
    }

    /// The suspension's vertical force F_w (N, on the body, up).
    #[inline]
    pub fn wheel_force_n(&self, s_m: f64, s_rate_m_s: f64) -> Result<f64, OutOfTable> {
        match &self.suspension {
            Suspension::WheelRates {
                spring_rate_n_per_m,
                damping_n_s_per_m,
            } => Ok(self.static_sprung_load_n
                + spring_rate_n_per_m * s_m
                + damping_n_s_per_m * s_rate_m_s),
            Suspension::CoilOver(c) => c
                .forces(s_m, s_rate_m_s)
                .map(|f| f.wheel_n())
                .ok_or_else(|| self.out_of_table(s_m)),
        }
    }

    fn out_of_table(&self, s_m: f64) -> OutOfTable {
        let range_mm = match &self.suspension {
            Suspension::CoilOver(c) => c.table.travel_range_mm(),
            Suspension::WheelRates { .. } => (f64::NEG_INFINITY, f64::INFINITY),
        };
        OutOfTable {
            axle: self.axle,
            travel_mm: 1e3 * s_m,
            range_mm,
            side: self.side,
        }
    }

    /// The tyre load F_t = max(0, F_t0 + k_t (q - z_u)) (N).
    #[inline]
    pub fn tyre_load_n(&self, road_m: f64, z_u_m: f64) -> f64 {
        (self.static_tyre_load_n() + self.tyre_rate_n_per_m * (road_m - z_u_m)).max(0.0)
    }

    /// The coil-over, if design-coupled.
    pub fn coil_over(&self) -> Option<&CoilOverCorner> {
        match &self.suspension {
            Suspension::CoilOver(c) => Some(c),
            Suspension::WheelRates { .. } => None,
        }
    }

    /// The static travel: F_w(s, 0) = W, solved by bisection within the
    /// table (0 for linear wheel rates, which hold W at s = 0).
    fn static_travel_m(&self, key: &str) -> Result<f64, FieldError> {
        let Suspension::CoilOver(c) = &self.suspension else {
            return Ok(0.0);
        };
        let w = self.static_sprung_load_n;
        let g = |s: f64| c.forces(s, 0.0).map(|f| f.wheel_n() - w);
        let (lo_mm, hi_mm) = c.table.travel_range_mm();
        let g0 = g(0.0).unwrap_or(f64::NAN);
        if g0 == 0.0 {
            return Ok(0.0);
        }
        // Walk from 0 in 1 mm steps towards the side the load pushes to.
        let dir = if g0 > 0.0 { -1.0 } else { 1.0 };
        let end = if dir > 0.0 { hi_mm } else { lo_mm } * 1e-3;
        let mut a = 0.0;
        let mut ga = g0;
        let mut b = None;
        let mut s = 0.0;
        while dir * (s - end) < 0.0 {
            s = if dir * (s + dir * 1e-3 - end) > 0.0 {
                end
            } else {
                s + dir * 1e-3
            };
            let gs = g(s).unwrap_or(f64::NAN);
            if gs.is_nan() {
                break;
            }
            if gs.signum() != ga.signum() {
                b = Some((s, gs));
                break;
            }
            a = s;
            ga = gs;
        }
        let Some((mut b, _)) = b else {
            return Err(FieldError::new(
                key,
                format!("{} mm", c.spring_free_length_mm),
                format!(
                    "a free length with which the suspension carries its static load of {w:.1} N within the tabulated travel {lo_mm}..{hi_mm} mm"
                ),
            ));
        };
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            let gm = g(m).unwrap_or(f64::NAN);
            if gm == 0.0 || (b - a).abs() < 1e-15 {
                a = m;
                b = m;
                break;
            }
            if gm.signum() == ga.signum() {
                a = m;
                ga = gm;
            } else {
                b = m;
            }
        }
        let s = 0.5 * (a + b);
        let spring = c.forces(s, 0.0).map(|f| f.spring_n).unwrap_or(f64::NAN);
        if spring < 0.0 {
            return Err(FieldError::new(
                key,
                format!("{} mm", c.spring_free_length_mm),
                format!(
                    "a free length that keeps the spring in compression at rest (it would be in tension, {spring:.1} N, at the static travel {:.3} mm)",
                    1e3 * s
                ),
            ));
        }
        Ok(s)
    }
}

/// The body of the nonlinear model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Body {
    /// The quarter car's corner mass: heave only.
    Quarter { sprung_mass_kg: f64 },
    /// The half car's body: heave and pitch.
    Half {
        sprung_mass_kg: f64,
        pitch_inertia_kg_m2: f64,
    },
    /// The full car's body (CONVENTIONS §9): heave, pitch (+ nose up) and
    /// roll (+ right side down), and the seat its outputs are read at.
    Full {
        sprung_mass_kg: f64,
        pitch_inertia_kg_m2: f64,
        roll_inertia_kg_m2: f64,
        seat: Seat,
    },
}

impl Body {
    /// Body coordinates: 1 (heave), 2 (heave, pitch) or 3 (heave, pitch,
    /// roll).
    pub fn dofs(&self) -> usize {
        match self {
            Body::Quarter { .. } => 1,
            Body::Half { .. } => 2,
            Body::Full { .. } => 3,
        }
    }
    pub fn mass_kg(&self) -> f64 {
        match *self {
            Body::Quarter { sprung_mass_kg }
            | Body::Half { sprung_mass_kg, .. }
            | Body::Full { sprung_mass_kg, .. } => sprung_mass_kg,
        }
    }
    /// I_y (0 for the quarter car).
    fn pitch_inertia_kg_m2(&self) -> f64 {
        match *self {
            Body::Quarter { .. } => 0.0,
            Body::Half {
                pitch_inertia_kg_m2,
                ..
            }
            | Body::Full {
                pitch_inertia_kg_m2,
                ..
            } => pitch_inertia_kg_m2,
        }
    }
}

/// One axle's static equilibrium, as a run prints it before the first step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StaticAxle {
    pub axle: Axle,
    /// From the design position (mm, + bump).
    pub travel_mm: f64,
    /// The spring's force along its axis (coil-over) or the wheel force W (N).
    pub spring_force_n: f64,
    pub tyre_load_n: f64,
}

/// The nonlinear model: a body and its axles (front first), with each
/// axle's static travel solved.
#[derive(Debug, Clone, PartialEq)]
pub struct NonlinearModel {
    pub body: Body,
    pub axles: Vec<NonlinearAxle>,
    static_travel_m: Vec<f64>,
    channels: Vec<Channel>,
    /// The full car's anti-roll bars ([`NonlinearModel::with_anti_roll_bars`]).
    bars: Vec<AntiRollBar>,
}

impl NonlinearModel {
    /// The model, its static equilibrium solved; the error names the axle's
    /// `spring_free_length_mm` key (`front.spring_free_length_mm`) when no
    /// equilibrium exists within the table or the spring would pull.
    pub fn new(body: Body, axles: Vec<NonlinearAxle>) -> Result<NonlinearModel, FieldError> {
        if axles.is_empty() || axles.len() > MAX_WHEELS {
            return Err(FieldError::new(
                "axles",
                axles.len().to_string(),
                format!("1 to {MAX_WHEELS} wheels"),
            ));
        }
        let mut static_travel_m = Vec::new();
        for a in &axles {
            let key = match body {
                Body::Quarter { .. } => "spring_free_length_mm".to_string(),
                Body::Half { .. } | Body::Full { .. } => {
                    format!("{}.spring_free_length_mm", a.axle.name())
                }
            };
            static_travel_m.push(a.static_travel_m(&key)?);
        }
        let mut channels = match body {
            Body::Quarter { .. } => vec![Channel::BodyAccel],
            Body::Half { .. } => vec![Channel::BodyAccel, Channel::PitchAccel],
            Body::Full { .. } => super::full_car::BODY_CHANNELS.to_vec(),
        };
        channels.extend(axles.iter().map(|a| a.channel(WheelQuantity::Travel)));
        channels.extend(axles.iter().map(|a| a.channel(WheelQuantity::TyreForce)));
        for a in axles.iter().filter(|a| a.coil_over().is_some()) {
            channels.extend(WheelQuantity::CORNER.map(|q| a.channel(q)));
        }
        channels.extend(axles.iter().map(|a| a.channel(WheelQuantity::TyreLoad)));
        Ok(NonlinearModel {
            body,
            axles,
            static_travel_m,
            channels,
            bars: Vec::new(),
        })
    }

    /// The model with anti-roll bars (the full car's, CONVENTIONS §9); each
    /// bar's wheels must be two of the model's, on one axle.
    pub fn with_anti_roll_bars(
        mut self,
        bars: Vec<AntiRollBar>,
    ) -> Result<NonlinearModel, FieldError> {
        let wheels: Vec<_> = self.axles.iter().map(|a| (a.axle, a.side)).collect();
        for b in &bars {
            b.check(&wheels)?;
        }
        self.bars = bars;
        Ok(self)
    }

    /// The anti-roll bars.
    pub fn anti_roll_bars(&self) -> &[AntiRollBar] {
        &self.bars
    }

    /// State length: 2 (body dofs + wheels).
    pub fn n_states(&self) -> usize {
        2 * (self.body.dofs() + self.axles.len())
    }

    /// The outputs, in order (the time-history columns after the inputs).
    pub fn channels(&self) -> &[Channel] {
        &self.channels
    }

    /// Each axle's static travel (m).
    pub fn static_travel_m(&self) -> &[f64] {
        &self.static_travel_m
    }

    /// The static equilibrium per axle (travel, spring force, tyre load).
    pub fn static_equilibrium(&self) -> Vec<StaticAxle> {
        self.axles
            .iter()
            .zip(&self.static_travel_m)
            .map(|(a, &s)| StaticAxle {
                axle: a.axle,
                travel_mm: 1e3 * s,
                spring_force_n: match &a.suspension {
                    Suspension::CoilOver(c) => c.forces(s, 0.0).map_or(f64::NAN, |f| f.spring_n),
                    Suspension::WheelRates { .. } => a.static_sprung_load_n,
                },
                tyre_load_n: a.static_tyre_load_n(),
            })
            .collect()
    }

    /// The static state under road heights `road_m` (one per axle): each
    /// tyre at its static load (z_u = q), each axle at its static travel,
    /// at rest.
    pub fn static_state(&self, road_m: &[f64]) -> Vec<f64> {
        let nb = self.body.dofs();
        let n = nb + self.axles.len();
        let mut x = vec![0.0; 2 * n];
        let body_points: Vec<f64> = road_m
            .iter()
            .zip(&self.static_travel_m)
            .map(|(q, s)| q - s)
            .collect();
        for (i, q) in road_m.iter().enumerate() {
            x[nb + i] = *q;
        }
        match self.body {
            Body::Quarter { .. } => x[0] = body_points[0],
            Body::Half { .. } => {
                let (af, ar) = (self.axles[0].arm_m, self.axles[1].arm_m);
                let theta = (body_points[0] - body_points[1]) / (af - ar);
                x[0] = body_points[0] - af * theta;
                x[1] = theta;
            }
            // Four body points need not lie in a plane: the pose that fits
            // them best, then the equilibrium solved from it.
            Body::Full { .. } => {
                let positions: Vec<_> = self.axles.iter().map(|a| (a.arm_m, a.lateral_m)).collect();
                return super::nonlinear_full::static_state(
                    &positions,
                    &self.static_travel_m,
                    road_m,
                    |x, acc| {
                        let mut dx = vec![0.0; x.len()];
                        let ok = self.derivative(x, road_m, &mut dx).is_ok();
                        acc.copy_from_slice(&dx[x.len() / 2..]);
                        ok
                    },
                );
            }
        }
        x
    }

    /// The body point above wheel `a` (its height, or with `velocity` its
    /// rate): z + x theta (+ y phi for the full car).
    #[inline]
    fn body_point(&self, x: &[f64], a: &NonlinearAxle, velocity: bool) -> f64 {
        let off = if velocity { x.len() / 2 } else { 0 };
        match self.body {
            Body::Quarter { .. } => x[off],
            Body::Half { .. } => x[off] + a.arm_m * x[off + 1],
            Body::Full { .. } => (x[off] + a.arm_m * x[off + 1]) + a.lateral_m * x[off + 2],
        }
    }

    /// Each wheel's travel s (m) at state `x`, with the full car's bars:
    /// the input of [`AntiRollBar::forces_n`].
    pub(super) fn travels_m(&self, x: &[f64]) -> [f64; MAX_WHEELS] {
        let nb = self.body.dofs();
        let mut s = [0.0; MAX_WHEELS];
        for (i, a) in self.axles.iter().enumerate() {
            s[i] = x[nb + i] - self.body_point(x, a, false);
        }
        s
    }

    /// x' = f(x, q): `road_m` one height per axle; an error when a travel
    /// leaves its table.
    ///
    /// Inlined into the stepper (its stages pass the state in registers).
    #[inline(always)]
    pub fn derivative(&self, x: &[f64], road_m: &[f64], dx: &mut [f64]) -> Result<(), OutOfTable> {
        // The body's coordinates as a constant: the indices below fold.
        match self.body {
            Body::Quarter { .. } => self.derivative_of::<1>(x, road_m, dx),
            Body::Half { .. } => self.derivative_of::<2>(x, road_m, dx),
            Body::Full { .. } => self.derivative_of::<3>(x, road_m, dx),
        }
    }

    /// [`Self::derivative`] with `NB` body coordinates.
    #[inline(always)]
    fn derivative_of<const NB: usize>(
        &self,
        x: &[f64],
        road_m: &[f64],
        dx: &mut [f64],
    ) -> Result<(), OutOfTable> {
        let nb = NB;
        let n = x.len() / 2;
        // The reciprocals depend on no state: computed beside the forces,
        // they keep the divisions off the chain from state to derivative
        // (RK4's stages run one after another: the latency is the cost).
        let inv_body_mass = 1.0 / self.body.mass_kg();
        let mut force = -self.body.mass_kg() * GRAVITY_M_S2;
        let mut moment = 0.0;
        let mut roll_moment = 0.0;
        // Body heave and pitch (0 for the quarter car), roll (the full
        // car's) and their rates.
        let (z, theta, z_rate, theta_rate) = if NB == 1 {
            (x[0], 0.0, x[n], 0.0)
        } else {
            (x[0], x[1], x[n], x[n + 1])
        };
        let (phi, phi_rate) = if NB == 3 {
            (x[2], x[n + 2])
        } else {
            (0.0, 0.0)
        };
        let mut travel = [0.0; MAX_WHEELS];
        let mut f_w = [0.0; MAX_WHEELS];
        for (i, a) in self.axles.iter().enumerate() {
            let z_u = x[nb + i];
            let v_u = x[n + nb + i];
            // s = z_u - (z + x theta + y phi), grouped for a shorter chain.
            let mut s = (z_u - z) - a.arm_m * theta;
            let mut s_rate = (v_u - z_rate) - a.arm_m * theta_rate;
            if NB == 3 {
                s -= a.lateral_m * phi;
                s_rate -= a.lateral_m * phi_rate;
            }
            travel[i] = s;
            f_w[i] = a.wheel_force_n(s, s_rate)?;
        }
        for b in &self.bars {
            let f = b.force_n(&travel);
            f_w[b.left] += f;
            f_w[b.right] -= f;
        }
        for (i, a) in self.axles.iter().enumerate() {
            let inv_unsprung_mass = 1.0 / a.unsprung_mass_kg;
            let z_u = x[nb + i];
            let f_t = a.tyre_load_n(road_m[i], z_u);
            dx[nb + i] = x[n + nb + i];
            dx[n + nb + i] = (f_t - f_w[i]) * inv_unsprung_mass - GRAVITY_M_S2;
            force += f_w[i];
            moment += a.arm_m * f_w[i];
            if NB == 3 {
                roll_moment += a.lateral_m * f_w[i];
            }
        }
        dx[0] = x[n];
        dx[n] = force * inv_body_mass;
        if NB >= 2 {
            dx[1] = x[n + 1];
            dx[n + 1] = moment * (1.0 / self.body.pitch_inertia_kg_m2());
        }
        if let Body::Full {
            roll_inertia_kg_m2, ..
        } = self.body
        {
            dx[2] = x[n + 2];
            dx[n + 2] = roll_moment * (1.0 / roll_inertia_kg_m2);
        }
        Ok(())
    }

    /// The outputs y at state `x` and road `road_m`, in [`Self::channels`]
    /// order: travel and dynamic tyre force about the static equilibrium
    /// (as the linear model gives them), the corner's alignment, geometry
    /// and axis forces, the absolute tyre loads.
    pub fn outputs(&self, x: &[f64], road_m: &[f64], y: &mut [f64]) -> Result<(), OutOfTable> {
        let nb = self.body.dofs();
        let n = x.len() / 2;
        let mut dx = [0.0; 16];
        self.derivative(x, road_m, &mut dx[..x.len()])?;
        let na = self.axles.len();
        let mut k = 0;
        y[k] = dx[n];
        k += 1;
        if nb == 2 {
            y[k] = dx[n + 1];
            k += 1;
        }
        if let Body::Full { seat, .. } = self.body {
            k += super::nonlinear_full::body_outputs(&seat, x, &dx[..x.len()], &mut y[k..]);
        }
        for (i, a) in self.axles.iter().enumerate() {
            let s = x[nb + i] - self.body_point(x, a, false);
            y[k + i] = s - self.static_travel_m[i];
            y[k + na + i] = a.tyre_load_n(road_m[i], x[nb + i]) - a.static_tyre_load_n();
        }
        k += 2 * na;
        for (i, a) in self.axles.iter().enumerate() {
            let Some(c) = a.coil_over() else { continue };
            let s = x[nb + i] - self.body_point(x, a, false);
            let s_rate = x[n + nb + i] - self.body_point(x, a, true);
            let f = c.forces(s, s_rate).ok_or_else(|| a.out_of_table(s))?;
            let p = c.table.sample(1e3 * s).ok_or_else(|| a.out_of_table(s))?;
            for v in [
                p.camber_deg,
                p.toe_deg,
                p.half_track_change_mm,
                f.motion_ratio,
                f.coilover_length_mm,
                f.spring_n,
                f.damper_n,
                f.bump_stop_n,
                f.rebound_stop_n,
            ] {
                y[k] = v;
                k += 1;
            }
        }
        for (i, a) in self.axles.iter().enumerate() {
            y[k] = a.tyre_load_n(road_m[i], x[nb + i]);
            k += 1;
        }
        Ok(())
    }

    /// The mechanical energy (J) at state `x` on road `road_m`: kinetic,
    /// gravitational, the springs', the stops' and the tyres' (the
    /// conserved quantity of a run without damping on a fixed road).
    pub fn energy_j(&self, x: &[f64], road_m: &[f64]) -> Result<f64, OutOfTable> {
        let nb = self.body.dofs();
        let n = x.len() / 2;
        let mut e =
            0.5 * self.body.mass_kg() * x[n] * x[n] + self.body.mass_kg() * GRAVITY_M_S2 * x[0];
        if nb >= 2 {
            e += 0.5 * self.body.pitch_inertia_kg_m2() * x[n + 1] * x[n + 1];
        }
        if let Body::Full {
            roll_inertia_kg_m2, ..
        } = self.body
        {
            e += 0.5 * roll_inertia_kg_m2 * x[n + 2] * x[n + 2];
        }
        let travel = self.travels_m(x);
        e += self.bars.iter().map(|b| b.energy_j(&travel)).sum::<f64>();
        for (i, a) in self.axles.iter().enumerate() {
            let z_u = x[nb + i];
            let v_u = x[n + nb + i];
            e += 0.5 * a.unsprung_mass_kg * v_u * v_u + a.unsprung_mass_kg * GRAVITY_M_S2 * z_u;
            let s = z_u - self.body_point(x, a, false);
            e += match &a.suspension {
                // dU/ds = F_w = W + k s.
                Suspension::WheelRates {
                    spring_rate_n_per_m,
                    ..
                } => a.static_sprung_load_n * s + 0.5 * spring_rate_n_per_m * s * s,
                Suspension::CoilOver(c) => c.potential_j(s).ok_or_else(|| a.out_of_table(s))?,
            };
            // dU/dd = F_t with d = q - z_u, F_t = max(0, F_t0 + k_t d).
            let (f0, kt) = (a.static_tyre_load_n(), a.tyre_rate_n_per_m);
            let d = (road_m[i] - z_u).max(-f0 / kt);
            e += f0 * d + 0.5 * kt * d * d;
        }
        Ok(e)
    }

    /// The stiffest wheel rate and damping each axle can reach (N/m, N s/m):
    /// for a coil-over (k_coil + the steepest stop slope) MR_max^2 plus the
    /// geometric stiffness, and the steepest damper slope times MR_max^2;
    /// the step rule is checked on a linear model with these.
    pub fn stiffest_rates(&self) -> Vec<(f64, f64)> {
        self.axles
            .iter()
            .map(|a| match &a.suspension {
                Suspension::WheelRates {
                    spring_rate_n_per_m,
                    damping_n_s_per_m,
                } => (*spring_rate_n_per_m, *damping_n_s_per_m),
                Suspension::CoilOver(c) => {
                    let mr = c.table.max_abs_motion_ratio();
                    let stop = [&c.bump_stop, &c.rebound_stop]
                        .into_iter()
                        .flatten()
                        .map(|s| 1e3 * s.curve.max_slope())
                        .fold(0.0, f64::max);
                    let geometric =
                        table_geometric_stiffness_n_per_m(&c.table, a.static_sprung_load_n)
                            .unwrap_or(0.0)
                            .abs();
                    (
                        (c.coil_spring_rate_n_per_m + stop) * mr * mr + geometric,
                        c.damper.max_slope() * mr * mr,
                    )
                }
            })
            .collect()
    }
}
