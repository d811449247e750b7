// The report's statistics against independently computed values, its registry, its checks and
// its JSON.
#include "sarnwalk/reproduce/report.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <vector>

#include "sarnwalk/common/error.h"
#include "sarnwalk/reproduce/parallel.h"
#include "sarnwalk/reproduce/stats.h"

namespace sarnwalk::reproduce {
namespace {

TEST(Stats, WilsonIntervalMatchesTheClosedForm) {
  // 9 of 10 at z = 1.96: centre (0.9 + 0.19208) / 1.38416 = 0.78898, half 0.19327
  const Interval a = WilsonInterval(9, 10);
  EXPECT_NEAR(a.lo, 0.59585, 1e-4);
  EXPECT_NEAR(a.hi, 0.98212, 1e-4);
  // 0 of 10: [0, z^2 / (n + z^2)] = [0, 0.27753]
  const Interval b = WilsonInterval(0, 10);
  EXPECT_DOUBLE_EQ(b.lo, 0.0);
  EXPECT_NEAR(b.hi, 0.27753, 1e-4);
  // symmetric: k of n against n - k of n
  const Interval c = WilsonInterval(3, 7), d = WilsonInterval(4, 7);
  EXPECT_NEAR(c.lo, 1 - d.hi, 1e-12);
  EXPECT_NEAR(c.hi, 1 - d.lo, 1e-12);
  const Interval none = WilsonInterval(0, 0);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_EQ(none.hi, 1.0);
}

TEST(Stats, MomentsAndQuantilesMatchNumpy) {
  const std::vector<double> x = {4, 1, 3, 2, 10};
  EXPECT_DOUBLE_EQ(Mean(x), 4.0);
  EXPECT_NEAR(SampleSd(x), std::sqrt(12.5), 1e-12);  // numpy.std(x, ddof=1)
  EXPECT_DOUBLE_EQ(Quantile(x, 0.5), 3.0);           // numpy.quantile(x, 0.5)
  EXPECT_DOUBLE_EQ(Quantile(x, 0.25), 2.0);
  EXPECT_DOUBLE_EQ(Quantile(x, 0.75), 4.0);
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(Quantile(x, 1.0), 10.0);
  EXPECT_TRUE(std::isnan(Mean({})));
  EXPECT_TRUE(std::isnan(SampleSd({1.0})));
  EXPECT_TRUE(Num(std::nan("")).is_null());
  EXPECT_DOUBLE_EQ(Round(1.23456, 2), 1.23);
}

TEST(Parallel, EveryIndexOnceForAnyNumberOfThreads) {
  for (int jobs : {1, 2, 5}) {
    std::vector<std::atomic<int>> hits(37);
    ParallelFor(37, jobs, [&](int i) { ++hits[i]; });
    for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
  }
}

TEST(Parallel, RethrowsTheWorkersError) {
  EXPECT_THROW(ParallelFor(10, 2,
                           [](int i) {
                             if (i == 7) throw UserError("seven");
                           }),
               UserError);
}

TEST(Report, EveryFigureOnceInTheRegistry) {
  std::vector<std::string> ids;
  for (const auto& f : FigureRegistry()) {
    EXPECT_FALSE(f.title.empty());
    EXPECT_NE(f.run, nullptr);
    ids.emplace_back(f.name);
  }
  for (const char* id : {"fig3", "fig4", "fig5", "fig6", "fig7", "fig8", "fig9", "gap-width",
                         "behaviours", "generalization"}) {
    EXPECT_EQ(std::count(ids.begin(), ids.end(), id), 1) << id;
  }
  EXPECT_EQ(&FindFigure("fig7"), &FigureRegistry()[4]);
}

TEST(Report, BadParametersNameTheValueAndTheValidOnes) {
  ReproduceParams p;
  p.only = {"fig3", "fig10"};
  try {
    ValidateReproduce(p);
    FAIL() << "no error";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("fig10"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("behaviours"), std::string::npos) << e.what();
  }
  p.only = {};
  p.jobs = -1;
  EXPECT_THROW(ValidateReproduce(p), UserError);
  p.jobs = 2;
  EXPECT_NO_THROW(ValidateReproduce(p));
}

TEST(Report, PanelJsonHasEveryFieldOfTheFormat) {
  Panel p;
  p.id = "fig7-timing";
  p.verdict = Verdict::kPartly;
  p.images = {"fig7/fig7.png"};
  p.tables = {{"caption", {"a", "b"}, {{"x", 1.5}}}};
  const auto j = PanelJson(p);
  for (const char* key : {"id", "title", "paper", "measured", "numbers", "verdict", "reason",
                          "images", "videos", "tables", "command"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["verdict"], "partly");
  EXPECT_EQ(j["tables"][0]["rows"][0][1], 1.5);
  EXPECT_EQ(VerdictName(Verdict::kNotReproduced), "not reproduced");
  ReproduceParams quick;
  quick.quick = true;
  EXPECT_EQ(FigureCommand("fig7", quick), "sarnwalk reproduce --only fig7 --quick");
}

}  // namespace
}  // namespace sarnwalk::reproduce
