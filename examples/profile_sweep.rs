//! Runs one 400-point paper sweep per mode: a fixed workload for profilers
//! (`valgrind --tool=callgrind target/release/examples/profile_sweep`).
use hvc::analysis::sweep::{grid, sweep};
use hvc::model::presets::{paper_sweep, preset};
use hvc::model::{Mode, Params};

fn main() {
    let mut total = 0usize;
    for (_, mode) in Mode::PAPER {
        let params = Params::from_scenario(&preset("paper-demo", mode).unwrap()).unwrap();
        let (from, to) = paper_sweep(mode);
        let s = sweep(&params, &grid(from, to, 400));
        total += s.points.iter().filter(|p| p.eigenvalues.is_ok()).count();
    }
    println!("{total} points solved");
}
