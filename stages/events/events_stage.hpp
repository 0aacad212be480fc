#pragma once
// The events stage's declaration (stages/common/stage.hpp): foot contacts, the analysed step,
// stride period, limb phase (Eq. 1), speed, theta_hind (Eq. 2), Froude number and duty factors
// from the filtered markers. Group /events (attributes only); docs/stages/events.md.

#include "stages/common/stage.hpp"

namespace quadwalk {

const StageDecl& events_stage();

}  // namespace quadwalk
