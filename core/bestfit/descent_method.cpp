#include "core/bestfit/descent_method.h"

#include <utility>

namespace voussoir {
namespace {

constexpr std::pair<DescentMethod, const char*> kNames[] = {
    {DescentMethod::Automatic, "auto"},
    {DescentMethod::ReciprocalLBFGS, "lbfgs"},
    {DescentMethod::GaussNewton, "gauss-newton"},
    {DescentMethod::CeresLineSearch, "ceres"},
    {DescentMethod::GradientDescent, "gradient-descent"},
    {DescentMethod::MovingPlan, "moving-plan"},
};

}  // namespace

const char* descent_method_name(DescentMethod method) {
  for (const auto& [value, name] : kNames)
    if (value == method) return name;
  return "auto";
}

std::optional<DescentMethod> parse_descent_method(const std::string& name) {
  for (const auto& [value, known] : kNames)
    if (name == known) return value;
  return std::nullopt;
}

const char* descent_method_choices() {
  return "\"auto\", \"lbfgs\", \"gauss-newton\", \"ceres\", \"gradient-descent\", \"moving-plan\"";
}

}  // namespace voussoir
