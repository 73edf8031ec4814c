#include "core/compas/compas_force_export.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <unordered_map>

#include "core/compas/compas_defaults.h"
#include "core/compas/compas_force_keys.h"
#include "core/compas/compas_keys.h"
#include "core/input_error.h"
#include "core/scene_io.h"

namespace voussoir {
namespace {

using nlohmann::ordered_json;
using namespace compas_files;

// Appends a member under a key the object does not hold yet: ordered_json's
// operator[] searches the keys one by one, quadratic over a table of 10^5
// (export --force of a 103k-vertex grid took 2 minutes).
void append_member(ordered_json& object, const std::string& key, ordered_json value) {
  auto& members = object.get_ref<ordered_json::object_t&>();
  static_cast<ordered_json::object_t::Container&>(members).emplace_back(key, std::move(value));
}

void check_force_diagram(const Scene& scene, const ForceDiagramTopology& topology, const std::string& source) {
  const ForceDiagram& diagram = *scene.force_diagram;
  if (diagram.vertices.rows() != topology.num_dual_vertices())
    throw InputError(source, "force_diagram.vertices",
                     "has " + std::to_string(diagram.vertices.rows()) + " vertices where the form diagram's dual has " +
                         std::to_string(topology.num_dual_vertices()) + " (one per face and open-edge chain)",
                     "run `voussoir horizontal` on the scene again");
  for (int e = 0; e < scene.num_edges(); ++e)
    if (diagram.edges.row(e) != topology.dual_edges.row(e))
      throw InputError(source, "force_diagram.edges[" + std::to_string(e) + "]",
                       "is not the dual of edges[" + std::to_string(e) +
                           "] (from the face left of it to the face on its right): the form changed since",
                       "run `voussoir horizontal` on the scene again");
}

// The scene with a record that fits and, outside every chain of open edges
// that has none, the unloaded face compas_tna's update_boundaries adds.
Scene scene_with_boundary_faces(const Scene& scene, const ForceDiagramTopology& topology, int* added) {
  Scene out = scene;
  if (!compas_record_fits(scene)) {
    CompasDiagramRecord record;
    record.dtype = kFormDiagramType;
    record.name = "FormDiagram";
    record.vertex_keys.resize(static_cast<size_t>(scene.num_vertices()));
    std::iota(record.vertex_keys.begin(), record.vertex_keys.end(), 0LL);
    record.face_keys.resize(scene.faces.size());
    std::iota(record.face_keys.begin(), record.face_keys.end(), 0LL);
    out.compas = std::move(record);
  }
  CompasDiagramRecord& record = *out.compas;
  const std::vector<long long> keys = dual_vertex_face_keys(out, record, topology);
  long long max_face = record.max_face;
  for (long long key : record.face_keys) max_face = std::max(max_face, key);
  for (const auto& face : record.other_faces) max_face = std::max(max_face, face.key);
  for (int c = 0; c < topology.num_chains; ++c) {
    if (keys[topology.num_faces + c] >= 0) continue;
    CompasDiagramRecord::OtherFace face;
    face.key = ++max_face;
    for (int v : chain_outer_walk(out, topology, c)) face.vertices.push_back(record.vertex_keys[v]);
    record.other_faces.push_back(std::move(face));
    ++*added;
  }
  record.max_face = max_face;
  return out;
}

// Around unsupported vertex i the duals of its edges, each from the face left
// of i -> j to the face on its right: clockwise, as compas_tna's dual faces run.
std::vector<std::vector<int>> dual_faces(const Scene& scene, const ForceDiagramTopology& topology,
                                         std::vector<int>* face_vertex, const std::string& source) {
  std::vector<std::unordered_map<int, int>> next(static_cast<size_t>(scene.num_vertices()));
  const std::vector<bool> supported = scene.supported_mask();
  for (int e = 0; e < scene.num_edges(); ++e) {
    if (!topology.in_form[e]) continue;
    const int i = scene.edges(e, 0), j = scene.edges(e, 1);
    const int left = topology.dual_edges(e, 0), right = topology.dual_edges(e, 1);
    if (!supported[i]) next[i][left] = right;
    if (!supported[j]) next[j][right] = left;
  }
  std::vector<std::vector<int>> faces;
  for (int i = 0; i < scene.num_vertices(); ++i) {
    if (next[i].empty()) continue;
    int start = next[i].begin()->first;
    for (const auto& [from, to] : next[i]) start = std::min(start, from);
    std::vector<int> face = {start};
    for (int at = start;;) {
      const auto it = next[i].find(at);
      if (it == next[i].end() || face.size() > next[i].size())
        throw InputError(source, "vertices[" + std::to_string(i) + "]",
                         "has faces that do not close around it, so its force polygon does not close",
                         "give the vertex a closed fan of faces, or support it");
      at = it->second;
      if (at == start) break;
      face.push_back(at);
    }
    if (face.size() != next[i].size())
      throw InputError(source, "vertices[" + std::to_string(i) + "]",
                       "has faces in more than one fan around it (a pinched vertex)",
                       "split the vertex, or support it");
    faces.push_back(std::move(face));
    face_vertex->push_back(i);
  }
  return faces;
}

// As compas_tna's angle_vectors_xy: 0 to 180 degrees.
double angle_deg(const Eigen::RowVector2d& a, const Eigen::RowVector2d& b) {
  return std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b)) * 180 / M_PI;
}

std::string force_text(const Scene& scene, const ForceDiagramTopology& topology, const std::vector<long long>& keys,
                       const std::vector<long long>& vertex_keys, CompasForceExportSummary& summary,
                       const std::string& source) {
  const ForceDiagram& diagram = *scene.force_diagram;
  std::vector<bool> used(keys.size(), false);
  ordered_json edgedata = ordered_json::object();
  std::map<EdgeKey, ordered_json> edge_entries;  // sorted as COMPAS lists its edges
  for (int e = 0; e < scene.num_edges(); ++e) {
    if (!topology.in_form[e]) continue;
    const int a = topology.dual_edges(e, 0), b = topology.dual_edges(e, 1);
    used[a] = used[b] = true;
    const Eigen::RowVector2d dual = diagram.vertices.row(b) - diagram.vertices.row(a);
    const Eigen::RowVector2d form =
        scene.vertices.row(scene.edges(e, 1)).head<2>() - scene.vertices.row(scene.edges(e, 0)).head<2>();
    const double angle = angle_deg(form, dual);
    edge_entries[make_edge_key(keys[a], keys[b])] = ordered_json{{"_l", dual.norm()}, {"_a", angle}};
  }
  ordered_json vertex = ordered_json::object();
  std::vector<int> order(keys.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int x, int y) { return keys[x] < keys[y]; });
  long long max_vertex = -1;
  for (int d : order) {
    if (!used[d]) continue;
    const Eigen::RowVector2d xy = compas_force_xy(diagram.vertices.row(d));
    append_member(vertex, std::to_string(keys[d]), ordered_json{{"x", xy(0)}, {"y", xy(1)}, {"z", 0.0}});
    max_vertex = std::max(max_vertex, keys[d]);
    ++summary.vertices;
  }
  std::vector<int> face_vertex;
  const std::vector<std::vector<int>> faces = dual_faces(scene, topology, &face_vertex, source);
  std::vector<int> face_order(faces.size());
  std::iota(face_order.begin(), face_order.end(), 0);
  std::sort(face_order.begin(), face_order.end(),
            [&](int x, int y) { return vertex_keys[face_vertex[x]] < vertex_keys[face_vertex[y]]; });
  ordered_json face = ordered_json::object(), facedata = ordered_json::object();
  long long max_face = -1;
  for (int f : face_order) {
    ordered_json corners = ordered_json::array();
    for (int d : faces[f]) corners.push_back(keys[d]);
    const long long key = vertex_keys[face_vertex[f]];
    append_member(face, std::to_string(key), std::move(corners));
    append_member(facedata, std::to_string(key), ordered_json::object());
    max_face = std::max(max_face, key);
  }
  for (auto& [key, attributes] : edge_entries) append_member(edgedata, edge_key_text(key), std::move(attributes));
  summary.faces = static_cast<int>(faces.size());
  summary.max_angle_deg =
      reciprocal_max_angle_deg(topology, scene.vertices.leftCols<2>(), diagram.vertices, scene.edges);
  summary.edges = static_cast<int>(edge_entries.size());

  ordered_json data = {{"attributes", {{"scale", 1.0}}},
                       {"default_vertex_attributes", {{"x", 0.0}, {"y", 0.0}, {"z", 0.0}, {"is_fixed", false}}},
                       {"default_edge_attributes", {{"lmin", 0.0}, {"lmax", 1e7}, {"_a", 0.0}}},
                       {"default_face_attributes", ordered_json::object()},
                       {"vertex", vertex},
                       {"face", face},
                       {"facedata", facedata},
                       {"edgedata", edgedata},
                       {"max_vertex", max_vertex},
                       {"max_face", max_face}};
  const ordered_json root = {{"dtype", kForceDiagramType},
                             {"data", data},
                             {"inheritance", {"compas_tna.diagrams/Diagram", "compas.datastructures/Mesh"}},
                             {"name", "ForceDiagram"}};
  return root.dump() + "\n";
}

}  // namespace

CompasFormAndForceTexts compas_texts_with_force(const Scene& scene, const std::string& source,
                                                CompasExportSummary* form_summary,
                                                CompasForceExportSummary* force_summary) {
  if (!scene.force_diagram)
    throw InputError(source, "force_diagram", "is missing: the scene has no force diagram to export",
                     "run `voussoir horizontal` (or bestfit) on the scene first");
  const ForceDiagramTopology topology = scene_force_topology(scene);
  check_force_diagram(scene, topology, source);
  CompasForceExportSummary summary;
  const Scene paired = scene_with_boundary_faces(scene, topology, &summary.boundary_faces);
  CompasFormAndForceTexts texts;
  texts.form = compas_text_from_scene(paired, source, form_summary);
  const std::vector<long long> keys = dual_vertex_face_keys(paired, *paired.compas, topology);
  texts.force = force_text(paired, topology, keys, paired.compas->vertex_keys, summary, source);
  if (force_summary) *force_summary = summary;
  return texts;
}

void write_compas_form_and_force(const Scene& scene, const std::string& source, const std::string& form_path,
                                 const std::string& force_path, CompasExportSummary* form_summary,
                                 CompasForceExportSummary* force_summary) {
  check_scene_finite(scene, source);
  const CompasFormAndForceTexts texts = compas_texts_with_force(scene, source, form_summary, force_summary);
  write_files_atomically({{form_path, texts.form}, {force_path, texts.force}});
}

}  // namespace voussoir
