#pragma once
// The dog facts a stage may read (its morphology and the names of its markers), as the dog file
// gives them. A stage declares which of them it reads (StageDecl::reads_dog); their canonical
// text is part of that stage's config hash, so changing the mass recomputes exactly the stages
// that use it.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "stages/common/param_field.hpp"

namespace quadwalk {

struct Subject {
  std::string id;
  double mass_kg = 0.0;
  double hindlimb_m = 0.0;  // floor to hip, standing (L_hind)
  double back_m = 0.0;      // hip to shoulder (B)
  double forelimb_m = 0.0;  // floor to shoulder, standing (L_fore)
  // role (trunk, LH, RH, LF, RF) -> marker name in the trial's files
  std::map<std::string, std::string> markers = {
      {"trunk", "trunk"}, {"LH", "LH"}, {"RH", "RH"}, {"LF", "LF"}, {"RF", "RF"}};

  // Canonical "name=value" lines of the named facts ("markers" gives one line per role);
  // std::logic_error for a name that is not a Subject field (a declaration's typo).
  std::string canonical(const std::vector<std::string>& names) const {
    std::string out;
    for (const auto& n : names) {
      if (n == "mass_kg") {
        out += "dog.mass_kg=" + canonical_number(mass_kg) + "\n";
      } else if (n == "hindlimb_m") {
        out += "dog.hindlimb_m=" + canonical_number(hindlimb_m) + "\n";
      } else if (n == "back_m") {
        out += "dog.back_m=" + canonical_number(back_m) + "\n";
      } else if (n == "forelimb_m") {
        out += "dog.forelimb_m=" + canonical_number(forelimb_m) + "\n";
      } else if (n == "markers") {
        for (const auto& [role, name] : markers) out += "dog.markers." + role + "=" + name + "\n";
      } else {
        throw std::logic_error("a stage declares it reads dog field '" + n +
                               "', which Subject does not have");
      }
    }
    return out;
  }
};

}  // namespace quadwalk
