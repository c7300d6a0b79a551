#include "inundate/tools/usable_cpus.hpp"

#include <gtest/gtest.h>
#include <sched.h>

namespace inundate::tools {
namespace {

TEST(UsableCpus, CgroupV2CpuMaxIsTheQuotaRoundedUp) {
  EXPECT_EQ(cpu_quota_from_cpu_max("200000 100000\n"), 2);
  EXPECT_EQ(cpu_quota_from_cpu_max("150000 100000"), 2);
  EXPECT_EQ(cpu_quota_from_cpu_max("50000 100000"), 1);
  EXPECT_FALSE(cpu_quota_from_cpu_max("max 100000\n"));
  EXPECT_FALSE(cpu_quota_from_cpu_max(""));
  EXPECT_FALSE(cpu_quota_from_cpu_max("garbage"));
}

TEST(UsableCpus, CgroupV1CfsQuotaMinusOneIsNoLimit) {
  EXPECT_EQ(cpu_quota_from_cfs("400000\n", "100000\n"), 4);
  EXPECT_FALSE(cpu_quota_from_cfs("-1\n", "100000\n"));
  EXPECT_FALSE(cpu_quota_from_cfs("", ""));
}

TEST(UsableCpus, NeverMoreThanTheAffinityMaskAndAtLeastOne) {
  cpu_set_t set;
  CPU_ZERO(&set);
  ASSERT_EQ(sched_getaffinity(0, sizeof set, &set), 0);
  const int cpus = usable_cpus();
  EXPECT_GE(cpus, 1);
  EXPECT_LE(cpus, CPU_COUNT(&set));
}

}  // namespace
}  // namespace inundate::tools
