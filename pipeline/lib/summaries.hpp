#pragma once
// The study's summaries under OUT/summary/ (docs/spec/interface.md; docs/batch.md):
// trials.csv, table1.csv (the paper's Table 1), Fig. 4 (CR and ER against
// Froude number with per-dog quadratic fits; fig4_fits.csv), Fig. 3 for the
// study's example trials, and report.html tying them together.

#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/lib/config.hpp"
#include "pipeline/lib/fits.hpp"
#include "pipeline/lib/summary.hpp"
#include "pipeline/lib/uncertainty_stamp.hpp"

namespace quadwalk {

// What Table 1 needs of a dog (from its dog file, or a trial file's root).
struct DogInfo {
  std::string id, breed, sex;
  double mass_kg = 0.0, hindlimb_m = 0.0, back_m = 0.0, forelimb_m = 0.0;
  bool exclude_from_fig4 = false;
};

DogInfo dog_info(const DogConfig& dog);
// The dog's facts as one JSON object (the study record, the summaries' input hash).
nlohmann::ordered_json dog_info_json(const DogInfo& d);

struct StudySummary {
  std::string study;
  std::vector<DogInfo> dogs;                       // in the study's order
  std::vector<TrialSummary> trials;                // in batch order
  std::vector<std::filesystem::path> trial_files;  // OUT/<dog>/<trial>.h5, same order
  // Their /uncertainty stamps, where the run that made this summary knows them (TrialRun); a
  // trial without one (nullopt, or past the end) has its file read for it (StudyRun::read).
  std::vector<std::optional<UncertaintyStamp>> uncertainty_stamps;
  std::vector<std::string> fig3_trials;  // "dog/trial"
};

namespace uncertainty {
struct UncertaintyOutput;
}
// What the summaries use of the trials' /uncertainty groups: per trial of a StudySummary, in
// its order, the group read back from its file; nullptr (or past the end: an empty list) for a
// trial without one. Given explicitly, so the summaries are pure functions of in-memory data;
// a run of the study stages reads the files once (StudyRun, pipeline/lib/study_stages.hpp).
using TrialUncertainties = std::vector<const uncertainty::UncertaintyOutput*>;
// A number in the summaries' CSV files: 6 significant digits (%.6g), "" for NaN or infinity.
std::string csv_number(double v);

// Trial i's group, nullptr when it has none.
const uncertainty::UncertaintyOutput* group_of(const TrialUncertainties& u, std::size_t i);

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

// The texts of the files under OUT/summary/, each a pure function of the study: the study
// stages (pipeline/lib/study_stages.hpp) write them, and rebuild them only when what they read
// changed.
std::string trials_csv(const StudySummary& s);  // trials.csv: header, one row per trial
std::string table1_csv(const StudySummary& s, const TrialUncertainties& u);  // table1.csv

struct Fig4Texts {
  std::string fits, data, caption;  // fig4_fits.csv, fig4_data.csv, fig4_caption.txt
  // fig4_bands.csv (dog,quantity,froude,lo95,hi95: each fit's 95 % band, fig4_bootstrap); empty
  // when no trial has an /uncertainty group, and Fig. 4 then has no bands.
  std::string bands;
  std::string gnuplot_body;  // Fig. 4's script after the terminal lines; empty: no dog drawn
};
// The Froude numbers a dog's fit is drawn at (and its band given at): 51, evenly from the dog's
// smallest to its largest.
std::vector<double> fig4_grid(double froude_min, double froude_max);
Fig4Texts fig4_texts(const StudySummary& s, const TrialUncertainties& u);
// Whether Fig. 4 draws any dog (fig4_texts' gnuplot_body is not empty), without its bootstraps.
bool fig4_draws_a_dog(const StudySummary& s);

// The trials drawn as Fig. 3: those fig3_trials names that passed, in fig3_trials' order.
struct Fig3Trial {
  std::size_t trial = 0;  // index into trials and trial_files
  std::string stem;       // "fig3_<dog>_<trial>"
};
std::vector<Fig3Trial> fig3_selection(const StudySummary& s);

// What report.html shows of the figures (designated initializers; every field has a default).
struct ReportFigures {
  // false leaves out the Fig. 3 and tornado sections (no figure is drawn)
  bool figures = true;
  // the figure stems whose .svg exists; the others get a placeholder
  std::set<std::string> drawn = {};
  // the dogs with a tornado chart (tornado_dogs, pipeline/lib/tornado.hpp)
  std::vector<std::string> tornado_dogs = {};
};
// report.html: Table 1, Fig. 4 (with `f4`'s caption), Fig. 3 and the tornado charts. Every text and
// attribute value is HTML-escaped, every link URL-encoded.
std::string report_html(const StudySummary& s, const Fig4Texts& f4, const ReportFigures& shown);

}  // namespace quadwalk
