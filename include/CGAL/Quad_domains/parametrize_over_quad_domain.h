// The parametrization of the mesh over the abstract domain (Sec. 4.3): the triangle mesh M
// obtained by splitting each quad along its shorter diagonal, each patch mapped onto its
// rectangle with its boundary fixed (corners to corners, sides by arc length, or at their
// class's mean fractions where the class runs through grids of quads, which are then mapped by
// their grids) and its interior by mean value coordinates (CGAL's Surface_mesh_parameterization). Positive weights on a
// convex border give a one-to-one map (Floater), triangles with three corners on one side
// aside (flat in any such map). Where rounding or a degenerate input quad still folds the map,
// the patch falls back to Tutte's barycentric map (uniform weights, which depend on no geometry).
#ifndef CGAL_QUAD_DOMAINS_PARAMETRIZE_OVER_QUAD_DOMAIN_H
#define CGAL_QUAD_DOMAINS_PARAMETRIZE_OVER_QUAD_DOMAIN_H

#include <CGAL/Quad_domains/Quad_domain.h>
#include <CGAL/Quad_domains/parameters.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Barycentric_mapping_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/properties.h>

#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Quad_domains {

/// \ingroup PkgQuadDomainsRef
/// A triangle of M (half of a quad of the input). Where it lies in the domain follows from the
/// domain points of its vertices (`Interpolation_domains::lay()`).
struct Parametrized_triangle
{
  std::array<std::size_t, 3> vertices{}; ///< vertex indices of the input mesh (`Separatrix_graph::indices()`), counter-clockwise
  std::size_t face = 0;                 ///< the quad it is half of, by face index
};

/// \ingroup PkgQuadDomainsRef
/// A parametrization of the input mesh over a `Quad_domain` (Sec. 4.1): a domain point per
/// vertex, interpolated linearly over the triangles of M in their interpolation domains.
struct Quad_domain_parametrization
{
  std::vector<Parametrized_triangle> triangles; ///< the triangles of M, patch by patch
  /// Per input vertex index, its domain point (initially, a vertex on a side or at a corner is
  /// given in the rectangle of least index among those around it).
  std::vector<Domain_point> vertex_points;
  /// The rectangles whose mean value map folded a triangle, mapped by Tutte's barycentric map instead.
  std::vector<std::size_t> fallback_rectangles;
  /// The rectangles mapped by their grid of the input's quads: those whose two classes of sides
  /// pass through such grids alone (all of them on the input's own layout).
  std::vector<std::size_t> grid_rectangles;
};

namespace internal {

// CGAL 5.5.1's get_error_message() lacks the line for ERROR_NO_TOPOLOGICAL_BALL, so from there
// on it names the next code's error ("no one-to-one mapping" for a failed solve).
inline const char* parameterization_error(Surface_mesh_parameterization::Error_code code)
{
  namespace SMP = Surface_mesh_parameterization;
  switch(code) {
  case SMP::OK: return "success";
  case SMP::ERROR_EMPTY_MESH: return "the patch is empty";
  case SMP::ERROR_NON_TRIANGULAR_MESH: return "the patch is not triangulated";
  case SMP::ERROR_NO_TOPOLOGICAL_DISC: return "the patch is not a topological disc";
  case SMP::ERROR_BORDER_TOO_SHORT: return "the patch's border is too short for four corners";
  case SMP::ERROR_NON_CONVEX_BORDER: return "the four corners are not on the patch's border";
  case SMP::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM: return "the linear system could not be solved";
  default: return "the parameterizer failed";
  }
}

// Per vertex of the patch mesh `pm`, a bit for each side of the rectangle it lies on (corners
// on two, inner vertices on none), walking the border from `corner[0]`.
template <class Patch_mesh>
std::vector<unsigned> sides_of_vertices(const Patch_mesh& pm, const std::array<typename Patch_mesh::Vertex_index, 4>& corner,
                                        typename Patch_mesh::Halfedge_index border)
{
  typedef typename Patch_mesh::Halfedge_index Halfedge;
  std::vector<unsigned> sides(pm.number_of_vertices(), 0);
  Halfedge start = border;
  for(Halfedge h : CGAL::halfedges_around_face(border, pm))
    if(pm.target(h) == corner[0]) start = h;
  unsigned side = 0;
  for(Halfedge h : CGAL::halfedges_around_face(start, pm)) {
    const auto v = pm.target(h);
    const bool at_corner = std::find(corner.begin(), corner.end(), v) != corner.end();
    if(at_corner && v != corner[0]) ++side;
    sides[std::size_t(v)] |= 1u << (side % 4);
    if(at_corner) sides[std::size_t(v)] |= 1u << ((side + 3) % 4); // also on the side it ends
  }
  return sides;
}

// A border parameterizer for CGAL's fixed-border maps: the border of a patch onto the unit
// square, corner k to a corner of it (the square may come out turned or mirrored). Side k of the
// rectangle (from corner k to corner k + 1) puts its vertex i from corner k at `at[k][i]` of its
// length (internal::arc_positions()). A side is placed the same way from its two rectangles, so the map is
// continuous across it.
template <class Patch_mesh>
class Rectangle_border
{
  typedef typename Patch_mesh::Vertex_index Vertex;
  typedef typename Patch_mesh::Halfedge_index Halfedge;

public:
  Rectangle_border(const std::array<Vertex, 4>& corner, const std::array<std::vector<double>, 4>& at) : corner_(corner), at_(at) {}

  bool is_border_convex() const { return true; }

  template <class UV_map, class Index_map, class Parameterized_map>
  Surface_mesh_parameterization::Error_code parameterize(const Patch_mesh& pm, Halfedge border, UV_map uvmap, Index_map,
                                                         Parameterized_map vpmap) const
  {
    typedef typename boost::property_traits<UV_map>::value_type Point_2;
    Halfedge start = border;
    for(Halfedge h : CGAL::halfedges_around_face(border, pm))
      if(pm.source(h) == corner_[0]) start = h;
    if(pm.source(start) != corner_[0]) return Surface_mesh_parameterization::ERROR_NON_CONVEX_BORDER;
    // The walk meets the corners in the order 0, 1, 2, 3 or 0, 3, 2, 1; walked side s is then
    // the rectangle's side s, or side 3 - s backwards.
    std::vector<std::vector<Halfedge>> walked(1);
    for(Halfedge h : CGAL::halfedges_around_face(start, pm)) {
      walked.back().push_back(h);
      if(std::find(corner_.begin(), corner_.end(), pm.target(h)) != corner_.end() && pm.target(h) != corner_[0])
        walked.emplace_back();
    }
    if(walked.size() != 4 || walked[3].empty()) return Surface_mesh_parameterization::ERROR_NON_CONVEX_BORDER;
    const bool forward = pm.target(walked[0].back()) == corner_[1];
    for(std::size_t s = 0; s < 4; ++s) {
      const std::size_t n = walked[s].size();
      const std::vector<double>& at = at_[forward ? s : 3 - s];
      if(at.size() != n + 1) return Surface_mesh_parameterization::ERROR_BORDER_TOO_SHORT; // not the arc's edges
      for(std::size_t i = 0; i < n; ++i) {
        const double t = forward ? at[i] : 1.0 - at[n - i];
        const double x = s == 0 ? t : s == 1 ? 1.0 : s == 2 ? 1.0 - t : 0.0;
        const double y = s == 0 ? 0.0 : s == 1 ? t : s == 2 ? 1.0 : 1.0 - t;
        put(uvmap, pm.source(walked[s][i]), Point_2(x, y));
        put(vpmap, pm.source(walked[s][i]), true);
      }
    }
    return Surface_mesh_parameterization::OK;
  }

private:
  std::array<Vertex, 4> corner_;
  std::array<std::vector<double>, 4> at_;
};

// Maps the triangulated patch `pm` onto the unit square, `corner[k]` to corner k, its sides as
// `at` says (Rectangle_border), by mean value coordinates; by Tutte's barycentric map when that folds or flattens a triangle (`fallback`
// set), other than those with three corners on one side (`sides`), which are flat in any such
// map, or when a triangle of the patch has zero area in 3D. Both solve with a sparse LU factorization: CGAL's default iterative solver does not
// always converge. Throws `std::runtime_error` with `what` and CGAL's reason when both fail.
template <class Patch_mesh, class UV_map>
void map_patch_to_square(Patch_mesh& pm, const std::array<typename Patch_mesh::Vertex_index, 4>& corner,
                         const std::array<std::vector<double>, 4>& at, typename Patch_mesh::Halfedge_index border,
                         const std::vector<unsigned>& sides, UV_map uvmap, bool& fallback, const std::string& what)
{
  namespace SMP = CGAL::Surface_mesh_parameterization;
  typedef typename CGAL::Eigen_sparse_matrix<double>::EigenType Eigen_matrix;
  typedef CGAL::Eigen_solver_traits<Eigen::SparseLU<Eigen_matrix, Eigen::COLAMDOrdering<int>>> Solver;
  typedef Rectangle_border<Patch_mesh> Border;
  const Border square(corner, at);
  // Every triangle counter-clockwise in the frame of corners 0, 1 and 3.
  auto one_to_one = [&]() {
    const auto o = uvmap[corner[0]], x = uvmap[corner[1]], y = uvmap[corner[3]];
    const double mirror = CGAL::to_double((x.x() - o.x()) * (y.y() - o.y()) - (x.y() - o.y()) * (y.x() - o.x())) > 0 ? 1 : -1;
    for(auto f : pm.faces()) {
      const auto h = pm.halfedge(f);
      if((sides[std::size_t(pm.source(h))] & sides[std::size_t(pm.target(h))] & sides[std::size_t(pm.target(pm.next(h)))]) != 0)
        continue; // on one side of the square
      const auto a = uvmap[pm.source(h)], b = uvmap[pm.target(h)], c = uvmap[pm.target(pm.next(h))];
      const double area = CGAL::to_double((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
      if(!(mirror * area > 0)) return false;
    }
    return true;
  };
  // Mean value weights are undefined at a triangle of zero area (CGAL asserts on it).
  bool degenerate = false;
  for(auto f : pm.faces()) {
    const auto h = pm.halfedge(f);
    degenerate = degenerate || CGAL::collinear(pm.point(pm.source(h)), pm.point(pm.target(h)), pm.point(pm.target(pm.next(h))));
  }
  SMP::Error_code status = SMP::OK;
  if(!degenerate) status = SMP::parameterize(pm, SMP::Mean_value_coordinates_parameterizer_3<Patch_mesh, Border, Solver>(square), border, uvmap);
  fallback = degenerate || status != SMP::OK || !one_to_one();
  if(!fallback) return;
  status = SMP::parameterize(pm, SMP::Barycentric_mapping_parameterizer_3<Patch_mesh, Border, Solver>(square), border, uvmap);
  if(status != SMP::OK) throw std::runtime_error(what + ": " + parameterization_error(status));
}

// The patch of `rect` as a grid of the input's quads, when it is one (a patch with no singular
// vertex inside, as every patch of an unsimplified layout is): per input vertex index its point
// (i / n, j / m) of the unit square, for column i and row j of the n by m grid, walking row by
// row from corner 0; empty when the walk leaves the patch, meets a face twice, gives a vertex
// two points or does not cover the patch.
template <class PolygonMesh>
std::unordered_map<std::size_t, std::array<double, 2>> grid_of_patch(const Separatrix_graph<PolygonMesh>& graph,
                                                                          const Quad_domain::Rectangle& rect,
                                                                          std::size_t patch_faces)
{
  const PolygonMesh& mesh = graph.mesh();
  std::array<std::size_t, 4> count;
  for(unsigned k = 0; k < 4; ++k) count[k] = graph.arc(rect.darts[k] / 2).halfedges.size();
  std::unordered_map<std::size_t, std::array<std::size_t, 2>> grid;
  if(count[0] != count[2] || count[1] != count[3] || count[0] * count[1] != patch_faces) return {};
  std::unordered_set<std::size_t> seen;
  auto put = [&](typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, std::size_t i, std::size_t j) {
    const auto inserted = grid.emplace(graph.indices()(v), std::array<std::size_t, 2>{{i, j}});
    return inserted.second || inserted.first->second == std::array<std::size_t, 2>{{i, j}};
  };
  auto row = graph.dart_halfedge(rect.darts[0]);
  for(std::size_t j = 0; j < count[1]; ++j) {
    auto h = row;
    for(std::size_t i = 0; i < count[0]; ++i) {
      if(is_border(h, mesh) || graph.patch_of_face(face(h, mesh)) != rect.patch || degree(face(h, mesh), mesh) != 4 ||
         !seen.insert(graph.indices()(face(h, mesh))).second)
        return {};
      const auto h1 = next(h, mesh), h2 = next(h1, mesh);
      if(!put(source(h, mesh), i, j) || !put(target(h, mesh), i + 1, j) || !put(target(h1, mesh), i + 1, j + 1) ||
         !put(target(h2, mesh), i, j + 1))
        return {};
      if(i + 1 < count[0]) h = next(opposite(h1, mesh), mesh);
    }
    if(j + 1 < count[1]) row = opposite(next(next(row, mesh), mesh), mesh);
  }
  // The walk's corners are the rectangle's.
  const std::array<std::array<std::size_t, 2>, 4> corner{{{{0, 0}}, {{count[0], 0}}, {{count[0], count[1]}}, {{0, count[1]}}}};
  for(unsigned k = 0; k < 4; ++k) {
    const auto it = grid.find(graph.indices()(source(graph.dart_halfedge(rect.darts[k]), mesh)));
    if(it == grid.end() || it->second != corner[k]) return {};
  }
  std::unordered_map<std::size_t, std::array<double, 2>> unit;
  for(const auto& g : grid) unit.emplace(g.first, std::array<double, 2>{{double(g.second[0]) / double(count[0]), double(g.second[1]) / double(count[1])}});
  return unit;
}

// grid_of_patch() of every rectangle of `domain` (empty for a patch that is not a grid).
template <class PolygonMesh>
std::vector<std::unordered_map<std::size_t, std::array<double, 2>>> grids_of_patches(const Separatrix_graph<PolygonMesh>& graph,
                                                                                    const Quad_domain& domain)
{
  std::vector<std::size_t> patch_faces(graph.number_of_patches(), 0);
  for(auto f : faces(graph.mesh())) ++patch_faces[graph.patch_of_face(f)];
  std::vector<std::unordered_map<std::size_t, std::array<double, 2>>> grids;
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r)
    grids.push_back(grid_of_patch(graph, domain.rectangle(r), patch_faces[domain.rectangle(r).patch]));
  return grids;
}

// Per arc, where the vertices of its sides go: fractions of its length from its source, per
// vertex in the arc's order. An arc of a class that `grid_class` marks (there every side has the
// same number of edges, grids' sides) takes, at vertex i, the mean over the class's sides of
// their arc-length fractions at i, the sides turned alike (a rectangle's opposite sides run the
// same way, a grid's columns across it); every other arc its own arc-length fractions. Each side
// by its own arc length would shear a strip whose two long sides differ (an inner and an outer
// curve); equal steps would ignore how the edges' lengths vary along it. A class whose sides
// cannot be turned alike, or differ in number of edges, is placed in equal steps.
template <class PolygonMesh, class VertexPointMap>
std::vector<std::vector<double>> arc_positions(const Separatrix_graph<PolygonMesh>& graph, const Quad_domain& domain,
                                               const std::vector<bool>& grid_class, const VertexPointMap& vpm)
{
  typedef Separatrix_graph<PolygonMesh> Graph;
  const PolygonMesh& mesh = graph.mesh();
  const std::size_t arcs = graph.number_of_arcs();
  std::vector<std::vector<double>> fraction(arcs);
  for(std::size_t a = 0; a < arcs; ++a) {
    std::vector<double>& f = fraction[a];
    f.assign(1, 0.0);
    for(auto h : graph.arc(a).halfedges)
      f.push_back(f.back() + std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, source(h, mesh)), get(vpm, target(h, mesh))))));
    const double total = f.back();
    for(std::size_t i = 0; i < f.size(); ++i) f[i] = total > 0 ? f[i] / total : double(i) / double(f.size() - 1);
  }
  std::vector<bool> averaged(arcs, false);
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 4; ++k)
      if(grid_class[domain.side_class({r, k})]) averaged[domain.rectangle(r).darts[k] / 2] = true;
  // Pairs of arcs that are opposite sides of a rectangle, and whether they run alike (+1): along
  // u, side 0 runs as its dart and side 2 against it; along v, side 1 as its dart, side 3 against.
  std::vector<std::vector<std::pair<std::size_t, int>>> turned_alike(arcs);
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 2; ++k) {
      const std::size_t d0 = domain.rectangle(r).darts[k], d2 = domain.rectangle(r).darts[k + 2];
      const int relation = (Graph::is_forward_dart(d0) ? 1 : -1) * (Graph::is_forward_dart(d2) ? -1 : 1);
      turned_alike[d0 / 2].emplace_back(d2 / 2, relation);
      turned_alike[d2 / 2].emplace_back(d0 / 2, relation);
    }
  std::vector<int> sign(arcs, 0); // per arc, +1 or -1: whether it runs as its class's first arc
  std::vector<std::vector<double>> position = fraction;
  for(std::size_t a0 = 0; a0 < arcs; ++a0) {
    if(!averaged[a0] || sign[a0] != 0) continue;
    // The arcs joined to a0 (its class), each turned as a0 runs.
    std::vector<std::size_t> members, stack(1, a0);
    bool consistent = true;
    sign[a0] = 1;
    while(!stack.empty()) {
      const std::size_t a = stack.back();
      stack.pop_back();
      members.push_back(a);
      for(const auto& [b, relation] : turned_alike[a]) {
        consistent = consistent && fraction[b].size() == fraction[a].size();
        if(sign[b] == 0) {
          sign[b] = sign[a] * relation;
          stack.push_back(b);
        } else {
          consistent = consistent && sign[b] == sign[a] * relation;
        }
      }
    }
    const std::size_t n = fraction[a0].size() - 1;
    std::vector<double> mean(n + 1, 0.0);
    for(std::size_t i = 0; i <= n && consistent; ++i) {
      for(std::size_t a : members) mean[i] += sign[a] > 0 ? fraction[a][i] : 1.0 - fraction[a][n - i];
      mean[i] /= double(members.size());
    }
    for(std::size_t a : members) {
      const std::size_t m = fraction[a].size() - 1;
      for(std::size_t i = 0; i <= m; ++i)
        position[a][i] = !consistent ? double(i) / double(m) : sign[a] > 0 ? mean[i] : 1.0 - mean[n - i];
    }
  }
  return position;
}

} // namespace internal

/// \ingroup PkgQuadDomainsRef
/// Whether every patch of `graph` (the rectangles of `domain`) is a grid of the input's quads,
/// with no singular vertex inside, as on the input's own layout: `parametrize_over_quad_domain()`
/// then maps each by its grid.
template <class PolygonMesh>
bool every_patch_is_a_grid(const Separatrix_graph<PolygonMesh>& graph, const Quad_domain& domain)
{
  const auto grids = internal::grids_of_patches(graph, domain);
  return !grids.empty() && std::none_of(grids.begin(), grids.end(), [](const auto& g) { return g.empty(); });
}

/// \ingroup PkgQuadDomainsRef
/// The initial parametrization of Sec. 4.3 of the mesh of `graph` over `domain` (sized). Where
/// every rectangle with a side in a class of sides (`Quad_domain::side_class()`) is a grid of the
/// input's quads (no singular vertex inside, as every patch of the input's own layout), vertex i
/// of each of the class's sides goes to the mean of their arc-length fractions at i; every other
/// side goes by its own arc length. A grid whose two classes are so placed is mapped by its grid
/// at those fractions (`Quad_domain_parametrization::grid_rectangles`: all of them on the input's
/// own layout); every other patch by mean value coordinates with its border so placed, or by
/// Tutte's barycentric map where those fold a triangle
/// (`Quad_domain_parametrization::fallback_rectangles`). Throws `std::runtime_error` naming the
/// patch when it is not a disk with its four corners on its border.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh of `graph`}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::vertex_descriptor` as key type and a CGAL `Point_3` as value type}
///     \cgalParamDefault{the mesh's points\, `get_const_property_map(CGAL::vertex_point\, graph.mesh())`}
///   \cgalParamNEnd
///   \cgalParamNBegin{grid_patches}
///     \cgalParamDescription{whether patches that are grids of the input's quads are mapped by their
///       grids where their classes of sides pass through grids alone, those sides at the classes'
///       mean arc-length fractions; `false` maps every patch by mean value coordinates, each side by
///       its own arc length (the paper's single-patch map)}
///     \cgalParamType{bool}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Quad_domain_parametrization parametrize_over_quad_domain(const Separatrix_graph<PolygonMesh>& graph,
                                                         const Quad_domain& domain,
                                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef boost::graph_traits<PolygonMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  const PolygonMesh& mesh = graph.mesh();
  const auto& index = graph.indices();
  const auto vpm = internal::vertex_point_map(mesh, np);
  typedef typename boost::property_traits<decltype(vpm)>::value_type Point_3;
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel Kernel;
  typedef typename Kernel::Point_2 Point_2;
  typedef CGAL::Surface_mesh<Point_3> Patch_mesh;
  typedef typename Patch_mesh::Vertex_index Patch_vertex;

  CGAL_precondition(domain.number_of_rectangles() == 0 || domain.rectangle(0).size[0] > 0);
  const std::size_t none = Quad_domain::none;

  // Corners of faces (halfedge h: the corner at target(h) in face(h)) that lie in the same
  // wedge between separatrix edges: the vertices of the patch cut open along the graph.
  std::vector<std::size_t> wedge(index.halfedge_bound());
  std::iota(wedge.begin(), wedge.end(), std::size_t(0));
  auto find = [&wedge](std::size_t x) {
    while(wedge[x] != x) x = wedge[x] = wedge[wedge[x]];
    return x;
  };
  for(halfedge_descriptor h : halfedges(mesh)) {
    if(is_border(h, mesh)) continue;
    const halfedge_descriptor across = opposite(next(h, mesh), mesh); // the next corner around target(h)
    if(is_border(across, mesh) || graph.arc_of_halfedge(next(h, mesh)) != none) continue;
    wedge[find(index(h))] = find(index(across));
  }

  Quad_domain_parametrization result;
  result.vertex_points.assign(index.vertex_bound(), Domain_point{none, 0, 0});

  std::vector<std::vector<face_descriptor>> faces_of_patch(graph.number_of_patches());
  for(face_descriptor f : faces(mesh)) faces_of_patch[graph.patch_of_face(f)].push_back(f);
  std::vector<std::size_t> local(index.halfedge_bound(), none); // wedge root -> patch mesh vertex

  // A side's points are shared by its two rectangles, so each side is placed one way from both,
  // and a rectangle's opposite sides alike (else the map shears it): per class of sides (Sec.
  // 4.6), where every rectangle with a side in it is a grid, at the class's mean arc-length
  // fractions (arc_positions()); by arc length otherwise. A grid is mapped by its grid, at
  // those fractions, when both its classes are such; else like any other patch.
  std::vector<std::unordered_map<std::size_t, std::array<double, 2>>> grids(domain.number_of_rectangles());
  if(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::grid_patches), true))
    grids = internal::grids_of_patches(graph, domain);
  std::vector<bool> grid_class(domain.number_of_side_classes(), true);
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 2; ++k)
      if(grids[r].empty()) grid_class[domain.side_class({r, k})] = false;
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r)
    if(!grid_class[domain.side_class({r, 0})] || !grid_class[domain.side_class({r, 1})]) grids[r].clear();
  const std::vector<std::vector<double>> position = internal::arc_positions(graph, domain, grid_class, vpm);
  // Side k of `rect` from corner k: where its vertices go.
  auto side_positions = [&](const Quad_domain::Rectangle& rect, unsigned k) {
    const std::size_t d = rect.darts[k];
    std::vector<double> at = position[d / 2];
    if(!Separatrix_graph<PolygonMesh>::is_forward_dart(d)) {
      std::reverse(at.begin(), at.end());
      for(double& x : at) x = 1.0 - x;
    }
    return at;
  };
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r) {
    const Quad_domain::Rectangle& rect = domain.rectangle(r);
    std::ostringstream name;
    name << "parametrization of patch " << rect.patch << " (rectangle " << r << ") failed";
    Patch_mesh pm;
    std::vector<std::size_t> global; // patch mesh vertex -> input vertex index
    std::vector<std::size_t> used_roots;
    auto vertex_of_corner = [&](halfedge_descriptor h) {
      std::size_t& l = local[find(index(h))];
      if(l == none) {
        l = std::size_t(pm.add_vertex(get(vpm, target(h, mesh))));
        global.push_back(index(target(h, mesh)));
        used_roots.push_back(find(index(h)));
      }
      return Patch_vertex(static_cast<typename Patch_mesh::size_type>(l));
    };
    std::vector<std::size_t> triangle_face;
    for(face_descriptor f : faces_of_patch[rect.patch]) {
      const halfedge_descriptor h0 = halfedge(f, mesh), h1 = next(h0, mesh), h2 = next(h1, mesh), h3 = next(h2, mesh);
      const Patch_vertex a = vertex_of_corner(h0), b = vertex_of_corner(h1), c = vertex_of_corner(h2), d = vertex_of_corner(h3);
      // Along the shorter diagonal.
      const bool ac = CGAL::squared_distance(pm.point(a), pm.point(c)) <= CGAL::squared_distance(pm.point(b), pm.point(d));
      const bool added = ac ? pm.add_face(a, b, c) != Patch_mesh::null_face() && pm.add_face(a, c, d) != Patch_mesh::null_face()
                            : pm.add_face(a, b, d) != Patch_mesh::null_face() && pm.add_face(b, c, d) != Patch_mesh::null_face();
      if(!added) {
        std::ostringstream m;
        m << "patch " << rect.patch << " is not a disk once cut along the separatrices (at face " << index(f) << ")";
        throw std::runtime_error(m.str());
      }
      triangle_face.push_back(index(f));
      triangle_face.push_back(index(f));
    }
    // The corners of the rectangle: the wedge of the face left of each side's first halfedge.
    std::array<Patch_vertex, 4> corner;
    for(unsigned k = 0; k < 4; ++k) corner[k] = vertex_of_corner(prev(graph.dart_halfedge(rect.darts[k]), mesh));
    typename Patch_mesh::Halfedge_index border;
    for(auto h : pm.halfedges())
      if(pm.is_border(h)) {
        border = h;
        break;
      }
    if(border == typename Patch_mesh::Halfedge_index()) throw std::runtime_error(name.str() + ": the patch has no border");
    for(const Patch_vertex c : corner)
      if(!pm.is_border(c)) throw std::runtime_error(name.str() + ": a corner is not on the patch's border");
    const std::vector<unsigned> sides = internal::sides_of_vertices(pm, corner, border);
    auto uvmap = pm.template add_property_map<Patch_vertex, Point_2>("v:uv").first;
    if(!grids[r].empty()) {
      const std::vector<double> along_u = side_positions(rect, 0), along_v = side_positions(rect, 1);
      for(Patch_vertex v : pm.vertices()) {
        const std::array<double, 2>& uv = grids[r].at(global[std::size_t(v)]);
        const std::size_t i = std::size_t(std::lround(uv[0] * double(along_u.size() - 1)));
        const std::size_t j = std::size_t(std::lround(uv[1] * double(along_v.size() - 1)));
        uvmap[v] = Point_2(along_u[i], along_v[j]);
      }
      result.grid_rectangles.push_back(r);
    } else {
      bool fallback = false;
      std::array<std::vector<double>, 4> at;
      for(unsigned k = 0; k < 4; ++k) at[k] = side_positions(rect, k);
      internal::map_patch_to_square(pm, corner, at, border, sides, uvmap, fallback, name.str());
      if(fallback) result.fallback_rectangles.push_back(r);
    }

    // The parameterizer's square may be turned or mirrored: bring corner k to corner k of the
    // unit square, then scale to the rectangle's size.
    const Point_2 o = uvmap[corner[0]], x = uvmap[corner[1]], y = uvmap[corner[3]];
    const double w = double(rect.size[0]), hgt = double(rect.size[1]);
    auto frame = [&](const Point_2& p) -> std::array<double, 2> {
      const double px = CGAL::to_double(p.x() - o.x()), py = CGAL::to_double(p.y() - o.y());
      const double u = px * CGAL::to_double(x.x() - o.x()) + py * CGAL::to_double(x.y() - o.y());
      const double v = px * CGAL::to_double(y.x() - o.x()) + py * CGAL::to_double(y.y() - o.y());
      return {u * w, v * hgt};
    };
    std::size_t t = 0;
    for(auto f : pm.faces()) {
      Parametrized_triangle tri;
      tri.face = triangle_face[t++];
      unsigned i = 0;
      for(auto v : CGAL::vertices_around_face(pm.halfedge(f), pm)) tri.vertices[i++] = global[std::size_t(v)];
      result.triangles.push_back(tri);
    }
    for(Patch_vertex v : pm.vertices()) {
      Domain_point& p = result.vertex_points[global[std::size_t(v)]];
      if(p.rectangle == none) {
        const std::array<double, 2> uv = frame(uvmap[v]);
        p = Domain_point{r, uv[0], uv[1]};
      }
    }
    for(std::size_t root : used_roots) local[root] = none;
  }
  return result;
}

} // namespace Quad_domains
} // namespace CGAL

#endif
