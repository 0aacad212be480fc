#include "stages/events/params.hpp"

#include <cmath>
#include <sstream>
#include "stages/common/errors.hpp"

namespace quadwalk {
namespace {

void require_positive(std::vector<std::string>& problems, const char* key, double v,
                      const char* unit) {
  if (!(std::isfinite(v) && v > 0.0)) {
    problems.push_back(std::string("events.") + key + " must be a positive number of " + unit +
                       ", got " + message_number(v));
  }
}

}  // namespace

std::vector<std::string> EventsParams::validate() const {
  std::vector<std::string> problems;
  require_positive(problems, "contact_speed_mps", contact_speed_mps, "m/s");
  require_positive(problems, "contact_height_m", contact_height_m, "metres");
  if (!(std::isfinite(stance_height_percentile) && stance_height_percentile >= 0.0 &&
        stance_height_percentile <= 50.0)) {
    problems.push_back(
        "events.stance_height_percentile must be a percentile in [0, 50] (a low one: the "
        "stance level), got " +
        message_number(stance_height_percentile));
  }
  require_positive(problems, "min_stance_s", min_stance_s, "seconds");
  require_positive(problems, "min_swing_s", min_swing_s, "seconds");
  if (!(std::isfinite(max_gap_s) && max_gap_s >= 0.0)) {
    problems.push_back("events.max_gap_s must be >= 0 seconds, got " + message_number(max_gap_s));
  }
  if (!(std::isfinite(force_margin_s) && force_margin_s >= 0.0)) {
    problems.push_back("events.force_margin_s must be >= 0 seconds, got " +
                       message_number(force_margin_s));
  }
  require_positive(problems, "min_travel_m", min_travel_m, "metres");
  if (phase_window != "after" && phase_window != "nearest") {
    problems.push_back("events.phase_window must be \"after\" or \"nearest\", got \"" +
                       phase_window + "\"");
  }
  return problems;
}

}  // namespace quadwalk
