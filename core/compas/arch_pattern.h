#pragma once
// The form diagram of an arch as compas_tna 0.9 makes it
// (FormDiagram.create_arch and create_arch_equally_spaced): n vertices on the
// x axis from x0 to x0 + L joined in a chain, its two ends supported. With
// Circle spacing the vertices are the plan of n points equally spaced along
// the circular arc of rise H over the span L (L >= 2H); with Equal spacing
// they are equally spaced in plan. No faces: the edges are the chain.

#include "core/compas/pattern_plan.h"
#include "core/scene.h"

namespace voussoir {

struct ArchPatternOptions {
  double rise = 1.0, span = 2.0, x0 = 0.0;  // compas_tna's H, L, x0
  int n = 100;
  enum class Spacing { Circle, Equal } spacing = Spacing::Circle;
};

// Throws InputError (source "pattern arch", the option, the fix) for n < 2,
// a span or rise <= 0, or a rise above half the span (compas_tna's limits).
Scene arch_pattern(const ArchPatternOptions& options);

}  // namespace voussoir
