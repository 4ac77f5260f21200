//! A device made of typed parts (the pattern of PowerSimulationsDynamics.jl):
//! the inverter is an LC filter, a modulation delay, a current loop, a
//! d-axis and a q-axis outer loop and a synchronisation. Each part owns its
//! state names, its scales, its piece of `f` and its initialisation from
//! the steady terminal quantities; the parts talk through one shared
//! [`Signals`] record, which the device fills by calling them in a fixed
//! order ([`InverterParts::rhs`]). The mode (`sync x d loop x q loop`)
//! picks the part set.
//!
//! A device is the states behind one port: it is driven by the current it
//! sends out and shows the PCC voltage (MODEL.md section 3 without the
//! line). The single-device system adds its line
//! ([`crate::model::system::InverterSystem`]); a network places devices at
//! buses ([`crate::model::network::system::NetDevice`]). Another kind of
//! device (a synchronous machine, another converter design, MODEL.md
//! section 13) is another part set behind the same [`Device`] methods.

mod current;
mod d_axis;
mod delay;
mod filter;
mod q_axis;
mod signals;
mod sync;

pub use current::CurrentLoop;
pub use d_axis::DAxis;
pub use delay::Delay;
pub use filter::LcFilter;
pub use q_axis::QAxis;
pub use signals::{Setpoints, Signals, Steady};
pub use sync::{Frequency, Synchronisation};

use signals::Alloc;

use super::params::{Params, PowerPoint};
use super::scalar::Scalar;
use num_complex::Complex64;

/// The inverter's part set, each part holding the indices of its states
/// in the device's state vector.
#[derive(Clone, Debug, PartialEq)]
pub struct InverterParts {
    pub filter: LcFilter,
    pub delay: Delay,
    pub current: CurrentLoop,
    pub d_axis: DAxis,
    pub q_axis: QAxis,
    pub sync: Synchronisation,
}

impl InverterParts {
    /// The parts of a parameter set, their states numbered in the order of
    /// MODEL.md section 3 (which files, the page and the tests read): the
    /// filter, the delay, the current loop, the outer integrators, the
    /// synchronisation's frequency states, the outer loops' power filters,
    /// the angle. That order interleaves the outer loops and the
    /// synchronisation, so each of those allocates in two slots.
    fn new(p: &Params, a: &mut Alloc) -> InverterParts {
        let filter = LcFilter::new(a);
        let delay = Delay::new(p, a);
        let current = CurrentLoop::new(a);
        let gv_d = DAxis::integrator(p, a);
        let gv_q = QAxis::integrator(p, a);
        let frequency = Synchronisation::frequency(p, a);
        let qf = DAxis::droop_filter(p, a);
        let pf = QAxis::power_filter(p, a);
        let delta = Synchronisation::angle(a);
        InverterParts {
            filter,
            delay,
            current,
            d_axis: DAxis { gv: gv_d, qf },
            q_axis: QAxis { gv: gv_q, pf },
            sync: Synchronisation { frequency, delta },
        }
    }

    /// Fills the signals every part reads first: `i_l`, `v_c`, the current
    /// sent out in the controller frame, `w` and the measured powers.
    #[inline]
    fn inputs<T: Scalar>(&self, p: &Params, x: &[T], ig: [T; 2]) -> Signals<T> {
        let mut s = Signals::zero();
        self.filter.outputs(x, &mut s);
        self.sync.outputs(p, x, ig, &mut s);
        let i_m = match p.p_meas {
            PowerPoint::Pcc => s.ig,
            PowerPoint::Inverter => s.il,
        };
        let (vc, kp) = (s.vc, p.base.kp);
        s.p_m = (vc[0] * i_m[0] + vc[1] * i_m[1]) * kp;
        s.q_m = (vc[1] * i_m[0] - vc[0] * i_m[1]) * kp;
        s
    }

    /// The device's `f`: derivatives of its states `x`, given the current
    /// `ig` it sends out (grid frame, A). The parts run in signal order:
    /// the outer loops (current references), the current loop (`v*`), the
    /// delay (`v_i`), the filter, the synchronisation.
    #[inline]
    pub fn rhs<T: Scalar>(&self, p: &Params, sp: &Setpoints, x: &[T], ig: [T; 2], dx: &mut [T]) {
        let mut s = self.inputs(p, x, ig);
        self.d_axis.rhs(p, sp, x, &mut s, dx);
        self.q_axis.rhs(p, sp, x, &mut s, dx);
        self.current.rhs(p, x, &mut s, dx);
        self.delay.rhs(p, x, &mut s, dx);
        self.filter.rhs(p, &s, dx);
        self.sync.rhs(p, sp, x, &s, dx);
    }

    /// Every part's state scales.
    fn scales(&self, p: &Params, s: &mut [f64]) {
        let b = &p.base;
        self.filter.scales(b, s);
        self.delay.scales(b, s);
        self.current.scales(b, s);
        self.d_axis.scales(b, s);
        self.q_axis.scales(b, s);
        self.sync.scales(b, s);
    }

    /// Every part's equilibrium states.
    fn init(&self, p: &Params, sp: &Setpoints, st: &Steady, x: &mut [f64]) {
        self.filter.init(st, x);
        self.delay.init(st, x);
        self.current.init(p, st, x);
        self.d_axis.init(sp, x);
        self.q_axis.init(sp, x);
        self.sync.init(p, st, x);
    }

    /// The PCC voltage in the grid frame `[v_cD, v_cQ]` (V).
    #[inline]
    pub fn pcc_voltage_grid<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        let k = self.filter.vc;
        let (vcd, vcq) = (x[k], x[k + 1]);
        let delta = x[self.sync.delta];
        let (s, c) = (delta.sin(), delta.cos());
        [c * vcd - s * vcq, s * vcd + c * vcq]
    }

    /// Measured active and reactive power (W, var in dq units including
    /// `kp`) and the controller frequency (rad/s), given the current `ig`
    /// sent out (grid frame, A).
    pub fn power_and_frequency(&self, p: &Params, x: &[f64], ig: [f64; 2]) -> (f64, f64, f64) {
        let s = self.inputs(p, x, ig);
        (s.p_m, s.q_m, s.w)
    }
}

/// Where each of a device's states sits: its part set and, derived from
/// it, the index of every named state (`None` for parts the set lacks).
#[derive(Clone, Debug, PartialEq)]
pub struct DeviceLayout {
    /// The parts, holding their own state indices.
    pub parts: InverterParts,
    /// Inverter-side current `i_ld, i_lq` (A, controller frame).
    pub il: usize,
    /// Capacitor (PCC) voltage `v_cd, v_cq` (V, controller frame).
    pub vc: usize,
    /// Delay states `u_d, u_q` (V).
    pub u: Option<usize>,
    /// Current-PI integrators `gi_d, gi_q` (V).
    pub gi: usize,
    /// Voltage-PI integrator of the d axis (A), if voltage controlled.
    pub gv_d: Option<usize>,
    /// Voltage-PI integrator of the q axis (A), if voltage controlled.
    pub gv_q: Option<usize>,
    /// Droop: frequency `w` (rad/s). PLL: integrator `w_i` (rad/s).
    pub sync: usize,
    /// PLL output filter state `w` (rad/s), if `tau_pll > 0`.
    pub w_pll: Option<usize>,
    /// Q-V droop filtered reactive power `qf` (W-like dq units).
    pub qf: Option<usize>,
    /// HYB_PLL filtered active power `pf`.
    pub pf: Option<usize>,
    /// Angle of the controller frame relative to the grid frame (rad).
    pub delta: usize,
    /// Number of device states.
    pub n: usize,
    /// State names, in order.
    pub names: Vec<&'static str>,
}

impl DeviceLayout {
    /// The part set and state numbering for a parameter set (MODEL.md
    /// section 3 without the line current).
    pub fn new(p: &Params) -> DeviceLayout {
        let mut a = Alloc::default();
        let parts = InverterParts::new(p, &mut a);
        DeviceLayout {
            il: parts.filter.il,
            vc: parts.filter.vc,
            u: parts.delay.state(),
            gi: parts.current.gi,
            gv_d: parts.d_axis.gv,
            gv_q: parts.q_axis.gv,
            sync: parts.sync.frequency_state(),
            w_pll: parts.sync.w_pll(),
            qf: parts.d_axis.qf,
            pf: parts.q_axis.pf,
            delta: parts.sync.delta,
            n: a.names.len(),
            names: a.names,
            parts,
        }
    }

    /// Typical magnitude of each state (A, V, rad/s, rad, W), from each
    /// part: used to scale the state matrix to per unit before the eigen
    /// solve and to judge residuals.
    pub fn scales(&self, p: &Params) -> Vec<f64> {
        let mut s = vec![0.0; self.n];
        self.parts.scales(p, &mut s);
        s
    }
}

/// One device: parameters on its own base, its part set, and the
/// references frozen at its operating point. Its states are those of
/// [`DeviceLayout`]; its port input is the current it sends out.
#[derive(Clone, Debug, PartialEq)]
pub struct Device {
    pub params: Params,
    pub layout: DeviceLayout,
    pub setpoints: Setpoints,
}

impl Device {
    /// A device's steady state from its terminal quantities alone: the PCC
    /// voltage `vc` and the current `ig` it sends out (both grid frame, dq
    /// V and A). Frame on `vc` (MODEL.md section 5), references frozen
    /// from these quantities, each part's states at whatever makes its
    /// piece of `f` zero. Returns the device and its states.
    pub fn init(params: &Params, vc: Complex64, ig: Complex64) -> (Device, Vec<f64>) {
        let b = params.base;
        let f = params.filter;
        let w0 = b.w0;
        let j = Complex64::i();
        let il = ig + j * w0 * f.cf * vc;
        let vi = vc + (f.rf + j * w0 * f.lf) * il;
        let delta = vc.arg();
        let rot = Complex64::from_polar(1.0, -delta);
        let st = Steady { vc: vc * rot, il: il * rot, vi: vi * rot, ig: ig * rot, delta };
        let i_m = match params.p_meas {
            PowerPoint::Pcc => st.ig,
            PowerPoint::Inverter => st.il,
        };
        let s_m = st.vc * i_m.conj() * b.kp;
        let setpoints =
            Setpoints { id: st.il.re, iq: st.il.im, vd: st.vc.norm(), pset: s_m.re, qset: s_m.im, id0: st.il.re };
        let layout = DeviceLayout::new(params);
        let mut x = vec![0.0; layout.n];
        layout.parts.init(params, &setpoints, &st, &mut x);
        (Device { params: params.clone(), layout, setpoints }, x)
    }

    /// Derivatives of the device's states `x`, given the current `ig` it
    /// sends out (grid frame, A).
    #[inline]
    pub fn rhs<T: Scalar>(&self, x: &[T], ig: [T; 2], dx: &mut [T]) {
        self.layout.parts.rhs(&self.params, &self.setpoints, x, ig, dx);
    }

    /// The PCC voltage in the grid frame `[v_cD, v_cQ]` (V).
    pub fn pcc_voltage_grid<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        self.layout.parts.pcc_voltage_grid(x)
    }

    /// Measured active and reactive power (W, var in dq units including
    /// `kp`) and the controller frequency (rad/s), at `x`: the device's
    /// states followed by the current it sends out (grid frame, A), as
    /// [`crate::model::network::system::NetworkSystem::device_states`]
    /// gives them.
    pub fn power_and_frequency(&self, x: &[f64]) -> (f64, f64, f64) {
        let n = self.layout.n;
        self.layout.parts.power_and_frequency(&self.params, x, [x[n], x[n + 1]])
    }

    /// Typical magnitude of each state (see [`DeviceLayout::scales`]).
    pub fn scales(&self) -> Vec<f64> {
        self.layout.scales(&self.params)
    }
}
