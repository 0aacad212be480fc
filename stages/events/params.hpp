#pragma once
// Parameters of the events stage (foot contacts, analysed step, phase, speed),
// with their defaults. Config keys are the member names under `events:`.
// docs/stages/events.md explains each choice.

#include <string>
#include <vector>

namespace quadwalk {

struct EventsParams {
  // A foot is in stance while its marker's horizontal speed is below this
  // (m/s) AND it is within contact_height_m of its stance height. 0.2 m/s is
  // 15x the horizontal speed noise that 1 mm marker noise leaves after the
  // 10 Hz marker filter (0.013 m/s rms, 0.046 m/s peak over 100 s), above the
  // slow creep of a rolling paw, and far below swing speeds (>= 1 m/s even in
  // slow walks). After the 10 Hz filter no speed threshold meets the true
  // contact exactly: the crossing lands within 0.3 frame of it for a
  // moderate 1 m/s walk, up to ~3 frames off for slower or faster walks and
  // ~8 for a foot that settles very gently. The bias is common to all feet
  // and cancels in phase and T (docs/stages/events.md, measured table).
  double contact_speed_mps = 0.2;
  // Height band above the foot's stance height (m) that still counts as on
  // the ground. 2 cm absorbs paw roll and marker wobble in stance but rejects
  // a foot that slows down mid-air at the top of its swing.
  double contact_height_m = 0.02;
  // The stance height of each foot is this percentile (0-100) of its marker
  // height over the record: feet spend ~60% of the time in stance, so a low
  // percentile is a stance sample that neither noise minima nor the swing
  // can move much.
  double stance_height_percentile = 10.0;
  // Debounce: stance or swing phases shorter than these (s) between two
  // phases of the other kind are merged into their neighbours. Real stances
  // and swings of walking dogs last >= 0.2 s; noise flickers last frames.
  double min_stance_s = 0.05;
  double min_swing_s = 0.05;
  // Missing-marker gaps (NaN) up to this long (s) are bridged: a stance (or
  // swing) on both sides continues through the gap, and a change of state
  // inside it is timed by interpolating across the gap. Longer gaps end the
  // record there: the contact before gets no off time, the one after no on
  // time.
  double max_gap_s = 0.1;
  // The analysed step H1..H2 must lie inside the force record with this
  // margin (s) on both sides, so filter edge effects stay out of the step.
  double force_margin_s = 0.1;
  // The trunk marker's net displacement along x over the record must be at
  // least this (m) for the direction of travel to be trusted.
  double min_travel_m = 0.05;
  // Which fore-foot contact is F1 in the limb phase (Eq. 1):
  //  "after"   the first fore-foot contact at or after H1 (phase in [0, 50) %),
  //            the paper's "first front foot at phi %" reading;
  //  "nearest" the fore-foot contact nearest H1, before or after (phase in
  //            [-25, 25] %), as in the paper's Fig. 5 axis.
  std::string phase_window = "after";

  std::vector<std::string> validate() const;
};

}  // namespace quadwalk
