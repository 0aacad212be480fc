#include "pipeline/lib/summary.hpp"

#include <gtest/gtest.h>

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
  s.V_mps = 1.23456789;
  s.direction = "+x";
  const std::string row = summary_csv_row(s);
  EXPECT_NE(row.find(",+x,1.23457,"), std::string::npos);
  EXPECT_DOUBLE_EQ(summary_json(s)["V_mps"].get<double>(), 1.23456789);
}
