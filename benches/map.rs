//! Stability map speed (issue 20): one cell (the scenario at a point of
//! both axes: operating point, Jacobian, eigenvalues and the cell's
//! reading) and a 20x20 map, of the page's default map (paper-demo GFL over
//! Zg and the PLL's proportional gain) and of net-ring over a line's Zg and
//! a device's gain.
//!
//! criterion is native-only; on wasm32 this bench is an empty program.

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use criterion::{black_box, criterion_group, Criterion};
    use hvc::analysis::map::{stability_map, MapAxis};
    use hvc::analysis::sweep::grid;
    use hvc::model::network::presets::network_preset;
    use hvc::model::network::NetworkSpec;
    use hvc::model::presets::preset;
    use hvc::model::scenario::Scenario;
    use hvc::model::Mode;

    fn gfl() -> NetworkSpec {
        let sc = preset("paper-demo", Mode::GFL).unwrap();
        NetworkSpec::from_single(&Scenario { lg: None, ..sc })
    }

    fn axes(x: (&str, f64, f64), y: (&str, f64, f64), n: usize) -> (MapAxis, MapAxis) {
        (
            MapAxis { path: x.0.into(), values: grid(x.1, x.2, n) },
            MapAxis { path: y.0.into(), values: grid(y.1, y.2, n) },
        )
    }

    fn bench(c: &mut Criterion) {
        let spec = gfl();
        let gx = ("Zg", 0.2, 0.9);
        let gy = ("ctrl.kp_pll", 0.1, 1.0);
        let (x1, y1) = axes(gx, gy, 2);
        let one = |x: &MapAxis, y: &MapAxis| {
            (MapAxis { values: vec![x.values[0]], ..x.clone() }, MapAxis { values: vec![y.values[0]], ..y.clone() })
        };
        let (cx, cy) = one(&x1, &y1);
        c.bench_function("map/gfl/cell", |b| b.iter(|| stability_map(black_box(&spec), cx.clone(), cy.clone())));
        let (x, y) = axes(gx, gy, 20);
        c.bench_function("map/gfl/20x20", |b| b.iter(|| stability_map(black_box(&spec), x.clone(), y.clone())));
        let ring = network_preset("net-ring").unwrap();
        let rx = ("lines.Lfeed.Zg", 0.1, 0.6);
        let ry = ("devices.gfl.ctrl.kp_pll", 0.1, 1.0);
        let (x, y) = axes(rx, ry, 2);
        let (cx, cy) = one(&x, &y);
        c.bench_function("map/ring/cell", |b| b.iter(|| stability_map(black_box(&ring), cx.clone(), cy.clone())));
        let (x, y) = axes(rx, ry, 20);
        c.bench_function("map/ring/20x20", |b| b.iter(|| stability_map(black_box(&ring), x.clone(), y.clone())));
    }

    criterion_group! {
        name = benches;
        config = Criterion::default().sample_size(20).warm_up_time(std::time::Duration::from_millis(500)).measurement_time(std::time::Duration::from_secs(3));
        targets = bench
    }
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::benches);

#[cfg(target_arch = "wasm32")]
fn main() {}
