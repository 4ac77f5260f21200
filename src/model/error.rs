//! The model's typed errors, with messages a user can act on.

use std::fmt;

/// Everything that can go wrong between a scenario and a solved model.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    /// The scenario text is not valid JSON or has a wrong type; `path` names
    /// the key (`ctrl.kpi`).
    Parse { path: String, message: String },
    /// A key holds a value outside its documented range.
    OutOfRange { key: String, value: f64, expected: String },
    /// A key holds a name that is not one of the allowed choices.
    UnknownChoice { key: String, value: String, allowed: String },
    /// No steady state exists for the requested power at this grid impedance.
    Infeasible { reason: String },
    /// The equilibrium found does not satisfy `f(x0) = 0`.
    Residual { max_scaled: f64, state: String },
    /// Newton's method for a new equilibrium did not converge.
    NoEquilibrium { reason: String },
    /// A network scenario is inconsistent (unknown or duplicate names, a
    /// floating bus without C, an island, mixed conventions); `key` names
    /// the place (`lines.L2.to`, `devices.inv1.bus`), `problem` what is
    /// wrong there.
    Network { key: String, problem: NetworkProblem },
    /// The network power flow has no solution from a flat start (beyond the
    /// transfer limit, a singular Jacobian or no convergence); `devices`
    /// names the devices whose injections could not be met.
    PowerFlow { devices: Vec<String>, reason: String },
    /// A SimplusGT `UserData` file this tool cannot open; `item` names the
    /// place in that file (`Apparatus[1].Type`), `problem` what is wrong
    /// there (with its bus and what is supported).
    Simplus { item: String, problem: crate::model::simplus::error::SimplusProblem },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Parse { path, message } => {
                if path.is_empty() || path == "." {
                    write!(f, "{message}")
                } else {
                    write!(f, "{path}: {message}")
                }
            }
            ModelError::OutOfRange { key, value, expected } => {
                write!(f, "{key}: {value} is out of range ({expected})")
            }
            ModelError::UnknownChoice { key, value, allowed } => {
                write!(f, "{key}: unknown value \"{value}\" (allowed: {allowed})")
            }
            ModelError::Infeasible { reason } => write!(f, "no operating point: {reason}"),
            ModelError::Residual { max_scaled, state } => write!(
                f,
                "the operating point does not satisfy f(x0) = 0 (scaled residual {max_scaled:.2e} in {state})"
            ),
            ModelError::NoEquilibrium { reason } => write!(f, "no equilibrium found: {reason}"),
            ModelError::Network { key, problem } => write!(f, "{key}: {problem}"),
            ModelError::PowerFlow { devices, reason } => {
                if devices.is_empty() {
                    write!(f, "no power-flow solution: {reason}")
                } else {
                    write!(f, "no power-flow solution for {}: {reason}", devices.join(", "))
                }
            }
            ModelError::Simplus { item, problem } => write!(f, "{item}: {problem}"),
        }
    }
}

impl std::error::Error for ModelError {}

impl ModelError {
    /// A network error at `key`.
    pub fn network(key: impl Into<String>, problem: NetworkProblem) -> ModelError {
        ModelError::Network { key: key.into(), problem }
    }

    /// The error with `key.` (`devices.NAME`) put in front of the key it
    /// names: a device's own checks name keys relative to the device.
    pub fn under(self, key: &str) -> ModelError {
        match self {
            ModelError::OutOfRange { key: k, value, expected } => {
                ModelError::OutOfRange { key: format!("{key}.{k}"), value, expected }
            }
            ModelError::UnknownChoice { key: k, value, allowed } => {
                ModelError::UnknownChoice { key: format!("{key}.{k}"), value, allowed }
            }
            ModelError::Parse { path, message } => ModelError::Parse { path: format!("{key}.{path}"), message },
            ModelError::Infeasible { reason } => ModelError::Infeasible { reason: format!("{key}: {reason}") },
            other => other,
        }
    }
}

/// The three kinds of named network parts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// An inverter (`devices[]`).
    Device,
    /// An RL line (`lines[]`).
    Line,
    /// A bus (the grid bus, a device bus or a `buses[]` entry).
    Bus,
}

impl Part {
    /// The word a sentence uses for it (`device`, `line`, `bus`).
    pub fn noun(self) -> &'static str {
        match self {
            Part::Device => "device",
            Part::Line => "line",
            Part::Bus => "bus",
        }
    }
}

/// What is wrong with a network scenario at the key a
/// [`ModelError::Network`] names. The sentence a user reads is this
/// type's `Display`; code decides by variant and reads the fields.
#[derive(Clone, Debug, PartialEq)]
pub enum NetworkProblem {
    /// A device block's `preset` is not a string.
    PresetNotAName,
    /// A device block's `preset` is not a preset (the preset lookup's
    /// error).
    Preset(Box<ModelError>),
    /// A device, line or bus name that is empty, longer than 64
    /// characters or holds a '.' (parameter paths split at dots).
    UnusableName { name: String },
    /// Two parts of one kind share a name.
    Duplicate { part: Part, name: String },
    /// A `buses[]` entry for the grid bus.
    ShuntAtGridBus { grid: String },
    /// A shunt C at a bus whose device is in service (the device's filter
    /// capacitor is that bus's C).
    ShuntCAtDeviceBus { bus: String },
    /// A bus without a device and without C > 0.
    FloatingBusWithoutC { bus: String },
    /// A device placed on the infinite bus.
    DeviceOnGridBus { grid: String },
    /// A second device on a bus (`holder` is the one already there).
    BusTaken { bus: String, holder: String },
    /// A device's dq convention differs from the first device's.
    MixedDq { dq: String, first: String },
    /// A line end names a bus that is neither the grid bus, a device bus
    /// nor a `buses[]` entry.
    UnknownBus { bus: String },
    /// A line from a bus to itself.
    LineToItself,
    /// Two keys that give the same quantity (`Zg` and `Lg`, `Rg` and
    /// `Rg_pu`) are both given.
    BothGiven { one: &'static str, other: &'static str },
    /// A line with neither `Zg` nor `Lg`.
    NoLineImpedance,
    /// Live buses without a path to the grid bus (`buses`, in bus order);
    /// `dead` are buses of devices out of service without a shunt C, which
    /// carry nothing and so cut their lines.
    Island { buses: Vec<String>, grid: String, dead: Vec<String> },
    /// Nothing in service and no floating bus: no states.
    NoStates,
    /// A parameter path that names nothing; `hint` says what exists,
    /// `did_you_mean` the nearest existing path (a likely typo).
    NotAPath { hint: PathHint, did_you_mean: Option<String> },
    /// The step's parameter is rejected (the error of setting it).
    StepParam(Box<ModelError>),
    /// The step trips a line the network does not have.
    UnknownLine { line: String },
    /// A step that is neither a parameter step nor a line trip.
    StepShape,
    /// The step trips a line that is out of service.
    LineNotInService { line: String },
    /// A parameter step that takes parts in or out of service.
    StepChangesParts,
    /// A parameter step that switches a part of `device` on or off (its
    /// states change).
    StepChangesStates { device: String },
    /// A device block's `kind` is not one of the SimplusGT kinds.
    UnknownKind { kind: String },
    /// A key a device of SimplusGT kind `kind` does not take (`keys` are
    /// the ones it does, besides name, bus, kind, op and in_service).
    NotAKindKey { kind: &'static str, keys: String },
    /// A machine's `op` is none of `{P, Q}`, `{P, V}`, `{V, theta}`.
    MachineOpShape,
    /// Two devices are the slack.
    TwoSlacks { first: String, second: String },
    /// A `grid` key beside a slack device (a network has one or the other).
    GridWithSlack { grid: String, slack: String },
    /// A bus gives its shunt both in SI (`C`, `G`) and in pu (`G_pu`,
    /// `B_pu`).
    MixedShuntUnits { bus: String },
    /// The bus of a machine (a shunt bus) without `C > 0` or `B_pu > 0`.
    MachineBusWithoutC { bus: String, device: String },
    /// The slack device is out of service: nothing holds the angle.
    SlackOutOfService,
}

/// Why a parameter path names nothing.
#[derive(Clone, Debug, PartialEq)]
pub enum PathHint {
    /// Not a single-device path.
    SingleDevice,
    /// The network path does not start with a known group.
    Group,
    /// `lines.NAME.*` names no line.
    NoLine { name: String },
    /// Not a line key (Zg, Lg, Rg, Rg_pu).
    LineKey,
    /// `buses.NAME.*` names no `buses[]` entry.
    NoBus { name: String },
    /// Not a bus key (C, G).
    BusKey,
    /// `devices.NAME.*` names no device.
    NoDevice { name: String },
    /// Not a device key (or an op key its operating point lacks).
    DeviceKey,
    /// Not a key of a device of SimplusGT kind `kind`.
    MachineKey { kind: &'static str, keys: String },
}

impl fmt::Display for PathHint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PathHint::SingleDevice => {
                write!(f, "single-device paths: Zg, Lg, Rg, Rg_pu, base.*, filter.*, ctrl.*, delay.Td, op.P|Q|V")
            }
            PathHint::Group => write!(f, "paths start with lines., buses., devices., grid. or base."),
            PathHint::NoLine { name } => write!(f, "no line \"{name}\""),
            PathHint::LineKey => write!(f, "line keys: Zg, Lg, Rg, Rg_pu"),
            PathHint::NoBus { name } => write!(f, "no buses[] entry \"{name}\""),
            PathHint::BusKey => write!(f, "bus keys: C, G, or G_pu, B_pu for a bus given in pu"),
            PathHint::NoDevice { name } => write!(f, "no device \"{name}\""),
            PathHint::DeviceKey => {
                write!(f, "device keys: S, S_ref, filter.*, ctrl.*, delay.Td, op.P|Q|V (as its op has)")
            }
            PathHint::MachineKey { kind, keys } => {
                write!(f, "keys of a {kind} device: {keys}, op.P|Q|V|theta (as its op has)")
            }
        }
    }
}

impl fmt::Display for NetworkProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use NetworkProblem as P;
        match self {
            P::PresetNotAName => write!(f, "expected a preset name (a string)"),
            P::Preset(e) | P::StepParam(e) => write!(f, "{e}"),
            P::UnusableName { name } => write!(f, "\"{name}\" is not a usable name (1 to 64 characters, no '.')"),
            P::Duplicate { part, name } => write!(f, "duplicate {} name \"{name}\"", part.noun()),
            P::ShuntAtGridBus { grid } => write!(f, "\"{grid}\" is the grid bus; it takes no shunt"),
            P::ShuntCAtDeviceBus { .. } => write!(
                f,
                "a bus with a device in service takes no shunt C (its capacitor is the device's filter.Cf); take the C out, or the device out of service"
            ),
            P::FloatingBusWithoutC { .. } => {
                write!(f, "a bus without a device is floating and needs a shunt C > 0 (F)")
            }
            P::DeviceOnGridBus { grid } => write!(f, "a device cannot sit on the grid bus \"{grid}\""),
            P::BusTaken { bus, holder } => {
                write!(f, "bus \"{bus}\" already holds device \"{holder}\" (at most one device per bus)")
            }
            P::MixedDq { dq, first } => {
                write!(f, "\"{dq}\" differs from the first device's \"{first}\": all devices share one dq convention")
            }
            P::UnknownBus { bus } => {
                write!(f, "unknown bus \"{bus}\" (buses are the grid bus, device buses and buses[] entries)")
            }
            P::LineToItself => write!(f, "a line needs two different buses"),
            P::BothGiven { one, other } => write!(f, "give {one} or {other}, not both"),
            P::NoLineImpedance => write!(f, "a line needs Zg (pu) or Lg (H)"),
            P::Island { buses, grid, dead } => {
                let many = buses.len() > 1;
                write!(
                    f,
                    "bus{} {} {} no path to the grid bus \"{grid}\" (an island): connect {} with a line in service",
                    if many { "es" } else { "" },
                    buses.join(", "),
                    if many { "have" } else { "has" },
                    if many { "them" } else { "it" },
                )?;
                if !dead.is_empty() {
                    write!(
                        f,
                        " (bus {} carries nothing: its device is out of service and it has no shunt C in buses[])",
                        dead.join(", ")
                    )?;
                }
                Ok(())
            }
            P::NoStates => write!(
                f,
                "no device is in service and no floating bus remains: the network has no states to analyse (put a device in service)"
            ),
            P::NotAPath { hint, did_you_mean: None } => write!(f, "not a parameter path ({hint})"),
            P::NotAPath { hint, did_you_mean: Some(s) } => {
                write!(f, "not a parameter path ({hint}); did you mean {s}?")
            }
            P::UnknownLine { line } => write!(f, "no such line \"{line}\""),
            P::StepShape => write!(f, "give {{\"t\", \"param\", \"to\"}} or {{\"t\", \"trip\": LINE}}"),
            P::LineNotInService { line } => write!(f, "line \"{line}\" is not in service in this network"),
            P::StepChangesParts => write!(f, "the step changes which parts are in service; step a value instead"),
            P::StepChangesStates { device } => write!(
                f,
                "the step changes the states of {device} (a part switched on or off); start from a nonzero value instead"
            ),
            P::UnknownKind { kind } => write!(
                f,
                "unknown device kind \"{kind}\" (kinds: SG, SGT_GFM, SGT_GFL, SGT_GFL_NO_DC; no kind is the paper's inverter)"
            ),
            P::NotAKindKey { kind, keys } => write!(
                f,
                "a {kind} device takes name, bus, kind, op, in_service and its parameters {keys} (pu on the system base), not this key"
            ),
            P::MachineOpShape => {
                write!(f, "give op as {{\"P\", \"Q\"}}, {{\"P\", \"V\"}} or {{\"V\", \"theta\"}} (the slack; theta in degrees)")
            }
            P::TwoSlacks { first, second } => write!(
                f,
                "devices \"{first}\" and \"{second}\" are both the slack (op {{V, theta}}): a network has exactly one; give the other {{P, V}} or {{P, Q}}"
            ),
            P::GridWithSlack { grid, slack } => write!(
                f,
                "device \"{slack}\" is the slack (op {{V, theta}}), so the network has no infinite bus; remove the grid key (bus \"{grid}\") or give \"{slack}\" {{P, V}}"
            ),
            P::MixedShuntUnits { bus } => {
                write!(f, "bus \"{bus}\" gives its shunt in SI (C, G) and in pu (G_pu, B_pu): use one form")
            }
            P::SlackOutOfService => write!(
                f,
                "the slack device is out of service, so nothing sets the voltage and angle reference; make another machine the slack (op {{V, theta}})"
            ),
            P::MachineBusWithoutC { bus, device } => write!(
                f,
                "bus \"{bus}\" holds {device}, so it is a shunt bus and needs C > 0 (F) or B_pu > 0 in buses[]"
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(key: &str, problem: NetworkProblem) -> String {
        ModelError::network(key, problem).to_string()
    }

    #[test]
    fn network_errors_read_as_the_sentences_users_know() {
        let island = NetworkProblem::Island {
            buses: vec!["B1".into(), "B2".into()],
            grid: "grid".into(),
            dead: vec!["B3".into()],
        };
        assert_eq!(
            at("devices.gfl.bus", island),
            "devices.gfl.bus: buses B1, B2 have no path to the grid bus \"grid\" (an island): connect them with a line \
             in service (bus B3 carries nothing: its device is out of service and it has no shunt C in buses[])"
        );
        let one = NetworkProblem::Island { buses: vec!["B7".into()], grid: "grid".into(), dead: vec![] };
        assert_eq!(
            at("buses.B7", one),
            "buses.B7: bus B7 has no path to the grid bus \"grid\" (an island): connect it with a line in service"
        );
        assert_eq!(
            at("lines.L9.to", NetworkProblem::UnknownBus { bus: "nowhere".into() }),
            "lines.L9.to: unknown bus \"nowhere\" (buses are the grid bus, device buses and buses[] entries)"
        );
        assert_eq!(
            at("lines[1].name", NetworkProblem::Duplicate { part: Part::Line, name: "L1".into() }),
            "lines[1].name: duplicate line name \"L1\""
        );
        assert_eq!(
            at("devices.g5.bus", NetworkProblem::BusTaken { bus: "B1".into(), holder: "gfl".into() }),
            "devices.g5.bus: bus \"B1\" already holds device \"gfl\" (at most one device per bus)"
        );
        assert_eq!(
            at(
                "devices.x.ctrl.kpx",
                NetworkProblem::NotAPath { hint: PathHint::NoDevice { name: "x".into() }, did_you_mean: None }
            ),
            "devices.x.ctrl.kpx: not a parameter path (no device \"x\")"
        );
        assert_eq!(
            at("step", NetworkProblem::StepShape),
            "step: give {\"t\", \"param\", \"to\"} or {\"t\", \"trip\": LINE}"
        );
        assert_eq!(
            at("lines.L1.Lg", NetworkProblem::BothGiven { one: "Zg", other: "Lg" }),
            "lines.L1.Lg: give Zg or Lg, not both"
        );
        // A wrapped error reads as itself after the key.
        let inner = ModelError::OutOfRange { key: "lines.L1.Zg".into(), value: -1.0, expected: "> 0".into() };
        assert_eq!(
            at("step.param", NetworkProblem::StepParam(Box::new(inner))),
            "step.param: lines.L1.Zg: -1 is out of range (> 0)"
        );
    }

    #[test]
    fn a_device_error_moves_under_the_device_key() {
        let e = ModelError::OutOfRange { key: "ctrl.kpv".into(), value: -1.0, expected: "> 0".into() };
        assert_eq!(e.under("devices.inv2").to_string(), "devices.inv2.ctrl.kpv: -1 is out of range (> 0)");
        let n = ModelError::network("lines.L1.to", NetworkProblem::LineToItself);
        assert_eq!(n.clone().under("devices.inv2"), n, "network keys are already whole paths");
    }
}
