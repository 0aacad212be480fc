#include "stages/events/events_h5.hpp"

#include "stages/common/constants.hpp"
#include "stages/common/h5store.hpp"

namespace quadwalk {

void write_events(H5::Group& g, const Gait& gait) {
  h5::set_attr(g, "direction", std::string(gait.direction > 0 ? "+x" : "-x"));
  for (Foot f : kAllFeet) {
    const std::string name(foot_name(f));
    std::vector<double> on, off;
    for (const auto& c : gait.foot(f).contacts) {
      on.push_back(c.on_s);
      off.push_back(c.off_s);
    }
    h5::write_vector(g, name + "_on_s", on, "s");
    h5::write_vector(g, name + "_off_s", off, "s");
    h5::write_scalar(g, name + "_duty_factor", gait.foot(f).duty_factor, "1");
  }
  h5::write_scalar(g, "H1_s", gait.H1_s, "s");
  h5::write_scalar(g, "H2_s", gait.H2_s, "s");
  h5::write_scalar(g, "F1_s", gait.F1_s, "s");
  h5::write_scalar(g, "step_s", gait.step_s, "s");
  h5::write_scalar(g, "T_s", gait.T_s, "s");
  h5::write_scalar(g, "phase_pct", gait.phase_pct, "%");
  h5::write_scalar(g, "V_mps", gait.V_mps, "m/s");
  h5::write_scalar(g, "theta_hind_deg", gait.theta_hind_rad * 180.0 / pi, "deg");
  h5::write_scalar(g, "froude", gait.froude, "1");
  h5::set_attr(g, "H1_foot", std::string(foot_name(gait.H1_foot)));
  h5::set_attr(g, "H2_foot", std::string(foot_name(gait.H2_foot)));
  h5::set_attr(g, "F1_foot", std::string(foot_name(gait.F1_foot)));
}

}  // namespace quadwalk
