#pragma once
// A C3D file and its plates into the load stage's Raw (markers in metres, the plates' total
// force on the animal, each plate kept), as the C3D reader (reader.cpp) does.

#include "stages/load/formats/c3d/c3d.hpp"
#include "stages/load/formats/c3d/c3d_forceplate.hpp"
#include "stages/load/raw.hpp"

namespace quadwalk {

Raw raw_from_c3d(const c3d::C3dFile& f, const c3d::PlateForces& plates);

}  // namespace quadwalk
