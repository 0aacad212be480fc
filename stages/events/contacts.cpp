#include "stages/events/contacts.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

#include "stages/common/constants.hpp"
#include "stages/common/order_statistics.hpp"

namespace quadwalk {
namespace {

// Linear-interpolated percentile (0-100) of a non-empty sample.
double percentile(std::vector<double> v, double pct) {
  return interpolated_quantile(std::move(v), pct / 100.0);
}

// A maximal stretch of one state (stance or swing). An edge is the start of
// the record, its end, or a gap too long to bridge: nothing is known beyond
// it, so the boundary there is not an event.
struct Run {
  bool stance = false;
  double start_s = 0.0;
  double end_s = 0.0;
  bool start_edge = false;
  bool end_edge = false;
  double evidence = 0.0;  // integral of |margin| over the run (s): how clearly it is this state
  double duration() const { return end_s - start_s; }
};

// Removes runs too short to be real (noise flicker, filter ringing, a brief
// pause). Among the too-short runs the least convincing one (smallest
// integral of |margin|) goes first: next to a transition a flicker and the
// true stance (or swing) remnant beside it can both be short, and removing
// the remnant would move the event to the flicker. An interior run merges
// its two neighbours into one; an edge run is absorbed by its only
// neighbour, which then becomes the edge (no event is invented there).
void debounce(std::vector<Run>& runs, const EventsParams& p) {
  while (runs.size() > 1) {
    std::size_t worst = runs.size();
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const double min_len = runs[i].stance ? p.min_stance_s : p.min_swing_s;
      if (runs[i].duration() < min_len &&
          (worst == runs.size() || runs[i].evidence < runs[worst].evidence)) {
        worst = i;
      }
    }
    if (worst == runs.size()) return;
    if (worst == 0) {
      runs[1].start_s = runs[0].start_s;
      runs[1].start_edge = runs[0].start_edge;
      runs.erase(runs.begin());
    } else if (worst == runs.size() - 1) {
      runs[worst - 1].end_s = runs[worst].end_s;
      runs[worst - 1].end_edge = runs[worst].end_edge;
      runs.pop_back();
    } else {
      runs[worst - 1].end_s = runs[worst + 1].end_s;
      runs[worst - 1].end_edge = runs[worst + 1].end_edge;
      runs[worst - 1].evidence += runs[worst + 1].evidence;
      const auto first = runs.begin() + static_cast<std::ptrdiff_t>(worst);
      runs.erase(first, first + 2);
    }
  }
}

}  // namespace

FootContacts detect_contacts(const Eigen::MatrixXd& foot_m, double rate_hz, double t0_s,
                             const EventsParams& p) {
  FootContacts out;
  const Eigen::Index n = foot_m.rows();
  const double dt = 1.0 / rate_hz;
  auto time_of = [&](Eigen::Index i) { return t0_s + static_cast<double>(i) * dt; };

  // Column by column (the matrix is column-major): x, y and z of sample i are x[i], y[i], z[i].
  const double* x = foot_m.col(0).data();
  const double* y = foot_m.col(1).data();
  const double* z = foot_m.col(2).data();
  std::vector<char> valid(static_cast<std::size_t>(n), 0);
  std::vector<double> heights;
  heights.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    // Through the three column pointers: indexing the matrix reloaded its data pointer at every
    // sample (the stores below could, as far as the compiler knew, have changed it).
    if (std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(z[i])) {
      valid[static_cast<std::size_t>(i)] = 1;
      heights.push_back(z[i]);
    }
  }
  out.valid_samples = static_cast<long>(heights.size());
  if (heights.empty()) return out;
  const double z_stance = percentile(std::move(heights), p.stance_height_percentile);
  out.stance_height_m = z_stance;

  // Stance margin per sample: < 0 in stance, > 0 in swing. Taking the larger
  // of the two normalised criteria makes "slow AND low" one continuous
  // quantity whose zero crossing can be interpolated like the speed's.
  std::vector<double> margin(static_cast<std::size_t>(n), kNaN);
  auto is_valid = [&](Eigen::Index i) {
    return i >= 0 && i < n && valid[static_cast<std::size_t>(i)] != 0;
  };
  // Multiplications by these reciprocals, not divisions: four divisions a sample made the
  // loop wait on the divider (events stage version 4; the margins move by an ulp).
  const double per_2dt = 1.0 / (2.0 * dt), per_dt = 1.0 / dt;
  const double per_speed = 1.0 / p.contact_speed_mps, per_height = 1.0 / p.contact_height_m;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!is_valid(i)) continue;
    const bool prev = is_valid(i - 1);
    const bool next = is_valid(i + 1);
    double vx, vy;
    if (prev && next) {  // central difference where both neighbours exist
      vx = (x[i + 1] - x[i - 1]) * per_2dt;
      vy = (y[i + 1] - y[i - 1]) * per_2dt;
    } else if (next) {  // one-sided at the edge of a gap or of the record
      vx = (x[i + 1] - x[i]) * per_dt;
      vy = (y[i + 1] - y[i]) * per_dt;
    } else if (prev) {
      vx = (x[i] - x[i - 1]) * per_dt;
      vy = (y[i] - y[i - 1]) * per_dt;
    } else {
      continue;  // an isolated sample has no speed
    }
    const double speed_term = std::sqrt(vx * vx + vy * vy) * per_speed;
    const double height_term = (z[i] - z_stance) * per_height;
    margin[static_cast<std::size_t>(i)] = std::max(speed_term, height_term) - 1.0;
  }

  // Runs of one state between interpolated crossings; a gap longer than
  // max_gap_s ends the current run at an edge and starts a new one.
  std::vector<Run> runs;
  Eigen::Index last = -1;
  double evidence = 0.0;  // of the run being built, stored into it when it ends
  for (Eigen::Index i = 0; i < n; ++i) {
    const double m = margin[static_cast<std::size_t>(i)];
    if (std::isnan(m)) continue;
    const bool stance = m < 0.0;
    const double missing_s = static_cast<double>(i - last - 1) * dt;
    if (last < 0 || missing_s > p.max_gap_s + 1e-9 * dt) {
      if (!runs.empty()) {
        runs.back().end_s = time_of(last);
        runs.back().end_edge = true;
        runs.back().evidence = evidence;
      }
      runs.push_back({stance, time_of(i), time_of(i), true, false, 0.0});
      evidence = 0.0;
    } else if (stance != runs.back().stance) {
      const double m_last = margin[static_cast<std::size_t>(last)];
      const double frac = m_last / (m_last - m);  // zero crossing of the margin
      const double t_cross = time_of(last) + frac * (time_of(i) - time_of(last));
      runs.back().end_s = t_cross;
      runs.back().evidence = evidence;
      runs.push_back({stance, t_cross, t_cross, false, false, 0.0});
      evidence = 0.0;
    }
    evidence += std::abs(m) * dt;
    last = i;
  }
  if (runs.empty()) return out;
  runs.back().end_s = time_of(last);
  runs.back().end_edge = true;
  runs.back().evidence = evidence;

  // Debounce each stretch between long gaps on its own: an edge is a hard
  // boundary that a merge must not cross.
  std::vector<Run> kept;
  std::size_t begin = 0;
  while (begin < runs.size()) {
    std::size_t end = begin;
    while (!runs[end].end_edge) ++end;
    std::vector<Run> piece(runs.begin() + static_cast<std::ptrdiff_t>(begin),
                           runs.begin() + static_cast<std::ptrdiff_t>(end + 1));
    debounce(piece, p);
    kept.insert(kept.end(), piece.begin(), piece.end());
    begin = end + 1;
  }

  for (const Run& r : kept) {
    if (!r.stance) continue;
    out.contacts.push_back({r.start_edge ? kNaN : r.start_s, r.end_edge ? kNaN : r.end_s});
  }
  return out;
}

}  // namespace quadwalk
