// The study-level uncertainty summaries from in-memory groups (no files): Fig. 4's confidence
// bands (collapsing onto the fit when every draw lies on it; narrowest near the data's mean
// Froude number; drawn only with draws), and the tornado charts' numbers (known changes give
// known, sorted bars) and their place in the report.
#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/lib/summaries.hpp"
#include "pipeline/lib/tornado.hpp"
#include "pipeline/lib/uncertainty_summary.hpp"
#include "stages/uncertainty/uncertainty.hpp"

using namespace quadwalk;
using uncertainty::UncertaintyOutput;

namespace {

constexpr std::size_t kER = 0, kCR = 1, kFroude = 5;  // uncertainty::kQuantities

// Six trials of dogA at Froude 0.10, 0.15, ..., 0.35 (mean and middle 0.225), ER given.
StudySummary six_trials(const std::vector<double>& er) {
  StudySummary s;
  s.study = "bands";
  s.dogs.push_back(DogInfo{"dogA", "", "", 20, 0.5, 0.5, 0.5, false});
  for (std::size_t i = 0; i < er.size(); ++i) {
    TrialSummary t;
    t.dog = "dogA";
    t.trial = "trial_0" + std::to_string(i + 1);
    t.status = "ok";
    t.set_number("froude", 0.1 + 0.05 * static_cast<double>(i));
    t.set_number("ER", er[i]);
    s.trials.push_back(t);
  }
  return s;
}

TrialUncertainties pointers(const std::vector<UncertaintyOutput>& groups) {
  TrialUncertainties u;
  for (const auto& g : groups) u.push_back(&g);
  return u;
}

double quadratic(double fr) {
  return 0.1 + 4.0 * fr - 8.0 * fr * fr;  // maximum 0.6 at Fr 0.25
}

}  // namespace

// Every draw of every trial lies on the same quadratic (the draws' Froude numbers jittered, so
// each is a different point of it): every resample fits that quadratic exactly, so the band
// closes on it at every Froude number of the grid.
TEST(Fig4Bands, CollapseOntoTheFitWhenEveryDrawLiesOnIt) {
  std::vector<double> er;
  for (int i = 0; i < 6; ++i) er.push_back(quadratic(0.1 + 0.05 * i));
  const StudySummary s = six_trials(er);
  std::vector<UncertaintyOutput> groups(6);
  for (int i = 0; i < 6; ++i) {
    for (int d = 0; d < 20; ++d) {
      const double fr = 0.1 + 0.05 * i + 0.001 * (d - 10) / 10.0;
      groups[i].measurement[kFroude].push_back(fr);
      groups[i].measurement[kER].push_back(quadratic(fr));
    }
  }
  const FitBootstrap b = fig4_bootstrap(s, pointers(groups), "dogA", "ER", 0.1, 0.35);
  EXPECT_TRUE(b.with_draws);
  ASSERT_EQ(b.band_froude.size(), 51u);
  EXPECT_DOUBLE_EQ(b.band_froude.front(), 0.1);
  EXPECT_DOUBLE_EQ(b.band_froude.back(), 0.35);
  for (std::size_t k = 0; k < b.band_froude.size(); ++k) {
    EXPECT_NEAR(b.band_lo95[k], quadratic(b.band_froude[k]), 1e-9) << k;
    EXPECT_NEAR(b.band_hi95[k], quadratic(b.band_froude[k]), 1e-9) << k;
  }
}

// Scattered trials, each with noisy draws: the band is a real regression band, narrowest near
// the data's mean Froude number (0.225) and wider at both ends of the range, and it holds the
// least-squares fit there.
TEST(Fig4Bands, NarrowestNearTheMeanFroudeNumber) {
  const std::vector<double> scatter = {0.03, -0.03, 0.02, -0.02, 0.03, -0.03};
  std::vector<double> er;
  for (int i = 0; i < 6; ++i) er.push_back(quadratic(0.1 + 0.05 * i) + scatter[i]);
  const StudySummary s = six_trials(er);
  std::vector<UncertaintyOutput> groups(6);
  uncertainty::NormalStream rng(7);
  for (int i = 0; i < 6; ++i) {
    for (int d = 0; d < 50; ++d) {
      groups[i].measurement[kFroude].push_back(0.1 + 0.05 * i);
      groups[i].measurement[kER].push_back(er[i] + 0.02 * rng.normal());
    }
  }
  const FitBootstrap b = fig4_bootstrap(s, pointers(groups), "dogA", "ER", 0.1, 0.35);
  ASSERT_EQ(b.band_froude.size(), 51u);
  auto width = [&](std::size_t k) { return b.band_hi95[k] - b.band_lo95[k]; };
  ASSERT_NEAR(b.band_froude[25], 0.225, 1e-12);  // the grid's middle is the trials' mean
  EXPECT_GT(width(25), 0.0);
  EXPECT_LT(width(25), width(0));
  EXPECT_LT(width(25), width(50));
  const auto fit = fig4(s)[0].er_fit;
  ASSERT_TRUE(fit);
  EXPECT_LT(b.band_lo95[25], (*fit)(0.225));
  EXPECT_GT(b.band_hi95[25], (*fit)(0.225));
}

// fig4_bands.csv and the shaded bands exist only with draws; without them the texts are those of
// no uncertainty at all (an empty list and a list of nullptr alike).
TEST(Fig4Bands, WrittenAndDrawnOnlyWithDraws) {
  std::vector<double> er;
  for (int i = 0; i < 6; ++i) er.push_back(quadratic(0.1 + 0.05 * i));
  const StudySummary s = six_trials(er);
  const Fig4Texts none = fig4_texts(s, {});
  EXPECT_TRUE(none.bands.empty());
  EXPECT_EQ(none.gnuplot_body.find("filledcurves"), std::string::npos);
  const Fig4Texts nulls = fig4_texts(s, TrialUncertainties(6, nullptr));
  EXPECT_EQ(nulls.gnuplot_body, none.gnuplot_body);
  EXPECT_EQ(nulls.caption, none.caption);
  EXPECT_TRUE(nulls.bands.empty());

  std::vector<UncertaintyOutput> groups(6);
  for (int i = 0; i < 6; ++i) {
    groups[i].measurement[kFroude] = {0.1 + 0.05 * i};
    groups[i].measurement[kER] = {er[i]};
  }
  const Fig4Texts with = fig4_texts(s, pointers(groups));
  // The header and the ER fit's 51 rows (no CR: no CR fit, no band).
  const std::string header = "dog,quantity,froude,lo95,hi95\n";
  ASSERT_EQ(with.bands.rfind(header, 0), 0u);
  EXPECT_EQ(std::count(with.bands.begin(), with.bands.end(), '\n'), 52);
  EXPECT_NE(with.bands.find("\ndogA,ER,0.1,0.42,0.42\n"), std::string::npos) << with.bands;
  EXPECT_NE(with.bands.find("\ndogA,ER,0.25,0.6,0.6\n"), std::string::npos) << with.bands;
  // The band under the points and the fit: drawn first, translucent, in the dog's colour.
  const auto band = with.gnuplot_body.find(
      "with filledcurves fs transparent solid 0.2 noborder lc rgb '#1f77b4' notitle");
  ASSERT_NE(band, std::string::npos) << with.gnuplot_body;
  EXPECT_LT(band, with.gnuplot_body.find("with points"));
  EXPECT_NE(with.caption.find("fig4_bands.csv"), std::string::npos);
  // The fits' intervals come with the analysis: without draws the fields are empty; with them
  // (one draw per trial, on the exact quadratic 0.1 + 4 Fr - 8 Fr^2) every resample's fit is
  // the quadratic itself, so each interval is the coefficient twice, and the maximum at
  // Fr = 4 / 16 = 0.25.
  EXPECT_NE(none.fits.find("\ndogA,ER,true,6,0.1,4,-8,1,0.1,0.35,,,,,,,0.25,,,,,\n"),
            std::string::npos)
      << none.fits;
  EXPECT_NE(
      with.fits.find("\ndogA,ER,true,6,0.1,4,-8,1,0.1,0.35,0.1,0.1,4,4,-8,-8,0.25,0.25,0.25,"),
      std::string::npos)
      << with.fits;
}

namespace {

// A group whose processing variations change ER and CR by the given amounts from its estimate.
UncertaintyOutput varied(double er, double cr, const std::vector<double>& er_changes,
                         const std::vector<double>& cr_changes) {
  UncertaintyOutput g;
  g.estimate[kER] = er;
  g.estimate[kCR] = cr;
  g.processing_labels =
      "filter.cutoff_hz=15;filter.cutoff_hz=35;filter.reading=fourth_order_design;"
      "events.phase_window=nearest";
  g.processing_choices = "grf_cutoff;grf_cutoff;filter_reading;phase_window";
  for (std::size_t v = 0; v < er_changes.size(); ++v) {
    g.processing[kER].push_back(er + er_changes[v]);
    g.processing[kCR].push_back(cr + cr_changes[v]);
  }
  return g;
}

StudySummary tornado_study() {
  StudySummary s;
  s.study = "tornado";
  for (const char* d : {"dogA", "dogB", "dogC"})
    s.dogs.push_back(DogInfo{d, "", "", 20, 0.5, 0.5, 0.5, false});
  for (const char* d : {"dogA", "dogA", "dogA", "dogB", "dogC"}) {
    TrialSummary t;
    t.dog = d;
    t.trial = "trial_0" + std::to_string(s.trials.size() + 1);
    t.status = "ok";
    s.trials.push_back(t);
  }
  s.trials[2].status = "failed: no step";  // its group (there should be none) is ignored
  return s;
}

}  // namespace

// dogA's two passed trials: mean changes by hand. ER: grf 15 (0.02 + 0.04) / 2 = 0.03, grf 35
// (-0.01 - 0.01) / 2 = -0.01, reading (0.09 + 0.03) / 2 = 0.06, phase_window 0 (the second
// trial's variation failed: one trial). Effects 0.06 > 0.03 > 0. CR: only phase_window moves
// it, (0.1 + 0.2) / 2 = 0.15, then the zero effects in the order tried.
TEST(Tornado, BarsAreTheDogsMeanChangesSortedByEffect) {
  const StudySummary s = tornado_study();
  const double nan = std::nan("");
  std::vector<UncertaintyOutput> groups = {
      varied(0.6, 0.5, {0.02, -0.01, 0.09, 0.0}, {0, 0, 0, 0.1}),
      varied(0.7, 0.4, {0.04, -0.01, 0.03, nan}, {0, 0, 0, 0.2}),
      varied(0.7, 0.4, {1, 1, 1, 1}, {1, 1, 1, 1}),  // the failed trial's
      UncertaintyOutput{},                           // dogB: draws, no processing variations
  };
  TrialUncertainties u = pointers(groups);  // dogC: no group at all (past the list's end)

  EXPECT_EQ(tornado_dogs(s, u), std::vector<std::string>{"dogA"});
  const auto er = tornado_bars(s, u, "dogA", "ER");
  ASSERT_EQ(er.size(), 3u);
  EXPECT_EQ(er[0].choice, "filter_reading");
  EXPECT_NEAR(er[0].effect, 0.06, 1e-12);
  ASSERT_EQ(er[0].settings.size(), 1u);
  EXPECT_EQ(er[0].settings[0].n_trials, 2);
  EXPECT_EQ(er[1].choice, "grf_cutoff");
  ASSERT_EQ(er[1].settings.size(), 2u);
  EXPECT_EQ(er[1].settings[0].label, "filter.cutoff_hz=15");
  EXPECT_NEAR(er[1].settings[0].mean_change, 0.03, 1e-12);
  EXPECT_NEAR(er[1].settings[1].mean_change, -0.01, 1e-12);
  EXPECT_NEAR(er[1].effect, 0.03, 1e-12);
  EXPECT_EQ(er[2].choice, "phase_window");
  EXPECT_EQ(er[2].settings[0].n_trials, 1);
  EXPECT_NEAR(er[2].effect, 0.0, 1e-12);

  const auto cr = tornado_bars(s, u, "dogA", "CR");
  ASSERT_EQ(cr.size(), 3u);
  EXPECT_EQ(cr[0].choice, "phase_window");
  EXPECT_NEAR(cr[0].effect, 0.15, 1e-12);
  EXPECT_EQ(cr[1].choice, "grf_cutoff");
  EXPECT_EQ(cr[2].choice, "filter_reading");

  const std::string csv = tornado_csv(s, u, tornado_dogs(s, u));
  EXPECT_EQ(csv.rfind("dog,quantity,rank,choice,setting,n_trials,mean_change,effect\n", 0), 0u);
  EXPECT_NE(csv.find("\ndogA,ER,1,filter_reading,filter.reading=fourth_order_design,2,0.06,0.06\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\ndogA,ER,2,grf_cutoff,filter.cutoff_hz=35,2,-0.01,0.03\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\ndogA,CR,1,phase_window,events.phase_window=nearest,2,0.15,0.15\n"),
            std::string::npos)
      << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 4);  // 4 settings per quantity

  // The chart: largest effect at the top (the highest y), names not read as markup.
  const std::string body = tornado_gnuplot_body(s, u, "dogA");
  EXPECT_NE(body.find("set ytics ('filter_reading' 3, 'grf_cutoff' 2, 'phase_window' 1) "
                      "noenhanced"),
            std::string::npos)
      << body;
  EXPECT_NE(body.find("mean over 2 trials"), std::string::npos);
}

// The report: a section per dog with a chart, the image when drawn, a placeholder otherwise;
// none without figures or without dogs.
TEST(Tornado, ReportLinksTheChartsWhenDrawn) {
  const StudySummary s = tornado_study();
  const Fig4Texts f4 = fig4_texts(s, {});
  const std::string drawn =
      report_html(s, f4, {.figures = true, .drawn = {"tornado_dogA"}, .tornado_dogs = {"dogA"}});
  EXPECT_NE(drawn.find("<img src=\"tornado_dogA.svg\" alt=\"Tornado chart of dogA\""),
            std::string::npos)
      << drawn;
  EXPECT_NE(drawn.find("<a href=\"tornado.csv\">"), std::string::npos);
  const std::string missing =
      report_html(s, f4, {.figures = true, .drawn = {}, .tornado_dogs = {"dogA"}});
  EXPECT_EQ(missing.find("tornado_dogA.svg"), std::string::npos);
  EXPECT_NE(missing.find("Tornado chart of dogA was not drawn"), std::string::npos);
  EXPECT_NE(missing.find("<a href=\"tornado_dogA.gp\">"), std::string::npos);
  EXPECT_EQ(report_html(s, f4, {.figures = false, .drawn = {}, .tornado_dogs = {"dogA"}})
                .find("Processing sensitivity"),
            std::string::npos);
  EXPECT_EQ(report_html(s, f4, {.figures = true, .drawn = {}, .tornado_dogs = {}})
                .find("Processing sensitivity"),
            std::string::npos);
}
