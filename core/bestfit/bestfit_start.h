#pragma once
// What best-fit starts from, before any fitting (Panozzo et al. 2013 Sec. 3:
// "a height function H = H(x, y) defined over some planar domain" with "a set
// of supported points B"): the scene's own form diagram or the lattice
// generated from its "bestfit.domain", and the supported vertices of
// "bestfit.supports" selected on it (docs/bestfit.md). The best-fit job fits
// from it; the viewer, `render` and `export` show an unsolved input's target
// from its preview.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/scene.h"

namespace voussoir {

struct BestFitStart {
  Eigen::MatrixX2d plan;                         // #V by 2 plan positions of Gamma_+
  std::vector<std::vector<int>> faces;           // CCW in plan
  Eigen::MatrixX2i edges;                        // #E by 2
  std::vector<std::vector<int>> boundary_loops;  // vertex loops, the outer first
  std::vector<int> supports;                     // the scene's own and the block's selected ones
};

// `block` is the scene's "bestfit" block; `spacing` overrides the domain's.
// Throws InputError naming `source` for a malformed block or a scene with
// vertices but no faces.
BestFitStart bestfit_start(const Scene& scene, const nlohmann::json& block, const std::string& source,
                           std::optional<double> spacing = {});

struct BestFitPreview {
  BestFitStart start;
  Eigen::VectorXd target_heights;  // #V: H at every vertex of start.plan
  std::string target;              // what the target is ("formula ...", "mesh dome.obj")
};

// The start and the target's heights on it (the same InputErrors as the
// best-fit job; also when the scene has no "bestfit" block).
BestFitPreview preview_scene_bestfit(const Scene& scene, const std::string& source);

}  // namespace voussoir
