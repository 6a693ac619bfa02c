#include "survey/reliability.h"

#include <cmath>

#include "core/stats.h"

namespace campelo {

double CronbachAlpha(const Matrix& y) {
  const size_t n = y.size(), k = y.empty() ? 0 : y[0].size();
  if (n < 2 || k < 2) return std::nan("");
  double item_variances = 0.0;
  std::vector<double> totals(n, 0.0);
  for (size_t j = 0; j < k; ++j) {
    std::vector<double> item(n);
    for (size_t i = 0; i < n; ++i) {
      item[i] = y[i][j];
      totals[i] += y[i][j];
    }
    const double sd = stats::SampleSd(item);
    item_variances += sd * sd;
  }
  const double total_sd = stats::SampleSd(totals);
  return double(k) / double(k - 1) * (1.0 - item_variances / (total_sd * total_sd));
}

std::map<std::string, IccResult> IntraclassCorrelations(const Matrix& y) {
  const double n = double(y.size()), k = y.empty() ? 0 : double(y[0].size());
  std::map<std::string, IccResult> out;
  if (n < 2 || k < 2) return out;
  double grand = 0.0;
  std::vector<double> row_mean(y.size(), 0.0), col_mean(size_t(k), 0.0);
  for (size_t i = 0; i < y.size(); ++i)
    for (size_t j = 0; j < size_t(k); ++j) {
      grand += y[i][j];
      row_mean[i] += y[i][j] / k;
      col_mean[j] += y[i][j] / n;
    }
  grand /= n * k;
  double sst = 0, ssb = 0, ssj = 0;
  for (size_t i = 0; i < y.size(); ++i)
    for (size_t j = 0; j < size_t(k); ++j) sst += (y[i][j] - grand) * (y[i][j] - grand);
  for (double m : row_mean) ssb += k * (m - grand) * (m - grand);
  for (double m : col_mean) ssj += n * (m - grand) * (m - grand);
  const double ssw = sst - ssb, sse = sst - ssb - ssj;
  const double msb = ssb / (n - 1), msw = ssw / (n * (k - 1)), msj = ssj / (k - 1),
               mse = sse / ((n - 1) * (k - 1));
  auto make = [](double value, double f, double df1, double df2) {
    return IccResult{value, f, df1, df2, stats::FSurvival(f, df1, df2)};
  };
  const double f1 = msb / msw, f3 = msb / mse;
  out["ICC1"] = make((msb - msw) / (msb + (k - 1) * msw), f1, n - 1, n * (k - 1));
  out["ICC2"] =
      make((msb - mse) / (msb + (k - 1) * mse + k * (msj - mse) / n), f3, n - 1, (n - 1) * (k - 1));
  out["ICC3"] = make((msb - mse) / (msb + (k - 1) * mse), f3, n - 1, (n - 1) * (k - 1));
  out["ICC1k"] = make((msb - msw) / msb, f1, n - 1, n * (k - 1));
  out["ICC2k"] = make((msb - mse) / (msb + (msj - mse) / n), f3, n - 1, (n - 1) * (k - 1));
  out["ICC3k"] = make((msb - mse) / msb, f3, n - 1, (n - 1) * (k - 1));
  return out;
}

FriedmanResult FriedmanTest(const Matrix& y) {
  FriedmanResult r;
  const size_t n = y.size(), k = y.empty() ? 0 : y[0].size();
  if (n < 1 || k < 2) return r;
  std::vector<double> rank_sums(k, 0.0);
  double ties = 0.0;
  for (const auto& row : y) {
    const std::vector<double> ranks = stats::Ranks(row);
    for (size_t j = 0; j < k; ++j) rank_sums[j] += ranks[j];
    std::map<double, int> counts;
    for (double v : row) ++counts[v];
    for (const auto& [value, t] : counts) ties += double(t) * t * t - t;
  }
  double sum_sq = 0.0;
  for (double s : rank_sums) sum_sq += (s - n * (k + 1) / 2.0) * (s - n * (k + 1) / 2.0);
  const double denominator = n * k * (k + 1) - ties / double(k - 1);
  r.df = double(k - 1);
  if (!(denominator > 0)) return r;  // every block tied throughout: undefined
  r.statistic = 12.0 * sum_sq / denominator;
  r.p = stats::ChiSquareSurvival(r.statistic, r.df);
  return r;
}

}  // namespace campelo
