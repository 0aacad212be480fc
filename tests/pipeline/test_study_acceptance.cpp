// Acceptance of the bundled study (issue 5, docs/validation.md): every trial
// of config/study.yaml through `run_batch`, then Table 1 against the paper,
// every trial against the truth its generator (quadwalk simulate,
// config/simulate.yaml) wrote into trial.yaml, and the Fig. 4 trends.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "pipeline/lib/batch.hpp"
#include "pipeline/lib/summaries.hpp"
#include "stages/common/h5store.hpp"
#include "tests/pipeline/trial_fixture.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::TempDir;

namespace {

// The paper's Table 1.
struct PaperDog {
  const char* id;
  const char* breed;
  const char* sex;
  double mass_kg, hindlimb_m, back_m, forelimb_m;
  int n_trials;
  double theta_mean, theta_sd, phase_mean, phase_sd;
};
constexpr PaperDog kTable1[] = {
    {"dog1", "Labrador", "male", 33.8, 0.46, 0.59, 0.48, 6, 25.3, 2.2, 16.5, 0.9},
    {"dog2", "Australian shepherd", "male", 25.3, 0.51, 0.63, 0.48, 5, 26.7, 1.2, 12.9, 1.6},
    {"dog3", "Australian shepherd", "female", 21.7, 0.46, 0.52, 0.47, 6, 23.4, 1.6, 11.6, 1.8},
    {"dog4", "Springer spaniel", "male", 18.1, 0.40, 0.53, 0.40, 8, 25.4, 1.7, 9.6, 1.6},
    {"dog5", "Bull terrier", "male", 13.0, 0.36, 0.37, 0.33, 10, 18.2, 0.9, 15.8, 1.5},
};

struct Study {
  TempDir tmp{"acceptance"};  // holds `out`; removed when the test process ends
  StudySummary summary;
  fs::path out;
  std::vector<fs::path> trial_dirs;
};

const Study& bundled_study() {
  static const Study s = [] {
    Study st;
    const StudyConfig cfg = load_run_config(fixture::source_dir() / "config/study.yaml");
    const auto jobs = study_jobs(cfg);
    BatchOptions opt;
    // ctest runs each test in its own process, possibly at once: one folder each.
    st.out = st.tmp / "out";
    opt.out_dir = st.out;
    opt.jobs = 2;
    const BatchResult r = run_batch(jobs, opt);
    std::string failures;
    for (const auto& run : r.runs) {
      if (!run.summary.ok())
        failures += run.summary.dog + "/" + run.summary.trial + " " + run.summary.status + "\n";
    }
    EXPECT_EQ(r.failed, 0) << failures;
    st.summary.study = cfg.study;
    for (const auto& d : cfg.dogs) st.summary.dogs.push_back(dog_info(d));
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      st.summary.trials.push_back(r.runs[i].summary);
      st.summary.trial_files.push_back(r.runs[i].h5_file);
      st.trial_dirs.push_back(jobs[i].trial_dir);
    }
    return st;
  }();
  return s;
}

}  // namespace

TEST(StudyAcceptance, Table1MatchesThePaper) {
  const Study& st = bundled_study();
  const auto rows = table1(st.summary);
  ASSERT_EQ(rows.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const PaperDog& p = kTable1[i];
    const Table1Row& r = rows[i];
    SCOPED_TRACE(p.id);
    std::printf(
        "table1 %s n %d theta %.2f +- %.2f (paper %.1f +- %.1f) phase %.2f +- %.2f (paper %.1f +- "
        "%.1f)\n",
        p.id, r.n_trials, r.theta_hind_mean_deg, r.theta_hind_sd_deg, p.theta_mean, p.theta_sd,
        r.phase_mean_pct, r.phase_sd_pct, p.phase_mean, p.phase_sd);
    EXPECT_EQ(r.dog.id, p.id);
    EXPECT_EQ(r.dog.breed, p.breed);
    EXPECT_EQ(r.dog.sex, p.sex);
    EXPECT_EQ(r.dog.mass_kg, p.mass_kg);
    EXPECT_EQ(r.dog.hindlimb_m, p.hindlimb_m);
    EXPECT_EQ(r.dog.back_m, p.back_m);
    EXPECT_EQ(r.dog.forelimb_m, p.forelimb_m);
    EXPECT_EQ(r.n_trials, p.n_trials);
    EXPECT_NEAR(r.theta_hind_mean_deg, p.theta_mean, 1.0);
    EXPECT_NEAR(r.phase_mean_pct, p.phase_mean, 1.0);
    EXPECT_LE(r.theta_hind_sd_deg, 1.5 * p.theta_sd);
    EXPECT_GE(r.theta_hind_sd_deg, p.theta_sd / 1.5);
    EXPECT_LE(r.phase_sd_pct, 1.5 * p.phase_sd);
    EXPECT_GE(r.phase_sd_pct, p.phase_sd / 1.5);
  }
}

TEST(StudyAcceptance, EveryTrialMatchesItsTruth) {
  const Study& st = bundled_study();
  ASSERT_EQ(st.summary.trials.size(), 35u);
  std::map<std::string, double> worst;
  auto track = [&](const std::string& k, double v) { worst[k] = std::max(worst[k], std::abs(v)); };
  h5::configure_library();
  for (std::size_t i = 0; i < st.summary.trials.size(); ++i) {
    const TrialSummary& s = st.summary.trials[i];
    const fs::path dir = st.trial_dirs[i];
    SCOPED_TRACE(s.dog + "/" + s.trial);
    ASSERT_EQ(s.status, "ok");
    const YAML::Node truth = YAML::LoadFile((dir / "trial.yaml").string())["truth"];
    auto tv = [&](const char* k) { return truth[k].as<double>(); };
    EXPECT_EQ(s.text("direction"), truth["direction"].as<std::string>());
    const double V = tv("V_mps"), ep = tv("Ep_amp_J");
    EXPECT_NEAR(*s.number("V_mps"), V, 0.01 * V);
    EXPECT_NEAR(*s.number("T_s"), tv("T_s"), 0.010);
    EXPECT_NEAR(*s.number("phase_pct"), tv("phase_pct"), 1.0);
    EXPECT_NEAR(*s.number("theta_hind_deg"), tv("theta_hind_deg"), 0.5);
    EXPECT_NEAR(*s.number("ER"), tv("ER"), 0.03);
    EXPECT_NEAR(*s.number("Ep_amp_obs_J"), ep, 0.05 * ep);
    EXPECT_LT(std::abs(*s.number("dvx_resid_mps")), 0.1);
    EXPECT_LT(std::abs(*s.number("dvz_resid_mps")), 0.1);
    EXPECT_TRUE(s.flags.find("drift") == std::string::npos) << s.flags;
    track("V_rel", *s.number("V_mps") / V - 1);
    track("T_s", *s.number("T_s") - tv("T_s"));
    track("phase_pct", *s.number("phase_pct") - tv("phase_pct"));
    track("theta_hind_deg", *s.number("theta_hind_deg") - tv("theta_hind_deg"));
    track("ER", *s.number("ER") - tv("ER"));
    track("Ep_rel", *s.number("Ep_amp_obs_J") / ep - 1);
    track("dvx_resid_mps", *s.number("dvx_resid_mps"));
    track("dvz_resid_mps", *s.number("dvz_resid_mps"));
    // Every foot-on and foot-off the events stage found, against the
    // nearest true one; each true contact inside the analysed stride found.
    h5::File f = h5::open_read(st.summary.trial_files[i].string());
    const h5::Group ev = f.open_group("events");
    const double H1 = tv("H1_s"), T = tv("T_s");
    for (const char* foot : {"LH", "RH", "LF", "RF"}) {
      const YAML::Node tc = truth["contacts"][foot];
      for (int col = 0; col < 2; ++col) {
        const std::vector<double> found =
            h5::read_list(ev, std::string(foot) + (col == 0 ? "_on_s" : "_off_s"));
        for (double t : found) {
          if (!std::isfinite(t)) continue;
          double best = 1e9;
          for (const auto& c : tc) best = std::min(best, std::abs(c[col].as<double>() - t));
          EXPECT_LT(best, 0.015) << foot << (col == 0 ? " on " : " off ") << t;
          track(col == 0 ? "foot_on_s" : "foot_off_s", best);
        }
        for (const auto& c : tc) {
          const double t = c[col].as<double>();
          if (t < H1 || t > H1 + T) continue;
          const bool hit = std::any_of(found.begin(), found.end(),
                                       [&](double x) { return std::abs(x - t) < 0.015; });
          EXPECT_TRUE(hit) << foot << " true " << (col == 0 ? "on " : "off ") << t << " not found";
        }
      }
    }
  }
  for (const auto& [k, v] : worst) std::printf("worst |error| %s %.5g\n", k.c_str(), v);
}

TEST(StudyAcceptance, Fig4Trends) {
  const Study& st = bundled_study();
  const auto dogs = fig4(st.summary);
  ASSERT_EQ(dogs.size(), 5u);
  for (std::size_t i = 0; i < 4; ++i) {
    const Fig4Dog& d = dogs[i];
    SCOPED_TRACE(d.dog);
    ASSERT_TRUE(d.included) << d.reason;
    ASSERT_TRUE(d.cr_fit && d.er_fit);
    const double lo = *std::min_element(d.froude.begin(), d.froude.end());
    const double hi = *std::max_element(d.froude.begin(), d.froude.end());
    const auto& c = d.cr_fit->coeffs;
    // The quadratic's slope is linear in Fr: negative at both ends of the
    // range means decreasing over all of it.
    EXPECT_LT(c[1] + 2 * c[2] * lo, 0.0);
    EXPECT_LT(c[1] + 2 * c[2] * hi, 0.0);
    const auto& e = d.er_fit->coeffs;
    ASSERT_LT(e[2], 0.0);  // a maximum
    const double vertex = -e[1] / (2 * e[2]);
    std::printf(
        "fig4 %s Fr %.3f..%.3f CR slope %.3f..%.3f ER max at Fr %.3f (ER %.3f) R2 %.3f %.3f\n",
        d.dog.c_str(), lo, hi, c[1] + 2 * c[2] * lo, c[1] + 2 * c[2] * hi, vertex,
        (*d.er_fit)(vertex), d.cr_fit->r2, d.er_fit->r2);
    // "inside or near the range": within a quarter of the range's width of it.
    EXPECT_GT(vertex, lo - 0.25 * (hi - lo));
    EXPECT_LT(vertex, hi + 0.25 * (hi - lo));
  }
  EXPECT_EQ(dogs[4].dog, "dog5");
  EXPECT_FALSE(dogs[4].included);
  EXPECT_NE(dogs[4].reason.find("below 0.5"), std::string::npos) << dogs[4].reason;
  EXPECT_TRUE(std::all_of(dogs[4].er.begin(), dogs[4].er.end(), [](double v) { return v < 0.5; }));
}
