#pragma once
// Footfall events and the analysed step, from the (filtered) markers:
// foot-on/off of each foot, direction of travel, the step H1..H2, stride
// period T, limb phase (Eq. 1), duty factors, mean speed V, theta_hind
// (Eq. 2) and the Froude number. docs/stages/events.md.

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <limits>
#include <string_view>
#include <vector>

#include "stages/events/contacts.hpp"
#include "stages/events/params.hpp"

namespace quadwalk {

enum class Foot : int { LH = 0, RH = 1, LF = 2, RF = 3 };
inline constexpr std::array<Foot, 4> kAllFeet = {Foot::LH, Foot::RH, Foot::LF, Foot::RF};

constexpr std::size_t foot_index(Foot f) {
  return static_cast<std::size_t>(f);
}
constexpr bool is_hind(Foot f) {
  return f == Foot::LH || f == Foot::RH;
}
constexpr Foot contralateral(Foot f) {
  switch (f) {
    case Foot::LH:
      return Foot::RH;
    case Foot::RH:
      return Foot::LH;
    case Foot::LF:
      return Foot::RF;
    case Foot::RF:
      return Foot::LF;
  }
  return f;
}
std::string_view foot_name(Foot f);  // "LH", "RH", "LF", "RF"

struct EventsInput {
  double marker_rate_hz = 0.0;  // marker sample i is at marker_t0_s + i / marker_rate_hz
  double marker_t0_s = 0.0;
  // Each M x 3 (x fore-aft, y lateral, z up), metres, lab axes, low-pass
  // filtered, short gaps filled; NaN = still missing.
  Eigen::MatrixXd trunk_m, LH_m, RH_m, LF_m, RF_m;
  double force_t0_s = 0.0;  // time span covered by the force record
  double force_t_end_s = 0.0;
  double hindlimb_m = 0.0;  // L_hind of the dog (floor to hip, standing)

  // The marker of foot f.
  const Eigen::MatrixXd& foot_m(Foot f) const;
  Eigen::MatrixXd& foot_m(Foot f) {
    return const_cast<Eigen::MatrixXd&>(static_cast<const EventsInput&>(*this).foot_m(f));
  }
};

struct FootGait {
  std::vector<FootContact> contacts;  // every contact found, in time order
  // Stance time / stride time from one complete stride of this foot (the
  // one nearest the analysed stride; on-to-on preferred, else off-to-off);
  // NaN when the record holds no complete stride of this foot.
  double duty_factor = std::numeric_limits<double>::quiet_NaN();
  double stance_height_m = std::numeric_limits<double>::quiet_NaN();
};

// Everything in seconds on the shared clock; speeds and angles are in the
// direction of travel (V > 0 whichever way the dog walked).
struct Gait {
  int direction = 0;             // +1: the dog walks towards +x, -1: towards -x
  std::array<FootGait, 4> feet;  // indexed by foot_index(Foot)
  const FootGait& foot(Foot f) const { return feet[foot_index(f)]; }

  // The analysed step: hind-foot contact H1 to the next contact of the
  // contralateral hind foot H2.
  Foot H1_foot = Foot::LH;
  double H1_s = 0.0;
  Foot H2_foot = Foot::RH;
  double H2_s = 0.0;
  double step_s = 0.0;  // H2 - H1
  double T_s = 0.0;     // stride period = 2 x step (left-right symmetry)

  // Limb phase (Eq. 1): F1 is the fore-foot contact chosen by
  // EventsParams::phase_window; phase_pct = 100 (F1 - H1) / T, positive when
  // the fore foot lands after the hind foot.
  Foot F1_foot = Foot::LF;
  double F1_s = 0.0;
  double phase_pct = 0.0;

  double V_mps = 0.0;           // trunk |x(H2) - x(H1)| / (H2 - H1)
  double theta_hind_rad = 0.0;  // asin(V T / (4 L_hind)) (Eq. 2)
  double froude = 0.0;          // V^2 / (g L_hind)

  // The stride window [H1, H1 + T] and, per foot, every contact that
  // overlaps it (unclipped; on/off may lie outside the window), for the
  // foot-contact bars that show double and triple support.
  double window_start_s = 0.0;
  double window_end_s = 0.0;
  std::array<std::vector<FootContact>, 4> window_contacts;
};

using EventsOutput = Gait;

// Throws NumericsError("events", ...) when the input is malformed, a marker
// has no valid sample, a foot never contacts, the direction of travel is
// undetermined, no step fits in the force record with the margin, or
// Eq. 2 has no solution. Throws NumericsError too on invalid params (the
// pipeline validates them earlier with EventsParams::validate()).
Gait run_events(const EventsInput& in, const EventsParams& params = {});

}  // namespace quadwalk
