#include "stages/com/com_stage.hpp"

#include "stages/com/com.hpp"
#include "stages/common/stage_builder.hpp"
#include "stages/events/events.hpp"
#include "stages/filter/filter.hpp"
#include "stages/load/raw.hpp"

namespace quadwalk {

const StageDecl& com_stage() {
  using C = ComOutput;
  using P = ComParams;
  static const StageDecl decl =
      StageBuilder<P, C>("com", 3,
                         "COM motion from the force over one step with the drift constraints")
          .reads({"raw", "filter", "events"})
          .reads_dog({"mass_kg"})
          .param(number_param<P>("mass_tolerance", &P::mass_tolerance, "1",
                                 "largest |plate mass - mass| / mass before the trial fails",
                                 Range::open(0, 1)))
          .param(number_param<P>("drift_limit_mps", &P::drift_limit_mps, "m/s",
                                 "residual drift above which a trial is flagged", Range::above(0)))
          .compute([](const StageContext& c, const StageData& in, const P& p) {
            const auto& raw = in.get<Raw>("raw");
            const auto& gait = in.get<Gait>("events");
            ComInput cin;
            cin.force_rate_hz = raw.force_rate_hz;
            cin.force_t0_s = raw.force_t0_s;
            cin.force_N = in.get<FilterOutput>("filter").force_N;
            cin.direction = gait.direction;
            cin.H1_s = gait.H1_s;
            cin.H2_s = gait.H2_s;
            cin.V_mps = gait.V_mps;
            cin.mass_kg = c.dog->mass_kg;
            return run_com(cin, p);
          })
          .layout(h5::Layout<C>()
                      .table("series",
                             {{"t_s", "s", &C::t_s},
                              {"ax_mps2", "m/s^2", &C::ax_mps2},
                              {"az_mps2", "m/s^2", &C::az_mps2},
                              {"vx_mps", "m/s", &C::vx_mps},
                              {"vz_mps", "m/s", &C::vz_mps},
                              {"z_m", "m", &C::z_m},
                              {"Fx_N", "N", &C::Fx_N},
                              {"Fz_N", "N", &C::Fz_N}},
                             "one stride (two copies of the step) from H1")
                      .scalar("dt_s", "s", &C::dt_s)
                      .scalar("plate_mass_kg", "kg", &C::plate_mass_kg, "mean(Fz)/g over the step")
                      .scalar("mass_kg", "kg", &C::mass_kg)
                      .scalar("dvx_resid_mps", "m/s", &C::dvx_resid_mps)
                      .scalar("dvz_resid_mps", "m/s", &C::dvz_resid_mps)
                      .integer("step_samples", &C::step_samples)
                      .integer("drift_flag", &C::drift_flag)
                      .note("axes",
                            "x forward (direction of travel), z up; t_s = 0 at H1; z_m relative "
                            "to its stride mean"))
          .column("dvx_resid_mps", "m/s", "net horizontal impulse / m over the step",
                  [](const C& c) { return c.dvx_resid_mps; })
          .column("dvz_resid_mps", "m/s", "net (Fz - m g) impulse / m over the step",
                  [](const C& c) { return c.dvz_resid_mps; })
          .column("plate_mass_kg", "kg", "mean(Fz)/g over the step",
                  [](const C& c) { return c.plate_mass_kg; })
          .flags([](const C& c) {
            return c.drift_flag ? std::vector<std::string>{"drift"} : std::vector<std::string>{};
          })
          .build();
  return decl;
}

}  // namespace quadwalk
