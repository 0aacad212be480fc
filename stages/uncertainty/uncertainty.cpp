#include "stages/uncertainty/uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include "stages/common/constants.hpp"
#include "stages/common/order_statistics.hpp"

namespace quadwalk::uncertainty {
namespace {

std::uint64_t fnv1a(std::string_view s, std::uint64_t h) {
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

// The robust s.d. of x - y over the rows where both are finite.
double residual_sd(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, Eigen::Index col) {
  std::vector<double> r;
  r.reserve(static_cast<std::size_t>(x.rows()));
  for (Eigen::Index i = 0; i < x.rows() && i < y.rows(); ++i) {
    const double d = x(i, col) - y(i, col);
    if (std::isfinite(d)) r.push_back(d);
  }
  return robust_sd(std::move(r));
}

}  // namespace

// The ziggurat's layers (NormalStream::Ziggurat): 256 horizontal strips of equal area v under
// f(x) = exp(-x^2/2), x >= 0. Strip i >= 1 spans [0, x_i] by [f(x_i), f(x_{i+1})] (x_1 = r,
// x_256 = 0 at the top); strip 0 is the base, [0, r] by [0, f(r)] plus the tail beyond r, as wide
// as a rectangle of area v (x_0 = v / f(r)). A point uniform in a strip that falls left of
// x_{i+1} lies under the curve (accepted at once); one between x_{i+1} and x_i is accepted when a
// uniform height in the strip lies under f (the wedge test); one of the base beyond r is replaced
// by a deviate of the exact tail. Each test is exact, so the deviates are N(0, 1) as far as the
// tables' doubles are. r is the 256-strip value of Marsaglia & Tsang (2000); v follows from it in
// closed form, and the strips then close at the top to 1.4e-13 of v.
namespace {

const NormalStream::Ziggurat& ziggurat() {
  static const NormalStream::Ziggurat z = [] {
    using Z = NormalStream::Ziggurat;
    NormalStream::Ziggurat t;
    const double fr = std::exp(-0.5 * Z::r * Z::r);
    // Area of a strip: the base's rectangle r f(r) plus the tail's integral of f beyond r.
    const double v = Z::r * fr + std::sqrt(pi / 2.0) * std::erfc(Z::r / std::sqrt(2.0));
    std::array<double, 257> x{};
    x[0] = v / fr;
    x[1] = Z::r;
    t.f[1] = fr;
    t.f[256] = 1.0;
    for (std::size_t i = 1; i < 255; ++i) {
      // The next edge up: the strip [0, x_i] by [f(x_i), f(x_{i+1})] has area v.
      x[i + 1] = std::sqrt(-2.0 * std::log(t.f[i] + v / x[i]));
      t.f[i + 1] = std::exp(-0.5 * x[i + 1] * x[i + 1]);
    }
    for (std::size_t i = 0; i < 256; ++i) {
      t.w[i] = std::ldexp(x[i], -52);
      t.k[i] = static_cast<std::uint64_t>(std::ldexp(x[i + 1] / x[i], 52));
    }
    return t;
  }();
  return z;
}

}  // namespace

NormalStream::NormalStream(std::uint64_t seed) : state_(seed), zig_(&ziggurat()) {}

NormalStream::Slow NormalStream::beyond_inner(const Ziggurat* zig, std::uint64_t state,
                                              std::size_t i, bool negative, double x) {
  NormalStream s(state, zig);
  const double z = s.wedge_or_tail(i, negative, x);
  return {z, s.state_};
}

double NormalStream::wedge_or_tail(std::size_t i, bool negative, double x) {
  if (i == 0) return negative ? -tail() : tail();
  if (zig_->f[i] + uniform() * (zig_->f[i + 1] - zig_->f[i]) < std::exp(-0.5 * x * x)) {
    return negative ? -x : x;
  }
  // Rejected: a new word. The strips cover 1.0067 times the area under the curve, so 0.67 % of
  // the words end here.
  return normal();
}

double NormalStream::tail() {
  // Marsaglia (1964): t = -ln(u1) / r, y = -ln(u2), accepted when 2 y > t^2, gives r + t with
  // the density of the normal beyond r.
  while (true) {
    const double t = -std::log(uniform()) / Ziggurat::r;
    const double y = -std::log(uniform());
    if (y + y > t * t) return Ziggurat::r + t;
  }
}

std::uint64_t draw_seed(long seed, std::string_view dog, std::string_view trial, long draw) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  h = fnv1a(dog, h);
  h = fnv1a("/", h);
  h = fnv1a(trial, h);
  // Mixed through SplitMix64 so neighbouring seeds and draws give unrelated streams.
  NormalStream mix(h ^ (static_cast<std::uint64_t>(seed) * 0x9e3779b97f4a7c15ULL));
  const std::uint64_t base = mix.next_u64();
  NormalStream d(base + static_cast<std::uint64_t>(draw) * 0xd1b54a32d192ed03ULL);
  return d.next_u64();
}

double robust_sd(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  if (values.empty()) return kNaN;
  const double med = quantile(values, 0.5);
  for (auto& v : values) v = std::fabs(v - med);
  return 1.4826 * quantile(std::move(values), 0.5);
}

double residual_variance_fraction(const FilterDesign& design) {
  if (!design.applied || design.rate_hz <= 0 || design.design_cutoff_hz <= 0) return kNaN;
  const double wc = std::tan(pi * design.design_cutoff_hz / design.rate_hz);
  const int n = design.order_per_pass;
  // Midpoint rule on 4000 points: the integrand is smooth, error far below 1e-4.
  const int points = 4000;
  double sum = 0.0;
  for (int i = 0; i < points; ++i) {
    const double f = (i + 0.5) / points * design.rate_hz / 2.0;
    const double w = std::tan(pi * f / design.rate_hz);
    // One pass: |H|^2 = 1 / (1 + (w / wc)^(2n)); forward + backward multiply the magnitudes.
    const double h2 = 1.0 / (1.0 + std::pow(w / wc, 2.0 * n));
    const double h_total = design.passes == 2 ? h2 : std::sqrt(h2);
    sum += (1.0 - h_total) * (1.0 - h_total);
  }
  return sum / points;
}

NoiseModel configured_noise(const UncertaintyParams& p) {
  NoiseModel m;
  m.force_N = {p.force_noise_N, p.force_noise_N, p.force_noise_N};
  m.marker_m = p.marker_noise_m;
  m.plate_drift_N = p.plate_drift_N;
  m.mass_rel = p.mass_rel;
  m.length_m = p.length_m;
  return m;
}

NoiseModel estimate_noise(const Raw& raw, const FilterOutput& filtered,
                          const UncertaintyParams& params) {
  NoiseModel m = configured_noise(params);
  if (!params.estimate_noise) return m;
  const double kf = residual_variance_fraction(filtered.force_design);
  if (std::isfinite(kf) && kf > 0) {
    for (Eigen::Index c = 0; c < 3 && c < raw.force_N.cols(); ++c) {
      const double sd = residual_sd(raw.force_N, filtered.force_N, c);
      if (std::isfinite(sd)) m.force_N[static_cast<std::size_t>(c)] = sd / std::sqrt(kf);
    }
  }
  const double km = residual_variance_fraction(filtered.marker_design);
  if (std::isfinite(km) && km > 0 && filtered.markers_m.size() == raw.markers_m.size()) {
    std::vector<double> per_channel;
    for (std::size_t k = 0; k < raw.markers_m.size(); ++k) {
      for (Eigen::Index c = 0; c < raw.markers_m[k].cols(); ++c) {
        const double sd = residual_sd(raw.markers_m[k], filtered.markers_m[k], c);
        if (std::isfinite(sd)) per_channel.push_back(sd);
      }
    }
    const double sd = quantile(per_channel, 0.5);
    if (std::isfinite(sd)) m.marker_m = sd / std::sqrt(km);
  }
  return m;
}

Raw perturbed_raw(const Raw& raw, const NoiseModel& model, NormalStream& rng) {
  Raw out;
  Perturbation(raw, model).draw(rng, out);
  return out;
}

Perturbation::Perturbation(const Raw& raw, const NoiseModel& model)
    : raw_(&raw), model_(model), shape_(static_cast<std::size_t>(raw.force_N.rows()), 0.0) {
  const Eigen::Index n = raw.force_N.rows();
  if (n > 1) {
    for (Eigen::Index i = 0; i < n; ++i) {
      shape_[static_cast<std::size_t>(i)] =
          static_cast<double>(i) / static_cast<double>(n - 1) - 0.5;
    }
  }
}

void Perturbation::draw(NormalStream& stream, Raw& out) const {
  // A local copy of the stream, given back at the end: its state stays in a register through
  // the loops (the caller's could be anywhere in memory).
  NormalStream rng = stream;
  out = *raw_;  // copy-assignment: same-sized matrices and strings keep their storage
  Eigen::MatrixXd& f = out.force_N;
  const Eigen::Index n = f.rows();
  const double* shape = shape_.data();
  for (Eigen::Index c = 0; c < f.cols() && c < 3; ++c) {
    const double sd = model_.force_N[static_cast<std::size_t>(c)];
    const double d = model_.plate_drift_N * rng.normal();
    double* column = f.col(c).data();
    for (Eigen::Index i = 0; i < n; ++i) column[i] += sd * rng.normal() + d * shape[i];
  }
  for (auto& m : out.markers_m) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      double* column = m.col(c).data();
      for (Eigen::Index i = 0; i < m.rows(); ++i) {
        if (std::isfinite(column[i])) column[i] += model_.marker_m * rng.normal();
      }
    }
  }
  stream = rng;
}

Subject perturbed_subject(const Subject& dog, const NoiseModel& model, NormalStream& rng) {
  Subject out = dog;
  out.mass_kg *= 1.0 + model.mass_rel * rng.normal();
  out.hindlimb_m += model.length_m * rng.normal();
  out.back_m += model.length_m * rng.normal();
  out.forelimb_m += model.length_m * rng.normal();
  return out;
}

std::vector<ProcessingChoice> processing_choices(const UncertaintyParams& p) {
  auto num = [](double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };
  return {
      {"grf_cutoff", "filter", "cutoff_hz", {num(p.grf_cutoff_lo_hz), num(p.grf_cutoff_hi_hz)}},
      {"filter_reading", "filter", "reading", {"second_order_twice", "fourth_order_design"}},
      {"marker_cutoff",
       "filter",
       "marker_cutoff_hz",
       {num(p.marker_cutoff_lo_hz), num(p.marker_cutoff_hi_hz)}},
      {"contact_speed",
       "events",
       "contact_speed_mps",
       {num(p.contact_speed_lo_mps), num(p.contact_speed_hi_mps)}},
      {"contact_height",
       "events",
       "contact_height_m",
       {num(p.contact_height_lo_m), num(p.contact_height_hi_m)}},
      {"phase_window", "events", "phase_window", {"after", "nearest"}},
      {"phase_input", "model", "phase_input", {"geometric", "timing"}},
  };
}

namespace {
void keep_finite(std::vector<double>& v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
}
}  // namespace

std::pair<double, double> quantiles(std::vector<double> v, double p_lo, double p_hi) {
  keep_finite(v);
  return v.empty() ? std::pair{kNaN, kNaN} : interpolated_quantiles(std::move(v), p_lo, p_hi);
}

double quantile(std::vector<double> v, double p) {
  return quantiles(std::move(v), p, p).first;
}

Interval measurement_interval(double estimate, const std::vector<double>& draws) {
  Interval r;
  r.estimate = estimate;
  double sum = 0.0;
  for (const double d : draws) {
    if (!std::isfinite(d)) continue;
    sum += d;
    ++r.n;
  }
  if (r.n == 0) {
    r.mean = r.sd = r.lo95 = r.hi95 = kNaN;
    return r;
  }
  r.mean = sum / static_cast<double>(r.n);
  double ss = 0.0;
  for (const double d : draws) {
    if (std::isfinite(d)) ss += (d - r.mean) * (d - r.mean);
  }
  r.sd = r.n > 1 ? std::sqrt(ss / static_cast<double>(r.n - 1)) : 0.0;
  // The basic (reflected) bootstrap interval: the draws add noise to a record that already
  // holds noise, so a quantity the noise biases (ER, through its sums of positive increments)
  // sits in the draws as far beyond the estimate as the estimate sits beyond the noise-free
  // value. Reflecting the quantiles about the estimate corrects that to first order; for an
  // unbiased, symmetric spread it is the percentile interval (docs/validation.md measured both).
  const auto [q025, q975] = quantiles(draws, 0.025, 0.975);
  r.lo95 = 2.0 * estimate - q975;
  r.hi95 = 2.0 * estimate - q025;
  return r;
}

Interval processing_interval(double estimate, const std::vector<double>& values,
                             const std::vector<std::string>& choice_of) {
  // Per choice: the largest change down (<= 0) and up (>= 0).
  std::map<std::string, std::pair<double, double>> span;
  Interval r;
  r.estimate = estimate;
  r.mean = estimate;
  for (std::size_t i = 0; i < values.size() && i < choice_of.size(); ++i) {
    if (!std::isfinite(values[i]) || !std::isfinite(estimate)) continue;
    const double d = values[i] - estimate;
    auto& s = span[choice_of[i]];
    s.first = std::min(s.first, d);
    s.second = std::max(s.second, d);
    ++r.n;
  }
  double down = 0.0, up = 0.0, var = 0.0;
  for (const auto& [name, s] : span) {
    down += s.first * s.first;
    up += s.second * s.second;
    const double big = std::max(-s.first, s.second) / 1.96;
    var += big * big;
  }
  r.lo95 = estimate - std::sqrt(down);
  r.hi95 = estimate + std::sqrt(up);
  r.sd = std::sqrt(var);
  return r;
}

Interval total_interval(const Interval& m, const Interval& p) {
  Interval r;
  r.estimate = m.estimate;
  r.mean = m.mean;
  r.n = m.n;
  auto q = [](double a, double b) { return std::sqrt(a * a + b * b); };
  r.sd = q(m.sd, p.sd);
  r.lo95 = m.estimate - q(m.estimate - m.lo95, p.estimate - p.lo95);
  r.hi95 = m.estimate + q(m.hi95 - m.estimate, p.hi95 - p.estimate);
  return r;
}

std::pair<double, double> bootstrap_mean_interval(const std::vector<std::vector<double>>& trials,
                                                  std::uint64_t seed, int resamples) {
  // The trials with a finite value, their values end to end: trial k's at [start[k],
  // start[k + 1]).
  std::vector<double> values;
  std::vector<std::size_t> start = {0};
  for (const auto& t : trials) {
    for (const double x : t) {
      if (std::isfinite(x)) values.push_back(x);
    }
    if (values.size() > start.back()) start.push_back(values.size());
  }
  const std::size_t n = start.size() - 1;
  if (n == 0) return {kNaN, kNaN};
  NormalStream rng(seed);
  std::vector<double> means;
  means.reserve(static_cast<std::size_t>(resamples));
  for (int b = 0; b < resamples; ++b) {
    double sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) sum += values[pick_grouped(rng, start)];
    means.push_back(sum / static_cast<double>(n));
  }
  return quantiles(std::move(means), 0.025, 0.975);
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(';', start);
    out.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

QuantityIntervals intervals(const UncertaintyOutput& u, std::size_t q) {
  QuantityIntervals r;
  r.measurement = measurement_interval(u.estimate[q], u.measurement[q]);
  r.processing =
      processing_interval(u.estimate[q], u.processing[q], split_list(u.processing_choices));
  r.total = total_interval(r.measurement, r.processing);
  return r;
}

}  // namespace quadwalk::uncertainty
