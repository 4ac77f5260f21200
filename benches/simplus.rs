//! SimplusGT's default 4-bus case (`simplus-4bus`, 45 states, no infinite
//! bus): one point as a sweep evaluates it (resolve, power flow, device
//! initialisation, complex-step Jacobian, eigenvalues with the reference
//! mode identified), and its parts. Target: one point <= 0.25 ms natively.
//!
//! criterion is native-only; on wasm32 this bench is an empty program.

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use criterion::{black_box, criterion_group, Criterion};
    use hvc::analysis::eigen::eigenvalues;
    use hvc::analysis::linearise::jacobian;
    use hvc::analysis::modal::{linearise, spectrum};
    use hvc::analysis::network::modal::network_eigenvalues;
    use hvc::model::network::init::solve_network;
    use hvc::model::network::powerflow::power_flow;
    use hvc::model::network::presets::network_preset;
    use hvc::model::network::NetworkParams;

    fn bench(c: &mut Criterion) {
        let spec = network_preset("simplus-4bus").unwrap();
        let np = NetworkParams::from_spec(&spec).unwrap();
        let lin = linearise(&np).unwrap();
        assert_eq!(lin.system.n, 45);
        c.bench_function("simplus4/point", |b| b.iter(|| network_eigenvalues(black_box(&spec))));
        c.bench_function("simplus4/linearise_and_spectrum", |b| {
            b.iter(|| spectrum(&linearise(black_box(&np)).unwrap()))
        });
        c.bench_function("simplus4/power_flow", |b| b.iter(|| power_flow(black_box(&np))));
        let (sys, x0, _) = solve_network(&np).unwrap();
        c.bench_function("simplus4/jacobian", |b| b.iter(|| jacobian(black_box(&sys), black_box(&x0))));
        c.bench_function("simplus4/eigenvalues_only", |b| b.iter(|| eigenvalues(black_box(&lin.a_pu))));
        c.bench_function("simplus4/spectrum", |b| b.iter(|| spectrum(black_box(&lin))));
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
