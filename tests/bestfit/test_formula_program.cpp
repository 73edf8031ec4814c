// The formula program (core/bestfit/formula_program.h): muparser's byte code
// over blocks of points must give the heights parser.Eval() gives, bit for
// bit, on every formula of the examples and on the operators and special
// values muparser treats in its own way.

#include "core/bestfit/formula_program.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/bestfit/height_target.h"

namespace voussoir {
namespace {

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Random points, a few on the axes (signed zeros), repeated, huge and not finite.
Eigen::MatrixXd test_points(Eigen::Index n) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> coordinate(-2.5, 2.5);
  Eigen::MatrixXd points(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) points.row(i) << coordinate(random), coordinate(random);
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double special[][2] = {{0.0, 0.0}, {-0.0, 0.0}, {0.0, -0.0}, {-1, 0.0}, {-1, -0.0}, {1e300, -1e300},
                               {inf, 1}, {1, -inf}, {nan, 0.5}, {5e-324, -5e-324}, {1, 1}, {1, 1}};
  for (size_t k = 0; k < std::size(special) && static_cast<Eigen::Index>(k) < n; ++k)
    points.row(static_cast<Eigen::Index>(k)) << special[k][0], special[k][1];
  return points;
}

// A parser of `formula` in x and y with the functions formula targets add (the std ones here), evaluated once.
void parse(mu::Parser& parser, double* x, double* y, const std::string& formula) {
  for (auto [name, variable] : {std::make_pair("x", x), std::make_pair("y", y)}) parser.DefineVar(name, variable);
  parser.DefineConst("pi", M_PI);
  double (*const atan2_of)(double, double) = [](double a, double b) { return std::atan2(a, b); };
  double (*const hypot_of)(double, double) = [](double a, double b) { return std::hypot(a, b); };
  parser.DefineFun("atan2", atan2_of);
  parser.DefineFun("hypot", hypot_of);
  parser.SetExpr(formula);
  parser.Eval();
}

// heights() (the program on two threads above 4,096 points) against height() (muparser's Eval), bit for bit.
void expect_same_bits(const std::string& formula, Eigen::Index n, bool program = true) {
  const auto target = make_formula_target(formula, "test");
  const Eigen::MatrixXd points = test_points(n);
  const Eigen::VectorXd heights = target->heights(points);
  ASSERT_EQ(heights.size(), n) << formula;
  double x = 0, y = 0;
  mu::Parser parser;
  parse(parser, &x, &y, formula);
  const bool compiled = FormulaProgram::compile(parser, &x, &y).has_value();
  int differ = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double expected = target->height(points(i, 0), points(i, 1));
    if (bits(heights[i]) != bits(expected) && !(std::isnan(heights[i]) && std::isnan(expected))) ++differ;
  }
  EXPECT_EQ(compiled, program) << formula;
  EXPECT_EQ(differ, 0) << formula << (compiled ? " (program)" : " (point by point)");
}

TEST(FormulaProgram, ExampleFormulasGiveMuparsersHeightsBitForBit) {
  for (const char* formula :
       {"0.25*(atan2(y,x) + 0.75*pi) + 0.35*(1 - ((hypot(x,y) - 0.45)/0.75)^2)",
        "0.35*x + 0.35*sin(pi*x/3)*(y/(1 - 0.2*sin(pi*x/3))) + 0.3*(1 - (1 - y/(1 - 0.2*sin(pi*x/3)))^2)",
        "0.35*x + 0.35*sin(pi*x/3)*y + 0.3*(1 - (1 - y)^2)", "0.6*(1 - y^2) + 0.3*x^2",
        "0.6*(1-x^2)*(1-y^2) + 0.12*(exp(-((x-0.45)^2+(y-0.45)^2)/0.03) + exp(-((x+0.45)^2+(y-0.45)^2)/0.03) + "
        "exp(-((x-0.45)^2+(y+0.45)^2)/0.03) + exp(-((x+0.45)^2+(y+0.45)^2)/0.03))",
        "0.8*(1 - (hypot(x,y)/(1 + 0.4*cos(3*atan2(y,x))))^2) + 0.3*(1 - cos(3*atan2(y,x)))*(hypot(x,y)/(1 + "
        "0.4*cos(3*atan2(y,x))))^2",
        "0.8*(1-(x/1.6)^2)*(1-y^2)*(1 - 0.75*exp(-((abs(x)-0.8)^2 + y^2)/0.06))",
        "0.9*(1 - (x/3)^2 - (y/1.6)^2) + 0.25*exp(-(hypot(x-1.3, y)-0.85)^2/0.08) + 0.25*exp(-(hypot(x+1.3, "
        "y)-0.85)^2/0.08)",
        "0.9*(1-(x/2.75)^2)*(1-(y/2)^2) + 0.12*sin(1.2*x)*cos(0.9*y)"})
    for (Eigen::Index n : {1000, 20000}) expect_same_bits(formula, n);
}

// Operators, powers of variables (muparser's x^2, x^3, x^4 byte codes), a*x + b,
// comparisons and logic as 0 / 1, unary minus, built-in functions, constants alone.
TEST(FormulaProgram, OperatorsAndSpecialValuesGiveMuparsersHeightsBitForBit) {
  for (const char* formula :
       {"x", "y", "2.5", "-x", "x^2 + y^3 - x^4", "3*x + 0.1", "-(0*x)", "x*0 + y*(-0)", "x/y", "(x - y)^0.5",
        "(-x)^y", "x^-1.5", "(x < y) + 2*(x <= y) + 4*(x > y) + 8*(x >= y) + 16*(x == y) + 32*(x != y)",
        "(x && y) + 2*(x || 0)", "sqrt(abs(x)) + log(abs(y) + 1) + ln(2 + sin(x)) + log10(3 + y) + log2(5 + x)",
        "asin(x/3) + acos(y/3) + atan(x) + sinh(y) + cosh(x/4) + tanh(y) + sign(x) + rint(3*y)",
        "exp(x)*tan(y) - atan2(x, -y)*hypot(y, x)", "sin(x)*sin(x) + sin(x)", "pi*x/3 - pi*x/3",
        "(x - y)^2 + (1e160*x)^2 + (1e-170*y)^2 - (x*y)^2.0"})
    expect_same_bits(formula, 6000);
}

// The squares of square_as_pow against std::pow, bit for bit: random values
// of every magnitude (subnormal to overflowing), powers of two and their
// neighbours, special values, and the double square roots of rounding
// midpoints (computed in long double, so the midpoint is exact) and their
// neighbours: squares within about an ULP of a midpoint, more of them near
// it than random values give, where a * a alone could differ from pow.
TEST(FormulaProgram, SquaresAreStdPowsBitForBit) {
  std::mt19937_64 random(5);
  std::vector<double> values;
  for (int k = 0; k < 1000000; ++k) {
    const std::uint64_t b = random();
    double v;
    std::memcpy(&v, &b, sizeof v);
    values.push_back(v);  // any bit pattern: every exponent, NaNs and infinities
    values.push_back(std::uniform_real_distribution<double>(-3, 3)(random));
  }
  for (int e = -1074; e <= 1023; ++e) {
    const double p = std::ldexp(1.0, e);
    for (double v : {p, std::nextafter(p, 0.0), std::nextafter(p, 2 * p + 1), -p}) values.push_back(v);
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (double v : {0.0, -0.0, inf, -inf, std::numeric_limits<double>::quiet_NaN(), 5e-324, 1e-200, 1e200, 0x1p400,
                   0x1p-400, 1 + 0x1p-27, 1 - 0x1p-27})
    values.push_back(v);
  std::uniform_real_distribution<double> unit(1, 2);
  for (int k = 0; k < 200000; ++k) {
    const double p = unit(random);
    const long double midpoint = p + 0.5L * (static_cast<long double>(std::nextafter(p, 4.0)) - p);
    const double root = static_cast<double>(std::sqrt(midpoint));
    for (double v : {root, std::nextafter(root, 0.0), std::nextafter(root, 4.0)}) values.push_back(v);
  }
  std::vector<double> squares(values.size());
  square_as_pow(values.data(), squares.data(), static_cast<long>(values.size()));
  int differ = 0;
  volatile double two = 2.0;  // else the compiler makes std::pow(v, 2.0) v * v
  for (size_t i = 0; i < values.size(); ++i) {
    const double expected = std::pow(values[i], two);
    if (bits(squares[i]) != bits(expected) && !(std::isnan(squares[i]) && std::isnan(expected))) ++differ;
  }
  EXPECT_EQ(differ, 0);
}

TEST(FormulaProgram, RepeatedComputationsAreMadeOnce) {
  double x = 0.3, y = -0.2;
  mu::Parser parser;
  parse(parser, &x, &y,
        "0.8*(1 - (hypot(x,y)/(1 + 0.4*cos(3*atan2(y,x))))^2) + 0.3*(1 - cos(3*atan2(y,x)))*(hypot(x,y)/(1 + "
        "0.4*cos(3*atan2(y,x))))^2");
  const double expected = parser.Eval();
  const auto program = FormulaProgram::compile(parser, &x, &y);
  ASSERT_TRUE(program.has_value());
  EXPECT_LT(program->nodes(), program->tokens() / 2 + 4);  // the repeats of atan2, cos, hypot and the power went
  double out = 0;
  program->evaluate(&x, &y, &out, 1);
  EXPECT_EQ(bits(out), bits(expected));
}

TEST(FormulaProgram, ByteCodeItDoesNotReproduceIsRefused) {
  double x = 0.3, y = -0.2, z = 1;
  for (const char* formula : {"x > 0 ? x : y", "min(x, y)", "sum(x, y, 1)", "z*x", "x, y"}) {
    mu::Parser parser;
    parser.DefineVar("x", &x);
    parser.DefineVar("y", &y);
    parser.DefineVar("z", &z);
    parser.SetExpr(formula);
    parser.Eval();
    EXPECT_FALSE(FormulaProgram::compile(parser, &x, &y).has_value()) << formula;
    // The target still evaluates them, point by point.
  }
  expect_same_bits("x > 0 ? x : y", 5000, false);
  expect_same_bits("min(x, y) + max(x, 1)", 5000, false);
}

}  // namespace
}  // namespace voussoir
