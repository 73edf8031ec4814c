#pragma once
// `voussoir pattern KIND`: a form-diagram pattern as compas_tna 0.9 makes it
// (rectangular_patterns.h, circular_pattern.h, arch_pattern.h) written as a
// scene: vertices at z = 0, faces (edges implied) or, for the arch, edges,
// the supports compas_tna assigns, and force density 1 on every edge
// (compas_tna's default q). No loads: give `equilibrium --load-density` or
// loads of your own (Panozzo et al. 2013 Eq. 4 needs both q and F).

#include <string>

#include "core/compas/arch_pattern.h"
#include "core/compas/circular_pattern.h"
#include "core/compas/rectangular_patterns.h"
#include "core/scene.h"

namespace voussoir {

enum class PatternKind { Ortho, Cross, Fan, Circular, Arch };

// The kind's name as the command line spells it ("ortho", ...).
std::string pattern_kind_name(PatternKind kind);

struct FormPatternOptions {
  PatternKind kind = PatternKind::Ortho;
  // Only the options of `kind` are read.
  OrthoPatternOptions ortho;
  CrossPatternOptions cross;
  FanPatternOptions fan;
  CircularPatternOptions circular;
  ArchPatternOptions arch;
};

// The pattern function's scene (which throws its InputError) with force
// density 1 on every edge and report.pattern = {kind, vertices, edges, faces, supports}.
Scene form_pattern_scene(const FormPatternOptions& options);

}  // namespace voussoir
