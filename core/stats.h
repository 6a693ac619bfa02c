// Statistics for the questionnaire (§4): descriptive statistics, Student t and chi-square
// distributions, percentile bootstrap. Plain functions over vectors of doubles.
#pragma once

#include <cstdint>
#include <vector>

namespace campelo::stats {

double Mean(const std::vector<double>& x);
// Sample standard deviation (n - 1); 0 for n < 2.
double SampleSd(const std::vector<double>& x);

// Regularized incomplete beta I_x(a, b).
double IncompleteBeta(double a, double b, double x);
// Regularized upper incomplete gamma Q(a, x).
double UpperIncompleteGamma(double a, double x);

double StudentTCdf(double t, double df);
// The t value with P(T ≤ t) = p.
double StudentTQuantile(double p, double df);
// P(X² ≥ x) for df degrees of freedom.
double ChiSquareSurvival(double x, double df);
// P(F ≥ f) for (d1, d2) degrees of freedom.
double FSurvival(double f, double d1, double d2);

struct Interval {
  double low = 0.0, high = 0.0;
};

// Two-sided t interval for the mean at `level` (0.95); {mean, mean} for n < 2.
Interval TInterval(const std::vector<double>& x, double level);
// Percentile bootstrap interval for the mean: `resamples` draws with a seeded generator, so the
// same data and seed give the same interval.
Interval BootstrapMeanInterval(const std::vector<double>& x, double level, int resamples,
                               uint64_t seed);

// Type-7 quantile (R's default): linear between order statistics; 0 for an empty input.
double Quantile(std::vector<double> values, double q);
double Quantile(const std::vector<float>& values, double q);

// Ranks 1..n with ties given their average rank.
std::vector<double> Ranks(const std::vector<double>& x);
// Pearson correlation; 0 when either side is constant.
double Correlation(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace campelo::stats
