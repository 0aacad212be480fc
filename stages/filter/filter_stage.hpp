#pragma once
// The filter stage's declaration (stages/common/stage.hpp): zero-lag Butterworth low-pass of
// the force and the markers, short gaps filled first. Group /filter; docs/stages/filter.md.

#include "stages/common/stage.hpp"

namespace quadwalk {

const StageDecl& filter_stage();

}  // namespace quadwalk
