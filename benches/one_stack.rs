//! One stack: the per-point cost (operating point + Jacobian + eigenvalues)
//! of the single inverter through the single-device system against the
//! same scenario as its one-device network (`NetworkSpec::from_single`),
//! per paper mode, and a 100-point Zg sweep of each (the network one over
//! `lines.line.Zg`, the scenario re-resolved at every point as
//! `hvc sweep --param` does). Issue 18's rule: the single-device point must
//! stay within 10 % of its time before the one-stack change.
//!
//! criterion is native-only; on wasm32 this bench is an empty program.

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use criterion::{black_box, criterion_group, Criterion};
    use hvc::analysis::eigen::eigenvalues;
    use hvc::analysis::modal::closed_loop_eigenvalues;
    use hvc::analysis::modal::linearise;
    use hvc::analysis::network::modal::{network_eigenvalues, PathModel};
    use hvc::analysis::sweep::{grid, sweep, sweep_model};
    use hvc::model::network::{NetworkParams, NetworkSpec};
    use hvc::model::presets::{paper_sweep, preset};
    use hvc::model::{Mode, Params};

    fn bench(c: &mut Criterion) {
        for (name, mode) in Mode::PAPER {
            let sc = preset("paper-demo", mode).unwrap();
            let params = Params::from_scenario(&sc).unwrap();
            let spec = NetworkSpec::from_single(&sc);
            let np = NetworkParams::from_spec(&spec).unwrap();
            c.bench_function(&format!("one_stack/single_point/{name}"), |b| {
                b.iter(|| closed_loop_eigenvalues(black_box(&params)))
            });
            c.bench_function(&format!("one_stack/network1_point/{name}"), |b| {
                b.iter(|| eigenvalues(&linearise(black_box(&np)).unwrap().a_pu))
            });
            c.bench_function(&format!("one_stack/network1_point_from_spec/{name}"), |b| {
                b.iter(|| network_eigenvalues(black_box(&spec)))
            });
            let (from, to) = paper_sweep(mode);
            let zgs = grid(from, to, 100);
            c.bench_function(&format!("one_stack/single_sweep100/{name}"), |b| {
                b.iter(|| sweep(black_box(&params), black_box(&zgs)))
            });
            let model = PathModel { spec: &spec, path: "lines.line.Zg" };
            c.bench_function(&format!("one_stack/network1_sweep100/{name}"), |b| {
                b.iter(|| sweep_model(black_box(&model), black_box(&zgs)))
            });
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
