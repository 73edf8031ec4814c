#pragma once
// Reading and writing the typed module fields of a scene (core/scene_fields.h:
// `field`, `blocks`, `quad_mesh`, `stand`, `force_diagram`, `boundary`,
// `segments`, `initial_triangles`, `compas`; and the checked per-vertex
// `thickness` and `self_weight_loads`; docs/scene-format.md). Internal to
// core: core/scene_io.cpp calls these, and nothing else reads the fields.

#include <nlohmann/json.hpp>

#include "core/scene_fields.h"
#include "core/scene_reader.h"

namespace voussoir::scene_reading {

DirectionFieldSamples parse_direction_field(const Reader& in, const json& value);
BlockAssembly parse_block_assembly(const Reader& in, const json& value);
PlanQuadMesh parse_plan_quad_mesh(const Reader& in, const json& value);
StandAnalysis parse_stand_analysis(const Reader& in, const json& value);
// num_edges: the scene's #E (one dual edge per edge); num_vertices: its #V.
ForceDiagram parse_force_diagram(const Reader& in, const json& value, int num_edges);
DomainLoops parse_domain_loops(const Reader& in, const json& value, int num_vertices);
std::vector<BoundarySegment> parse_boundary_segments(const Reader& in, const json& value, int num_vertices);
Eigen::MatrixX3i parse_initial_triangles(const Reader& in, const json& value, int num_vertices);
CompasDiagramRecord parse_compas_record(const Reader& in, const json& value);
// `thickness`: #V numbers, each >= 0.
void check_vertex_thickness(const Reader& in, const Eigen::VectorXd& thickness);
// `self_weight_loads` is the self-weight part of `loads`, so `loads` must be given.
void check_self_weight_loads_have_loads(const Reader& in, const Eigen::VectorXd& loads);

json direction_field_to_json(const DirectionFieldSamples& field);
json block_assembly_to_json(const BlockAssembly& assembly);
json plan_quad_mesh_to_json(const PlanQuadMesh& mesh);
json stand_analysis_to_json(const StandAnalysis& stand);
json force_diagram_to_json(const ForceDiagram& diagram);
json domain_loops_to_json(const DomainLoops& loops);
json boundary_segments_to_json(const std::vector<BoundarySegment>& segments);
json initial_triangles_to_json(const Eigen::MatrixX3i& triangles);
json compas_record_to_json(const CompasDiagramRecord& record);

}  // namespace voussoir::scene_reading
