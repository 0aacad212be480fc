#include "stages/uncertainty/params.hpp"

namespace quadwalk {

std::vector<std::string> UncertaintyParams::validate() const {
  std::vector<std::string> out;
  for (const ProcessingRange& r : kProcessingRanges) {
    if (!(this->*r.lo < this->*r.hi)) {
      out.push_back(std::string("uncertainty.") + r.name + "_lo must be below its _hi");
    }
  }
  return out;
}

}  // namespace quadwalk
