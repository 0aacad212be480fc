#pragma once
// The model stage's HDF5 adapter: the /model group. Series over one stride
// from hind contact (t_s, hind_angle_rad, x_m, z_m, vx/vz, ax/az, Fx_N,
// Fz_N, Ep_J, Ek_J, Erot_J, P_com_W, body_angle_rad) as datasets; the contacts
// (contact_t_s, contact_is_fore, contact_gamma_rad, contact_v_before_mps,
// contact_dE_coll_J: list attributes) and the scalar attributes (Ep_amp_mod_J, Ek_amp_J, Erot_amp_J,
// E_total_J, theta_hind_rad, theta_fore_rad, phase_geom_pct,
// phase_time_pct, dE_hind_J, dE_fore_J, dE_step_J, az_min_mps2), with the
// strategy and integrator as attributes.

#include <H5Cpp.h>

#include "stages/model/model.hpp"

namespace quadwalk::model {

// `series` is the model on the time base to store (the run's own, or the
// observed stride's from sample_stride()).
void write_model(H5::Group& g, const ModelOutput& out, const StrideSeries& series);

// What the pipeline needs back from a stored /model group.
struct StoredModel {
  double Ep_amp_mod_J = 0.0, Erot_amp_J = 0.0;
  double dE_hind_J = 0.0, dE_fore_J = 0.0, dE_step_J = 0.0;
};
StoredModel read_model(const H5::Group& g);

// Eq. 7 applied to the model: d(Ep + Ek)/dt by central differences (one-
// sided at the two ends), for comparison with the observed COM power.
std::vector<double> com_power_W(const StrideSeries& s);

}  // namespace quadwalk::model
