//! CSV writers of the front ends (CLI `--csv`, the page's CSV export).

use crate::analysis::timedomain::Sample;

/// The samples as CSV: a header row with units, then one row per sample.
pub fn samples_to_csv(samples: &[Sample]) -> String {
    let mut s = String::from(
        "t_s,P_pu,Q_pu,Vpcc_pu,w_rad_s,delta_rad,il_d_pu,il_q_pu,ig_D_pu,ig_Q_pu,vc_d_pu,vc_q_pu,\
il_a_pu,il_b_pu,il_c_pu,ig_a_pu,ig_b_pu,ig_c_pu,vc_a_pu,vc_b_pu,vc_c_pu\n",
    );
    for x in samples {
        let vals = [
            x.t,
            x.p,
            x.q,
            x.v_pcc,
            x.w,
            x.delta,
            x.il_dq[0],
            x.il_dq[1],
            x.ig_dq[0],
            x.ig_dq[1],
            x.vc_dq[0],
            x.vc_dq[1],
            x.il_abc[0],
            x.il_abc[1],
            x.il_abc[2],
            x.ig_abc[0],
            x.ig_abc[1],
            x.ig_abc[2],
            x.vc_abc[0],
            x.vc_abc[1],
            x.vc_abc[2],
        ];
        let row: Vec<String> = vals.iter().map(|v| format!("{v:.9e}")).collect();
        s.push_str(&row.join(","));
        s.push('\n');
    }
    s
}
