//! A map job split over the pool of workers, natively (`page::pool`): both
//! maps (the four-mode card's and the network card's) go over every worker,
//! the parts of a network map answer together the cells of the whole map,
//! a map is done only when all its parts are, and rows that come before
//! the coarse grid wait for it. The network map once ran on the first
//! worker alone (session 32 found the helper idle through a whole map).

use hvc::analysis::map::stability_map;
use hvc::model::network::presets::network_preset;
use hvc::page::design::MapSlice;
use hvc::page::jobs::{decode_map, Job, JobKind, JobSpec, Share};
use hvc::page::network::map_card::{NetAxis, NetMapRequest};
use hvc::page::pool::{EarlyRows, MapParts, PoolSplits};
use std::collections::BTreeMap;

fn net_job(id: f64, req: NetMapRequest) -> Job {
    Job {
        id,
        key: format!("k{id}"),
        spec: JobSpec::NetMap { req },
        modes: vec![(0, network_preset("net-ring").unwrap().to_json())],
        delay_ms: 0.0,
        share: Share::WHOLE,
        next: 0,
    }
}

fn ring_request(nx: usize, ny: usize, coarse: usize) -> NetMapRequest {
    NetMapRequest {
        coarse,
        rows_per_slice: 1,
        ..NetMapRequest::new(
            NetAxis { path: "lines.Lfeed.Zg".into(), from: 0.1, to: 0.6, n: nx },
            NetAxis { path: "devices.gfl.ctrl.kp_pll".into(), from: 0.1, to: 1.0, n: ny },
        )
    }
}

#[test]
fn both_map_kinds_go_over_the_pool_and_nothing_else_does() {
    let on_pool: Vec<JobKind> = JobKind::ALL.into_iter().filter(|k| k.on_pool()).collect();
    assert_eq!(on_pool, vec![JobKind::Map, JobKind::NetMap]);
}

#[test]
fn a_split_puts_part_zero_on_the_first_worker_and_one_part_on_each_ready_helper() {
    let job = net_job(7.0, ring_request(10, 12, 4));
    let split = MapParts::split(&job, &[2, 5]);
    assert_eq!(split.id, 7.0);
    let to: Vec<Option<usize>> = split.parts.iter().map(|p| p.1).collect();
    assert_eq!(to, vec![None, Some(2), Some(5)]);
    for (part, (j, _, done)) in split.parts.iter().enumerate() {
        assert_eq!(j.share, Share { part, parts: 3 });
        assert!(!done);
        assert_eq!((j.id, &j.key, &j.spec), (job.id, &job.key, &job.spec));
    }
    // Every slice once over the parts, the coarse grid first on part 0.
    let mut dealt: Vec<usize> = split.parts.iter().flat_map(|p| p.0.plan()).collect();
    assert_eq!(split.parts[0].0.plan().first(), Some(&0));
    dealt.sort();
    assert_eq!(dealt, (0..job.slices()).collect::<Vec<_>>());
}

#[test]
fn a_network_maps_parts_carry_equal_cells_counting_its_coarse_grid() {
    // 100 rows of 100 cells and a 15 x 15 coarse grid (the page's), two
    // workers: the first worker's rows are fewer by about the coarse grid's
    // 225 cells (it was dealt as if one row).
    let job = net_job(1.0, ring_request(100, 100, 15));
    let plans: Vec<Vec<usize>> =
        (0..2).map(|part| Job { share: Share { part, parts: 2 }, ..job.clone() }.plan()).collect();
    let cells = |p: &[usize]| p.iter().map(|&k| if k == 0 { 225 } else { 100 }).sum::<usize>();
    let (a, b) = (cells(&plans[0]), cells(&plans[1]));
    assert!(a.abs_diff(b) <= 100, "cells per part {a} and {b}");
    assert!(plans[0].len() < plans[1].len(), "part 0 takes fewer rows for its coarse grid");
}

#[test]
fn the_parts_of_a_split_network_map_answer_together_the_cells_of_the_whole_map() {
    let req = ring_request(6, 5, 3);
    let job = net_job(1.0, req.clone());
    let mut rows: BTreeMap<usize, Vec<Option<f64>>> = BTreeMap::new();
    let mut coarse = 0;
    for (j, _, _) in MapParts::split(&job, &[0]).parts {
        let mut j = j;
        while let Some(s) = j.step(|| 0.0) {
            let m: MapSlice = decode_map(&s.data).unwrap();
            if m.coarse {
                coarse += 1;
                assert_eq!(j.share.part, 0, "the coarse grid is the first worker's");
                continue;
            }
            for (k, r) in m.max_re.into_iter().enumerate() {
                assert!(rows.insert(m.row0 + k, r).is_none(), "row {} twice", m.row0 + k);
            }
        }
    }
    assert_eq!(coarse, 1);
    let spec = network_preset("net-ring").unwrap();
    let whole = stability_map(&spec, req.x.axis(6), req.y.axis(5));
    assert_eq!(rows.len(), 5);
    for (iy, r) in rows {
        assert_eq!(r, whole.max_re[iy], "row {iy}");
    }
}

#[test]
fn a_map_is_done_when_every_part_is_and_each_kind_is_counted_apart() {
    let mut s = PoolSplits::default();
    let four = Job {
        spec: JobSpec::Map { req: hvc::page::design::default_request(&hvc::page::state::PageState::default_page()) },
        ..net_job(1.0, ring_request(4, 4, 0))
    };
    s.set(JobKind::Map, MapParts::split(&four, &[0]));
    s.set(JobKind::NetMap, MapParts::split(&net_job(2.0, ring_request(4, 4, 0)), &[0]));
    assert!(!s.done(JobKind::NetMap, 2.0, Some(0)), "the first worker's part is still running");
    assert!(!s.done(JobKind::Map, 1.0, None), "the helper's part of the four-mode map is still running");
    assert!(s.done(JobKind::NetMap, 2.0, None), "both parts of the network map are in");
    assert!(s.done(JobKind::Map, 1.0, Some(0)));
    // A job the split is not of (an older one) is not waited for.
    assert!(s.done(JobKind::Map, 0.5, None));
    // A new split replaces its kind's, and leaves the other kind's.
    s.set(JobKind::NetMap, MapParts::split(&net_job(3.0, ring_request(4, 4, 0)), &[]));
    assert_eq!(s.of(JobKind::NetMap).map(|p| p.id), Some(3.0));
    assert_eq!(s.of(JobKind::Map).map(|p| p.id), Some(1.0));
    assert!(s.done(JobKind::NetMap, 3.0, None), "one part only: done at once");
    // A failed helper's parts are found to hand them on.
    assert_eq!(s.parts_mut().filter(|p| p.1 == Some(0)).count(), 1);
    s.clear();
    assert!(s.of(JobKind::Map).is_none());
    assert!(s.done(JobKind::NetMap, 3.0, None), "a kind with no split is never waited for");
}

fn row(row0: usize) -> MapSlice {
    MapSlice {
        row0,
        nx: 1,
        ny: 1,
        max_re: vec![vec![Some(-1.0)]],
        min_damping: vec![vec![Some(0.1)]],
        ..MapSlice::default()
    }
}

#[test]
fn early_rows_wait_per_kind_and_an_older_jobs_are_dropped() {
    let mut e = EarlyRows::default();
    e.keep(JobKind::NetMap, 1.0, row(3));
    e.keep(JobKind::Map, 5.0, row(1));
    e.keep(JobKind::NetMap, 2.0, row(4)); // a newer network job: job 1's row goes
    e.keep(JobKind::NetMap, 2.0, row(6));
    assert!(e.any(JobKind::NetMap) && e.any(JobKind::Map));
    let rows: Vec<usize> = e.take(JobKind::NetMap, 2.0).iter().map(|s| s.row0).collect();
    assert_eq!(rows, vec![4, 6]);
    assert!(!e.any(JobKind::NetMap));
    assert!(e.any(JobKind::Map), "the other kind's rows still wait");
    assert!(e.take(JobKind::Map, 4.0).is_empty(), "rows of another job are not given");
    assert!(!e.any(JobKind::Map), "and are dropped");
}
