// Agreement between subjects (paper §4 goes no further than means; campelo adds these):
// Cronbach's alpha, the six Shrout–Fleiss ICCs, and the Friedman test. Input: a complete matrix
// Y[target][rater] (questions as targets, subjects as raters).
#pragma once

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace campelo {

using Matrix = std::vector<std::vector<double>>;  // rows × columns

// Alpha with the columns as items and the rows as cases (psych::alpha's raw_alpha).
double CronbachAlpha(const Matrix& y);

struct IccResult {
  double value = 0, f = 0, df1 = 0, df2 = 0, p = 0;
};
// Keys ICC1, ICC2, ICC3, ICC1k, ICC2k, ICC3k, as psych::ICC names them. Rows are targets.
std::map<std::string, IccResult> IntraclassCorrelations(const Matrix& y);

struct FriedmanResult {
  // NaN when the test is not defined: no block (no subject answered every question), fewer
  // than two groups, or every block tied throughout (R's friedman.test gives NaN there too).
  double statistic = std::nan(""), df = std::nan(""), p = std::nan("");
};
// Blocks are the rows, groups the columns (R's friedman.test(y)); ties get average ranks and
// the statistic is tie-corrected.
FriedmanResult FriedmanTest(const Matrix& y);

}  // namespace campelo
