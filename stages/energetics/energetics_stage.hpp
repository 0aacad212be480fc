#pragma once
// The energetics stage's declaration (stages/common/stage.hpp): Ep, Ek, Em and COM power
// (Eq. 7) over the stride, energy recovery (Eq. 8). Group /energetics; docs/stages/energetics.md.

#include "stages/common/stage.hpp"

namespace quadwalk {

const StageDecl& energetics_stage();

}  // namespace quadwalk
