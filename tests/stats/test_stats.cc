// SPDX-License-Identifier: MIT
// Interval arithmetic against hand-computed values (t quantiles from tables, Wilson from the
// formula worked by hand) and the three-valued rule on synthetic replicates.
#include <gtest/gtest.h>

#include "stats/summary.h"
#include "stats/verdict.h"

namespace armbench::stats::test_stats {
namespace {

// The mean and sample sd (n - 1) of 1..5 are 3 and sqrt(2.5) to 1e-15; one value has sd 0.
TEST(Stats, MeanAndSd) {
  EXPECT_DOUBLE_EQ(Mean({1, 2, 3, 4, 5}), 3.0);
  EXPECT_NEAR(SampleSd({1, 2, 3, 4, 5}), 1.5811388300841898, 1e-15);
  EXPECT_EQ(SampleSd({7}), 0.0);
}

// The mean interval of 1..5 is 3 -+ t(0.975, 4) se at 95 % and uses t(0.995, 4) at 99 %,
// matching table t quantiles to 1e-6.
TEST(Stats, StudentTIntervalOfMean) {
  // sd = sqrt(2.5), se = 0.7071068, t(0.975, 4) = 2.7764451 -> half width 1.9632432.
  Interval i = MeanInterval({1, 2, 3, 4, 5});
  ASSERT_TRUE(i.defined);
  EXPECT_NEAR(i.estimate, 3.0, 1e-15);
  EXPECT_NEAR(i.se, 0.70710678118654757, 1e-15);
  EXPECT_NEAR(i.low, 3.0 - 1.9632432, 1e-6);
  EXPECT_NEAR(i.high, 3.0 + 1.9632432, 1e-6);
  // 99 %: t(0.995, 4) = 4.6040949.
  Interval j = MeanInterval({1, 2, 3, 4, 5}, 0.99);
  EXPECT_NEAR(j.high - 3.0, 4.6040949 * 0.70710678, 1e-6);
}

// One replicate gives a point estimate with no interval (undefined, low = high = the value).
TEST(Stats, SingleReplicateHasNoInterval) {
  Interval i = MeanInterval({2.5});
  EXPECT_FALSE(i.defined);
  EXPECT_EQ(i.estimate, 2.5);
  EXPECT_EQ(i.low, 2.5);
  EXPECT_EQ(i.high, 2.5);
}

// The paired-difference interval of {2,4,6} - {1,1,1} is 3 -+ t(0.975, 2) sd / sqrt(3) to 1e-6.
TEST(Stats, PairedDifference) {
  // d = {1, 3, 5}: mean 3, sd 2, se 1.1547005, t(0.975, 2) = 4.3026527 -> half 4.9682755.
  Interval i = PairedDifferenceInterval({2, 4, 6}, {1, 1, 1});
  EXPECT_NEAR(i.estimate, 3.0, 1e-15);
  EXPECT_NEAR(i.low, 3.0 - 4.9682755, 1e-6);
  EXPECT_NEAR(i.high, 3.0 + 4.9682755, 1e-6);
}

// Wilson intervals match Newcombe's 8 of 10 to 5e-5 and the hand formula at 0 and 20 of 20.
TEST(Stats, WilsonInterval) {
  // 8 of 10: the published Wilson interval is [0.4902, 0.9433] (Newcombe 1998, Table I, 4 digits).
  Interval w = WilsonInterval(8, 10);
  EXPECT_NEAR(w.estimate, 0.8, 1e-15);
  EXPECT_NEAR(w.low, 0.4902, 5e-5);
  EXPECT_NEAR(w.high, 0.9433, 5e-5);
  // 0 of 20: low 0, high z^2/(n + z^2) = 3.841459 / 23.841459 = 0.161125.
  Interval z = WilsonInterval(0, 20);
  EXPECT_NEAR(z.low, 0.0, 1e-15);
  EXPECT_NEAR(z.high, 0.161125, 1e-6);
  Interval all = WilsonInterval(20, 20);
  EXPECT_NEAR(all.high, 1.0, 1e-15);
  EXPECT_NEAR(all.low, 1 - 0.161125, 1e-6);
}

// The prediction interval of 1..5 has half width t sd sqrt(1 + 1/n) (to 1e-5), wider than the
// interval of the mean.
TEST(Stats, PredictionWiderThanMean) {
  Interval m = MeanInterval({1, 2, 3, 4, 5}), p = PredictionInterval({1, 2, 3, 4, 5});
  // t sd sqrt(1 + 1/5) = 2.7764451 * 1.5811388 * 1.0954451 = 4.8088...
  EXPECT_NEAR(p.high - 3.0, 2.7764451 * 1.5811388 * 1.0954451, 1e-5);
  EXPECT_GT(p.high, m.high);
}

// Synthetic replicates give each of reproduced / undecided / contradicted for "below 0" and
// "inside a band"; one replicate is undecided; the overall verdict is the worst of its parts.
TEST(Verdicts, ThreeValuedRuleGivesEachVerdict) {
  // Synthetic paired replicates: sliding - linear clearly below, straddling, clearly above 0.
  const std::vector<double> linear = {10, 11, 9, 10.5, 9.5, 10.2};
  const std::vector<double> better = {8, 9.1, 7.2, 8.4, 7.7, 8.0};
  const std::vector<double> mixed = {10.3, 10.6, 9.4, 10.4, 9.9, 10.1};
  const std::vector<double> worse = {12, 12.8, 11.1, 12.7, 11.2, 12.3};
  EXPECT_EQ(BelowBoundary(PairedDifferenceInterval(better, linear)), Verdict::kReproduced);
  EXPECT_EQ(BelowBoundary(PairedDifferenceInterval(mixed, linear)), Verdict::kUndecided);
  EXPECT_EQ(BelowBoundary(PairedDifferenceInterval(worse, linear)), Verdict::kContradicted);
  EXPECT_EQ(BelowBoundary(MeanInterval({-5})), Verdict::kUndecided);  // no interval
  Interval i = MeanInterval({40, 42, 41, 39});
  EXPECT_EQ(InsideBand(i, 30, 50), Verdict::kReproduced);
  EXPECT_EQ(InsideBand(i, 41, 60), Verdict::kUndecided);
  EXPECT_EQ(InsideBand(i, 50, 60), Verdict::kContradicted);
  VerdictCounts c;
  c.Add(Verdict::kReproduced);
  c.Add(Verdict::kUndecided);
  EXPECT_EQ(c.Overall(), Verdict::kUndecided);
  c.Add(Verdict::kContradicted);
  EXPECT_EQ(c.Overall(), Verdict::kContradicted);
  EXPECT_EQ(c.Total(), 3);
}

}  // namespace
}  // namespace armbench::stats::test_stats
