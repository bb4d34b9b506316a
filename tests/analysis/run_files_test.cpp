#include "dcabot/analysis/run_files.hpp"

#include <gtest/gtest.h>

#include <string>

#include "dcabot/common/error.hpp"

namespace dcabot::analysis {
namespace {

const std::string kHeader = "t_s,cell,antigen,context,true_antigen\n";

std::string error_of(const std::string& text) {
  try {
    parse_presentations(text, "run0/presentations.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(AnalysisRunFiles, PresentationsRoundTrip) {
  const std::string text =
      kHeader + "0.1,3,1002005001,1,1002005002\n0.1,7,1002005001,0,1002005001\n";
  const auto records = parse_presentations(text, "p.csv");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_DOUBLE_EQ(records[0].t_s, 0.1);
  EXPECT_EQ(records[0].cell, 3);
  EXPECT_EQ(records[0].antigen, 1002005001u);
  EXPECT_EQ(records[0].context, 1);
  EXPECT_EQ(records[0].true_antigen, 1002005002u);
  EXPECT_EQ(records[1].context, 0);
  EXPECT_EQ(presentation_records_csv(records), text);
}

TEST(AnalysisRunFiles, ANonDcaClassifiersPresentationsHaveCellMinusOne) {
  const std::string text = kHeader + "0.1,-1,1002005001,1,1002005001\n";
  const auto records = parse_presentations(text, "p.csv");
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].cell, -1);
  EXPECT_EQ(presentation_records_csv(records), text);
}

TEST(AnalysisRunFiles, PresentationsRejectBadRowsNamingFileAndLine) {
  EXPECT_NE(error_of("t_s,antigen\n").find("run0/presentations.csv:1"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0.1,3,1002005001,1\n").find("presentations.csv:2"),
            std::string::npos);
  EXPECT_NE(error_of(kHeader + "0.1,3,1002005001,1,5\n0.2,3,abc,1,5\n").find(":3"),
            std::string::npos);
  EXPECT_NE(error_of(kHeader + "0.1,3,1002005001,2,5\n").find("context"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0.2,3,1,1,5\n0.1,3,1,1,5\n").find("before"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "nan,3,1,1,5\n").find(":2"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0.1,-3,1,1,5\n").find(":2"), std::string::npos);
  EXPECT_NE(error_of(kHeader + "0.1,-2,1,1,5\n").find("cell must be -1 or a cell index"),
            std::string::npos);
  EXPECT_NE(error_of(kHeader + "0.1,3,1,1,5 \n").find(":2"), std::string::npos);
  EXPECT_EQ(error_of(kHeader + "0.1,3,1,1,5\n\n"), "");  // a trailing blank line is fine
}

TEST(AnalysisRunFiles, TrajectoryRoundTripAndRejects) {
  const std::string header =
      "t_s,true_x_m,true_y_m,true_heading_deg,dr_x_m,dr_y_m,dr_heading_deg\n";
  const std::string text = header + "0,1.5,0.4,90,1.5,0.4,90\n0.1,1.5,0.43,90.5,1.5,0.431,90.2\n";
  const auto rows = parse_trajectory(text, "t.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[1].true_y_m, 0.43);
  EXPECT_DOUBLE_EQ(rows[1].dr_heading_deg, 90.2);
  EXPECT_EQ(trajectory_csv(rows), text);
  EXPECT_THROW(parse_trajectory(header + "0,1.5,0.4,90,1.5,0.4\n", "t.csv"), InputError);
  EXPECT_THROW(parse_trajectory("t_s,x\n", "t.csv"), InputError);
  EXPECT_THROW(read_trajectory("/nonexistent/trajectory.csv"), InputError);
}

}  // namespace
}  // namespace dcabot::analysis
