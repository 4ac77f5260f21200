//! The network view's downloads: CSV of the poles and loci, the selected
//! pole's participation, the bus admittances and the waveforms, and a PNG
//! of every canvas.

use super::super::export::admittance_fields;
use super::super::{js_text, App};
use crate::page::network::present::dominant;
use crate::web::dom::{download_data_url, download_text};
use num_complex::Complex64;
use std::fmt::Write;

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
            match self.net_canvas(canvas) {
                Some(c) => {
                    c.to_data_url().and_then(|url| download_data_url(&self.doc, &format!("hvc-{canvas}.png"), &url))
                }
                None => Ok(()),
            }
        } else {
            let (name, text) = match what {
                "csv-net-pole" => ("hvc-network-poles.csv", self.net_pole_csv()),
                "csv-net-pf" => ("hvc-network-participation.csv", self.net_pf_csv()),
                "csv-net-bode" => ("hvc-network-admittance.csv", self.net_bode_csv()),
                _ => ("hvc-network-time-domain.csv", self.net_td_csv()),
            };
            download_text(&self.doc, name, "text/csv", &text)
        };
        if let Err(e) = res {
            self.set_text("net-import-error", &format!("Export failed: {}.", js_text(&e)));
        }
    }

    /// The poles at the current value with the device leading each, then
    /// the loci over the parameter.
    fn net_pole_csv(&self) -> String {
        let inner = self.inner.borrow();
        let net = &inner.net;
        let mut s = format!(
            "# poles at {} = {}\nkind,param_value,branch,re_per_s,im_rad_per_s,freq_hz,damping,led_by\n",
            net.path,
            net.value()
        );
        if let Some(Ok(now)) = &net.now {
            for z in &now.eigs {
                let m = now.nearest(*z);
                let (f, d, o) = m.map(|m| (m.freq_hz, m.damping, dominant(m).to_string())).unwrap_or_default();
                let _ = writeln!(s, "pole,{},,{},{},{f},{d},{o}", net.value(), z.re, z.im);
            }
        }
        if let Some((_, l)) = &net.loci {
            for (b, br) in l.branches.iter().enumerate() {
                for (v, z) in l.zgs.iter().zip(br) {
                    if let Some(z) = z {
                        let _ = writeln!(s, "locus,{v},{b},{},{},,,", z.re, z.im);
                    }
                }
            }
        }
        s
    }

    fn net_pf_csv(&self) -> String {
        let inner = self.inner.borrow();
        let net = &inner.net;
        let mut s = String::from("owner_or_state,participation\n");
        if let (Some(Ok(now)), Some(z)) = (&net.now, net.selected) {
            if let Some(m) = now.nearest(z) {
                s = format!("# pole {} {:+}j 1/s\n{s}", m.eigenvalue[0], m.eigenvalue[1]);
                for (n, p) in m.participation_by_device.iter().chain(&m.participation) {
                    let _ = writeln!(s, "{n},{p}");
                }
            }
        }
        s
    }

    fn net_bode_csv(&self) -> String {
        let inner = self.inner.borrow();
        let net = &inner.net;
        let mut s = format!(
            "# admittances at bus {} in pu of the system base, bus-voltage frame\nf_hz,who,ydd_re,ydd_im,ydq_re,ydq_im,yqd_re,yqd_im,yqq_re,yqq_im,yplus_re,yplus_im,yminus_re,yminus_im\n",
            net.bus
        );
        if let Some(Ok((pts, zbase))) = &net.bode {
            let zb = Complex64::new(*zbase, 0.0);
            for p in pts {
                let mut row = |who: &str, y: nalgebra::Matrix2<Complex64>| {
                    let _ = writeln!(s, "{},{who},{}", p.f_hz, admittance_fields(&(y * zb)));
                };
                if let Some(y) = p.y_device {
                    row("device", y);
                }
                row("rest", p.y_rest);
            }
        }
        s
    }

    fn net_td_csv(&self) -> String {
        let inner = self.inner.borrow();
        let net = &inner.net;
        let mut s = String::from("t_s");
        if let Some(Ok(r)) = &net.td {
            for d in &r.devices {
                let _ = write!(s, ",{d}_p_pu,{d}_q_pu,{d}_v_pu,{d}_w_rad_per_s");
            }
            s.push('\n');
            for (k, t) in r.t.iter().enumerate() {
                let _ = write!(s, "{t}");
                for ser in &r.series {
                    let x = ser[k];
                    let _ = write!(s, ",{},{},{},{}", x[0], x[1], x[2], x[3]);
                }
                s.push('\n');
            }
        } else {
            s.push('\n');
        }
        s
    }
}
