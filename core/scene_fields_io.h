#pragma once
// Reading and writing the typed module fields of a scene (core/scene_fields.h:
// `field`, `blocks`, `quad_mesh`, `stand`, `compas`; docs/scene-format.md). Internal to
// core: core/scene_io.cpp calls these, and nothing else reads the fields.

#include <nlohmann/json.hpp>

#include "core/scene_fields.h"
#include "core/scene_reader.h"

namespace voussoir::scene_reading {

DirectionFieldSamples parse_direction_field(const Reader& in, const json& value);
BlockAssembly parse_block_assembly(const Reader& in, const json& value);
PlanQuadMesh parse_plan_quad_mesh(const Reader& in, const json& value);
StandAnalysis parse_stand_analysis(const Reader& in, const json& value);
CompasDiagramRecord parse_compas_record(const Reader& in, const json& value);

json direction_field_to_json(const DirectionFieldSamples& field);
json block_assembly_to_json(const BlockAssembly& assembly);
json plan_quad_mesh_to_json(const PlanQuadMesh& mesh);
json stand_analysis_to_json(const StandAnalysis& stand);
json compas_record_to_json(const CompasDiagramRecord& record);

}  // namespace voussoir::scene_reading
