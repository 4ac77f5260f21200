//! The 3 s paper-demo runs (grid step at 1 s), default tolerance and 0.5 ms
//! output grid: the integration alone, and with the oscillation analysis.
//!
//! criterion is native-only; on wasm32 this bench is an empty program, so
//! that `cargo clippy --all-targets` covers both targets.

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use criterion::{criterion_group, Criterion};
    use hvc::analysis::timedomain::{analyse, simulate, SimOptions};
    use hvc::model::presets::preset;
    use hvc::model::{Mode, Params};
    use std::hint::black_box;

    fn bench(c: &mut Criterion) {
        for (name, mode) in [("GFM", Mode::GFM), ("HYB_PLL", Mode::HYB_PLL)] {
            let sc = preset("paper-demo", mode).expect("preset");
            let p = Params::from_scenario(&sc).expect("params");
            let o = SimOptions::from_scenario(&sc);
            c.bench_function(&format!("sim_3s_paper_demo_{name}"), |b| b.iter(|| simulate(black_box(&p), &o)));
            c.bench_function(&format!("sim_and_analyse_3s_paper_demo_{name}"), |b| {
                b.iter(|| {
                    let run = simulate(black_box(&p), &o).expect("run");
                    analyse(&run, &o)
                })
            });
        }
    }

    criterion_group!(benches, bench);
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::benches);

#[cfg(target_arch = "wasm32")]
fn main() {}
