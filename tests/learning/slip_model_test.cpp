// SlipModel: the dataset, the fit of both bases, prediction and the file.
#include "foothold/learning/slip_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "foothold/core/error.hpp"
#include "learning/test_support.hpp"

namespace foothold {
namespace {

using testing::errorOf;
using testing::ScratchDirectory;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// `n` rows of `d` inputs uniform in [lo, hi] per input, slip = truth(x) + N(0, noise²).
SlipDataset makeDataset(std::size_t n, const std::vector<std::string>& names,
                        const std::vector<std::pair<double, double>>& box,
                        const std::function<double(std::span<const double>)>& truth, double noise,
                        std::uint64_t seed = 7) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gaussian(0.0, 1.0);
  SlipDataset data;
  data.input_names = names;
  std::vector<double> x(names.size());
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t i = 0; i < names.size(); ++i)
      x[i] = box[i].first + (box[i].second - box[i].first) * unit(rng);
    data.inputs.insert(data.inputs.end(), x.begin(), x.end());
    data.slip.push_back(truth(x) + noise * gaussian(rng));
    data.source_rows.push_back(r);
  }
  return data;
}

SlipModelOptions polynomial(int degree, double lambda, bool clamp = false) {
  SlipModelOptions o;
  o.basis = SlipBasisKind::kPolynomial;
  o.degree = degree;
  o.ridge_lambda = lambda;
  o.clamp = clamp;
  return o;
}

SlipModelOptions hinge(int knots, double lambda, bool interactions = false, bool clamp = false) {
  SlipModelOptions o;
  o.basis = SlipBasisKind::kHinge;
  o.knots = knots;
  o.ridge_lambda = lambda;
  o.interactions = interactions;
  o.clamp = clamp;
  return o;
}

double quadratic(std::span<const double> x) {
  return 0.3 + 0.1 * x[0] - 0.2 * x[1] + 0.05 * x[0] * x[0] + 0.03 * x[0] * x[1] -
         0.04 * x[1] * x[1];
}

double kinked(std::span<const double> x) {
  return 0.1 + std::max(0.0, x[0] - 0.6);
}

const std::vector<std::pair<double, double>> kBox2 = {{-1.0, 2.0}, {0.0, 3.0}};

// Largest |model − truth| and rmse over a grid of points of the box.
struct Error {
  double max = 0.0;
  double rmse = 0.0;
};
Error errorOnGrid(const SlipModel& model, const std::vector<std::pair<double, double>>& box,
                  const std::function<double(std::span<const double>)>& truth) {
  Error e;
  int count = 0;
  const int steps = 41;
  std::vector<double> x(box.size());
  const std::size_t second_steps = box.size() > 1 ? steps : 1;
  for (int a = 0; a < steps; ++a) {
    for (std::size_t b = 0; b < second_steps; ++b) {
      x[0] = box[0].first + (box[0].second - box[0].first) * a / (steps - 1);
      if (box.size() > 1) {
        x[1] = box[1].first + (box[1].second - box[1].first) * static_cast<double>(b) / (steps - 1);
      }
      const double d = model.predict(x) - truth(x);
      e.max = std::max(e.max, std::abs(d));
      e.rmse += d * d;
      ++count;
    }
  }
  e.rmse = std::sqrt(e.rmse / count);
  return e;
}

TEST(SlipModel, PolynomialDegreeTwoRecoversAQuadratic) {
  const SlipDataset data = makeDataset(2000, {"a", "b"}, kBox2, quadratic, 1e-9);
  const SlipModel two = SlipModel::fit(data, polynomial(2, 0.0));
  EXPECT_EQ(two.basisSize(), 6U);
  EXPECT_LT(errorOnGrid(two, kBox2, quadratic).max, 1e-6);
  const SlipModel one = SlipModel::fit(data, polynomial(1, 0.0));
  EXPECT_EQ(one.basisSize(), 3U);
  EXPECT_GT(errorOnGrid(one, kBox2, quadratic).max, 1e-2);
  // Degree 3 contains the quadratic too.
  const SlipModel three = SlipModel::fit(data, polynomial(3, 0.0));
  EXPECT_EQ(three.basisSize(), 10U);
  EXPECT_LT(errorOnGrid(three, kBox2, quadratic).max, 1e-6);
}

TEST(SlipModel, HingeFitsAKinkThatALineCannot) {
  const std::vector<std::pair<double, double>> box = {{0.0, 1.0}};
  const SlipDataset data = makeDataset(4000, {"x"}, box, kinked, 1e-4);
  const SlipModel h = SlipModel::fit(data, hinge(4, 1e-6));
  // 1, z, and one hinge per knot.
  EXPECT_EQ(h.basisSize(), 6U);
  EXPECT_EQ(h.knots(0).size(), 4U);
  const SlipModel line = SlipModel::fit(data, polynomial(1, 1e-6));
  const double hinge_rmse = errorOnGrid(h, box, kinked).rmse;
  const double line_rmse = errorOnGrid(line, box, kinked).rmse;
  EXPECT_LT(hinge_rmse, 5e-3);
  EXPECT_GT(line_rmse, 3e-2);
  EXPECT_LT(hinge_rmse, line_rmse / 5.0);
}

TEST(SlipModel, KnotsAreQuantilesOfTheStandardisedData) {
  // x = 0..99: mean 49.5, population std sqrt((100² − 1) / 12).
  SlipDataset data;
  data.input_names = {"x"};
  for (int r = 0; r < 100; ++r) {
    data.inputs.push_back(r);
    data.slip.push_back(0.01 * r);
    data.source_rows.push_back(static_cast<std::size_t>(r));
  }
  const SlipModel m = SlipModel::fit(data, hinge(3, 0.01));
  EXPECT_DOUBLE_EQ(m.inputMeans()[0], 49.5);
  EXPECT_DOUBLE_EQ(m.inputScales()[0], std::sqrt((100.0 * 100.0 - 1.0) / 12.0));
  // Ranks ceil(k·100/4) = 25, 50, 75: the values 24, 49, 74.
  ASSERT_EQ(m.knots(0).size(), 3U);
  for (int k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(m.knots(0)[static_cast<std::size_t>(k)],
                     (24.0 + 25.0 * k - 49.5) / m.inputScales()[0]);
  }
  // An input of three values has one knot inside its range (the middle one).
  SlipDataset three;
  three.input_names = {"x"};
  for (int r = 0; r < 30; ++r) {
    three.inputs.push_back(r % 3);
    three.slip.push_back(r % 3 == 1 ? 0.5 : 0.1);
    three.source_rows.push_back(static_cast<std::size_t>(r));
  }
  const SlipModel t = SlipModel::fit(three, hinge(8, 0.0));
  ASSERT_EQ(t.knots(0).size(), 1U);
  EXPECT_EQ(t.basisSize(), 3U);
  // The three values are fitted exactly (a V shape).
  for (const double x : {0.0, 1.0, 2.0}) {
    EXPECT_NEAR(t.predict(std::vector<double>{x}), x == 1.0 ? 0.5 : 0.1, 1e-12);
  }
}

TEST(SlipModel, InteractionsAddThePairwiseProducts) {
  const auto product = [](std::span<const double> x) { return 0.2 + 0.3 * x[0] * x[1]; };
  const SlipDataset data = makeDataset(3000, {"a", "b"}, kBox2, product, 0.0);
  const SlipModel additive = SlipModel::fit(data, hinge(4, 0.0));
  const SlipModel with = SlipModel::fit(data, hinge(4, 0.0, true));
  EXPECT_EQ(with.basisSize(), additive.basisSize() + 1);
  EXPECT_LT(errorOnGrid(with, kBox2, product).max, 1e-9);
  EXPECT_GT(errorOnGrid(additive, kBox2, product).max, 0.1);
}

TEST(SlipModel, RidgePenaltyShrinksTheCoefficients) {
  const SlipDataset data = makeDataset(500, {"a", "b"}, kBox2, quadratic, 0.01);
  double previous = kInf;
  for (const double lambda : {0.0, 0.01, 1.0, 100.0}) {
    const SlipModel m = SlipModel::fit(data, polynomial(2, lambda));
    double norm = 0.0;
    for (std::size_t t = 1; t < m.basisSize(); ++t)
      norm += m.coefficients()[t] * m.coefficients()[t];
    EXPECT_LT(norm, previous) << lambda;
    previous = norm;
  }
  // A huge penalty leaves the intercept at the mean slip.
  const SlipModel flat = SlipModel::fit(data, polynomial(1, 1e12));
  double mean = 0.0;
  for (const double s : data.slip)
    mean += s;
  mean /= static_cast<double>(data.rows());
  EXPECT_NEAR(flat.predict(std::vector<double>{2.0, 0.0}), mean, 1e-9);
}

TEST(SlipModel, NonFiniteInputPredictsNaN) {
  const SlipModel m =
      SlipModel::fit(makeDataset(200, {"a", "b"}, kBox2, quadratic, 0.01), hinge(4, 0.01));
  for (const double bad : {kNaN, kInf, -kInf}) {
    EXPECT_TRUE(std::isnan(m.predict(std::vector<double>{bad, 1.0})));
    EXPECT_TRUE(std::isnan(m.predict(std::vector<double>{0.5, bad})));
  }
  EXPECT_TRUE(std::isnan(m.predict(std::vector<double>{0.5})));  // too few values
  EXPECT_TRUE(std::isnan(SlipModel{}.predict(std::vector<double>{})));
  EXPECT_TRUE(std::isfinite(m.predict(std::vector<double>{0.5, 1.0})));
}

// Finite inputs so large that the prediction overflows give NaN, not the
// clamp's bound: the model cannot say anything there. The same from
// predictColumns.
TEST(SlipModel, APredictionThatOverflowsIsNaN) {
  const std::vector<std::pair<double, double>> box = {{0.0, 1.0}};
  const SlipDataset data = makeDataset(
      500, {"x"}, box, [](std::span<const double> x) { return 5.0 * x[0]; }, 0.01);
  for (const SlipModelOptions& o :
       {hinge(4, 0.001, false, true), polynomial(1, 0.001, true), polynomial(2, 0.001, false)}) {
    const SlipModel m = SlipModel::fit(data, o);
    EXPECT_TRUE(std::isfinite(m.predict(std::vector<double>{0.5}))) << describe(o);
    for (const double huge : {1e308, -1e308}) {
      EXPECT_TRUE(std::isnan(m.predict(std::vector<double>{huge}))) << describe(o) << " " << huge;
      const std::vector<double> column(37, huge);
      const std::vector<std::span<const double>> spans{column};
      std::vector<double> out(column.size());
      m.predictColumns(spans, out);
      for (const double v : out)
        EXPECT_TRUE(std::isnan(v)) << describe(o) << " " << huge;
    }
  }
}

TEST(SlipModel, PredictionsAreClampedToTheTrainingSlip) {
  const SlipDataset data = makeDataset(300, {"a", "b"}, kBox2, quadratic, 0.01);
  const auto [lo, hi] = std::minmax_element(data.slip.begin(), data.slip.end());
  const SlipModel clamped = SlipModel::fit(data, polynomial(2, 0.0, true));
  const SlipModel free = SlipModel::fit(data, polynomial(2, 0.0, false));
  EXPECT_EQ(clamped.trainingSlipMin(), *lo);
  EXPECT_EQ(clamped.trainingSlipMax(), *hi);
  // Far outside the box the quadratic falls below every training slip (−0.04 b²) …
  const std::vector<double> low = {0.0, 30.0};
  EXPECT_LT(free.predict(low), *lo);
  EXPECT_EQ(clamped.predict(low), *lo);
  // … and rises above them for large a (+0.05 a²).
  const std::vector<double> high = {40.0, 0.0};
  EXPECT_GT(free.predict(high), *hi);
  EXPECT_EQ(clamped.predict(high), *hi);
  // Inside, the clamp changes nothing.
  const std::vector<double> inside = {0.5, 1.5};
  EXPECT_EQ(clamped.predict(inside), free.predict(inside));
}

TEST(SlipModel, PredictColumnsIsBitIdenticalToPredict) {
  const std::vector<std::pair<double, double>> box3 = {{-1.0, 2.0}, {0.0, 3.0}, {5.0, 6.0}};
  const auto truth = [](std::span<const double> x) {
    return 0.1 + 0.05 * x[0] * x[1] + std::max(0.0, x[2] - 5.5);
  };
  const SlipDataset data = makeDataset(1500, {"a", "b", "c"}, box3, truth, 0.01);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> wide(-3.0, 8.0);
  const std::size_t n = 997;
  std::vector<std::vector<double>> columns(3, std::vector<double>(n));
  for (std::size_t c = 0; c < n; ++c) {
    for (auto& column : columns)
      column[c] = wide(rng);
  }
  columns[1][10] = kNaN;
  columns[2][20] = kInf;
  const std::vector<std::span<const double>> spans(columns.begin(), columns.end());
  for (const SlipModelOptions& o : {hinge(6, 0.01, false, true), hinge(4, 0.001, true, false),
                                    polynomial(3, 0.01, true), polynomial(2, 0.0, false)}) {
    const SlipModel m = SlipModel::fit(data, o);
    std::vector<double> out(n);
    m.predictColumns(spans, out);
    for (std::size_t c = 0; c < n; ++c) {
      const double single =
          m.predict(std::vector<double>{columns[0][c], columns[1][c], columns[2][c]});
      ASSERT_EQ(std::bit_cast<std::uint64_t>(out[c]), std::bit_cast<std::uint64_t>(single))
          << describe(o) << " cell " << c;
    }
    EXPECT_TRUE(std::isnan(out[10]));
    EXPECT_TRUE(std::isnan(out[20]));
    // Wrong shapes are refused.
    std::vector<double> short_out(n - 1);
    EXPECT_THROW(m.predictColumns(spans, short_out), std::invalid_argument);
    const std::vector<std::span<const double>> two(spans.begin(), spans.begin() + 2);
    EXPECT_THROW(m.predictColumns(two, out), std::invalid_argument);
  }
}

// The shipped model (16 inputs, hinges of 3..7 knots) over columns of every
// length up to 41, so that any grouping of cells into vectors has a partial
// group; values at the knots, at the means, signed zeros, denormals, huge
// values whose z overflows, NaN and infinities.
TEST(SlipModel, PredictColumnsOfTheShippedModelIsBitIdenticalToPredict) {
  const SlipModel m =
      loadSlipModel(std::filesystem::path(FOOTHOLD_SOURCE_DIR) / "models" / "learned.json");
  const std::size_t d = m.inputNames().size();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.5);
  const auto value = [&](std::size_t i) {
    const double mean = m.inputMeans()[i], scale = m.inputScales()[i];
    const std::span<const double> knots = m.knots(i);
    const double u = unit(rng);
    if (u < 0.15 && !knots.empty()) {
      return mean + knots[static_cast<std::size_t>(unit(rng) * knots.size())] * scale;
    }
    if (u < 0.2) return mean;
    if (u < 0.25) return unit(rng) < 0.5 ? 0.0 : -0.0;
    if (u < 0.27) return 4.9e-324;
    if (u < 0.29) return unit(rng) < 0.5 ? 1e308 : -1e308;
    if (u < 0.30) return kNaN;
    if (u < 0.31) return unit(rng) < 0.5 ? kInf : -kInf;
    return mean + normal(rng) * scale;
  };
  for (std::size_t n = 1; n <= 41; ++n) {
    std::vector<std::vector<double>> columns(d, std::vector<double>(n));
    for (std::size_t c = 0; c < n; ++c) {
      // Most cells have every input finite, as on a map.
      const bool clean = unit(rng) < 0.6;
      for (std::size_t i = 0; i < d; ++i) {
        columns[i][c] = clean ? m.inputMeans()[i] + normal(rng) * m.inputScales()[i] : value(i);
      }
    }
    const std::vector<std::span<const double>> spans(columns.begin(), columns.end());
    std::vector<double> out(n);
    m.predictColumns(spans, out);
    std::vector<double> x(d);
    for (std::size_t c = 0; c < n; ++c) {
      for (std::size_t i = 0; i < d; ++i)
        x[i] = columns[i][c];
      const double single = m.predict(x);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(out[c]), std::bit_cast<std::uint64_t>(single))
          << n << " cells, cell " << c << ": " << out[c] << " vs " << single;
    }
  }
}

// An additive hinge model is evaluated as a sum of tabulated pieces a + b·x;
// that is the documented basis, 1, z_i and max(0, z_i − t_ik) with
// z_i = (x_i − mean_i) / scale_i, times the coefficients: compared here with
// that sum written out, for a fitted model and the shipped one, over values
// spread across and beyond every knot, at the knots and at the means.
TEST(SlipModel, AnAdditiveHingeModelPredictsItsBasisTimesItsCoefficients) {
  const std::vector<std::pair<double, double>> box3 = {{-1.0, 2.0}, {0.0, 3.0}, {5.0, 6.0}};
  const auto truth = [](std::span<const double> x) {
    return 0.1 + 0.05 * x[0] + std::max(0.0, x[2] - 5.5) - 0.2 * std::max(0.0, 1.0 - x[1]);
  };
  const SlipDataset data = makeDataset(1500, {"a", "b", "c"}, box3, truth, 0.01);
  const SlipModel fitted = SlipModel::fit(data, hinge(6, 0.001));
  const SlipModel shipped =
      loadSlipModel(std::filesystem::path(FOOTHOLD_SOURCE_DIR) / "models" / "learned.json");
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 2.0);
  for (const SlipModel* m : {&fitted, &shipped}) {
    const std::size_t d = m->inputNames().size();
    const std::span<const double> c = m->coefficients();
    std::vector<double> x(d);
    for (int trial = 0; trial < 2000; ++trial) {
      for (std::size_t i = 0; i < d; ++i) {
        const std::span<const double> knots = m->knots(i);
        const double u = unit(rng);
        const double z = u < 0.1 && !knots.empty()
                             ? knots[static_cast<std::size_t>(unit(rng) * knots.size())]
                             : (u < 0.15 ? 0.0 : normal(rng));
        x[i] = m->inputMeans()[i] + z * m->inputScales()[i];
      }
      double sum = c[0], magnitude = std::abs(c[0]);
      std::size_t t = 1;
      for (std::size_t i = 0; i < d; ++i) {
        const double z = (x[i] - m->inputMeans()[i]) / m->inputScales()[i];
        sum += c[t] * z;
        magnitude += std::abs(c[t++] * z);
        for (const double knot : m->knots(i)) {
          const double term = c[t++] * std::max(0.0, z - knot);
          sum += term;
          magnitude += std::abs(term);
        }
      }
      ASSERT_EQ(t, c.size());
      const double expected =
          m->options().clamp ? std::clamp(sum, m->trainingSlipMin(), m->trainingSlipMax()) : sum;
      // Both sums round differently: a few ulps of the terms' magnitude.
      ASSERT_NEAR(m->predict(x), expected, 1e-14 * (1.0 + magnitude)) << "trial " << trial;
    }
  }
}

TEST(SlipModel, AConstantInputDoesNotBreakTheFit) {
  const std::vector<std::pair<double, double>> box = {{-1.0, 2.0}, {5.0, 5.0}};
  const auto truth = [](std::span<const double> x) { return 0.3 + 0.1 * x[0] * x[0]; };
  const SlipDataset data = makeDataset(500, {"a", "flat"}, box, truth, 0.0);
  // The same rows without the constant column.
  SlipDataset alone = data;
  alone.input_names = {"a"};
  alone.inputs.clear();
  for (std::size_t r = 0; r < data.rows(); ++r)
    alone.inputs.push_back(data.row(r)[0]);
  for (const SlipModelOptions& o :
       {polynomial(2, 0.0), polynomial(2, 0.01), hinge(6, 0.0), hinge(6, 0.01, true)}) {
    const SlipModel m = SlipModel::fit(data, o);
    EXPECT_EQ(m.inputMeans()[1], 5.0) << describe(o);
    EXPECT_EQ(m.inputScales()[1], 1.0) << describe(o);
    EXPECT_TRUE(m.knots(1).empty()) << describe(o);
    const SlipModel reference = SlipModel::fit(alone, o);
    for (const double a : {-1.0, 0.0, 0.7, 2.0}) {
      const double p = m.predict(std::vector<double>{a, 5.0});
      ASSERT_TRUE(std::isfinite(p)) << describe(o);
      EXPECT_NEAR(p, reference.predict(std::vector<double>{a}), 1e-12) << describe(o);
      // The constant input's terms have coefficient 0: its value does not matter.
      EXPECT_EQ(m.predict(std::vector<double>{a, 7.0}), p) << describe(o);
    }
  }
}

TEST(SlipModel, TooFewSamplesIsAClearError) {
  const SlipDataset data = makeDataset(6, {"a", "b"}, kBox2, quadratic, 0.01);
  EXPECT_EQ(errorOf([&] { (void)SlipModel::fit(data, polynomial(2, 0.01)); }),
            "too few samples for polynomial degree 2, lambda 0.01: need at least 7, have 6");
  EXPECT_NO_THROW((void)SlipModel::fit(data, polynomial(1, 0.01)));
  const SlipDataset seven = makeDataset(7, {"a", "b"}, kBox2, quadratic, 0.01);
  EXPECT_NO_THROW((void)SlipModel::fit(seven, polynomial(2, 0.01)));
  EXPECT_NE(errorOf([&] { (void)SlipModel::fit(seven, hinge(2, 0.01, true)); })
                .find("too few samples for hinge, 2 knots with interactions, lambda 0.01: need at "
                      "least 9, have 7"),
            std::string::npos);
}

TEST(SlipModel, ASingularProblemWithoutPenaltyIsAnError) {
  // b = 2a: the inputs are collinear, so without a penalty the coefficients are not determined.
  SlipDataset data;
  data.input_names = {"a", "b"};
  for (int r = 0; r < 50; ++r) {
    data.inputs.push_back(0.1 * r);
    data.inputs.push_back(0.2 * r);
    data.slip.push_back(0.01 * r);
    data.source_rows.push_back(static_cast<std::size_t>(r));
  }
  EXPECT_NE(errorOf([&] { (void)SlipModel::fit(data, polynomial(1, 0.0)); }).find("singular"),
            std::string::npos);
  EXPECT_NO_THROW((void)SlipModel::fit(data, polynomial(1, 1e-3)));
}

TEST(SlipModel, RejectsBadOptionsAndData) {
  const SlipDataset data = makeDataset(100, {"a", "b"}, kBox2, quadratic, 0.01);
  for (const SlipModelOptions& o :
       {polynomial(0, 0.1), polynomial(4, 0.1), hinge(0, 0.1), hinge(21, 0.1), hinge(4, -1.0),
        hinge(4, kNaN), polynomial(2, kInf)}) {
    EXPECT_THROW(o.validate(), InputError) << describe(o);
    EXPECT_THROW((void)SlipModel::fit(data, o), InputError) << describe(o);
  }
  EXPECT_NE(errorOf([] { polynomial(4, 0.1).validate(); }).find("degree 4"), std::string::npos);
  EXPECT_NE(errorOf([] { hinge(21, 0.1).validate(); }).find("knots 21"), std::string::npos);
  EXPECT_NE(errorOf([] { hinge(4, -1.0).validate(); }).find("ridge_lambda -1"), std::string::npos);
  // The field of the other basis is not checked.
  SlipModelOptions o = hinge(4, 0.1);
  o.degree = 9;
  EXPECT_NO_THROW(o.validate());

  SlipDataset bad = data;
  bad.inputs[3] = kNaN;
  EXPECT_THROW((void)SlipModel::fit(bad, hinge(4, 0.1)), InputError);
  bad = data;
  bad.inputs.pop_back();
  EXPECT_THROW((void)SlipModel::fit(bad, hinge(4, 0.1)), InputError);
  bad = data;
  bad.input_names = {"a", "a"};
  EXPECT_THROW((void)SlipModel::fit(bad, hinge(4, 0.1)), InputError);
  bad = data;
  bad.slip[5] = kInf;
  EXPECT_THROW((void)SlipModel::fit(bad, hinge(4, 0.1)), InputError);
  EXPECT_THROW((void)SlipModel::fit(SlipDataset{}, hinge(4, 0.1)), InputError);
}

TEST(SlipModel, DescribeNamesTheBasisAndLambda) {
  EXPECT_EQ(describe(hinge(6, 0.01)), "hinge, 6 knots, lambda 0.01");
  EXPECT_EQ(describe(hinge(4, 0.1, true)), "hinge, 4 knots with interactions, lambda 0.1");
  EXPECT_EQ(describe(polynomial(2, 0.001)), "polynomial degree 2, lambda 0.001");
  EXPECT_EQ(describe(polynomial(1, 0.0)), "polynomial degree 1, lambda 0");
  EXPECT_EQ(describe(polynomial(1, 1e-4)), "polynomial degree 1, lambda 0.0001");
  EXPECT_EQ(describe(polynomial(1, 1e-5)), "polynomial degree 1, lambda 1e-05");
  EXPECT_EQ(describe(hinge(8, 1.0)), "hinge, 8 knots, lambda 1");
}

// A sample set with K columns and descriptive columns.
SampleSet labelledSamples() {
  SampleSet set;
  set.label_names = {"trial", "height", "terrain"};
  const double nan = kNaN;
  set.samples = {{{0.01, 0.02, 3.0, 0.1}, 0.10},
                 {{0.02, 0.03, 3.1, 0.2}, 0.20},
                 {{0.03, 0.04, 3.0, 0.3}, 0.30},
                 {{0.04, 0.05, nan, 0.4}, 0.40},
                 {{0.05, 0.06, 2.9, 0.5}, 0.50}};
  set.labels = {"0",    "0.01", "flat", "0",    "nan", "flat", "1",  "0.03",
                "step", "1",    "0.02", "step", "2",   "inf",  "pit"};
  return set;
}

TEST(SlipDataset, TakesKColumnsAndDescriptiveColumns) {
  const SampleSet set = labelledSamples();
  const SlipDataset d = slipDatasetFromSamples(set, {"K2", "height"});
  EXPECT_EQ(d.input_names, (std::vector<std::string>{"K2", "height"}));
  EXPECT_EQ(d.dims(), 2U);
  ASSERT_EQ(d.rows(), 3U);
  EXPECT_EQ(d.dropped_non_finite, 2U);  // height nan and inf
  EXPECT_EQ(d.source_rows, (std::vector<std::size_t>{0, 2, 3}));
  EXPECT_EQ(d.inputs, (std::vector<double>{0.02, 0.01, 0.04, 0.03, 0.05, 0.02}));
  EXPECT_EQ(d.slip, (std::vector<double>{0.10, 0.30, 0.40}));
  EXPECT_EQ(d.row(1)[1], 0.03);

  // A NaN coefficient drops the row as well.
  const SlipDataset k = slipDatasetFromSamples(set, {"K3", "K1", "trial"});
  EXPECT_EQ(k.source_rows, (std::vector<std::size_t>{0, 1, 2, 4}));
  EXPECT_EQ(k.dropped_non_finite, 1U);
  EXPECT_EQ(k.inputs,
            (std::vector<double>{3.0, 0.01, 0.0, 3.1, 0.02, 0.0, 3.0, 0.03, 1.0, 2.9, 0.05, 2.0}));
}

TEST(SlipDataset, BadColumnsAreClearErrors) {
  const SampleSet set = labelledSamples();
  const std::string missing = errorOf([&] { (void)slipDatasetFromSamples(set, {"K1", "slope"}); });
  EXPECT_NE(missing.find("'slope'"), std::string::npos) << missing;
  EXPECT_NE(missing.find("K1, K2, K3, K4, trial, height, terrain"), std::string::npos) << missing;
  const std::string text = errorOf([&] { (void)slipDatasetFromSamples(set, {"terrain"}); });
  EXPECT_NE(text.find("sample row 0"), std::string::npos) << text;
  EXPECT_NE(text.find("'terrain'"), std::string::npos) << text;
  EXPECT_NE(text.find("'flat' is not a number"), std::string::npos) << text;
  EXPECT_THROW((void)slipDatasetFromSamples(set, {}), InputError);
  EXPECT_NE(errorOf([&] {
              (void)slipDatasetFromSamples(set, {"K1", "trial", "K1"});
            }).find("'K1' is listed twice"),
            std::string::npos);
  // No row with every input finite.
  SampleSet all_nan = set;
  for (std::size_t s = 0; s < all_nan.size(); ++s)
    all_nan.labels[s * 3 + 1] = "nan";
  EXPECT_NE(
      errorOf([&] { (void)slipDatasetFromSamples(all_nan, {"height"}); }).find("none of the 5"),
      std::string::npos);
  SampleSet bad_slip = set;
  bad_slip.samples[2].slip = kNaN;
  EXPECT_THROW((void)slipDatasetFromSamples(bad_slip, {"K1"}), InputError);
}

// --- The file ---------------------------------------------------------------------------------

class SlipModelFile : public ::testing::Test {
 protected:
  static SlipModel validatedModel(const SlipModelOptions& o) {
    const std::vector<std::pair<double, double>> box3 = {{-1.0, 2.0}, {0.0, 3.0}, {5.0, 6.0}};
    const auto truth = [](std::span<const double> x) {
      return 0.1 + 0.05 * x[0] * x[1] + std::max(0.0, x[2] - 5.5);
    };
    SlipModelValidation v;
    v.folds = 5;
    v.group_by = "trial";
    v.seed = 18446744073709551615ULL;
    v.quality.n = 800;
    v.quality.rmse = 0.0123456789;
    v.quality.r2 = 0.87654321;
    v.quality.spearman = kNaN;
    v.candidates = 25;
    SlipModelProvenance p;
    p.command = "foothold train --out \"m.json\" --basis hinge\tünïcode";
    p.data_digest = "fnv1a64:0123456789abcdef";
    p.samples = 800;
    p.groups = 40;
    return SlipModel::fit(makeDataset(800, {"K1", "drop_r30mm", "k2_5x5"}, box3, truth, 0.01), o)
        .withValidation(v)
        .withProvenance(p);
  }

  static void expectSamePredictions(const SlipModel& a, const SlipModel& b) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> wide(-3.0, 8.0);
    for (int i = 0; i < 2000; ++i) {
      const std::vector<double> x = {wide(rng), wide(rng), wide(rng)};
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a.predict(x)),
                std::bit_cast<std::uint64_t>(b.predict(x)));
    }
  }

  // The error of loading `text`, which must be an InputError naming the source.
  static std::string loadError(const std::string& text) {
    const std::string message = errorOf([&] { (void)SlipModel::fromJson(text, "model.json"); });
    EXPECT_EQ(message.rfind("model.json: ", 0), 0U) << message;
    return message;
  }

  static std::string edited(const std::string& text,
                            const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json doc = nlohmann::json::parse(text);
    edit(doc);
    return doc.dump(2);
  }

  ScratchDirectory scratch_;
};

TEST_F(SlipModelFile, RoundTripPredictsBitIdenticallyAndKeepsTheRecords) {
  for (const SlipModelOptions& o : {hinge(6, 0.01, false, true), hinge(4, 1e-4, true, false),
                                    polynomial(2, 0.001, true), polynomial(3, 0.0, false)}) {
    const SlipModel m = validatedModel(o);
    const std::string text = m.toJson();
    const SlipModel loaded = SlipModel::fromJson(text, "m.json");
    expectSamePredictions(m, loaded);
    EXPECT_EQ(loaded.toJson(), text) << describe(o);
    EXPECT_EQ(loaded.inputNames(), m.inputNames());
    EXPECT_EQ(loaded.basisSize(), m.basisSize());
    EXPECT_EQ(describe(loaded.options()), describe(o));
    EXPECT_EQ(loaded.options().clamp, o.clamp);
    EXPECT_EQ(loaded.options().interactions, o.basis == SlipBasisKind::kHinge && o.interactions);
    EXPECT_EQ(loaded.trainingSlipMin(), m.trainingSlipMin());
    EXPECT_EQ(loaded.trainingSlipMax(), m.trainingSlipMax());
    EXPECT_EQ(loaded.provenance().command, m.provenance().command);
    EXPECT_EQ(loaded.provenance().data_digest, m.provenance().data_digest);
    EXPECT_EQ(loaded.provenance().samples, 800U);
    EXPECT_EQ(loaded.provenance().groups, 40U);
    ASSERT_TRUE(loaded.validation().has_value());
    const SlipModelValidation& v = *loaded.validation();
    EXPECT_EQ(v.folds, 5);
    EXPECT_EQ(v.group_by, "trial");
    EXPECT_EQ(v.seed, 18446744073709551615ULL);
    EXPECT_EQ(v.quality.n, 800U);
    EXPECT_EQ(v.quality.rmse, 0.0123456789);
    EXPECT_EQ(v.quality.r2, 0.87654321);
    EXPECT_TRUE(std::isnan(v.quality.spearman));
    EXPECT_EQ(v.candidates, 25U);
  }
}

TEST_F(SlipModelFile, SavesAtomicallyLoadsAndNamesItsKind) {
  const SlipModel m = validatedModel(hinge(4, 0.01));
  const auto path = scratch_ / "model.json";
  saveSlipModel(m, path);
  EXPECT_EQ(modelFileKind(path), "foothold.slip_model");
  EXPECT_EQ(modelFileKind(path), kSlipModelKind);
  const SlipModel loaded = loadSlipModel(path);
  expectSamePredictions(m, loaded);
  // Without records.
  SlipModel bare =
      SlipModel::fit(makeDataset(100, {"a"}, {{0.0, 1.0}}, kinked, 0.01), hinge(3, 0.1));
  const SlipModel bare_loaded = SlipModel::fromJson(bare.toJson(), "bare.json");
  EXPECT_FALSE(bare_loaded.validation().has_value());
  EXPECT_EQ(bare_loaded.provenance().command, "");

  testing::writeText(scratch_ / "surface.json", R"({"kind": "foothold.decision_surface"})");
  EXPECT_EQ(modelFileKind(scratch_ / "surface.json"), "foothold.decision_surface");
  testing::writeText(scratch_ / "broken.json", "{\"kind\": ");
  testing::writeText(scratch_ / "kindless.json", R"({"format_version": 1})");
  testing::writeText(scratch_ / "number.json", R"({"kind": 3})");
  for (const std::string name : {"broken.json", "kindless.json", "number.json", "absent.json"}) {
    const std::string message = errorOf([&] { (void)modelFileKind(scratch_ / name); });
    EXPECT_NE(message.find(name), std::string::npos) << message;
  }
  EXPECT_NE(errorOf([&] { (void)loadSlipModel(scratch_ / "absent.json"); }).find("absent.json"),
            std::string::npos);
  EXPECT_THROW((void)SlipModel{}.toJson(), InputError);
}

SlipModelOptions boostedTrees(int trees, int depth, bool clamp = true) {
  SlipModelOptions o;
  o.basis = SlipBasisKind::kBoostedTrees;
  o.trees.trees = trees;
  o.trees.max_depth = depth;
  o.clamp = clamp;
  return o;
}

TEST(SlipModel, BoostedTreesFitAnInteractionThatHingesCannot) {
  // Slip grows with the product of the inputs. An additive hinge basis
  // misses (a − ½)(b − ½), whose rms is 1/12 on the unit square; trees of
  // two levels split it out.
  const std::vector<std::pair<double, double>> box = {{0.0, 1.0}, {0.0, 1.0}};
  const auto corner = [](std::span<const double> x) { return 0.1 + x[0] * x[1]; };
  const SlipDataset data = makeDataset(4000, {"a", "b"}, box, corner, 0.01);
  SlipModelOptions o = boostedTrees(200, 2);
  o.trees.column_sample = 1.0;  // 0.8 of two inputs would give each tree one
  const SlipModel trees = SlipModel::fit(data, o);
  const SlipModel additive = SlipModel::fit(data, hinge(8, 1e-6));
  EXPECT_EQ(trees.coefficients().size(), 0U);
  ASSERT_NE(trees.trees(), nullptr);
  EXPECT_EQ(trees.basisSize(), trees.trees()->leafCount());
  EXPECT_LT(errorOnGrid(trees, box, corner).rmse, 0.04);
  EXPECT_GT(errorOnGrid(additive, box, corner).rmse, 0.07);
  EXPECT_EQ(describe(trees.options()), "boosted trees, 200 of depth 2, learning rate 0.05");
}

TEST(SlipModel, BoostedTreesPredictNaNClampAndPredictColumnsAsPredict) {
  const SlipDataset data = makeDataset(1500, {"a", "b"}, kBox2, quadratic, 0.02);
  const SlipModel m = SlipModel::fit(data, boostedTrees(100, 3));
  EXPECT_TRUE(std::isnan(m.predict(std::vector<double>{kNaN, 1.0})));
  EXPECT_TRUE(std::isnan(m.predict(std::vector<double>{1.0})));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> wide(-20.0, 20.0);
  std::vector<double> a(300), b(300), out(300);
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] = wide(rng);
    b[i] = wide(rng);
  }
  a[5] = kNaN;  // an unknown cell, in the first chunk of cells
  b[200] = kInf;
  const std::vector<std::span<const double>> columns = {a, b};
  m.predictColumns(columns, out);
  EXPECT_TRUE(std::isnan(out[5]));
  EXPECT_TRUE(std::isnan(out[200]));
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double p = m.predict(std::vector<double>{a[i], b[i]});
    if (std::isnan(p)) continue;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(p), std::bit_cast<std::uint64_t>(out[i]));
    EXPECT_GE(p, m.trainingSlipMin());
    EXPECT_LE(p, m.trainingSlipMax());
  }
}

TEST_F(SlipModelFile, BoostedTreesRoundTripBitForBitInFormatVersionTwo) {
  const SlipModel m = validatedModel(boostedTrees(40, 3));
  const std::string text = m.toJson();
  const nlohmann::json doc = nlohmann::json::parse(text);
  EXPECT_EQ(doc["format_version"], 2);
  EXPECT_EQ(doc["basis"]["kind"], "boosted_trees");
  EXPECT_EQ(doc["basis"]["forest"].size(), 40U);
  EXPECT_TRUE(doc["coefficients"].empty());
  const SlipModel loaded = SlipModel::fromJson(text, "trees.json");
  expectSamePredictions(m, loaded);
  EXPECT_EQ(loaded.toJson(), text);
  EXPECT_EQ(loaded.options().trees.max_depth, 3);
  EXPECT_EQ(loaded.basisSize(), m.basisSize());
  // A ridge model keeps the layout, and the version, of version 1.
  EXPECT_EQ(nlohmann::json::parse(validatedModel(hinge(4, 0.01)).toJson())["format_version"], 1);
}

TEST_F(SlipModelFile, DefectsOfTheTreesAreClearErrors) {
  const std::string text = validatedModel(boostedTrees(5, 2)).toJson();
  const auto error = [&](const std::function<void(nlohmann::json&)>& edit) {
    return loadError(edited(text, edit));
  };
  EXPECT_NE(error([](nlohmann::json& d) {
              d["format_version"] = 1;
            }).find("\"boosted_trees\" needs format_version 2"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& d) {
              d["basis"]["forest"][0]["left"][0] = 0;
            }).find("key 'basis.forest': boosted trees: tree 0, node 0: child 0"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& d) {
              d["basis"]["forest"][1]["feature"][0] = 3;
            }).find("feature 3 is not an input"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& d) {
              d["basis"]["forest"][0]["feature"][0] = -2;
            }).find("outside -1.."),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& d) {
              d["basis"]["forest"][0]["value"][0] = 1e300;
            }).find("is beyond a float"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& d) {
              d["basis"]["forest"][0]["right"].erase(0);
            }).find("'basis.forest[0].right' must have"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& d) {
              d["basis"]["forest"].erase(0);
            }).find("'basis.forest' must have 5 entries"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& d) {
              d["basis"]["learning_rate"] = 2;
            }).find("learning_rate 2 must be in (0, 1]"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& d) {
              d["basis"].erase("base_score");
            }).find("missing key 'basis.base_score'"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& d) {
              d["basis"]["forest"][0]["left"][0] = 1.5;
            }).find("must be an integer"),
            std::string::npos);
  const std::size_t last = text.rfind('}');
  for (std::size_t length = 0; length < last; length += 7)
    (void)loadError(text.substr(0, length));
}

TEST_F(SlipModelFile, TheSelectionRecordRoundTripsAndIsChecked) {
  SlipModelSelection selection;
  selection.k = 4.0;
  selection.candidates = {1.0, 4.0, 16.0};
  selection.scores = {0.07, 0.06, 0.08};
  selection.walks = 50;
  selection.seed = 18446744073709551615ULL;
  const SlipModel m = validatedModel(hinge(4, 0.01)).withSelection(selection);
  const std::string text = m.toJson();
  const SlipModel loaded = SlipModel::fromJson(text, "model.json");
  ASSERT_TRUE(loaded.selection().has_value());
  EXPECT_EQ(loaded.selection()->k, 4.0);
  EXPECT_EQ(loaded.selection()->scores, selection.scores);
  EXPECT_EQ(loaded.selection()->seed, selection.seed);
  EXPECT_EQ(loaded.toJson(), text);
  // A file without the record (every file before it) has none.
  EXPECT_FALSE(SlipModel::fromJson(validatedModel(hinge(4, 0.01)).toJson(), "m.json")
                   .selection()
                   .has_value());
  const auto error = [&](const std::function<void(nlohmann::json&)>& edit) {
    return loadError(edited(text, edit));
  };
  EXPECT_NE(error([](nlohmann::json& d) {
              d["selection"]["k"] = 3.0;
            }).find("key 'selection': slip model selection record: k = 3 is not one of"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& d) {
              d["selection"]["scores"].erase(0);
            }).find("'selection.scores' must have 3 entries"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& d) { d["selection"]["walks"] = 0; }).find("selection.walks"),
            std::string::npos);
  EXPECT_NE(error([](nlohmann::json& d) {
              d["selection"]["method"] = "guessed";
            }).find("must be \"walked\""),
            std::string::npos);
  selection.k = -1.0;
  EXPECT_THROW((void)m.withSelection(selection), InputError);
}

TEST_F(SlipModelFile, EveryTruncationIsAnError) {
  const std::string text = validatedModel(hinge(4, 0.01, true)).toJson();
  const std::size_t last = text.rfind('}');
  ASSERT_NE(last, std::string::npos);
  for (std::size_t length = 0; length < last; ++length) {
    (void)loadError(text.substr(0, length));
  }
}

TEST_F(SlipModelFile, NumbersOutOfRangeAreErrors) {
  const std::string text = validatedModel(polynomial(2, 0.01)).toJson();
  const std::size_t at = text.find('[', text.find("\"coefficients\"")) + 1;
  const std::size_t start = text.find_first_not_of(" \n", at);
  const std::size_t end = text.find_first_of(",\n]", start);
  for (const std::string number : {"1e309", "-1e309", "1e400000"}) {
    std::string bad = text;
    bad.replace(start, end - start, number);
    (void)loadError(bad);
  }
  // A huge integer where a count belongs.
  std::string bad = text;
  const std::size_t samples = bad.find("\"samples\": ") + 11;
  bad.insert(samples, "99999999999999999999999");
  (void)loadError(bad);
}

TEST_F(SlipModelFile, WrongKindAndNewerVersionAreClearErrors) {
  const std::string text = validatedModel(hinge(4, 0.01)).toJson();
  std::string surface = text;
  surface.replace(surface.find("foothold.slip_model"), 19, "foothold.decision_surface");
  EXPECT_NE(loadError(surface).find("not a slip model"), std::string::npos);
  const std::string newer = edited(text, [](nlohmann::json& d) {
    d["format_version"] = kSlipModelFormatVersion + 1;
    d.erase("coefficients");  // a newer file may have any layout
  });
  EXPECT_NE(loadError(newer).find("format_version 3 was written by a newer foothold"),
            std::string::npos);
  EXPECT_NE(loadError(edited(text, [](nlohmann::json& d) { d["format_version"] = 0; }))
                .find("format_version"),
            std::string::npos);
  EXPECT_NE(loadError(edited(text, [](nlohmann::json& d) { d["kind"] = 7; })).find("'kind'"),
            std::string::npos);
  EXPECT_NE(loadError("[1, 2]").find("not a JSON object"), std::string::npos);
  EXPECT_NE(loadError("").find("not valid JSON"), std::string::npos);
}

TEST_F(SlipModelFile, EveryMissingKeyIsNamed) {
  const std::string text = validatedModel(hinge(4, 0.01)).toJson();
  const nlohmann::json doc = nlohmann::json::parse(text);
  std::vector<std::string> keys;
  for (const auto& [key, value] : doc.items()) {
    if (key == "description") continue;  // informative only
    keys.push_back(key);
    if (value.is_object()) {
      for (const auto& [inner, unused] : value.items())
        keys.push_back(key + "." + inner);
    }
  }
  ASSERT_GT(keys.size(), 20U);
  for (const std::string& key : keys) {
    const std::string bad = edited(text, [&](nlohmann::json& d) {
      const std::size_t dot = key.find('.');
      if (dot == std::string::npos) {
        d.erase(key);
      } else {
        d[key.substr(0, dot)].erase(key.substr(dot + 1));
      }
    });
    EXPECT_NE(loadError(bad).find("missing key '" + key + "'"), std::string::npos) << key;
  }
  // The polynomial's own key.
  const std::string poly = validatedModel(polynomial(2, 0.01)).toJson();
  EXPECT_NE(loadError(edited(poly, [](nlohmann::json& d) { d["basis"].erase("degree"); }))
                .find("missing key 'basis.degree'"),
            std::string::npos);
}

TEST_F(SlipModelFile, MistypedAndInconsistentContentIsNamed) {
  const std::string text = validatedModel(hinge(4, 0.01, true, true)).toJson();
  struct Case {
    std::string key;
    std::function<void(nlohmann::json&)> edit;
  };
  const std::vector<Case> cases = {
      {"inputs", [](nlohmann::json& d) { d["inputs"] = "K1"; }},
      {"inputs", [](nlohmann::json& d) { d["inputs"] = nlohmann::json::array(); }},
      {"inputs[1]", [](nlohmann::json& d) { d["inputs"][1] = 3; }},
      {"inputs[2]", [](nlohmann::json& d) { d["inputs"][2] = "K1"; }},
      {"basis.kind", [](nlohmann::json& d) { d["basis"]["kind"] = "spline"; }},
      {"basis.knots", [](nlohmann::json& d) { d["basis"]["knots"] = 2.5; }},
      {"basis.knots", [](nlohmann::json& d) { d["basis"]["knots"] = 21; }},
      {"basis.knot_values[0]", [](nlohmann::json& d) { d["basis"]["knots"] = 2; }},  // 4 listed
      {"basis.interactions", [](nlohmann::json& d) { d["basis"]["interactions"] = 1; }},
      {"basis.knot_values", [](nlohmann::json& d) { d["basis"]["knot_values"].erase(0); }},
      {"basis.knot_values[0]",
       [](nlohmann::json& d) {
         auto& k = d["basis"]["knot_values"][0];
         std::swap(k[0], k[1]);
       }},
      {"basis.knot_values[1][0]", [](nlohmann::json& d) { d["basis"]["knot_values"][1][0] = "x"; }},
      {"standardisation.mean", [](nlohmann::json& d) { d["standardisation"]["mean"].erase(0); }},
      {"standardisation.scale[1]",
       [](nlohmann::json& d) { d["standardisation"]["scale"][1] = 0.0; }},
      {"standardisation.scale[2]",
       [](nlohmann::json& d) { d["standardisation"]["scale"][2] = nullptr; }},
      {"ridge_lambda", [](nlohmann::json& d) { d["ridge_lambda"] = -0.5; }},
      {"ridge_lambda", [](nlohmann::json& d) { d["ridge_lambda"] = nullptr; }},
      {"coefficients", [](nlohmann::json& d) { d["coefficients"].erase(0); }},
      {"coefficients", [](nlohmann::json& d) { d["coefficients"].push_back(0.5); }},
      {"coefficients[3]", [](nlohmann::json& d) { d["coefficients"][3] = true; }},
      {"prediction_clamp", [](nlohmann::json& d) { d["prediction_clamp"]["min"] = -5.0; }},
      {"prediction_clamp", [](nlohmann::json& d) { d["prediction_clamp"] = 1; }},
      {"training.samples", [](nlohmann::json& d) { d["training"]["samples"] = -1; }},
      {"training.command", [](nlohmann::json& d) { d["training"]["command"] = 1; }},
      {"training.slip_max", [](nlohmann::json& d) { d["training"]["slip_max"] = -1.0; }},
      {"validation", [](nlohmann::json& d) { d["validation"] = "yes"; }},
      {"validation.method", [](nlohmann::json& d) { d["validation"]["method"] = "loo"; }},
      {"validation.folds", [](nlohmann::json& d) { d["validation"]["folds"] = 1; }},
      {"validation.group_by", [](nlohmann::json& d) { d["validation"]["group_by"] = ""; }},
      {"validation.seed", [](nlohmann::json& d) { d["validation"]["seed"] = -3; }},
      {"validation.n", [](nlohmann::json& d) { d["validation"]["n"] = 0; }},
      {"validation.rmse", [](nlohmann::json& d) { d["validation"]["rmse"] = nullptr; }},
      {"validation", [](nlohmann::json& d) { d["validation"]["r2"] = 1.5; }},
      {"validation", [](nlohmann::json& d) { d["validation"]["spearman"] = -1.01; }},
      {"validation", [](nlohmann::json& d) { d["validation"]["rmse"] = -0.1; }},
      {"validation.candidates", [](nlohmann::json& d) { d["validation"]["candidates"] = 0; }},
  };
  for (const Case& c : cases) {
    const std::string message = loadError(edited(text, c.edit));
    EXPECT_NE(message.find("key '" + c.key + "'"), std::string::npos) << c.key << ": " << message;
  }
  // Nulls where they are allowed.
  const SlipModel loaded = SlipModel::fromJson(edited(text,
                                                      [](nlohmann::json& d) {
                                                        d["validation"]["group_by"] = nullptr;
                                                        d["validation"]["r2"] = nullptr;
                                                        d["prediction_clamp"] = nullptr;
                                                      }),
                                               "ok.json");
  EXPECT_EQ(loaded.validation()->group_by, "");
  EXPECT_TRUE(std::isnan(loaded.validation()->quality.r2));
  EXPECT_FALSE(loaded.options().clamp);
}

TEST(SlipModelValidation, ARecordOutOfRangeIsRefused) {
  const SlipModel m =
      SlipModel::fit(makeDataset(100, {"a"}, {{0.0, 1.0}}, kinked, 0.01), hinge(3, 0.1));
  SlipModelValidation v;
  v.folds = 5;
  v.quality.n = 100;
  v.quality.rmse = 0.1;
  v.quality.r2 = 0.5;
  v.quality.spearman = 0.5;
  EXPECT_NO_THROW((void)m.withValidation(v));
  EXPECT_FALSE(m.validation().has_value());  // the model itself does not change
  for (const auto& edit : std::vector<std::function<void(SlipModelValidation&)>>{
           [](SlipModelValidation& r) { r.folds = 1; },
           [](SlipModelValidation& r) { r.quality.n = 0; },
           [](SlipModelValidation& r) { r.quality.rmse = kNaN; },
           [](SlipModelValidation& r) { r.quality.r2 = 1.1; },
           [](SlipModelValidation& r) { r.quality.spearman = 2.0; },
           [](SlipModelValidation& r) { r.candidates = 0; }}) {
    SlipModelValidation bad = v;
    edit(bad);
    EXPECT_THROW((void)m.withValidation(bad), InputError);
  }
}

}  // namespace
}  // namespace foothold
