#include "stages/filter/filter_h5.hpp"

#include "stages/common/h5store.hpp"

namespace quadwalk {
namespace {

void write_design(H5::Group& g, const std::string& prefix, const FilterDesign& d) {
  h5::set_attr(g, prefix + "applied", static_cast<long>(d.applied ? 1 : 0));
  h5::set_attr(g, prefix + "reading", std::string(to_string(d.reading)));
  h5::set_attr(g, prefix + "order_per_pass", static_cast<long>(d.order_per_pass));
  h5::set_attr(g, prefix + "passes", static_cast<long>(d.passes));
  h5::set_attr(g, prefix + "overall_order", static_cast<long>(d.overall_order));
  h5::set_attr(g, prefix + "rate_hz", d.rate_hz);
  h5::set_attr(g, prefix + "cutoff_hz", d.cutoff_hz);
  h5::set_attr(g, prefix + "design_cutoff_hz", d.design_cutoff_hz);
  h5::set_attr(g, prefix + "minus3db_hz", d.minus3db_hz);
  h5::set_attr(g, prefix + "padlen", static_cast<long>(d.padlen));
}

Eigen::MatrixXd gap_table(const std::vector<std::array<ChannelGaps, 3>>& gaps) {
  // rows = series, columns = filled, segments, dropped, missing for x, y, z
  Eigen::MatrixXd t(static_cast<Eigen::Index>(gaps.size()), 12);
  for (std::size_t i = 0; i < gaps.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      const ChannelGaps& c = gaps[i][static_cast<std::size_t>(a)];
      const auto r = static_cast<Eigen::Index>(i);
      t(r, 4 * a + 0) = static_cast<double>(c.filled);
      t(r, 4 * a + 1) = static_cast<double>(c.segments);
      t(r, 4 * a + 2) = static_cast<double>(c.dropped);
      t(r, 4 * a + 3) = static_cast<double>(c.missing);
    }
  }
  return t;
}

}  // namespace

void write_filter(H5::Group& g, const FilterOutput& out) {
  h5::write_matrix(g, "force_N", out.force_N, "N");
  h5::write_array3(g, "markers_m", out.markers_m, "m");
  write_design(g, "force_", out.force_design);
  write_design(g, "marker_", out.marker_design);
  h5::write_matrix(g, "force_gaps", gap_table({out.force_gaps}), "samples");
  h5::write_matrix(g, "marker_gaps", gap_table(out.marker_gaps), "samples");
  h5::set_attr(g, "gaps_columns",
               std::string("per axis x,y,z: filled, segments, dropped, missing"));
}

FilterOutput read_filter(const H5::Group& g) {
  FilterOutput out;
  out.force_N = h5::read_matrix(g, "force_N");
  out.markers_m = h5::read_array3(g, "markers_m");
  return out;
}

}  // namespace quadwalk
