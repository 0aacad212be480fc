#pragma once
// OUT/summary/uncertainty.csv: the intervals of every trial's /uncertainty group
// (docs/stages/uncertainty.md), one row per trial, quantity and source.

#include <array>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/lib/summaries.hpp"
#include "pipeline/lib/uncertainty_stamp.hpp"
#include "stages/uncertainty/uncertainty.hpp"

namespace quadwalk {

// The group read back through the stage's layout; nullopt when the file has none.
std::optional<uncertainty::UncertaintyOutput> read_trial_uncertainty(
    const std::filesystem::path& h5_file);

// An interval not computed (its CSV fields empty).
inline constexpr std::pair<double, double> kNoInterval = {std::numeric_limits<double>::quiet_NaN(),
                                                          std::numeric_limits<double>::quiet_NaN()};

// Whether a passed trial of `dog` has an /uncertainty group: the dog's uncertainty analysis is
// on. Table 1's and Fig. 4's bootstraps are part of that analysis (issue 17: a run without it
// costs what it cost before it), so without it their intervals are left empty.
bool dog_has_draws(const StudySummary& s, const TrialUncertainties& u, const std::string& dog);

// Table 1's bootstrap columns of one dog: the 95 % intervals of its mean theta_hind and phase
// (uncertainty::bootstrap_mean_interval over its passed trials, each with its own draws when
// its file has an /uncertainty group).
struct Table1Bootstrap {
  std::pair<double, double> theta_hind_deg = kNoInterval, phase_pct = kNoInterval;
};
Table1Bootstrap table1_bootstrap(const StudySummary& s, const TrialUncertainties& u,
                                 const std::string& dog);

// Fig. 4's bootstrap of one dog's quadratic fit of `quantity` (ER or CR) against Froude: 1,000
// resamples of its trials with replacement, each resampled trial giving one of its own draws
// (the same draw for its Froude number and the quantity; its values when it has no draws),
// each resample fitted again. The 2.5/97.5 % quantiles of each coefficient, of the Froude
// number of the fit's maximum (over the resamples whose fit has one, c2 < 0; NaN unless at
// least 97.5 % of them have one), of the fit's slope at the middle of the dog's Froude range
// [froude_min, froude_max] (c1 + 2 c2 x_mid: its mean slope over the range), and the fit's 95 %
// pointwise confidence band: at each Froude number of fig4_grid(froude_min, froude_max), the
// 2.5/97.5 % quantiles of the resampled fits' values there. Resamples with fewer than three
// distinct Froude numbers are skipped.
struct FitBootstrap {
  std::array<std::pair<double, double>, 3> coeffs = {kNoInterval, kNoInterval, kNoInterval};
  std::pair<double, double> froude_at_max = kNoInterval, slope_mid = kNoInterval;
  // Empty without draws (the band would be the trials' scatter alone: not drawn, Fig. 4 as it
  // was) or when no resample was fitted.
  std::vector<double> band_froude, band_lo95, band_hi95;
  int resamples = 0;        // fitted
  bool with_draws = false;  // some trial gave its own draws (it has an /uncertainty group)
};
FitBootstrap fig4_bootstrap(const StudySummary& s, const TrialUncertainties& u,
                            const std::string& dog, const std::string& quantity, double froude_min,
                            double froude_max);

// The header: dog,trial,quantity,estimate,mean,sd,lo95,hi95,source.
std::string uncertainty_csv_header();
// Every passed trial with the group: per quantity a `measurement` row, a `processing` row when
// processing choices were varied, and a `total` row (the two combined; the measurement
// interval alone when processing was not varied).
std::string uncertainty_csv(const StudySummary& s, const TrialUncertainties& u);

}  // namespace quadwalk
