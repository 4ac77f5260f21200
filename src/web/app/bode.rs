//! Rendering the Bode plot (`#bode`): the chosen admittance entry of every
//! shown mode in pu, magnitude over phase, with the grid's 1/Zg for
//! comparison, and its `data-points` / `data-draws` attributes.

use super::{fmt_num, js_text, say_once, App};
use crate::analysis::admittance::complex_vector;
use crate::plot::lines::{draw_bode_with, BodeRanges, ChartLayers, LineSeries};
use crate::plot::palette::{mode_color, GRID};
use crate::web::canvas::{copy_canvas, draw_raw, fit_canvas, plot_scale};
use nalgebra::Matrix2;
use num_complex::Complex64;
use std::f64::consts::PI;

/// Points of one curve.
type Curve = Vec<(f64, f64)>;

impl App {
    /// Entry `which` of a 2x2 admittance in pu, or of its complex-vector form.
    fn entry(y: &Matrix2<Complex64>, which: &str) -> Complex64 {
        match which {
            "dq" => y[(0, 1)],
            "qd" => y[(1, 0)],
            "qq" => y[(1, 1)],
            "yp" => complex_vector(y).0,
            "ym" => complex_vector(y).1,
            _ => y[(0, 0)],
        }
    }

    fn bode_series(&self) -> (Vec<LineSeries>, Vec<LineSeries>, String) {
        let inner = self.inner.borrow();
        let st = &inner.st;
        let which = st.bode.as_str();
        let (mut mag, mut phase) = (Vec::new(), Vec::new());
        let mut errors = Vec::new();
        let mut grid: Option<(Curve, Curve)> = None;
        for (i, name, _) in st.shown_modes() {
            match &inner.slots[i].bode {
                Some(Ok((pts, zbase))) => {
                    let y: Vec<(f64, Complex64)> = pts
                        .iter()
                        .map(|p| (p.f_hz, Self::entry(&(p.y_dq * Complex64::new(*zbase, 0.0)), which)))
                        .collect();
                    let color = mode_color(name);
                    mag.push(LineSeries {
                        label: name.into(),
                        color,
                        points: y.iter().map(|(f, v)| (*f, v.norm())).collect(),
                        dashed: false,
                    });
                    phase.push(LineSeries {
                        label: String::new(),
                        color,
                        points: y.iter().map(|(f, v)| (*f, v.arg() * 180.0 / PI)).collect(),
                        dashed: false,
                    });
                    if grid.is_none() {
                        // Grid admittance Zg^-1 in pu, same entry.
                        let g: Vec<(f64, Complex64)> = pts
                            .iter()
                            .filter_map(|p| {
                                (p.zg_dq / Complex64::new(*zbase, 0.0))
                                    .try_inverse()
                                    .map(|yg| (p.f_hz, Self::entry(&yg, which)))
                            })
                            .collect();
                        grid = Some((
                            g.iter().map(|(f, v)| (*f, if v.norm() > 1e-12 { v.norm() } else { f64::NAN })).collect(),
                            g.iter()
                                .map(|(f, v)| (*f, if v.norm() > 1e-12 { v.arg() * 180.0 / PI } else { f64::NAN }))
                                .collect(),
                        ));
                    }
                }
                Some(Err(e)) => errors.push((name, inner.seen_in_readouts(i, e))),
                None => {}
            }
        }
        if let Some((gm, gp)) = grid {
            let label = format!("grid 1/Zg (Zg = {} pu)", fmt_num(st.sc.zg));
            if gm.iter().any(|p| p.1.is_finite()) {
                mag.push(LineSeries { label: label.clone(), color: GRID, points: gm, dashed: false });
                phase.push(LineSeries { label: String::new(), color: GRID, points: gp, dashed: false });
            }
        }
        let errors: Vec<String> =
            say_once(&errors, st.shown_modes().len()).iter().map(|(who, e)| format!("{who}: {e}.")).collect();
        (mag, phase, errors.join(" "))
    }

    /// Draws the Bode plot (the `data-*` snapshot is the caller's): its
    /// frame from the cache while the snapped axes stay the same (a drag
    /// moves the curves, rarely the axes), then the curves over it.
    pub(super) fn draw_bode(&self) {
        let (mag, phase, errors) = self.bode_series();
        let which = self.inner.borrow().st.bode.clone();
        let sym = match which.as_str() {
            "yp" => "Y+".to_string(),
            "ym" => "Y\u{2212}".to_string(),
            w => format!("Y{w}"),
        };
        let n = mag.iter().map(|s| s.points.len()).max().unwrap_or(0);
        let ranges = BodeRanges::of(&mag, &phase);
        let ratio = fit_canvas(&self.bode) * plot_scale();
        let (w, h) = (self.bode.width(), self.bode.height());
        let key = format!("{ranges:?}|{w}x{h}|{ratio}|{sym}");
        let res = if ranges.is_none() {
            // No curve: the frame says so.
            self.inner.borrow_mut().bode_frame_key.clear();
            draw_raw(&self.bode, ratio, |area, r| draw_bode_with(area, &sym, mag, phase, r, None, ChartLayers::All))
        } else {
            let mut res = Ok(());
            if key != self.inner.borrow().bode_frame_key {
                self.bode_frame.set_width(w);
                self.bode_frame.set_height(h);
                res = draw_raw(&self.bode_frame, ratio, |area, r| {
                    draw_bode_with(area, &sym, Vec::new(), Vec::new(), r, ranges, ChartLayers::Frame)
                });
                let mut inner = self.inner.borrow_mut();
                inner.bode_frame_key = if res.is_ok() { key } else { String::new() };
                inner.drawn.bode_frame_draws += 1;
            }
            res.and_then(|_| copy_canvas(&self.bode, &self.bode_frame)).and_then(|_| {
                draw_raw(&self.bode, ratio, |area, r| {
                    draw_bode_with(area, &sym, mag, phase, r, ranges, ChartLayers::Curves)
                })
            })
        };
        let msg = match res {
            Ok(()) => errors,
            Err(e) => {
                self.inner.borrow_mut().bode_frame_key.clear();
                format!("The Bode plot could not be drawn: {}. {errors}", js_text(&e))
            }
        };
        self.set_text("bode-error", &msg);
        {
            let mut inner = self.inner.borrow_mut();
            inner.drawn.bode_points = n;
            inner.drawn.bode_draws += 1;
        }
    }
}
