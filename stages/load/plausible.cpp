#include "stages/load/plausible.hpp"

#include <cstdio>

#include "stages/common/errors.hpp"

namespace quadwalk {

void check_sampling_rate(double rate_hz, RecordKind kind, const std::string& file, long line,
                         long column, const std::string& field) {
  const bool force = kind == RecordKind::force;
  const double lo = force ? kForceRateMin_hz : kMarkerRateMin_hz;
  const double hi = force ? kForceRateMax_hz : kMarkerRateMax_hz;
  if (rate_hz >= lo && rate_hz <= hi) return;
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%s sampled at %.6g Hz (a sample every %.3g s) is not plausible: expected %g-%g "
                "Hz; is the time in seconds (not ms or us) and the rate right?",
                force ? "a force record" : "a marker record", rate_hz, 1.0 / rate_hz, lo, hi);
  throw InputError(file, buf, line, column, field);
}

}  // namespace quadwalk
