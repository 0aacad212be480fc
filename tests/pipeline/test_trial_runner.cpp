// The bundled sample trial through every stage, against the truth its
// generator (quadwalk simulate, config/simulate.yaml) wrote into trial.yaml.
#include "pipeline/lib/trial_runner.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <map>

#include "stages/common/h5store.hpp"
#include "stages/filter/params.hpp"
#include "tests/pipeline/trial_fixture.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::TempDir;

namespace {

DogConfig dog3() {
  return load_dog_file(fixture::source_dir() / "config/dogs/dog3.yaml");
}

}  // namespace

TEST(TrialRunner, SampleTrialMatchesItsTruth) {
  const TempDir tmp = TempDir::for_current_test();
  for (const char* name : {"trial_01", "trial_02", "trial_03"}) {
    SCOPED_TRACE(name);
    const fs::path dir = fixture::source_dir() / "sample_trials/dog3" / name;
    const fs::path out = tmp / "out";
    const TrialRun run = process_trial(dir, dog3(), out);
    const TrialSummary& s = run.summary;
    ASSERT_EQ(s.status, "ok");
    EXPECT_EQ(s.trial, name);
    const double V = fixture::truth_value(dir, "V_mps");
    const double T = fixture::truth_value(dir, "T_s");
    EXPECT_NEAR(*s.number("V_mps"), V, 0.01 * V);
    EXPECT_NEAR(*s.number("T_s"), T, 0.010);
    EXPECT_NEAR(*s.number("phase_pct"), fixture::truth_value(dir, "phase_pct"), 1.0);
    EXPECT_NEAR(*s.number("theta_hind_deg"), fixture::truth_value(dir, "theta_hind_deg"), 0.5);
    EXPECT_NEAR(*s.number("ER"), fixture::truth_value(dir, "ER"), 0.03);
    const double ep = fixture::truth_value(dir, "Ep_amp_J");
    EXPECT_NEAR(*s.number("Ep_amp_obs_J"), ep, 0.05 * ep);
    // The generator adds a plate offset to the lab Fx (truth Fx_offset_N,
    // magnitude 1-2 N) and no net horizontal impulse otherwise: offset / m x
    // step, negative in the direction of travel when the dog walks towards -x.
    const double sign = s.text("direction") == "+x" ? 1.0 : -1.0;
    const double offset_N = fixture::truth_value(dir, "Fx_offset_N");
    EXPECT_NEAR(*s.number("dvx_resid_mps"), sign * offset_N / 21.7 * T / 2, 0.01);
    EXPECT_NEAR(*s.number("plate_mass_kg"), 21.7, 0.05);
    EXPECT_TRUE(fs::exists(run.h5_file));
    // Eq. 9 from the row's own amplitudes.
    EXPECT_DOUBLE_EQ(*s.number("CR"), *s.number("Ep_amp_obs_J") / *s.number("Ep_amp_mod_J"));
  }
}

TEST(TrialRunner, HdfFileHasEveryStageWithUnitsAndProvenance) {
  const fs::path dir = fixture::source_dir() / "sample_trials/dog3/trial_02";
  const TempDir tmp = TempDir::for_current_test();
  const fs::path out = tmp / "out";
  const TrialRun run = process_trial(dir, dog3(), out);
  ASSERT_EQ(run.summary.status, "ok");
  h5::configure_library();
  h5::File f = h5::open_read(run.h5_file.string());
  for (const char* g : {"raw", "filter", "events", "com", "energetics", "model"}) {
    SCOPED_TRACE(g);
    h5::Group grp = f.open_group(g);
    EXPECT_EQ(h5::attr_string(grp, "stage"), g);
    // The version its declaration gives (tests/golden/versions.txt records them too).
    EXPECT_EQ(h5::attr_long(grp, "stage_version"), builtin_registry().find(g)->version);
    EXPECT_EQ(h5::attr_string(grp, "config_hash").size(), 64u);
    EXPECT_EQ(h5::attr_string(grp, "input_hash").size(), 64u);
  }
  h5::Group com = f.open_group("com");
  // The series of a stage are one table; each column's units are listed in field order.
  const h5::Table cs = h5::read_table(com, "series");
  EXPECT_EQ(cs.names, (std::vector<std::string>{"t_s", "ax_mps2", "az_mps2", "vx_mps", "vz_mps",
                                                "z_m", "Fx_N", "Fz_N"}));
  EXPECT_EQ(cs.units[3], "m/s");
  EXPECT_EQ(cs.column("t_s").size(), cs.column("Fz_N").size());
  const h5::Table es = h5::read_table(f.open_group("energetics"), "series");
  EXPECT_EQ(es.units.at(3), "W");
  EXPECT_EQ(es.names.at(3), "P_com_W");
  EXPECT_EQ(h5::read_table(f.open_group("model"), "series").names.size(), 15u);
  // Every other numeric dataset carries `units`.
  EXPECT_EQ(h5::read_units(f.open_group("filter"), "force_N"), "N");
  EXPECT_EQ(h5::attr_string(f.open_group("events"), "direction"), "-x");
  EXPECT_EQ(h5::attr_string(f.open_group("/"), "status"), "ok");
  // Scalar results are attributes of their group, named with their units (write_scalar).
  EXPECT_DOUBLE_EQ(h5::attr_double(f.open_group("events"), "V_mps"), *run.summary.number("V_mps"));
  EXPECT_DOUBLE_EQ(h5::attr_double(f.open_group("energetics"), "energy_recovery"),
                   *run.summary.number("ER"));
  EXPECT_DOUBLE_EQ(h5::attr_double(com, "plate_mass_kg"), *run.summary.number("plate_mass_kg"));
  // Per-event lists too: the model has two hind and two fore contacts per stride.
  EXPECT_EQ(h5::read_list(f.open_group("model"), "contact_is_fore"),
            (std::vector<double>{0, 1, 0, 1}));
  EXPECT_FALSE(h5::read_list(f.open_group("events"), "LH_on_s").empty());
  // The raw group records each source file's SHA-256.
  const auto hashes = h5::read_strings(f.open_group("raw"), "source_sha256");
  EXPECT_EQ(hashes.size(), 3u);
  // No temporary file left behind.
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_EQ(e.path().extension(), ".h5") << e.path();
  }
}

TEST(TrialRunner, ConfigChangeChangesOnlyDownstreamHashes) {
  const fs::path dir = fixture::source_dir() / "sample_trials/dog3/trial_01";
  DogConfig a = dog3();
  DogConfig b = dog3();
  b.params.get<FilterParams>("filter").force_cutoff_hz = 20.0;
  const TempDir tmp = TempDir::for_current_test();
  const TrialRun ra = process_trial(dir, a, tmp / "a");
  const TrialRun rb = process_trial(dir, b, tmp / "b");
  h5::configure_library();
  h5::File fa = h5::open_read(ra.h5_file.string()), fb = h5::open_read(rb.h5_file.string());
  auto hash = [](h5::File& f, const char* g) {
    return h5::attr_string(f.open_group(g), "input_hash");
  };
  EXPECT_EQ(hash(fa, "raw"), hash(fb, "raw"));
  EXPECT_NE(hash(fa, "filter"), hash(fb, "filter"));
  EXPECT_NE(hash(fa, "com"), hash(fb, "com"));
}

// No time stamps or other run-dependent bytes: the same inputs and configuration give the
// same file, byte for byte (a stored result can be checked by recomputing it).
TEST(TrialRunner, SameInputsGiveByteIdenticalFiles) {
  const fs::path dir = fixture::source_dir() / "sample_trials/dog3/trial_01";
  const TempDir tmp = TempDir::for_current_test();
  const fs::path a = tmp / "a";
  const fs::path b = tmp / "b";
  TrialOptions force;
  force.force = true;
  const TrialRun ra = process_trial(dir, dog3(), a, force);
  const TrialRun rb = process_trial(dir, dog3(), b, force);
  ASSERT_EQ(ra.summary.status, "ok");
  ASSERT_EQ(rb.summary.status, "ok");
  auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string fa = bytes(ra.h5_file), fb = bytes(rb.h5_file);
  EXPECT_GT(fa.size(), 100000u);
  EXPECT_TRUE(fa == fb) << "files differ: " << ra.h5_file << " " << rb.h5_file;
}
