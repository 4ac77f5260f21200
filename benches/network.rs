//! Network speed: one sweep point (power flow, Jacobian, eigenvalues) of
//! the four-device ring (GFL, GFM, HYB_DROOP, HYB_PLL: the `net-ring`
//! preset with its fourth unit in service, 68 states), its parts, and a
//! 100-point sweep over the feed reactance with branch tracking; plus the
//! eigen solve alone on the one-, two- and four-device networks, for the
//! cost against `10 n^3`; and the modal reading with participation factors
//! (`modes`) of the four-device ring and of `net-ring` as shipped.
//!
//! criterion is native-only; on wasm32 this bench is an empty program.

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use criterion::{black_box, criterion_group, Criterion};
    use hvc::analysis::eigen::eigenvalues;
    use hvc::analysis::linearise::jacobian;
    use hvc::analysis::modal::modes;
    use hvc::analysis::network::modal::{linearise_network, network_eigenvalues, PathModel};
    use hvc::analysis::sweep::{grid, sweep_model};
    use hvc::model::network::init::solve_network;
    use hvc::model::network::powerflow::power_flow;
    use hvc::model::network::presets::network_preset;
    use hvc::model::network::{NetworkParams, NetworkSpec};

    /// The bench network: `net-ring` with all four units in service.
    pub fn ring4() -> NetworkSpec {
        let mut spec = network_preset("net-ring").unwrap();
        for d in &mut spec.devices {
            d.in_service = true;
        }
        spec
    }

    fn bench(c: &mut Criterion) {
        let spec = ring4();
        let np = NetworkParams::from_spec(&spec).unwrap();
        let lin = linearise_network(&spec).unwrap();
        assert_eq!(lin.system.n, 68);
        c.bench_function("network4/point", |b| b.iter(|| network_eigenvalues(black_box(&spec))));
        c.bench_function("network4/resolve", |b| b.iter(|| NetworkParams::from_spec(black_box(&spec))));
        c.bench_function("network4/power_flow", |b| b.iter(|| power_flow(black_box(&np))));
        let (sys, x0, _) = solve_network(&np).unwrap();
        c.bench_function("network4/jacobian", |b| b.iter(|| jacobian(black_box(&sys), black_box(&x0))));
        c.bench_function("network4/eigenvalues_only", |b| b.iter(|| eigenvalues(black_box(&lin.a_pu))));
        let n = lin.system.n;
        c.bench_function("network4/balance_hessenberg_only", |b| {
            b.iter(|| {
                let mut buf = lin.a_pu.as_slice().to_vec();
                hvc::analysis::eigen::balance(&mut buf, n);
                hvc::analysis::hqr::hessenberg(&mut buf, n);
                buf
            })
        });
        // The modal reading (participation of every mode with Im >= 0) of
        // the 68-state ring and of the `net-ring` preset as shipped.
        let eigs = eigenvalues(&lin.a_pu).unwrap();
        c.bench_function("network4/modes", |b| b.iter(|| modes(black_box(&lin), black_box(&eigs))));
        let ring = linearise_network(&network_preset("net-ring").unwrap()).unwrap();
        let ring_eigs = eigenvalues(&ring.a_pu).unwrap();
        c.bench_function(&format!("net-ring/modes/n{}", ring.system.n), |b| {
            b.iter(|| modes(black_box(&ring), black_box(&ring_eigs)))
        });
        let m = PathModel { spec: &spec, path: "lines.Lfeed.Zg" };
        let zs = grid(0.1, 0.6, 100);
        c.bench_function("network4/sweep100", |b| b.iter(|| sweep_model(black_box(&m), black_box(&zs))));
        let single =
            NetworkSpec::from_single(&hvc::model::presets::preset("paper-demo", hvc::model::Mode::GFL).unwrap());
        let xa = hvc::analysis::map::MapAxis { path: "lines.line.Zg".into(), values: grid(0.2, 0.9, 100) };
        let ya = hvc::analysis::map::MapAxis { path: "devices.inv.ctrl.kp_pll".into(), values: grid(0.1, 1.0, 100) };
        let mut g = c.benchmark_group("map");
        g.sample_size(10);
        g.bench_function("100x100/GFL", |b| {
            b.iter(|| hvc::analysis::map::stability_map(black_box(&single), xa.clone(), ya.clone()))
        });
        g.finish();
        for name in ["net-single", "net-feeder"] {
            let l = linearise_network(&network_preset(name).unwrap()).unwrap();
            let n = l.system.n;
            c.bench_function(&format!("eigenvalues_only/{name}/n{n}"), |b| b.iter(|| eigenvalues(black_box(&l.a_pu))));
        }
    }

    criterion_group! {
        name = benches;
        config = Criterion::default().sample_size(20).warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(2));
        targets = bench
    }
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::benches);

#[cfg(target_arch = "wasm32")]
fn main() {}
