// report.html and the CSV outputs with hostile names (issue 14): every text and attribute
// escaped, links URL-encoded, a placeholder for a figure not drawn, Table 1 as the paper prints
// it; CSV text fields that a spreadsheet would run as a formula neutralised, numbers untouched.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "pipeline/lib/summaries.hpp"
#include "tests/safety/safety_cli.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using namespace quadwalk::safety;
using quadwalk::testing::TempDir;

namespace {

TrialSummary trial(const std::string& dog, const std::string& name, double theta, double phase) {
  TrialSummary t;
  t.dog = dog;
  t.trial = name;
  t.set_number("theta_hind_deg", theta);
  t.set_number("phase_pct", phase);
  t.set_number("froude", 0.2);
  t.set_number("ER", 0.6);
  return t;
}

DogInfo dog(const std::string& id, const std::string& breed = "Collie") {
  DogInfo d;
  d.id = id;
  d.breed = breed;
  d.sex = "male";
  d.mass_kg = 21.7;
  d.hindlimb_m = 0.46;
  d.back_m = 0.52;
  d.forelimb_m = 0.47;
  return d;
}

// Every attribute value in the page (name="value").
std::vector<std::string> attribute_values(const std::string& html) {
  std::vector<std::string> out;
  const std::regex attr("[a-z]+=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), attr); it != std::sregex_iterator();
       ++it) {
    out.push_back((*it)[1]);
  }
  return out;
}

}  // namespace

TEST(SafetyReport, HostileNamesAreEscapedInTextAndAttributesAndLinksAreEncoded) {
  StudySummary s;
  s.study = "<b>study</b>";
  const std::string evil = "\"><script>alert(1)</script>";
  s.dogs = {dog("d'1")};
  s.trials = {trial("d'1", evil, 24, 12), trial("d'1", "t2", 26, 14)};
  s.trial_files = {"a.h5", "b.h5"};
  s.fig3_trials = {"d'1/" + evil};
  const std::string stem = "fig3_d'1_" + evil;
  const std::string html =
      report_html(s, fig4_texts(s, {}), {.figures = true, .drawn = {"fig4", stem}});
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<b>study"), std::string::npos);
  EXPECT_NE(html.find("&lt;b&gt;study&lt;/b&gt;"), std::string::npos);
  // The link: every byte outside A-Z a-z 0-9 - . _ ~ as %XX, worked out by hand.
  EXPECT_NE(html.find("src=\"fig3_d%271_%22%3E%3Cscript%3Ealert%281%29%3C%2Fscript%3E.svg\""),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("alt=\"Fig. 3 of d&#39;1/&quot;&gt;&lt;script&gt;alert(1)&lt;/script&gt;\""),
            std::string::npos)
      << html;
  for (const auto& v : attribute_values(html)) {
    EXPECT_EQ(v.find_first_of("<>'"), std::string::npos) << v;
  }
}

TEST(SafetyReport, FiguresNotDrawnGetAPlaceholderNotABrokenImage) {
  StudySummary s;
  s.study = "st";
  s.dogs = {dog("dogA")};
  s.trials = {trial("dogA", "t1", 24, 12), trial("dogA", "t2", 26, 14)};
  s.trial_files = {"a.h5", "b.h5"};
  s.fig3_trials = {"dogA/t1"};
  const std::string html = report_html(s, fig4_texts(s, {}), {.figures = true, .drawn = {}});
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_NE(html.find("Fig. 4 was not drawn"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"fig4.gp\">fig4.gp</a>"), std::string::npos);
  EXPECT_NE(html.find("Fig. 3 of dogA/t1 was not drawn"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"fig3_dogA_t1.gp\">"), std::string::npos);
  // Drawn: the image, no placeholder.
  const std::string drawn =
      report_html(s, fig4_texts(s, {}), {.figures = true, .drawn = {"fig4", "fig3_dogA_t1"}});
  EXPECT_NE(drawn.find("<img src=\"fig4.svg\""), std::string::npos);
  EXPECT_NE(drawn.find("<img src=\"fig3_dogA_t1.svg\""), std::string::npos);
  EXPECT_EQ(drawn.find("was not drawn"), std::string::npos);
  // Long captions wrap instead of running off the page.
  EXPECT_NE(html.find("pre{white-space:pre-wrap"), std::string::npos);
}

// Table 1 as the paper prints it: "25.3±2.2", one decimal; one trial: the mean alone.
TEST(SafetyReport, TableOneHasMeansAndSdToOneDecimalAndNoSdForOneTrial) {
  StudySummary s;
  s.study = "st";
  s.dogs = {dog("three"), dog("one"), dog("none")};
  // theta 20, 22, 27: mean 23, s.d. sqrt((9 + 1 + 16) / 2) = sqrt(13) = 3.606;
  // phase 10, 11, 15: mean 12, s.d. sqrt((4 + 1 + 9) / 2) = sqrt(7) = 2.646.
  s.trials = {trial("three", "a", 20, 10), trial("three", "b", 22, 11), trial("three", "c", 27, 15),
              trial("one", "a", 18.34, 9.66)};
  TrialSummary failed;
  failed.dog = "none";
  failed.trial = "x";
  failed.status = "failed: no markers";
  s.trials.push_back(failed);
  const std::string html = report_html(s, fig4_texts(s, {}), {.figures = false, .drawn = {}});
  EXPECT_NE(html.find("<td>3</td><td>23.0&plusmn;3.6</td><td>12.0&plusmn;2.6</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("<td>1</td><td>18.3</td><td>9.7</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<td>0</td><td>&ndash;</td><td>&ndash;</td>"), std::string::npos) << html;
}

// The usual CSV-injection rule: a text field starting with = + - @ (or a tab or carriage
// return) gets a leading ', and is still quoted when it holds a comma or a quote; numbers,
// negative ones included, and quadwalk's own words (direction +x / -x) are left as they are.
TEST(SafetyReport, CsvTextThatASpreadsheetWouldRunIsNeutralisedNumbersAreNot) {
  EXPECT_EQ(csv_text("=HYPERLINK(\"http://x\")"), "\"'=HYPERLINK(\"\"http://x\"\")\"");
  EXPECT_EQ(csv_text("+1"), "'+1");
  EXPECT_EQ(csv_text("-2+3"), "'-2+3");
  EXPECT_EQ(csv_text("@SUM(A1:A9)"), "'@SUM(A1:A9)");
  EXPECT_EQ(csv_text("\tx"), "'\tx");
  EXPECT_EQ(csv_text("=a,b"), "\"'=a,b\"");
  EXPECT_EQ(csv_text("trial_01"), "trial_01");
  EXPECT_EQ(csv_text("a=b"), "a=b");

  StudySummary s;
  s.study = "st";
  s.dogs = {dog("=cmd|' /C calc'!A0", "@breed")};
  TrialSummary t = trial("=cmd|' /C calc'!A0", "-1", 24, 12);
  t.texts["direction"] = "-x";
  t.set_number("dvx_resid_mps", -0.0125);
  s.trials = {t};
  const std::string rows = trials_csv(s);
  const std::string row = rows.substr(rows.find('\n') + 1);
  EXPECT_EQ(row.rfind("'=cmd|' /C calc'!A0,'-1,ok,-x,", 0), 0u) << row;
  EXPECT_NE(row.find(",-0.0125,"), std::string::npos) << row;
  const std::string t1 = table1_csv(s, {});
  EXPECT_NE(t1.find("\n'=cmd|' /C calc'!A0,'@breed,male,21.7,"), std::string::npos) << t1;
  const Fig4Texts f4 = fig4_texts(s, {});
  EXPECT_NE(f4.fits.find("\n'=cmd|' /C calc'!A0,CR,"), std::string::npos) << f4.fits;
  EXPECT_NE(f4.data.find("\n'=cmd|' /C calc'!A0,0.2,0.6,"), std::string::npos) << f4.data;
}

// The whole way: a trial folder named "><script>... drawn as Fig. 3 by `quadwalk run`.
TEST(SafetyReport, ARunWithAHostileTrialNameGivesASafeReportWithItsFigure) {
  const TempDir tmp = TempDir::for_current_test();
  // No '/' or '\': a trial name is one folder name (issue 14, part B).
  const std::string evil = "\"><script>alert(1)<script>";
  const fs::path study = make_study(tmp.path(), "dogA", {evil, "trial_02"}, {"dogA/" + evil});
  const fs::path out = tmp / "out";
  const CliResult r =
      run_quadwalk({"run", study.string(), "-o", out.string(), "-j", "1"}, tmp / "log.txt");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string html = read_text(out / "summary/report.html");
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"fig3_dogA_%22%3E%3Cscript%3Ealert%281%29%3Cscript%3E.svg\""),
            std::string::npos)
      << html;
  EXPECT_GT(fs::file_size(out / "summary" / ("fig3_dogA_" + evil + ".svg")), 1000u);
  for (const auto& v : attribute_values(html)) {
    EXPECT_EQ(v.find_first_of("<>'"), std::string::npos) << v;
  }
}
