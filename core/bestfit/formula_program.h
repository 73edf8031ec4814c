#pragma once
// A formula target's compiled muparser byte code, evaluated over blocks of
// points instead of one point at a time (the height field H(x, y) of
// Panozzo et al. 2013 Sec. 3, sampled 19 times around each of the dense plan
// mesh's triangles for heuristic 2's curvature, Sec. 4.1). muparser
// interprets its reverse Polish byte code once per point; here each token
// runs over a block of points, and tokens that repeat a pure computation on
// the same inputs (Tristar's atan2(y, x) three times, its (r / s)^2 twice)
// are computed once. Every point sees the same operations on the same values
// as in muparser's own evaluation (ParserBase::ParseCmdCodeBulk of muparser
// 2.3), so the heights are the same bit for bit; byte code with anything
// else (if-then-else, assignments, string, bulk or variable-argument
// functions, functions of 0 or of 3 and more arguments, other variables) is
// refused and the caller evaluates point by point. Repeated calls with the
// same arguments are merged, so every callback must be pure (those of
// formula targets are).

#include <muParser.h>

#include <optional>
#include <vector>

namespace voussoir {

// A callback of the parser that may be called as a plain function giving the
// same values (e.g. a wrapper that remembers its last call, and the function
// it wraps).
struct FormulaFunctionAlias {
  mu::generic_callable_type callback;
  double (*unary)(double) = nullptr;
  double (*binary)(double, double) = nullptr;
};

// out[i] = std::pow(a[i], 2.0) for i < n, bit for bit, mostly as a[i] * a[i]
// (muparser's x^2 on anything but a plain variable is std::pow).
void square_as_pow(const double* a, double* out, long n);

class FormulaProgram {
 public:
  // The byte code of `parser` (already evaluated once, so compiled) whose
  // variables are *x and *y; nothing when it holds a token this evaluator
  // does not reproduce exactly.
  static std::optional<FormulaProgram> compile(const mu::ParserBase& parser, const double* x, const double* y,
                                               const std::vector<FormulaFunctionAlias>& aliases = {});

  // out[i] = H(xs[i], ys[i]) for i < n, as parser.Eval() gives it. Reads the
  // program only: threads may evaluate at once.
  void evaluate(const double* xs, const double* ys, double* out, long n) const;

  int nodes() const { return static_cast<int>(nodes_.size()); }  // after merging repeats
  int tokens() const { return tokens_; }                         // of the byte code

 private:
  enum class Op { X, Y, Constant, VarMul, VarPow2, VarPow3, VarPow4, Binary, Square, Unary, BinaryFunction };
  struct Node {
    Op op;
    mu::ECmdCode cmd = mu::cmUNKNOWN;  // Binary: the operator (Square: cmPOW, a^2)
    int a = -1, b = -1;                // operand nodes
    double data = 0, data2 = 0;        // Constant: data2; VarMul: v * data + data2
    bool on_y = false;                 // VarMul, VarPow*: y rather than x
    mu::generic_callable_type callback{};
    double (*unary)(double) = nullptr;
    double (*binary)(double, double) = nullptr;
  };
  void evaluate_block(const double* xs, const double* ys, double* out, int n, std::vector<double>& values) const;

  std::vector<Node> nodes_;
  int result_ = -1;
  int tokens_ = 0;
};

}  // namespace voussoir
