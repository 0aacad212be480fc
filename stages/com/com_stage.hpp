#pragma once
// The COM stage's declaration (stages/common/stage.hpp): single-step integration of the
// filtered force with the paper's drift constraints. Group /com; docs/stages/com.md.

#include "stages/common/stage.hpp"

namespace quadwalk {

const StageDecl& com_stage();

}  // namespace quadwalk
