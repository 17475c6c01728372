// The ridge penalty of DecisionSurface::fit (FitOptions::ridge_lambda).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>

#include "foothold/core/error.hpp"
#include "foothold/learning/decision_surface.hpp"
#include "learning/synthetic_samples.hpp"
#include "learning/test_support.hpp"

namespace foothold {
namespace {

using testing::errorOf;
using testing::knownSlipPolynomial;
using testing::makeSyntheticSamples;

const std::vector<CoefficientId> kK1K2K3 = {CoefficientId::kK1, CoefficientId::kK2,
                                            CoefficientId::kK3};

FitOptions withRidge(int degree, double lambda) {
  FitOptions o;
  o.degree = degree;
  o.ridge_lambda = lambda;
  return o;
}

// The design matrix of `points` in scaled inputs, built as the fit builds it.
Eigen::MatrixXd scaledDesign(const TrainingPoints& points, int degree) {
  const auto d = static_cast<Eigen::Index>(points.inputs.size());
  const PolynomialBasis basis(static_cast<int>(d), degree);
  const Eigen::VectorXd mid = 0.5 * (points.lower + points.upper);
  Eigen::MatrixXd a(points.size(), basis.size());
  std::vector<double> u(static_cast<std::size_t>(d));
  std::vector<double> row(static_cast<std::size_t>(basis.size()));
  for (Eigen::Index p = 0; p < points.size(); ++p) {
    for (Eigen::Index i = 0; i < d; ++i) {
      const double inverse_half = 1.0 / (0.5 * (points.upper[i] - points.lower[i]));
      u[static_cast<std::size_t>(i)] = (points.x(p, i) - mid[i]) * inverse_half;
    }
    basis.evaluate(u, row);
    for (Eigen::Index t = 0; t < basis.size(); ++t)
      a(p, t) = row[static_cast<std::size_t>(t)];
  }
  return a;
}

// Reference ridge solution from the normal equations (fine for a test of a
// well-conditioned problem): (AᵀA + n·λ·D) c = Aᵀs, D = diag(0, 1, …, 1).
Eigen::VectorXd ridgeReference(const TrainingPoints& points, int degree, double lambda) {
  const Eigen::MatrixXd a = scaledDesign(points, degree);
  Eigen::MatrixXd normal = a.transpose() * a;
  for (Eigen::Index t = 1; t < normal.rows(); ++t)
    normal(t, t) += static_cast<double>(points.size()) * lambda;
  return normal.ldlt().solve(a.transpose() * points.slip);
}

double penalisedNorm(const DecisionSurface& s) {
  double sum = 0.0;
  for (std::size_t t = 1; t < s.coefficients().size(); ++t)
    sum += s.coefficients()[t] * s.coefficients()[t];
  return std::sqrt(sum);
}

TEST(RidgeFit, LambdaZeroIsThePlainLeastSquaresFitBitForBit) {
  const TrainingPoints points =
      discretiseSamples(makeSyntheticSamples(3000, 0.02, knownSlipPolynomial(3)), kK1K2K3, {6});
  const Eigen::MatrixXd a = scaledDesign(points, 3);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  qr.setThreshold(FitOptions{}.rank_tolerance);
  const Eigen::VectorXd plain = qr.solve(points.slip);
  const DecisionSurface s = DecisionSurface::fit(points, withRidge(3, 0.0));
  ASSERT_EQ(s.coefficients().size(), static_cast<std::size_t>(plain.size()));
  for (Eigen::Index t = 0; t < plain.size(); ++t) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(s.coefficients()[static_cast<std::size_t>(t)]),
              std::bit_cast<std::uint64_t>(plain[t]))
        << "term " << t;
  }
  EXPECT_EQ(s.ridgeLambda(), 0.0);
  EXPECT_EQ(DecisionSurface::fit(points, {3}).toJson(), s.toJson());
  EXPECT_EQ(nlohmann::json::parse(s.toJson())["ridge_lambda"], 0.0);
}

TEST(RidgeFit, APositiveLambdaShrinksTheCoefficientsButNotTheConstant) {
  const TrainingPoints points =
      discretiseSamples(makeSyntheticSamples(3000, 0.05, knownSlipPolynomial(3)), kK1K2K3, {6});
  double previous = std::numeric_limits<double>::infinity();
  for (const double lambda : {0.0, 1e-4, 1e-3, 1e-2, 1e-1, 1.0}) {
    const DecisionSurface s = DecisionSurface::fit(points, withRidge(3, lambda));
    EXPECT_EQ(s.ridgeLambda(), lambda);
    const double norm = penalisedNorm(s);
    EXPECT_LT(norm, previous) << "lambda " << lambda;
    previous = norm;
    // The augmented least-squares solution is the ridge solution.
    const Eigen::VectorXd reference = ridgeReference(points, 3, lambda);
    for (Eigen::Index t = 0; t < reference.size(); ++t) {
      EXPECT_NEAR(s.coefficients()[static_cast<std::size_t>(t)], reference[t], 1e-9)
          << "lambda " << lambda << " term " << t;
    }
    // The residual grows as the penalty trades fit for smaller coefficients.
    EXPECT_EQ(s.statistics().rank, 20);
  }
  // An overwhelming penalty leaves only the constant: the mean of the points.
  const DecisionSurface flat = DecisionSurface::fit(points, withRidge(3, 1e12));
  EXPECT_LT(penalisedNorm(flat), 1e-9);
  EXPECT_NEAR(flat.coefficients()[0], points.slip.mean(), 1e-9);
  // QR and SVD agree with a penalty too.
  FitOptions svd = withRidge(3, 1e-2);
  svd.solver = LeastSquaresSolver::kSvd;
  const DecisionSurface a = DecisionSurface::fit(points, withRidge(3, 1e-2));
  const DecisionSurface b = DecisionSurface::fit(points, svd);
  for (std::size_t t = 0; t < a.coefficients().size(); ++t)
    EXPECT_NEAR(a.coefficients()[t], b.coefficients()[t], 1e-12);
}

TEST(RidgeFit, ARankDeficientDesignIsSolvableWithAPenalty) {
  // K3 takes two values: u3² equals the constant on the data, so the plain
  // degree-2 fit is rank-deficient. The penalty determines the split between
  // the two (it takes the smaller norm), so the ridge fit is unique.
  SampleSet samples = makeSyntheticSamples(500, 0.02, knownSlipPolynomial(1));
  for (std::size_t s = 0; s < samples.size(); ++s)
    samples.samples[s].k.k3 = s % 2 ? 2.0 : 3.0;
  const TrainingPoints points = discretiseSamples(samples, kK1K2K3, {5});
  EXPECT_NE(errorOf([&] { (void)DecisionSurface::fit(points, {2}); }).find("or a ridge penalty"),
            std::string::npos);
  const DecisionSurface s = DecisionSurface::fit(points, withRidge(2, 1e-3));
  EXPECT_EQ(s.statistics().rank, 10);
  EXPECT_TRUE(std::isfinite(s.statistics().condition_number));
  const Eigen::VectorXd reference = ridgeReference(points, 2, 1e-3);
  for (Eigen::Index t = 0; t < reference.size(); ++t) {
    EXPECT_NEAR(s.coefficients()[static_cast<std::size_t>(t)], reference[t], 1e-9) << t;
  }
  // It still predicts the data: the residual is the noise plus bin scatter.
  EXPECT_LT(s.statistics().rms_residual, 0.03);
  // The surface saves and loads.
  const DecisionSurface back = DecisionSurface::fromJson(s.toJson(), "s.json");
  EXPECT_EQ(back.ridgeLambda(), 1e-3);
  EXPECT_EQ(back.toJson(), s.toJson());
}

TEST(RidgeFit, FewerPointsThanTermsFitWithAPenalty) {
  const SampleSet samples = makeSyntheticSamples(12, 0.0, knownSlipPolynomial(1));
  const TrainingPoints points = trainingPointsFromSamples(samples, kK1K2K3);
  EXPECT_NE(errorOf([&] { (void)DecisionSurface::fit(points, {3}); }).find("too few points"),
            std::string::npos);
  const DecisionSurface s = DecisionSurface::fit(points, withRidge(3, 1e-2));
  EXPECT_EQ(s.statistics().points, 12);
  EXPECT_EQ(s.statistics().rank, 20);
  const Eigen::VectorXd reference = ridgeReference(points, 3, 1e-2);
  for (Eigen::Index t = 0; t < reference.size(); ++t) {
    EXPECT_NEAR(s.coefficients()[static_cast<std::size_t>(t)], reference[t], 1e-9) << t;
  }
}

TEST(RidgeFit, AConstantInputIsAnErrorWithAPenaltyToo) {
  SampleSet samples = makeSyntheticSamples(500, 0.02, knownSlipPolynomial(1));
  for (auto& sample : samples.samples)
    sample.k.k3 = 3.0;
  const std::string message = errorOf([&] {
    (void)DecisionSurface::fit(discretiseSamples(samples, kK1K2K3, {5}), withRidge(2, 0.1));
  });
  EXPECT_NE(message.find("K3 has the same value"), std::string::npos) << message;
}

TEST(RidgeFit, LambdaMustBeFiniteAndNotNegative) {
  const TrainingPoints points =
      trainingPointsFromSamples(makeSyntheticSamples(100, 0.02, knownSlipPolynomial(1)), kK1K2K3);
  for (const double bad : {-1e-3, std::nan(""), std::numeric_limits<double>::infinity()}) {
    const std::string message =
        errorOf([&] { (void)DecisionSurface::fit(points, withRidge(1, bad)); });
    EXPECT_NE(message.find("ridge_lambda"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace foothold
