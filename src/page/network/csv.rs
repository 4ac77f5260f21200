//! The network view's CSV downloads, as text: the poles and loci, the
//! selected pole's participation, the bus admittances and the waveforms
//! (`web/app/net/export.rs` saves them and the canvases' PNGs).

use super::present::dominant;
use super::view::NetView;
use crate::analysis::admittance::complex_vector;
use nalgebra::Matrix2;
use num_complex::Complex64;
use std::fmt::Write;

/// The CSV fields of a 2x2 admittance: `Ydd, Ydq, Yqd, Yqq, Y+, Y-`, each
/// as real and imaginary part.
pub fn admittance_fields(y: &Matrix2<Complex64>) -> String {
    let (yp, ym) = complex_vector(y);
    [y[(0, 0)], y[(0, 1)], y[(1, 0)], y[(1, 1)], yp, ym]
        .iter()
        .map(|z| format!("{},{}", z.re, z.im))
        .collect::<Vec<_>>()
        .join(",")
}

/// The poles at the current value with the device leading each, then
/// the loci over the parameter.
pub fn pole_csv(net: &NetView) -> String {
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

/// The selected pole's participation, by device then by state.
pub fn participation_csv(net: &NetView) -> String {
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

/// The admittances at the chosen bus: the device there and the rest of
/// the system, in pu of the system base.
pub fn admittance_csv(net: &NetView) -> String {
    let mut s = format!(
        "# admittances at bus {} in pu of the system base, bus-voltage frame\nf_hz,who,ydd_re,ydd_im,ydq_re,ydq_im,yqd_re,yqd_im,yqq_re,yqq_im,yplus_re,yplus_im,yminus_re,yminus_im\n",
        net.bus
    );
    if let Some(Ok((pts, zbase))) = &net.bode {
        let zb = Complex64::new(*zbase, 0.0);
        for p in pts {
            let mut row = |who: &str, y: Matrix2<Complex64>| {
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

/// The run: per sample `t` and each device's `p, q, |v|, omega`.
pub fn td_csv(net: &NetView) -> String {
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
