//! The page's one time-domain result (`page::run`) and the notes written
//! under the waveforms (`page::td_notes`): the single device is the
//! one-device case of a network's run, and the network run's notes say how
//! each device's P oscillates after the step.

use hvc::model::network::presets::{network_preset, NETWORK_PRESETS};
use hvc::page::run::{decode_td, run_network, run_scenario, TdLayout};
use hvc::page::state::PageState;
use hvc::page::td_notes::{mode_note, network_notes};

#[test]
fn a_single_device_run_is_the_one_device_case_with_every_field_kept() {
    let st = PageState::default_page();
    let sc = st.scenario(hvc::model::mode::Mode::GFM);
    let (head, data) = run_scenario(&sc).unwrap();
    assert_eq!(head.layout, TdLayout::Samples);
    let run = decode_td(&head, &data).unwrap();
    assert_eq!(run.devices.len(), 1);
    assert_eq!(run.series.len(), 1);
    assert_eq!(run.t.len(), run.samples.len());
    for (s, x) in run.samples.iter().zip(&run.series[0]) {
        assert_eq!(*x, [s.p, s.q, s.v_pcc, s.w]);
    }
    // One oscillation reading per device, as for a network.
    assert_eq!(run.note.dominant.len(), 1);
    // A truncated message is refused, not misread.
    assert!(decode_td(&head, &data[..data.len() - 1]).is_err());
}

#[test]
fn the_network_run_notes_say_how_each_device_p_oscillates() {
    let mut said = 0;
    for p in NETWORK_PRESETS.iter() {
        let spec = network_preset(p.name).unwrap();
        let (head, data) = run_network(&spec.to_json()).unwrap();
        assert_eq!(head.layout, TdLayout::PerDevice);
        let run = decode_td(&head, &data).unwrap();
        assert_eq!(run.note.dominant.len(), run.devices.len(), "{}", p.name);
        assert!(run.samples.is_empty());
        let notes = network_notes(&Ok(run.clone()), |_| (1, 2, 3)).concat();
        for (d, o) in run.devices.iter().zip(&run.note.dominant) {
            let line = format!("{d}: P oscillates at");
            match o {
                Some(o) => {
                    said += 1;
                    assert!(notes.contains(&line), "{}: {notes}", p.name);
                    let how = if o.sigma < 0.0 { "decaying at" } else { "growing at" };
                    assert!(notes.contains(&format!("{:.1} Hz, {how} {:.2} 1/s", o.freq_hz, o.sigma.abs())), "{notes}");
                }
                None => assert!(!notes.contains(&line), "{notes}"),
            }
        }
        assert!(notes.contains("#010203"), "the device's colour: {notes}");
    }
    assert!(said > 0, "no preset's run oscillates after its step");
}

#[test]
fn a_failed_network_run_is_one_sentence() {
    let notes = network_notes(&Err("the network has no device".into()), |_| (0, 0, 0));
    assert_eq!(notes, vec!["<li class=\"bad\">No run: the network has no device.</li>".to_string()]);
}

#[test]
fn a_mode_note_reads_its_oscillation_and_linear_prediction() {
    let st = PageState::default_page();
    let (head, data) = run_scenario(&st.scenario(hvc::model::mode::Mode::GFM)).unwrap();
    let run = decode_td(&head, &data).unwrap();
    let note = mode_note("GFM", (255, 0, 0), &run.note);
    assert!(note.starts_with("<li><span class=\"swatch\" style=\"background:#ff0000\"></span><b>GFM</b>: "));
    match run.note.dominant[0] {
        Some(o) => assert!(note.contains(&format!("P oscillates at {:.2} Hz", o.freq_hz)), "{note}"),
        None => assert!(note.contains("No oscillation in P after the step."), "{note}"),
    }
    assert!(note.contains("Linear prediction") || note.contains("No equilibrium after the step"), "{note}");
}
