#include "pipeline/lib/trial_runner.hpp"

#include <H5Cpp.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <optional>

#include "stages/com/com.hpp"
#include "stages/com/com_h5.hpp"
#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"
#include "stages/common/h5store.hpp"
#include "stages/common/provenance.hpp"
#include "stages/energetics/energetics.hpp"
#include "stages/energetics/energetics_h5.hpp"
#include "stages/events/events.hpp"
#include "stages/events/events_h5.hpp"
#include "stages/filter/filter.hpp"
#include "stages/filter/filter_h5.hpp"
#include "stages/load/load_h5.hpp"
#include "stages/load/trial_folder.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {

// Bump a stage's version when its numerics change, so stored results are
// recognised as stale.
constexpr long kLoadVersion = 1;
constexpr long kFilterVersion = 1;
constexpr long kEventsVersion = 1;
constexpr long kComVersion = 1;
constexpr long kEnergeticsVersion = 1;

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
                     "no marker '" + name + "' for role " + role +
                         " (columns " + name + "_x/_y/_z expected; markers in the file: " + have +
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

}  // namespace

std::string trial_name(const fs::path& trial_dir) {
  fs::path p = trial_dir.lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

TrialRun process_trial(const fs::path& trial_dir, const DogConfig& dog, const fs::path& out_dir) {
  TrialRun run;
  TrialSummary& s = run.summary;
  s.dog = dog.id;
  s.trial = trial_name(trial_dir);
  const StageParams& P = dog.params;

  std::error_code ec;
  fs::create_directories(out_dir, ec);
  run.h5_file = out_dir / (s.trial + ".h5");
  const fs::path tmp = out_dir / (s.trial + ".h5.tmp-" + std::to_string(::getpid()));

  h5::quiet_errors();
  std::optional<H5::H5File> file;
  try {
    file.emplace(tmp.string(), H5F_ACC_TRUNC);
  } catch (const H5::Exception& e) {
    s.status = "failed: cannot create " + tmp.string() + ": " + e.getDetailMsg();
    return run;
  }
  H5::Group root = file->openGroup("/");
  h5::set_attr(root, "quadwalk_version", std::string("0.1.0"));
  h5::set_attr(root, "dog", dog.id);
  h5::set_attr(root, "dog_file", dog.file.string());
  h5::set_attr(root, "trial", s.trial);
  h5::set_attr(root, "trial_dir", trial_dir.string());
  h5::set_attr(root, "mass_kg", dog.mass_kg);
  h5::set_attr(root, "hindlimb_m", dog.hindlimb_m);
  h5::set_attr(root, "back_m", dog.back_m);
  h5::set_attr(root, "forelimb_m", dog.forelimb_m);

  auto stage_group = [&](const std::string& name, long version, const std::string& config,
                         const std::string& upstream) {
    H5::Group g = root.createGroup(name);
    const Provenance p = make_provenance(name, version, config, upstream);
    write_provenance(g, p);
    return std::pair{g, p.input_hash};
  };

  try {
    // load
    const Raw raw = load_trial_folder(trial_dir);
    for (const auto& w : raw.warnings) run.log.push_back(w);
    std::string sources;
    for (const auto& src : raw.sources) sources += src.sha256 + "\n";
    auto [g_raw, h_raw] = stage_group("raw", kLoadVersion, "", sources);
    write_raw(g_raw, raw);

    // filter
    for (const auto& problem : P.filter.validate(raw.force_rate_hz, raw.marker_rate_hz)) {
      throw ConfigError(dog.file.string(), "filter", problem);
    }
    const FilterOutput filt =
        run_filter({raw.force_rate_hz, raw.force_N, raw.marker_rate_hz, raw.markers_m}, P.filter);
    auto [g_filt, h_filt] = stage_group("filter", kFilterVersion, section_text(P, "filter"), h_raw);
    write_filter(g_filt, filt);

    // events
    EventsInput ein;
    ein.marker_rate_hz = raw.marker_rate_hz;
    ein.marker_t0_s = raw.marker_t0_s;
    ein.trunk_m = marker_for_role(raw, dog, "trunk", filt.markers_m);
    ein.LH_m = marker_for_role(raw, dog, "LH", filt.markers_m);
    ein.RH_m = marker_for_role(raw, dog, "RH", filt.markers_m);
    ein.LF_m = marker_for_role(raw, dog, "LF", filt.markers_m);
    ein.RF_m = marker_for_role(raw, dog, "RF", filt.markers_m);
    ein.force_t0_s = raw.force_t0_s;
    ein.force_t_end_s = raw.force_t_end_s();
    ein.hindlimb_m = dog.hindlimb_m;
    std::string events_config = section_text(P, "events") + "hindlimb_m=" + num_text(dog.hindlimb_m);
    for (const auto& [role, name] : dog.markers) events_config += "\nmarkers." + role + "=" + name;
    const Gait gait = run_events(ein, P.events);
    auto [g_ev, h_ev] = stage_group("events", kEventsVersion, events_config, h_filt);
    write_events(g_ev, gait);
    s.direction = gait.direction > 0 ? "+x" : "-x";
    s.V_mps = gait.V_mps;
    s.T_s = gait.T_s;
    s.phase_pct = gait.phase_pct;
    s.theta_hind_deg = gait.theta_hind_rad * 180.0 / pi;
    s.froude = gait.froude;
    s.duty_factor_hind =
        mean_of(gait.foot(Foot::LH).duty_factor, gait.foot(Foot::RH).duty_factor);
    s.duty_factor_fore =
        mean_of(gait.foot(Foot::LF).duty_factor, gait.foot(Foot::RF).duty_factor);

    // com
    ComInput cin;
    cin.force_rate_hz = raw.force_rate_hz;
    cin.force_t0_s = raw.force_t0_s;
    cin.force_N = filt.force_N;
    cin.direction = gait.direction;
    cin.H1_s = gait.H1_s;
    cin.H2_s = gait.H2_s;
    cin.V_mps = gait.V_mps;
    cin.mass_kg = dog.mass_kg;
    const ComOutput com = run_com(cin, P.com);
    auto [g_com, h_com] = stage_group(
        "com", kComVersion, section_text(P, "com") + "mass_kg=" + num_text(dog.mass_kg), h_ev);
    write_com(g_com, com);
    s.plate_mass_kg = com.plate_mass_kg;
    s.dvx_resid_mps = com.dvx_resid_mps;
    s.dvz_resid_mps = com.dvz_resid_mps;
    if (com.drift_flag) s.flags = "drift";

    // energetics
    const EnergeticsOutput en = run_energetics({dog.mass_kg, com.dt_s, com.z_m, com.vx_mps, com.vz_mps});
    auto [g_en, h_en] = stage_group("energetics", kEnergeticsVersion, "", h_com);
    write_energetics(g_en, en);
    s.ER = en.energy_recovery;
    s.Ep_amp_obs_J = en.Ep_amp_J;
    s.Ek_amp_J = en.Ek_amp_J;
  } catch (const InputError& e) {
    s.status = std::string("failed: ") + e.what();
  } catch (const ConfigError& e) {
    s.status = std::string("failed: configuration: ") + e.what();
  } catch (const NumericsError& e) {
    s.status = std::string("failed: ") + e.what();
  } catch (const H5::Exception& e) {
    s.status = "failed: writing " + run.h5_file.string() + ": " + e.getDetailMsg();
  } catch (const std::exception& e) {
    s.status = std::string("failed: ") + e.what();
  }
  if (!s.ok()) {
    // A failed trial reports no numbers: a partial row would be mistaken
    // for a result.
    const TrialSummary keep = s;
    s = TrialSummary{};
    s.dog = keep.dog;
    s.trial = keep.trial;
    s.status = keep.status;
  }
  try {
    h5::set_attr(root, "status", s.status);
    h5::set_attr(root, "summary_json", summary_json(s).dump());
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
