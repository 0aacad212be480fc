#pragma once
// The continuous formulation of one stance segment (docs/stages/model.md): the hind angle theta
// is the state, d(theta)/dt = sqrt(2 (E - m g z(theta)) / M(theta)) from the energy equation
// with M = m |dr/dtheta|^2 + I (dbeta/dtheta)^2, integrated by SUNDIALS CVODE; the segment
// ends at a contact found by CVODE's rootfinding.

#include <vector>

#include "stages/model/linkage.hpp"

namespace quadwalk::model {

enum class SegmentEnd {
  fore_contact,  // the fore leg reaches +theta_fore: the next fore foot lands
  hind_contact,  // the hind leg reaches +theta_hind: the next hind foot lands
};

struct CvodeSegmentSpec {
  double hind_foot_m = 0, fore_foot_m = 0;
  double theta_begin_rad = 0;
  SegmentEnd end = SegmentEnd::hind_contact;
  double end_angle_rad = 0;  // theta_fore for fore_contact, theta_hind for hind_contact
  double E_J = 0;
  double I_kgm2 = 0;
  double rtol = 1e-11, atol_rad = 1e-13;
  bool record = false;  // keep (t, theta) at every internal step
};

struct CvodeSegmentResult {
  bool reached = false;  // false: no contact within the time limit (energy too low)
  double duration_s = 0;
  double theta_end_rad = 0;            // theta at the root
  std::vector<double> t_s, theta_rad;  // when recorded; begins at (0, theta_begin)
  long steps = 0;
};

// Throws NumericsError("model", ...) when a SUNDIALS call fails.
CvodeSegmentResult cvode_segment(const Morphology& m, const CvodeSegmentSpec& spec);

}  // namespace quadwalk::model
