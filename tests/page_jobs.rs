//! The worker protocol and its queue, natively: the job kinds, specs and
//! results on the wire, slicing, the supersede / cancel / priority policy
//! of the queue and the page's staleness check (the browser only carries
//! these messages).

use hvc::model::mode::Mode;
use hvc::model::network::presets::network_preset;
use hvc::page::compute::locus;
use hvc::page::jobs::{decode_locus, FromWorker, Job, JobKind, JobResult, JobSpec, SliceHead, ToWorker};
use hvc::page::queue::{JobQueue, Posted};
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
    for k in [JobKind::Map, JobKind::Robust, JobKind::NetSens, JobKind::PoleSens] {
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
        JobSpec::PoleSens { re: -1.0, im: 1.0 },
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
            JobResult::Map { error } | JobResult::Robust { error } => error,
            JobResult::NetSens { ranking } => ranking.err(),
            JobResult::PoleSens { ranking } => ranking.err(),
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

#[test]
fn a_pole_sens_job_ranks_the_selected_pole_as_the_page_would_synchronously() {
    // The four-mode view's ranking moved into the worker: the job carries
    // the mode's scenario and the pole, and its answer (through the wire's
    // JSON) names the same parameters, shifts and top path as the
    // synchronous computation.
    let st = PageState::default_page();
    let gfl = Mode::PAPER.iter().position(|m| m.1 == Mode::GFL).unwrap();
    let p = hvc::model::params::Params::from_scenario(&st.scenario(Mode::GFL)).unwrap();
    let n = hvc::page::compute::now(&p).unwrap();
    let m = n.least_damped().unwrap();
    let z = num_complex::Complex64::new(m.eigenvalue[0], -m.eigenvalue[1]);
    let (rows, top) = hvc::page::design_view::pole_ranking(&st, gfl, z).unwrap();
    let mut j = Job {
        id: 4.0,
        key: hvc::page::design_view::ranking_key(&st, gfl, z),
        spec: JobSpec::PoleSens { re: z.re, im: z.im.abs() },
        modes: vec![(gfl, st.scenario(Mode::GFL).to_json())],
        delay_ms: 0.0,
        next: 0,
    };
    assert_eq!(j.kind(), JobKind::PoleSens);
    assert_eq!(j.slices(), 1);
    let s = j.step(ticking()).unwrap();
    assert!(j.finished() && s.data.is_empty());
    assert_eq!(s.head.mode, gfl);
    let wire: FromWorker = serde_json::from_str(&serde_json::to_string(&FromWorker::Result(s.head)).unwrap()).unwrap();
    let FromWorker::Result(SliceHead { result: JobResult::PoleSens { ranking }, .. }) = wire else {
        panic!("not a pole-sens result: {wire:?}")
    };
    let ranking = ranking.unwrap();
    assert_eq!(ranking.top, top);
    assert_eq!(hvc::page::design_view::ranked_rows(&ranking), rows);
    assert!(!rows.is_empty());
    // Another mode's scenario ranks another pole's parameters differently.
    let gfm = Mode::PAPER.iter().position(|m| m.1 == Mode::GFM).unwrap();
    let mut other = j.clone();
    other.next = 0;
    other.modes = vec![(gfm, st.scenario(Mode::GFM).to_json())];
    let JobResult::PoleSens { ranking: r2 } = other.step(ticking()).unwrap().head.result else { panic!() };
    assert_ne!(r2.ok().map(|r| r.ranked), Some(ranking.ranked));
}
