//! Export and import: the CSV, PNG and scenario-JSON downloads (the export
//! buttons and the readouts' per-mode JSON links), and loading a scenario
//! file (`#import-file`). Reads the page state and results; changes them
//! only on import.

use super::{js_text, App};
use crate::csv::samples_to_csv;
use crate::model::mode::Mode;
use crate::model::scenario::Scenario;
use crate::page::catalogue::Affects;
use crate::page::network::csv::admittance_fields;
use crate::web::dom::{download_data_url, download_text};
use num_complex::Complex64;
use wasm_bindgen::JsCast;
use web_sys::Element;

impl App {
    pub(super) fn on_readout_click(&self, e: web_sys::Event) {
        let Some(t) = e.target().and_then(|t| t.dyn_into::<Element>().ok()) else { return };
        let Some(i) = t.get_attribute("data-export-mode").and_then(|v| v.parse::<usize>().ok()) else { return };
        if i < 4 {
            let (name, mode) = Mode::PAPER[i];
            let sc = self.inner.borrow().st.scenario(mode);
            let _ = download_text(
                &self.doc,
                &format!("hvc-{}.json", name.to_lowercase()),
                "application/json",
                &sc.to_json(),
            );
        }
    }

    pub(super) fn export(&self, what: &str) {
        let res = match what {
            "json" => {
                let inner = self.inner.borrow();
                let mode = inner.st.shown_modes().first().map(|m| m.2).unwrap_or(Mode::GFL);
                let sc = inner.st.scenario(mode);
                download_text(&self.doc, &format!("hvc-{mode}.json").to_lowercase(), "application/json", &sc.to_json())
            }
            "pole" => download_text(&self.doc, "hvc-poles.csv", "text/csv", &self.pole_csv()),
            "bode" => download_text(&self.doc, "hvc-bode.csv", "text/csv", &self.bode_csv()),
            "td" => download_text(&self.doc, "hvc-time-domain.csv", "text/csv", &self.td_csv()),
            "pf" => download_text(&self.doc, "hvc-participation.csv", "text/csv", &self.pf_csv()),
            png => {
                let canvas = match png {
                    "png-pole" => &self.pole,
                    "png-bode" => &self.bode,
                    "png-td" => &self.td,
                    _ => &self.pf,
                };
                canvas
                    .to_data_url()
                    .and_then(|url| download_data_url(&self.doc, &format!("hvc-{}.png", &png[4..]), &url))
            }
        };
        if let Err(e) = res {
            self.set_text("export-error", &format!("Export failed: {}.", js_text(&e)));
        }
    }

    fn pole_csv(&self) -> String {
        let inner = self.inner.borrow();
        let mut s =
            String::from("# poles at the current Zg, then the loci\nkind,mode,zg_pu,branch,re_1_per_s,im_rad_per_s\n");
        for (i, name, _) in inner.st.shown_modes() {
            if let Some(Ok(n)) = &inner.slots[i].now {
                for z in &n.eigs {
                    s.push_str(&format!("current,{name},{},,{},{}\n", inner.st.sc.zg, z.re, z.im));
                }
            }
            if let Some(l) = &inner.slots[i].locus {
                for (b, br) in l.branches.iter().enumerate() {
                    for (zg, z) in l.zgs.iter().zip(br) {
                        if let Some(z) = z {
                            s.push_str(&format!("locus,{name},{zg},{b},{},{}\n", z.re, z.im));
                        }
                    }
                }
            }
        }
        s
    }

    fn bode_csv(&self) -> String {
        let inner = self.inner.borrow();
        let mut s = String::from("mode,f_dq_hz,Ydd_re_pu,Ydd_im_pu,Ydq_re_pu,Ydq_im_pu,Yqd_re_pu,Yqd_im_pu,Yqq_re_pu,Yqq_im_pu,Yplus_re_pu,Yplus_im_pu,Yminus_re_pu,Yminus_im_pu\n");
        for (i, name, _) in inner.st.shown_modes() {
            if let Some(Ok((pts, zbase))) = &inner.slots[i].bode {
                for p in pts {
                    let y = p.y_dq * Complex64::new(*zbase, 0.0);
                    s.push_str(&format!("{name},{},{}\n", p.f_hz, admittance_fields(&y)));
                }
            }
        }
        s
    }

    fn td_csv(&self) -> String {
        let inner = self.inner.borrow();
        let mut s = String::new();
        for (i, name, _) in inner.st.shown_modes() {
            if let Some(Ok(run)) = &inner.slots[i].td {
                let csv = samples_to_csv(&run.samples);
                let mut lines = csv.lines();
                if s.is_empty() {
                    if let Some(h) = lines.next() {
                        s.push_str(&format!("mode,{h}\n"));
                    }
                } else {
                    lines.next();
                }
                for l in lines {
                    s.push_str(&format!("{name},{l}\n"));
                }
            }
        }
        s
    }

    fn pf_csv(&self) -> String {
        let inner = self.inner.borrow();
        let mut s = String::from("mode,re_1_per_s,im_rad_per_s,state,participation\n");
        if let Some((i, z)) = inner.selected {
            if let Some(Ok(n)) = &inner.slots[i].now {
                if let Some(m) = n.nearest(z) {
                    for (st, f) in &m.participation {
                        s.push_str(&format!("{},{},{},{st},{f}\n", Mode::PAPER[i].0, m.eigenvalue[0], m.eigenvalue[1]));
                    }
                }
            }
        }
        s
    }

    pub(super) fn on_import(&self) {
        let Some(input) = self.input("import-file") else { return };
        let read = crate::web::dom::read_chosen_file(&input, |name, text| {
            if let Some(app) = App::global() {
                app.import_text(&name, &text);
            }
        });
        if let Err(msg) = read {
            self.set_text("import-error", &msg);
        }
    }

    /// Applies a scenario file's text, or says what is wrong with it.
    pub fn import_text(&self, name: &str, text: &str) {
        match Scenario::from_json(text) {
            Ok(sc) => {
                self.inner.borrow_mut().st.apply_scenario(&sc);
                self.set_text("import-error", "");
                self.set_text("import-status", &format!("Loaded {} ({}).", name, sc.mode));
                self.refresh_controls(None);
                self.recompute(Affects::Model);
                self.schedule_deferred();
            }
            Err(e) => {
                self.set_text("import-status", "");
                self.set_text("import-error", &format!("{name} was not loaded: {e}."));
            }
        }
    }
}
