#include "stages/simulate/simulate_yaml.hpp"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <string>

#include "stages/common/errors.hpp"

namespace quadwalk::simulate {

namespace {

struct Reader {
  std::string file;

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key,
                         const std::string& msg) const {
    const auto m = n.Mark();
    throw ConfigError(file, key, msg, m.line >= 0 ? m.line + 1 : 0,
                      m.column >= 0 ? m.column + 1 : 0);
  }

  template <typename T>
  T get(const YAML::Node& n, const std::string& key, const char* what) const {
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(n, key, fmt::format("expected {}", what));
    }
  }
  double num(const YAML::Node& n, const std::string& key) const {
    return get<double>(n, key, "a number");
  }
  int integer(const YAML::Node& n, const std::string& key) const {
    return get<int>(n, key, "an integer");
  }

  // Calls the handler of each key of map `n`; unknown keys are errors.
  void map(const YAML::Node& n, const std::string& prefix,
           const std::map<std::string, std::function<void(const YAML::Node&, const std::string&)>>&
               h) const {
    if (!n.IsMap()) fail(n, prefix, "expected a mapping");
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      const std::string full = prefix.empty() ? k : prefix + "." + k;
      const auto it = h.find(k);
      if (it == h.end()) {
        std::string known;
        for (const auto& e : h) known += (known.empty() ? "" : ", ") + e.first;
        fail(kv.first, full, "unknown key (known: " + known + ")");
      }
      it->second(kv.second, full);
    }
  }
};

}  // namespace

StudySimParams load_generator_file(const std::filesystem::path& path) {
  Reader r{path.string()};
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::BadFile&) {
    throw ConfigError(path.string(), "", "cannot read the file");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path.string(), "", e.msg, e.mark.line + 1, e.mark.column + 1);
  }
  StudySimParams p;
  MeasurementParams& m = p.measurement;
  FeetParams& f = p.feet;
  auto d = [&](double& v) {
    return [&r, &v](const YAML::Node& n, const std::string& k) { v = r.num(n, k); };
  };
  auto i = [&](int& v) {
    return [&r, &v](const YAML::Node& n, const std::string& k) { v = r.integer(n, k); };
  };
  r.map(root, "",
        {{"seed",
          [&](const YAML::Node& n, const std::string& k) {
            p.seed = r.get<std::uint64_t>(n, k, "a non-negative integer");
          }},
         {"measurement",
          [&](const YAML::Node& n, const std::string& k) {
            r.map(n, k,
                  {{"force_rate_hz", d(m.force_rate_hz)},
                   {"marker_rate_hz", d(m.marker_rate_hz)},
                   {"force_noise_N", d(m.force_noise_N)},
                   {"plate_offset_Fx_max_N", d(m.plate_offset_Fx_max_N)},
                   {"plate_offset_Fz_max_N", d(m.plate_offset_Fz_max_N)},
                   {"mains_hum_N", d(m.mains_hum_N)},
                   {"mains_hz", d(m.mains_hz)},
                   {"mains_hum_fraction", d(m.mains_hum_fraction)},
                   {"marker_noise_m", d(m.marker_noise_m)},
                   {"gaps_per_trial", i(m.gaps_per_trial)},
                   {"gap_min_frames", i(m.gap_min_frames)},
                   {"gap_max_frames", i(m.gap_max_frames)},
                   {"alternate_direction", [&](const YAML::Node& nn, const std::string& kk) {
                      m.alternate_direction = r.get<bool>(nn, kk, "true or false");
                    }}});
          }},
         {"feet",
          [&](const YAML::Node& n, const std::string& k) {
            r.map(n, k,
                  {{"swing_height_frac", d(f.swing_height_frac)},
                   {"touchdown_accel_mps2", d(f.touchdown_accel_mps2)},
                   {"stance_marker_z_m", d(f.stance_marker_z_m)},
                   {"half_width_frac", d(f.half_width_frac)},
                   {"lateral_force_frac", d(f.lateral_force_frac)}});
          }},
         {"dogs", [&](const YAML::Node& n, const std::string& k) {
            if (!n.IsSequence()) r.fail(n, k, "expected a list of dogs");
            for (std::size_t j = 0; j < n.size(); ++j) {
              DogSimParams g;
              const std::string pk = fmt::format("{}[{}]", k, j);
              r.map(n[j], pk,
                    {{"dog_file",
                      [&](const YAML::Node& x, const std::string& kk) {
                        g.dog_file = r.get<std::string>(x, kk, "a path");
                      }},
                     {"n_trials", i(g.n_trials)},
                     {"froude",
                      [&](const YAML::Node& x, const std::string& kk) {
                        if (!x.IsSequence() || x.size() != 2) r.fail(x, kk, "expected [min, max]");
                        g.froude_min = r.num(x[0], kk);
                        g.froude_max = r.num(x[1], kk);
                      }},
                     {"theta_hind_deg",
                      [&](const YAML::Node& x, const std::string& kk) {
                        r.map(x, kk,
                              {{"mean", d(g.theta_hind_mean_deg)},
                               {"sd", d(g.theta_hind_sd_deg)},
                               {"speed_corr", d(g.theta_speed_corr)}});
                      }},
                     {"phase_pct",
                      [&](const YAML::Node& x, const std::string& kk) {
                        r.map(x, kk, {{"mean", d(g.phase_mean_pct)}, {"sd", d(g.phase_sd_pct)}});
                      }},
                     {"duty_factor",
                      [&](const YAML::Node& x, const std::string& kk) {
                        r.map(x, kk,
                              {{"at_fr0", d(g.duty_factor.at_fr0)},
                               {"per_fr", d(g.duty_factor.per_fr)},
                               {"fore_extra", d(g.fore_duty_extra)}});
                      }},
                     {"compliance",
                      [&](const YAML::Node& x, const std::string& kk) {
                        r.map(x, kk,
                              {{"gait",
                                [&](const YAML::Node& y, const std::string& k3) {
                                  g.gait = r.get<std::string>(y, k3, "vaulting or bouncing");
                                }},
                               {"cr_at_fr0", d(g.compression_ratio.at_fr0)},
                               {"cr_per_fr", d(g.compression_ratio.per_fr)},
                               {"cr_sd", d(g.compression_ratio_sd)}});
                      }},
                     {"fore_aft", [&](const YAML::Node& x, const std::string& kk) {
                        r.map(x, kk,
                              {{"kx_at_fr0", d(g.fore_aft.at_fr0)},
                               {"kx_per_fr", d(g.fore_aft.per_fr)},
                               {"hind_propulsion_frac", d(g.hind_propulsion_frac)}});
                      }}});
              if (g.dog_file.empty()) r.fail(n[j], pk + ".dog_file", "missing required key");
              p.dogs.push_back(g);
            }
          }}});
  const auto problems = p.validate();
  if (!problems.empty()) {
    std::string all;
    for (const auto& s : problems) all += (all.empty() ? "" : "; ") + s;
    throw ConfigError(path.string(), "", "invalid generator settings: " + all);
  }
  return p;
}

}  // namespace quadwalk::simulate
