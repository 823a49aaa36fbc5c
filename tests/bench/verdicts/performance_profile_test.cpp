// Performance profiles (Dolan & Moré) on a hand-made result set whose ratios are known: ∞ for a
// row that is not feasible or does not define the metric, unsupported rows out of the count,
// untimed rows out of the time profile, the τ grid from 1 to the largest finite ratio.
#include "bench/verdicts/performance_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/verdict_rows.hpp"

namespace smoothbench {
namespace {

using testing::collidingRow;
using testing::failedRow;
using testing::kinkedRow;
using testing::verdictRow;

std::vector<ResultRow> profileRows() {
  return {
      // s1: a best (10), b 2× (20), c colliding.
      verdictRow("s1", "a", "", 10, 0.5, 3.0),
      verdictRow("s1", "b", "", 20, 0.25, 1.0),
      collidingRow("s1", "c", 5),
      // s2: b best (4), a 1.5× (6), c unsupported.
      verdictRow("s2", "a", "", 6, 1.0, 2.0),
      verdictRow("s2", "b", "", 4, 2.0),  // untimed
      failedRow("s2", "c", "", "unsupported", "no"),
      // s3: a and c tie (8), b not converged; c is a kinked polyline.
      verdictRow("s3", "a", "", 8, 0.0, 1.0),
      failedRow("s3", "b", "", "not_converged", ""),
      kinkedRow("s3", "c", 8 * (1 + 1e-9)),
  };
}

TEST(PerformanceProfile, RatiosToTheBestOfEachInstance) {
  const std::vector<ResultRow> rows = profileRows();
  const ComparedRows compared = comparedRows(rows, {});
  ASSERT_EQ(compared.configurations.size(), 3u);  // a, b, c in first-met order
  const auto r = performanceRatios(compared, "length");
  const double inf = HUGE_VAL;
  EXPECT_EQ(r[0], (std::vector<double>{1.0, 2.0, inf}));
  EXPECT_EQ(r[1][0], 1.5);
  EXPECT_EQ(r[1][1], 1.0);
  EXPECT_TRUE(std::isnan(r[1][2]));  // unsupported: not in c's profile
  EXPECT_EQ(r[2], (std::vector<double>{1.0, inf, 1.0}));
  // κmax: s3's best is a's 0; c's polyline does not define it (∞), b failed (∞).
  const auto k = performanceRatios(compared, "max_curvature");
  EXPECT_EQ(k[0], (std::vector<double>{2.0, 1.0, inf}));
  EXPECT_EQ(k[2], (std::vector<double>{1.0, inf, inf}));
  // Time: b untimed on s2 is out of b's profile; the best of s2 is a's 2.
  const auto t = performanceRatios(compared, "time_median_us");
  EXPECT_EQ(t[0][0], 3.0);
  EXPECT_EQ(t[0][1], 1.0);
  EXPECT_TRUE(std::isnan(t[1][1]));
  EXPECT_EQ(t[1][0], 1.0);
}

TEST(PerformanceProfile, FractionsOnTheGridAndScenarioCounts) {
  const std::vector<ResultRow> rows = profileRows();
  const ComparedRows compared = comparedRows(rows, {});
  const PerformanceProfile profile = performanceProfile(compared, "length", {0, 1, 2});
  ASSERT_EQ(profile.tau.size(), kProfilePoints);
  EXPECT_EQ(profile.tau.front(), 1.0);
  EXPECT_EQ(profile.tau.back(), 2.0);  // the largest finite ratio
  for (std::size_t i = 1; i < profile.tau.size(); ++i) {
    EXPECT_GT(profile.tau[i], profile.tau[i - 1]);
  }
  ASSERT_EQ(profile.curves.size(), 3u);
  const auto at = [&](const ProfileCurve& curve, double tau) {
    std::size_t i = 0;
    while (i + 1 < profile.tau.size() && profile.tau[i + 1] <= tau) ++i;
    return curve.fraction[i];
  };
  // a: r = 1, 1.5, 1 → ρ(1) = 2/3, ρ(1.5) = 1.
  EXPECT_EQ(profile.curves[0].scenarios, 3u);
  EXPECT_DOUBLE_EQ(at(profile.curves[0], 1.0), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(at(profile.curves[0], 1.6), 1.0);
  // b: r = 2, 1, ∞ → ρ(1) = 1/3, ρ(2) = 2/3, never 1.
  EXPECT_DOUBLE_EQ(at(profile.curves[1], 1.0), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(profile.curves[1].fraction.back(), 2.0 / 3.0);
  // c: ran on s1 and s3 (s2 unsupported): r = ∞, 1 → ρ = 1/2 everywhere.
  EXPECT_EQ(profile.curves[2].scenarios, 2u);
  EXPECT_DOUBLE_EQ(profile.curves[2].fraction.front(), 0.5);
  EXPECT_DOUBLE_EQ(profile.curves[2].fraction.back(), 0.5);
}

TEST(PerformanceProfile, AllTiedGivesTheSingleTauOne) {
  const std::vector<ResultRow> rows = {verdictRow("s", "a", "", 1, 1),
                                       verdictRow("s", "b", "", 1, 1)};
  const PerformanceProfile profile = performanceProfile(comparedRows(rows, {}), "length", {0, 1});
  EXPECT_EQ(profile.tau, (std::vector<double>{1.0}));
  EXPECT_EQ(profile.curves[0].fraction, (std::vector<double>{1.0}));
}

}  // namespace
}  // namespace smoothbench
