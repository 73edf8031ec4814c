#pragma once
// Bowyer-Watson Delaunay triangulation of plan points (Bowyer 1981, Watson
// 1981), the triangulation step of the generated form diagrams Gamma_+
// (Panozzo et al. 2013 Sec. 3: a triangulated planar domain Omega;
// core/bestfit/form_diagram_grid.h).
//
// The points are inserted one by one in input order into a super triangle.
// Every insertion removes the "cavity" (the live triangles whose circumcircle
// contains the point: |p - c|^2 < r^2 (1 + 1e-12), so near-cocircular ties
// are removed too) and connects its boundary edges to the point.
//
// The cavity search is what used to make this O(n^2): the original code
// tested every live triangle. Now the point is located by a walk from the
// last created triangle and the cavity is grown by a breadth-first search
// over triangle neighbours, through every triangle whose circle passes
// within a "reach" of the point (power <= 1e-9 x the largest live r^2), not
// only the removed ones. In a Delaunay triangulation the power of the point
// only falls along the way from any triangle to the point, so a triangle the
// original test removes (power < 1e-12 r^2) is connected to the point
// through triangles within that reach (an argument in exact arithmetic; the
// reach leaves a factor 1000 for the round-off of the triangulation so far,
// and the tests check it at every insertion): the search finds the full
// scan's set even where the 1e-12 tolerance of the test makes the cavity
// disconnected (the form diagrams' lattice is nearly cocircular). An
// insertion falls back to the full scan when the walk does not end, the reach
// spans more than a few thousand triangles, or the cavity boundary is not one
// loop seen CCW from the point (after such a cavity, e.g. at duplicate
// points, every later insertion scans, as the neighbours are not kept).
// Triangles are created in the same order (cavity boundary edges sorted) and
// listed in creation order, so the result is the full scan's to the bit
// (tests/test_bowyer_watson.cpp compares both at every insertion).
//
// Input:  points  #P plan positions (input order = insertion order)
// Output: triangles  #T by 3 CCW vertex indices into points, in creation order

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace voussoir {

struct BowyerWatsonOptions {
  bool full_scan = false;               // the original search at every insertion (reference, O(n^2))
  bool check_against_full_scan = false; // tests: run both searches at every insertion, count differences
};

struct BowyerWatsonResult {
  std::vector<std::array<int, 3>> triangles;
  bool success = true;
  std::string message;
  long long insertions = 0;
  long long full_scan_insertions = 0;  // insertions the walk search handed to the full scan (near ties etc.)
  long long cavity_mismatches = 0;     // check_against_full_scan: insertions where the two cavities differed
  long long incircle_tests = 0;
  double seconds = 0;
};

BowyerWatsonResult bowyer_watson_delaunay(const std::vector<Eigen::Vector2d>& points,
                                          const BowyerWatsonOptions& options = {});

}  // namespace voussoir
