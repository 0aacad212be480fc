#include "stages/filter/filter_stage.hpp"

#include "stages/common/stage_builder.hpp"
#include "stages/filter/filter.hpp"
#include "stages/load/raw.hpp"

namespace quadwalk {
namespace {

// The per-pass second-order sections as rows b0, b1, b2, a1, a2.
Eigen::MatrixXd sos_matrix(const std::vector<Biquad>& sos) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(sos.size()), 5);
  for (std::size_t i = 0; i < sos.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    m.row(r) << sos[i].b0, sos[i].b1, sos[i].b2, sos[i].a1, sos[i].a2;
  }
  return m;
}

std::vector<Biquad> sos_from(const Eigen::MatrixXd& m) {
  std::vector<Biquad> sos(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    sos[static_cast<std::size_t>(r)] = {m(r, 0), m(r, 1), m(r, 2), m(r, 3), m(r, 4)};
  }
  return sos;
}

// Rows = series (the force, or each marker); columns = filled, segments, dropped, missing for
// x, y, z.
Eigen::MatrixXd gap_table(const std::vector<std::array<ChannelGaps, 3>>& gaps) {
  Eigen::MatrixXd t(static_cast<Eigen::Index>(gaps.size()), 12);
  for (std::size_t i = 0; i < gaps.size(); ++i) {
    for (std::size_t a = 0; a < 3; ++a) {
      const ChannelGaps& c = gaps[i][a];
      const auto r = static_cast<Eigen::Index>(i);
      const auto k = static_cast<Eigen::Index>(4 * a);
      t(r, k + 0) = static_cast<double>(c.filled);
      t(r, k + 1) = static_cast<double>(c.segments);
      t(r, k + 2) = static_cast<double>(c.dropped);
      t(r, k + 3) = static_cast<double>(c.missing);
    }
  }
  return t;
}

std::vector<std::array<ChannelGaps, 3>> gaps_from(const Eigen::MatrixXd& t) {
  std::vector<std::array<ChannelGaps, 3>> gaps(static_cast<std::size_t>(t.rows()));
  for (Eigen::Index r = 0; r < t.rows(); ++r) {
    for (std::size_t a = 0; a < 3; ++a) {
      const auto k = static_cast<Eigen::Index>(4 * a);
      ChannelGaps& c = gaps[static_cast<std::size_t>(r)][a];
      c.filled = static_cast<Eigen::Index>(t(r, k + 0));
      c.segments = static_cast<Eigen::Index>(t(r, k + 1));
      c.dropped = static_cast<Eigen::Index>(t(r, k + 2));
      c.missing = static_cast<Eigen::Index>(t(r, k + 3));
    }
  }
  return gaps;
}

// The design actually used for one record, as attributes <prefix>reading, ... and the
// sections as the dataset <prefix>sos.
void add_design(h5::Layout<FilterOutput>& l, const std::string& prefix,
                FilterDesign FilterOutput::*design) {
  using O = FilterOutput;
  auto at = [design](auto member) {
    return [ design, member ](O & o) -> auto& {
      return (o.*design).*member;
    };
  };
  l.integer(prefix + "applied", at(&FilterDesign::applied))
      .text_as(
          prefix + "reading", at(&FilterDesign::reading),
          [](FilterReading r) { return std::string(to_string(r)); },
          [](const std::string& s) {
            const auto r = parse_filter_reading(s);
            if (!r) throw h5::Error("read filter: unknown reading '" + s + "'");
            return *r;
          })
      .integer(prefix + "order_per_pass", at(&FilterDesign::order_per_pass))
      .integer(prefix + "passes", at(&FilterDesign::passes))
      .integer(prefix + "overall_order", at(&FilterDesign::overall_order))
      .scalar(prefix + "rate_hz", "Hz", at(&FilterDesign::rate_hz))
      .scalar(prefix + "cutoff_hz", "Hz", at(&FilterDesign::cutoff_hz), "requested")
      .scalar(prefix + "design_cutoff_hz", "Hz", at(&FilterDesign::design_cutoff_hz),
              "of each pass, after the double-pass correction")
      .scalar(prefix + "wn", "1", at(&FilterDesign::wn), "scipy's Wn")
      .scalar(prefix + "minus3db_hz", "Hz", at(&FilterDesign::minus3db_hz),
              "where the zero-lag filter is 3 dB down")
      .integer(prefix + "padlen", at(&FilterDesign::padlen), "odd-reflection padding, samples")
      .matrix_as(prefix + "sos", "1", at(&FilterDesign::sos), sos_matrix, sos_from,
                 "second-order sections per pass: b0, b1, b2, a1, a2");
}

h5::Layout<FilterOutput> filter_layout() {
  using O = FilterOutput;
  h5::Layout<O> l;
  l.matrix("force_N", "N", &O::force_N, "filtered Fx, Fy, Fz")
      .array3("markers_m", "m", &O::markers_m, "samples x markers x xyz, filtered");
  add_design(l, "force_", &O::force_design);
  add_design(l, "marker_", &O::marker_design);
  l.matrix_as(
       "force_gaps", "samples", [](O& o) -> std::array<ChannelGaps, 3>& { return o.force_gaps; },
       [](const std::array<ChannelGaps, 3>& g) { return gap_table({g}); },
       [](const Eigen::MatrixXd& t) {
         const auto g = gaps_from(t);
         return g.empty() ? std::array<ChannelGaps, 3>{} : g.front();
       },
       "per axis x, y, z: filled, segments, dropped, missing")
      .matrix_as("marker_gaps", "samples", &O::marker_gaps, gap_table, gaps_from,
                 "one row per marker, columns as force_gaps");
  return l;
}

}  // namespace

const StageDecl& filter_stage() {
  using P = FilterParams;
  static const StageDecl decl =
      StageBuilder<P, FilterOutput>("filter", 3,
                                    "zero-lag Butterworth low-pass of the force and the markers")
          .reads({"raw"})
          .param(choice_param<P>(
              "reading", &P::reading, {"second_order_twice", "fourth_order_design"},
              [](FilterReading r) { return std::string(to_string(r)); },
              [](const std::string& s) { return parse_filter_reading(s); },
              "which reading of the paper's zero-lag fourth-order Butterworth"))
          .param(number_param<P>("cutoff_hz", &P::force_cutoff_hz, "Hz", "GRF low-pass cutoff",
                                 Range::above(0)))
          .param(number_param<P>("marker_cutoff_hz", &P::marker_cutoff_hz, "Hz",
                                 "marker low-pass cutoff", Range::above(0)))
          .param(boolean_param<P>("filter_markers", &P::filter_markers,
                                  "low-pass the markers before differentiation"))
          .param(integer_param<P>("pad_factor", &P::pad_factor, "1",
                                  "odd-reflection padding, in filter lengths",
                                  Range::between(3, 1000)))
          .param(number_param<P>("max_force_gap_s", &P::max_force_gap_s, "s",
                                 "longest GRF gap filled by interpolation", Range::at_least(0)))
          .param(number_param<P>("max_marker_gap_s", &P::max_marker_gap_s, "s",
                                 "longest marker gap filled by interpolation", Range::at_least(0)))
          .compute([](const StageContext& c, const StageData& in, const P& p) {
            const auto& raw = in.get<Raw>("raw");
            // The cutoffs against this trial's sampling rates (below Nyquist): a setting
            // problem, reported against the configuration file.
            for (const auto& problem : p.validate(raw.force_rate_hz, raw.marker_rate_hz)) {
              throw ConfigError(c.config_file, "filter", problem);
            }
            return run_filter(
                FilterInput{raw.force_rate_hz, raw.force_N, raw.marker_rate_hz, raw.markers_m}, p);
          })
          .layout(filter_layout())
          .build();
  return decl;
}

}  // namespace quadwalk
