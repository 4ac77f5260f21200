//! The worker protocol and its queue, natively: the job kinds, specs and
//! results on the wire, slicing, the supersede / cancel / priority policy
//! of the queue and the page's staleness check (the browser only carries
//! these messages).

use hvc::model::mode::Mode;
use hvc::model::network::presets::network_preset;
use hvc::page::compute::locus;
use hvc::page::jobs::{
    decode_locus, decode_map, FromWorker, Job, JobKind, JobResult, JobSpec, Share, SliceHead, ToWorker,
};
use hvc::page::queue::{HelperHold, JobQueue, Posted};
use hvc::page::run::{decode_td, TdHead, SAMPLE_F64};
use hvc::page::state::PageState;
use std::cell::Cell;

/// A job of `spec` with one mode per scenario JSON.
fn job(id: f64, spec: JobSpec, modes: &[&str]) -> Job {
    Job {
        id,
        key: format!("key{id}"),
        spec,
        modes: modes.iter().enumerate().map(|(i, m)| (i, m.to_string())).collect(),
        delay_ms: 0.0,
        share: Default::default(),
        next: 0,
    }
}

/// A clock that moves 1 ms per reading.
fn ticking() -> impl Fn() -> f64 {
    let t = Cell::new(0.0);
    move || {
        t.set(t.get() + 1.0);
        t.get()
    }
}

fn gfl_json() -> String {
    PageState::default_page().scenario(Mode::GFL).to_json()
}

#[test]
fn every_kind_has_one_wire_name_and_specs_and_results_say_theirs() {
    for k in JobKind::ALL {
        assert_eq!(serde_json::to_string(&k).unwrap(), format!("\"{}\"", k.name()));
    }
    let spec = JobSpec::NetLoci { path: "lines.L1.x".into(), from: 0.1, to: 0.5, n: 12 };
    assert_eq!(spec.kind(), JobKind::NetLoci);
    let m = ToWorker::Job(job(3.0, spec, &["{}"]));
    let text = serde_json::to_string(&m).unwrap();
    assert!(text.contains("\"type\":\"job\"") && text.contains("\"kind\":\"net-loci\""), "{text}");
    assert_eq!(serde_json::from_str::<ToWorker>(&text).unwrap(), m);
    let r = FromWorker::Result(SliceHead {
        id: 2.0,
        key: "k".into(),
        mode: 1,
        k: 1,
        n: 1,
        ms: 0.5,
        result: JobResult::Map { error: Some("No such mode.".into()) },
    });
    let text = serde_json::to_string(&r).unwrap();
    assert!(text.contains("\"type\":\"result\"") && text.contains("\"kind\":\"map\""), "{text}");
    assert_eq!(serde_json::from_str::<FromWorker>(&text).unwrap(), r);
    // An unknown kind is an error, not a fallback.
    let bad = text.replace("\"map\"", "\"maps\"");
    assert!(serde_json::from_str::<FromWorker>(&bad).is_err());
}

#[test]
fn priorities_order_loci_before_maps_before_time_domain() {
    assert!(JobKind::Loci.rank() < JobKind::Map.rank());
    assert_eq!(JobKind::Loci.rank(), JobKind::NetLoci.rank());
    for k in [JobKind::Map, JobKind::Robust, JobKind::NetSens] {
        assert!(k.rank() < JobKind::Td.rank(), "{k:?}");
    }
    assert_eq!(JobKind::Td.rank(), JobKind::NetTd.rank());
    // In the queue: pushed last to first, they run by rank. Unreadable
    // scenarios make each slice an instant error.
    let mut q = JobQueue::default();
    q.push(job(1.0, JobSpec::Td, &["x"]));
    q.push(job(2.0, JobSpec::NetSens { re: -1.0, im: 2.0 }, &["x"]));
    q.push(job(3.0, JobSpec::Loci { from: 0.1, to: 0.9, n: 5 }, &["x"]));
    let order: Vec<JobKind> =
        (0..3).map(|_| q.run_slice(ticking()).slice.expect("a slice").head.result.kind()).collect();
    assert_eq!(order, [JobKind::Loci, JobKind::NetSens, JobKind::Td]);
    assert!(q.is_empty());
    assert!(q.run_slice(ticking()).slice.is_none());
}

/// The selected pole's ranking is one short slice: it runs before a loci
/// job even when that one is under way, so the table follows a gain drag
/// whose every move supersedes the loci.
#[test]
fn the_rankings_slice_goes_before_a_loci_job_under_way() {
    assert!(JobKind::Sens.rank() < JobKind::Loci.rank());
    let mut q = JobQueue::default();
    q.push(job(1.0, JobSpec::Loci { from: 0.1, to: 0.9, n: 5 }, &["x", "y", "z"]));
    assert_eq!(q.run_slice(ticking()).slice.unwrap().head.id, 1.0, "the loci job is under way");
    q.push(job(2.0, JobSpec::Sens { re: -1.0, im: 2.0 }, &["x"]));
    assert_eq!(q.run_slice(ticking()).slice.unwrap().head.id, 2.0);
    assert_eq!(q.run_slice(ticking()).slice.unwrap().head.id, 1.0);
}

/// The worker's numbers make the rows the page's synchronous ranking does:
/// the same parameters, order, values and shifts, with or without the
/// grid, ratings and switches.
#[test]
fn a_sens_job_gives_the_numbers_of_the_pages_ranking() {
    use hvc::page::design_view::{pole_ranking_in, ranking_rows};
    let st = PageState::default_page();
    let n =
        hvc::page::compute::now(&hvc::model::params::Params::from_scenario(&st.scenario(Mode::GFL)).unwrap()).unwrap();
    let z = n.modes[0].eigenvalue;
    let z = num_complex::Complex64::new(z[0], z[1]);
    let gfl = Mode::PAPER.iter().position(|m| m.1 == Mode::GFL).unwrap();
    let mut j = job(1.0, JobSpec::Sens { re: z.re, im: z.im }, &[&gfl_json()]);
    let s = j.step(ticking()).unwrap();
    assert!(j.finished(), "one slice");
    let JobResult::Sens { sens: Ok(m) } = s.head.result else { panic!("{:?}", s.head.result) };
    assert!(m.ranked.len() > 10, "{} parameters", m.ranked.len());
    assert!(m.ranked.windows(2).all(|w| w[0].re_scaled.abs() >= w[1].re_scaled.abs()), "largest first");
    for all in [false, true] {
        let (rows, top) = ranking_rows(&st, &m, all);
        let (want, want_top) = pole_ranking_in(&st, gfl, z, all).unwrap();
        assert!(!rows.is_empty());
        assert_eq!(top, want_top);
        assert_eq!(rows, want, "all = {all}");
    }
}

#[test]
fn a_newer_job_of_the_same_kind_supersedes_an_older_one() {
    let mut q = JobQueue::default();
    q.push(job(1.0, JobSpec::Td, &["x", "y"]));
    let first = q.run_slice(ticking());
    assert_eq!(first.slice.unwrap().head.id, 1.0);
    assert!(first.done.is_none(), "one of two slices done");
    q.push(job(2.0, JobSpec::Td, &["x"]));
    let p = q.run_slice(ticking());
    assert_eq!(p.cancelled, [FromWorker::Cancelled { kind: JobKind::Td, id: 1.0, key: "key1".into() }]);
    assert_eq!(p.slice.unwrap().head.id, 2.0);
    assert!(matches!(p.done, Some(FromWorker::Done { kind: JobKind::Td, id, .. }) if id == 2.0));
    assert!(q.is_empty());
    // Another kind is not superseded.
    q.push(job(3.0, JobSpec::Td, &["x"]));
    q.push(job(4.0, JobSpec::NetTd, &["x"]));
    let p = q.run_slice(ticking());
    assert!(p.cancelled.is_empty());
    assert!(!q.is_empty());
}

#[test]
fn a_cancelled_job_is_dropped_at_the_next_slice_boundary() {
    let mut q = JobQueue::default();
    q.push(job(5.0, JobSpec::Td, &["x", "y", "z"]));
    assert!(q.run_slice(ticking()).slice.is_some());
    q.cancel(JobKind::Td, 5.0);
    let p = q.run_slice(ticking());
    assert_eq!(p.cancelled.len(), 1);
    assert!(p.slice.is_none() && p.done.is_none());
    // A job posted after the cancel runs.
    q.push(job(6.0, JobSpec::Td, &["x"]));
    assert_eq!(q.run_slice(ticking()).slice.unwrap().head.id, 6.0);
}

#[test]
fn a_job_under_way_finishes_before_an_equally_urgent_later_one() {
    let mut q = JobQueue::default();
    q.push(job(1.0, JobSpec::Td, &["x", "y"]));
    assert_eq!(q.run_slice(ticking()).slice.unwrap().head.k, 1);
    q.push(job(2.0, JobSpec::NetTd, &["x"]));
    let p = q.run_slice(ticking());
    let s = p.slice.unwrap();
    assert_eq!((s.head.id, s.head.k, s.head.n), (1.0, 2, 2));
    assert!(p.done.is_some());
    assert_eq!(q.run_slice(ticking()).slice.unwrap().head.result.kind(), JobKind::NetTd);
}

#[test]
fn a_stale_result_is_dropped_and_counted() {
    let mut p = Posted::default();
    let a = p.post("A".into(), JobSpec::Td, vec![(0, "x".into())], 0.0, 10.0);
    let b = p.post("B".into(), JobSpec::Td, vec![(0, "x".into())], 0.0, 20.0);
    assert!(b.id > a.id, "ids increase");
    // The older job's result: not the current job.
    assert!(!p.fresh(JobKind::Td, a.id, "A", true, || "A".into()));
    // The current job, but the page moved on since.
    assert!(!p.fresh(JobKind::Td, b.id, "B", true, || "C".into()));
    // A `done` that is stale is dropped but not counted as a result.
    assert!(!p.fresh(JobKind::Td, a.id, "A", false, || "A".into()));
    assert_eq!(p.stale_dropped, 2);
    assert!(p.fresh(JobKind::Td, b.id, "B", true, || "B".into()));
    p.took(JobKind::Td);
    assert_eq!((p.results, p.current(JobKind::Td).unwrap().got), (1, 1));
    assert!(p.on_its_way(JobKind::Td, "B") && !p.done_for(JobKind::Td, "B"));
    let (ms, slices, id) = p.finish(JobKind::Td, 25.0).unwrap();
    assert_eq!((ms, slices, id), (5.0, 1, b.id));
    assert!(p.done_for(JobKind::Td, "B") && !p.on_its_way(JobKind::Td, "B"));
    // After it finished, a late answer is stale too.
    assert!(!p.fresh(JobKind::Td, b.id, "B", true, || "B".into()));
    assert!(p.unfinished().is_empty());
}

#[test]
fn cancelling_names_only_an_unfinished_job() {
    let mut p = Posted::default();
    assert_eq!(p.cancel(JobKind::Loci), None);
    let j = p.post("k".into(), JobSpec::Loci { from: 0.1, to: 0.5, n: 4 }, vec![], 0.0, 0.0);
    assert_eq!(p.unfinished().len(), 1);
    assert_eq!(p.cancel(JobKind::Loci), Some(j.id));
    assert!(p.current(JobKind::Loci).is_none());
    let j = p.post("k".into(), JobSpec::NetTd, vec![], 0.0, 0.0);
    p.finish(JobKind::NetTd, 1.0);
    assert_eq!(p.cancel(JobKind::NetTd), None, "job {} was done", j.id);
}

#[test]
fn a_loci_job_answers_one_slice_per_mode_with_the_locus_the_page_computes() {
    let st = PageState::default_page();
    let sc = st.scenario(Mode::GFL);
    let mut j = job(1.0, JobSpec::Loci { from: st.sweep.0, to: st.sweep.1, n: 24 }, &[&gfl_json(), &gfl_json()]);
    assert_eq!(j.slices(), 2);
    let s = j.step(ticking()).unwrap();
    assert_eq!((s.head.mode, s.head.k, s.head.n), (0, 1, 2));
    let JobResult::Loci { locus: Ok(head) } = &s.head.result else { panic!("{:?}", s.head.result) };
    let got = decode_locus(head, &s.data).unwrap();
    let want = locus(&hvc::model::params::Params::from_scenario(&sc).unwrap(), st.sweep.0, st.sweep.1, 24);
    assert_eq!(got.zgs, want.zgs);
    assert_eq!(got.branches, want.branches);
    assert_eq!(got.crossings, want.crossings);
    assert_eq!(got.stable_ends, want.stable_ends);
    assert!(!j.finished());
    assert_eq!(j.step(ticking()).unwrap().head.mode, 1);
    assert!(j.finished() && j.step(ticking()).is_none());
    // Truncated numbers are a sentence.
    assert!(decode_locus(head, &s.data[..s.data.len() / 2]).unwrap_err().contains("malformed"));
}

#[test]
fn a_td_job_carries_every_sample_and_what_the_run_did() {
    let mut j = job(1.0, JobSpec::Td, &[&gfl_json()]);
    let s = j.step(ticking()).unwrap();
    let JobResult::Td { run: Ok(head) } = &s.head.result else { panic!("{:?}", s.head.result) };
    let run = decode_td(head, &s.data).unwrap();
    assert!(run.samples.len() > 100, "{}", run.samples.len());
    assert_eq!(s.data.len(), run.samples.len() * SAMPLE_F64);
    let last = run.samples.last().unwrap();
    assert!(last.t > 0.0 && last.p.is_finite());
    // Where the run stopped: no sample after it, and a reason (the default
    // page's GFL loses stability at its step).
    if let Some(d) = &run.note.diverged {
        assert!(last.t <= d.t + 1e-9 && !d.reason.is_empty() && d.sentence.contains(&d.reason));
    }
}

#[test]
fn a_network_run_splits_into_devices_and_back() {
    let spec = network_preset(hvc::model::network::presets::NETWORK_PRESETS[1].name).unwrap();
    let mut j = job(1.0, JobSpec::NetTd, &[&spec.to_json()]);
    let s = j.step(ticking()).unwrap();
    let JobResult::NetTd { run: Ok(head) } = &s.head.result else { panic!("{:?}", s.head.result) };
    let run = decode_td(head, &s.data).unwrap();
    assert!(!run.devices.is_empty() && run.devices == head.devices);
    assert_eq!(run.series.len(), run.devices.len());
    assert!(run.series.iter().all(|s| s.len() == run.t.len()) && run.t.len() > 10);
    let wrong = TdHead { devices: vec!["only".into()], ..head.clone() };
    if run.devices.len() != 1 {
        assert!(decode_td(&wrong, &s.data).is_err());
    }
}

#[test]
fn bad_input_answers_with_a_sentence_for_every_kind() {
    let req = hvc::page::design::default_request(&PageState::default_page());
    let specs = [
        JobSpec::Loci { from: 0.1, to: 0.9, n: 5 },
        JobSpec::Td,
        JobSpec::NetLoci { path: "lines.L1.x".into(), from: 0.1, to: 0.5, n: 5 },
        JobSpec::NetTd,
        JobSpec::Map { req },
        JobSpec::NetSens { re: -1.0, im: 1.0 },
        JobSpec::Sens { re: -1.0, im: 1.0 },
    ];
    for spec in specs {
        let kind = spec.kind();
        let mut j = job(1.0, spec, &["not json"]);
        let s = j.step(ticking()).unwrap();
        assert_eq!(s.head.result.kind(), kind);
        let error = match s.head.result {
            JobResult::Loci { locus } | JobResult::NetLoci { locus } => locus.err(),
            JobResult::Td { run } => run.err(),
            JobResult::NetTd { run } => run.err(),
            JobResult::Map { error }
            | JobResult::Robust { error }
            | JobResult::NetMap { error }
            | JobResult::NetRobust { error } => error,
            JobResult::NetSens { ranking } => ranking.err(),
            JobResult::Sens { sens } => sens.err(),
        };
        assert!(error.is_some_and(|e| !e.is_empty()), "{kind:?}");
        assert!(s.data.is_empty(), "{kind:?}");
    }
}

#[test]
fn the_slow_worker_hook_holds_each_slice_for_its_delay() {
    let mut j = job(1.0, JobSpec::Td, &["x"]);
    j.delay_ms = 40.0;
    let s = j.step(ticking()).unwrap();
    assert!(s.head.ms >= 40.0, "{}", s.head.ms);
}

/// A small map request of the page (10 x 12 cells, a 4 x 4 coarse grid,
/// 2 rows a slice).
fn small_map() -> hvc::page::design::MapRequest {
    let mut req = hvc::page::design::default_request(&PageState::default_page());
    (req.x.n, req.y.n, req.coarse, req.rows_per_slice) = (10, 12, 4, 2);
    req
}

#[test]
fn a_map_split_over_a_pool_runs_every_slice_once_coarse_first_and_the_parts_balanced() {
    let req = small_map();
    let whole = job(1.0, JobSpec::Map { req: req.clone() }, &[&gfl_json()]);
    let all = whole.plan();
    assert_eq!(all, (0..req.slices()).collect::<Vec<_>>());
    for parts in 1..=4 {
        let plans: Vec<Vec<usize>> =
            (0..parts).map(|part| Job { share: Share { part, parts }, ..whole.clone() }.plan()).collect();
        let mut dealt: Vec<usize> = plans.concat();
        dealt.sort();
        assert_eq!(dealt, all, "{parts} parts: every slice once");
        assert_eq!(plans[0].first(), Some(&0), "the coarse grid is part 0's first slice");
        // Cells per part: the coarse grid's 16, 20 per slice of rows.
        let cells = |p: &[usize]| p.iter().map(|&k| if k == 0 { 16 } else { 20 }).sum::<usize>();
        let loads: Vec<usize> = plans.iter().map(|p| cells(p)).collect();
        let (lo, hi) = (loads.iter().min().unwrap(), loads.iter().max().unwrap());
        assert!(hi - lo <= 20, "{parts} parts: loads {loads:?} within one slice of each other");
        // Interleaved: each part's rows spread over the grid, not one block.
        if parts == 2 {
            assert!(plans[1].windows(2).any(|w| w[1] > w[0] + 1), "part 1's slices {:?} interleave", plans[1]);
        }
    }
}

#[test]
fn the_parts_of_a_split_map_answer_together_what_the_whole_map_does() {
    let req = small_map();
    let whole = job(1.0, JobSpec::Map { req }, &[&gfl_json()]);
    let rows_of = |mut j: Job| {
        let mut rows = std::collections::BTreeMap::new();
        let mut coarse = None;
        while let Some(s) = j.step(ticking()) {
            let m = decode_map(&s.data).unwrap();
            assert_eq!(s.head.n, j.slices(), "slice counts are the share's");
            if m.coarse {
                coarse = Some(m);
            } else {
                for (k, r) in m.max_re.iter().enumerate() {
                    assert!(rows.insert(m.row0 + k, r.clone()).is_none(), "row {} twice", m.row0 + k);
                }
            }
        }
        assert!(j.finished());
        (rows, coarse)
    };
    let (rows, coarse) = rows_of(whole.clone());
    let (mut split, mut split_coarse) = (std::collections::BTreeMap::new(), None);
    for part in 0..3 {
        let (r, c) = rows_of(Job { share: Share { part, parts: 3 }, ..whole.clone() });
        for (k, v) in r {
            assert!(split.insert(k, v).is_none(), "row {k} in two parts");
        }
        split_coarse = split_coarse.or(c);
    }
    assert_eq!(rows.len(), 12);
    assert_eq!(split, rows);
    assert_eq!(split_coarse.map(|c| c.max_re), coarse.map(|c| c.max_re));
}

/// A network map cell costs several single-device cells, and the worker
/// answers nothing else while a slice runs: a network map comes in small
/// slices (a coarse pass of at most 15 x 15 cells, then one row at a time),
/// and a locus asked for meanwhile runs at the next slice boundary.
#[test]
fn a_network_map_runs_in_slices_of_one_row_and_a_locus_asked_for_meanwhile_goes_next() {
    use hvc::page::network::map_card::{NetAxis, NetMapRequest};
    let ring = network_preset("net-ring").unwrap().to_json();
    let req = NetMapRequest::new(
        NetAxis { path: "lines.Lfeed.Zg".into(), from: 0.15, to: 0.5, n: 40 },
        NetAxis { path: "devices.gfm.ctrl.kpv".into(), from: 0.005, to: 0.3, n: 40 },
    );
    let mut q = JobQueue::default();
    q.push(job(1.0, JobSpec::NetMap { req }, &[&ring]));
    let coarse = q.run_slice(ticking()).slice.expect("the coarse pass");
    let c = decode_map(&coarse.data).unwrap();
    assert!(c.coarse && c.nx * c.ny <= 15 * 15, "coarse pass of {} x {} cells", c.nx, c.ny);
    let row = q.run_slice(ticking()).slice.expect("a row");
    let r = decode_map(&row.data).unwrap();
    assert!(!r.coarse && r.max_re.len() == 1 && r.max_re[0].len() == 40, "one row of 40 cells per slice");
    q.push(job(2.0, JobSpec::NetLoci { path: "lines.Lfeed.Zg".into(), from: 0.1, to: 0.6, n: 5 }, &[&ring]));
    let next = q.run_slice(ticking()).slice.expect("a slice");
    assert_eq!(next.head.id, 2.0, "the locus runs before the map's next row");
}

#[test]
fn a_held_queue_runs_no_slice_until_the_hold_ends_and_a_later_hold_extends_it() {
    let mut q = JobQueue::default();
    q.push(job(1.0, JobSpec::Map { req: small_map() }, &["GFL"]));
    q.hold(100.0);
    q.hold(60.0); // an earlier end does not shorten it
    assert_eq!(q.held_for(40.0), Some(60.0));
    assert_eq!(q.held_for(100.0), None);
    q.hold(250.0);
    assert_eq!(q.held_for(200.0), Some(50.0));
    // The worker pumps only when not held; the job is still there to run.
    assert!(!q.is_empty());
    assert!(q.run_slice(ticking()).slice.is_some());
}

#[test]
fn the_helpers_are_told_to_hold_on_an_input_at_most_every_50_ms() {
    let mut h = HelperHold::default();
    let sent: Vec<bool> = [0.0, 16.0, 33.0, 50.0, 66.0, 99.0, 100.0, 400.0].iter().map(|&t| h.on_input(t)).collect();
    assert_eq!(sent, [true, false, false, true, false, false, true, true]);
}

/// While the user moves a control the first worker holds its map and
/// robust parts but goes on with the loci: under the hold only loci slices
/// run; with nothing else left the queue says how long it waits; at the
/// hold's end the map runs.
#[test]
fn a_background_hold_lets_the_loci_run_and_keeps_the_map_waiting() {
    let gfl = gfl_json();
    let mut q = JobQueue::default();
    q.push(job(1.0, JobSpec::Map { req: small_map() }, &[&gfl]));
    q.push(job(2.0, JobSpec::Loci { from: 0.1, to: 0.9, n: 5 }, &[&gfl]));
    q.hold_background(1000.0);
    assert_eq!(q.held_for(10.0), None, "the loci may run");
    let clock = ticking();
    // The map is job 1, the loci job 2.
    let mut ran = vec![];
    while q.held_for(10.0).is_none() {
        match q.run_slice(&clock).slice {
            Some(s) => ran.push(s.head.id),
            None => break,
        }
    }
    assert!(!ran.is_empty() && ran.iter().all(|&id| id == 2.0), "{ran:?}");
    assert!(!q.is_empty(), "the map still waits");
    assert_eq!(q.held_for(10.0), Some(990.0));
    assert_eq!(q.held_for(1000.0), None);
    // The whole-queue hold of a helper still holds everything.
    q.hold(1500.0);
    assert_eq!(q.held_for(1200.0), Some(300.0));
    let late = || 2000.0;
    assert_eq!(q.run_slice(late).slice.map(|s| s.head.id), Some(1.0));
}

/// A lone input does not hold the first worker's map (it comes at once);
/// an input less than the hold's length after the one before does.
#[test]
fn only_a_run_of_inputs_holds_the_first_workers_map() {
    let mut h = HelperHold::default();
    let runs: Vec<bool> = [0.0, 16.0, 33.0, 400.0, 600.0, 700.0].iter().map(|&t| h.continues_a_run(t)).collect();
    assert_eq!(runs, [false, true, true, false, false, true]);
    // The page's map waits while the run goes on: the run ends 150 ms
    // after its last input.
    assert!(h.in_run());
    assert_eq!(h.quiet_for(750.0), Some(100.0));
    assert_eq!(h.quiet_for(850.0), None);
    h.continues_a_run(2000.0);
    assert!(!h.in_run(), "a lone input");
}

/// One input's messages for a worker go in one `postMessage`: a batch
/// keeps their order through the wire and back, a lone message is sent as
/// itself, and nested batches flatten.
#[test]
fn a_batch_of_messages_keeps_their_order_on_the_wire() {
    let hold = ToWorker::Hold { ms: 150.0, background_only: true };
    let loci = ToWorker::Job(job(3.0, JobSpec::Loci { from: 0.1, to: 0.9, n: 5 }, &["x"]));
    let cancel = ToWorker::Cancel { kind: JobKind::Map, id: 2.0 };
    assert_eq!(ToWorker::batch(vec![]), None);
    assert_eq!(ToWorker::batch(vec![cancel.clone()]), Some(cancel.clone()));
    let b = ToWorker::batch(vec![hold.clone(), loci.clone(), cancel.clone()]).unwrap();
    let wire: ToWorker = serde_json::from_str(&serde_json::to_string(&b).unwrap()).unwrap();
    assert_eq!(wire.unbatch(), vec![hold.clone(), loci.clone(), cancel.clone()]);
    let nested =
        ToWorker::Batch { all: vec![hold.clone(), ToWorker::Batch { all: vec![loci.clone(), cancel.clone()] }] };
    assert_eq!(nested.unbatch(), vec![hold, loci, cancel]);
}
