// The CSV stream reader: valid rows, and every rejection names file, line and column.
#include <gtest/gtest.h>

#include <string>

#include "dcabot/common/error.hpp"
#include "dcabot/dca/stream.hpp"

namespace dcabot::dca {
namespace {

const std::string kHeader = "t_s,pamp,danger,safe,antigen,copies\n";

std::string rejection(const std::string& text) {
  try {
    parse_stream(text, "stream.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Stream, ParsesRows) {
  const auto rows = parse_stream(kHeader +
                                     "0.1,1.5,20,80,1042,27\r\n"
                                     "0.2, 0 ,1e1,-3,,\n"
                                     "0.2,0,0,0,,5\n"
                                     "0.3,0,0,0,7,0\n\n",
                                 "s.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].t_s, 0.1);
  EXPECT_EQ(rows[0].signals.pamp, 1.5);
  EXPECT_EQ(rows[0].signals.danger, 20.0);
  EXPECT_EQ(rows[0].signals.safe, 80.0);
  EXPECT_EQ(rows[0].antigen, AntigenType{1042});
  EXPECT_EQ(rows[0].copies, 27);
  EXPECT_EQ(rows[0].line, 2);
  EXPECT_EQ(rows[1].signals.danger, 10.0);
  EXPECT_EQ(rows[1].signals.safe, -3.0);
  EXPECT_FALSE(rows[1].antigen.has_value());
  // Empty antigen with copies given: no antigen, the count is ignored.
  EXPECT_FALSE(rows[2].antigen.has_value());
  EXPECT_EQ(rows[2].copies, 0);
  EXPECT_EQ(rows[3].antigen, AntigenType{7});
  EXPECT_EQ(rows[3].line, 5);
}

TEST(Stream, HeaderOnlyIsAnEmptyStream) {
  EXPECT_TRUE(parse_stream(kHeader, "s.csv").empty());
  EXPECT_TRUE(parse_stream("\xEF\xBB\xBF" + kHeader, "s.csv").empty());
}

TEST(Stream, RejectsWrongHeader) {
  EXPECT_EQ(rejection("t,pamp,danger,safe,antigen,copies\n0,0,0,0,,\n"),
            "stream.csv:1: header: expected \"t_s,pamp,danger,safe,antigen,copies\", got "
            "\"t,pamp,danger,safe,antigen,copies\"");
  EXPECT_EQ(rejection(""),
            "stream.csv:1: header: expected \"t_s,pamp,danger,safe,antigen,copies\", got an "
            "empty file");
}

TEST(Stream, RejectsMalformedRowsWithLineAndColumn) {
  const std::string ok = "0.1,0,0,0,1,2\n";
  EXPECT_EQ(rejection(kHeader + ok + ok + "0.3,0,0,0,1\n"),
            "stream.csv:4: copies: missing column (expected 6 columns, got 5)");
  EXPECT_EQ(rejection(kHeader + "0.1,0,0\n"),
            "stream.csv:2: safe: missing column (expected 6 columns, got 3)");
  EXPECT_EQ(rejection(kHeader + "0.1,0,0,0,1,2,3\n"), "stream.csv:2: expected 6 columns, got 7");
  EXPECT_EQ(rejection(kHeader + ok + "0.2,x1,0,0,1,2\n"),
            "stream.csv:3: pamp: expected a finite number, got \"x1\"");
  EXPECT_EQ(rejection(kHeader + "0.1,0,,0,1,2\n"),
            "stream.csv:2: danger: expected a finite number, got \"\"");
  EXPECT_EQ(rejection(kHeader + "0.1,0,0,inf,1,2\n"),
            "stream.csv:2: safe: expected a finite number, got \"inf\"");
  EXPECT_EQ(rejection(kHeader + ok + ok + ok + ok + ok + "0.7,0,0,0,1,x\n"),
            "stream.csv:7: copies: expected a non-negative integer, got \"x\"");
  EXPECT_EQ(rejection(kHeader + "0.1,0,0,0,1,-4\n"),
            "stream.csv:2: copies: expected a non-negative integer, got \"-4\"");
  EXPECT_EQ(rejection(kHeader + "0.1,0,0,0,1,2.5\n"),
            "stream.csv:2: copies: expected a non-negative integer, got \"2.5\"");
  EXPECT_EQ(rejection(kHeader + "0.1,0,0,0,-1,2\n"),
            "stream.csv:2: antigen: expected a non-negative integer, got \"-1\"");
  EXPECT_EQ(rejection(kHeader + "0.1,0,0,0,3,\n"),
            "stream.csv:2: copies: expected a non-negative integer, got \"\"");
  EXPECT_EQ(rejection(kHeader + "0.1,0,0,0,,-1\n"),
            "stream.csv:2: copies: expected a non-negative integer, got \"-1\"");
  EXPECT_EQ(rejection(kHeader + ok + "\n" + ok), "stream.csv:3: empty row");
  EXPECT_EQ(rejection(kHeader + "0.5,0,0,0,1,2\n0.4,0,0,0,1,2\n"),
            "stream.csv:3: t_s: time goes backwards, got \"0.4\" after 0.5");
}

TEST(Stream, MissingFileIsInputError) {
  EXPECT_THROW(read_stream("/nonexistent/stream.csv"), InputError);
}

TEST(Stream, ReadsTheShippedExample) {
  const auto rows = read_stream(std::string(DCABOT_SOURCE_DIR) + "/dca/examples/stream.csv");
  EXPECT_GT(rows.size(), 200u);
  EXPECT_FALSE(rows.front().antigen.has_value());
}

TEST(Stream, CopiesPerRowAreBounded) {
  EXPECT_EQ(rejection(kHeader + "0.1,0,0,0,7,102\n0.2,0,0,0,7,100000\n"), "accepted");
  EXPECT_EQ(rejection(kHeader + "0.1,0,0,0,7,102\n0.2,0,0,0,7,100001\n"),
            "stream.csv:3: copies: at most 100000 copies in one cycle, got 100001");
  EXPECT_EQ(rejection(kHeader + "0.1,0,0,0,7,2000000000\n"),
            "stream.csv:2: copies: at most 100000 copies in one cycle, got 2000000000");
}

}  // namespace
}  // namespace dcabot::dca
