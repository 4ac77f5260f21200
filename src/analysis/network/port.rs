//! A network cut at one bus: the device there (one of the paper's
//! inverters: current input, voltage output, its port impedance `Z_dev`,
//! MODEL.md section 7; or a SimplusGT machine: voltage input, current
//! output, its admittance alone, MODEL.md section 13) and the rest of
//! the system seen from that bus (voltage input, current output: `Y_rest`,
//! with every other device, line and floating bus inside). Both come by
//! complex step from the one network state equation.
//!
//! The closed loop at the bus is the feedback of the two: `v = -Z_dev i`,
//! `i = Y_rest v`, and the Schur complement gives
//! `det(sI - A) = det(sI - A_dev) det(sI - A_rest) det(I + Z_dev Y_rest)`.
//! So the GNC at a bus counts `det(I + L)` with `L = Z_dev Y_rest` and
//! `P` = RHP eigenvalues of `A_dev` and of `A_rest`; for the single-device
//! network `Y_rest = Zg^-1` and this is the device-and-line check of
//! `analysis::gnc`.

use crate::analysis::admittance::{complex_vector, rotation, s_of, AdmittanceError};
use crate::analysis::eigen::eigenvalues;
use crate::analysis::gnc::{gnc_count, GncError, GncResult};
use crate::analysis::modal::Linearisation;
use crate::analysis::network::bus_admittance::{machine_alone, BusAdmittance};
use crate::analysis::port::{det2, PortDevice, PortError, PortModel, Workspace};
use crate::model::network::{BusKind, NetworkSystem};
use crate::model::Scalar;
use nalgebra::Matrix2;
use num_complex::Complex64;

/// The rest of a network seen from bus `bus`: every state but those of
/// what sits at the bus (its device; or its own voltage if floating, and
/// then the machine there too), the bus voltage imposed as input.
pub struct RestOfNetwork<'a> {
    pub sys: &'a NetworkSystem,
    pub bus: usize,
    /// Full state at the operating point (the cut-out states stay there).
    pub x0: &'a [f64],
    /// Indices of the rest's states in the full state vector.
    pub keep: Vec<usize>,
}

impl<'a> RestOfNetwork<'a> {
    /// The rest seen from `bus` at the equilibrium `x0`.
    pub fn new(sys: &'a NetworkSystem, bus: usize, x0: &'a [f64]) -> RestOfNetwork<'a> {
        let cut: Vec<usize> = match sys.buses[bus].kind {
            BusKind::Device(k) => {
                let d = &sys.devices[k];
                (d.offset..d.offset + d.n).collect()
            }
            BusKind::Floating => sys.buses[bus].offset.map(|o| vec![o, o + 1]).unwrap_or_default(),
            BusKind::Grid => vec![],
        };
        // A machine at the bus is the device side: its states leave the
        // rest too (fed the imposed voltage they were unobservable from the
        // port, but their poles would count as the rest's).
        let machine: Vec<usize> = match sys.buses[bus].machine {
            Some(k) => {
                let mc = &sys.machines[k];
                (mc.offset..mc.offset + mc.n).collect()
            }
            None => vec![],
        };
        let cut: Vec<usize> = cut.into_iter().chain(machine).collect();
        let keep = (0..sys.n).filter(|i| !cut.contains(i)).collect();
        RestOfNetwork { sys, bus, x0, keep }
    }

    fn full<T: Scalar>(&self, x: &[T]) -> Vec<T> {
        let mut xf: Vec<T> = self.x0.iter().map(|&v| T::cst(v)).collect();
        for (j, &i) in self.keep.iter().enumerate() {
            xf[i] = x[j];
        }
        xf
    }

    /// The shunt conductance of the cut bus, S (the feed-through of `Y_rest`).
    pub fn shunt_g(&self) -> f64 {
        self.sys.buses[self.bus].g
    }
}

/// In [`PortDevice`] terms the rest's "current" input is the bus voltage
/// and its "voltage" output the current the lines draw from the bus (the
/// shunt `G` is the feed-through, added outside); so the port model's
/// `impedance` is `-Y_rest` without `G`.
impl PortDevice for RestOfNetwork<'_> {
    fn port_dim(&self) -> usize {
        self.keep.len()
    }
    fn port_rhs<T: Scalar>(&self, x: &[T], v: [T; 2], dx: &mut [T]) {
        let xf = self.full(x);
        let mut df = vec![T::cst(0.0); self.sys.n];
        self.sys.rhs_with(&xf, &mut df, Some((self.bus, v)));
        for (j, &i) in self.keep.iter().enumerate() {
            dx[j] = df[i];
        }
    }
    fn port_voltage<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        let xf = self.full(x);
        let mut i = [T::cst(0.0), T::cst(0.0)];
        for l in self.sys.lines.iter().filter(|l| l.active) {
            // The from end of a line with ratio T sends i / T (MODEL.md
            // section 13); T = 1 gives 1 exactly.
            let sign = if l.from == self.bus {
                1.0 / l.t
            } else if l.to == self.bus {
                -1.0
            } else {
                continue;
            };
            i = [i[0] + xf[l.offset] * sign, i[1] + xf[l.offset + 1] * sign];
        }
        i
    }
    fn state_scales(&self) -> Vec<f64> {
        self.keep.iter().map(|&i| self.sys.scales[i]).collect()
    }
}

/// A network cut at a bus, linearised, ready for frequency evaluation.
#[derive(Clone, Debug)]
pub struct BusCut {
    /// Bus index and name.
    pub bus: usize,
    pub name: String,
    /// Angle of the steady-state bus voltage against the grid frame, rad
    /// (admittances are reported in this voltage's frame).
    pub angle: f64,
    /// The paper's inverter at the bus (port impedance, grid frame), if
    /// there is one.
    pub device: Option<PortModel>,
    /// The SimplusGT machine at the bus alone, its bus voltage as input
    /// (pu of the system base, global frame), if there is one.
    pub machine: Option<BusAdmittance>,
    /// The rest seen from the bus (`-Y_rest` without the shunt G).
    pub rest: PortModel,
    /// The bus's shunt conductance, S.
    pub g: f64,
    /// The bus's shunt capacitance, F (0 without one); its voltage states
    /// are cut out, so `Y_rest` does not hold it: see [`BusCut::y_shunt_c`].
    pub c: f64,
    /// The global frame's speed, rad/s.
    pub w0: f64,
    /// System impedance base, ohm (for pu).
    pub zbase: f64,
}

/// Cuts a linearised network at bus `name`.
pub fn cut_at_bus(lin: &Linearisation<NetworkSystem>, name: &str) -> Result<BusCut, AdmittanceError> {
    let sys = &lin.system;
    let bus = sys.bus_index(name).ok_or_else(|| AdmittanceError::BadGrid {
        reason: format!(
            "unknown bus \"{name}\" (buses: {})",
            sys.buses.iter().map(|b| b.name.as_str()).collect::<Vec<_>>().join(", ")
        ),
    })?;
    if sys.buses[bus].kind == BusKind::Grid {
        return Err(AdmittanceError::BadGrid {
            reason: format!("\"{name}\" is the infinite bus: nothing to see there"),
        });
    }
    let v = sys.bus_voltages(&lin.x0)[bus];
    let device = match sys.buses[bus].kind {
        BusKind::Device(k) => {
            let xd = sys.device_states(&lin.x0).0.swap_remove(k);
            let d = &sys.devices[k];
            Some(PortModel::from_device(&d.sys, &xd[..d.n], [xd[d.n], xd[d.n + 1]])?)
        }
        _ => None,
    };
    let machine = match sys.buses[bus].machine {
        Some(k) => {
            let mc = &sys.machines[k];
            let vdq = sys.base.vdq;
            Some(machine_alone(&mc.m, &lin.x0[mc.offset..mc.offset + mc.n], [v[0] / vdq, v[1] / vdq])?)
        }
        None => None,
    };
    let rest = RestOfNetwork::new(sys, bus, &lin.x0);
    let x_rest: Vec<f64> = rest.keep.iter().map(|&i| lin.x0[i]).collect();
    let g = rest.shunt_g();
    let rest_model = PortModel::from_device(&rest, &x_rest, v)?;
    let c = if sys.buses[bus].offset.is_some() { sys.buses[bus].c } else { 0.0 };
    Ok(BusCut {
        bus,
        name: name.into(),
        angle: v[1].atan2(v[0]),
        device,
        machine,
        rest: rest_model,
        g,
        c,
        w0: sys.base.w0,
        zbase: sys.base.zbase,
    })
}

/// One frequency of the two admittances at a bus, in the bus-voltage
/// frame, S.
#[derive(Clone, Debug, PartialEq)]
pub struct BusAdmittancePoint {
    /// dq-frame Hz.
    pub f_hz: f64,
    /// The device at the bus, the paper's inverter or a machine alone
    /// (load convention: current into the device).
    pub y_device: Option<Matrix2<Complex64>>,
    /// The rest of the system seen from the bus (current into the rest).
    pub y_rest: Matrix2<Complex64>,
    /// Complex-vector forms `(Y+, Y-)`.
    pub device_pm: Option<(Complex64, Complex64)>,
    pub rest_pm: (Complex64, Complex64),
}

impl BusCut {
    /// `Y_rest(s)` in the grid frame, S.
    pub fn y_rest_grid(&self, s: Complex64, ws: &mut Workspace) -> Result<Matrix2<Complex64>, PortError> {
        let m = self.rest.impedance(s, ws)?;
        let g = Complex64::new(self.g, 0.0);
        Ok(Matrix2::new(g - m[(0, 0)], -m[(0, 1)], -m[(1, 0)], g - m[(1, 1)]))
    }

    /// The bus's own shunt capacitor, `(s C) I + w0 C J`, S (any frame:
    /// it commutes with rotations).
    pub fn y_shunt_c(&self, s: Complex64) -> Matrix2<Complex64> {
        let (cs, cw) = (s * self.c, Complex64::new(self.w0 * self.c, 0.0));
        Matrix2::new(cs, -cw, cw, cs)
    }

    /// Both admittances at dq frequency `f_hz`, bus-voltage frame.
    pub fn point(&self, f_hz: f64, ws: &mut Workspace) -> Result<BusAdmittancePoint, AdmittanceError> {
        let s = s_of(f_hz)?;
        let r = rotation(self.angle);
        let y_rest = r.transpose() * self.y_rest_grid(s, ws)? * r;
        let y_device = match (&self.device, &self.machine) {
            (Some(d), _) => Some(r.transpose() * d.admittance(s, ws)? * r),
            (None, Some(m)) => Some(r.transpose() * m.y_global(s, ws)? * r / Complex64::new(self.zbase, 0.0)),
            (None, None) => None,
        };
        Ok(BusAdmittancePoint {
            f_hz,
            device_pm: y_device.as_ref().map(complex_vector),
            y_device,
            rest_pm: complex_vector(&y_rest),
            y_rest,
        })
    }

    /// The curve over `freqs` (dq-frame Hz).
    pub fn curve(&self, freqs: &[f64]) -> Result<Vec<BusAdmittancePoint>, AdmittanceError> {
        let mut ws = Workspace::default();
        freqs.iter().map(|&f| self.point(f, &mut ws)).collect()
    }

    /// The GNC verdict at this bus: `L = Z_dev Y_rest`, `P` from both
    /// open-loop state matrices. Needs one of the paper's inverters at the
    /// bus.
    pub fn gnc(&self, n_points: usize) -> Result<GncResult, GncError> {
        let dev = self.device.as_ref().ok_or_else(|| GncError::Inconclusive {
            s: [0.0, 0.0],
            reason: match self.machine {
                Some(_) => format!(
                    "bus {} holds a SimplusGT machine: the GNC at a bus needs one of the paper's inverters there (for a machine see hvc admittance --bus {} --closed-loop)",
                    self.name, self.name
                ),
                None => format!("bus {} has no device: the GNC at a bus needs one", self.name),
            },
        })?;
        let mut poles = eigenvalues(&dev.a_scaled).map_err(|e| GncError::Eigen(e.to_string()))?;
        poles.extend(eigenvalues(&self.rest.a_scaled).map_err(|e| GncError::Eigen(e.to_string()))?);
        let mut ws = Workspace::default();
        gnc_count(&poles, n_points, |s| {
            let z = dev.impedance(s, &mut ws).ok()?;
            let y = self.y_rest_grid(s, &mut ws).ok()?;
            let l = z * y;
            let f = det2(&(Matrix2::identity() + l));
            (f.re.is_finite() && f.im.is_finite()).then_some((l, f))
        })
    }
}
