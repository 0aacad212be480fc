#include "stages/energetics/energetics_stage.hpp"

#include "stages/com/com.hpp"
#include "stages/common/stage_builder.hpp"
#include "stages/energetics/energetics.hpp"

namespace quadwalk {

const StageDecl& energetics_stage() {
  using E = EnergeticsOutput;
  static const StageDecl decl =
      StageBuilder<NoParams, E>("energetics", 3,
                                "COM energies over the stride, COM power (Eq. 7), energy "
                                "recovery (Eq. 8)")
          .reads({"com"})
          .reads_dog({"mass_kg"})
          .compute([](const StageContext& c, const StageData& in, const NoParams&) {
            const auto& com = in.get<ComOutput>("com");
            return run_energetics({c.dog->mass_kg, com.dt_s, com.z_m, com.vx_mps, com.vz_mps});
          })
          .layout(h5::Layout<E>()
                      .table("series",
                             {{"Ep_J", "J", &E::Ep_J},
                              {"Ek_J", "J", &E::Ek_J},
                              {"Em_J", "J", &E::Em_J},
                              {"P_com_W", "W", &E::P_com_W}},
                             "on /com's time base (com/series t_s)")
                      .scalar("energy_recovery", "1", &E::energy_recovery, "Eq. 8")
                      .scalar("Ep_amp_obs_J", "J", &E::Ep_amp_J, "peak-to-peak Ep")
                      .scalar("Ek_amp_J", "J", &E::Ek_amp_J, "peak-to-peak Ek")
                      .scalar("Em_amp_J", "J", &E::Em_amp_J, "peak-to-peak Ep + Ek")
                      .scalar("sum_pos_Ep_J", "J", &E::sum_pos_Ep_J, "positive increments")
                      .scalar("sum_pos_Ek_J", "J", &E::sum_pos_Ek_J, "positive increments")
                      .scalar("sum_pos_Em_J", "J", &E::sum_pos_Em_J, "positive increments"))
          .column("ER", "1", "energy recovery (Eq. 8)",
                  [](const E& e) { return e.energy_recovery; })
          .column("Ep_amp_obs_J", "J", "observed peak-to-peak potential energy",
                  [](const E& e) { return e.Ep_amp_J; })
          .column("Ek_amp_J", "J", "observed peak-to-peak kinetic energy",
                  [](const E& e) { return e.Ek_amp_J; })
          .build();
  return decl;
}

}  // namespace quadwalk
