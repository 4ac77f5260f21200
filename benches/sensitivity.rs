//! Eigenvalue sensitivities (issue 14): one mode (the least-damped) of the
//! paper-demo GFL unit to all its parameters (25 paths, 4 re-solved
//! operating points each); the bar is 1 ms. Also three modes at once (the
//! re-solves are shared) and one re-solved stencil point both ways: the
//! single-device operating point (every path the scenario has) and the
//! one-device network's (`S`, `grid.V`).
//!
//! criterion is native-only; on wasm32 this bench is an empty program.

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use criterion::{black_box, criterion_group, Criterion};
    use hvc::analysis::network::modal::network_eigenvalues;
    use hvc::analysis::sensitivity::{least_damped, scenario_sensitivities};
    use hvc::model::network::init::solve_network;
    use hvc::model::network::{NetworkParams, NetworkSpec};
    use hvc::model::presets::preset;
    use hvc::model::Mode;

    fn bench(c: &mut Criterion) {
        let sc = preset("paper-demo", Mode::GFL).unwrap();
        let spec = NetworkSpec::from_single(&sc);
        let eigs = network_eigenvalues(&spec).unwrap();
        let one = least_damped(&eigs, 1);
        let three = least_damped(&eigs, 3);
        c.bench_function("sensitivity/GFL/one_mode_all_params", |b| {
            b.iter(|| scenario_sensitivities(black_box(&sc), black_box(&one)).unwrap())
        });
        c.bench_function("sensitivity/GFL/three_modes_all_params", |b| {
            b.iter(|| scenario_sensitivities(black_box(&sc), black_box(&three)).unwrap())
        });
        c.bench_function("sensitivity/GFL/stencil_point_single", |b| {
            b.iter(|| {
                let mut s = black_box(&sc).clone();
                s.ctrl.kpv = 0.025;
                hvc::model::operating_point::solve(&hvc::model::Params::from_scenario(&s).unwrap()).unwrap()
            })
        });
        c.bench_function("sensitivity/GFL/stencil_point_network", |b| {
            b.iter(|| {
                let s = black_box(&spec).with_param("devices.inv.ctrl.kpv", 0.025).unwrap();
                solve_network(&NetworkParams::from_spec(&s).unwrap()).unwrap()
            })
        });
    }

    criterion_group! {
        name = benches;
        config = Criterion::default().sample_size(30).warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(3));
        targets = bench
    }
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::benches);

#[cfg(target_arch = "wasm32")]
fn main() {}
