#pragma once
// Synthetic walking dog for the events tests: four feet that stand still in
// stance and swing forward along a smooth arc, a trunk moving at V with a
// small fluctuation at step frequency, known contact times, then marker
// noise and a zero-lag low-pass like the filter stage's.

#include <array>
#include <vector>

#include "stages/events/events.hpp"

namespace quadwalk::test {

// One frame at the default marker rate (GaitSpec::rate_hz), s.
inline constexpr double kFrame = 1.0 / 240.0;

enum class SwingProfile {
  // x follows (1 - cos(pi s)) / 2 and z sin(pi s) over the swing, s in [0, 1]:
  // a half-ellipse at uniform angular rate. The foot is lifted and set down
  // vertically; its horizontal speed rises/falls linearly at the ends.
  arc,
  // x follows the minimum-jerk polynomial 10 s^3 - 15 s^4 + 6 s^5: horizontal
  // speed and acceleration both zero at lift-off and touchdown (a gentler,
  // harder-to-time contact).
  min_jerk,
};

struct GaitSpec {
  double V_mps = 1.0;
  double T_s = 0.73;  // stride period (Dog 3 of the paper: V T = 4 L sin 23.4 deg)
  double duty = 0.6;
  double phase_pct = 12.0;     // fore foot lands phase_pct % of T after the hind foot
  int direction = +1;          // +1 towards +x, -1 towards -x
  double rate_hz = 240.0;      // marker rate
  double t0_s = 0.0;           // first marker sample
  double duration_s = 2.5;     // marker record length
  double first_LH_on_s = 0.2;  // one LH contact; all others follow from T, phase
  double swing_height_m = 0.06;
  double speed_fluct = 0.05;  // trunk speed fluctuation, fraction of V, at 2/T Hz
  double noise_m = 0.001;     // Gaussian marker noise (sd), each coordinate
  unsigned seed = 20240611;
  double smooth_hz = 10.0;  // zero-lag low-pass cutoff (filtfilt_butter2); 0 = none
  SwingProfile profile = SwingProfile::arc;
  double hindlimb_m = 0.46;
  double force_t0_s = 0.0;
  double force_t_end_s = 2.5;
};

struct SyntheticGait {
  EventsInput input;
  // Every contact whose on or off lies inside the marker record (NaN where
  // outside), per foot_index.
  std::array<std::vector<FootContact>, 4> truth;
};

SyntheticGait make_gait(const GaitSpec& spec);

// Sets `frames` samples of a foot's marker to NaN starting at time t_s.
void blank(SyntheticGait& g, Foot f, double t_s, int frames);

// Marker matrix of a foot in an EventsInput (mutable).
Eigen::MatrixXd& marker(EventsInput& in, Foot f);

// The truth contact whose on (or off) time is nearest t; nullptr if none.
const FootContact* nearest_on(const std::vector<FootContact>& truth, double t);
const FootContact* nearest_off(const std::vector<FootContact>& truth, double t);

// Detected events against the truth, in marker frames.
struct EventErrors {
  double max_on_frames = 0.0;   // worst |detected on - nearest true on|
  double max_off_frames = 0.0;  // same for off
  double mean_on_frames = 0.0;  // signed means (a bias shows here)
  double mean_off_frames = 0.0;
  int detected_on = 0;
  int detected_off = 0;
  // True events more than 0.1 s inside the record with no detected event
  // within hit_frames (nearer the ends, a stance or swing cut shorter than
  // the debounce minimum is absorbed by design).
  int missed = 0;
};
EventErrors compare_events(const Gait& gait, const SyntheticGait& g, double hit_frames = 2.0);

// Zero-lag low-pass as the filter stage's default reading: a 2nd-order
// Butterworth run forward and backward with the cutoff corrected for the
// double pass (-3 dB at cutoff_hz), odd-reflection padding, steady-state
// start; in place, on each column.
void filtfilt_butter2(Eigen::MatrixXd& m, double cutoff_hz, double rate_hz);

}  // namespace quadwalk::test
