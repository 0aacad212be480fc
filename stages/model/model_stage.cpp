#include "stages/model/model_stage.hpp"

#include <cmath>
#include <cstdio>

#include "stages/com/com.hpp"
#include "stages/common/constants.hpp"
#include "stages/common/stage_builder.hpp"
#include "stages/energetics/energetics.hpp"
#include "stages/events/events.hpp"
#include "stages/model/limit.hpp"

namespace quadwalk {

std::vector<std::string> ModelStageParams::validate() const {
  std::vector<std::string> out = model.validate();
  if (!(mass_bias_p > 0.0 && mass_bias_p < 1.0)) {
    out.push_back("mass_bias_p must be a fraction in (0, 1), got " + canonical_number(mass_bias_p));
  }
  return out;
}

MatchedModel matched_model(const model::ModelOutput& o, model::StrideSeries series) {
  MatchedModel m;
  m.strategy = o.strategy;
  m.integrator = o.integrator;
  m.I_kgm2 = o.I_kgm2;
  m.E_total_J = o.E_total_J;
  m.theta_hind_rad = o.theta_hind_rad;
  m.theta_fore_rad = o.theta_fore_rad;
  m.phase_geom_pct = o.phase_geom_pct;
  m.phase_time_pct = o.phase_time_pct;
  m.V_model_mps = o.V_model_mps;
  m.Ep_amp_mod_J = o.Ep_amp_mod_J;
  m.Ek_amp_J = o.Ek_amp_J;
  m.Erot_amp_J = o.Erot_amp_J;
  m.dE_hind_J = o.dE_hind_J;
  m.dE_fore_J = o.dE_fore_J;
  m.dE_step_J = o.dE_step_J;
  m.az_min_mps2 = o.az_min_mps2;
  m.contacts = o.contacts;
  m.series = std::move(series);
  std::vector<double> Em_J(m.series.Ep_J.size());
  for (std::size_t k = 0; k < Em_J.size(); ++k) Em_J[k] = m.series.Ep_J[k] + m.series.Ek_J[k];
  // The series cover one stride on a uniform base, so the periodic central difference of the
  // observed COM power (Eq. 7) applies unchanged.
  const double dt_s = m.series.t_s.size() > 1 ? m.series.t_s[1] - m.series.t_s[0] : 0.0;
  m.P_com_W = dt_s > 0.0 ? com_power_W(Em_J, dt_s) : std::vector<double>(Em_J.size(), 0.0);
  return m;
}

std::string walking_limit_warning(const MatchedModel& m) {
  if (!std::isfinite(m.froude_limit)) return "";
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "model: the matched model runs past the walking limit (its vertical acceleration "
                "reaches %.3g m/s^2, below -g): at theta_hind %.1f deg and phase %.1f %% the "
                "stiff-limbed model leaves the ground above Froude number %.3g; its CR and "
                "collision losses describe no walking model",
                m.az_min_mps2, m.theta_hind_rad * 180.0 / pi, m.phase_geom_pct, m.froude_limit);
  return buf;
}

namespace {

h5::Layout<MatchedModel> model_layout() {
  using M = MatchedModel;
  using model::ContactEvent;
  auto col = [](const char* name, const char* unit, std::vector<double> model::StrideSeries::*v) {
    return h5::Layout<M>::TableColumn{name, unit,
                                      [v](M& m) -> std::vector<double>& { return m.series.*v; }};
  };
  using S = model::StrideSeries;
  auto field = [](const char* suffix, const char* unit, double ContactEvent::*v) {
    return h5::Layout<M>::RecordField<ContactEvent>{suffix, unit,
                                                    [v](const ContactEvent& c) { return c.*v; },
                                                    [v](ContactEvent& c, double x) { c.*v = x; }};
  };
  h5::Layout<M> l;
  l.table("series",
          {col("t_s", "s", &S::t_s),
           col("hind_angle_rad", "rad", &S::hind_angle_rad),
           col("body_angle_rad", "rad", &S::body_angle_rad),
           col("x_m", "m", &S::x_m),
           col("z_m", "m", &S::z_m),
           col("vx_mps", "m/s", &S::vx_mps),
           col("vz_mps", "m/s", &S::vz_mps),
           col("ax_mps2", "m/s^2", &S::ax_mps2),
           col("az_mps2", "m/s^2", &S::az_mps2),
           col("Fx_N", "N", &S::Fx_N),
           col("Fz_N", "N", &S::Fz_N),
           col("Ep_J", "J", &S::Ep_J),
           col("Ek_J", "J", &S::Ek_J),
           col("Erot_J", "J", &S::Erot_J),
           {"P_com_W", "W", [](M& m) -> std::vector<double>& { return m.P_com_W; }}},
          "one stride from hind contact, on /com's time base")
      .records<ContactEvent>(
          "contact", &M::contacts,
          {field("_t_s", "s", &ContactEvent::t_s),
           {"_is_fore", "1",
            [](const ContactEvent& c) { return c.foot == model::Foot::fore ? 1.0 : 0.0; },
            [](ContactEvent& c, double x) {
              c.foot = x != 0.0 ? model::Foot::fore : model::Foot::hind;
            }},
           field("_theta_hind_rad", "rad", &ContactEvent::theta_hind_rad),
           field("_x_m", "m", &ContactEvent::x_m),
           field("_z_m", "m", &ContactEvent::z_m),
           field("_gamma_rad", "rad", &ContactEvent::gamma_rad),
           field("_v_before_mps", "m/s", &ContactEvent::v_before_mps),
           field("_v_after_mps", "m/s", &ContactEvent::v_after_mps),
           field("_dE_coll_J", "J", &ContactEvent::dE_coll_J),
           field("_E_before_J", "J", &ContactEvent::E_before_J),
           field("_E_after_J", "J", &ContactEvent::E_after_J),
           field("_dvx_mps", "m/s", &ContactEvent::dvx_mps),
           field("_dvz_mps", "m/s", &ContactEvent::dvz_mps)},
          "the stride's four contacts (Eqs 4-6)")
      .scalar("Ep_amp_mod_J", "J", &M::Ep_amp_mod_J)
      .scalar("Ek_amp_J", "J", &M::Ek_amp_J)
      .scalar("Erot_amp_J", "J", &M::Erot_amp_J)
      .scalar("E_total_J", "J", &M::E_total_J)
      .scalar("theta_hind_rad", "rad", &M::theta_hind_rad, "Eq. 2")
      .scalar("theta_fore_rad", "rad", &M::theta_fore_rad)
      .scalar("phase_geom_pct", "%", &M::phase_geom_pct, "Eq. 3")
      .scalar("phase_time_pct", "%", &M::phase_time_pct, "Eq. 1 from the model's contacts")
      .scalar("V_model_mps", "m/s", &M::V_model_mps, "mean horizontal speed reached")
      .scalar("dE_hind_J", "J", &M::dE_hind_J, "Eq. 6, per step")
      .scalar("dE_fore_J", "J", &M::dE_fore_J, "Eq. 6, per step")
      .scalar("dE_step_J", "J", &M::dE_step_J, "Eq. 6, per step")
      .scalar("az_min_mps2", "m/s^2", &M::az_min_mps2)
      .scalar("I_kgm2", "kg m^2", &M::I_kgm2)
      .scalar("compression_ratio", "1", &M::compression_ratio, "CR, Eq. 9")
      .scalar("compression_ratio_biped", "1", &M::compression_ratio_biped, "CR_biped, Eq. 10")
      .scalar("froude_limit", "1", &M::froude_limit,
              "the walking limit's Froude number when the model ran past it, else NaN")
      .text_as(
          "strategy", &M::strategy, [](model::Strategy s) { return model::to_string(s); },
          model::parse_strategy)
      .text_as(
          "integrator", &M::integrator, [](model::Integrator s) { return model::to_string(s); },
          model::parse_integrator);
  return l;
}

}  // namespace

const StageDecl& model_stage() {
  using P = ModelStageParams;
  using M = MatchedModel;
  using model::Integrator;
  using model::PhaseInput;
  using model::Strategy;
  auto mp = [](auto member) {
    return [member](P & p) -> auto& {
      return p.model.*member;
    };
  };
  auto parsed = [](auto parse) {
    return [parse](const std::string& s) -> std::optional<decltype(parse(s))> {
      try {
        return parse(s);
      } catch (const std::invalid_argument&) {
        return std::nullopt;
      }
    };
  };
  ParamField mass_bias =
      number_param<P>("mass_bias_p", &P::mass_bias_p, "1",
                      "fraction of the back length from hip to the COM (p)", Range::open(0, 1));
  mass_bias.top_level = true;
  static const StageDecl decl =
      StageBuilder<P, M>("model", 8,
                         "the matched stiff-limbed 4-bar linkage model, collision losses "
                         "(Eqs 4-6), CR (Eq. 9) and CR_biped (Eq. 10)")
          .reads({"events", "com", "energetics"})
          .reads_dog({"mass_kg", "hindlimb_m", "forelimb_m", "back_m"})
          .param(integer_param<P>(
              "increments_per_theta", mp(&model::ModelParams::increments_per_theta), "1",
              "hind-angle increments per theta_hind (the paper: 125)", Range::at_least(4)))
          .param(choice_param<P>(
              "integrator", mp(&model::ModelParams::integrator), {"increments", "cvode"},
              [](Integrator v) { return model::to_string(v); }, parsed(model::parse_integrator),
              "the paper's increments or SUNDIALS CVODE"))
          .param(choice_param<P>(
              "strategy", mp(&model::ModelParams::strategy),
              {"immediate", "after_fore", "after_hind"},
              [](Strategy v) { return model::to_string(v); }, parsed(model::parse_strategy),
              "when collision losses are put back"))
          .param(choice_param<P>(
              "phase_input", mp(&model::ModelParams::phase_input), {"geometric", "timing"},
              [](PhaseInput v) { return model::to_string(v); }, parsed(model::parse_phase_input),
              "observed phase used as Eq. 3's geometric phase or matched as Eq. 1's"))
          .param(number_param<P>("speed_rel_tol", mp(&model::ModelParams::speed_rel_tol), "1",
                                 "relative tolerance of the speed match", Range::open(0, 0.01)))
          .param(number_param<P>("cvode_rtol", mp(&model::ModelParams::cvode_rtol), "1",
                                 "CVODE relative tolerance on the hind angle",
                                 Range::open(0, 1e-3)))
          .param(number_param<P>("cvode_atol_rad", mp(&model::ModelParams::cvode_atol_rad), "rad",
                                 "CVODE absolute tolerance on the hind angle", Range::above(0)))
          .param(number_param<P>("inertia_kgm2", mp(&model::ModelParams::inertia_kgm2), "kg m^2",
                                 "body moment of inertia about the COM (<= 0: from p)"))
          .param(number_param<P>("sample_rate_hz", mp(&model::ModelParams::sample_rate_hz), "Hz",
                                 "rate of the model's own series (quadwalk model)",
                                 Range::above(0)))
          .param(integer_param<P>("scan_points", mp(&model::ModelParams::scan_points), "1",
                                  "points per segment of the scans that locate extrema",
                                  Range::at_least(16)))
          .param(mass_bias)
          .compute([](const StageContext& c, const StageData& in, const P& p) {
            const auto& gait = in.get<Gait>("events");
            const auto& com = in.get<ComOutput>("com");
            const auto& energetics = in.get<EnergeticsOutput>("energetics");
            // The matched model: this trial's V, T and phase with the dog's morphology, on the
            // observed stride's time base.
            model::ModelInput min;
            min.morph = {c.dog->hindlimb_m, c.dog->forelimb_m, c.dog->back_m, c.dog->mass_kg,
                         p.mass_bias_p};
            min.V_mps = gait.V_mps;
            min.T_s = gait.T_s;
            min.phase_pct = gait.phase_pct;
            min.sample_own_series = false;  // sampled on the observed time base below
            // No summary column, flag or warning reads the kinetic amplitudes.
            min.kinetic_amplitudes = !c.summary_only;
            const model::ModelOutput run = model::run_model(min, p.model);
            // The series feed no summary column, flag or later stage: a draw that wants only
            // the summary (StageContext::summary_only) does not sample them.
            MatchedModel m = matched_model(
                run, c.summary_only ? model::StrideSeries{} : model::sample_stride(run, com.t_s));
            m.compression_ratio =
                model::compression_ratio(energetics.Ep_amp_J, run.Ep_amp_mod_J);  // Eq. 9
            m.compression_ratio_biped = model::compression_ratio_biped(
                energetics.Ep_amp_J, c.dog->mass_kg, c.dog->hindlimb_m,
                gait.theta_hind_rad);  // Eq. 10
            // Only then, as the limit's scan costs about as much as the run itself.
            if (run.az_min_mps2 <= -g_mps2) {
              m.froude_limit =
                  model::froude_limit(min.morph, run.theta_hind_rad, gait.phase_pct, p.model);
            }
            return m;
          })
          .layout(model_layout())
          .column("CR", "1", "compression ratio (Eq. 9)",
                  [](const M& m) { return m.compression_ratio; })
          .column("Ep_amp_mod_J", "J", "the model's peak-to-peak potential energy",
                  [](const M& m) { return m.Ep_amp_mod_J; })
          .column("CR_biped", "1", "compression ratio against a stiff biped (Eq. 10)",
                  [](const M& m) { return m.compression_ratio_biped; })
          .column("dE_hind_mod_J", "J", "the model's hind-foot collision loss per step (Eq. 6)",
                  [](const M& m) { return m.dE_hind_J; })
          .column("dE_fore_mod_J", "J", "the model's fore-foot collision loss per step (Eq. 6)",
                  [](const M& m) { return m.dE_fore_J; })
          .flags([](const M& m) {
            return std::isfinite(m.froude_limit) ? std::vector<std::string>{"walking_limit"}
                                                 : std::vector<std::string>{};
          })
          .warnings([](const M& m) {
            const std::string w = walking_limit_warning(m);
            return w.empty() ? std::vector<std::string>{} : std::vector<std::string>{w};
          })
          .build();
  return decl;
}

}  // namespace quadwalk
