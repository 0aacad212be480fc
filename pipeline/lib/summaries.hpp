#pragma once
// The study's summaries under OUT/summary/ (docs/spec/interface.md):
// trials.csv, table1.csv (the paper's Table 1), Fig. 4 (CR and ER against
// Froude number with per-dog quadratic fits; fig4_fits.csv), Fig. 3 for the
// study's example trials, and report.html tying them together.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/lib/config.hpp"
#include "pipeline/lib/fits.hpp"
#include "pipeline/lib/summary.hpp"

namespace quadwalk {

// What Table 1 needs of a dog (from its dog file, or a trial file's root).
struct DogInfo {
  std::string id, breed, sex;
  double mass_kg = 0.0, hindlimb_m = 0.0, back_m = 0.0, forelimb_m = 0.0;
  bool exclude_from_fig4 = false;
};

DogInfo dog_info(const DogConfig& dog);

struct StudySummary {
  std::string study;
  std::vector<DogInfo> dogs;                       // in the study's order
  std::vector<TrialSummary> trials;                // in batch order
  std::vector<std::filesystem::path> trial_files;  // OUT/<dog>/<trial>.h5, same order
  std::vector<std::string> fig3_trials;            // "dog/trial"
};

// One row of table1.csv.
struct Table1Row {
  DogInfo dog;
  int n_trials = 0;  // trials that passed
  double theta_hind_mean_deg = 0, theta_hind_sd_deg = 0, phase_mean_pct = 0, phase_sd_pct = 0;
};
std::vector<Table1Row> table1(const StudySummary& s);

// Fig. 4: which dogs are drawn and why the others are not.
struct Fig4Dog {
  std::string dog;
  bool included = true;
  std::string reason;                  // why left out
  std::vector<double> froude, cr, er;  // passed trials (cr may be shorter: trials with a CR)
  std::vector<double> froude_cr;
  std::optional<PolyFit> cr_fit, er_fit;
};
std::vector<Fig4Dog> fig4(const StudySummary& s);

// Reads every OUT/<dog>/*.h5 (sorted) into a summary, dog information from
// the trial files' root attributes.
StudySummary collect_trial_files(const std::filesystem::path& out_dir);

struct SummaryFiles {
  std::vector<std::filesystem::path> written;
  std::vector<std::string> notes;  // e.g. "gnuplot not found: ..."
};

// Writes everything under out_dir/summary/. Figures need gnuplot; without
// it the tables, figure data and gnuplot scripts are still written and a
// note says how to draw them. figures = false skips Fig. 3 and Fig. 4's
// scripts and drawings (tables and figure data are still written).
SummaryFiles write_summaries(const StudySummary& s, const std::filesystem::path& out_dir,
                             bool figures = true);

}  // namespace quadwalk
