#pragma once
// The load stage's declaration (stages/common/stage.hpp): the trial's files, read by the reader
// of their format, as a faithful Raw. Group /raw; docs/stages/load.md.

#include "stages/common/stage.hpp"

namespace quadwalk {

const StageDecl& load_stage();

}  // namespace quadwalk
