#pragma once
// Per-dog tornado charts of the processing choices (docs/stages/uncertainty.md): for each dog
// whose trials were processed again under each processing choice (the /uncertainty group's
// processing variations), which choice moves ER and CR most. Pure: the trials' groups are given
// (TrialUncertainties); the study stage `tornado` writes tornado.csv and draws the charts.

#include <limits>
#include <string>
#include <vector>

#include "pipeline/lib/summaries.hpp"

namespace quadwalk {

// One setting tried in place of the configured one, over one dog's trials.
struct TornadoSetting {
  std::string label;  // "filter.cutoff_hz=15", as the group's processing_labels has it
  // The mean over the dog's passed trials of the trial's change (the value under this setting
  // minus its estimate at the configured settings); NaN when no trial gave a finite one.
  double mean_change = std::numeric_limits<double>::quiet_NaN();
  int n_trials = 0;  // trials that gave a finite change
};

// One bar: a processing choice, its settings in the order they were tried (a numeric range:
// its low end first; the configured value is never tried, so a choice may have one setting).
struct TornadoBar {
  std::string choice;  // "grf_cutoff", "filter_reading", ...
  std::vector<TornadoSetting> settings;
  double effect = std::numeric_limits<double>::quiet_NaN();  // the largest |mean_change|
};

// The dogs that get a chart: those with a passed trial whose group has processing variations
// (`processing[i]` for trial i of s.trials), in the order of their first trial.
std::vector<std::string> tornado_dogs(const StudySummary& s, const std::vector<bool>& processing);
// The same, from the groups themselves.
std::vector<std::string> tornado_dogs(const StudySummary& s, const TrialUncertainties& u);

// The bars of `quantity` ("ER", "CR", any of uncertainty::kQuantities) for one dog, the largest
// effect first (equal effects in the order the choices were tried; NaN effects last).
std::vector<TornadoBar> tornado_bars(const StudySummary& s, const TrialUncertainties& u,
                                     const std::string& dog, const std::string& quantity);

// tornado.csv: dog,quantity,rank,choice,setting,n_trials,mean_change,effect; one row per
// setting, for each dog of `dogs` its ER bars then its CR bars in rank order (1: largest).
std::string tornado_csv(const StudySummary& s, const TrialUncertainties& u,
                        const std::vector<std::string>& dogs);

// The figure's file stem, "tornado_<dog>".
std::string tornado_stem(const std::string& dog);
// Its gnuplot body (after the terminal lines): ER left, CR right, bars sorted by effect, each
// setting's bar from zero to its mean change, labelled with the setting.
std::string tornado_gnuplot_body(const StudySummary& s, const TrialUncertainties& u,
                                 const std::string& dog);

}  // namespace quadwalk
