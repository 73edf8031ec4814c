#include "core/scene_fields_io.h"

#include <limits>
#include <set>

namespace voussoir::scene_reading {

DirectionFieldSamples parse_direction_field(const Reader& in, const json& value) {
  if (!value.is_object())
    in.fail("field", "must be an object {\"symmetry\", \"points\", \"angles\", \"singularities\"}",
            "write it as docs/scene-format.md shows, or remove it");
  DirectionFieldSamples field;
  field.symmetry = integer(in, object_member(in, value, "field", "symmetry"), "field.symmetry", 1, 6);
  const json& points = object_member(in, value, "field", "points");
  const json& angles = object_member(in, value, "field", "angles");
  if (!points.is_array() || !angles.is_array() || points.size() != angles.size())
    in.fail("field", "points and angles must be arrays of the same length", "give one angle per point");
  field.points.resize(static_cast<Eigen::Index>(points.size()), 2);
  field.angles.resize(static_cast<Eigen::Index>(angles.size()));
  for (size_t k = 0; k < points.size(); ++k) {
    field.points.row(static_cast<Eigen::Index>(k)) =
        plan_point(in, points[k], "field.points[" + std::to_string(k) + "]").transpose();
    field.angles(static_cast<Eigen::Index>(k)) = in.number(angles[k], "field.angles[" + std::to_string(k) + "]");
  }
  if (value.contains("singularities")) {
    const json& singularities = value["singularities"];
    if (!singularities.is_array()) in.fail("field.singularities", "must be an array", "write it as [ ... ]");
    for (size_t k = 0; k < singularities.size(); ++k) {
      const std::string element = "field.singularities[" + std::to_string(k) + "]";
      if (!singularities[k].is_object()) in.fail(element, "must be {\"point\": [x, y], \"index\": n}", "write it so");
      DirectionFieldSamples::Singularity singularity;
      singularity.point = plan_point(in, object_member(in, singularities[k], element, "point"), element + ".point");
      singularity.index_numerator =
          integer(in, object_member(in, singularities[k], element, "index"), element + ".index", -64, 64);
      field.singularities.push_back(singularity);
    }
  }
  return field;
}


BlockAssembly parse_block_assembly(const Reader& in, const json& value) {
  if (!value.is_object())
    in.fail("blocks", "must be an object {\"points\", \"blocks\", \"interfaces\", ...}",
            "write it with `voussoir blocks`, or remove it");
  BlockAssembly assembly;
  const json& points = object_member(in, value, "blocks", "points");
  if (!points.is_array()) in.fail("blocks.points", "must be an array", "write it as [[x, y, z], ...]");
  const int num_points = static_cast<int>(points.size());
  assembly.points.resize(num_points, 3);
  for (int p = 0; p < num_points; ++p) {
    const std::string element = "blocks.points[" + std::to_string(p) + "]";
    if (!points[p].is_array() || points[p].size() != 3) in.fail(element, "must be [x, y, z]", "write it so");
    for (int c = 0; c < 3; ++c) assembly.points(p, c) = in.number(points[p][c], element + "[" + std::to_string(c) + "]");
  }
  const json& blocks = object_member(in, value, "blocks", "blocks");
  if (!blocks.is_array()) in.fail("blocks.blocks", "must be an array", "write it as [{...}, ...]");
  for (size_t b = 0; b < blocks.size(); ++b) {
    const std::string element = "blocks.blocks[" + std::to_string(b) + "]";
    if (!blocks[b].is_object()) in.fail(element, "must be an object", "write it as {\"faces\": ..., ...}");
    BlockAssembly::Block block;
    const json& faces = object_member(in, blocks[b], element, "faces");
    if (!faces.is_array() || faces.size() < 4) in.fail(element + ".faces", "must list at least 4 faces", "write the closed block");
    for (size_t f = 0; f < faces.size(); ++f)
      block.faces.push_back(
          index_list(in, faces[f], element + ".faces[" + std::to_string(f) + "]", num_points, "points", 3));
    if (blocks[b].contains("cells"))
      block.cells = index_list(in, blocks[b]["cells"], element + ".cells", std::numeric_limits<int>::max(), "cells", 0);
    if (blocks[b].contains("support")) {
      if (!blocks[b]["support"].is_boolean()) in.fail(element + ".support", "must be true or false", "write true or false");
      block.support = blocks[b]["support"].get<bool>();
    }
    if (blocks[b].contains("volume")) block.volume = in.number(blocks[b]["volume"], element + ".volume");
    if (blocks[b].contains("mass")) block.mass = in.number(blocks[b]["mass"], element + ".mass");
    if (blocks[b].contains("centroid")) {
      const json& c = blocks[b]["centroid"];
      if (!c.is_array() || c.size() != 3) in.fail(element + ".centroid", "must be [x, y, z]", "write it so");
      for (int k = 0; k < 3; ++k) block.centroid(k) = in.number(c[k], element + ".centroid[" + std::to_string(k) + "]");
    }
    assembly.blocks.push_back(std::move(block));
  }
  const int num_blocks = static_cast<int>(assembly.blocks.size());
  if (value.contains("interfaces")) {
    const json& interfaces = value["interfaces"];
    if (!interfaces.is_array()) in.fail("blocks.interfaces", "must be an array", "write it as [{...}, ...]");
    for (size_t k = 0; k < interfaces.size(); ++k) {
      const std::string element = "blocks.interfaces[" + std::to_string(k) + "]";
      if (!interfaces[k].is_object()) in.fail(element, "must be {\"a\", \"b\", \"polygon\"}", "write it so");
      BlockAssembly::Interface interface;
      interface.a = in.index(object_member(in, interfaces[k], element, "a"), element + ".a", num_blocks, "blocks");
      interface.b = in.index(object_member(in, interfaces[k], element, "b"), element + ".b", num_blocks, "blocks");
      if (interface.a >= interface.b) in.fail(element, "needs a < b", "list the lower block index as a");
      interface.polygon = index_list(in, object_member(in, interfaces[k], element, "polygon"), element + ".polygon",
                                     num_points, "points", 3);
      assembly.interfaces.push_back(std::move(interface));
    }
  }
  if (value.contains("thickness")) assembly.thickness = in.number(value["thickness"], "blocks.thickness");
  if (value.contains("density")) assembly.density = in.number(value["density"], "blocks.density");
  if (value.contains("pattern")) {
    if (!value["pattern"].is_string()) in.fail("blocks.pattern", "must be a string", "write \"staggered\" or \"quads\"");
    assembly.pattern = value["pattern"].get<std::string>();
  }
  return assembly;
}

PlanQuadMesh parse_plan_quad_mesh(const Reader& in, const json& value) {
  if (!value.is_object())
    in.fail("quad_mesh", "must be an object {\"vertices\", \"faces\", \"supports\"}",
            "write it as docs/scene-format.md shows, or remove it");
  PlanQuadMesh mesh;
  const json& vertices = object_member(in, value, "quad_mesh", "vertices");
  if (!vertices.is_array() || vertices.empty())
    in.fail("quad_mesh.vertices", "must be a non-empty array", "write it as [[x, y], ...]");
  mesh.points.resize(static_cast<Eigen::Index>(vertices.size()), 2);
  for (size_t k = 0; k < vertices.size(); ++k)
    mesh.points.row(static_cast<Eigen::Index>(k)) =
        plan_point(in, vertices[k], "quad_mesh.vertices[" + std::to_string(k) + "]").transpose();
  const int count = static_cast<int>(vertices.size());
  const json& faces = object_member(in, value, "quad_mesh", "faces");
  if (!faces.is_array() || faces.empty())
    in.fail("quad_mesh.faces", "must be a non-empty array", "write it as [[i, j, k, l], ...]");
  for (size_t f = 0; f < faces.size(); ++f)
    mesh.faces.push_back(
        index_list(in, faces[f], "quad_mesh.faces[" + std::to_string(f) + "]", count, "quad_mesh.vertices", 3));
  if (value.contains("supports")) {
    const std::vector<int> supports = index_list(in, value["supports"], "quad_mesh.supports", count,
                                                 "quad_mesh.vertices", 0);
    const std::set<int> unique(supports.begin(), supports.end());
    mesh.supports.assign(unique.begin(), unique.end());
  }
  return mesh;
}

json plan_quad_mesh_to_json(const PlanQuadMesh& mesh) {
  json vertices = json::array();
  for (Eigen::Index k = 0; k < mesh.points.rows(); ++k) vertices.push_back({mesh.points(k, 0), mesh.points(k, 1)});
  return {{"vertices", std::move(vertices)}, {"faces", mesh.faces}, {"supports", mesh.supports}};
}


StandAnalysis parse_stand_analysis(const Reader& in, const json& value) {
  if (!value.is_object()) in.fail("stand", "must be an object", "write it with `voussoir stand`, or remove it");
  StandAnalysis stand;
  const json& stands = object_member(in, value, "stand", "stands");
  if (!stands.is_boolean()) in.fail("stand.stands", "must be true or false", "write true or false");
  stand.stands = stands.get<bool>();
  stand.friction = in.number(object_member(in, value, "stand", "friction"), "stand.friction");
  if (value.contains("interfaces")) {
    const json& interfaces = value["interfaces"];
    if (!interfaces.is_array()) in.fail("stand.interfaces", "must be an array", "write it as [{...}, ...]");
    for (size_t k = 0; k < interfaces.size(); ++k) {
      const std::string element = "stand.interfaces[" + std::to_string(k) + "]";
      if (!interfaces[k].is_object()) in.fail(element, "must be an object", "write it so");
      StandAnalysis::InterfaceForce force;
      force.a = integer(in, object_member(in, interfaces[k], element, "a"), element + ".a", 0, std::numeric_limits<int>::max());
      force.b = integer(in, object_member(in, interfaces[k], element, "b"), element + ".b", 0, std::numeric_limits<int>::max());
      force.resultant = point3(in, object_member(in, interfaces[k], element, "resultant"), element + ".resultant");
      force.point = point3(in, object_member(in, interfaces[k], element, "point"), element + ".point");
      const json& corners = object_member(in, interfaces[k], element, "corner_forces");
      if (!corners.is_array()) in.fail(element + ".corner_forces", "must be an array", "write [[fn, ft1, ft2], ...]");
      force.corner_forces.resize(static_cast<Eigen::Index>(corners.size()), 3);
      for (size_t c = 0; c < corners.size(); ++c)
        force.corner_forces.row(static_cast<Eigen::Index>(c)) =
            point3(in, corners[c], element + ".corner_forces[" + std::to_string(c) + "]").transpose();
      stand.interfaces.push_back(std::move(force));
    }
  }
  if (value.contains("failing_blocks"))
    stand.failing_blocks = index_list(in, value["failing_blocks"], "stand.failing_blocks",
                                      std::numeric_limits<int>::max(), "blocks", 0);
  if (value.contains("smallest_friction"))
    stand.smallest_friction = in.number(value["smallest_friction"], "stand.smallest_friction");
  if (value.contains("load")) {
    const json& load = value["load"];
    if (!load.is_object()) in.fail("stand.load", "must be an object", "write it with `voussoir stand --load-block`");
    stand.load_block = integer(in, object_member(in, load, "stand.load", "block"), "stand.load.block", 0,
                               std::numeric_limits<int>::max());
    stand.load = point3(in, object_member(in, load, "stand.load", "force"), "stand.load.force");
    stand.load_factor = in.number(object_member(in, load, "stand.load", "factor"), "stand.load.factor");
    const json& status = object_member(in, load, "stand.load", "status");
    if (!status.is_string()) in.fail("stand.load.status", "must be a string", "write \"bounded\", \"unbounded\", \"above cap\" or \"does not stand\"");
    stand.load_status = status.get<std::string>();
  }
  return stand;
}

json direction_field_to_json(const DirectionFieldSamples& field) {
  json points = json::array(), singularities = json::array();
  for (Eigen::Index k = 0; k < field.points.rows(); ++k) points.push_back({field.points(k, 0), field.points(k, 1)});
  for (const auto& s : field.singularities)
    singularities.push_back({{"point", {s.point.x(), s.point.y()}}, {"index", s.index_numerator}});
  return {{"symmetry", field.symmetry},
          {"points", std::move(points)},
          {"angles", std::vector<double>(field.angles.data(), field.angles.data() + field.angles.size())},
          {"singularities", std::move(singularities)}};
}

json block_assembly_to_json(const BlockAssembly& assembly) {
  json points = json::array(), blocks = json::array(), interfaces = json::array();
  for (Eigen::Index p = 0; p < assembly.points.rows(); ++p)
    points.push_back({assembly.points(p, 0), assembly.points(p, 1), assembly.points(p, 2)});
  for (const auto& block : assembly.blocks)
    blocks.push_back({{"faces", block.faces},
                      {"cells", block.cells},
                      {"support", block.support},
                      {"volume", block.volume},
                      {"mass", block.mass},
                      {"centroid", {block.centroid.x(), block.centroid.y(), block.centroid.z()}}});
  for (const auto& interface : assembly.interfaces)
    interfaces.push_back({{"a", interface.a}, {"b", interface.b}, {"polygon", interface.polygon}});
  return {{"points", std::move(points)},     {"blocks", std::move(blocks)},
          {"interfaces", std::move(interfaces)}, {"thickness", assembly.thickness},
          {"density", assembly.density},       {"pattern", assembly.pattern}};
}

json stand_analysis_to_json(const StandAnalysis& stand) {
  auto vec = [](const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); };
  json interfaces = json::array();
  for (const auto& force : stand.interfaces) {
    json corners = json::array();
    for (Eigen::Index c = 0; c < force.corner_forces.rows(); ++c)
      corners.push_back({force.corner_forces(c, 0), force.corner_forces(c, 1), force.corner_forces(c, 2)});
    interfaces.push_back({{"a", force.a}, {"b", force.b}, {"resultant", vec(force.resultant)},
                          {"point", vec(force.point)}, {"corner_forces", std::move(corners)}});
  }
  json out = {{"stands", stand.stands},
              {"friction", stand.friction},
              {"interfaces", std::move(interfaces)},
              {"failing_blocks", stand.failing_blocks},
              {"smallest_friction", stand.smallest_friction}};
  if (stand.load_block >= 0)
    out["load"] = {{"block", stand.load_block}, {"force", vec(stand.load)}, {"factor", stand.load_factor},
                   {"status", stand.load_status}};
  return out;
}

namespace {

template <class Path>
long long compas_key(const Reader& in, const json& value, const Path& element) {
  if (!value.is_number_integer() || value.get<long long>() < 0)
    in.fail(path_text(element), "is not a COMPAS key (an integer >= 0)", "write it again with `voussoir import-compas`, or remove \"compas\"");
  return value.get<long long>();
}

std::vector<long long> compas_keys(const Reader& in, const json& value, const std::string& element) {
  if (!value.is_array()) in.fail(element, "must be an array of keys", "write it as [k, ...]");
  std::vector<long long> keys;
  keys.reserve(value.size());
  for (size_t k = 0; k < value.size(); ++k)
    keys.push_back(compas_key(in, value[k], ElementPath{element.c_str(), static_cast<long long>(k)}));
  return keys;
}

const json& compas_object(const Reader& in, const json& record, const char* name) {
  static const json empty = json::object();
  if (!record.contains(name)) return empty;
  if (!record[name].is_object()) in.fail(std::string("compas.") + name, "must be an object", "write it as { ... }");
  return record[name];
}

}  // namespace

void check_vertex_thickness(const Reader& in, const Eigen::VectorXd& thickness) {
  for (Eigen::Index v = 0; v < thickness.size(); ++v)
    if (thickness(v) < 0)
      in.fail("thickness[" + std::to_string(v) + "]", "is negative (" + std::to_string(thickness(v)) + ")",
              "give every vertex a thickness >= 0 (0: no self-weight there)");
}

void check_self_weight_loads_have_loads(const Reader& in, const Eigen::VectorXd& loads) {
  if (loads.size() == 0)
    in.fail("self_weight_loads", "is given without \"loads\" (it is the self-weight part of them)",
            "remove \"self_weight_loads\", or give the \"loads\" it was written with");
}

CompasDiagramRecord parse_compas_record(const Reader& in, const json& value) {
  if (!value.is_object())
    in.fail("compas", "must be an object (the COMPAS keys and attributes of an imported diagram)",
            "write it with `voussoir import-compas`, or remove it");
  CompasDiagramRecord record;
  auto text = [&](const char* name) {
    if (!value.contains(name)) return std::string();
    if (!value[name].is_string()) in.fail(std::string("compas.") + name, "must be a string", "write it as \"...\"");
    return value[name].get<std::string>();
  };
  record.dtype = text("dtype");
  record.name = text("name");
  record.guid = text("guid");
  record.vertex_keys = compas_keys(in, object_member(in, value, "compas", "vertex_keys"), "compas.vertex_keys");
  for (size_t k = 1; k < record.vertex_keys.size(); ++k)
    if (record.vertex_keys[k] <= record.vertex_keys[k - 1])
      in.fail("compas.vertex_keys[" + std::to_string(k) + "]", "is not above the key before it",
              "list the vertex keys in ascending order, each once");
  record.face_keys = compas_keys(in, object_member(in, value, "compas", "face_keys"), "compas.face_keys");
  if (value.contains("other_faces")) {
    const json& faces = value["other_faces"];
    if (!faces.is_array()) in.fail("compas.other_faces", "must be an array", "write it as [{...}, ...]");
    for (size_t f = 0; f < faces.size(); ++f) {
      const std::string element = "compas.other_faces[" + std::to_string(f) + "]";
      if (!faces[f].is_object()) in.fail(element, "must be {\"key\", \"vertices\", \"loaded\"}", "write it so");
      CompasDiagramRecord::OtherFace face;
      face.key = compas_key(in, object_member(in, faces[f], element, "key"), element + ".key");
      face.vertices = compas_keys(in, object_member(in, faces[f], element, "vertices"), element + ".vertices");
      if (face.vertices.size() < 3) in.fail(element + ".vertices", "has fewer than 3 vertices", "give at least 3 keys");
      const json& loaded = object_member(in, faces[f], element, "loaded");
      if (!loaded.is_boolean()) in.fail(element + ".loaded", "must be true or false", "write it so");
      face.loaded = loaded.get<bool>();
      record.other_faces.push_back(std::move(face));
    }
  }
  record.attributes = compas_object(in, value, "attributes");
  record.default_vertex_attributes = compas_object(in, value, "default_vertex_attributes");
  record.default_edge_attributes = compas_object(in, value, "default_edge_attributes");
  record.default_face_attributes = compas_object(in, value, "default_face_attributes");
  record.vertex_attributes = compas_object(in, value, "vertex_attributes");
  record.edge_attributes = compas_object(in, value, "edge_attributes");
  record.face_attributes = compas_object(in, value, "face_attributes");
  auto counter = [&](const char* name) {
    if (!value.contains(name)) return -1LL;
    if (!value[name].is_number_integer() || value[name].get<long long>() < -1)
      in.fail(std::string("compas.") + name, "is not an integer >= -1", "write it as COMPAS does, or remove it");
    return value[name].get<long long>();
  };
  record.max_vertex = counter("max_vertex");
  record.max_face = counter("max_face");
  return record;
}

json compas_record_to_json(const CompasDiagramRecord& record) {
  json other_faces = json::array();
  for (const auto& face : record.other_faces)
    other_faces.push_back({{"key", face.key}, {"vertices", face.vertices}, {"loaded", face.loaded}});
  json out = {{"dtype", record.dtype},
              {"name", record.name},
              {"vertex_keys", record.vertex_keys},
              {"face_keys", record.face_keys},
              {"other_faces", std::move(other_faces)},
              {"attributes", record.attributes},
              {"default_vertex_attributes", record.default_vertex_attributes},
              {"default_edge_attributes", record.default_edge_attributes},
              {"default_face_attributes", record.default_face_attributes},
              {"vertex_attributes", record.vertex_attributes},
              {"edge_attributes", record.edge_attributes},
              {"face_attributes", record.face_attributes},
              {"max_vertex", record.max_vertex},
              {"max_face", record.max_face}};
  if (!record.guid.empty()) out["guid"] = record.guid;
  return out;
}

}  // namespace voussoir::scene_reading
