// The `bestfit` block read into typed parts (core/bestfit/bestfit_spec.h):
// every malformed field is an InputError naming the field, never an
// unchecked JSON conversion (exit 4) or a silently accepted value.

#include "core/bestfit/bestfit_spec.h"

#include <gtest/gtest.h>

#include <string>

#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir {
namespace {

using json = nlohmann::json;

json dome_block() {
  return json::parse(R"json({
    "target": {"formula": "0.5*(1 - x^2)*(1 - y^2)"},
    "domain": {"rectangle": [-1, -1, 1, 1], "spacing": 0.25},
    "supports": {"boundary": "all"}, "max_iterations": 60})json");
}

// Reads every part the best-fit job reads, in its order.
void read_all(const json& block) {
  const std::string source = "case.json";
  const TargetSpec target = read_target_spec(block, source);
  const SupportsSpec supports = read_supports_spec(block, source);
  const DomainSpec domain = read_domain_spec(block, source, supports);
  read_fit_options(block, source, {});
}

struct BadBlock {
  const char* name;
  const char* json_pointer;  // where the bad value goes
  const char* value;         // JSON text
  const char* element;       // what the message must name
};

class BestFitSpecBadInput : public testing::TestWithParam<BadBlock> {};

TEST_P(BestFitSpecBadInput, IsAnInputErrorNamingTheElement) {
  const BadBlock& bad = GetParam();
  json block = dome_block();
  block[json::json_pointer(bad.json_pointer)] = json::parse(bad.value);
  try {
    read_all(block);
    ADD_FAILURE() << bad.name << ": accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(bad.element), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("case.json"), std::string::npos) << error.what();
  } catch (const std::exception& error) {
    ADD_FAILURE() << bad.name << ": not an InputError: " << error.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BestFitSpecBadInput,
    testing::Values(
        BadBlock{"cells_as_string", "/domain/cells", R"("4x4")", "bestfit.domain"},
        BadBlock{"cells_huge", "/domain/cells", "[1e9, 4]", "bestfit.domain.cells[0]"},
        BadBlock{"cells_fraction", "/domain/cells", "[4.5, 4]", "bestfit.domain.cells[0]"},
        BadBlock{"holes_not_array", "/domain/holes", "3", "bestfit.domain.holes"},
        BadBlock{"disk_negative_radius", "/domain", R"({"disk": [0, 0, -1], "spacing": 0.2})", "bestfit.domain.disk[2]"},
        BadBlock{"outer_self_intersecting", "/domain",
                 R"({"outer": [[0, 0], [1, 1], [1, 0], [0, 1]], "spacing": 0.2})", "bestfit.domain.outer"},
        BadBlock{"hole_outside", "/domain",
                 R"({"rectangle": [0, 0, 1, 1], "holes": [[[2, 2], [3, 2], [3, 3]]], "spacing": 0.2})",
                 "bestfit.domain.holes[0]"},
        BadBlock{"hole_crossing_outer", "/domain",
                 R"({"rectangle": [0, 0, 1, 1], "holes": [[[0.5, 0.5], [1.5, 0.5], [1.5, 0.6]]], "spacing": 0.2})",
                 "bestfit.domain.outer and bestfit.domain.holes[0]"},
        BadBlock{"boundary_a_number", "/supports/boundary", "3", "bestfit.supports.boundary"},
        BadBlock{"indices_strings", "/supports/indices", R"(["a", "b"])", "bestfit.supports.indices[0]"},
        BadBlock{"indices_negative", "/supports/indices", "[-1]", "bestfit.supports.indices[0]"},
        BadBlock{"segments_not_array", "/supports/segments", "7", "bestfit.supports.segments"},
        BadBlock{"method_a_number", "/method", "2", "bestfit.method"},
        BadBlock{"measure_unknown", "/measure", R"("volume")", "bestfit.measure"},
        BadBlock{"allow_approximate_string", "/allow_approximate", R"("yes")", "bestfit.allow_approximate"},
        BadBlock{"hold_supports_number", "/hold_supports", "1", "bestfit.hold_supports"},
        BadBlock{"release_all_at_stall_number", "/release_all_at_stall", "0", "bestfit.release_all_at_stall"},
        BadBlock{"max_iterations_negative", "/max_iterations", "-5", "bestfit.max_iterations"},
        BadBlock{"max_iterations_huge", "/max_iterations", "1e300", "bestfit.max_iterations"},
        BadBlock{"ceres_rounds_zero", "/ceres_rounds", "0", "bestfit.ceres_rounds"},
        BadBlock{"max_relative_residual_zero", "/max_relative_residual", "0", "bestfit.max_relative_residual"},
        BadBlock{"max_relative_residual_one", "/max_relative_residual", "1", "bestfit.max_relative_residual"}),
    [](const testing::TestParamInfo<BadBlock>& info) { return std::string(info.param.name); });

TEST(BestFitSpec, ClosedLoopsAndTypedPartsAreRead) {
  json block = dome_block();
  block["domain"] = json::parse(R"({"outer": [[0, 0], [2, 0], [2, 1], [0, 1], [0, 0]],
                                    "holes": [[[0.5, 0.4], [0.7, 0.4], [0.6, 0.6]]], "spacing": 0.1})");
  block["supports"] = json::parse(R"({"boundary": "outer", "points": [[1.5, 0.5]], "curves": [[[1.2, 0.2], [1.2, 0.8]]],
                                      "indices": [0, 3]})");
  const SupportsSpec supports = read_supports_spec(block, "ok.json");
  ASSERT_EQ(supports.points.size(), 1u);
  ASSERT_EQ(supports.curves.size(), 1u);
  EXPECT_EQ(supports.selection.interior_polylines.size(), 2u);  // the pillar and the curve, read once each
  EXPECT_EQ(supports.selection.indices, (std::vector<int>{0, 3}));
  const DomainSpec domain = read_domain_spec(block, "ok.json", supports);
  EXPECT_EQ(domain.plan.outer.size(), 4u);  // the repeated closing point dropped
  ASSERT_EQ(domain.plan.holes.size(), 1u);
  ASSERT_EQ(domain.refinement.points.size(), 1u);
  EXPECT_EQ(domain.refinement.points[0], Eigen::Vector2d(1.5, 0.5));
  const BestFitOptions options = read_fit_options(dome_block(), "ok.json", {});
  EXPECT_EQ(options.method, DescentMethod::Automatic);  // resolved by best_fit from the diagram's edges per vertex
  EXPECT_EQ(options.max_iterations, 60);
  EXPECT_TRUE(options.active_set.release_all_at_stall);
  json single_releases = dome_block();
  single_releases["release_all_at_stall"] = false;
  EXPECT_FALSE(read_fit_options(single_releases, "ok.json", {}).active_set.release_all_at_stall);
}

// Every method's name parses back to it; other text does not parse.
TEST(BestFitSpec, DescentMethodNamesRoundTrip) {
  for (DescentMethod method : {DescentMethod::GaussNewton, DescentMethod::ReciprocalLBFGS,
                               DescentMethod::GradientDescent, DescentMethod::CeresLineSearch,
                               DescentMethod::MovingPlan, DescentMethod::Automatic})
    EXPECT_EQ(parse_descent_method(descent_method_name(method)), method) << descent_method_name(method);
  EXPECT_FALSE(parse_descent_method("LBFGS"));
  EXPECT_FALSE(parse_descent_method(""));
}

// The command line's enums win over the block's text, which is then not checked.
TEST(BestFitSpec, OverridesAreTyped) {
  json block = dome_block();
  block["method"] = "gradient-descent";
  block["measure"] = "plan";
  SceneBestFitOverrides overrides;
  EXPECT_EQ(read_fit_options(block, "ok.json", overrides).method, DescentMethod::GradientDescent);
  EXPECT_EQ(read_fit_options(block, "ok.json", overrides).area_measure, AreaMeasure::Plan);
  overrides.method = DescentMethod::MovingPlan;
  overrides.measure = AreaMeasure::Surface;
  block["method"] = "no such method";
  const BestFitOptions options = read_fit_options(block, "ok.json", overrides);
  EXPECT_EQ(options.method, DescentMethod::MovingPlan);
  EXPECT_EQ(options.area_measure, AreaMeasure::Surface);
  EXPECT_THROW(read_fit_options(block, "ok.json", {}), InputError);
}

}  // namespace
}  // namespace voussoir
