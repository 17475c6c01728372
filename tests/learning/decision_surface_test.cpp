#include "foothold/learning/decision_surface.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>

#include "foothold/core/angles.hpp"
#include "foothold/core/error.hpp"
#include "learning/synthetic_samples.hpp"
#include "learning/test_support.hpp"

namespace foothold {
namespace {

using testing::CoefficientBox;
using testing::errorOf;
using testing::knownSlipPolynomial;
using testing::makeSyntheticSamples;

const std::vector<CoefficientId> kK1K2K3 = {CoefficientId::kK1, CoefficientId::kK2,
                                            CoefficientId::kK3};
// Noise of the synthetic slip and the tolerance a fit to it must meet.
constexpr double kNoise = 0.02;
constexpr double kNoisyTolerance = 0.005;

// Points spread over the box (and 20 % beyond it) for comparing predictions.
std::vector<TerrainCoefficients> probePoints(int count, double overshoot = 0.0) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(-overshoot, 1.0 + overshoot);
  const CoefficientBox box;
  std::vector<TerrainCoefficients> out;
  for (int i = 0; i < count; ++i) {
    out.push_back({box.lower.k1 + (box.upper.k1 - box.lower.k1) * unit(rng),
                   box.lower.k2 + (box.upper.k2 - box.lower.k2) * unit(rng),
                   box.lower.k3 + (box.upper.k3 - box.lower.k3) * unit(rng),
                   box.lower.k4 + (box.upper.k4 - box.lower.k4) * unit(rng)});
  }
  return out;
}

TEST(DecisionSurface, RecoversAKnownPolynomialExactlyFromNoiseFreeSamples) {
  const auto truth = knownSlipPolynomial(3);
  const SampleSet samples = makeSyntheticSamples(400, 0.0, truth);
  const DecisionSurface s = DecisionSurface::fit(trainingPointsFromSamples(samples, kK1K2K3), {3});
  ASSERT_EQ(s.coefficients().size(), truth.coefficients.size());
  for (std::size_t t = 0; t < truth.coefficients.size(); ++t) {
    EXPECT_NEAR(s.coefficients()[t], truth.coefficients[t], 1e-10) << "term " << t;
  }
  for (const auto& k : probePoints(200))
    EXPECT_NEAR(s.evaluate(k), truth(k), 1e-10);
  EXPECT_EQ(s.statistics().points, 400);
  EXPECT_EQ(s.statistics().terms, 20);
  EXPECT_EQ(s.statistics().rank, 20);
  EXPECT_LT(s.statistics().rms_residual, 1e-12);
  EXPECT_LT(s.statistics().max_abs_residual, 1e-11);
}

TEST(DecisionSurface, RecoversAKnownPolynomialFromNoisySamples) {
  const auto truth = knownSlipPolynomial(3);
  const SampleSet samples = makeSyntheticSamples(20000, kNoise, truth);
  const DecisionSurface s = DecisionSurface::fit(trainingPointsFromSamples(samples, kK1K2K3), {3});
  // Standard errors of this design: below 1e-3 for a coefficient, 2e-3 for a
  // prediction in a corner of the box (the highest leverage).
  for (std::size_t t = 0; t < truth.coefficients.size(); ++t) {
    EXPECT_NEAR(s.coefficients()[t], truth.coefficients[t], kNoisyTolerance) << "term " << t;
  }
  for (const auto& k : probePoints(500)) {
    EXPECT_NEAR(s.evaluate(k), truth(k), 2 * kNoisyTolerance);
  }
  // The residual of a right model is the noise.
  EXPECT_NEAR(s.statistics().rms_residual, kNoise, 0.05 * kNoise);
}

TEST(DecisionSurface, DiscretisedFitFollowsTheTrend) {
  const auto truth = knownSlipPolynomial(3);
  const SampleSet samples = makeSyntheticSamples(20000, kNoise, truth);
  const TrainingPoints bins = discretiseSamples(samples, kK1K2K3, {8});
  // The bare polynomial: the trend reaches beyond the bin means at the box's
  // corners, where the clamp would (rightly) stop it.
  FitOptions options{3};
  options.clamp_to_training_range = false;
  const DecisionSurface s = DecisionSurface::fit(bins, options);
  EXPECT_EQ(s.statistics().points, bins.size());
  EXPECT_EQ(s.trainingPoints().bins_per_axis, 8);
  for (const auto& k : probePoints(500))
    EXPECT_NEAR(s.evaluate(k), truth(k), 2 * kNoisyTolerance);
}

TEST(DecisionSurface, QrAndSvdFitsAgree) {
  const SampleSet samples = makeSyntheticSamples(3000, kNoise, knownSlipPolynomial(3));
  const TrainingPoints points = discretiseSamples(samples, kK1K2K3, {6});
  FitOptions qr_options{4, LeastSquaresSolver::kColumnPivotingQr};
  FitOptions svd_options{4, LeastSquaresSolver::kSvd};
  const DecisionSurface qr = DecisionSurface::fit(points, qr_options);
  const DecisionSurface svd = DecisionSurface::fit(points, svd_options);
  for (std::size_t t = 0; t < qr.coefficients().size(); ++t) {
    EXPECT_NEAR(qr.coefficients()[t], svd.coefficients()[t], 1e-9) << "term " << t;
  }
  for (const auto& k : probePoints(300, 0.2))
    EXPECT_NEAR(qr.evaluate(k), svd.evaluate(k), 1e-9);
  EXPECT_EQ(qr.statistics().rank, svd.statistics().rank);
  EXPECT_NEAR(qr.statistics().rms_residual, svd.statistics().rms_residual, 1e-12);
}

TEST(DecisionSurface, ConditionNumberIsThatOfTheScaledDesign) {
  const SampleSet samples = makeSyntheticSamples(300, kNoise, knownSlipPolynomial(2));
  const TrainingPoints points = trainingPointsFromSamples(samples, kK1K2K3);
  const DecisionSurface s = DecisionSurface::fit(points, {2});
  // Independent computation: design in u = scaled inputs, Jacobi SVD.
  const PolynomialBasis basis(3, 2);
  const CoefficientBox box;
  Eigen::MatrixXd design(points.size(), basis.size());
  std::vector<double> row(static_cast<std::size_t>(basis.size()));
  for (Eigen::Index p = 0; p < points.size(); ++p) {
    std::vector<double> u;
    for (Eigen::Index i = 0; i < 3; ++i) {
      u.push_back(testing::scaledInput(box, kK1K2K3[static_cast<std::size_t>(i)], points.x(p, i)));
    }
    basis.evaluate(u, row);
    for (int t = 0; t < basis.size(); ++t)
      design(p, t) = row[static_cast<std::size_t>(t)];
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(design);
  const double expected = svd.singularValues()(0) / svd.singularValues()(basis.size() - 1);
  EXPECT_NEAR(s.statistics().condition_number, expected, 1e-8 * expected);
  EXPECT_GE(s.statistics().condition_number, 1.0);
}

TEST(DecisionSurface, PredictionsDoNotDependOnUnits) {
  const auto truth = knownSlipPolynomial(3);
  const SampleSet metres = makeSyntheticSamples(2000, kNoise, truth);
  // The same data with K1, K2 in millimetres and K3 in degrees.
  constexpr double kMm = 1000.0;
  SampleSet other = metres;
  for (auto& sample : other.samples) {
    sample.k.k1 *= kMm;
    sample.k.k2 *= kMm;
    sample.k.k3 *= kDegreesPerRadian;
  }
  const DecisionSurface a = DecisionSurface::fit(discretiseSamples(metres, kK1K2K3, {7}), {3});
  const DecisionSurface b = DecisionSurface::fit(discretiseSamples(other, kK1K2K3, {7}), {3});
  for (const auto& k : probePoints(300, 0.2)) {
    const TerrainCoefficients k_other{k.k1 * kMm, k.k2 * kMm, k.k3 * kDegreesPerRadian, k.k4};
    EXPECT_NEAR(a.evaluate(k), b.evaluate(k_other), 1e-9);
    EXPECT_EQ(a.inBounds(k), b.inBounds(k_other));
  }
  EXPECT_NEAR(a.statistics().condition_number, b.statistics().condition_number,
              1e-6 * a.statistics().condition_number);
}

TEST(DecisionSurface, TooFewPointsIsAClearError) {
  const SampleSet samples = makeSyntheticSamples(12, 0.0, knownSlipPolynomial(1));
  const std::string message = errorOf(
      [&] { (void)DecisionSurface::fit(trainingPointsFromSamples(samples, kK1K2K3), {3}); });
  EXPECT_NE(message.find("too few points"), std::string::npos) << message;
  EXPECT_NE(message.find("20 terms"), std::string::npos) << message;
  EXPECT_NE(message.find("lower degree"), std::string::npos) << message;
  EXPECT_NO_THROW((void)DecisionSurface::fit(trainingPointsFromSamples(samples, kK1K2K3), {2}));
}

TEST(DecisionSurface, AConstantInputIsAClearError) {
  SampleSet samples = makeSyntheticSamples(500, kNoise, knownSlipPolynomial(1));
  for (auto& sample : samples.samples)
    sample.k.k3 = std::numbers::pi;
  const std::string message =
      errorOf([&] { (void)DecisionSurface::fit(discretiseSamples(samples, kK1K2K3, {5}), {2}); });
  EXPECT_NE(message.find("K3"), std::string::npos) << message;
  EXPECT_NE(message.find("same value"), std::string::npos) << message;
  EXPECT_NE(message.find("rank-deficient"), std::string::npos) << message;
  // Equal up to rounding noise is still constant, not a fit to the noise.
  for (std::size_t s = 0; s < samples.size(); ++s) {
    samples.samples[s].k.k3 = std::numbers::pi * (1.0 + (s % 2 ? 2e-16 : -2e-16));
  }
  EXPECT_NE(errorOf([&] {
              (void)DecisionSurface::fit(trainingPointsFromSamples(samples, kK1K2K3), {2});
            }).find("same value"),
            std::string::npos);
  // Without K3 the same data fits.
  EXPECT_NO_THROW(
      (void)DecisionSurface::fit(discretiseSamples(samples, parseInputList("K1,K2"), {5}), {2}));
}

TEST(DecisionSurface, ARankDeficientDesignIsAClearError) {
  // K3 takes only two values: u3² is the constant monomial on the data.
  SampleSet samples = makeSyntheticSamples(500, kNoise, knownSlipPolynomial(1));
  for (std::size_t s = 0; s < samples.size(); ++s)
    samples.samples[s].k.k3 = s % 2 ? 2.0 : 3.0;
  const std::string message =
      errorOf([&] { (void)DecisionSurface::fit(discretiseSamples(samples, kK1K2K3, {5}), {2}); });
  EXPECT_NE(message.find("rank-deficient (rank "), std::string::npos) << message;
  EXPECT_NE(message.find("lower degree"), std::string::npos) << message;
  EXPECT_NO_THROW((void)DecisionSurface::fit(discretiseSamples(samples, kK1K2K3, {5}), {1}));
}

TEST(DecisionSurface, DegreeZeroIsTheMeanSlip) {
  SampleSet samples;
  samples.samples = {{{0, 0, 3, 0}, 0.1}, {{0.01, 0, 3, 0}, 0.3}, {{0.02, 0.01, 3, 0}, 0.5}};
  const DecisionSurface s =
      DecisionSurface::fit(trainingPointsFromSamples(samples, parseInputList("K1")), {0});
  EXPECT_NEAR(s.evaluate(TerrainCoefficients{0.015, 0, 0, 0}), 0.3, 1e-15);
  EXPECT_EQ(s.statistics().terms, 1);
}

TEST(DecisionSurface, BoundsAreTheTrainingBox) {
  const SampleSet samples = makeSyntheticSamples(300, kNoise, knownSlipPolynomial(1));
  const DecisionSurface s = DecisionSurface::fit(trainingPointsFromSamples(samples, kK1K2K3), {2});
  const CoefficientBox box;
  EXPECT_DOUBLE_EQ(s.lowerBounds()[1], box.lower.k2);
  EXPECT_DOUBLE_EQ(s.upperBounds()[2], box.upper.k3);
  EXPECT_TRUE(s.inBounds(box.lower));
  EXPECT_TRUE(s.inBounds(box.upper));
  TerrainCoefficients k = box.upper;
  k.k4 = 100.0;  // not an input: ignored
  EXPECT_TRUE(s.inBounds(k));
  k.k2 = box.upper.k2 + 1e-6 * (box.upper.k2 - box.lower.k2);
  EXPECT_FALSE(s.inBounds(k));
  k = box.lower;
  k.k1 = std::nan("");
  EXPECT_FALSE(s.inBounds(k));
  EXPECT_TRUE(std::isnan(s.evaluate(k)));
  k = box.lower;
  k.k4 = std::nan("");
  EXPECT_TRUE(std::isfinite(s.evaluate(k)));
  const std::vector<double> x = {box.lower.k1, box.lower.k2, box.lower.k3};
  EXPECT_TRUE(s.inBounds(std::span<const double>(x)));
  EXPECT_EQ(s.evaluate(std::span<const double>(x)), s.evaluate(box.lower));
}

TEST(DecisionSurface, BatchAndColumnEvaluationMatchSingleBitForBit) {
  const SampleSet samples = makeSyntheticSamples(400, kNoise, knownSlipPolynomial(3));
  // Degree 3 runs the unrolled kernel, degree 7 the generic loop.
  for (const int degree : {3, 7}) {
    const DecisionSurface s =
        DecisionSurface::fit(trainingPointsFromSamples(samples, kK1K2K3), {degree});
    const auto probes = probePoints(50, 0.1);
    std::vector<double> out(probes.size());
    s.evaluate(probes, out);
    std::vector<double> k1, k2, k3, k4;
    for (const auto& k : probes) {
      k1.push_back(k.k1);
      k2.push_back(k.k2);
      k3.push_back(k.k3);
      k4.push_back(k.k4);
    }
    k2[7] = std::nan("");  // an unknown input: NaN and outside
    std::vector<double> columns_out(probes.size());
    std::vector<std::uint8_t> inside(probes.size());
    s.evaluateColumns({k1.data(), k2.data(), k3.data(), nullptr}, probes.size(), columns_out.data(),
                      inside.data());
    std::vector<double> without_flags(probes.size());
    s.evaluateColumns({k1.data(), k2.data(), k3.data(), k4.data()}, probes.size(),
                      without_flags.data());
    int outside = 0;
    for (std::size_t i = 0; i < probes.size(); ++i) {
      TerrainCoefficients k = probes[i];
      k.k2 = k2[i];
      const double single = s.evaluate(k);
      EXPECT_EQ(std::bit_cast<std::uint64_t>(out[i]),
                std::bit_cast<std::uint64_t>(s.evaluate(probes[i])));
      if (i == 7) {
        EXPECT_TRUE(std::isnan(columns_out[i]));
      } else {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(columns_out[i]),
                  std::bit_cast<std::uint64_t>(single))
            << "degree " << degree;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(without_flags[i]),
                  std::bit_cast<std::uint64_t>(single));
      }
      EXPECT_EQ(inside[i] == 1, s.inBounds(k)) << i;
      outside += inside[i] == 0 ? 1 : 0;
    }
    EXPECT_GT(outside, 1) << "the probes reach beyond the bounds";
    EXPECT_LT(outside, 50);
    std::vector<double> short_out(3);
    EXPECT_THROW(s.evaluate(probes, short_out), std::invalid_argument);
  }
}

TEST(DecisionSurface, RejectsBadOptionsAndMalformedPoints) {
  const TrainingPoints points =
      trainingPointsFromSamples(makeSyntheticSamples(300, kNoise, knownSlipPolynomial(1)), kK1K2K3);
  EXPECT_THROW((void)DecisionSurface::fit(points, {kMaxPolynomialDegree + 1}), InputError);
  FitOptions bad_tolerance;
  bad_tolerance.rank_tolerance = 0.0;
  EXPECT_THROW((void)DecisionSurface::fit(points, bad_tolerance), InputError);
  TrainingPoints broken = points;
  broken.slip[3] = std::nan("");
  EXPECT_THROW((void)DecisionSurface::fit(broken, {2}), InputError);
  broken = points;
  broken.counts.pop_back();
  EXPECT_THROW((void)DecisionSurface::fit(broken, {2}), InputError);
}

// Training points along K1 with slip a step from 0.05 to 1.0: a least-squares
// cubic through a step overshoots on both sides (to −0.08 and 1.06), and the
// clamp must hold every prediction inside [min, max] of the bin means while
// leaving the bare polynomial's statistics and in-range predictions alone.
TrainingPoints stepPoints() {
  TrainingPoints p;
  p.inputs = {CoefficientId::kK1};
  const std::vector<double> k1 = {-0.1, -0.08, -0.06, -0.04, -0.02, 0.0, 0.04, 0.1};
  p.x.resize(static_cast<Eigen::Index>(k1.size()), 1);
  p.slip.resize(static_cast<Eigen::Index>(k1.size()));
  for (std::size_t i = 0; i < k1.size(); ++i) {
    p.x(static_cast<Eigen::Index>(i), 0) = k1[i];
    p.slip[static_cast<Eigen::Index>(i)] = k1[i] < 0.03 ? 0.05 : 1.0;
    p.counts.push_back(1);
  }
  p.lower = Eigen::VectorXd::Constant(1, -0.1);
  p.upper = Eigen::VectorXd::Constant(1, 0.1);
  p.sample_count = k1.size();
  return p;
}

TEST(DecisionSurface, PredictionsAreClampedToTheTrainingSlipRange) {
  const TrainingPoints points = stepPoints();
  FitOptions bare;
  bare.degree = 3;
  bare.clamp_to_training_range = false;
  FitOptions clamped = bare;
  clamped.clamp_to_training_range = true;
  const DecisionSurface a = DecisionSurface::fit(points, bare);
  const DecisionSurface b = DecisionSurface::fit(points, clamped);
  EXPECT_FALSE(a.clampsPredictions());
  ASSERT_TRUE(b.clampsPredictions());
  EXPECT_DOUBLE_EQ(b.predictionLower(), 0.05);
  EXPECT_DOUBLE_EQ(b.predictionUpper(), 1.0);
  // The statistics are those of the bare polynomial in both.
  EXPECT_EQ(a.statistics().rms_residual, b.statistics().rms_residual);
  int below = 0;
  for (double k1 = -0.1; k1 <= 0.1; k1 += 0.001) {
    const TerrainCoefficients k{k1, 0.0, 0.0, 0.0};
    const double p = a.evaluate(k);
    const double q = b.evaluate(k);
    EXPECT_GE(q, 0.05);
    EXPECT_LE(q, 1.0);
    if (p < 0.0) ++below;
    EXPECT_EQ(q, std::clamp(p, 0.05, 1.0)) << "K1 = " << k1;
  }
  EXPECT_GT(below, 0) << "the bare cubic should predict negative slip somewhere";
  // NaN stays NaN; the column path clamps bit-identically.
  EXPECT_TRUE(std::isnan(b.evaluate(TerrainCoefficients{std::nan(""), 0.0, 0.0, 0.0})));
  std::vector<double> k1s;
  for (int i = 0; i <= 40; ++i)
    k1s.push_back(-0.1 + 0.005 * i);
  std::vector<double> out(k1s.size());
  b.evaluateColumns({k1s.data(), nullptr, nullptr, nullptr}, k1s.size(), out.data());
  for (std::size_t i = 0; i < k1s.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(out[i]),
              std::bit_cast<std::uint64_t>(b.evaluate(TerrainCoefficients{k1s[i], 0, 0, 0})));
  }
}

TEST(DecisionSurface, TheClampSurvivesJsonAndVersionOneFilesLoadUnclamped) {
  const DecisionSurface b = DecisionSurface::fit(stepPoints(), FitOptions{3});
  ASSERT_TRUE(b.clampsPredictions());
  const DecisionSurface back = DecisionSurface::fromJson(b.toJson(), "s.json");
  EXPECT_TRUE(back.clampsPredictions());
  EXPECT_EQ(back.evaluate(TerrainCoefficients{0.1, 0, 0, 0}),
            b.evaluate(TerrainCoefficients{0.1, 0, 0, 0}));
  auto doc = nlohmann::json::parse(b.toJson());
  EXPECT_EQ(doc["prediction_clamp"], "training_range");
  doc["prediction_clamp"] = "sometimes";
  EXPECT_NE(errorOf([&] {
              (void)DecisionSurface::fromJson(doc.dump(), "s.json");
            }).find("prediction_clamp"),
            std::string::npos);
  doc.erase("prediction_clamp");
  EXPECT_NE(errorOf([&] {
              (void)DecisionSurface::fromJson(doc.dump(), "s.json");
            }).find("missing key 'prediction_clamp'"),
            std::string::npos);
  doc["format_version"] = 1;  // written before the clamp existed
  const DecisionSurface old = DecisionSurface::fromJson(doc.dump(), "s.json");
  EXPECT_FALSE(old.clampsPredictions());
}

class SurfaceJson : public ::testing::Test {
 protected:
  DecisionSurface surface = DecisionSurface::fit(
      discretiseSamples(makeSyntheticSamples(3000, kNoise, knownSlipPolynomial(3)), kK1K2K3, {6}),
      {3});

  std::string loadError(const nlohmann::json& doc) const {
    return errorOf([&] { (void)DecisionSurface::fromJson(doc.dump(), "s.json"); });
  }
};

TEST_F(SurfaceJson, RoundTripPredictsBitIdentically) {
  testing::ScratchDirectory dir;
  surface.save(dir / "s.json");
  const DecisionSurface back = DecisionSurface::load(dir / "s.json");
  for (const auto& k : probePoints(1000, 0.3)) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back.evaluate(k)),
              std::bit_cast<std::uint64_t>(surface.evaluate(k)));
    EXPECT_EQ(back.inBounds(k), surface.inBounds(k));
  }
  EXPECT_EQ(back.inputs(), surface.inputs());
  EXPECT_EQ(back.degree(), 3);
  EXPECT_EQ(back.statistics().rank, surface.statistics().rank);
  EXPECT_EQ(back.statistics().condition_number, surface.statistics().condition_number);
  EXPECT_EQ(back.trainingPoints().x, surface.trainingPoints().x);
  EXPECT_EQ(back.trainingPoints().counts, surface.trainingPoints().counts);
  EXPECT_EQ(back.trainingPoints().sample_count, 3000u);
  EXPECT_EQ(back.toJson(), surface.toJson());
}

// A number beyond the range of a double (the JSON library's out_of_range,
// not a parse error) is bad input like any other defect, not a crash.
TEST_F(SurfaceJson, ANumberOutOfRangeIsABadInputError) {
  std::string text = surface.toJson();
  const std::size_t at = text.find("\"coefficients\"");
  ASSERT_NE(at, std::string::npos);
  const std::size_t number = text.find_first_of("-0123456789", text.find('[', at));
  const std::size_t end = text.find_first_of(",]", number);
  text.replace(number, end - number, "1e309");
  const std::string message = errorOf([&] { (void)DecisionSurface::fromJson(text, "s.json"); });
  EXPECT_NE(message.find("s.json"), std::string::npos) << message;
}

TEST_F(SurfaceJson, FutureVersionIsAClearError) {
  auto doc = nlohmann::json::parse(surface.toJson());
  doc["format_version"] = kDecisionSurfaceFormatVersion + 1;
  const std::string message = loadError(doc);
  EXPECT_NE(message.find("newer foothold"), std::string::npos) << message;
  doc["format_version"] = 0;
  EXPECT_NE(loadError(doc).find("format_version"), std::string::npos);
  doc["format_version"] = "1";
  EXPECT_NE(loadError(doc).find("must be an integer"), std::string::npos);
}

TEST_F(SurfaceJson, EveryMissingKeyIsNamed) {
  const auto original = nlohmann::json::parse(surface.toJson());
  const std::vector<std::vector<std::string>> keys = {{"format_version"},
                                                      {"kind"},
                                                      {"inputs"},
                                                      {"degree"},
                                                      {"training_bounds", "lower"},
                                                      {"training_bounds", "upper"},
                                                      {"exponents"},
                                                      {"coefficients"},
                                                      {"fit", "rank"},
                                                      {"fit", "condition_number"},
                                                      {"training_points", "centres"},
                                                      {"training_points", "counts"}};
  for (const auto& key : keys) {
    auto doc = original;
    std::string path = key[0];
    if (key.size() == 1) {
      doc.erase(key[0]);
    } else {
      doc[key[0]].erase(key[1]);
      path += "." + key[1];
    }
    const std::string message = loadError(doc);
    EXPECT_NE(message.find("missing key '" + path + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("s.json"), std::string::npos) << message;
  }
}

TEST_F(SurfaceJson, InconsistentContentIsAnError) {
  const auto original = nlohmann::json::parse(surface.toJson());
  auto doc = original;
  doc["coefficients"].erase(0);
  EXPECT_NE(loadError(doc).find("'coefficients'"), std::string::npos);
  doc = original;
  std::swap(doc["exponents"][1], doc["exponents"][2]);
  EXPECT_NE(loadError(doc).find("monomial order"), std::string::npos);
  doc = original;
  doc["kind"] = "something else";
  EXPECT_NE(loadError(doc).find("'kind'"), std::string::npos);
  doc = original;
  doc["inputs"] = {"K1", "K9", "K3"};
  EXPECT_NE(loadError(doc).find("K9"), std::string::npos);
  doc = original;
  doc["training_bounds"]["upper"][0] = doc["training_bounds"]["lower"][0];
  EXPECT_NE(loadError(doc).find("lower < upper"), std::string::npos);
  doc = original;
  doc["coefficients"][0] = nullptr;
  EXPECT_NE(loadError(doc).find("coefficients[0]"), std::string::npos);
  EXPECT_NE(errorOf([] {
              (void)DecisionSurface::fromJson("{ not json", "s.json");
            }).find("not valid JSON"),
            std::string::npos);
  EXPECT_NE(errorOf([] { (void)DecisionSurface::load("/nonexistent/s.json"); }).find("cannot open"),
            std::string::npos);
}

SurfaceValidation sampleValidation() {
  SurfaceValidation v;
  v.folds = 5;
  v.group_by = "trial";
  v.seed = 18446744073709551557ULL;  // a uint64 beyond any int64
  v.n = 2999;
  v.outside_training_bounds = 17;
  v.rmse = 0.0204619371;
  v.r2 = -0.1 / 3.0;  // negative and not a short decimal
  v.spearman = 0.7123456789012345;
  v.candidates = 64;
  v.degree_searched = true;
  v.bins_searched = false;
  v.ridge_searched = true;
  return v;
}

void expectSameValidation(const SurfaceValidation& a, const SurfaceValidation& b) {
  EXPECT_EQ(a.folds, b.folds);
  EXPECT_EQ(a.group_by, b.group_by);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.n, b.n);
  EXPECT_EQ(a.outside_training_bounds, b.outside_training_bounds);
  for (const auto& [x, y] :
       {std::pair{a.rmse, b.rmse}, std::pair{a.r2, b.r2}, std::pair{a.spearman, b.spearman}}) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(x), std::bit_cast<std::uint64_t>(y));
  }
  EXPECT_EQ(a.candidates, b.candidates);
  EXPECT_EQ(a.degree_searched, b.degree_searched);
  EXPECT_EQ(a.bins_searched, b.bins_searched);
  EXPECT_EQ(a.ridge_searched, b.ridge_searched);
}

TEST_F(SurfaceJson, AValidationRecordIsAttachedToANewSurface) {
  EXPECT_FALSE(surface.validation().has_value());
  const DecisionSurface validated = surface.withValidation(sampleValidation());
  ASSERT_TRUE(validated.validation().has_value());
  expectSameValidation(*validated.validation(), sampleValidation());
  EXPECT_FALSE(surface.validation().has_value()) << "the original is unchanged";
  for (const auto& k : probePoints(100, 0.2)) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(validated.evaluate(k)),
              std::bit_cast<std::uint64_t>(surface.evaluate(k)));
  }
  SurfaceValidation bad = sampleValidation();
  bad.folds = 1;
  EXPECT_NE(errorOf([&] { (void)surface.withValidation(bad); }).find("folds"), std::string::npos);
  bad = sampleValidation();
  bad.outside_training_bounds = bad.n + 1;
  EXPECT_THROW((void)surface.withValidation(bad), InputError);
  bad = sampleValidation();
  bad.r2 = 1.5;
  EXPECT_THROW((void)surface.withValidation(bad), InputError);
  bad = sampleValidation();
  bad.rmse = std::nan("");
  EXPECT_THROW((void)surface.withValidation(bad), InputError);
}

TEST_F(SurfaceJson, VersionThreeRoundTripsTheValidationBitIdentically) {
  testing::ScratchDirectory dir;
  FitOptions ridge{3};
  ridge.ridge_lambda = 0.001;
  const DecisionSurface fitted = DecisionSurface::fit(surface.trainingPoints(), ridge);
  const DecisionSurface validated = fitted.withValidation(sampleValidation());
  validated.save(dir / "s.json");
  const DecisionSurface back = DecisionSurface::load(dir / "s.json");
  EXPECT_EQ(back.toJson(), validated.toJson());
  EXPECT_EQ(back.ridgeLambda(), 0.001);
  ASSERT_TRUE(back.validation().has_value());
  expectSameValidation(*back.validation(), sampleValidation());
  for (const auto& k : probePoints(500, 0.3)) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back.evaluate(k)),
              std::bit_cast<std::uint64_t>(validated.evaluate(k)));
  }
  const auto doc = nlohmann::json::parse(validated.toJson());
  EXPECT_EQ(doc["format_version"], 3);
  EXPECT_EQ(doc["validation"]["method"], "grouped_k_fold");
  EXPECT_EQ(doc["validation"]["chosen_by_validation"]["bins_per_axis"], false);
  // Undefined metrics and per-sample folds are null, and come back so.
  SurfaceValidation undefined = sampleValidation();
  undefined.spearman = std::nan("");
  undefined.r2 = std::nan("");
  undefined.group_by.clear();
  const DecisionSurface u = surface.withValidation(undefined);
  const auto udoc = nlohmann::json::parse(u.toJson());
  EXPECT_TRUE(udoc["validation"]["spearman"].is_null());
  EXPECT_TRUE(udoc["validation"]["group_by"].is_null());
  const DecisionSurface uback = DecisionSurface::fromJson(u.toJson(), "s.json");
  expectSameValidation(*uback.validation(), undefined);
  EXPECT_EQ(uback.toJson(), u.toJson());
  // Without a record, "validation" is null.
  EXPECT_TRUE(nlohmann::json::parse(surface.toJson())["validation"].is_null());
  EXPECT_FALSE(DecisionSurface::fromJson(surface.toJson(), "s.json").validation().has_value());
}

TEST_F(SurfaceJson, VersionTwoFilesLoadWithoutRidgeOrValidation) {
  auto doc = nlohmann::json::parse(surface.withValidation(sampleValidation()).toJson());
  doc["format_version"] = 2;
  doc.erase("ridge_lambda");
  doc.erase("validation");
  const DecisionSurface old = DecisionSurface::fromJson(doc.dump(), "old.json");
  EXPECT_EQ(old.ridgeLambda(), 0.0);
  EXPECT_FALSE(old.validation().has_value());
  EXPECT_TRUE(old.clampsPredictions());
  for (const auto& k : probePoints(200, 0.2)) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(old.evaluate(k)),
              std::bit_cast<std::uint64_t>(surface.evaluate(k)));
  }
  // Saved again, it is a version-3 file.
  EXPECT_EQ(nlohmann::json::parse(old.toJson())["format_version"], 3);
  // A version-3 file must have both keys.
  doc["format_version"] = 3;
  EXPECT_NE(loadError(doc).find("missing key 'ridge_lambda'"), std::string::npos);
  doc["ridge_lambda"] = 0.0;
  EXPECT_NE(loadError(doc).find("missing key 'validation'"), std::string::npos);
  doc["validation"] = nullptr;
  EXPECT_NO_THROW((void)DecisionSurface::fromJson(doc.dump(), "s.json"));
  doc["ridge_lambda"] = -1.0;
  EXPECT_NE(loadError(doc).find("'ridge_lambda'"), std::string::npos);
}

TEST_F(SurfaceJson, AMalformedValidationRecordIsAnError) {
  const auto original = nlohmann::json::parse(surface.withValidation(sampleValidation()).toJson());
  const std::vector<std::pair<std::function<void(nlohmann::json&)>, std::string>> cases = {
      {[](auto& v) { v = "yes"; }, "'validation' must be an object or null"},
      {[](auto& v) { v.erase("rmse"); }, "missing key 'validation.rmse'"},
      {[](auto& v) { v["method"] = "holdout"; }, "'validation.method'"},
      {[](auto& v) { v["folds"] = 1; }, "'validation.folds'"},
      {[](auto& v) { v["folds"] = 2.5; }, "'validation.folds' must be an integer"},
      {[](auto& v) { v["n"] = 0; }, "'validation.n'"},
      {[](auto& v) { v["outside_training_bounds"] = 3000; },
       "'validation.outside_training_bounds'"},
      {[](auto& v) { v["rmse"] = "small"; }, "'validation.rmse' must be a number"},
      {[](auto& v) { v["rmse"] = -0.1; }, "rmse"},
      {[](auto& v) { v["r2"] = 1.5; }, "r2"},
      {[](auto& v) { v["spearman"] = -1.5; }, "spearman"},
      {[](auto& v) { v["seed"] = -3; }, "'validation.seed'"},
      {[](auto& v) { v["group_by"] = 7; }, "'validation.group_by'"},
      {[](auto& v) { v["candidates"] = 0; }, "'validation.candidates'"},
      {[](auto& v) { v["chosen_by_validation"]["degree"] = "yes"; },
       "'validation.chosen_by_validation.degree'"},
      {[](auto& v) { v["chosen_by_validation"].erase("ridge_lambda"); },
       "missing key 'validation.chosen_by_validation.ridge_lambda'"},
  };
  for (const auto& [mutate, expected] : cases) {
    auto doc = original;
    mutate(doc["validation"]);
    const std::string message = loadError(doc);
    EXPECT_NE(message.find(expected), std::string::npos) << expected << " / " << message;
    EXPECT_NE(message.find("s.json"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace foothold
