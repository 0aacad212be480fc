#include "pipeline/lib/tornado.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "pipeline/lib/plots.hpp"
#include "stages/uncertainty/uncertainty.hpp"

namespace quadwalk {
namespace {

bool has_processing(const uncertainty::UncertaintyOutput* g) {
  return g && !g->processing_choices.empty();
}

// The setting's value alone: "15" of "filter.cutoff_hz=15".
std::string setting_value(const std::string& label) {
  const auto eq = label.find('=');
  return eq == std::string::npos ? label : label.substr(eq + 1);
}

// The two settings' colours: the first tried (a range's low end) light, the second dark.
const char* kSettingColour[] = {"#9ecae1", "#2171b5"};

// One panel of the chart: a bar per choice, largest effect at the top.
std::string panel(const std::vector<TornadoBar>& bars, const std::string& quantity,
                  const std::string& block) {
  const auto n = static_cast<double>(bars.size());
  double reach = 0.0;
  for (const auto& b : bars) {
    if (std::isfinite(b.effect)) reach = std::max(reach, b.effect);
  }
  // About zero, with room for the labels; a chart whose every change is 0 still has an axis.
  const double half = reach > 0.0 ? 1.6 * reach : 1e-3;
  std::string data[2], labels;
  std::string ytics;
  int label_id = 0;
  for (std::size_t r = 0; r < bars.size(); ++r) {
    const double y = n - static_cast<double>(r);
    ytics += (ytics.empty() ? "" : ", ") + gnuplot_quoted(bars[r].choice) + " " + csv_number(y);
    const auto& settings = bars[r].settings;
    const double h = 0.8 / static_cast<double>(std::max<std::size_t>(1, settings.size()));
    for (std::size_t j = 0; j < settings.size() && j < 2; ++j) {
      const double c = settings[j].mean_change;
      if (!std::isfinite(c)) continue;
      const double top = y + 0.4 - h * static_cast<double>(j), bottom = top - h;
      char row[256];
      std::snprintf(row, sizeof row, "%.9g %.9g %.9g %.9g %.9g %.9g\n", c / 2, (top + bottom) / 2,
                    std::min(0.0, c), std::max(0.0, c), bottom, top);
      data[j] += row;
      labels += "set label " + std::to_string(++label_id) + " " +
                gnuplot_quoted(setting_value(settings[j].label)) + " at " + csv_number(c) + ", " +
                csv_number((top + bottom) / 2) +
                (c >= 0 ? " left offset 0.5,0" : " right offset -0.5,0") +
                " font ',9' noenhanced\n";
    }
  }
  std::string out;
  for (int j = 0; j < 2; ++j)
    out += "$" + block + std::to_string(j) + " << EOD\n" + data[j] + "EOD\n";
  out += "unset label\nset title " + gnuplot_quoted(quantity) + " noenhanced\nset xlabel " +
         gnuplot_quoted("mean change of " + quantity + " from the default result") +
         "\nset xrange [" + csv_number(-half) + ":" + csv_number(half) +
         "]\nset yrange [0.4:" + csv_number(n + 0.6) + "]\n";
  out += bars.empty() ? "set ytics ()\n" : "set ytics (" + ytics + ") noenhanced\n";
  out += labels;
  if (bars.empty()) {
    out += "set label 1 'no processing result' at graph 0.5, graph 0.5 center\nplot NaN notitle\n";
    return out;
  }
  std::string plots;
  for (int j = 0; j < 2; ++j) {
    if (data[j].empty()) continue;
    plots += std::string(plots.empty() ? "" : ", ") + "$" + block + std::to_string(j) +
             " using 1:2:3:4:5:6 with boxxyerror fs solid 1.0 noborder lc rgb '" +
             kSettingColour[j] + "' notitle";
  }
  return out + "plot " + (plots.empty() ? "NaN notitle" : plots) + "\n";
}

}  // namespace

std::vector<std::string> tornado_dogs(const StudySummary& s, const std::vector<bool>& processing) {
  std::vector<std::string> dogs;
  for (std::size_t i = 0; i < s.trials.size() && i < processing.size(); ++i) {
    const TrialSummary& t = s.trials[i];
    if (!t.ok() || !processing[i]) continue;
    if (std::find(dogs.begin(), dogs.end(), t.dog) == dogs.end()) dogs.push_back(t.dog);
  }
  return dogs;
}

std::vector<std::string> tornado_dogs(const StudySummary& s, const TrialUncertainties& u) {
  std::vector<bool> processing;
  for (std::size_t i = 0; i < s.trials.size(); ++i)
    processing.push_back(has_processing(group_of(u, i)));
  return tornado_dogs(s, processing);
}

std::vector<TornadoBar> tornado_bars(const StudySummary& s, const TrialUncertainties& u,
                                     const std::string& dog, const std::string& quantity) {
  const std::size_t q = uncertainty::quantity_index(quantity);
  std::vector<TornadoBar> bars;
  std::vector<std::vector<double>> sums;  // per bar, per setting: the sum of the changes
  for (std::size_t i = 0; i < s.trials.size(); ++i) {
    const uncertainty::UncertaintyOutput* g = group_of(u, i);
    if (s.trials[i].dog != dog || !s.trials[i].ok() || !has_processing(g)) continue;
    const auto labels = uncertainty::split_list(g->processing_labels);
    const auto choices = uncertainty::split_list(g->processing_choices);
    for (std::size_t v = 0; v < labels.size() && v < choices.size(); ++v) {
      auto bar = std::find_if(bars.begin(), bars.end(),
                              [&](const TornadoBar& b) { return b.choice == choices[v]; });
      if (bar == bars.end()) {
        bars.push_back({choices[v], {}, std::numeric_limits<double>::quiet_NaN()});
        sums.emplace_back();
        bar = bars.end() - 1;
      }
      auto& settings = bar->settings;
      auto& bar_sums = sums[static_cast<std::size_t>(bar - bars.begin())];
      auto setting = std::find_if(settings.begin(), settings.end(),
                                  [&](const TornadoSetting& t) { return t.label == labels[v]; });
      if (setting == settings.end()) {
        settings.push_back({labels[v]});
        bar_sums.push_back(0.0);
        setting = settings.end() - 1;
      }
      const double change =
          v < g->processing[q].size() ? g->processing[q][v] - g->estimate[q] : std::nan("");
      if (!std::isfinite(change)) continue;
      bar_sums[static_cast<std::size_t>(setting - settings.begin())] += change;
      ++setting->n_trials;
    }
  }
  for (std::size_t b = 0; b < bars.size(); ++b) {
    for (std::size_t k = 0; k < bars[b].settings.size(); ++k) {
      TornadoSetting& t = bars[b].settings[k];
      if (t.n_trials == 0) continue;
      t.mean_change = sums[b][k] / t.n_trials;
      const double size = std::abs(t.mean_change);
      if (!(bars[b].effect >= size)) bars[b].effect = size;  // NaN: the first finite one
    }
  }
  std::stable_sort(bars.begin(), bars.end(), [](const TornadoBar& a, const TornadoBar& b) {
    if (std::isnan(b.effect)) return !std::isnan(a.effect);
    return a.effect > b.effect;
  });
  return bars;
}

std::string tornado_csv(const StudySummary& s, const TrialUncertainties& u,
                        const std::vector<std::string>& dogs) {
  std::string out = "dog,quantity,rank,choice,setting,n_trials,mean_change,effect\n";
  for (const auto& dog : dogs) {
    for (const char* q : {"ER", "CR"}) {
      const auto bars = tornado_bars(s, u, dog, q);
      for (std::size_t r = 0; r < bars.size(); ++r) {
        for (const auto& t : bars[r].settings) {
          out += csv_text(dog) + "," + q + "," + std::to_string(r + 1) + "," +
                 csv_quoted(bars[r].choice) + "," + csv_quoted(t.label) + "," +
                 std::to_string(t.n_trials) + "," + csv_number(t.mean_change) + "," +
                 csv_number(bars[r].effect) + "\n";
        }
      }
    }
  }
  return out;
}

std::string tornado_stem(const std::string& dog) {
  return "tornado_" + dog;
}

std::string tornado_gnuplot_body(const StudySummary& s, const TrialUncertainties& u,
                                 const std::string& dog) {
  int n = 0;
  for (std::size_t i = 0; i < s.trials.size(); ++i) {
    n += s.trials[i].dog == dog && s.trials[i].ok() && has_processing(group_of(u, i)) ? 1 : 0;
  }
  return "set multiplot layout 1,2 title " +
         gnuplot_quoted("Processing sensitivity of " + dog + " (mean over " + std::to_string(n) +
                        (n == 1 ? " trial" : " trials") +
                        "; light: the first setting tried, dark: the second)") +
         " noenhanced\nset grid xtics\nset ytics nomirror\nset xzeroaxis\n"
         "set arrow 1 from first 0, graph 0 to first 0, graph 1 nohead lc rgb '#444444'\n" +
         panel(tornado_bars(s, u, dog, "ER"), "ER", "er") +
         panel(tornado_bars(s, u, dog, "CR"), "CR", "cr") + "unset multiplot\n";
}

}  // namespace quadwalk
