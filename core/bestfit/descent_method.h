#pragma once
// The descent methods of best-fit (Panozzo et al. 2013 Sec. 5.2, Eq. 18-20;
// bestfit.h says what each does) and their names in scenes, on the command
// line and in reports: parsed once at the edge, an enum everywhere else.

#include <optional>
#include <string>

namespace voussoir {

// Automatic: MovingPlan when Gamma has fewer than kMovingPlanEdgesPerVertex
// edges per unsupported vertex (quad-dominant: E ~ 2V, so with Gamma held its
// reciprocal diagrams have almost no freedom), else ReciprocalLBFGS.
enum class DescentMethod { GaussNewton, ReciprocalLBFGS, GradientDescent, CeresLineSearch, MovingPlan, Automatic };
constexpr double kMovingPlanEdgesPerVertex = 2.5;

// BestFitOptions::max_iterations meaning "the budget follows the mesh".
constexpr int kStepBudgetOfMesh = -1;

// "gauss-newton", "lbfgs", "gradient-descent", "ceres", "moving-plan", "auto".
const char* descent_method_name(DescentMethod method);
// The method of a name above; nothing for any other text.
std::optional<DescentMethod> parse_descent_method(const std::string& name);
// The names above, quoted and comma-separated, for messages.
const char* descent_method_choices();

}  // namespace voussoir
