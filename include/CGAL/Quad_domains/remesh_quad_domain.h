// The quad remesh: every rectangle of the domain sampled at its integer points, each sample
// located in the parametrized triangles and interpolated on the surface. Samples on a side are
// made once for both rectangles and those at a corner once at the node, so the remesh is
// watertight and pure quad, and its irregular vertices are the domain's corners of valence
// other than 4. Samples of folded quads are then moved a little, on the surface, until the
// quads unfold (those at crossings of two separatrices too; singular corners stay where they
// are). Samples on an unglued side (the mesh's boundary) interpolate the boundary
// vertices along it and never move, so the remesh's boundary lies on the input's.
#ifndef CGAL_QUAD_DOMAINS_REMESH_QUAD_DOMAIN_H
#define CGAL_QUAD_DOMAINS_REMESH_QUAD_DOMAIN_H

#include <CGAL/Quad_domains/Interpolation_domain.h>
#include <CGAL/Quad_domains/Quad_domain.h>
#include <CGAL/Quad_domains/internal/Parametrization_locator.h>
#include <CGAL/Quad_domains/measure_quad_mesh.h>
#include <CGAL/Quad_domains/parametrize_over_quad_domain.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Quad_domains {

/// \ingroup PkgQuadDomainsRef
/// What `remesh_quad_domain()` did besides sampling.
struct Remesh_statistics
{
  /// Samples moved off their integer point (within 0.45 units of it along u and v, maybe
  /// across a glued side; never those on unglued sides, and at a corner only a crossing of two
  /// separatrices inside the surface, on no crease) to unfold the quads around them.
  std::size_t moved_samples = 0;
  /// Quads whose four samples, in the chart of the quad's rectangle (across a glued side for a
  /// sample made from the rectangle there), are not a counter-clockwise convex quadrilateral:
  /// folded in the parameter domain (only moved samples can make one).
  std::size_t folded_in_domain = 0;
  /// Samples whose integer point lies in no parametrized triangle, each taken from the nearest
  /// one instead: where the smoothed map does not cover the domain (0 when it is onto). Around
  /// a singular corner such a gap leaves a quad there opened to nearly 180 degrees, or folded.
  std::size_t unmapped_samples = 0;
};

namespace internal {

// A sample of the remesh: the integer point of a rectangle it was made at, and how far it has
// moved from there (which may take it across a side). Samples on the boundary and at the
// corners that are not crossings stay there.
struct Sample_site
{
  std::size_t rectangle = 0;
  double i = 0, j = 0;
  double du = 0, dv = 0;
  bool fixed = false;
};

// The unit square of the domain that a quad of the remesh samples: its rectangle, the integer
// point of its corner (i, j), and its vertices, the samples at (i, j), (i + 1, j),
// (i + 1, j + 1) and (i, j + 1).
struct Remesh_cell
{
  std::size_t rectangle = 0;
  double i = 0, j = 0;
  std::array<std::size_t, 4> vertices{};
};

// Where sample `s` lies in the frame of rectangle `r`, for the quad of `r` that has it at the
// integer point `at`: its own point if it was made from `r` there, else carried across the side
// of its rectangle that lands its integer point on `at`.
inline std::array<double, 2> sample_in_rectangle(const Quad_domain& domain, const Sample_site& s, std::size_t r,
                                                 const std::array<double, 2>& at)
{
  if(s.fixed || (s.rectangle == r && s.i == at[0] && s.j == at[1])) return {{at[0] + (s.fixed ? 0 : s.du), at[1] + (s.fixed ? 0 : s.dv)}};
  auto lands_on_at = [&](const std::array<double, 2>& q) { return std::abs(q[0] - at[0]) + std::abs(q[1] - at[1]) < 1e-6; };
  // Across one side (a sample of a side or a corner of r), or two (a corner sample made from
  // the rectangle diagonally across its node).
  for(unsigned k = 0; k < 4; ++k) {
    const Domain_side side{s.rectangle, k};
    if(!domain.is_glued(side)) continue;
    const Domain_side next = domain.glued(side);
    const std::array<double, 2> q = domain.across(side, s.i, s.j);
    if(next.rectangle == r && lands_on_at(q)) return domain.across(side, s.i + s.du, s.j + s.dv);
    for(unsigned l = 0; l < 4; ++l) {
      const Domain_side second{next.rectangle, l};
      if(l == next.side || !domain.is_glued(second) || domain.glued(second).rectangle != r) continue;
      if(!lands_on_at(domain.across(second, q[0], q[1]))) continue;
      const std::array<double, 2> moved = domain.across(side, s.i + s.du, s.j + s.dv);
      return domain.across(second, moved[0], moved[1]);
    }
  }
  return at; // not reached for samples of a side or a corner of r
}

// Whether node `n` is a crossing of two separatrices inside the surface, on no crease, with four
// rectangles around it: the remesh's vertex there may move off the integer point.
template <class PolygonMesh>
bool is_movable_node(const Separatrix_graph<PolygonMesh>& graph, const Quad_domain& domain, std::size_t n)
{
  if(graph.node(n).kind != Node_kind::crossing || domain.is_boundary_node(n) || domain.node_valence(n) != 4) return false;
  for(std::size_t dart : graph.rotation(n))
    if(graph.separatrix(graph.arc(dart / 2).separatrix).on_crease) return false;
  return true;
}

// How far the samples of `cell` are from folding in the chart of its rectangle: the least sine
// of the turn at its four corners, positive where they make a counter-clockwise convex
// quadrilateral (as quad_fold_margin() measures a quad in 3D).
inline double domain_fold_margin(const Quad_domain& domain, const Remesh_cell& cell, const std::vector<Sample_site>& site)
{
  std::array<std::array<double, 2>, 4> p;
  const double offsets[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for(unsigned k = 0; k < 4; ++k)
    p[k] = sample_in_rectangle(domain, site[cell.vertices[k]], cell.rectangle, {{cell.i + offsets[k][0], cell.j + offsets[k][1]}});
  double margin = 1;
  for(unsigned k = 0; k < 4; ++k) {
    const auto &a = p[k], &b = p[(k + 1) % 4], &c = p[(k + 2) % 4];
    const double u[2] = {b[0] - a[0], b[1] - a[1]}, v[2] = {c[0] - b[0], c[1] - b[1]};
    const double length = std::sqrt((u[0] * u[0] + u[1] * u[1]) * (v[0] * v[0] + v[1] * v[1]));
    margin = (std::min)(margin, length > 0 ? (u[0] * v[1] - u[1] * v[0]) / length : -1.0);
  }
  return margin;
}

inline bool is_convex_in_domain(const Quad_domain& domain, const Remesh_cell& cell, const std::vector<Sample_site>& site)
{
  return domain_fold_margin(domain, cell, site) > 0;
}

// The points of the face `f` of `mesh`, a quad.
template <class Remesh>
std::array<typename Remesh::Point, 4> quad_points(const Remesh& mesh, typename Remesh::Face_index f)
{
  std::array<typename Remesh::Point, 4> p;
  std::size_t n = 0;
  for(auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) p[n++ % 4] = mesh.point(v);
  return p;
}

// The folds of the quads of `mesh`: first bow ties in 3D and quads folded in the domain (the
// folds a remesh must not have), then the other quads with a corner turned against their normal.
template <class Remesh>
std::array<std::size_t, 2> count_folds(const Remesh& mesh, const Quad_domain& domain, const std::vector<Remesh_cell>& cells,
                                       const std::vector<Sample_site>& site)
{
  std::array<std::size_t, 2> n{{0, 0}};
  for(auto f : mesh.faces()) {
    const auto p = quad_points(mesh, f);
    if(is_bow_tie(p) || !is_convex_in_domain(domain, cells[std::size_t(f)], site)) ++n[0];
    else if(!(quad_fold_margin(p) > 0)) ++n[1];
  }
  return n;
}

// Moves samples of folded quads within 0.45 units of their integer point (across a side if
// need be), on the surface as the parametrization places them, so that the quads around them
// unfold: folded quads by measure_quad_mesh()'s two tests, a corner turned against the quad's
// normal and a bow tie. Each such sample in turn goes to the best position of a grid over its
// reach, then of finer steps around that: the fewest folded quads around it (in 3D, and in the
// domain: is_convex_in_domain()), then the margins in either (quad_fold_margin(),
// domain_fold_margin()): the widest least one, or with `floor` > 0 the least sum of squared
// shortfalls below `floor`, which can widen several quads at once; if that is better than where
// it is. The samples tried are
// those of folded quads, then also those of up to two rings of quads around them when no move
// helps. Returns the number of samples moved.
template <class Remesh, class Hit, class SurfacePoint>
std::size_t unfold_quads(Remesh& mesh, const Quad_domain& domain, const Parametrization_locator& locator,
                         const std::vector<Remesh_cell>& cells, std::vector<Sample_site>& site, std::vector<Hit>& hit,
                         const SurfacePoint& surface_point, double floor)
{
  typedef typename Remesh::Vertex_index Vertex;
  typedef typename Remesh::Face_index Face;
  auto turn = [&](Face f) { return quad_fold_margin(quad_points(mesh, f)); };
  // Fewer folded quads around v, in 3D or in the domain, then by the margins of both (by the
  // margin in 3D alone, a quad could trade its fold in 3D for one in the domain): the least one,
  // or with a floor, the sum of their squared shortfalls below it.
  auto around = [&](Vertex v) {
    std::pair<std::size_t, double> s{0, floor > 0 ? 0 : 1};
    for(Face f : CGAL::faces_around_target(mesh.halfedge(v), mesh)) {
      if(f == Remesh::null_face()) continue;
      const double t = turn(f), d = domain_fold_margin(domain, cells[std::size_t(f)], site);
      s.first += (t > 0 ? 0 : 1) + (d > 0 ? 0 : 1);
      if(floor > 0) s.second -= (t < floor ? (floor - t) * (floor - t) : 0) + (d < floor ? (floor - d) * (floor - d) : 0);
      else s.second = (std::min)({s.second, t, d});
    }
    return s;
  };
  auto better = [](const std::pair<std::size_t, double>& a, const std::pair<std::size_t, double>& b) {
    return a.first < b.first || (a.first == b.first && a.second > b.second + 1e-12);
  };
  const double reach = 0.45, steps[] = {0.1, 0.05, 0.025};
  const double s2 = std::sqrt(0.5);
  const double directions[8][2] = {{1, 0}, {s2, s2}, {0, 1}, {-s2, s2}, {-1, 0}, {-s2, -s2}, {0, -1}, {s2, -s2}};
  std::vector<char> moved(mesh.number_of_vertices(), 0);
  unsigned ring = 0;
  for(int sweep = 0; sweep < 50; ++sweep) {
    std::vector<Face> folded;
    for(Face f : mesh.faces())
      if(!(turn(f) > 0) || !is_convex_in_domain(domain, cells[std::size_t(f)], site)) folded.push_back(f);
    if(folded.empty()) break;
    // The samples to try: those of the folded quads, widened by `ring` rings of quads.
    std::vector<char> tried(mesh.number_of_vertices(), 0);
    std::vector<Vertex> todo;
    for(Face f : folded)
      for(Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        if(!tried[std::size_t(v)]) {
          tried[std::size_t(v)] = 1;
          todo.push_back(v);
        }
    for(unsigned k = 0; k < ring; ++k) {
      const std::size_t n = todo.size();
      for(std::size_t x = 0; x < n; ++x)
        for(Face f : CGAL::faces_around_target(mesh.halfedge(todo[x]), mesh))
          if(f != Remesh::null_face())
            for(Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
              if(!tried[std::size_t(v)]) {
                tried[std::size_t(v)] = 1;
                todo.push_back(v);
              }
    }
    bool improved = false;
    for(Vertex v : todo) {
      Sample_site& s = site[std::size_t(v)];
      if(s.fixed) continue;
      std::pair<std::size_t, double> best = around(v);
      Sample_site best_site = s;
      Hit best_hit = hit[std::size_t(v)];
      auto consider = [&](double du, double dv) {
        Sample_site x = s;
        x.du = (std::min)((std::max)(du, -reach), reach);
        x.dv = (std::min)((std::max)(dv, -reach), reach);
        if(x.du == s.du && x.dv == s.dv) return;
        const Domain_point p = domain.settled({s.rectangle, s.i + x.du, s.j + x.dv});
        const auto& size = domain.rectangle(p.rectangle).size;
        if(p.u < 0 || p.v < 0 || p.u > double(size[0]) || p.v > double(size[1])) return;
        const Hit h = locator.locate(p.rectangle, p.u, p.v);
        if(!h.found || h.depth < -1e-9) return; // only inside the parametrized surface
        mesh.point(v) = surface_point(h);
        const Sample_site kept = s;
        s = x;
        const auto score = around(v);
        s = kept;
        if(better(score, best)) {
          best = score;
          best_site = x;
          best_hit = h;
        }
      };
      // A grid over the whole reach, then finer steps around the best of it.
      for(int a = -3; a <= 3; ++a)
        for(int b = -3; b <= 3; ++b) consider(reach * a / 3.0, reach * b / 3.0);
      for(double step : steps)
        for(const auto& d : directions) consider(best_site.du + step * d[0], best_site.dv + step * d[1]);
      mesh.point(v) = surface_point(best_hit);
      if(best_site.du != s.du || best_site.dv != s.dv) {
        s = best_site;
        hit[std::size_t(v)] = best_hit;
        moved[std::size_t(v)] = 1;
        improved = true;
      }
    }
    if(improved) ring = 0;
    else if(++ring > 2) break;
  }
  return std::size_t(std::count(moved.begin(), moved.end(), char(1)));
}

// unfold_quads() with each floor from the integer points: each is a greedy local search, and
// none unties every quad that another does. Keeps the outcome with the fewest bow ties and quads
// folded in the domain, then the fewest other folded quads (count_folds()), then the fewest
// samples moved; returns that number.
template <class Remesh, class Hit, class SurfacePoint>
std::size_t unfold_quads_by_every_floor(Remesh& mesh, const Quad_domain& domain, const Parametrization_locator& locator,
                                        const std::vector<Remesh_cell>& cells, std::vector<Sample_site>& site,
                                        std::vector<Hit>& hit, const SurfacePoint& surface_point)
{
  typedef std::tuple<std::vector<typename Remesh::Point>, std::vector<Sample_site>, std::vector<Hit>> State;
  auto state = [&] {
    State x{{}, site, hit};
    for(auto v : mesh.vertices()) std::get<0>(x).push_back(mesh.point(v));
    return x;
  };
  auto restore = [&](const State& x) {
    for(auto v : mesh.vertices()) mesh.point(v) = std::get<0>(x)[std::size_t(v)];
    site = std::get<1>(x);
    hit = std::get<2>(x);
  };
  const State start = state();
  State best;
  std::tuple<std::size_t, std::size_t, std::size_t> least{std::numeric_limits<std::size_t>::max(), 0, 0};
  for(double floor : {0.0, 0.1, 0.3, 0.5, 0.8}) {
    restore(start);
    const std::size_t moved = unfold_quads(mesh, domain, locator, cells, site, hit, surface_point, floor);
    const std::array<std::size_t, 2> folds = count_folds(mesh, domain, cells, site);
    const std::tuple<std::size_t, std::size_t, std::size_t> outcome{folds[0], folds[1], moved};
    if(outcome < least) {
      least = outcome;
      best = state();
    }
  }
  restore(best);
  return std::get<2>(least);
}

// The samples on the unglued sides, on the input's boundary: each between the two boundary
// vertices along the side whose positions bracket it (the smoothing keeps those vertices on
// the side), in the triangle of M that holds their edge; fixed, so that the unfolding never
// moves them off the boundary. `sample[r][i * (h + 1) + j]` is the vertex at (i, j) of rectangle r.
template <class PolygonMesh, class VertexPointMap, class Vertex, class Hit>
void place_boundary_samples(const Separatrix_graph<PolygonMesh>& graph, const VertexPointMap& vpm, const Quad_domain& domain,
                            const Quad_domain_parametrization& parametrization,
                            const std::vector<std::vector<Vertex>>& sample, std::vector<Hit>& hit,
                            std::vector<Sample_site>& site)
{
  const PolygonMesh& mesh = graph.mesh();
  const auto& index = graph.indices();
  std::vector<std::vector<std::size_t>> triangles_of_face(index.face_bound());
  for(std::size_t t = 0; t < parametrization.triangles.size(); ++t)
    triangles_of_face[parametrization.triangles[t].face].push_back(t);
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 4; ++k) {
      if(domain.is_glued({r, k})) continue;
      const Quad_domain::Rectangle& rect = domain.rectangle(r);
      const std::size_t length = rect.size[k % 2], h = rect.size[1];
      // The side's halfedges from corner k to corner k + 1, the rectangle on their left.
      auto chain = graph.arc(rect.darts[k] / 2).halfedges;
      if(!Separatrix_graph<PolygonMesh>::is_forward_dart(rect.darts[k])) {
        std::reverse(chain.begin(), chain.end());
        for(auto& e : chain) e = opposite(e, mesh);
      }
      const std::array<double, 2> a = domain.corner_point(r, k), b = domain.corner_point(r, k + 1);
      const double direction[2] = {(b[0] - a[0]) / double(length), (b[1] - a[1]) / double(length)};
      // The position along the side of each vertex of the chain; by arc length for a vertex
      // whose point is not in this rectangle (there should be none but the corners).
      std::vector<double> at(chain.size() + 1, 0.0), arc(chain.size() + 1, 0.0);
      for(std::size_t i = 0; i < chain.size(); ++i)
        arc[i + 1] = arc[i] + std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, source(chain[i], mesh)), get(vpm, target(chain[i], mesh)))));
      at.back() = double(length);
      for(std::size_t i = 1; i < chain.size(); ++i) {
        const Domain_point& p = parametrization.vertex_points[index(source(chain[i], mesh))];
        at[i] = p.rectangle == r    ? (p.u - a[0]) * direction[0] + (p.v - a[1]) * direction[1]
                : arc.back() > 0 ? double(length) * arc[i] / arc.back() : 0.0;
      }
      std::size_t i = 0;
      for(std::size_t step = 0; step <= length; ++step) {
        const double x = double(step);
        while(i + 1 < chain.size() && at[i + 1] <= x) ++i;
        const double span = at[i + 1] - at[i];
        const double lambda = span > 0 ? (std::min)(1.0, (std::max)(0.0, (x - at[i]) / span)) : 0.0;
        const std::size_t from = index(source(chain[i], mesh)), to = index(target(chain[i], mesh));
        Hit best;
        for(std::size_t t : triangles_of_face[index(face(chain[i], mesh))]) {
          const auto& tv = parametrization.triangles[t].vertices;
          if(std::find(tv.begin(), tv.end(), from) == tv.end() || std::find(tv.begin(), tv.end(), to) == tv.end()) continue;
          best.found = true;
          best.depth = 0;
          best.triangle = t;
          for(unsigned c = 0; c < 3; ++c) best.weights[c] = tv[c] == from ? 1 - lambda : tv[c] == to ? lambda : 0.0;
        }
        if(!best.found) continue; // left to the locator
        const double u = a[0] + x * direction[0], v = a[1] + x * direction[1];
        const std::size_t s = std::size_t(std::llround(u)) * (h + 1) + std::size_t(std::llround(v));
        hit[std::size_t(sample[r][s])] = best;
        site[std::size_t(sample[r][s])] = Sample_site{r, std::round(u), std::round(v), 0, 0, true};
      }
    }
}

} // namespace internal

/// \ingroup PkgQuadDomainsRef
/// Writes into `remesh` (replaced) the quad mesh of `domain` at its integer sizes: one
/// vertex per integer point of the domain, one quad per unit square of each rectangle, placed
/// on the surface by `parametrization`. Its faces get a property `"f:rectangle"` (the
/// rectangle they sample). A sample that falls in no triangle (next to a fold of the
/// parametrization) takes the nearest point of the nearest one, within half a unit; throws
/// `std::runtime_error` when there is none, leaving `remesh` as it was. Where the map is
/// stretched unevenly within a unit square, four samples can make a folded quad (a reflex corner
/// or a bow tie, see `measure_quad_mesh()`); the samples of such quads are then moved a little
/// off their integer points, still on the surface as `parametrization` places them, until the
/// quads unfold or no move helps (`Remesh_statistics::moved_samples`). On a mesh with
/// boundaries, the samples on unglued sides interpolate the boundary vertices along the side
/// and are never moved: the remesh's boundary loops lie on the input's, one for one.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{unfold_quads}
///     \cgalParamDescription{whether to move samples to unfold quads; if `false`, every sample is at its integer point}
///     \cgalParamType{bool}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh of `graph`}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::vertex_descriptor` as key type and a CGAL `Point_3` as value type}
///     \cgalParamDefault{the mesh's points\, `get_const_property_map(CGAL::vertex_point\, graph.mesh())`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class PolygonMesh, class Point_3, class NamedParameters = CGAL::parameters::Default_named_parameters>
Remesh_statistics remesh_quad_domain(const Separatrix_graph<PolygonMesh>& graph, const Quad_domain& domain,
                        const Quad_domain_parametrization& parametrization, CGAL::Surface_mesh<Point_3>& remesh,
                        const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef CGAL::Surface_mesh<Point_3> Remesh;
  typedef typename Remesh::Vertex_index Remesh_vertex;
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel::Vector_3 Vector_3;
  const PolygonMesh& mesh = graph.mesh();
  const auto& index = graph.indices();
  const auto vpm = internal::vertex_point_map(mesh, np);
  const auto by_index = index.vertices_by_index(mesh);
  auto point_of = [&](std::size_t vertex_index) { return get(vpm, by_index[vertex_index]); };

  Remesh out; // `remesh` is written only when it is whole
  auto rectangle_of_face = out.template add_property_map<typename Remesh::Face_index, std::size_t>("f:rectangle", 0).first;

  // The vertices first: one per node, one per integer point inside an arc (made from the
  // rectangle on the left of its forward dart, from its source to its target), one per integer
  // point inside a rectangle. `sample[r][i * (h + 1) + j]` is the vertex at (i, j) of rectangle
  // r, so a point on a side or at a corner is the same vertex from every rectangle there.
  std::vector<Remesh_vertex> node_vertex(graph.number_of_nodes());
  for(std::size_t n = 0; n < graph.number_of_nodes(); ++n) node_vertex[n] = out.add_vertex();
  std::vector<std::vector<Remesh_vertex>> arc_samples(graph.number_of_arcs());
  for(std::size_t a = 0; a < graph.number_of_arcs(); ++a) {
    // Its size from either rectangle; an arc on the boundary has one only.
    const Domain_side s = domain.side_of_dart(domain.side_of_dart(2 * a).rectangle != Quad_domain::none ? 2 * a : 2 * a + 1);
    const std::size_t steps = domain.rectangle(s.rectangle).size[s.side % 2];
    arc_samples[a].push_back(node_vertex[graph.arc(a).source_node]);
    for(std::size_t t = 1; t < steps; ++t) arc_samples[a].push_back(out.add_vertex());
    arc_samples[a].push_back(node_vertex[graph.arc(a).target_node]);
  }
  std::vector<std::vector<Remesh_vertex>> sample(domain.number_of_rectangles());
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r) {
    const Quad_domain::Rectangle& rect = domain.rectangle(r);
    const long w = long(rect.size[0]), h = long(rect.size[1]);
    auto on_side = [&](unsigned k, long t) {
      const std::size_t dart = rect.darts[k];
      const std::vector<Remesh_vertex>& s = arc_samples[dart / 2];
      return Separatrix_graph<PolygonMesh>::is_forward_dart(dart) ? s[std::size_t(t)] : s[s.size() - 1 - std::size_t(t)];
    };
    std::vector<Remesh_vertex>& grid = sample[r];
    grid.resize(std::size_t((w + 1) * (h + 1)));
    for(long i = 0; i <= w; ++i)
      for(long j = 0; j <= h; ++j) {
        Remesh_vertex& v = grid[std::size_t(i * (h + 1) + j)];
        if(j == 0) v = on_side(0, i);
        else if(i == w) v = on_side(1, j);
        else if(j == h) v = on_side(2, w - i);
        else if(i == 0) v = on_side(3, h - j);
        else v = out.add_vertex();
      }
  }

  // Every sample on the surface: in the best triangle of M for it from any rectangle it is a
  // point of (Parametrization_locator).
  const Interpolation_domains domains(domain);
  const internal::Parametrization_locator locator(domains, parametrization);
  std::vector<typename internal::Parametrization_locator::Hit> hit(out.number_of_vertices());
  std::vector<internal::Sample_site> site(out.number_of_vertices());
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r) {
    const long w = long(domain.rectangle(r).size[0]), h = long(domain.rectangle(r).size[1]);
    for(long i = 0; i <= w; ++i)
      for(long j = 0; j <= h; ++j) {
        const std::size_t v = std::size_t(sample[r][std::size_t(i * (h + 1) + j)]);
        const auto x = locator.locate(r, double(i), double(j));
        if(!x.better_than(hit[v])) continue;
        hit[v] = x;
        site[v] = internal::Sample_site{r, double(i), double(j), 0, 0, (i == 0 || i == w) && (j == 0 || j == h)};
      }
  }
  // A crossing of two separatrices inside the surface may move like the samples of sides: its
  // four rectangles make a flat chart around it, and it is no corner of the mesh or of a crease.
  for(std::size_t n = 0; n < graph.number_of_nodes(); ++n)
    site[std::size_t(node_vertex[n])].fixed = !internal::is_movable_node(graph, domain, n);
  internal::place_boundary_samples(graph, vpm, domain, parametrization, sample, hit, site);
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r) {
    const long h = long(domain.rectangle(r).size[1]);
    for(std::size_t k = 0; k < sample[r].size(); ++k)
      if(!hit[std::size_t(sample[r][k])].found) {
        std::ostringstream m;
        m << "remesh: the point (" << k / std::size_t(h + 1) << ", " << k % std::size_t(h + 1) << ") of rectangle " << r
          << " lies in no parametrized triangle";
        throw std::runtime_error(m.str());
      }
  }
  auto surface_point = [&](const typename internal::Parametrization_locator::Hit& x) {
    const auto& t = parametrization.triangles[x.triangle].vertices;
    Vector_3 p = NULL_VECTOR;
    for(unsigned c = 0; c < 3; ++c) p = p + x.weights[c] * (point_of(t[c]) - CGAL::ORIGIN);
    return CGAL::ORIGIN + p;
  };
  for(auto v : out.vertices()) out.point(v) = surface_point(hit[std::size_t(v)]);
  Remesh_statistics statistics;
  for(auto v : out.vertices()) statistics.unmapped_samples += hit[std::size_t(v)].depth < -1e-9 ? 1 : 0;

  std::vector<internal::Remesh_cell> cells; // per face
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r) {
    const Quad_domain::Rectangle& rect = domain.rectangle(r);
    const long w = long(rect.size[0]), h = long(rect.size[1]);
    auto grid = [&](long i, long j) { return sample[r][std::size_t(i * (h + 1) + j)]; };
    for(long i = 0; i < w; ++i)
      for(long j = 0; j < h; ++j) {
        const auto f = out.add_face(grid(i, j), grid(i + 1, j), grid(i + 1, j + 1), grid(i, j + 1));
        if(f == Remesh::null_face()) {
          std::ostringstream m;
          m << "remesh: the quad (" << i << ", " << j << ") of rectangle " << r << " would make the remesh non-manifold";
          throw std::runtime_error(m.str());
        }
        rectangle_of_face[f] = r;
        cells.push_back(internal::Remesh_cell{r, double(i), double(j),
                                              {{std::size_t(grid(i, j)), std::size_t(grid(i + 1, j)), std::size_t(grid(i + 1, j + 1)), std::size_t(grid(i, j + 1))}}});
      }
  }
  if(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::unfold_quads), true))
    statistics.moved_samples = internal::unfold_quads_by_every_floor(out, domain, locator, cells, site, hit, surface_point);
  for(auto f : out.faces())
    statistics.folded_in_domain += internal::is_convex_in_domain(domain, cells[std::size_t(f)], site) ? 0 : 1;
  remesh = std::move(out);
  return statistics;
}

} // namespace Quad_domains
} // namespace CGAL

#endif
