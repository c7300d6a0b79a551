// gauges.csv: exact numbers, quoting, and the truncation on resume.
#include "inundate/tools/gauge_log.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tools_test_support.hpp"

namespace inundate::tools {
namespace {

using testing::read_text;
using testing::TempDir;

TEST(GaugeLog, RowsUseSeventeenDigitsAndNan) {
  EXPECT_EQ(gauge_row_line(0.1, {1.0 / 3.0, std::numeric_limits<double>::quiet_NaN(), -0.0}),
            "0.10000000000000001,0.33333333333333331,nan,-0");
  EXPECT_EQ(gauge_row_line(2.0, {}), "2");
  EXPECT_EQ(gauge_header_line({"toe", "a,b", "q\"x"}), "time,toe,\"a,b\",\"q\"\"x\"");
}

TEST(GaugeLog, WritesAndReadsBackBitwise) {
  TempDir dir;
  const std::vector<std::string> names = {"toe", "odd,name"};
  {
    auto log = GaugeLog::create(dir / "gauges.csv", names);
    log.append(0.0, {0.2, std::numeric_limits<double>::quiet_NaN()});
    log.append(0.1 + 0.2, {1e-300, -7.25});
    log.flush();
  }
  const auto table = read_gauge_table(dir / "gauges.csv");
  EXPECT_EQ(table.names, names);
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[1][0], 0.1 + 0.2);
  EXPECT_EQ(table.rows[1][1], 1e-300);
  EXPECT_TRUE(std::isnan(table.rows[0][2]));
}

TEST(GaugeLog, ResumeKeepsRowsUpToTheCheckpointTime) {
  TempDir dir;
  const std::vector<std::string> names = {"g"};
  {
    auto log = GaugeLog::create(dir / "gauges.csv", names);
    for (int i = 0; i <= 5; ++i) log.append(0.1 * i, {static_cast<double>(i)});
  }
  std::ofstream(dir / "gauges.csv", std::ios::app) << "0.6000,1";  // a line cut short by a crash
  bool created = true;
  std::size_t dropped = 0;
  {
    auto log = GaugeLog::resume(dir / "gauges.csv", names, 0.1 * 3, created, dropped);
    EXPECT_FALSE(created);
    EXPECT_EQ(dropped, 3u);  // t = 0.4, 0.5 and the broken line
    log.append(0.35, {9.0});
  }
  EXPECT_EQ(read_text(dir / "gauges.csv"),
            "time,g\n0,0\n0.10000000000000001,1\n0.20000000000000001,2\n0.30000000000000004,3\n0.34999999999999998,9\n");
}

TEST(GaugeLog, ResumeRefusesOtherGauges) {
  TempDir dir;
  GaugeLog::create(dir / "gauges.csv", {"a", "b"}).flush();
  bool created = false;
  std::size_t dropped = 0;
  try {
    GaugeLog::resume(dir / "gauges.csv", {"a", "c"}, 1.0, created, dropped);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("records the gauges a, b but the scenario has a, c"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(read_text(dir / "gauges.csv"), "time,a,b\n");
}

TEST(GaugeLog, ResumeWithoutAFileStartsOne) {
  TempDir dir;
  bool created = false;
  std::size_t dropped = 0;
  GaugeLog::resume(dir / "gauges.csv", {"a"}, 1.0, created, dropped).flush();
  EXPECT_TRUE(created);
  EXPECT_EQ(read_text(dir / "gauges.csv"), "time,a\n");
}

TEST(GaugeLog, ReadingSomethingElseIsAnError) {
  TempDir dir;
  std::ofstream(dir / "x.csv") << "a,b\n1,2\n";
  EXPECT_THROW(read_gauge_table(dir / "x.csv"), std::runtime_error);
  EXPECT_THROW(read_gauge_table(dir / "missing.csv"), std::runtime_error);
}

}  // namespace
}  // namespace inundate::tools
