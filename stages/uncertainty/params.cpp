#include "stages/uncertainty/params.hpp"

namespace quadwalk {

std::vector<std::string> UncertaintyParams::validate() const {
  std::vector<std::string> out;
  auto range = [&](const char* name, double lo, double hi) {
    if (!(lo < hi)) {
      out.push_back(std::string("uncertainty.") + name + "_lo must be below its _hi");
    }
  };
  range("grf_cutoff", grf_cutoff_lo_hz, grf_cutoff_hi_hz);
  range("marker_cutoff", marker_cutoff_lo_hz, marker_cutoff_hi_hz);
  range("contact_speed", contact_speed_lo_mps, contact_speed_hi_mps);
  range("contact_height", contact_height_lo_m, contact_height_hi_m);
  return out;
}

}  // namespace quadwalk
