#include "stages/filter/butterworth.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk {

namespace {

// A number as messages show it ("25", "0.05", not std::to_string's "25.000000").

using cplx = std::complex<double>;

void check_design(int order, double wn) {
  if (order < 1) {
    throw NumericsError("filter",
                        "Butterworth order must be at least 1, got " + std::to_string(order));
  }
  if (!(wn > 0.0 && wn < 1.0)) {
    throw NumericsError(
        "filter", "Butterworth normalised cutoff Wn must lie in (0, 1), got " + message_number(wn));
  }
}

// Digital poles and gain of scipy's construction: buttap(N) -> lp2lp_zpk(wo = warped) ->
// bilinear_zpk(fs = 2). All N zeros are at z = -1. Poles come in scipy's order
// (m = -N+1, -N+3, ..., N-1); m < 0 gives the pole with positive imaginary part of each pair,
// m = 0 (odd N) the real pole.
struct DigitalButter {
  std::vector<cplx> poles;
  std::vector<int> m;
  double gain = 1.0;
};

DigitalButter digital_butter(int order, double wn) {
  check_design(order, wn);
  constexpr double fs = 2.0;
  constexpr double fs2 = 2.0 * fs;
  const double warped = 2.0 * fs * std::tan(pi * wn / fs);
  DigitalButter d;
  cplx denom(1.0, 0.0);
  for (int m = -order + 1; m < order; m += 2) {
    const cplx analog = -std::exp(cplx(0.0, pi * m / (2.0 * order))) * warped;
    d.poles.push_back((fs2 + analog) / (fs2 - analog));
    d.m.push_back(m);
    denom *= (fs2 - analog);
  }
  // lp2lp scales the gain by wo^N; bilinear_zpk multiplies by prod(fs2 - z) / prod(fs2 - p) with
  // no finite analog zeros.
  d.gain = std::pow(warped, order) * (cplx(1.0, 0.0) / denom).real();
  return d;
}

// Polynomial product, coefficients in powers of z^-1.
template <typename T>
std::vector<T> convolve(const std::vector<T>& u, const std::vector<T>& v) {
  std::vector<T> w(u.size() + v.size() - 1, T(0));
  for (std::size_t i = 0; i < u.size(); ++i) {
    for (std::size_t j = 0; j < v.size(); ++j) w[i + j] += u[i] * v[j];
  }
  return w;
}

}  // namespace

std::vector<Biquad> butter_lowpass_sos(int order, double wn) {
  const DigitalButter d = digital_butter(order, wn);
  struct Entry {
    Biquad q;
    double distance;  // | 1 - |p| |: how far the section's pole is from the unit circle
  };
  std::vector<Entry> entries;
  for (std::size_t i = 0; i < d.poles.size(); ++i) {
    const cplx p = d.poles[i];
    if (d.m[i] > 0) continue;  // the conjugate of a pole already taken
    Biquad q;
    if (d.m[i] == 0) {
      // Real pole (odd order): (1 + z^-1) / (1 - p z^-1).
      q = Biquad{1.0, 1.0, 0.0, -p.real(), 0.0};
    } else {
      // (1 + z^-1)^2 / ((1 - p z^-1)(1 - conj(p) z^-1)).
      q = Biquad{1.0, 2.0, 1.0, -2.0 * p.real(), (p * std::conj(p)).real()};
    }
    entries.push_back({q, std::abs(1.0 - std::abs(p))});
  }
  // scipy's zpk2sos picks the pole closest to the unit circle first and then reverses, so the
  // section nearest the circle is applied last.
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& x, const Entry& y) { return x.distance > y.distance; });
  std::vector<Biquad> sos;
  sos.reserve(entries.size());
  for (const Entry& e : entries) sos.push_back(e.q);
  sos.front().b0 *= d.gain;
  sos.front().b1 *= d.gain;
  sos.front().b2 *= d.gain;
  return sos;
}

TransferFunction butter_lowpass_tf(int order, double wn) {
  const DigitalButter d = digital_butter(order, wn);
  TransferFunction tf;
  // b = k * poly(-1 repeated N times) = k * binomial coefficients.
  std::vector<double> binom{1.0};
  for (int i = 0; i < order; ++i) binom = convolve(binom, std::vector<double>{1.0, 1.0});
  tf.b.reserve(binom.size());
  for (double c : binom) tf.b.push_back(d.gain * c);
  // a = poly(p) multiplied out in complex arithmetic in scipy's pole order, then the real part
  // (the poles come in conjugate pairs, so the imaginary parts are rounding only).
  std::vector<cplx> a{cplx(1.0, 0.0)};
  for (const cplx& p : d.poles) a = convolve(a, std::vector<cplx>{cplx(1.0, 0.0), -p});
  tf.a.reserve(a.size());
  for (const cplx& c : a) tf.a.push_back(c.real());
  return tf;
}

TransferFunction sos_to_tf(const std::vector<Biquad>& sos) {
  TransferFunction tf{{1.0}, {1.0}};
  for (const Biquad& q : sos) {
    tf.b = convolve(tf.b, std::vector<double>{q.b0, q.b1, q.b2});
    tf.a = convolve(tf.a, std::vector<double>{1.0, q.a1, q.a2});
  }
  // Drop common trailing zeros (a pole and a zero at z = 0, as first-order sections give).
  while (tf.b.size() > 1 && tf.a.size() > 1 && tf.b.back() == 0.0 && tf.a.back() == 0.0) {
    tf.b.pop_back();
    tf.a.pop_back();
  }
  return tf;
}

std::complex<double> frequency_response(const std::vector<Biquad>& sos, double w_rad) {
  const cplx z1 = std::exp(cplx(0.0, -w_rad));
  const cplx z2 = z1 * z1;
  cplx h(1.0, 0.0);
  for (const Biquad& q : sos) h *= (q.b0 + q.b1 * z1 + q.b2 * z2) / (1.0 + q.a1 * z1 + q.a2 * z2);
  return h;
}

double dc_gain(const std::vector<Biquad>& sos) {
  double g = 1.0;
  for (const Biquad& q : sos) g *= (q.b0 + q.b1 + q.b2) / (1.0 + q.a1 + q.a2);
  return g;
}

double cascade_correction(int order, int passes) {
  if (order < 1 || passes < 1) {
    throw NumericsError("filter", "cascade correction needs order >= 1 and passes >= 1, got " +
                                      std::to_string(order) + " and " + std::to_string(passes));
  }
  return std::pow(std::pow(2.0, 1.0 / passes) - 1.0, 1.0 / (2.0 * order));
}

double cascade_design_wn(double cutoff_hz, double rate_hz, int order, int passes) {
  if (!(rate_hz > 0.0) || !(cutoff_hz > 0.0 && cutoff_hz < rate_hz / 2.0)) {
    throw NumericsError("filter", "cutoff " + message_number(cutoff_hz) +
                                      " Hz must lie between 0 and the Nyquist frequency of " +
                                      message_number(rate_hz) + " Hz sampling");
  }
  const double c = cascade_correction(order, passes);
  return 2.0 / pi * std::atan(std::tan(pi * cutoff_hz / rate_hz) / c);
}

double cascade_minus3db_hz(double wn, double rate_hz, int order, int passes) {
  const double c = cascade_correction(order, passes);
  return rate_hz / pi * std::atan(std::tan(pi * wn / 2.0) * c);
}

}  // namespace quadwalk
