//! The network editor's forms (`#net-editor`), without the browser: the
//! HTML of the form for an element of the diagram (a device with its gains,
//! a line, a bus) or for a new one, and the [`Edit`] a form's values ask
//! for. Every field has an id `ed-KEY` (dots as dashes), a `data-key` (the
//! path suffix a rejection names) and an error line `ed-KEY-error`; a
//! device's gains are `ed-g-ID` (slider) and `ed-g-ID-number` (box).
//!
//! Units are the rest of the view's ([`param_label`]): a rating in kVA, a
//! bus's shunt C in µF, a gain in its loop's unit. The boxes show and read
//! those; [`read_field`] turns what is typed into the file's SI value, the
//! one place it is converted, so the scenario, files and links stay SI.

use super::catalogue::{bus_rows, device_rows, line_rows, row_path, NetControl};
use super::editor::{Edit, EditError, EditErrorKind, Element, NewDevice, NewLine};
use super::labels::{box_range, param_label, ParamLabel};
use crate::model::mode::Mode;
use crate::model::network::machine::{MachineKind, MACHINE_KINDS};
use crate::model::network::spec::DeviceSpec;
use crate::model::network::NetworkSpec;
use crate::model::scenario::OpSpec;
use crate::page::html::{esc, fmt_num, options};
use crate::page::input::{read_number, BadNumber, Decimal};
use crate::page::switch::{is_switch_key, switch_note, switch_on};
use crate::plot::diagram::DiagramHit;

/// A form for a new element (`#net-add-device`, `-line`, `-bus`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NewElement {
    Device,
    Line,
    Bus,
}

impl NewElement {
    /// `device`, `line`, `bus` (the editor's `data-form`).
    pub fn name(self) -> &'static str {
        match self {
            NewElement::Device => "device",
            NewElement::Line => "line",
            NewElement::Bus => "bus",
        }
    }
}

/// The id of the field of key `key`.
pub fn field_id(key: &str) -> String {
    format!("ed-{}", key.replace('.', "-"))
}

/// A text box with its label, error line and `data-key`.
fn field(key: &str, label: &str, value: &str) -> String {
    let id = field_id(key);
    format!(
        "<div class=\"ctl\"><label for=\"{id}\">{label}</label><input type=\"text\" class=\"num wide\" id=\"{id}\" \
         data-key=\"{key}\" value=\"{}\" spellcheck=\"false\" autocomplete=\"off\">\
         <p class=\"error\" id=\"{id}-error\" role=\"alert\"></p></div>",
        esc(value)
    )
}

/// The box of parameter `path` in the unit the page shows it in: labelled
/// `words (unit)` (`words` HTML), holding the file value `si` scaled.
fn unit_field(spec: &NetworkSpec, key: &str, path: &str, words: &str, si: f64) -> String {
    let l = param_label(spec, path);
    let label = if l.unit.is_empty() { words.to_string() } else { format!("{words} ({})", esc(&l.unit)) };
    field(key, &label, &fmt_num(l.shown_of(si)))
}

/// `rating S` -> `Rating S`.
fn capitalised(s: &str) -> String {
    let mut c = s.chars();
    c.next().map(|f| f.to_uppercase().chain(c).collect()).unwrap_or_default()
}

/// A number typed for `label` (in its shown unit), or the sentence saying
/// why it is none, naming the unit; `example` a value to suggest.
fn read_shown(text: &str, label: &ParamLabel, path: &str, example: f64) -> Result<f64, EditError> {
    let t = text.trim();
    let name = capitalised(&label.name);
    let unit = if label.unit.is_empty() { String::new() } else { format!(" in {}", label.unit) };
    let eg = if example.is_finite() { format!(", for example {}", fmt_num(example)) } else { String::new() };
    let message = match read_number(t, Decimal::PointOrComma) {
        Ok(v) => return Ok(v),
        Err(BadNumber::Empty) => format!("{name}: enter a value{unit}{eg}"),
        Err(BadNumber::Ambiguous) => format!("{name}: {}", BadNumber::ambiguous_sentence(t)),
        Err(BadNumber::NotANumber | BadNumber::NotFinite) => {
            format!("{name}: \u{201c}{t}\u{201d} is not a number; enter it{unit}{eg}")
        }
    };
    Err(EditError { kind: EditErrorKind::NotANumber, field: path.to_string(), message })
}

/// What is typed in the box of parameter `path` of `spec`, read in the
/// unit the box shows ([`param_label`]: kVA, µF, pu, ohm) and checked
/// against the box's range ([`box_range`]), as the file's SI value: typing
/// 2 in a kVA box gives 2000 VA. A mistake is an [`EditError`] for `path`
/// whose sentence names the shown unit ("Rating S must be 0.1 to 1000
/// kVA").
pub fn read_field(spec: &NetworkSpec, path: &str, text: &str) -> Result<f64, EditError> {
    let label = param_label(spec, path);
    let example = spec.get_param(path).map(|si| label.shown_of(si)).unwrap_or(f64::NAN);
    let shown = read_shown(text, &label, path, example)?;
    if let Some(r) = box_range(path) {
        if !r.contains(shown) {
            let message = format!(
                "{} must be {}; {} is outside it",
                capitalised(&label.name),
                r.text(&label.unit),
                label.value_text(label.si_of(shown))
            );
            return Err(EditError { kind: EditErrorKind::OutOfRange, field: path.to_string(), message });
        }
    }
    Ok(label.si_of(shown))
}

/// What is typed in the box of editor row `c` of element `name`, in the
/// row's shown unit (the slider's), or the sentence naming the row and its
/// unit.
pub fn read_row_box(spec: &NetworkSpec, c: &NetControl, name: &str, text: &str) -> Result<f64, EditError> {
    let path = row_path(c, name);
    let label = param_label(spec, &path);
    let now = spec.get_param(&path).map(|si| c.shown_of(si)).unwrap_or(f64::NAN);
    read_shown(text, &label, &path, now)
}

/// A select of `(value, label)` options with `sel` selected.
fn select(key: &str, label: &str, opts: &[(String, String)], sel: &str) -> String {
    let id = field_id(key);
    let o = options(opts, sel);
    format!(
        "<div class=\"ctl choice\"><label for=\"{id}\">{label}</label><select id=\"{id}\" data-key=\"{key}\">{o}</select>\
         <p class=\"error\" id=\"{id}-error\" role=\"alert\"></p></div>"
    )
}

/// The in-service box.
fn in_service(on: bool) -> String {
    format!(
        "<div class=\"ctl\"><label><input type=\"checkbox\" id=\"ed-in-service\" data-key=\"in_service\"{}> in service</label><p class=\"error\" id=\"ed-in-service-error\" role=\"alert\"></p></div>",
        if on { " checked" } else { "" }
    )
}

/// The form's buttons: `act` (with its label) if any, and `close`.
fn buttons(act: Option<(&str, &str)>, close: &str) -> String {
    let first = match act {
        Some(("remove", label)) => format!("<button type=\"button\" data-act=\"remove\">{label}</button>"),
        Some((a, label)) => format!("<button type=\"button\" data-act=\"{a}\" id=\"ed-add\">{label}</button>"),
        None => String::new(),
    };
    format!("<div class=\"buttons\">{first}<button type=\"button\" data-act=\"close\">{close}</button></div>")
}

fn modes_opts() -> Vec<(String, String)> {
    Mode::PAPER.iter().map(|(n, _)| (n.to_string(), n.to_string())).collect()
}

/// A name not yet used: `stem1`, `stem2`, ...
pub fn fresh(stem: &str, taken: &[String]) -> String {
    (1..).map(|k| format!("{stem}{k}")).find(|n| !taken.contains(n)).unwrap_or_else(|| stem.into())
}

/// The form of element `hit` of `spec` (empty if there is no such
/// element, or for the grid).
pub fn edit_form(spec: &NetworkSpec, hit: &DiagramHit) -> String {
    match hit {
        DiagramHit::Device(n) => device_form(spec, n).unwrap_or_default(),
        DiagramHit::Line(n) => match spec.line(n) {
            Some(l) => {
                let path = |k: &str| format!("lines.{n}.{k}");
                let get = |k: &str| spec.get_param(&path(k)).unwrap_or(f64::NAN);
                let rows: String = line_rows(l).into_iter().map(|c| row_html(spec, c, n)).collect();
                format!(
                    "<h3>Line {} <span class=\"help\">{} &ndash; {}</span></h3>{}{}{}{}{}",
                    esc(n),
                    esc(&l.from),
                    esc(&l.to),
                    in_service(l.in_service),
                    unit_field(spec, "Zg", &path("Zg"), "Reactance X<sub>g</sub>", get("Zg")),
                    unit_field(spec, "Rg", &path("Rg"), "Resistance R<sub>g</sub>", get("Rg")),
                    rows,
                    buttons(Some(("remove", "Remove this line")), "Close")
                )
            }
            None => String::new(),
        },
        DiagramHit::Bus(n) => {
            let b = spec.buses.iter().find(|b| b.name == *n);
            if let Some(b) = b.filter(|b| b.in_pu()) {
                // A shunt given in pu (a SimplusGT bus) is edited in pu.
                let rows: String = bus_rows(b).into_iter().map(|c| row_html(spec, c, n)).collect();
                return format!(
                    "<h3>Bus {}</h3>{rows}{}",
                    esc(n),
                    buttons(Some(("remove", "Remove this bus")), "Close")
                );
            }
            format!(
                "<h3>Bus {}</h3>{}{}{}",
                esc(n),
                unit_field(spec, "C", &format!("buses.{n}.C"), "Shunt C", b.map_or(0.0, |b| b.c)),
                unit_field(spec, "G", &format!("buses.{n}.G"), "Shunt G", b.map_or(0.0, |b| b.g)),
                buttons(b.map(|_| ("remove", "Remove this bus")), "Close")
            )
        }
        DiagramHit::Grid => String::new(),
    }
}

/// A device's form: mode, service, rating, operating point, and the gains
/// that apply to its mode (slider and box each).
fn device_form(spec: &NetworkSpec, n: &str) -> Option<String> {
    let d = spec.device(n)?;
    if let Some(m) = &d.machine {
        return Some(machine_form(spec, d, m.kind.word()));
    }
    let (kind, second) = match d.op {
        OpSpec::PQ { q, .. } => ("PQ", fmt_num(q)),
        OpSpec::PV { v, .. } => ("PV", fmt_num(v)),
    };
    let mut h = format!("<h3>Device {} <span class=\"help\">at bus {}</span></h3>", esc(n), esc(&d.bus));
    // A combination the paper does not name (PLL + V + V from a file) is
    // shown as itself, not as the first paper mode.
    let mut opts = modes_opts();
    if d.mode.name().is_none() {
        opts.push((d.mode.to_string(), format!("{} (as in the file)", d.mode)));
    }
    h += &select("mode", "Mode", &opts, &d.mode.to_string());
    h += &in_service(d.in_service);
    h += &unit_field(spec, "S", &format!("devices.{n}.S"), "Rating S", spec.rating(d));
    h += &select("op.kind", "Operating point", &op_kinds(), kind);
    h += &field("op.P", "P (pu of its rating)", &fmt_num(d.op.p()));
    h += &if kind == "PQ" { field("op.Q", "Q (pu)", &second) } else { field("op.V", "|V| (pu)", &second) };
    h += "<h3>Gains and filter</h3>";
    for c in device_rows(d) {
        h += &row_html(spec, c, n);
    }
    Some(h + &buttons(Some(("remove", "Remove this device")), "Close"))
}

/// A SimplusGT device's form: its kind, service, and a slider + box for
/// every parameter and operating-point value it has (pu or Hz, as
/// SimplusGT names them).
fn machine_form(spec: &NetworkSpec, d: &DeviceSpec, kind: &str) -> String {
    let n = &d.name;
    let mut h = format!("<h3>Device {} <span class=\"help\">{} at bus {}</span></h3>", esc(n), esc(kind), esc(&d.bus));
    h += &in_service(d.in_service);
    for c in device_rows(d) {
        h += &row_html(spec, c, n);
    }
    h + &buttons(Some(("remove", "Remove this device")), "Close")
}

/// One slider + box row of the editor for element `name` (ids
/// `ed-g-{id}`, `data-gain` the row's id, `data-key` its key).
fn row_html(spec: &NetworkSpec, c: &NetControl, name: &str) -> String {
    let (id, key) = (c.id, c.key);
    let v = c.shown_of(spec.get_param(&row_path(c, name)).unwrap_or(f64::NAN));
    if is_switch_key(key) {
        return switch_row_html(c, v);
    }
    let (min, max, step) = c.slider.attrs();
    // The label table's unit: a gain reads "pu" where the device's loop
    // is set to pu (the row's own unit is the SI one).
    let pu = param_label(spec, &row_path(c, name)).unit == "pu" && c.unit_text != "pu";
    let unit = match (c.unit_text.is_empty(), pu) {
        (true, _) => String::new(),
        (false, true) => " (pu)".to_string(),
        (false, false) => format!(" ({})", c.unit),
    };
    let sid = format!("ed-g-{id}");
    format!(
        "<div class=\"ctl\"><label for=\"{sid}-number\" id=\"{sid}-label\">{label}{unit}</label>\
         <div class=\"slider-row\"><input type=\"range\" id=\"{sid}\" data-gain=\"{id}\" min=\"{min}\" max=\"{max}\" step=\"{step}\" value=\"{pos}\" aria-labelledby=\"{sid}-label\" aria-valuetext=\"{vt}\">\
         <input type=\"text\" class=\"num\" id=\"{sid}-number\" data-gain=\"{id}\" data-key=\"{key}\" value=\"{val}\" spellcheck=\"false\" autocomplete=\"off\"></div>\
         <p class=\"error\" id=\"{sid}-number-error\" role=\"alert\"></p></div>",
        label = c.label,
        pos = c.slider.pos_of(v),
        val = fmt_num(v),
        vt = crate::page::network::a11y::value_text(v, c.unit_text),
    )
}

/// An on/off row of the editor ([`crate::page::switch`]): a check box
/// `ed-g-{id}` (`data-gain`, `data-key`, `role="switch"`) checked for any
/// value but 0, and a note `ed-g-{id}-note` for a fraction.
fn switch_row_html(c: &NetControl, v: f64) -> String {
    let sid = format!("ed-g-{}", c.id);
    format!(
        "<div class=\"ctl switch\"><label class=\"switch-label\" for=\"{sid}\">\
         <input type=\"checkbox\" id=\"{sid}\" role=\"switch\" data-gain=\"{id}\" data-key=\"{key}\"{checked}>\
         <span>{label} <small>(on 1, off 0)</small></span></label>\
         <p class=\"note\" id=\"{sid}-note\">{note}</p>\
         <p class=\"error\" id=\"{sid}-error\" role=\"alert\"></p></div>",
        id = c.id,
        key = c.key,
        label = c.label,
        checked = if switch_on(v) { " checked" } else { "" },
        note = esc(&switch_note(c.key.rsplit('.').next().unwrap_or(c.key), v)),
    )
}

/// Every bus of `spec` once, the grid's first (labelled so), as options.
fn bus_options(spec: &NetworkSpec) -> Vec<(String, String)> {
    let mut v: Vec<(String, String)> = vec![(spec.grid.bus.clone(), format!("{} (infinite bus)", spec.grid.bus))];
    for b in spec.devices.iter().map(|d| &d.bus).chain(spec.buses.iter().map(|b| &b.name)) {
        if !v.iter().any(|x| x.0 == *b) {
            v.push((b.clone(), b.clone()));
        }
    }
    v
}

/// The kinds a new device can be: the paper's inverter, or a SimplusGT
/// apparatus (MODEL.md section 13).
/// The two kinds of operating point a device's form offers.
fn op_kinds() -> [(String, String); 2] {
    [("PQ".into(), "P and Q".into()), ("PV".into(), "P and |V|".into())]
}

fn kind_opts() -> Vec<(String, String)> {
    let mut v = vec![("inverter".to_string(), "the paper's inverter".to_string())];
    for k in MACHINE_KINDS {
        let words = match k {
            MachineKind::Sg => "synchronous machine (SimplusGT SG)",
            MachineKind::Gfm => "droop GFM with LCL filter (SimplusGT Type 20)",
            MachineKind::Gfl => "GFL with DC link (SimplusGT Type 10)",
            MachineKind::GflNoDc => "GFL without DC link (SimplusGT Type 11)",
        };
        v.push((k.word().to_string(), words.to_string()));
    }
    v
}

/// The form for a new element, with fresh names and usable defaults.
pub fn add_form(spec: &NetworkSpec, what: NewElement) -> String {
    let buses = bus_options(spec);
    let mut bus_names: Vec<String> = buses.iter().map(|b| b.0.clone()).collect();
    bus_names.push(spec.grid.bus.clone());
    match what {
        NewElement::Device => {
            let names: Vec<String> = spec.devices.iter().map(|d| d.name.clone()).collect();
            let s_path = format!("devices.{}.S", fresh("inv", &names));
            let to = buses.last().map(|b| b.0.clone()).unwrap_or_default();
            let presets: Vec<(String, String)> = ["paper-demo", "paper-literal", "hyb-pll-fig2"]
                .iter()
                .map(|p| (p.to_string(), p.to_string()))
                .collect();
            [
                "<h3>New device</h3>".to_string(),
                field("name", "Name", &fresh("inv", &names)),
                select("kind", "Kind", &kind_opts(), "inverter"),
                select("mode", "Mode (the paper's inverter)", &modes_opts(), "GFM"),
                field("bus", "At bus (a new name makes a new bus)", &fresh("B", &bus_names)),
                select("connect", "connected to", &buses, &to),
                field("Zg", "through a line of X<sub>g</sub> (pu)", "0.05"),
                field("Rg", "and R<sub>g</sub> (&Omega;)", "0.05"),
                field(
                    "S",
                    &format!("Rating S ({}, the paper's inverter)", esc(&param_label(spec, &s_path).unit)),
                    &fmt_num(param_label(spec, &s_path).shown_of(1000.0)),
                ),
                select("op.kind", "Operating point", &op_kinds(), "PQ"),
                field("op.P", "P (pu of its rating; a SimplusGT device: of the system base)", "0"),
                field("op.Q", "Q (pu; with P and Q)", "0"),
                field("op.V", "|V| (pu; with P and |V|)", "1"),
                select("preset", "Gains and filter from preset", &presets, "paper-demo"),
                buttons(Some(("add-device", "Add the device")), "Cancel"),
            ]
            .concat()
        }
        NewElement::Line => {
            let lines: Vec<String> = spec.lines.iter().map(|l| l.name.clone()).collect();
            [
                "<h3>New line</h3>".to_string(),
                field("name", "Name", &fresh("L", &lines)),
                field("from", "From bus", buses.get(1).map(|b| b.0.as_str()).unwrap_or("")),
                field("to", "To bus", &spec.grid.bus),
                field("Zg", "Reactance X<sub>g</sub> (pu)", "0.1"),
                field("Rg", "Resistance R<sub>g</sub> (&Omega;)", "0.1"),
                buttons(Some(("add-line", "Add the line")), "Cancel"),
            ]
            .concat()
        }
        NewElement::Bus => [
            "<h3>New floating bus</h3>".to_string(),
            field("name", "Name", &fresh("B", &bus_names)),
            unit_field(spec, "C", &format!("buses.{}.C", fresh("B", &bus_names)), "Shunt C", 1e-5),
            unit_field(spec, "G", &format!("buses.{}.G", fresh("B", &bus_names)), "Shunt G", 0.0),
            select("connect", "connected to", &buses, &spec.grid.bus),
            field("Zg", "through a line of X<sub>g</sub> (pu)", "0.5"),
            field("Rg", "and R<sub>g</sub> (&Omega;)", "0.33"),
            buttons(Some(("add-bus", "Add the bus")), "Cancel"),
        ]
        .concat(),
    }
}

/// The edit a new element's form asks for, and the element it makes;
/// `value(key)` is the text of field `key`.
pub fn add_edit(
    spec: &NetworkSpec,
    what: NewElement,
    value: impl Fn(&str) -> String,
) -> Result<(Edit, DiagramHit), EditError> {
    let name = value("name").trim().to_string();
    // Box `key` read in its shown unit as the SI value of `path`.
    let number = |key: &str, path: String| read_field(spec, &path, &value(key));
    let taken: Vec<String> = spec.lines.iter().map(|l| l.name.clone()).collect();
    Ok(match what {
        NewElement::Device => {
            let bus = value("bus").trim().to_string();
            let exists = spec.buses.iter().any(|b| b.name == bus)
                || spec.devices.iter().any(|d| d.bus == bus)
                || spec.grid.bus == bus;
            // A new bus comes with its line to the bus chosen.
            let connect = if exists {
                None
            } else {
                let line = fresh(&format!("L{bus}_"), &taken);
                Some(NewLine {
                    zg: number("Zg", format!("lines.{line}.Zg"))?,
                    rg: number("Rg", format!("lines.{line}.Rg"))?,
                    name: line,
                    from: bus.clone(),
                    to: value("connect"),
                })
            };
            let device = NewDevice {
                name: name.clone(),
                bus,
                // The select offers the paper's modes only.
                mode: Mode::from_name(&value("mode")).unwrap_or(Mode::GFM),
                s: number("S", format!("devices.{name}.S"))?,
                s_ref: None,
                // P and |V| where the form says so (or an older form
                // without the choice: P and Q).
                op: if value("op.kind") == "PV" {
                    OpSpec::PV {
                        p: number("op.P", format!("devices.{name}.op.P"))?,
                        v: number("op.V", format!("devices.{name}.op.V"))?,
                    }
                } else {
                    OpSpec::PQ {
                        p: number("op.P", format!("devices.{name}.op.P"))?,
                        q: number("op.Q", format!("devices.{name}.op.Q"))?,
                    }
                },
                preset: value("preset"),
                connect,
                // "inverter" (or anything not a kind word): the paper's.
                machine: MachineKind::from_word(&value("kind")),
            };
            (Edit::AddDevice(device), DiagramHit::Device(name))
        }
        NewElement::Line => {
            let line = NewLine {
                name: name.clone(),
                from: value("from").trim().to_string(),
                to: value("to").trim().to_string(),
                zg: number("Zg", format!("lines.{name}.Zg"))?,
                rg: number("Rg", format!("lines.{name}.Rg"))?,
            };
            (Edit::AddLine(line), DiagramHit::Line(name))
        }
        NewElement::Bus => {
            let line = fresh(&format!("L{name}_"), &taken);
            let edit = Edit::AddBus {
                name: name.clone(),
                c: number("C", format!("buses.{name}.C"))?,
                g: number("G", format!("buses.{name}.G"))?,
                connect: Some(NewLine {
                    zg: number("Zg", format!("lines.{line}.Zg"))?,
                    rg: number("Rg", format!("lines.{line}.Rg"))?,
                    name: line,
                    from: name.clone(),
                    to: value("connect"),
                }),
            };
            (edit, DiagramHit::Bus(name))
        }
    })
}

/// The edit a changed field `key` of element `hit`'s form asks for (`None`:
/// nothing to apply); `value(key)` is the text of field `key`, `checked`
/// the in-service box.
pub fn field_edit(
    spec: &NetworkSpec,
    hit: &DiagramHit,
    key: &str,
    value: impl Fn(&str) -> String,
    checked: bool,
) -> Option<Result<Edit, EditError>> {
    let (group, element, name) = match hit {
        DiagramHit::Device(n) => ("devices", Element::Device, n.clone()),
        DiagramHit::Line(n) => ("lines", Element::Line, n.clone()),
        DiagramHit::Bus(n) => ("buses", Element::Bus, n.clone()),
        DiagramHit::Grid => return None,
    };
    let number = |k: &str| read_field(spec, &format!("devices.{name}.{k}"), &value(k));
    Some(match key {
        "" => return None,
        "in_service" => Ok(Edit::InService { element, name, on: checked }),
        "mode" => Ok(Edit::SetMode { device: name, mode: Mode::from_name(&value("mode"))? }),
        "op.kind" | "op.P" | "op.Q" | "op.V" => number("op.P").and_then(|p| {
            let pv = spec.device(&name).is_some_and(|d| matches!(d.op, OpSpec::PV { .. }));
            // A new kind starts from its neutral second value; otherwise
            // the form's box of the kind shown.
            let op = match (key, value("op.kind").as_str()) {
                ("op.kind", "PV") => OpSpec::PV { p, v: 1.0 },
                ("op.kind", _) => OpSpec::PQ { p, q: 0.0 },
                _ if pv => OpSpec::PV { p, v: number("op.V")? },
                _ => OpSpec::PQ { p, q: number("op.Q")? },
            };
            Ok(Edit::SetOp { device: name.clone(), op })
        }),
        // A number box (rating, shunt, line): read in the unit it shows.
        k => {
            let path = format!("{group}.{name}.{k}");
            read_field(spec, &path, &value(k)).map(|value| Edit::Set { path, value })
        }
    })
}

/// The id of the field a rejection of `field` goes next to: the field
/// whose key `field` ends with (the longest such; the first of equals),
/// among `keys` (key, id) in the form's order.
pub fn error_field<T>(field: &str, keys: impl IntoIterator<Item = (String, T)>) -> Option<T> {
    let mut best: Option<(usize, T)> = None;
    for (key, id) in keys {
        if (field == key || field.ends_with(&format!(".{key}"))) && best.as_ref().is_none_or(|b| key.len() > b.0) {
            best = Some((key.len(), id));
        }
    }
    best.map(|b| b.1)
}
