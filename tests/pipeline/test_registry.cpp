// The stage registry (pipeline/lib/registry.hpp): a stage declared once flows into every part
// of the pipeline with no other edit, the declarations fit together, every stage's HDF5 layout
// reads back what it wrote, and docs/configuration.md is the registry's own table.

#include "pipeline/lib/registry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/lib/config.hpp"
#include "pipeline/lib/params.hpp"
#include "pipeline/lib/trial_runner.hpp"
#include "stages/common/h5store.hpp"
#include "stages/common/stage_builder.hpp"
#include "stages/energetics/energetics.hpp"
#include "tests/pipeline/trial_fixture.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::TempDir;

namespace {

// A test-only stage: the positive mechanical work per stride (Cavagna's W_ext, already summed
// by the energetics stage) scaled by a setting, and per kilogram.
struct WorkParams {
  double scale = 1.0;
  std::vector<std::string> validate() const {
    return scale > 0 ? std::vector<std::string>{} : std::vector<std::string>{"scale must be > 0"};
  }
};
struct WorkOutput {
  double work_J = 0.0;
  double work_per_kg_J = 0.0;
};

const StageDecl& work_stage() {
  static const StageDecl decl =
      StageBuilder<WorkParams, WorkOutput>("stride_work", 1, "positive COM work per stride")
          .reads({"energetics"})
          .reads_dog({"mass_kg"})
          .param(number_param<WorkParams>("scale", &WorkParams::scale, "1", "a factor",
                                          Range::above(0)))
          .compute([](const StageContext& c, const StageData& in, const WorkParams& p) {
            const auto& e = in.get<EnergeticsOutput>("energetics");
            return WorkOutput{p.scale * e.sum_pos_Em_J, p.scale * e.sum_pos_Em_J / c.dog->mass_kg};
          })
          .layout(h5::Layout<WorkOutput>()
                      .scalar("work_J", "J", &WorkOutput::work_J)
                      .scalar("work_per_kg_J", "J", &WorkOutput::work_per_kg_J))
          .column("stride_work_J", "J", "test column", [](const WorkOutput& o) { return o.work_J; })
          .build();
  return decl;
}

const fs::path kTrial = fixture::source_dir() / "sample_trials/dog3/trial_01";

// dog3's file with extra YAML appended, read against `registry`.
DogConfig dog3_with(const TempDir& tmp, const std::string& extra, const Registry& registry) {
  const fs::path f = tmp / "dog3.yaml";
  fixture::write_text(
      f, fixture::read_text(fixture::source_dir() / "config/dogs/dog3.yaml") + "\n" + extra);
  return load_dog_file(f, ParamSet(registry));
}

}  // namespace

TEST(Registry, BuiltinStagesInPipelineOrder) {
  EXPECT_EQ(builtin_registry().names(),
            (std::vector<std::string>{"raw", "filter", "events", "com", "energetics", "model",
                                      "uncertainty"}));
  // The stages with settings: raw has lab_up (issue 15), energetics none.
  EXPECT_EQ(builtin_registry().sections(),
            (std::vector<std::string>{"raw", "filter", "events", "com", "model", "uncertainty"}));
  // Only the uncertainty stage is optional, and off at its defaults (issue 17).
  for (const StageDecl* s : builtin_registry().stages()) {
    EXPECT_EQ(s->is_enabled(s->default_params()), s->name != "uncertainty") << s->name;
  }
}

TEST(Registry, ExtraStageFlowsIntoProvenanceFileHashAndRow) {
  const Registry registry = builtin_registry().with(&work_stage());
  const TempDir tmp = TempDir::for_current_test();
  // YAML binding: the new section is accepted with no edit of the configuration code.
  const DogConfig dog = dog3_with(tmp, "stride_work: {scale: 2.5}\n", registry);
  EXPECT_DOUBLE_EQ(dog.params.get<WorkParams>("stride_work").scale, 2.5);

  const TrialRun run = process_trial(kTrial, dog, tmp / "out");
  ASSERT_TRUE(run.summary.ok()) << run.summary.status;
  EXPECT_EQ(run.recomputed.back(), "stride_work");

  h5::configure_library();
  const h5::File f = h5::open_read(run.h5_file.string());
  const h5::Group g = f.open_group("stride_work");
  const double sum_pos_Em_J = h5::read_scalar(f.open_group("energetics"), "sum_pos_Em_J");
  // The HDF5 group holds the stage's output and its provenance.
  EXPECT_DOUBLE_EQ(h5::read_scalar(g, "work_J"), 2.5 * sum_pos_Em_J);
  EXPECT_DOUBLE_EQ(h5::read_scalar(g, "work_per_kg_J"), 2.5 * sum_pos_Em_J / dog.mass_kg);
  EXPECT_EQ(h5::attr_string(g, "stage"), "stride_work");
  EXPECT_EQ(h5::attr_long(g, "stage_version"), 1);
  const std::string config = h5::attr_string(g, "config");
  EXPECT_NE(config.find("stride_work.scale=2.5\n"), std::string::npos) << config;
  EXPECT_NE(config.find("dog.mass_kg=21.7\n"), std::string::npos) << config;

  // The summary row: the new column after the built-in ones, in the CSV and the JSON.
  const auto cols = summary_columns(registry);
  EXPECT_EQ(cols.back(), "stride_work_J");
  EXPECT_EQ(cols.size(), summary_columns().size() + 1);
  ASSERT_TRUE(run.summary.number("stride_work_J"));
  EXPECT_DOUBLE_EQ(*run.summary.number("stride_work_J"), 2.5 * sum_pos_Em_J);
  EXPECT_DOUBLE_EQ(summary_json(run.summary, registry)["stride_work_J"].get<double>(),
                   2.5 * sum_pos_Em_J);

  // The config hash: another scale recomputes only the new stage.
  const DogConfig other = dog3_with(tmp, "stride_work: {scale: 3}\n", registry);
  const TrialRun again = process_trial(kTrial, other, tmp / "out");
  ASSERT_TRUE(again.summary.ok()) << again.summary.status;
  EXPECT_EQ(again.recomputed, (std::vector<std::string>{"stride_work"}));
  // Every built-in stage but the uncertainty analysis, which is off.
  EXPECT_EQ(again.reused.size(), builtin_registry().stages().size() - 1);
  EXPECT_DOUBLE_EQ(*again.summary.number("stride_work_J"), 3.0 * sum_pos_Em_J);
}

TEST(Registry, ExtraStageSettingsAreCheckedAtTheirLine) {
  const Registry registry = builtin_registry().with(&work_stage());
  const TempDir tmp = TempDir::for_current_test();
  try {
    dog3_with(tmp, "stride_work:\n  scale: -1\n", registry);
    FAIL() << "a negative scale was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "stride_work.scale");
    EXPECT_NE(std::string(e.what()).find("must be > 0, got -1"), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 0);
  }
  // Without the stage, its section is an unknown key.
  EXPECT_THROW(dog3_with(tmp, "stride_work: {scale: 2}\n", builtin_registry()), ConfigError);
}

TEST(Registry, RefusesDeclarationsThatDoNotFit) {
  static const StageDecl early =
      StageBuilder<NoParams, WorkOutput>("early", 1, "reads a later stage")
          .reads({"stride_work"})
          .compute(
              [](const StageContext&, const StageData&, const NoParams&) { return WorkOutput{}; })
          .layout(h5::Layout<WorkOutput>())
          .build();
  EXPECT_THROW(builtin_registry().with(&early), std::logic_error);
  EXPECT_THROW(builtin_registry().with(builtin_registry().stages()[2]), std::logic_error);
}

// Every declared parameter: its default is inside its valid range, its canonical text reads
// back to the same value, and a value outside the range is refused by the binding.
TEST(Registry, EveryParameterDefaultIsValidAndRoundTrips) {
  for (const StageDecl* s : builtin_registry().stages()) {
    std::any params = s->default_params();
    EXPECT_TRUE(s->validate(params).empty()) << s->name;
    for (const ParamField& p : s->params) {
      const std::string text = p.get(params);
      std::any copy = s->default_params();
      p.set(copy, ParamValue{text, "test.yaml", s->name + "." + p.key, 1, 1});
      EXPECT_EQ(p.get(copy), text) << s->name << "." << p.key;
      if (p.type == "number" || p.type == "integer") {
        EXPECT_TRUE(p.range.contains(std::stod(text))) << s->name << "." << p.key;
      }
      if (p.range.lo) {
        const double below = p.range.lo_open ? *p.range.lo : *p.range.lo - 1.0;
        EXPECT_THROW(p.set(copy, ParamValue{canonical_number(below), "t.yaml", p.key, 3, 4}),
                     ConfigError)
            << s->name << "." << p.key;
      }
    }
  }
}

namespace {

// The text between a page's generated-section markers for `flag`.
std::string generated_part(const std::string& page_name, const std::string& flag) {
  const std::string page = fixture::read_text(fixture::source_dir() / page_name);
  const std::string begin = "<!-- BEGIN GENERATED: quadwalk params " + flag + " -->\n";
  const auto a = page.find(begin);
  if (a == std::string::npos) return "(no marker in " + page_name + ")";
  const auto b = page.find("<!-- END GENERATED -->", a);
  return page.substr(a + begin.size(), b - a - begin.size());
}

}  // namespace

TEST(Registry, ConfigurationPageIsTheRegistrysTable) {
  EXPECT_EQ(generated_part("docs/configuration.md", "--markdown"), param_reference_markdown())
      << "docs/configuration.md is out of date: scripts/update_docs.sh regenerates it";
}

TEST(Registry, PipelinePageHasEveryStagesLayout) {
  EXPECT_EQ(generated_part("docs/pipeline.md", "--layout"), layout_reference_markdown())
      << "docs/pipeline.md is out of date: scripts/update_docs.sh regenerates it";
}
