#include "stages/events/events_stage.hpp"

#include <cmath>

#include "stages/common/constants.hpp"
#include "stages/common/stage_builder.hpp"
#include "stages/events/events.hpp"
#include "stages/filter/filter.hpp"
#include "stages/load/raw.hpp"

namespace quadwalk {
namespace {

// The filtered marker of `role`, by the dog file's mapping. A missing marker is the markers
// file's fault: the error names that file (for C3D the .c3d, for QTM the marker TSV, for
// OpenSim the .trc).
const Eigen::MatrixXd& marker_for_role(const Raw& raw, const FilterOutput& filtered,
                                       const Subject& dog, const std::string& role) {
  const std::string& name = dog.markers.at(role);
  const auto idx = raw.marker_index(name);
  if (!idx) {
    std::string have;
    for (const auto& n : raw.marker_names) have += (have.empty() ? "" : ", ") + n;
    throw InputError(raw.markers_file,
                     "no marker '" + name + "' for role " + role +
                         " (markers in the file: " + (have.empty() ? std::string("none") : have) +
                         "; map roles to marker names with the dog file's markers: table)");
  }
  return filtered.markers_m[*idx];
}

Foot foot_from(const std::string& name) {
  for (Foot f : kAllFeet) {
    if (foot_name(f) == name) return f;
  }
  throw h5::Error("read events: unknown foot '" + name + "'");
}

std::string foot_text(Foot f) {
  return std::string(foot_name(f));
}

// Mean of the two feet's duty factors; one alone when the other has no complete stride.
std::optional<double> mean_of(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return std::nullopt;
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return 0.5 * (a + b);
}

h5::Layout<Gait> events_layout() {
  using G = Gait;
  h5::Layout<G> l;
  l.text_as(
      "direction", &G::direction, [](int d) { return d > 0 ? "+x" : "-x"; },
      [](const std::string& s) { return s == "-x" ? -1 : +1; }, "+x or -x");
  const std::vector<h5::Layout<G>::RecordField<FootContact>> contact_fields = {
      {"_on_s", "s", [](const FootContact& c) { return c.on_s; },
       [](FootContact& c, double v) { c.on_s = v; }},
      {"_off_s", "s", [](const FootContact& c) { return c.off_s; },
       [](FootContact& c, double v) { c.off_s = v; }}};
  for (Foot f : kAllFeet) {
    const std::string name(foot_name(f));
    const std::size_t i = foot_index(f);
    l.records<FootContact>(
        name, [i](G& g) -> std::vector<FootContact>& { return g.feet[i].contacts; }, contact_fields,
        "every contact of the foot; NaN where the record starts/ends in stance");
    l.scalar(name + "_duty_factor", "1", [i](G& g) -> double& { return g.feet[i].duty_factor; });
    l.scalar(name + "_stance_height_m", "m",
             [i](G& g) -> double& { return g.feet[i].stance_height_m; });
    l.records<FootContact>(
        name + "_window", [i](G& g) -> std::vector<FootContact>& { return g.window_contacts[i]; },
        contact_fields, "contacts overlapping the stride window");
  }
  l.scalar("window_start_s", "s", &G::window_start_s)
      .scalar("window_end_s", "s", &G::window_end_s)
      .scalar("theta_hind_rad", "rad", &G::theta_hind_rad, "Eq. 2")
      .scalar("H1_s", "s", &G::H1_s)
      .scalar("H2_s", "s", &G::H2_s)
      .scalar("F1_s", "s", &G::F1_s)
      .scalar("step_s", "s", &G::step_s)
      .scalar("T_s", "s", &G::T_s)
      .scalar("phase_pct", "%", &G::phase_pct, "Eq. 1")
      .scalar("V_mps", "m/s", &G::V_mps)
      .derived_scalar("theta_hind_deg", "deg",
                      [](const G& g) { return g.theta_hind_rad * 180.0 / pi; })
      .scalar("froude", "1", &G::froude)
      .text_as("H1_foot", &G::H1_foot, foot_text, foot_from)
      .text_as("H2_foot", &G::H2_foot, foot_text, foot_from)
      .text_as("F1_foot", &G::F1_foot, foot_text, foot_from);
  return l;
}

}  // namespace

const StageDecl& events_stage() {
  using P = EventsParams;
  using G = Gait;
  static const StageDecl decl =
      StageBuilder<P, G>("events", 4,
                         "foot contacts, analysed step, limb phase (Eq. 1), speed, theta_hind "
                         "(Eq. 2), Froude number")
          .reads({"raw", "filter"})
          .reads_dog({"hindlimb_m", "markers"})
          .param(number_param<P>("contact_speed_mps", &P::contact_speed_mps, "m/s",
                                 "foot speed below which the foot is in stance", Range::above(0)))
          .param(number_param<P>("contact_height_m", &P::contact_height_m, "m",
                                 "height band above the stance height still on the ground",
                                 Range::above(0)))
          .param(number_param<P>("stance_height_percentile", &P::stance_height_percentile, "%",
                                 "percentile of foot height taken as the stance height",
                                 Range::between(0, 50)))
          .param(number_param<P>("min_stance_s", &P::min_stance_s, "s", "debounce: shortest stance",
                                 Range::above(0)))
          .param(number_param<P>("min_swing_s", &P::min_swing_s, "s", "debounce: shortest swing",
                                 Range::above(0)))
          .param(number_param<P>("max_gap_s", &P::max_gap_s, "s", "longest marker gap bridged",
                                 Range::at_least(0)))
          .param(number_param<P>("force_margin_s", &P::force_margin_s, "s",
                                 "force record margin around the step", Range::at_least(0)))
          .param(number_param<P>("min_travel_m", &P::min_travel_m, "m",
                                 "least trunk travel to trust the direction", Range::above(0)))
          .param(choice_param<P>(
              "phase_window", &P::phase_window, {"after", "nearest"},
              [](const std::string& s) { return s; },
              [](const std::string& s) -> std::optional<std::string> {
                if (s == "after" || s == "nearest") return s;
                return std::nullopt;
              },
              "which fore-foot contact is F1 in Eq. 1"))
          .compute([](const StageContext& c, const StageData& in, const P& p) {
            const auto& raw = in.get<Raw>("raw");
            const auto& filtered = in.get<FilterOutput>("filter");
            EventsInput ein;
            ein.marker_rate_hz = raw.marker_rate_hz;
            ein.marker_t0_s = raw.marker_t0_s;
            ein.trunk_m = marker_for_role(raw, filtered, *c.dog, "trunk");
            ein.LH_m = marker_for_role(raw, filtered, *c.dog, "LH");
            ein.RH_m = marker_for_role(raw, filtered, *c.dog, "RH");
            ein.LF_m = marker_for_role(raw, filtered, *c.dog, "LF");
            ein.RF_m = marker_for_role(raw, filtered, *c.dog, "RF");
            ein.force_t0_s = raw.force_t0_s;
            ein.force_t_end_s = raw.force_t_end_s();
            ein.hindlimb_m = c.dog->hindlimb_m;
            return run_events(ein, p);
          })
          .layout(events_layout())
          .text_column("direction", "+x or -x: the direction of travel",
                       [](const G& g) { return std::string(g.direction > 0 ? "+x" : "-x"); })
          .column("V_mps", "m/s", "mean speed over the step", [](const G& g) { return g.V_mps; })
          .column("T_s", "s", "stride period", [](const G& g) { return g.T_s; })
          .column("phase_pct", "%", "limb phase (Eq. 1)", [](const G& g) { return g.phase_pct; })
          .column("theta_hind_deg", "deg", "hind-leg sweep angle (Eq. 2)",
                  [](const G& g) { return g.theta_hind_rad * 180.0 / pi; })
          .column("froude", "1", "V^2 / (g L_hind)", [](const G& g) { return g.froude; })
          .column("duty_factor_hind", "1", "mean duty factor of the hind feet",
                  [](const G& g) {
                    return mean_of(g.foot(Foot::LH).duty_factor, g.foot(Foot::RH).duty_factor);
                  })
          .column("duty_factor_fore", "1", "mean duty factor of the fore feet",
                  [](const G& g) {
                    return mean_of(g.foot(Foot::LF).duty_factor, g.foot(Foot::RF).duty_factor);
                  })
          .build();
  return decl;
}

}  // namespace quadwalk
