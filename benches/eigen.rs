//! One eigen analysis per mode and a 400-point Zg sweep per mode
//! (operating point + Jacobian + eigenvalues at every point).
//!
//! criterion is native-only; on wasm32 this bench is an empty program, so
//! that `cargo clippy --all-targets` covers both targets.

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use criterion::{black_box, criterion_group, Criterion};
    use hvc::analysis::eigen::eigenvalues;
    use hvc::analysis::linearise::jacobian;
    use hvc::analysis::modal::{closed_loop_eigenvalues, linearise};
    use hvc::analysis::sweep::{grid, sweep};
    use hvc::model::operating_point::solve;
    use hvc::model::presets::{paper_sweep, preset};
    use hvc::model::{Mode, Params};

    fn bench(c: &mut Criterion) {
        for (name, mode) in Mode::PAPER {
            let params = Params::from_scenario(&preset("paper-demo", mode).unwrap()).unwrap();
            c.bench_function(&format!("point/{name}"), |b| b.iter(|| closed_loop_eigenvalues(black_box(&params))));
            let lin = linearise(&params).unwrap();
            c.bench_function(&format!("eigenvalues_only/{name}"), |b| b.iter(|| eigenvalues(black_box(&lin.a_pu))));
            let (sys, x0, _) = solve(&params).unwrap();
            c.bench_function(&format!("jacobian_only/{name}"), |b| {
                b.iter(|| jacobian(black_box(&sys), black_box(&x0)))
            });
            let (from, to) = paper_sweep(mode);
            let zgs = grid(from, to, 400);
            c.bench_function(&format!("sweep400/{name}"), |b| b.iter(|| sweep(black_box(&params), black_box(&zgs))));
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
