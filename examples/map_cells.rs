//! Computes one stability map, the page's default (paper-demo GFL over Zg
//! and the PLL's proportional gain), or net-ring's: a fixed workload for
//! counting instructions per cell (issue 20):
//!
//! `valgrind --tool=callgrind target/release/examples/map_cells 20`
//!
//! Arguments: the points per side (default 20), then `ring` for net-ring
//! over its feeder's Zg and the GFL's kp_pll, then `dump` to print every
//! cell (to compare two builds' cells), or `pattern` to print the state
//! matrix's sparsity at the first cell instead.
use hvc::analysis::map::{stability_map, MapAxis};
use hvc::analysis::sweep::grid;
use hvc::model::network::presets::network_preset;
use hvc::model::network::NetworkSpec;
use hvc::model::presets::preset;
use hvc::model::scenario::Scenario;
use hvc::model::Mode;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = args.first().and_then(|a| a.parse().ok()).unwrap_or(20);
    let ring = args.iter().any(|a| a == "ring");
    let dump = args.iter().any(|a| a == "dump");
    let (spec, x, y) = if ring {
        (
            network_preset("net-ring").expect("net-ring"),
            ("lines.Lfeed.Zg", 0.1, 0.6),
            ("devices.gfl.ctrl.kp_pll", 0.1, 1.0),
        )
    } else {
        let sc = preset("paper-demo", Mode::GFL).expect("paper-demo GFL");
        (NetworkSpec::from_single(&Scenario { lg: None, ..sc }), ("Zg", 0.2, 0.9), ("ctrl.kp_pll", 0.1, 1.0))
    };
    if args.iter().any(|a| a == "pattern") {
        pattern(&spec);
        return;
    }
    let ax = MapAxis { path: x.0.into(), values: grid(x.1, x.2, n) };
    let ay = MapAxis { path: y.0.into(), values: grid(y.1, y.2, n) };
    let m = stability_map(&spec, ax, ay);
    let mut feasible = 0;
    for iy in 0..n {
        for ix in 0..n {
            if let Some(c) = m.reading(ix, iy) {
                feasible += 1;
                if dump {
                    println!(
                        "{ix} {iy} {:.17e} {:.17e} {:.17e} {:.17e}",
                        c.max_re, c.max_re_hz, c.min_damping, c.min_damping_hz
                    );
                }
            } else if dump {
                println!("{ix} {iy} infeasible");
            }
        }
    }
    eprintln!("{} cells, {feasible} feasible", n * n);
}

/// Prints the sparsity of the cell's per-unit state matrix, row by row.
fn pattern(spec: &NetworkSpec) {
    let lin = hvc::analysis::network::modal::linearise_network(spec).unwrap();
    let names = hvc::model::SmallSignalSystem::state_names(&lin.system);
    let n = lin.a_pu.nrows();
    for i in 0..n {
        let row: String = (0..n).map(|j| if lin.a_pu[(i, j)] != 0.0 { 'x' } else { '.' }).collect();
        println!("{:>12} {row}", names[i]);
    }
}
