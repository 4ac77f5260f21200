//! The network view's downloads: the CSVs of [`crate::page::network::csv`]
//! and a PNG of every canvas.

use super::super::{js_text, App};
use crate::page::network::csv;
use crate::web::dom::{download_data_url, download_text};

impl App {
    /// Runs export `what` (`csv-net-pole`, `png-diagram`, ...).
    pub(in super::super) fn net_export(&self, what: &str) {
        let res = if let Some(id) = what.strip_prefix("png-") {
            let canvas = match id {
                "diagram" => "diagram",
                "net-pole" => "net-pole-map",
                "net-pf" => "net-pf",
                "net-bode" => "net-bode",
                _ => "net-waveforms",
            };
            match self.canvas(canvas) {
                Some(c) => {
                    c.to_data_url().and_then(|url| download_data_url(&self.doc, &format!("hvc-{canvas}.png"), &url))
                }
                None => Ok(()),
            }
        } else {
            let inner = self.inner.borrow();
            let net = &inner.net;
            let (name, text) = match what {
                "csv-net-pole" => ("hvc-network-poles.csv", csv::pole_csv(net)),
                "csv-net-pf" => ("hvc-network-participation.csv", csv::participation_csv(net)),
                "csv-net-bode" => ("hvc-network-admittance.csv", csv::admittance_csv(net)),
                _ => ("hvc-network-time-domain.csv", csv::td_csv(net)),
            };
            download_text(&self.doc, name, "text/csv", &text)
        };
        if let Err(e) = res {
            self.set_text("net-import-error", &format!("Export failed: {}.", js_text(&e)));
        }
    }
}
