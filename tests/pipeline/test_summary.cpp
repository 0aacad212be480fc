#include "pipeline/lib/summary.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

using namespace quadwalk;

TEST(Summary, HeaderStartsWithTheInterfaceColumns) {
  // docs/spec/interface.md, trials.csv.
  const std::string interface =
      "dog,trial,status,direction,V_mps,T_s,phase_pct,theta_hind_deg,froude,ER,CR,Ep_amp_obs_J,"
      "Ep_amp_mod_J,dvx_resid_mps,dvz_resid_mps";
  EXPECT_EQ(summary_csv_header().substr(0, interface.size()), interface);
}

TEST(Summary, FailedRowQuotesReasonAndLeavesNumbersEmpty) {
  TrialSummary s;
  s.dog = "dog3";
  s.trial = "t1";
  s.status = "failed: grf.csv:3:2: field 'Fx': expected a number, got 'a,b'";
  // Every field after status is empty: one comma per remaining column.
  EXPECT_EQ(summary_csv_row(s),
            "dog3,t1,\"failed: grf.csv:3:2: field 'Fx': expected a number, got 'a,b'\"" +
                std::string(summary_columns().size() - 3, ','));
  const auto j = summary_json(s);
  EXPECT_TRUE(j["ER"].is_null());
  EXPECT_EQ(j.size(), summary_columns().size());
}

TEST(Summary, NumbersWithSixSignificantDigits) {
  TrialSummary s;
  s.set_number("V_mps", 1.23456789);
  s.texts["direction"] = "+x";
  const std::string row = summary_csv_row(s);
  EXPECT_NE(row.find(",+x,1.23457,"), std::string::npos);
  EXPECT_DOUBLE_EQ(summary_json(s)["V_mps"].get<double>(), 1.23456789);
}

// One representation of "no value" everywhere: a NaN (a duty factor without a complete contact
// cycle) is an empty CSV field and a JSON null, the same whether the row was computed in this
// process or came back through JSON from a batch worker.
TEST(Summary, NaNIsAnEmptyFieldInEveryPath) {
  TrialSummary s;
  s.set_number("duty_factor_hind", std::numeric_limits<double>::quiet_NaN());
  s.set_number("V_mps", 1.5);
  EXPECT_FALSE(s.number("duty_factor_hind"));
  const auto cols = summary_columns();
  const auto at = std::find(cols.begin(), cols.end(), "duty_factor_hind") - cols.begin();
  const std::string row = summary_csv_row(s);
  std::vector<std::string> fields;
  std::string f;
  for (char c : row + ",") {
    if (c == ',') {
      fields.push_back(f);
      f.clear();
    } else {
      f += c;
    }
  }
  ASSERT_EQ(fields.size(), cols.size());
  EXPECT_EQ(fields[static_cast<std::size_t>(at)], "");
  EXPECT_TRUE(summary_json(s)["duty_factor_hind"].is_null());
  const TrialSummary back = summary_from_json(nlohmann::json::parse(summary_json(s).dump()));
  EXPECT_EQ(summary_csv_row(back), row);
}

// The full column list: the interface's 15 in order, flags, then the 7 extra columns in the
// order trials.csv has always had (docs/spec/interface.md).
TEST(Summary, ColumnsAreTheContractedOnes) {
  EXPECT_EQ(summary_csv_header(),
            "dog,trial,status,direction,V_mps,T_s,phase_pct,theta_hind_deg,froude,ER,CR,"
            "Ep_amp_obs_J,Ep_amp_mod_J,dvx_resid_mps,dvz_resid_mps,flags,plate_mass_kg,Ek_amp_J,"
            "duty_factor_hind,duty_factor_fore,CR_biped,dE_hind_mod_J,dE_fore_mod_J");
}
