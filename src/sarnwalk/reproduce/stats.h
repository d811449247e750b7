#pragma once
// The statistics of the report, each with its formula:
//
//   Wilson score interval of k successes in n trials (confidence z, 95 %: z = 1.959964):
//     p = k / n,  centre = (p + z^2 / (2n)) / (1 + z^2 / n),
//     half = z / (1 + z^2 / n) * sqrt(p (1 - p) / n + z^2 / (4 n^2))
//   mean and sample standard deviation (n - 1); quantiles are experiment/statistics.h's.
#include <nlohmann/json.hpp>
#include <vector>

#include "sarnwalk/experiment/statistics.h"

namespace sarnwalk::reproduce {

using experiment::Quantile;

struct Interval {
  double lo = 0, hi = 0;
};

// the 95 % Wilson interval of k in n (n > 0; [0, 1] for n = 0).
Interval WilsonInterval(int k, int n, double z = 1.959963984540054);

double Mean(const std::vector<double>& x);      // NaN if empty
double SampleSd(const std::vector<double>& x);  // NaN if fewer than 2

// a number for report.json: null if not finite.
nlohmann::json Num(double v);
// v rounded to `digits` decimals (for the texts and the numbers of the report).
double Round(double v, int digits);

}  // namespace sarnwalk::reproduce
