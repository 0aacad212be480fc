#include "pipeline/lib/uncertainty_summary.hpp"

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
  const h5::File f = h5::open_read(h5_file.string());
  if (!f.has(decl.name)) return std::nullopt;
  return std::any_cast<uncertainty::UncertaintyOutput>(decl.read(f.open_group(decl.name)));
}

bool dog_has_draws(const StudySummary& s, const TrialUncertainties& u, const std::string& dog) {
  for (std::size_t i = 0; i < s.trials.size(); ++i) {
    if (s.trials[i].dog == dog && s.trials[i].ok() && group_of(u, i)) return true;
  }
  return false;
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
  // The trials' (Froude, value) pairs end to end, one per finite draw (or the trial's own
  // values when it has none): trial k's at [start[k], start[k + 1]) of px, py.
  std::vector<double> px, py;
  std::vector<std::size_t> start = {0};
  bool with_draws = false;
  for (std::size_t i = 0; i < s.trials.size(); ++i) {
    const TrialSummary& t = s.trials[i];
    if (t.dog != dog || !t.ok() || !t.number("froude") || !t.number(quantity)) continue;
    if (const uncertainty::UncertaintyOutput* g = group_of(u, i)) {
      with_draws = true;
      for (std::size_t d = 0; d < g->measurement[froude_q].size(); ++d) {
        const double x = g->measurement[froude_q][d], y = g->measurement[value_q][d];
        if (std::isfinite(x) && std::isfinite(y)) {
          px.push_back(x);
          py.push_back(y);
        }
      }
    }
    if (px.size() == start.back()) {
      px.push_back(*t.number("froude"));
      py.push_back(*t.number(quantity));
    }
    start.push_back(px.size());
  }
  const std::size_t n = start.size() - 1;
  FitBootstrap out;
  out.with_draws = with_draws;
  if (n < 3) return out;
  constexpr int kResamples = 1000;
  uncertainty::NormalStream rng(uncertainty::draw_seed(1, dog, "fig4_" + quantity, 0));
  std::array<std::vector<double>, 3> c;
  std::vector<double> at_max, slope;
  for (auto& v : c) v.reserve(kResamples);
  slope.reserve(kResamples);
  const std::vector<double> grid = fig4_grid(froude_min, froude_max);
  std::vector<double> at_grid;  // each fitted resample's values at the grid, one after another
  QuadraticResampler resampler(px, py);
  // Pairs with the same Froude number share a class: a resample needs three classes.
  std::vector<std::size_t> x_class(px.size()), order(px.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return px[a] < px[b]; });
  for (std::size_t i = 1; i < order.size(); ++i) {
    x_class[order[i]] = x_class[order[i - 1]] + (px[order[i]] != px[order[i - 1]] ? 1 : 0);
  }
  std::vector<int> seen_in(px.size(), -1);  // per class: the last resample that drew it
  for (int b = 0; b < kResamples; ++b) {
    resampler.clear();
    std::size_t classes = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t p = uncertainty::pick_grouped(rng, start);
      resampler.add(p);
      if (seen_in[x_class[p]] != b) {
        seen_in[x_class[p]] = b;
        ++classes;
      }
    }
    std::array<double, 3> f;
    if (classes < 3 || !resampler.fit(f)) continue;
    ++out.resamples;
    for (std::size_t j = 0; j < 3; ++j) c[j].push_back(f[j]);
    if (f[2] < 0) at_max.push_back(-f[1] / (2.0 * f[2]));
    slope.push_back(f[1] + 2.0 * f[2] * froude_mid);
    if (with_draws) {
      for (const double g : grid) at_grid.push_back(polynomial_value(f, g));
    }
  }
  auto ci = [](std::vector<double> v) {
    return uncertainty::quantiles(std::move(v), 0.025, 0.975);
  };
  for (std::size_t j = 0; j < 3; ++j) out.coeffs[j] = ci(std::move(c[j]));
  // Only when (nearly) every resample has a maximum: else "where the maximum is" is no question
  // the data answer.
  if (static_cast<double>(at_max.size()) >= 0.975 * out.resamples) {
    out.froude_at_max = ci(std::move(at_max));
  }
  out.slope_mid = ci(std::move(slope));
  if (with_draws && out.resamples > 0) {
    out.band_froude = grid;
    std::vector<double> values(static_cast<std::size_t>(out.resamples));
    for (std::size_t k = 0; k < grid.size(); ++k) {
      for (std::size_t r = 0; r < values.size(); ++r) values[r] = at_grid[r * grid.size() + k];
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
