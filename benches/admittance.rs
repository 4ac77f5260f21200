//! Admittance curve (400 dq frequencies, operating point and linearisation
//! included) and a 400-point generalised Nyquist check, per paper mode.
//!
//! criterion is native-only; on wasm32 this bench is an empty program, so
//! that `cargo clippy --all-targets` covers both targets.

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use criterion::{black_box, criterion_group, Criterion};
    use hvc::analysis::admittance::{device_admittance, log_grid};
    use hvc::analysis::gnc::{gnc, gnc_device};
    use hvc::model::presets::preset;
    use hvc::model::{Mode, Params};

    fn bench(c: &mut Criterion) {
        let freqs = log_grid(0.1, 5000.0, 400).unwrap();
        for (name, mode) in Mode::PAPER {
            let params = Params::from_scenario(&preset("paper-demo", mode).unwrap()).unwrap();
            c.bench_function(&format!("admittance400/{name}"), |b| {
                b.iter(|| device_admittance(black_box(&params)).unwrap().curve(black_box(&freqs)).unwrap())
            });
            let dev = device_admittance(&params).unwrap();
            c.bench_function(&format!("admittance400_curve_only/{name}"), |b| {
                b.iter(|| dev.curve(black_box(&freqs)).unwrap())
            });
            c.bench_function(&format!("gnc400/{name}"), |b| b.iter(|| gnc(black_box(&params), 400).unwrap()));
            c.bench_function(&format!("gnc400_count_only/{name}"), |b| {
                b.iter(|| gnc_device(black_box(&dev), 400).unwrap())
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
