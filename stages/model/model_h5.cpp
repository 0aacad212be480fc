#include "stages/model/model_h5.hpp"

#include "stages/common/h5store.hpp"

namespace quadwalk::model {

std::vector<double> com_power_W(const StrideSeries& s) {
  const std::size_t n = s.t_s.size();
  std::vector<double> p(n, 0.0);
  if (n < 2) return p;
  auto em = [&](std::size_t k) { return s.Ep_J[k] + s.Ek_J[k]; };
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1;
    const std::size_t b = k + 1 == n ? n - 1 : k + 1;
    p[k] = (em(b) - em(a)) / (s.t_s[b] - s.t_s[a]);
  }
  return p;
}

void write_model(H5::Group& g, const ModelOutput& o, const StrideSeries& s) {
  const std::vector<double> P_com_W = com_power_W(s);
  h5::write_table(g, "series",
                  {{"t_s", &s.t_s, "s"},
                   {"hind_angle_rad", &s.hind_angle_rad, "rad"},
                   {"body_angle_rad", &s.body_angle_rad, "rad"},
                   {"x_m", &s.x_m, "m"},
                   {"z_m", &s.z_m, "m"},
                   {"vx_mps", &s.vx_mps, "m/s"},
                   {"vz_mps", &s.vz_mps, "m/s"},
                   {"ax_mps2", &s.ax_mps2, "m/s^2"},
                   {"az_mps2", &s.az_mps2, "m/s^2"},
                   {"Fx_N", &s.Fx_N, "N"},
                   {"Fz_N", &s.Fz_N, "N"},
                   {"Ep_J", &s.Ep_J, "J"},
                   {"Ek_J", &s.Ek_J, "J"},
                   {"Erot_J", &s.Erot_J, "J"},
                   {"P_com_W", &P_com_W, "W"}});
  std::vector<double> ct, cg, cv, cd, cf;
  for (const auto& c : o.contacts) {
    ct.push_back(c.t_s);
    cf.push_back(c.foot == Foot::hind ? 0.0 : 1.0);
    cg.push_back(c.gamma_rad);
    cv.push_back(c.v_before_mps);
    cd.push_back(c.dE_coll_J);
  }
  h5::write_list(g, "contact_t_s", ct, "s");
  h5::write_list(g, "contact_is_fore", cf, "1");
  h5::write_list(g, "contact_gamma_rad", cg, "rad");
  h5::write_list(g, "contact_v_before_mps", cv, "m/s");
  h5::write_list(g, "contact_dE_coll_J", cd, "J");
  h5::write_scalar(g, "Ep_amp_mod_J", o.Ep_amp_mod_J, "J");
  h5::write_scalar(g, "Ek_amp_J", o.Ek_amp_J, "J");
  h5::write_scalar(g, "Erot_amp_J", o.Erot_amp_J, "J");
  h5::write_scalar(g, "E_total_J", o.E_total_J, "J");
  h5::write_scalar(g, "theta_hind_rad", o.theta_hind_rad, "rad");
  h5::write_scalar(g, "theta_fore_rad", o.theta_fore_rad, "rad");
  h5::write_scalar(g, "phase_geom_pct", o.phase_geom_pct, "%");
  h5::write_scalar(g, "phase_time_pct", o.phase_time_pct, "%");
  h5::write_scalar(g, "dE_hind_J", o.dE_hind_J, "J");
  h5::write_scalar(g, "dE_fore_J", o.dE_fore_J, "J");
  h5::write_scalar(g, "dE_step_J", o.dE_step_J, "J");
  h5::write_scalar(g, "az_min_mps2", o.az_min_mps2, "m/s^2");
  h5::write_scalar(g, "I_kgm2", o.I_kgm2, "kg m^2");
  h5::set_attr(g, "strategy", to_string(o.strategy));
  h5::set_attr(g, "integrator", to_string(o.integrator));
}

StoredModel read_model(const H5::Group& g) {
  StoredModel m;
  m.Ep_amp_mod_J = h5::read_scalar(g, "Ep_amp_mod_J");
  m.Erot_amp_J = h5::read_scalar(g, "Erot_amp_J");
  m.dE_hind_J = h5::read_scalar(g, "dE_hind_J");
  m.dE_fore_J = h5::read_scalar(g, "dE_fore_J");
  m.dE_step_J = h5::read_scalar(g, "dE_step_J");
  return m;
}

}  // namespace quadwalk::model
