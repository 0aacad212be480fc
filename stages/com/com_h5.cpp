#include "stages/com/com_h5.hpp"

#include "stages/common/h5store.hpp"

namespace quadwalk {

void write_com(H5::Group& g, const ComOutput& c) {
  h5::write_table(g, "series",
                  {{"t_s", &c.t_s, "s"},
                   {"ax_mps2", &c.ax_mps2, "m/s^2"},
                   {"az_mps2", &c.az_mps2, "m/s^2"},
                   {"vx_mps", &c.vx_mps, "m/s"},
                   {"vz_mps", &c.vz_mps, "m/s"},
                   {"z_m", &c.z_m, "m"},
                   {"Fx_N", &c.Fx_N, "N"},
                   {"Fz_N", &c.Fz_N, "N"}});
  h5::write_scalar(g, "dt_s", c.dt_s, "s");
  h5::write_scalar(g, "plate_mass_kg", c.plate_mass_kg, "kg");
  h5::write_scalar(g, "mass_kg", c.mass_kg, "kg");
  h5::write_scalar(g, "dvx_resid_mps", c.dvx_resid_mps, "m/s");
  h5::write_scalar(g, "dvz_resid_mps", c.dvz_resid_mps, "m/s");
  h5::set_attr(g, "step_samples", static_cast<long>(c.step_samples));
  h5::set_attr(g, "drift_flag", static_cast<long>(c.drift_flag ? 1 : 0));
  h5::set_attr(g, "axes",
               std::string("x forward (direction of travel), z up; t_s = 0 at H1; "
                           "z_m relative to its stride mean"));
}

ComOutput read_com(const H5::Group& g) {
  ComOutput c;
  const h5::Table series = h5::read_table(g, "series");
  c.t_s = series.column("t_s");
  c.ax_mps2 = series.column("ax_mps2");
  c.az_mps2 = series.column("az_mps2");
  c.vx_mps = series.column("vx_mps");
  c.vz_mps = series.column("vz_mps");
  c.z_m = series.column("z_m");
  c.Fx_N = series.column("Fx_N");
  c.Fz_N = series.column("Fz_N");
  c.dt_s = h5::read_scalar(g, "dt_s");
  c.plate_mass_kg = h5::read_scalar(g, "plate_mass_kg");
  c.mass_kg = h5::read_scalar(g, "mass_kg");
  c.dvx_resid_mps = h5::read_scalar(g, "dvx_resid_mps");
  c.dvz_resid_mps = h5::read_scalar(g, "dvz_resid_mps");
  c.step_samples = static_cast<int>(h5::attr_long(g, "step_samples"));
  c.drift_flag = h5::attr_long(g, "drift_flag") != 0;
  return c;
}

}  // namespace quadwalk
