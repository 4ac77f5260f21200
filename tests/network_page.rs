//! The network page's editing model end to end: from the empty network,
//! edits alone build the GFL + GFM feeder of `net-feeder`; a bisection over
//! the GFM unit's rating, each value applied as an edit, finds the rating
//! at which the GFL plant becomes stable, the preset's 0.844 kVA.
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::network::network_eigenvalues;
use hvc::model::network::presets::network_preset;
use hvc::model::scenario::OpSpec;
use hvc::model::Mode;
use hvc::page::network::editor::{Edit, NetworkEditor, NewDevice, NewLine};

fn line(name: &str, from: &str, to: &str, zg: f64, rg: f64) -> NewLine {
    NewLine { name: name.into(), from: from.into(), to: to.into(), zg, rg }
}

fn max_re(ed: &NetworkEditor) -> f64 {
    network_eigenvalues(ed.spec()).unwrap().iter().map(|l| l.re).fold(f64::NEG_INFINITY, f64::max)
}

#[test]
fn the_feeder_built_by_edits_finds_the_gfm_rating_that_stabilises_the_gfl_plant() {
    let mut ed = NetworkEditor::empty();
    assert!(ed.operating_point().is_none());
    let steps = [
        Edit::AddBus { name: "B0".into(), c: 1e-5, g: 0.0, connect: Some(line("Lfeed", "B0", "grid", 0.7, 0.33)) },
        Edit::AddDevice(NewDevice {
            name: "gfl".into(),
            bus: "B1".into(),
            mode: Mode::GFL,
            s: 1500.0,
            s_ref: None,
            op: OpSpec::PQ { p: 0.5, q: 0.0 },
            preset: "paper-demo".into(),
            connect: Some(line("L1", "B1", "B0", 0.05, 0.05)),
            machine: None,
        }),
    ];
    for e in &steps {
        ed.apply(e).unwrap_or_else(|x| panic!("{e:?}: {x}"));
    }
    // The GFL plant alone is unstable (+54 1/s).
    let alone = max_re(&ed);
    assert!((alone - 53.9).abs() < 0.5, "{alone}");
    ed.apply(&Edit::AddDevice(NewDevice {
        name: "gfm".into(),
        bus: "B2".into(),
        mode: Mode::GFM,
        s: 1000.0,
        s_ref: None,
        op: OpSpec::PQ { p: 0.0, q: 0.0 },
        preset: "paper-demo".into(),
        connect: Some(line("L2", "B2", "B0", 0.05, 0.05)),
        machine: None,
    }))
    .unwrap();
    // The same network as the preset: the same spectrum.
    let mut a = network_eigenvalues(ed.spec()).unwrap();
    let mut b = network_eigenvalues(&network_preset("net-feeder").unwrap()).unwrap();
    assert_eq!(a.len(), b.len());
    for v in [&mut a, &mut b] {
        v.sort_by(|x, y| x.re.total_cmp(&y.re).then(x.im.total_cmp(&y.im)));
    }
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).norm() <= 1e-7 * (1.0 + y.norm()), "{x} vs {y}");
    }
    assert!(max_re(&ed) < 0.0, "1 kVA stabilises it");
    // Bisection over the rating, each value an edit typed into the box.
    let (mut lo, mut hi) = (200.0, 3000.0);
    let stable_at = |ed: &mut NetworkEditor, s: f64| {
        ed.apply(&Edit::SetText { path: "devices.gfm.S".into(), text: format!("{s}") }).unwrap();
        max_re(ed) < 0.0
    };
    assert!(!stable_at(&mut ed, lo) && stable_at(&mut ed, hi));
    while hi - lo > 0.05 {
        let mid = 0.5 * (lo + hi);
        if stable_at(&mut ed, mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let s = 0.5 * (lo + hi);
    assert!((s - 844.4).abs() < 1.0, "boundary at {s} VA");
}

mod url_round_trip {
    use hvc::model::network::presets::{network_preset, NETWORK_PRESETS};
    use hvc::page::network::url::{base64url_decode, decode, encode, NetUrlState, NetUrlView};
    use hvc::plot::diagram::DiagramHit;
    use proptest::prelude::*;

    prop_compose! {
        fn state()(
            preset in 0usize..3,
            sets in prop::collection::vec((0usize..1000, 0.5f64..2.0), 0..4),
            toggles in prop::collection::vec(0usize..100, 0..2),
            drop_last_device in any::<bool>(),
            locus in prop::option::of((0usize..1000, -3.0f64..3.0, -3.0f64..3.0)),
            sel in 0usize..5,
        ) -> Option<NetUrlState> {
            let mut spec = network_preset(NETWORK_PRESETS[preset].name).unwrap();
            let paths = spec.param_paths();
            for (i, f) in sets {
                let p = &paths[i % paths.len()];
                let v = spec.get_param(p).unwrap();
                let v = if v == 0.0 { f - 1.0 } else { v * f };
                if spec.set_param(p, v).is_err() {
                    return None;
                }
            }
            for t in toggles {
                let k = t % spec.devices.len();
                spec.devices[k].in_service = !spec.devices[k].in_service;
            }
            if drop_last_device && spec.devices.len() > 1 {
                spec.devices.pop();
            }
            if spec.validate().is_err() {
                return None;
            }
            let paths = spec.param_paths();
            let view = NetUrlView {
                locus: locus.map(|(i, a, b)| (paths[i % paths.len()].clone(), a, b)),
                bus: Some(spec.devices[0].bus.clone()),
                selected: match sel {
                    0 => None,
                    1 => Some(DiagramHit::Grid),
                    2 => Some(DiagramHit::Device(spec.devices[0].name.clone())),
                    3 => Some(DiagramHit::Line(spec.lines[0].name.clone())),
                    _ => Some(DiagramHit::Bus(spec.devices[0].bus.clone())),
                },
            };
            Some(NetUrlState { spec, view })
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

        #[test]
        fn a_link_reopens_the_same_view(s in state()) {
            if let Some(s) = s {
                let q = encode(&s);
                prop_assert!(q.len() < 4000, "{} chars", q.len());
                prop_assert_eq!(decode(&q).unwrap(), s);
            }
        }

        #[test]
        fn garbage_never_panics(q in "[a-z=&%:,.0-9A-Z_+-]{0,80}", b in prop::collection::vec(any::<u8>(), 0..60)) {
            let _ = decode(&q);
            let _ = decode(&format!("net=net-feeder&{q}"));
            let text = String::from_utf8_lossy(&b).to_string();
            let _ = base64url_decode(&text);
            let _ = decode(&format!("spec={}", hvc::page::network::url::base64url_encode(&b)));
        }
    }
}
