//! Reading a network path (`NetworkSpec::get_param`) walks a copy of the
//! one element the path names, not of the whole network: it must read what
//! a walk over the whole network reads, for every path of every preset
//! (machines, lines given by Lg, buses in pu included) and after the
//! paths are moved.
#![cfg(not(target_arch = "wasm32"))]

use hvc::model::network::presets::{network_preset, NETWORK_PRESETS};
use hvc::model::network::NetworkSpec;

fn whole_walk(spec: &NetworkSpec, path: &str) -> f64 {
    *spec.clone().param_mut(path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn a_read_of_one_element_equals_a_read_of_the_whole_network() {
    let mut names: Vec<&str> = NETWORK_PRESETS.iter().map(|p| p.name).collect();
    names.push("simplus-4bus");
    names.dedup();
    let mut read = 0;
    for name in names {
        let spec = network_preset(name).unwrap();
        for path in spec.param_paths() {
            let v = spec.get_param(&path).unwrap();
            // A line given by Lg reads its Zg in pu through the base (the
            // one case `get_param` answers before any walk).
            assert_eq!(v.to_bits(), whole_walk(&spec, &path).to_bits(), "{name}: {path}");
            // Moved, then read again: the copy sees the moved value.
            let moved = spec.with_param(&path, v * 1.01 + 1e-3);
            if let Ok(m) = moved {
                assert_eq!(m.get_param(&path).unwrap().to_bits(), whole_walk(&m, &path).to_bits(), "{name}: {path}");
            }
            read += 1;
        }
    }
    assert!(read > 100, "only {read} paths read");
}
