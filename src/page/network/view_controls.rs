//! The network view's own controls (preset, locus parameter and range,
//! value slider, step, Bode bus and entry, signal), without the browser:
//! what each shows for a [`NetView`] ([`NetControls`]), how typed text is
//! read (every bad value a sentence naming what it is for), and the view's
//! changes they ask for (load a preset or a file, another locus parameter,
//! a range, a step). The locus parameter is named and shown in its unit
//! from the one label table ([`param_label`]): the boxes show and read
//! values in that unit (kVA, µF, mH), the view holds file (SI) values.

use super::editor::NetworkEditor;
use super::view::{locus_range, NetStep, NetView};
use crate::model::network::presets::NETWORK_PRESETS;
use crate::model::network::NetworkSpec;
use crate::page::catalogue::{round_sig, Slider};
use crate::page::html::{fmt_num, options};
use crate::page::input::{read_number, BadNumber, Decimal};
use crate::page::network::labels::{param_label, ParamLabel};

/// A finite number from a box, or a sentence naming `what`.
pub fn parse_value(text: &str, what: &str) -> Result<f64, String> {
    let t = text.trim();
    match read_number(t, Decimal::PointOrComma) {
        Ok(v) => Ok(v),
        Err(BadNumber::Empty) => Err(format!("Enter a value for {what}.")),
        Err(BadNumber::Ambiguous) => Err(BadNumber::ambiguous_sentence(t)),
        Err(BadNumber::NotFinite) => {
            Err(format!("\u{201c}{t}\u{201d} is not a finite number; enter {what} as a number."))
        }
        Err(BadNumber::NotANumber) => {
            Err(format!("\u{201c}{t}\u{201d} is not a number; enter {what} as a number, for example 0.5."))
        }
    }
}

/// How the value slider maps to the locus range: logarithmic when the range
/// is positive and spans a decade or more.
pub fn value_slider(range: (f64, f64)) -> Slider {
    let (lo, hi) = (range.0.min(range.1), range.0.max(range.1));
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Slider::Lin { min: 0.0, max: 1.0, step: 0.001 };
    }
    if lo > 0.0 && hi / lo >= 10.0 {
        Slider::Log { min: lo, max: hi, zero: false }
    } else {
        Slider::Lin { min: lo, max: hi, step: ((hi - lo) / 1000.0).max(f64::MIN_POSITIVE) }
    }
}

/// The value slider's position `pos` as a value of the locus parameter
/// over `range` (a linear slider's rounded to 6 digits).
pub fn slider_value(range: (f64, f64), pos: f64) -> f64 {
    match value_slider(range) {
        s @ Slider::Log { .. } => s.value_at(pos),
        Slider::Lin { .. } => round_sig(pos, 6),
    }
}

/// What the view's controls show.
#[derive(Clone, Debug, PartialEq)]
pub struct NetControls {
    /// `#net-preset`'s options (the view's own preset among them) and the
    /// preset's description.
    pub presets_html: String,
    pub preset: String,
    pub preset_text: String,
    /// `#locus-param`'s options: every parameter of the network the locus
    /// can run over, named by the label table.
    pub paths_html: String,
    pub path: String,
    /// How the locus parameter is named and shown ("gfm (GFM): rating S",
    /// kVA).
    pub label: ParamLabel,
    /// Range and value, file (SI) units; [`Self::label`] scales them for
    /// the boxes.
    pub range: (f64, f64),
    pub value: f64,
    /// `#net-trip`'s options: the lines in service.
    pub trips_html: String,
    /// `param` or `trip`, and the value after a `param` step (file units,
    /// and as the box shows it, in the label's unit).
    pub step_kind: &'static str,
    pub step_to: String,
    pub step_to_shown: String,
    /// `#net-bus`'s options: the buses with a device in service or a
    /// floating bus.
    pub buses_html: String,
    pub bus: String,
    pub entry: String,
    pub signal: String,
}

/// The controls of `net`.
pub fn net_controls(net: &NetView) -> NetControls {
    let spec = net.spec();
    let mut presets: Vec<(String, String)> =
        NETWORK_PRESETS.iter().map(|p| (p.name.to_string(), p.name.to_string())).collect();
    presets.push(("empty".into(), "empty: build your own".into()));
    if !presets.iter().any(|p| p.0 == net.preset) {
        presets.push((net.preset.clone(), net.preset.clone()));
    }
    // An edited preset keeps its explanation, marked as edited: what it
    // was built to show still says what the edit started from.
    let edited = net.preset.strip_suffix(" (edited)");
    let preset_text = match NETWORK_PRESETS.iter().find(|p| p.name == net.preset) {
        Some(p) => p.description.to_string(),
        None if edited.is_some_and(|e| NETWORK_PRESETS.iter().any(|p| p.name == e)) => {
            let e = edited.unwrap_or_default();
            let d = NETWORK_PRESETS.iter().find(|p| p.name == e).map_or("", |p| p.description);
            format!("Edited from {e}: {d}")
        }
        None if net.preset == "empty" => "The infinite bus alone: add devices, lines and buses with the buttons below, then click them in the diagram to edit them.".into(),
        None => "Your own network (edited or imported).".into(),
    };
    let paths: Vec<(String, String)> = spec
        .param_paths()
        .into_iter()
        .filter(|p| spec.get_param(p).is_ok())
        .map(|p| (p.clone(), param_label(spec, &p).title()))
        .collect();
    let label = param_label(spec, &net.path);
    let lines: Vec<(String, String)> =
        spec.lines.iter().filter(|l| l.in_service).map(|l| (l.name.clone(), l.name.clone())).collect();
    let buses: Vec<(String, String)> = spec
        .devices
        .iter()
        .filter(|d| d.in_service)
        .map(|d| (d.bus.clone(), format!("{} ({})", d.bus, d.name)))
        .chain(spec.buses.iter().filter(|b| b.c > 0.0).map(|b| (b.name.clone(), format!("{} (floating)", b.name))))
        .collect();
    let (step_kind, step_to, step_to_shown, trip) = match &net.step {
        NetStep::Param(to) => ("param", fmt_num(*to), fmt_num(label.shown_of(*to)), ""),
        NetStep::Trip(l) => ("trip", String::new(), String::new(), l.as_str()),
    };
    NetControls {
        presets_html: options(&presets, &net.preset),
        preset: net.preset.clone(),
        preset_text,
        paths_html: options(&paths, &net.path),
        path: net.path.clone(),
        label,
        range: net.range,
        value: net.value(),
        trips_html: options(&lines, trip),
        step_kind,
        step_to,
        step_to_shown,
        buses_html: options(&buses, &net.bus),
        bus: net.bus.clone(),
        entry: net.entry.clone(),
        signal: net.signal.clone(),
    }
}

/// What converting a SimplusGT file added, as sentences (none for any
/// other file).
fn simplus_notes(text: &str) -> Vec<String> {
    use crate::model::simplus::{convert, is_simplus};
    let Some(v) = serde_json::from_str::<serde_json::Value>(text).ok().filter(is_simplus) else { return Vec::new() };
    let notes = convert(&v).map(|(_, n)| n).unwrap_or_default();
    notes
        .iter()
        .map(|n| {
            format!(
                "Imported from SimplusGT: {n} (SimplusGT solves that bus algebraically; here its voltage is a state, and the shunt adds a fast pole pair)."
            )
        })
        .collect()
}

impl NetView {
    /// Loads preset `name` (or the empty network), with its settings.
    pub fn load_preset(&mut self, name: &str) -> Result<(), String> {
        let ed = if name == "empty" { Ok(NetworkEditor::empty()) } else { NetworkEditor::from_preset(name) };
        self.ed = ed.map_err(|e| format!("{e}."))?;
        self.import_notes.clear();
        self.preset = name.into();
        self.adopt_preset_settings(name);
        Ok(())
    }

    /// Loads the text of file `name`: a network file, or a single-device
    /// file as its one-device network; the preset is named after the file.
    pub fn load_file(&mut self, name: &str, text: &str) -> Result<(), String> {
        let ed = NetworkSpec::from_json(text)
            .map_err(|e| e.to_string())
            .and_then(|spec| NetworkEditor::new(spec).map_err(|e| e.message))
            .map_err(|e| format!("{name} was not loaded: {e}."))?;
        let stem = name.trim_end_matches(".json");
        self.ed = ed;
        self.import_notes = simplus_notes(text);
        self.preset = if stem.is_empty() { "custom".into() } else { stem.into() };
        let p = self.preset.clone();
        self.adopt_preset_settings(&p);
        Ok(())
    }

    /// Puts parameter `path` on the slider, with its catalogue range and a
    /// step 10 % up from its value.
    pub fn set_path(&mut self, path: &str) -> Result<(), String> {
        let v = self.spec().get_param(path).map_err(|e| format!("{e}."))?;
        self.path = path.into();
        self.range = locus_range(self.spec(), path);
        if let NetStep::Param(_) = self.step {
            self.step = NetStep::Param(round_sig(if v != 0.0 { v * 1.1 } else { 0.1 }, 3));
        }
        Ok(())
    }

    /// How the locus parameter is named and shown.
    pub fn label(&self) -> ParamLabel {
        param_label(self.spec(), &self.path)
    }

    /// The range from its two boxes' texts, in the unit the label shows
    /// (kVA for a rating), held in file units.
    pub fn set_range(&mut self, from: &str, to: &str) -> Result<(), String> {
        let l = self.label();
        let a = parse_value(from, &format!("the start of the {} range ({})", self.path, l.text()))?;
        let b = parse_value(to, &format!("the end of the {} range ({})", self.path, l.text()))?;
        if a == b {
            return Err("The range needs two different ends.".into());
        }
        self.range = (l.si_of(a), l.si_of(b));
        Ok(())
    }

    /// The step the step controls ask for: a trip of `line` (`kind` =
    /// `trip`), else the locus parameter to the value typed in `to` (in
    /// the label's unit).
    pub fn set_step(&mut self, kind: &str, line: &str, to: &str) -> Result<(), String> {
        self.step = if kind == "trip" {
            if line.is_empty() {
                return Err("This network has no line in service to trip.".into());
            }
            NetStep::Trip(line.into())
        } else {
            let l = self.label();
            NetStep::Param(l.si_of(parse_value(to, &format!("{} after the step", l.text()))?))
        };
        Ok(())
    }
}
