#pragma once
// Digital Butterworth low-pass design, the same construction as scipy.signal.butter: analog
// prototype poles on the unit circle, frequency pre-warping, bilinear transform (fs = 2, so Wn is
// the cutoff as a fraction of the Nyquist frequency). docs/stages/filter.md explains the design
// and the double-pass cutoff correction.

#include <complex>
#include <vector>

namespace quadwalk {

// One second-order section, a0 normalised to 1:
//   H(z) = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2).
// A first-order section has b2 = a2 = 0.
struct Biquad {
  double b0 = 1.0;
  double b1 = 0.0;
  double b2 = 0.0;
  double a1 = 0.0;
  double a2 = 0.0;
};

// Transfer function in powers of z^-1, a[0] = 1 (scipy's (b, a) form).
struct TransferFunction {
  std::vector<double> b;
  std::vector<double> a;
};

// Butterworth low-pass of `order` >= 1 with normalised cutoff 0 < wn < 1 (1 = Nyquist), as
// second-order sections. Sections are ordered as scipy orders them (poles farthest from the unit
// circle first) and the overall gain sits in the first section. Each conjugate pole pair gives a
// section with numerator (1, 2, 1); an odd order adds a true first-order section (the real pole
// with one zero at z = -1), which comes first. For even orders the sections equal scipy's
// butter(..., output='sos'); for odd orders scipy spreads the zeros differently over the
// sections (same poles, same product). Throws NumericsError("filter", ...) on bad arguments.
std::vector<Biquad> butter_lowpass_sos(int order, double wn);

// The same filter in transfer-function form, computed as scipy does (zeros and poles multiplied
// out), so it matches scipy.signal.butter(order, wn) to rounding.
TransferFunction butter_lowpass_tf(int order, double wn);

// Product of the sections as one transfer function.
TransferFunction sos_to_tf(const std::vector<Biquad>& sos);

// H(e^{jw}) of the cascade at w radians per sample (w = 2 pi f / fs).
std::complex<double> frequency_response(const std::vector<Biquad>& sos, double w_rad);

// H(1), the gain for a constant input (1 for a low-pass Butterworth up to rounding).
double dc_gain(const std::vector<Biquad>& sos);

// Winter's correction factor for `passes` passes of an `order`-th order Butterworth:
//   C = (2^(1/passes) - 1)^(1/(2 order)).
// Designing each pass with tan(pi fd/fs) = tan(pi fc/fs) / C puts the cascade's -3 dB point at fc.
// passes = 2, order = 2 gives C = 0.8022 (Winter's 0.802).
double cascade_correction(int order, int passes);

// Normalised cutoff Wn (Nyquist = 1) for one pass so that `passes` passes of an `order`-th order
// Butterworth have their overall -3 dB point at cutoff_hz:
//   Wn = (2/pi) atan(tan(pi cutoff_hz / rate_hz) / C).
double cascade_design_wn(double cutoff_hz, double rate_hz, int order, int passes);

// Frequency (Hz) at which `passes` passes of a Butterworth designed at normalised cutoff wn have
// lost 3 dB in total: the inverse of cascade_design_wn.
double cascade_minus3db_hz(double wn, double rate_hz, int order, int passes);

}  // namespace quadwalk
