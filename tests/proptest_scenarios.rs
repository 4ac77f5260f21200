//! Random scenarios within the documented ranges never panic: each gives
//! finite eigenvalues or a typed error.
// Native only: the wasm32 build runs the browser tests (web_canvas.rs).
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::modal::closed_loop_eigenvalues;
use hvc::model::options::{DelayKind, DqKind, PiForm, PowerPoint};
use hvc::model::scenario::OpSpec;
use hvc::model::{AxisLoop, Mode, Params, Scenario, SyncKind};
use proptest::prelude::*;

fn mode() -> impl Strategy<Value = Mode> {
    (any::<bool>(), any::<bool>(), any::<bool>()).prop_map(|(s, d, q)| Mode {
        sync: if s { SyncKind::Droop } else { SyncKind::Pll },
        d_loop: if d { AxisLoop::Voltage } else { AxisLoop::Current },
        q_loop: if q { AxisLoop::Voltage } else { AxisLoop::Current },
    })
}

prop_compose! {
    fn scenario()(
        mode in mode(),
        zg in 0.005f64..3.0,
        rg in 0.0f64..5.0,
        kpi in 0.0f64..60.0, kii in 0.0f64..5000.0,
        kpv in 0.0f64..1.0, kiv in 0.0f64..200.0,
        kp_pll in 0.0f64..5.0, ki_pll in 0.0f64..1000.0,
        mp in 0.0f64..0.01, wf in 0.5f64..2000.0,
        delay in 0usize..3, td in 1e-5f64..1e-3,
        vff in 0.0f64..1.0, dec in 0.0f64..1.0,
        nq in 0.0f64..0.02, rv in 0.0f64..50.0, kqp in 0.0f64..0.01, tau in 0.0f64..0.01,
        p in -1.5f64..1.5, q in -1.0f64..1.0, v in 0.5f64..1.5, pv in any::<bool>(),
        dq_amp in any::<bool>(), p_inv in any::<bool>(), series in any::<bool>(),
    ) -> Scenario {
        let mut sc = Scenario { mode, zg, rg, ..Scenario::default() };
        let c = &mut sc.ctrl;
        c.kpi = kpi; c.kii = kii; c.kpv = kpv; c.kiv = kiv; c.kp_pll = kp_pll; c.ki_pll = ki_pll;
        c.mp = mp; c.wf = wf; c.vff = vff; c.dec = dec; c.nq = nq; c.tau_pll = tau;
        c.hpll.rv = rv; c.hpll.kqp = kqp;
        c.nq_modes = vec!["GFM".into(), "HYB_DROOP".into(), "HYB_PLL".into()];
        if dq_amp { c.dq = DqKind::Amp; }
        if p_inv { c.p_meas = PowerPoint::Inverter; }
        if series { c.pi_form = PiForm::Series; }
        sc.delay.kind = [DelayKind::Pade1, DelayKind::Lag1, DelayKind::None][delay];
        sc.delay.td = td;
        sc.op = if pv { OpSpec::PV { p, v } } else { OpSpec::PQ { p, q } };
        sc
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, .. ProptestConfig::default() })]

    #[test]
    fn random_scenarios_give_finite_eigenvalues_or_a_typed_error(sc in scenario()) {
        let params = Params::from_scenario(&sc).expect("generated within documented ranges");
        match closed_loop_eigenvalues(&params) {
            Ok(e) => {
                prop_assert!(!e.is_empty());
                prop_assert!(e.iter().all(|l| l.re.is_finite() && l.im.is_finite()));
            }
            Err(err) => prop_assert!(!err.to_string().is_empty()),
        }
    }

    #[test]
    fn arbitrary_text_never_panics_the_scenario_parser(text in "\\PC{0,80}") {
        let _ = Scenario::from_json(&text);
    }

    #[test]
    fn arbitrary_numbers_in_every_key_never_panic(key in 0usize..8, value in prop_oneof![any::<f64>(), -1e6f64..1e6]) {
        let keys = ["Zg", "Rg", "filter.Lf", "ctrl.kpi", "ctrl.wf", "delay.Td", "op.P", "sim.T"];
        let v = if value.is_finite() { format!("{value:e}") } else { "1e999".into() };
        let text = match keys[key].split_once('.') {
            Some((outer, inner)) => format!("{{\"{outer}\": {{\"{inner}\": {v}}}}}"),
            None => format!("{{\"{}\": {v}}}", keys[key]),
        };
        if let Ok(sc) = Scenario::from_json(&text) {
            let _ = Params::from_scenario(&sc).map(|p| closed_loop_eigenvalues(&p));
        }
    }
}
