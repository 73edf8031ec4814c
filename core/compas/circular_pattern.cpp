#include "core/compas/circular_pattern.h"

#include <cmath>
#include <string>

#include "core/input_error.h"
#include "core/network.h"

namespace voussoir {

Scene circular_pattern(const CircularPatternOptions& options) {
  const std::string source = "pattern circular";
  if (!(options.radius > 0)) throw InputError(source, "--radius", "must be positive", "give a radius > 0");
  if (!(options.oculus_radius >= 0 && options.oculus_radius < options.radius))
    throw InputError(source, "--oculus", "must be in [0, radius)", "give an oculus radius below the radius, or 0");
  if (options.n_hoops < 1) throw InputError(source, "--hoops", "must be at least 1", "give 1 or more hoops");
  if (options.n_parallels < 3) throw InputError(source, "--parallels", "must be at least 3", "give 3 or more parallels");
  if ((options.n_hoops + 1.0) * options.n_parallels > 2e7)
    throw InputError(source, "--hoops/--parallels", "would make more than 20,000,000 vertices", "give fewer");

  const int hoops = options.n_hoops, parallels = options.n_parallels;
  const double r_o = options.oculus_radius, span = options.radius - r_o;
  const double theta = 2 * M_PI / parallels;
  auto ring_radius = [&](int k) {
    if (options.spacing == CircularPatternOptions::Spacing::Plan) return r_o + k * (span / hoops);
    return r_o + span * std::cos(static_cast<double>(hoops - k) / hoops * M_PI / 2);
  };
  const bool centre = r_o == 0;
  const int first_ring = centre ? 1 : 0;
  const int count = (centre ? 1 : 0) + (hoops + 1 - first_ring) * parallels;
  Scene mesh;
  mesh.vertices.resize(count, 3);
  if (centre) mesh.vertices.row(0) << options.center.x(), options.center.y(), 0.0;
  auto index = [&](int ring, int c) {
    if (ring == 0 && centre) return 0;
    return (centre ? 1 : 0) + (ring - first_ring) * parallels + (c % parallels);
  };
  for (int ring = first_ring; ring <= hoops; ++ring)
    for (int c = 0; c < parallels; ++c) {
      const double r = ring == hoops ? options.radius : ring_radius(ring);
      mesh.vertices.row(index(ring, c)) << options.center.x() + r * std::cos(theta * c),
          options.center.y() + r * std::sin(theta * c), 0.0;
    }
  for (int ring = 0; ring < hoops; ++ring)
    for (int c = 0; c < parallels; ++c) {
      if (ring == 0 && centre)
        mesh.faces.push_back({0, index(1, c), index(1, c + 1)});
      else
        mesh.faces.push_back({index(ring, c), index(ring + 1, c), index(ring + 1, c + 1), index(ring, c + 1)});
    }
  for (int c = 0; c < parallels; ++c) mesh.supports.push_back(index(hoops, c));
  mesh.edges = edges_from_faces(mesh.faces);
  return mesh;
}

}  // namespace voussoir
