//! Old names of the one small-signal analysis, kept only so that code
//! written against them (the page and web views being rewritten in
//! parallel) compiles until the merge. To be removed at the merge of
//! issue 18: use [`crate::analysis::modal`]'s `Linearisation<S>`,
//! `ModeInfo`, `modes` and `mode`, and
//! [`crate::analysis::timedomain`]'s `SimRun<S>`, `SimOptions<D>`,
//! `Divergence` directly.

use crate::analysis::modal::{Linearisation, ModeInfo};
use crate::model::network::NetworkSystem;

/// Old name of `Linearisation<NetworkSystem>`.
pub type NetLinearisation = Linearisation<NetworkSystem>;

/// Old name of [`ModeInfo`] (which now carries the participation by device
/// for every system).
pub type NetMode = ModeInfo;

pub use crate::analysis::modal::{mode as network_mode, modes as network_modes};

/// Old name of `SimOptions<NetDisturbance>`.
pub type NetSimOptions = crate::analysis::timedomain::SimOptions<crate::analysis::timedomain::network::NetDisturbance>;

/// Old name of `SimRun<NetworkSystem>`.
pub type NetSimRun = crate::analysis::timedomain::SimRun<NetworkSystem>;

/// Old name of the one [`crate::analysis::timedomain::Divergence`].
pub type NetDivergence = crate::analysis::timedomain::Divergence;

/// Old name of [`crate::analysis::timedomain::network::DeviceSamples`].
pub type NetSample = crate::analysis::timedomain::network::DeviceSamples;
