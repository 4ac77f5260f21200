//! Named scenarios (MODEL.md section 10) with their per-mode defaults.

use super::error::ModelError;
use super::mode::{Mode, SyncKind};
use super::scenario::{OpSpec, Scenario};

/// A named preset.
#[derive(Clone, Copy, Debug)]
pub struct Preset {
    pub name: &'static str,
    pub description: &'static str,
}

/// Every preset the tool knows.
pub const PRESETS: [Preset; 3] = [
    Preset {
        name: "paper-literal",
        description: "the paper's parameter table read literally (MODEL.md section 9 defaults)",
    },
    Preset {
        name: "paper-demo",
        description: "gains chosen so the paper's phenomena appear: current loop ~530 Hz, voltage loop ~131 Hz, PLL ~27 Hz, 0.96 % P-w droop, 4 % Q-V droop, HYB_PLL virtual resistance 30 ohm",
    },
    Preset {
        name: "hyb-pll-fig2",
        description: "paper-demo with a HYB_PLL setting (MODEL.md section 10) that meets both the stability claim and the Fig. 2 ordering: kpv 0.054 A/V, kiv 38 A/(V s), rv 0.86 ohm, kqp -0.0046 A/W, wpf 390 rad/s on HYB_PLL only; rv and kqp are laws the paper does not have",
    },
];

/// The paper's sweep for a mode, pu: 0.2 -> 0.9 for PLL modes, 0.2 -> 0.14
/// for droop modes.
pub fn paper_sweep(mode: Mode) -> (f64, f64) {
    match mode.sync {
        SyncKind::Pll => (0.2, 0.9),
        SyncKind::Droop => (0.2, 0.14),
    }
}

/// The scenario of preset `name` for `mode`: PLL modes at Zg 0.7 with the
/// step to 0.8, droop modes at Zg 0.15 with the step to 0.14, step at 1 s of
/// a 3 s run.
pub fn preset(name: &str, mode: Mode) -> Result<Scenario, ModelError> {
    let mut sc = Scenario { mode, ..Scenario::default() };
    match name {
        "paper-literal" => {}
        // paper-demo, with HYB_PLL's own voltage PI (the paper gives none for
        // it) and a small rv plus power feedback; the other modes are
        // paper-demo unchanged.
        "hyb-pll-fig2" => {
            let mut sc = preset("paper-demo", mode)?;
            if mode == Mode::HYB_PLL {
                sc.ctrl.kpv = 0.054;
                sc.ctrl.kiv = 38.0;
                sc.ctrl.hpll.rv = 0.86;
                sc.ctrl.hpll.kqp = -0.0046;
                sc.ctrl.hpll.wpf = 390.0;
            }
            return Ok(sc);
        }
        "paper-demo" => {
            let c = &mut sc.ctrl;
            c.kpi = 12.0;
            c.kii = 1278.0;
            c.vff = 1.0;
            c.kpv = 0.02475;
            c.kiv = 25.137;
            c.kp_pll = 0.417;
            c.ki_pll = 144.0;
            c.mp = 0.002013;
            c.wf = 94.289;
            c.nq = 0.005353;
            c.nq_modes = vec!["GFM".into(), "HYB_DROOP".into()];
            c.hpll.rv = 30.0;
            sc.delay.kind = crate::model::options::DelayKind::Pade1;
            sc.delay.td = 7.5e-5;
            sc.op = OpSpec::PQ { p: 0.5, q: 0.0 };
        }
        _ => {
            return Err(ModelError::UnknownChoice {
                key: "preset".into(),
                value: name.into(),
                allowed: PRESETS.iter().map(|p| p.name).collect::<Vec<_>>().join(", "),
            })
        }
    }
    match mode.sync {
        SyncKind::Pll => {
            sc.zg = 0.7;
            sc.step.zg_to = 0.8;
        }
        SyncKind::Droop => {
            sc.zg = 0.15;
            sc.step.zg_to = 0.14;
        }
    }
    sc.step.t = 1.0;
    sc.sim.t = 3.0;
    Ok(sc)
}
