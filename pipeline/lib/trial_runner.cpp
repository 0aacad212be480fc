#include "pipeline/lib/trial_runner.hpp"

#include <H5Cpp.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <optional>

#include "stages/com/com.hpp"
#include "stages/com/com_h5.hpp"
#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/common/h5store.hpp"
#include "stages/common/provenance.hpp"
#include "stages/common/sha256.hpp"
#include "stages/common/version.hpp"
#include "stages/energetics/energetics.hpp"
#include "stages/energetics/energetics_h5.hpp"
#include "stages/events/events.hpp"
#include "stages/events/events_h5.hpp"
#include "stages/filter/filter.hpp"
#include "stages/filter/filter_h5.hpp"
#include "stages/load/load_h5.hpp"
#include "stages/load/trial_folder.hpp"
#include "stages/model/model.hpp"
#include "stages/model/model_h5.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {

// Bump a stage's version when its numerics or its group's layout change, so stored results
// are recognised as stale (and never read back with the wrong layout).
// 2: scalar results moved from scalar datasets to group attributes (every stage at once).
// 3: the per-event lists (contacts of each foot, the model's contacts) too (events, model).
// 3 (com, energetics), 4 (model): the series became one table per group (h5::write_table).
constexpr long kLoadVersion = 2;
constexpr long kFilterVersion = 2;
constexpr long kEventsVersion = 3;
constexpr long kComVersion = 3;
constexpr long kEnergeticsVersion = 3;
constexpr long kModelVersion = 4;

// Shortest text that reads back to the same double: canonical for hashing.
std::string num_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// The marker of `role` in the loaded trial, by the dog file's mapping.
Eigen::MatrixXd marker_for_role(const Raw& raw, const DogConfig& dog, const std::string& role,
                                const std::vector<Eigen::MatrixXd>& filtered) {
  const std::string& name = dog.markers.at(role);
  const auto idx = raw.marker_index(name);
  if (!idx) {
    std::string have;
    for (const auto& n : raw.marker_names) have += (have.empty() ? "" : ", ") + n;
    const std::string file = raw.sources.size() > 1 ? raw.sources[1].path : "markers.csv";
    throw InputError(file,
                     "no marker '" + name + "' for role " + role + " (columns " + name +
                         "_x/_y/_z expected; markers in the file: " + have +
                         "; map roles with the dog file's markers: table)",
                     1);
  }
  return filtered[*idx];
}

double mean_of(double a, double b) {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return 0.5 * (a + b);
}

// SHA-256 over the names and bytes of every input file in the trial folder
// (sorted by name; hidden files and outputs excluded): any edit of any input
// makes the whole chain stale.
std::string folder_hash(const fs::path& dir, FileCache& cache) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || name.empty() || name[0] == '.') continue;
    if (e.path().extension() == ".h5") continue;
    files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::string all;
  for (const auto& f : files) {
    all += f.filename().string() + " ";
    try {
      all += cache.sha256(f);
    } catch (const InputError&) {
      all += "unreadable";
    }
    all += "\n";
  }
  return sha256_hex(all);
}

// The provenance every stage group would get for these inputs and settings.
std::vector<Provenance> expected_provenance(const fs::path& dir, const DogConfig& dog,
                                            FileCache& files) {
  const StageParams& P = dog.params;
  std::string events_config = section_text(P, "events") + "hindlimb_m=" + num_text(dog.hindlimb_m);
  for (const auto& [role, name] : dog.markers) events_config += "\nmarkers." + role + "=" + name;
  std::vector<Provenance> p;
  p.push_back(make_provenance("raw", kLoadVersion, "", folder_hash(dir, files)));
  p.push_back(
      make_provenance("filter", kFilterVersion, section_text(P, "filter"), p.back().input_hash));
  p.push_back(make_provenance("events", kEventsVersion, events_config, p.back().input_hash));
  p.push_back(make_provenance("com", kComVersion,
                              section_text(P, "com") + "mass_kg=" + num_text(dog.mass_kg),
                              p.back().input_hash));
  p.push_back(make_provenance("energetics", kEnergeticsVersion, "mass_kg=" + num_text(dog.mass_kg),
                              p.back().input_hash));
  p.push_back(make_provenance(
      "model", kModelVersion,
      section_text(P, "model") + "mass_bias_p=" + num_text(P.mass_bias_p) +
          "\nmass_kg=" + num_text(dog.mass_kg) + "\nhindlimb_m=" + num_text(dog.hindlimb_m) +
          "\nforelimb_m=" + num_text(dog.forelimb_m) + "\nback_m=" + num_text(dog.back_m),
      p.back().input_hash));
  return p;
}

// Stage outputs, computed or read back from the previous file.
struct State {
  std::optional<Raw> raw;
  std::optional<FilterOutput> filter;
  std::optional<Gait> gait;
  std::optional<ComOutput> com;
  std::optional<EnergeticsOutput> energetics;
  std::optional<model::StoredModel> model;
};

// The number of leading stage groups of `file` whose input_hash matches.
std::size_t fresh_prefix(const H5::H5File& file, const std::vector<Provenance>& expected) {
  std::size_t k = 0;
  for (; k < expected.size(); ++k) {
    if (!file.nameExists(expected[k].stage)) break;
    const H5::Group g = file.openGroup(expected[k].stage);
    if (!h5::has_attr(g, "input_hash") ||
        h5::attr_string(g, "input_hash") != expected[k].input_hash) {
      break;
    }
  }
  return k;
}

void fill_summary(TrialSummary& s, const State& st, double mass_kg, double hindlimb_m) {
  if (st.gait) {
    const Gait& gait = *st.gait;
    s.direction = gait.direction > 0 ? "+x" : "-x";
    s.V_mps = gait.V_mps;
    s.T_s = gait.T_s;
    s.phase_pct = gait.phase_pct;
    s.theta_hind_deg = gait.theta_hind_rad * 180.0 / pi;
    s.froude = gait.froude;
    s.duty_factor_hind = mean_of(gait.foot(Foot::LH).duty_factor, gait.foot(Foot::RH).duty_factor);
    s.duty_factor_fore = mean_of(gait.foot(Foot::LF).duty_factor, gait.foot(Foot::RF).duty_factor);
  }
  if (st.com) {
    s.plate_mass_kg = st.com->plate_mass_kg;
    s.dvx_resid_mps = st.com->dvx_resid_mps;
    s.dvz_resid_mps = st.com->dvz_resid_mps;
    if (st.com->drift_flag) s.flags = "drift";
  }
  if (st.energetics) {
    s.ER = st.energetics->energy_recovery;
    s.Ep_amp_obs_J = st.energetics->Ep_amp_J;
    s.Ek_amp_J = st.energetics->Ek_amp_J;
  }
  if (st.model && st.energetics && st.gait) {
    s.Ep_amp_mod_J = st.model->Ep_amp_mod_J;
    s.CR = model::compression_ratio(st.energetics->Ep_amp_J, st.model->Ep_amp_mod_J);  // Eq. 9
    s.CR_biped = model::compression_ratio_biped(st.energetics->Ep_amp_J, mass_kg, hindlimb_m,
                                                st.gait->theta_hind_rad);  // Eq. 10
    s.dE_hind_mod_J = st.model->dE_hind_J;
    s.dE_fore_mod_J = st.model->dE_fore_J;
  }
}

}  // namespace

std::string temp_suffix() {
  char host[256] = {0};
  if (::gethostname(host, sizeof host - 1) != 0) host[0] = 0;
  return std::string(".h5.tmp-") + host + "-" + std::to_string(::getpid());
}

bool process_alive(pid_t pid) {
  if (::kill(pid, 0) != 0 && errno == ESRCH) return false;
  // kill(pid, 0) also succeeds for a zombie (a writer killed but not yet reaped by its
  // parent, e.g. a batch worker whose parent was killed with it): it writes nothing more.
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;  // no /proc: trust kill()
  const auto close = line.rfind(')');          // "pid (comm) state ...": comm may hold ')'
  if (close == std::string::npos || close + 2 >= line.size()) return true;
  const char state = line[close + 2];
  return state != 'Z' && state != 'X';
}

void remove_stale_temporaries(const fs::path& dir) {
  char host[256] = {0};
  if (::gethostname(host, sizeof host - 1) != 0) return;
  const std::string prefix = std::string(".h5.tmp-") + host + "-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto at = name.find(prefix);
    if (at == std::string::npos) continue;
    const std::string pid_text = name.substr(at + prefix.size());
    char* end = nullptr;
    const long pid = std::strtol(pid_text.c_str(), &end, 10);
    if (end == pid_text.c_str() || *end != 0 || pid <= 0) continue;
    // Only files whose writer is gone: another live run may be writing.
    if (!process_alive(static_cast<pid_t>(pid))) fs::remove(e.path(), ec);
  }
}

const std::vector<std::string>& stage_groups() {
  static const std::vector<std::string> g = {"raw", "filter",     "events",
                                             "com", "energetics", "model"};
  return g;
}

std::string trial_name(const fs::path& trial_dir) {
  fs::path p = trial_dir.lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

TrialSummary read_trial_summary(const fs::path& h5_file) {
  h5::quiet_errors();
  const H5::H5File f(h5_file.string(), H5F_ACC_RDONLY);
  return summary_from_json(
      nlohmann::json::parse(h5::attr_string(f.openGroup("/"), "summary_json")));
}

TrialRun process_trial(const fs::path& trial_dir, const DogConfig& dog, const fs::path& out_dir,
                       const TrialOptions& options) {
  TrialRun run;
  TrialSummary& s = run.summary;
  s.dog = dog.id;
  s.trial = trial_name(trial_dir);
  const StageParams& P = dog.params;
  h5::quiet_errors();

  std::error_code ec;
  fs::create_directories(out_dir, ec);
  run.h5_file = out_dir / (s.trial + ".h5");
  const fs::path tmp = out_dir / (s.trial + temp_suffix());
  FileCache files;  // each input read and hashed once, for the provenance and the loader
  const std::vector<Provenance> expected = expected_provenance(trial_dir, dog, files);
  const std::string run_hash = expected.back().input_hash;

  // What the existing file already holds.
  std::optional<H5::H5File> old;
  std::size_t reuse = 0;
  if (!options.force && fs::exists(run.h5_file, ec)) {
    try {
      old.emplace(run.h5_file.string(), H5F_ACC_RDONLY);
      const H5::Group old_root = old->openGroup("/");
      if (h5::has_attr(old_root, "run_hash") && h5::attr_string(old_root, "run_hash") == run_hash) {
        run.summary =
            summary_from_json(nlohmann::json::parse(h5::attr_string(old_root, "summary_json")));
        run.up_to_date = true;
        run.reused = stage_groups();
        return run;
      }
      reuse = fresh_prefix(*old, expected);
    } catch (const H5::Exception&) {
      old.reset();  // unreadable: recompute everything
      reuse = 0;
    } catch (const nlohmann::json::exception&) {
      reuse = 0;
    }
  }

  std::optional<H5::H5File> file;
  try {
    file.emplace(h5::create_file(tmp.string()));
  } catch (const H5::Exception& e) {
    s.status = "failed: cannot create " + tmp.string() + ": " + e.getDetailMsg();
    return run;
  }
  H5::Group root = file->openGroup("/");
  h5::set_attr(root, "quadwalk_version", std::string(kQuadwalkVersion));
  h5::set_attr(root, "build_commit", std::string(kBuildCommit));
  h5::set_attr(root, "dog", dog.id);
  h5::set_attr(root, "dog_file", dog.file.string());
  h5::set_attr(root, "breed", dog.breed);
  h5::set_attr(root, "sex", dog.sex);
  h5::set_attr(root, "exclude_from_fig4", static_cast<long>(dog.exclude_from_fig4 ? 1 : 0));
  h5::set_attr(root, "trial", s.trial);
  h5::set_attr(root, "trial_dir", trial_dir.string());
  h5::set_attr(root, "mass_kg", dog.mass_kg);
  h5::set_attr(root, "hindlimb_m", dog.hindlimb_m);
  h5::set_attr(root, "back_m", dog.back_m);
  h5::set_attr(root, "forelimb_m", dog.forelimb_m);

  State st;
  // Stage i: reuse its group from the old file (copy it, read its outputs
  // back) when fresh, else compute it and write a new group.
  auto stage = [&](std::size_t i, const std::function<void(H5::Group&)>& compute,
                   const std::function<void(const H5::Group&)>& load) {
    const std::string& name = expected[i].stage;
    if (i < reuse && old) {
      if (H5Ocopy(old->getId(), name.c_str(), file->getId(), name.c_str(), H5P_DEFAULT,
                  H5P_DEFAULT) < 0) {
        throw H5::GroupIException("H5Ocopy", "cannot copy group " + name);
      }
      load(old->openGroup(name));
      run.reused.push_back(name);
      return;
    }
    H5::Group g = root.createGroup(name);
    compute(g);  // writes the group's data; on a throw the group is left incomplete
    write_provenance(g, expected[i]);
    run.recomputed.push_back(name);
  };

  try {
    stage(
        0,
        [&](H5::Group& g) {
          st.raw = load_trial_folder(trial_dir, &files);
          for (const auto& w : st.raw->warnings) run.log.push_back(w);
          write_raw(g, *st.raw);
        },
        [&](const H5::Group& g) { st.raw = read_raw(g); });
    const Raw& raw = *st.raw;

    stage(
        1,
        [&](H5::Group& g) {
          for (const auto& problem : P.filter.validate(raw.force_rate_hz, raw.marker_rate_hz)) {
            throw ConfigError(dog.file.string(), "filter", problem);
          }
          st.filter = run_filter(
              {raw.force_rate_hz, raw.force_N, raw.marker_rate_hz, raw.markers_m}, P.filter);
          write_filter(g, *st.filter);
        },
        [&](const H5::Group& g) { st.filter = read_filter(g); });

    stage(
        2,
        [&](H5::Group& g) {
          EventsInput ein;
          ein.marker_rate_hz = raw.marker_rate_hz;
          ein.marker_t0_s = raw.marker_t0_s;
          ein.trunk_m = marker_for_role(raw, dog, "trunk", st.filter->markers_m);
          ein.LH_m = marker_for_role(raw, dog, "LH", st.filter->markers_m);
          ein.RH_m = marker_for_role(raw, dog, "RH", st.filter->markers_m);
          ein.LF_m = marker_for_role(raw, dog, "LF", st.filter->markers_m);
          ein.RF_m = marker_for_role(raw, dog, "RF", st.filter->markers_m);
          ein.force_t0_s = raw.force_t0_s;
          ein.force_t_end_s = raw.force_t_end_s();
          ein.hindlimb_m = dog.hindlimb_m;
          st.gait = run_events(ein, P.events);
          write_events(g, *st.gait);
        },
        [&](const H5::Group& g) { st.gait = read_events(g); });

    stage(
        3,
        [&](H5::Group& g) {
          ComInput cin;
          cin.force_rate_hz = raw.force_rate_hz;
          cin.force_t0_s = raw.force_t0_s;
          cin.force_N = st.filter->force_N;
          cin.direction = st.gait->direction;
          cin.H1_s = st.gait->H1_s;
          cin.H2_s = st.gait->H2_s;
          cin.V_mps = st.gait->V_mps;
          cin.mass_kg = dog.mass_kg;
          st.com = run_com(cin, P.com);
          write_com(g, *st.com);
        },
        [&](const H5::Group& g) { st.com = read_com(g); });

    stage(
        4,
        [&](H5::Group& g) {
          st.energetics = run_energetics(
              {dog.mass_kg, st.com->dt_s, st.com->z_m, st.com->vx_mps, st.com->vz_mps});
          write_energetics(g, *st.energetics);
        },
        [&](const H5::Group& g) { st.energetics = read_energetics(g); });

    stage(
        5,
        [&](H5::Group& g) {
          // The matched stiff-limbed model: this trial's V, T and phase with
          // the dog's morphology, on the observed stride's time base.
          model::ModelInput min;
          min.morph = {dog.hindlimb_m, dog.forelimb_m, dog.back_m, dog.mass_kg, P.mass_bias_p};
          min.V_mps = st.gait->V_mps;
          min.T_s = st.gait->T_s;
          min.phase_pct = st.gait->phase_pct;
          min.sample_own_series = false;  // sampled below on the observed time base
          const model::ModelOutput mo = model::run_model(min, P.model);
          model::write_model(g, mo, model::sample_stride(mo, st.com->t_s));
          st.model = model::StoredModel{mo.Ep_amp_mod_J, mo.Erot_amp_J, mo.dE_hind_J, mo.dE_fore_J,
                                        mo.dE_step_J};
        },
        [&](const H5::Group& g) { st.model = model::read_model(g); });
    fill_summary(s, st, dog.mass_kg, dog.hindlimb_m);
  } catch (const InputError& e) {
    s.status = std::string("failed: ") + e.what();
  } catch (const ConfigError& e) {
    s.status = std::string("failed: configuration: ") + e.what();
  } catch (const NumericsError& e) {
    s.status = std::string("failed: ") + e.what();
  } catch (const H5::Exception& e) {
    s.status = "failed: HDF5: " + e.getDetailMsg();
  } catch (const std::exception& e) {
    s.status = std::string("failed: ") + e.what();
  }
  if (!s.ok()) {
    // A failed trial reports no numbers: a partial row would be mistaken
    // for a result.
    TrialSummary failed;
    failed.dog = s.dog;
    failed.trial = s.trial;
    failed.status = s.status;
    s = failed;
  }
  old.reset();
  try {
    h5::set_attr(root, "status", s.status);
    h5::set_attr(root, "summary_json", summary_json(s).dump());
    h5::set_attr(root, "run_hash", run_hash);
    root.close();
    file->close();
  } catch (const H5::Exception& e) {
    fs::remove(tmp, ec);
    s.status = "failed: writing " + run.h5_file.string() + ": " + e.getDetailMsg();
    return run;
  }
  fs::rename(tmp, run.h5_file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    s.status = "failed: cannot move " + tmp.string() + " to " + run.h5_file.string();
  }
  return run;
}

}  // namespace quadwalk
