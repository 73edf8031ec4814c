#include "core/bestfit/formula_program.h"

#include <algorithm>
#include <cmath>
#include <cstring>

// Built with -ffp-contract=off (core/CMakeLists.txt): each product and sum
// rounded on its own, as in muparser's evaluation.

namespace voussoir {
namespace {

// Points per block: the nodes' values of a block stay in cache.
constexpr int kBlock = 256;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool binary_operator(mu::ECmdCode cmd) {
  switch (cmd) {
    case mu::cmLE: case mu::cmGE: case mu::cmNEQ: case mu::cmEQ: case mu::cmLT: case mu::cmGT:
    case mu::cmADD: case mu::cmSUB: case mu::cmMUL: case mu::cmDIV: case mu::cmPOW:
    case mu::cmLAND: case mu::cmLOR:
      return true;
    default:
      return false;
  }
}

// The shortcut rests on glibc's stated bound for pow (below); any other C
// library's pow is called for every square.
#ifdef __GLIBC__
constexpr bool kPowWithinGlibcBound = true;
#else
constexpr bool kPowWithinGlibcBound = false;
#endif

// Squares of one block (n <= kBlock), as square_as_pow.
void square_block(const double* a, double* out, long n) {
  bool pending[kBlock];
  for (long i = 0; i < n; ++i) {
    const double x = a[i], p = x * x, magnitude = std::abs(x);
    const double split = 134217729.0 * x;  // 2^27 + 1: x = high + low, 26 bits each
    const double high = split - (split - x), low = x - high;
    const double error = ((high * high - p) + 2 * high * low) + low * low;  // a^2 - p, exact
    std::uint64_t bits;
    std::memcpy(&bits, &p, sizeof bits);
    const std::uint64_t exponent = (bits >> 52) & 0x7ff, mantissa = bits & ((std::uint64_t{1} << 52) - 1);
    // One ULP of p (exponent - 52; p is normal in range), the half one below a power of two.
    const std::uint64_t ulp_bits = exponent > 53 ? (exponent - 52 - (mantissa == 0 && error < 0)) << 52 : 0;
    double ulp;
    std::memcpy(&ulp, &ulp_bits, sizeof ulp);
    const double limit = 0.4 * ulp;
    pending[i] = !(kPowWithinGlibcBound && magnitude >= 0x1p-400 && magnitude <= 0x1p400 && std::abs(error) <= limit);
    out[i] = p;
  }
  // The exponent read at run time: compilers turn std::pow(a, 2.0) into a * a.
  volatile double two = 2.0;
  for (long i = 0; i < n; ++i)
    if (pending[i]) out[i] = std::pow(a[i], two);
}

// out[i] = a[i] OP b[i], each written as ParserBase::ParseCmdCodeBulk writes it.
void apply_binary(mu::ECmdCode cmd, const double* a, const double* b, double* out, int n) {
  switch (cmd) {
    case mu::cmLE: for (int i = 0; i < n; ++i) out[i] = a[i] <= b[i]; return;
    case mu::cmGE: for (int i = 0; i < n; ++i) out[i] = a[i] >= b[i]; return;
    case mu::cmNEQ: for (int i = 0; i < n; ++i) out[i] = a[i] != b[i]; return;
    case mu::cmEQ: for (int i = 0; i < n; ++i) out[i] = a[i] == b[i]; return;
    case mu::cmLT: for (int i = 0; i < n; ++i) out[i] = a[i] < b[i]; return;
    case mu::cmGT: for (int i = 0; i < n; ++i) out[i] = a[i] > b[i]; return;
    case mu::cmADD: for (int i = 0; i < n; ++i) out[i] = a[i] + b[i]; return;
    case mu::cmSUB: for (int i = 0; i < n; ++i) out[i] = a[i] - b[i]; return;
    case mu::cmMUL: for (int i = 0; i < n; ++i) out[i] = a[i] * b[i]; return;
    case mu::cmDIV: for (int i = 0; i < n; ++i) out[i] = a[i] / b[i]; return;
    case mu::cmPOW: for (int i = 0; i < n; ++i) out[i] = std::pow(a[i], b[i]); return;  // MathImpl<double>::Pow
    case mu::cmLAND: for (int i = 0; i < n; ++i) out[i] = a[i] && b[i]; return;
    case mu::cmLOR: for (int i = 0; i < n; ++i) out[i] = a[i] || b[i]; return;
    default: return;
  }
}

}  // namespace

// a * a is a^2 correctly rounded. glibc's pow (since 2.28, Arm's optimized
// routines; worst case 0.54 ULP, of which 0.5 is its last rounding) rounds a
// value within 0.04 ULP of a^2, so it gives a * a too unless a^2 lies within
// 0.04 ULP of a rounding midpoint. Where a^2 - a * a (exact, Dekker's
// product) is within 0.4 ULP of a * a (0.2 below a power of two, whose lower
// midpoint is a quarter ULP away), a^2 is at least 0.1 ULP from both, so a * a
// is pow's value, given glibc's stated bound (not checked here; the test
// compares 2.6M squares with pow); the rest, and |a| outside [2^-400, 2^400] (zeros,
// subnormal or overflowing squares, inf, NaN), call pow. About four in five
// squares skip it (pow was 8-13 % of form-diagram's CPU samples on the
// Table 1 rows: every row's formula squares an expression).
void square_as_pow(const double* a, double* out, long n) {
  for (long begin = 0; begin < n; begin += kBlock) square_block(a + begin, out + begin, std::min<long>(kBlock, n - begin));
}

std::optional<FormulaProgram> FormulaProgram::compile(const mu::ParserBase& parser, const double* x, const double* y,
                                                      const std::vector<FormulaFunctionAlias>& aliases) {
  FormulaProgram program;
  std::vector<int> stack;
  // A node equal to an earlier one (same operation on the same operands) is
  // that one: every operation here is a pure function of its operands.
  auto add = [&program, &stack](const Node& node) {
    for (size_t k = 0; k < program.nodes_.size(); ++k) {
      const Node& o = program.nodes_[k];
      if (o.op == node.op && o.cmd == node.cmd && o.a == node.a && o.b == node.b && same_bits(o.data, node.data) &&
          same_bits(o.data2, node.data2) && o.on_y == node.on_y && o.callback == node.callback) {
        stack.push_back(static_cast<int>(k));
        return;
      }
    }
    program.nodes_.push_back(node);
    stack.push_back(static_cast<int>(program.nodes_.size()) - 1);
  };
  try {
    const mu::ParserByteCode& code = parser.GetByteCode();
    const mu::SToken* token = code.GetBase();
    for (; token->Cmd != mu::cmEND; ++token) {
      ++program.tokens_;
      const mu::ECmdCode cmd = token->Cmd;
      Node node{};
      node.op = Op::Constant;
      if (cmd == mu::cmVAL) {
        node.data2 = token->Val.data2;
      } else if (cmd == mu::cmVAR || cmd == mu::cmVARMUL || cmd == mu::cmVARPOW2 || cmd == mu::cmVARPOW3 ||
                 cmd == mu::cmVARPOW4) {
        if (token->Val.ptr != x && token->Val.ptr != y) return std::nullopt;
        node.on_y = token->Val.ptr == y;
        node.op = cmd == mu::cmVAR       ? (node.on_y ? Op::Y : Op::X)
                  : cmd == mu::cmVARMUL  ? Op::VarMul
                  : cmd == mu::cmVARPOW2 ? Op::VarPow2
                  : cmd == mu::cmVARPOW3 ? Op::VarPow3
                                         : Op::VarPow4;
        if (cmd == mu::cmVARMUL) node.data = token->Val.data, node.data2 = token->Val.data2;
        if (cmd == mu::cmVAR) node.on_y = false;  // X and Y tell them apart
      } else if (binary_operator(cmd)) {
        if (stack.size() < 2) return std::nullopt;
        node.op = Op::Binary;
        node.cmd = cmd;
        node.b = stack.back(), stack.pop_back();
        node.a = stack.back(), stack.pop_back();
        const Node& exponent = program.nodes_[node.b];
        if (cmd == mu::cmPOW && exponent.op == Op::Constant && same_bits(exponent.data2, 2.0)) node.op = Op::Square;
      } else if (cmd == mu::cmFUNC && (token->Fun.argc == 1 || token->Fun.argc == 2)) {
        const int argc = token->Fun.argc;
        if (stack.size() < static_cast<size_t>(argc)) return std::nullopt;
        node.op = argc == 1 ? Op::Unary : Op::BinaryFunction;
        node.callback = token->Fun.cb;
        for (const FormulaFunctionAlias& alias : aliases)
          if (alias.callback == token->Fun.cb) node.unary = alias.unary, node.binary = alias.binary;
        if (argc == 2) node.b = stack.back(), stack.pop_back();
        node.a = stack.back(), stack.pop_back();
      } else {
        return std::nullopt;  // if-then-else, assignment, string, bulk or multi-argument functions, ...
      }
      add(node);
    }
  } catch (const mu::Parser::exception_type&) {
    return std::nullopt;  // no byte code yet
  }
  if (stack.size() != 1) return std::nullopt;  // one result (muparser's m_nFinalResultIdx 1)
  program.result_ = stack.front();
  return program;
}

void FormulaProgram::evaluate_block(const double* xs, const double* ys, double* out, int n,
                                    std::vector<double>& values) const {
  auto at = [&values](int node) { return values.data() + static_cast<size_t>(node) * kBlock; };
  for (size_t k = 0; k < nodes_.size(); ++k) {
    const Node& node = nodes_[k];
    double* v = at(static_cast<int>(k));
    const double* in = node.on_y ? ys : xs;
    switch (node.op) {
      case Op::X: std::copy(xs, xs + n, v); break;
      case Op::Y: std::copy(ys, ys + n, v); break;
      case Op::Constant: std::fill(v, v + n, node.data2); break;
      case Op::VarMul: for (int i = 0; i < n; ++i) v[i] = in[i] * node.data + node.data2; break;
      case Op::VarPow2: for (int i = 0; i < n; ++i) v[i] = in[i] * in[i]; break;
      case Op::VarPow3: for (int i = 0; i < n; ++i) v[i] = in[i] * in[i] * in[i]; break;
      case Op::VarPow4: for (int i = 0; i < n; ++i) v[i] = in[i] * in[i] * in[i] * in[i]; break;
      case Op::Binary: apply_binary(node.cmd, at(node.a), at(node.b), v, n); break;
      case Op::Square: square_block(at(node.a), v, n); break;
      case Op::Unary: {
        const double* a = at(node.a);
        if (node.unary)
          for (int i = 0; i < n; ++i) v[i] = node.unary(a[i]);
        else
          for (int i = 0; i < n; ++i) v[i] = node.callback.call_fun<1>(a[i]);
        break;
      }
      case Op::BinaryFunction: {
        const double *a = at(node.a), *b = at(node.b);
        if (node.binary)
          for (int i = 0; i < n; ++i) v[i] = node.binary(a[i], b[i]);
        else
          for (int i = 0; i < n; ++i) v[i] = node.callback.call_fun<2>(a[i], b[i]);
        break;
      }
    }
  }
  std::copy(at(result_), at(result_) + n, out);
}

void FormulaProgram::evaluate(const double* xs, const double* ys, double* out, long n) const {
  std::vector<double> values(nodes_.size() * kBlock);
  for (long begin = 0; begin < n; begin += kBlock) {
    const int count = static_cast<int>(std::min<long>(kBlock, n - begin));
    evaluate_block(xs + begin, ys + begin, out + begin, count, values);
  }
}

}  // namespace voussoir
