#pragma once
// Foot contacts of one foot from its marker trajectory: the detector behind
// run_events, exposed so it can be tested on its own. docs/stages/events.md.

#include <Eigen/Core>

#include <limits>
#include <vector>

#include "stages/events/params.hpp"

namespace quadwalk {

// One stance of one foot, times in seconds on the shared clock. on_s is NaN
// when the record (or a long marker gap) starts while the foot is already on
// the ground; off_s is NaN when it ends before the foot leaves.
struct FootContact {
  double on_s = std::numeric_limits<double>::quiet_NaN();
  double off_s = std::numeric_limits<double>::quiet_NaN();
};

struct FootContacts {
  std::vector<FootContact> contacts;  // in time order
  // Robust stance height used by the height criterion (m); NaN when the
  // marker has no valid sample.
  double stance_height_m = std::numeric_limits<double>::quiet_NaN();
  long valid_samples = 0;  // samples with all three coordinates present
};

// foot_m: M x 3 positions (x fore-aft, y lateral, z up; metres) sampled at
// rate_hz, sample i at t0_s + i / rate_hz; NaN marks a missing sample.
// Stance = horizontal speed (central differences) below
// params.contact_speed_mps and height within params.contact_height_m of the
// stance height; transitions are timed to a fraction of a frame by linear
// interpolation of the crossing, then debounced and gap-bridged as
// EventsParams describes. Never throws on data (an all-NaN marker gives
// valid_samples == 0 and no contacts); the caller decides what is fatal.
// Requires rate_hz > 0, foot_m.cols() == 3 and valid params.
FootContacts detect_contacts(const Eigen::MatrixXd& foot_m, double rate_hz, double t0_s,
                             const EventsParams& params);

}  // namespace quadwalk
