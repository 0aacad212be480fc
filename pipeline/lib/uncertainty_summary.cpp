#include "pipeline/lib/uncertainty_summary.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "pipeline/lib/fits.hpp"
#include "pipeline/lib/summary.hpp"
#include "pipeline/lib/uncertainty_stage.hpp"
#include "stages/common/h5store.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {

std::string row(const TrialSummary& t, const char* quantity, const uncertainty::Interval& i,
                const char* source) {
  return csv_text(t.dog) + "," + csv_text(t.trial) + "," + quantity + "," + csv_number(i.estimate) +
         "," + csv_number(i.mean) + "," + csv_number(i.sd) + "," + csv_number(i.lo95) + "," +
         csv_number(i.hi95) + "," + source + "\n";
}

}  // namespace

std::optional<uncertainty::UncertaintyOutput> read_trial_uncertainty(const fs::path& h5_file) {
  const StageDecl& decl = uncertainty_stage();
  h5::configure_library();
  const H5::H5File f(h5_file.string(), H5F_ACC_RDONLY);
  if (!f.nameExists(decl.name)) return std::nullopt;
  return std::any_cast<uncertainty::UncertaintyOutput>(decl.read(f.openGroup(decl.name)));
}

Table1Bootstrap table1_bootstrap(const StudySummary& s, const TrialUncertainties& u,
                                 const std::string& dog) {
  constexpr std::size_t theta_q = uncertainty::quantity_index("theta_hind_deg");
  constexpr std::size_t phase_q = uncertainty::quantity_index("phase_pct");
  std::vector<std::vector<double>> theta, phase;
  for (std::size_t i = 0; i < s.trials.size(); ++i) {
    const TrialSummary& t = s.trials[i];
    if (t.dog != dog || !t.ok() || !t.number("theta_hind_deg")) continue;
    const uncertainty::UncertaintyOutput* g = group_of(u, i);
    theta.push_back(g ? g->measurement[theta_q] : std::vector<double>{*t.number("theta_hind_deg")});
    const auto ph = t.number("phase_pct");
    phase.push_back(g ? g->measurement[phase_q] : std::vector<double>{ph ? *ph : std::nan("")});
  }
  // One seed per dog, from its name: the interval does not depend on the other dogs.
  const std::uint64_t seed = uncertainty::draw_seed(1, dog, "table1", 0);
  return {uncertainty::bootstrap_mean_interval(theta, seed),
          uncertainty::bootstrap_mean_interval(phase, seed + 1)};
}

FitBootstrap fig4_bootstrap(const StudySummary& s, const TrialUncertainties& u,
                            const std::string& dog, const std::string& quantity, double froude_min,
                            double froude_max) {
  const double froude_mid = 0.5 * (froude_min + froude_max);
  constexpr std::size_t froude_q = uncertainty::quantity_index("froude");
  const std::size_t value_q = uncertainty::quantity_index(quantity);
  // Per trial: its (Froude, value) pairs, one per finite draw.
  std::vector<std::vector<std::pair<double, double>>> trials;
  bool with_draws = false;
  for (std::size_t i = 0; i < s.trials.size(); ++i) {
    const TrialSummary& t = s.trials[i];
    if (t.dog != dog || !t.ok() || !t.number("froude") || !t.number(quantity)) continue;
    std::vector<std::pair<double, double>> pairs;
    if (const uncertainty::UncertaintyOutput* g = group_of(u, i)) {
      with_draws = true;
      for (std::size_t d = 0; d < g->measurement[froude_q].size(); ++d) {
        const double x = g->measurement[froude_q][d], y = g->measurement[value_q][d];
        if (std::isfinite(x) && std::isfinite(y)) pairs.emplace_back(x, y);
      }
    }
    if (pairs.empty()) pairs.emplace_back(*t.number("froude"), *t.number(quantity));
    trials.push_back(std::move(pairs));
  }
  FitBootstrap out;
  out.with_draws = with_draws;
  const double nan = std::nan("");
  out.coeffs.fill({nan, nan});
  out.froude_at_max = out.slope_mid = {nan, nan};
  if (trials.size() < 3) return out;
  uncertainty::NormalStream rng(uncertainty::draw_seed(1, dog, "fig4_" + quantity, 0));
  std::array<std::vector<double>, 3> c;
  std::vector<double> at_max, slope;
  const std::vector<double> grid = fig4_grid(froude_min, froude_max);
  std::vector<std::vector<double>> at_grid(grid.size());  // per grid point, each fit's value
  std::vector<double> x, y, distinct;  // one resample's points
  for (int b = 0; b < 1000; ++b) {
    x.clear();
    y.clear();
    for (std::size_t k = 0; k < trials.size(); ++k) {
      const auto& pairs = trials[rng.index(trials.size())];
      const auto& p = pairs[rng.index(pairs.size())];
      x.push_back(p.first);
      y.push_back(p.second);
    }
    distinct = x;
    std::sort(distinct.begin(), distinct.end());
    if (std::unique(distinct.begin(), distinct.end()) - distinct.begin() < 3) continue;
    const auto fit = fit_polynomial(x, y, 2);
    if (!fit) continue;
    ++out.resamples;
    for (std::size_t j = 0; j < 3; ++j) c[j].push_back(fit->coeffs[j]);
    if (fit->coeffs[2] < 0) at_max.push_back(-fit->coeffs[1] / (2.0 * fit->coeffs[2]));
    slope.push_back(fit->coeffs[1] + 2.0 * fit->coeffs[2] * froude_mid);
    if (with_draws) {
      for (std::size_t k = 0; k < grid.size(); ++k) at_grid[k].push_back((*fit)(grid[k]));
    }
  }
  auto ci = [](const std::vector<double>& v) {
    return std::pair{uncertainty::quantile(v, 0.025), uncertainty::quantile(v, 0.975)};
  };
  for (std::size_t j = 0; j < 3; ++j) out.coeffs[j] = ci(c[j]);
  // Only when (nearly) every resample has a maximum: else "where the maximum is" is no question
  // the data answer.
  if (static_cast<double>(at_max.size()) >= 0.975 * out.resamples) out.froude_at_max = ci(at_max);
  out.slope_mid = ci(slope);
  if (with_draws && out.resamples > 0) {
    out.band_froude = grid;
    for (const auto& values : at_grid) {
      const auto [lo, hi] = ci(values);
      out.band_lo95.push_back(lo);
      out.band_hi95.push_back(hi);
    }
  }
  return out;
}

std::string uncertainty_csv_header() {
  return "dog,trial,quantity,estimate,mean,sd,lo95,hi95,source";
}

std::string uncertainty_csv(const StudySummary& s, const TrialUncertainties& u) {
  std::string out = uncertainty_csv_header() + "\n";
  for (std::size_t i = 0; i < s.trials.size(); ++i) {
    const uncertainty::UncertaintyOutput* g = group_of(u, i);
    if (!s.trials[i].ok() || !g) continue;
    const bool processing = !g->processing_choices.empty();
    for (std::size_t q = 0; q < uncertainty::kQuantityCount; ++q) {
      const char* name = uncertainty::kQuantities[q].name;
      const uncertainty::QuantityIntervals iv = uncertainty::intervals(*g, q);
      out += row(s.trials[i], name, iv.measurement, "measurement");
      if (processing) out += row(s.trials[i], name, iv.processing, "processing");
      out += row(s.trials[i], name, iv.total, "total");
    }
  }
  return out;
}

}  // namespace quadwalk
