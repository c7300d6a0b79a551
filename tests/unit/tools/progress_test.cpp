// The progress reporter without a terminal: one log line per interval, and the summary block.
#include "inundate/tools/progress.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace inundate::tools {
namespace {

TEST(Progress, ShortExponent) {
  EXPECT_EQ(format_short_exp(2.9e-4), "2.9e-4");
  EXPECT_EQ(format_short_exp(2.94e-4), "2.9e-4");
  EXPECT_EQ(format_short_exp(1.0), "1.0e+0");
  EXPECT_EQ(format_short_exp(1.5e-12), "1.5e-12");
  EXPECT_EQ(format_short_exp(NAN), "nan");
}

TEST(Progress, Seconds) {
  EXPECT_EQ(format_seconds(1.25), "1.2 s");
  EXPECT_EQ(format_seconds(12.4), "12 s");
  EXPECT_EQ(format_seconds(200.0), "3 min 20 s");
  EXPECT_EQ(format_seconds(7560.0), "2.1 h");
  EXPECT_EQ(format_seconds(-1.0), "?");
}

TEST(Progress, OneLogLinePerInterval) {
  std::vector<std::string> lines;
  ProgressReporter progress(0.5, 0.1, false, [&](std::string l) { lines.push_back(std::move(l)); });
  progress.start(0.0);
  for (int step = 1; step <= 100; ++step)
    progress.update({0.005 * step, step, 2.9e-4 + 1e-6, 38});
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0].rfind("t=0.100/0.500 s (20%) step 20 dt=2.9e-4 ppe=38 it eta ", 0), 0u) << lines[0];
  EXPECT_EQ(lines[4].rfind("t=0.500/0.500 s (100%) step 100 ", 0), 0u) << lines[4];
}

TEST(Progress, ResumedRunCountsFromItsStart) {
  std::vector<std::string> lines;
  ProgressReporter progress(1.0, 0.1, false, [&](std::string l) { lines.push_back(std::move(l)); });
  progress.start(0.55);
  progress.update({0.58, 10, 1e-3, 5});
  EXPECT_TRUE(lines.empty());
  progress.update({0.61, 11, 1e-3, 5});
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].rfind("t=0.610/1.000 s (61%)", 0), 0u) << lines[0];
}

TEST(Progress, SummaryBlockNamesPhasesAndOutputs) {
  std::vector<std::string> lines;
  ProgressReporter progress(0.5, 0.1, false, [&](std::string l) { lines.push_back(std::move(l)); });
  RunSummary s;
  s.scenario = "dam";
  s.status = "completed";
  s.duration = s.simulated_time = 0.5;
  s.steps = 10;
  s.threads = 4;
  s.wall_time_total = 2.0;
  s.times.ppe_solve = 1.0;
  s.out_dir = "/tmp/out/dam";
  s.snapshots = 11;
  s.checkpoint_written = true;
  progress.print_summary(s);
  std::string all;
  for (const auto& l : lines) all += l + "\n";
  EXPECT_EQ(all.rfind("dam completed: t=0.500/0.500 s in 10 steps", 0), 0u) << all;
  for (const char* part : {"neighbours", "ppe assembly", "ppe solve", "other", "output", "50.0%",
                           "PPE iterations", "volume error", "outputs in /tmp/out/dam", "11 snapshots",
                           "checkpoint.h5"})
    EXPECT_NE(all.find(part), std::string::npos) << part << "\n" << all;
}

TEST(Progress, MessagesCarryTheirLevel) {
  std::vector<std::string> lines;
  ProgressReporter progress(1.0, 0.1, false, [&](std::string l) { lines.push_back(std::move(l)); });
  progress.info("a");
  progress.warn("b");
  progress.error("c");
  EXPECT_EQ(lines, (std::vector<std::string>{"a", "warning: b", "error: c"}));
}

}  // namespace
}  // namespace inundate::tools
