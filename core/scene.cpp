#include "core/scene.h"

namespace voussoir {

std::vector<bool> Scene::supported_mask() const {
  std::vector<bool> mask(static_cast<size_t>(num_vertices()), false);
  for (int s : supports) mask[static_cast<size_t>(s)] = true;
  return mask;
}

}  // namespace voussoir
