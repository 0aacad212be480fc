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
    h5::write_list(g, name + "_on_s", on, "s");
    h5::write_list(g, name + "_off_s", off, "s");
    h5::write_scalar(g, name + "_duty_factor", gait.foot(f).duty_factor, "1");
    h5::write_scalar(g, name + "_stance_height_m", gait.foot(f).stance_height_m, "m");
    std::vector<double> won, woff;
    for (const auto& c : gait.window_contacts[foot_index(f)]) {
      won.push_back(c.on_s);
      woff.push_back(c.off_s);
    }
    h5::write_list(g, name + "_window_on_s", won, "s");
    h5::write_list(g, name + "_window_off_s", woff, "s");
  }
  h5::write_scalar(g, "window_start_s", gait.window_start_s, "s");
  h5::write_scalar(g, "window_end_s", gait.window_end_s, "s");
  h5::write_scalar(g, "theta_hind_rad", gait.theta_hind_rad, "rad");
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

namespace {

Foot foot_from(const std::string& name) {
  for (Foot f : kAllFeet) {
    if (foot_name(f) == name) return f;
  }
  throw H5::AttributeIException("read_events", "unknown foot '" + name + "'");
}

std::vector<FootContact> contacts_from(const std::vector<double>& on,
                                       const std::vector<double>& off) {
  std::vector<FootContact> out;
  for (std::size_t i = 0; i < on.size() && i < off.size(); ++i) out.push_back({on[i], off[i]});
  return out;
}

}  // namespace

Gait read_events(const H5::Group& g) {
  Gait gait;
  gait.direction = h5::attr_string(g, "direction") == "-x" ? -1 : +1;
  for (Foot f : kAllFeet) {
    const std::string name(foot_name(f));
    FootGait& fg = gait.feet[foot_index(f)];
    fg.contacts =
        contacts_from(h5::read_list(g, name + "_on_s"), h5::read_list(g, name + "_off_s"));
    fg.duty_factor = h5::read_scalar(g, name + "_duty_factor");
    fg.stance_height_m = h5::read_scalar(g, name + "_stance_height_m");
    gait.window_contacts[foot_index(f)] = contacts_from(h5::read_list(g, name + "_window_on_s"),
                                                        h5::read_list(g, name + "_window_off_s"));
  }
  gait.H1_s = h5::read_scalar(g, "H1_s");
  gait.H2_s = h5::read_scalar(g, "H2_s");
  gait.F1_s = h5::read_scalar(g, "F1_s");
  gait.step_s = h5::read_scalar(g, "step_s");
  gait.T_s = h5::read_scalar(g, "T_s");
  gait.phase_pct = h5::read_scalar(g, "phase_pct");
  gait.V_mps = h5::read_scalar(g, "V_mps");
  gait.theta_hind_rad = h5::read_scalar(g, "theta_hind_rad");
  gait.froude = h5::read_scalar(g, "froude");
  gait.window_start_s = h5::read_scalar(g, "window_start_s");
  gait.window_end_s = h5::read_scalar(g, "window_end_s");
  gait.H1_foot = foot_from(h5::attr_string(g, "H1_foot"));
  gait.H2_foot = foot_from(h5::attr_string(g, "H2_foot"));
  gait.F1_foot = foot_from(h5::attr_string(g, "F1_foot"));
  return gait;
}

}  // namespace quadwalk
