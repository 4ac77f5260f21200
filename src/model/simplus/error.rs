//! Why a SimplusGT file cannot be opened: one variant per refusal, with
//! the bus (SimplusGT's `BusNo`) and what is supported in its sentence.
//! The item (the place in the SimplusGT file, `Apparatus[1].Type`) is the
//! `item` of [`crate::model::ModelError::Simplus`].

use std::fmt;

/// The apparatus types this tool reads, for every sentence that refuses one.
pub const SUPPORTED_TYPES: &str =
    "0 (synchronous generator), 10 (grid-following inverter with dc link), 11 (grid-following inverter without dc link), 20 (grid-forming droop inverter), 90 (infinite bus)";

/// What is wrong at one item of a SimplusGT `UserData` file.
#[derive(Clone, Debug, PartialEq)]
pub enum SimplusProblem {
    /// The file is an Excel workbook (`.xlsx`, `.xlsm`, `.xls` or zip magic).
    Excel,
    /// A key is missing or holds the wrong type; `expected` says what it
    /// should hold ("a number", "a list of objects").
    Expected { expected: &'static str },
    /// `BusNo`, `FromBus` or `ToBus` is not a whole number >= 1.
    BusNumber,
    /// Two `Bus` entries with one `BusNo`.
    DuplicateBus { bus: u32 },
    /// A line or an apparatus names a bus that `Bus` does not list.
    UnknownBus { bus: u32 },
    /// `BusType` is not 1, 2 or 3.
    BusType { bus: u32, value: f64 },
    /// A dc bus (`AcDc` 2).
    DcBus { bus: u32 },
    /// A bus in another area than the first bus (`AreaNo`).
    SeveralAreas { bus: u32, area: f64, first: f64 },
    /// An apparatus type this tool does not model.
    ApparatusType { bus: u32, ty: f64 },
    /// An apparatus on two buses (an ac-dc interlink).
    Interlink { buses: String },
    /// A second apparatus on a bus.
    TwoApparatus { bus: u32 },
    /// A `Para` key that the apparatus type does not have.
    UnknownParameter { bus: u32, ty: u32, key: String },
    /// A `Para` value that is not a finite number.
    BadParameter { bus: u32, key: String },
    /// `Para.w0` differs from `2 pi Basic.Fbase` (the apparatus would run at
    /// another nominal frequency than the network).
    FrequencyMismatch { bus: u32, w0: f64, w_base: f64 },
    /// An infinite bus (Type 90) at a bus that is not the slack bus.
    InfiniteBusNotSlack { bus: u32, bus_type: u32 },
    /// An infinite bus with a nonzero `Theta`.
    InfiniteBusAngle { bus: u32, theta: f64 },
    /// A slack or PV bus without an apparatus to hold its voltage.
    NoApparatus { bus: u32, bus_type: u32 },
    /// A bus without an apparatus that is given a generation `PGi`/`QGi`.
    InjectionWithoutApparatus { bus: u32, p: f64, q: f64 },
    /// A load `PLi`/`QLi` at a PQ bus (its voltage, and so its impedance,
    /// is known only after the power flow).
    LoadAtPqBus { bus: u32, p: f64, q: f64 },
    /// An inductive load (`QLi > 0`): SimplusGT makes it a shunt inductor.
    InductiveLoad { bus: u32, q: f64 },
    /// A negative `PLi` (SimplusGT refuses it too).
    NegativeLoad { bus: u32, p: f64 },
    /// A line between two buses with `wC` or `G` (a branch parallel to the
    /// line, not representable).
    LineShunt { from: u32, to: u32 },
    /// A self branch with a finite `R` or `wL` (an inductor to ground).
    SelfBranchImpedance { bus: u32 },
    /// A line between two buses with `R` or `wL` NaN (open).
    OpenLine { from: u32, to: u32 },
    /// A line between two buses with `wL = 0`.
    ResistiveLine { from: u32, to: u32 },
    /// A line with a negative value or a turns ratio <= 0 (`key` is the
    /// SimplusGT key).
    LineValue { from: u32, to: u32, key: &'static str, value: f64 },
    /// A network with no slack bus and no infinite bus.
    NoSlack,
}

fn nan_or(v: f64) -> String {
    if v.is_nan() {
        "NaN".into()
    } else {
        format!("{v}")
    }
}

fn bus_type_name(t: u32) -> &'static str {
    match t {
        1 => "slack (1)",
        2 => "PV (2)",
        _ => "PQ (3)",
    }
}

impl fmt::Display for SimplusProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use SimplusProblem as S;
        match self {
            S::Excel => write!(
                f,
                "an Excel workbook; this tool reads SimplusGT's JSON: open the .json that SimplusGT writes beside the workbook (Excel2Json) instead"
            ),
            S::Expected { expected } => write!(f, "expected {expected}"),
            S::BusNumber => write!(f, "expected a bus number (a whole number from 1)"),
            S::DuplicateBus { bus } => write!(f, "bus {bus} is listed twice in Bus; supported: each BusNo once"),
            S::UnknownBus { bus } => {
                write!(f, "bus {bus} is not listed in Bus; supported: lines and apparatus at the buses Bus lists")
            }
            S::BusType { bus, value } => {
                write!(f, "bus {bus} has BusType {}; supported: 1 (slack), 2 (PV), 3 (PQ)", nan_or(*value))
            }
            S::DcBus { bus } => write!(
                f,
                "bus {bus} is a dc bus (AcDc 2); supported: ac systems only (AcDc 1 on every bus), not dc or hybrid ac-dc systems"
            ),
            S::SeveralAreas { bus, area, first } => write!(
                f,
                "bus {bus} is in area {} but the first bus in area {}; supported: one ac area",
                nan_or(*area),
                nan_or(*first)
            ),
            S::ApparatusType { bus, ty } => {
                write!(f, "apparatus Type {} at bus {bus} is not supported; supported: {SUPPORTED_TYPES}", nan_or(*ty))
            }
            S::Interlink { buses } => write!(
                f,
                "an apparatus on buses {buses} (an ac-dc interlink) is not supported; supported: one ac bus per apparatus of type {SUPPORTED_TYPES}"
            ),
            S::TwoApparatus { bus } => {
                write!(f, "bus {bus} already holds an apparatus; supported: one apparatus per bus")
            }
            S::UnknownParameter { bus, ty, key } => {
                let known = match ty {
                    0 => "J, D, wL, R, w0",
                    10 => "V_dc, C_dc, f_v_dc, wLf, R, f_pll, f_tau_pll, f_i_dq, w0",
                    _ => "wLf, Rf, wCf, wLc, Rc, Xov, Dw, fdroop, fvdq, fidq, w0",
                };
                write!(f, "the Type {ty} apparatus at bus {bus} has no parameter \"{key}\"; its parameters: {known}")
            }
            S::BadParameter { bus, key } => write!(
                f,
                "parameter {key} of the apparatus at bus {bus} is not a number; give a number (or NaN for SimplusGT's default)"
            ),
            S::FrequencyMismatch { bus, w0, w_base } => write!(
                f,
                "the apparatus at bus {bus} has w0 = {w0} rad/s but Basic.Fbase gives {w_base} rad/s; supported: every apparatus at the base frequency"
            ),
            S::InfiniteBusNotSlack { bus, bus_type } => write!(
                f,
                "the infinite bus (Type 90) at bus {bus} is a {} bus; supported: an infinite bus at the slack bus (BusType 1)",
                bus_type_name(*bus_type)
            ),
            S::InfiniteBusAngle { bus, theta } => write!(
                f,
                "the infinite bus at bus {bus} has Theta = {theta} rad; supported: an infinite bus at angle 0 (it is the angle reference)"
            ),
            S::NoApparatus { bus, bus_type } => write!(
                f,
                "bus {bus} is a {} bus without an apparatus; supported: a slack or PV bus holding an apparatus of type {SUPPORTED_TYPES}",
                bus_type_name(*bus_type)
            ),
            S::InjectionWithoutApparatus { bus, p, q } => write!(
                f,
                "bus {bus} has no apparatus but PGi = {p}, QGi = {q}; supported: a bus without an apparatus injects nothing (PGi = QGi = 0)"
            ),
            S::LoadAtPqBus { bus, p, q } => write!(
                f,
                "bus {bus} is a PQ bus with a load PLi = {p}, QLi = {q}; supported: loads at slack and PV buses (a constant impedance at the given Voltage), or as a self branch G, wC"
            ),
            S::InductiveLoad { bus, q } => write!(
                f,
                "bus {bus} has an inductive load QLi = {q} (SimplusGT makes it a shunt inductor); supported: QLi <= 0 (a shunt capacitor)"
            ),
            S::NegativeLoad { bus, p } => {
                write!(f, "bus {bus} has PLi = {p}; supported: PLi >= 0 (a passive load cannot generate)")
            }
            S::LineShunt { from, to } => write!(
                f,
                "the line from bus {from} to bus {to} has wC or G; supported: R and wL on lines between buses, wC and G on self branches (FromBus = ToBus)"
            ),
            S::SelfBranchImpedance { bus } => write!(
                f,
                "the self branch at bus {bus} has a finite R or wL (an inductor to ground); supported: self branches with R and wL \"NaN\" and G, wC"
            ),
            S::OpenLine { from, to } => write!(
                f,
                "the line from bus {from} to bus {to} has R or wL \"NaN\" (open); supported: lines with finite R >= 0 and wL > 0"
            ),
            S::ResistiveLine { from, to } => write!(
                f,
                "the line from bus {from} to bus {to} has wL = 0; supported: lines with wL > 0 (an RL line)"
            ),
            S::LineValue { from, to, key, value } => write!(
                f,
                "the line from bus {from} to bus {to} has {key} = {}; supported: R, wL (X), wC (B), G >= 0 and TurnsRatio > 0",
                nan_or(*value)
            ),
            S::NoSlack => write!(
                f,
                "no bus has BusType 1; supported: one slack bus, holding an apparatus of type {SUPPORTED_TYPES}"
            ),
        }
    }
}
