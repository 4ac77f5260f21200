//! The single-device closed loop: one [`Device`] on its line (`params.line`)
//! to the infinite bus. The device's parts hold the control and the LC
//! filter (`crate::model::device`); this adds the line current. The
//! operating point, the Jacobian, the admittance and the time-domain runs
//! all evaluate this one `f`.

pub use super::device::Setpoints;
use super::device::{Device, DeviceLayout};
use super::params::Params;
use super::plant::line_rhs;
use super::scalar::Scalar;
use super::Dynamics;

/// Where each state sits in `x`: the device's states (MODEL.md section 3),
/// then the line current. The device's named indices (`il`, `vc`, `u`,
/// `gi`, `gv_d`, `gv_q`, `sync`, `w_pll`, `qf`, `pf`, `delta`) are read
/// through to its [`DeviceLayout`] (`Deref`), so they are held once.
#[derive(Clone, Debug, PartialEq)]
pub struct StateLayout {
    /// The device's own layout and part set (the first `ig` states).
    pub device: DeviceLayout,
    /// Line current `i_gD, i_gQ` (A, grid frame); always the last two.
    pub ig: usize,
    /// Total number of states.
    pub n: usize,
    /// State names, in order.
    pub names: Vec<&'static str>,
}

/// A single-device layout is its device's layout extended by the line
/// current: the device's indices read as the system's.
impl std::ops::Deref for StateLayout {
    type Target = DeviceLayout;

    fn deref(&self) -> &DeviceLayout {
        &self.device
    }
}

impl StateLayout {
    /// The layout for a parameter set, in the order of MODEL.md section 3.
    pub fn new(p: &Params) -> StateLayout {
        StateLayout::on_line(DeviceLayout::new(p))
    }

    /// A device's layout with the line current appended.
    pub fn on_line(device: DeviceLayout) -> StateLayout {
        let ig = device.n;
        let mut names = device.names.clone();
        names.extend(["i_gD", "i_gQ"]);
        StateLayout { ig, n: ig + 2, names, device }
    }

    /// Typical magnitude of each state (A, V, rad/s, rad, W), used to scale
    /// the state matrix to per unit before the eigen solve and to judge
    /// residuals: the device's parts' scales, then the line current's.
    pub fn scales(&self, p: &Params) -> Vec<f64> {
        let mut s = self.device.scales(p);
        s.extend([p.base.idq; 2]);
        s
    }
}

/// The closed-loop system: a device (its parameters, part set and frozen
/// setpoints) on the line `params.line`, with the layout of both. The
/// device's pieces sit flat (`params`, `setpoints`, its part set in
/// `layout.device`) rather than as one [`Device`] field, since every
/// analysis reads them as `sys.params`, `sys.setpoints`, `sys.layout`.
#[derive(Clone, Debug, PartialEq)]
pub struct InverterSystem {
    pub params: Params,
    pub layout: StateLayout,
    pub setpoints: Setpoints,
}

impl InverterSystem {
    /// A device on its line (`device.params.line`) to the infinite bus.
    pub fn on_line(device: Device) -> InverterSystem {
        let Device { params, layout, setpoints } = device;
        InverterSystem { params, layout: StateLayout::on_line(layout), setpoints }
    }

    /// The device part (everything but the line): derivatives of
    /// `x[..n-2]`, given the line current `ig` in the grid frame. Also used
    /// for the port admittance, where `ig` is the input.
    #[inline]
    pub fn device_rhs<T: Scalar>(&self, x: &[T], ig: [T; 2], dx: &mut [T]) {
        self.layout.device.parts.rhs(&self.params, &self.setpoints, x, ig, dx);
    }

    /// The PCC voltage in the grid frame `[v_cD, v_cQ]`.
    pub fn pcc_voltage_grid<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        self.layout.device.parts.pcc_voltage_grid(x)
    }

    /// Active and reactive power at the measurement point (W, var in dq
    /// units including `kp`), and the controller frequency (rad/s).
    pub fn power_and_frequency(&self, x: &[f64]) -> (f64, f64, f64) {
        let k = self.layout.ig;
        self.layout.device.parts.power_and_frequency(&self.params, x, [x[k], x[k + 1]])
    }
}

impl Dynamics for InverterSystem {
    fn dim(&self) -> usize {
        self.layout.n
    }

    fn rhs<T: Scalar>(&self, x: &[T], dx: &mut [T]) {
        let k = self.layout.ig;
        let ig = [x[k], x[k + 1]];
        self.device_rhs(x, ig, dx);
        let vc = self.pcc_voltage_grid(x);
        let p = &self.params;
        let d = line_rhs(&p.line, p.base.w0, p.base.vdq, vc, ig);
        dx[k] = d[0];
        dx[k + 1] = d[1];
    }
}
