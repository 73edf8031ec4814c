// The colour scales (app/viewer/color_map.h): the linear, log and quantile
// mappings exact on known inputs, equal values, user ranges that clamp,
// invalid ranges refused, and no NaN from any input.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "app/viewer/color_map.h"

using namespace voussoir::viewer;

namespace {
Eigen::VectorXd values(std::initializer_list<double> list) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(list.size()));
  Eigen::Index i = 0;
  for (double x : list) v[i++] = x;
  return v;
}
}  // namespace

TEST(ColorMap, LogScaleIsExactOnPowersOfTen) {
  const ColorMapping m = make_color_mapping(values({1, 10, 100, 1000}), ColorScale::Log);
  EXPECT_EQ(m.lo, 1);
  EXPECT_EQ(m.hi, 1000);
  EXPECT_NEAR(m.normalise(1), 0.0, 1e-15);
  EXPECT_NEAR(m.normalise(10), 1.0 / 3, 1e-15);
  EXPECT_NEAR(m.normalise(100), 2.0 / 3, 1e-15);
  EXPECT_NEAR(m.normalise(1000), 1.0, 1e-15);
  EXPECT_NEAR(m.value_at(0.5), std::sqrt(1000.0), 1e-12);
  // On the log scale one large value does not squeeze the rest into the bottom
  // colour: on the linear scale 10 sits at 0.009, on the log scale at 1/3.
  EXPECT_LT(make_color_mapping(values({1, 10, 100, 1000}), ColorScale::Linear).normalise(10), 0.01);
}

TEST(ColorMap, LogScaleStartsAtTheSmallestPositiveValue) {
  const ColorMapping m = make_color_mapping(values({0, -2, 0.5, 2}), ColorScale::Log);
  EXPECT_EQ(m.lo, 0.5);
  EXPECT_EQ(m.normalise(0), 0.0);
  EXPECT_EQ(m.normalise(-2), 0.0);
  EXPECT_NEAR(m.normalise(1), 0.5, 1e-15);
  // No positive value at all: shown linear, and the legend says so.
  const ColorMapping flat = make_color_mapping(values({-1, 0}), ColorScale::Log);
  EXPECT_EQ(flat.scale, ColorScale::Linear);
  EXPECT_FALSE(flat.note.empty());
  EXPECT_DOUBLE_EQ(flat.normalise(-0.5), 0.5);
}

TEST(ColorMap, QuantileScaleIsTheRankWithTiesAtTheirMeanRank) {
  // 5 values, two tied at 2: ranks 0, (1+2)/2, 3, 4 over 4.
  const ColorMapping m = make_color_mapping(values({100, 2, 1, 2, 50}), ColorScale::Quantile);
  EXPECT_EQ(m.normalise(1), 0.0);
  EXPECT_EQ(m.normalise(2), 0.375);
  EXPECT_EQ(m.normalise(50), 0.75);
  EXPECT_EQ(m.normalise(100), 1.0);
  EXPECT_DOUBLE_EQ(m.normalise(75), 0.875);  // halfway between 50 and 100 in value, in rank too
  EXPECT_DOUBLE_EQ(m.value_at(0.75), 50);
  EXPECT_DOUBLE_EQ(m.value_at(0.875), 75);
  // Evenly spread colours whatever the values: 10 distinct values at k / 9.
  Eigen::VectorXd skewed(10);
  for (int k = 0; k < 10; ++k) skewed[k] = std::exp(3.0 * k);
  const ColorMapping q = make_color_mapping(skewed, ColorScale::Quantile);
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(q.normalise(skewed[k]), k / 9.0, 1e-15);
}

TEST(ColorMap, EqualValuesGiveOneColourAndTheLegendOneValue) {
  for (ColorScale scale : {ColorScale::Linear, ColorScale::Log, ColorScale::Quantile}) {
    const ColorMapping m = make_color_mapping(values({1.5, 1.5, 1.5}), scale);
    EXPECT_TRUE(m.single_value) << color_scale_name(scale);
    EXPECT_EQ(m.normalise(1.5), 0.5);
    EXPECT_EQ(m.value_at(0), 1.5);
    EXPECT_EQ(m.value_at(1), 1.5);
  }
  EXPECT_FALSE(make_color_mapping(values({1, 2}), ColorScale::Linear).single_value);
}

TEST(ColorMap, UserRangeClampsAndBadRangesAreRefused) {
  const std::array<double, 2> range{1, 3};
  const ColorMapping m = make_color_mapping(values({0, 2, 10}), ColorScale::Linear, range);
  EXPECT_EQ(m.normalise(0), 0.0);
  EXPECT_EQ(m.normalise(2), 0.5);
  EXPECT_EQ(m.normalise(10), 1.0);
  EXPECT_FALSE(m.single_value);
  const ColorMapping q = make_color_mapping(values({0, 2, 10}), ColorScale::Quantile, range);
  EXPECT_EQ(q.normalise(-5), 0.0);  // 0 and -5 clamp to 1, the lowest rank
  EXPECT_EQ(q.normalise(2), 0.5);
  EXPECT_EQ(q.normalise(99), 1.0);
  const ColorMapping l = make_color_mapping(values({0.1, 100}), ColorScale::Log, std::array<double, 2>{1, 100});
  EXPECT_EQ(l.normalise(0.1), 0.0);
  EXPECT_NEAR(l.normalise(10), 0.5, 1e-15);
  EXPECT_THROW(make_color_mapping(values({1}), ColorScale::Linear, std::array<double, 2>{2, 2}), std::invalid_argument);
  EXPECT_THROW(make_color_mapping(values({1}), ColorScale::Log, std::array<double, 2>{0, 2}), std::invalid_argument);
  EXPECT_EQ(parse_color_range("0.5,2"), (std::array<double, 2>{0.5, 2}));
  EXPECT_EQ(parse_color_range("-1e-3,4"), (std::array<double, 2>{-1e-3, 4}));
  for (const char* bad : {"", "1", "1,", ",2", "2,1", "1,1", "a,b", "1,2,3", "nan,1", "1,inf", "1 ,2x"})
    EXPECT_THROW(parse_color_range(bad), std::invalid_argument) << bad;
}

TEST(ColorMap, NoNaNFromAnyInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const Eigen::VectorXd inputs[] = {values({}), values({nan, inf, -inf}), values({nan, 1, 2, inf}), values({0}),
                                    values({-3, 0, 1e-300, 1e300})};
  for (const Eigen::VectorXd& data : inputs)
    for (ColorScale scale : {ColorScale::Linear, ColorScale::Log, ColorScale::Quantile}) {
      const ColorMapping m = make_color_mapping(data, scale);
      for (double v : {nan, inf, -inf, 0.0, -1.0, 1.0, 1e300}) {
        const double t = m.normalise(v);
        EXPECT_TRUE(t >= 0 && t <= 1) << color_scale_name(scale) << " " << v;
        for (float c : mapped_color(m, v)) EXPECT_TRUE(std::isfinite(c));
      }
      for (double t : {nan, -1.0, 0.0, 0.5, 1.0, 2.0}) EXPECT_FALSE(std::isnan(m.value_at(t)));
    }
}

TEST(ColorMap, NamesRoundTripAndLegendsSayTheUnits) {
  for (ColorScale scale : {ColorScale::Linear, ColorScale::Log, ColorScale::Quantile})
    EXPECT_EQ(color_scale_named(color_scale_name(scale)), scale);
  for (ColorQuantity q : {ColorQuantity::ForceDensity, ColorQuantity::HorizontalForce, ColorQuantity::AxialForce}) {
    EXPECT_EQ(color_quantity_named(color_quantity_name(q)), q);
    EXPECT_NE(color_quantity_legend(q, ColorScale::Linear).find("(scene units)"), std::string::npos);
  }
  EXPECT_NE(color_quantity_legend(ColorQuantity::ForceDensity, ColorScale::Log).find("log scale"), std::string::npos);
  EXPECT_THROW(color_scale_named("exp"), std::invalid_argument);
}
