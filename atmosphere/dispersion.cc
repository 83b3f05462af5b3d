#include "atmosphere/dispersion.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <utility>

namespace marsim::atmosphere {
namespace {

// V sqrt(Lambda) of the correlation matrix C = V Lambda V^T: z = V sqrt(Lambda)
// xi has correlation C. Only the eigenpairs the decomposition resolves are
// kept: an eigenvalue below n eps lambda_max is rounding (the solver's
// accuracy), its eigenvector arbitrary in that subspace; dropping them
// changes z by at most about sqrt(n eps lambda_max) per row and makes the
// product per draw a few times cheaper (the squared-exponential spectrum
// falls fast: 401 rows at 0.5 km and L = 10 km keep about a fifth).
struct Factor {
  Eigen::MatrixXd columns;  // n x m: sqrt(lambda_i) v_i of the kept eigenpairs
  Eigen::Index first = 0;   // the index of the first kept eigenpair (ascending order)
};

std::shared_ptr<const Factor> correlation_factor(const std::vector<double>& h_km, double l_km) {
  static std::mutex mutex;
  static std::map<std::pair<std::vector<double>, double>, std::shared_ptr<const Factor>> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto key = std::make_pair(h_km, l_km);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  const Eigen::Index n = static_cast<Eigen::Index>(h_km.size());
  Eigen::MatrixXd c(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) {
      const double d = (h_km[i] - h_km[j]) / l_km;
      c(i, j) = std::exp(-0.5 * d * d);
    }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(c);
  const Eigen::VectorXd& lambda = es.eigenvalues();  // ascending
  const double resolved = static_cast<double>(n) * std::numeric_limits<double>::epsilon() * lambda[n - 1];
  Eigen::Index first = 0;
  while (first < n - 1 && !(lambda[first] > resolved)) ++first;
  auto f = std::make_shared<Factor>();
  f->first = first;
  f->columns = es.eigenvectors().rightCols(n - first) * lambda.tail(n - first).cwiseSqrt().asDiagonal();
  if (cache.size() > 16) cache.clear();  // a sweep uses one or two tables
  cache.emplace(std::move(key), f);
  return f;
}

}  // namespace

std::vector<double> correlated_normal(const std::vector<double>& height_km, double correlation_km,
                                      std::uint64_t seed) {
  const auto f = correlation_factor(height_km, correlation_km);
  std::mt19937_64 rng(seed);
  const double two_pi = 6.283185307179586, scale = 0x1p-53;
  auto uniform = [&] { return (static_cast<double>(rng() >> 11) + 0.5) * scale; };  // (0, 1)
  Eigen::VectorXd xi(f->columns.rows());  // one a row, whether its eigenpair is kept or not
  for (Eigen::Index i = 0; i < xi.size(); i += 2) {
    const double r = std::sqrt(-2.0 * std::log(uniform())), a = two_pi * uniform();
    xi[i] = r * std::cos(a);
    if (i + 1 < xi.size()) xi[i + 1] = r * std::sin(a);
  }
  const Eigen::VectorXd z = f->columns * xi.tail(f->columns.cols());
  return std::vector<double>(z.data(), z.data() + z.size());
}

std::vector<double> density_perturbation(const Column& column, const DensityDispersion& d) {
  if (d.scale == 0.0) return std::vector<double>(column.height_km.size(), 0.0);
  if (!(d.scale > 0.0 && d.scale <= 10.0))
    throw TableError(column.where() + ": density dispersion scale must be in (0, 10] standard deviations");
  if (!(d.correlation_km >= 0.1 && d.correlation_km <= 1e4))
    throw TableError(column.where() + ": density correlation length must be in [0.1, 10000] km");
  if (column.density_sigma_pct.size() != column.height_km.size())
    throw TableError(column.where() + ": no sigD column, so no density standard deviation to disperse by");
  std::vector<double> z = correlated_normal(column.height_km, d.correlation_km, d.seed);
  for (size_t i = 0; i < z.size(); ++i) z[i] *= d.scale * column.density_sigma_pct[i] * 1e-2;
  return z;
}

int correlation_terms(const std::vector<double>& height_km, double correlation_km) {
  return static_cast<int>(correlation_factor(height_km, correlation_km)->columns.cols());
}

void disperse_density(Column& column, const DensityDispersion& d) {
  if (d.scale == 0.0) return;
  const std::vector<double> delta = density_perturbation(column, d);
  for (size_t i = 0; i < delta.size(); ++i) column.density_kg_m3[i] *= std::exp(delta[i]);
}

}  // namespace marsim::atmosphere
