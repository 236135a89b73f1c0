// Global smoothing of the parametrization over the domain (Sec. 4.4), in passes. Each pass
// partitions the domain into interpolation domains (Vertex domains first, then Edge, then Face
// for the rectangles left; those whose node or side lay on a domain's boundary for the most
// passes in a row first). A vertex with an edge of M into another domain stays; the others
// move inside their domain's chart and are mapped back, maybe into another rectangle. The
// energy is the conformal energy of Hormann and Greiner (MIPS), the one the paper smooths
// with; a move goes first towards the minimum of the Dirichlet energy (one sparse solve per
// domain), then vertex by vertex down the conformal energy. Every move is shortened until it
// folds no triangle and lowers the energy of the triangles laid in their interpolation
// domains, so the total never increases. Vertices on the mesh's boundary stay where the initial
// parametrization put them, on their unglued side at its arc length, and no move may take a
// vertex beyond an unglued side (there is nothing across).
#ifndef CGAL_QUAD_DOMAINS_SMOOTH_QUAD_DOMAIN_PARAMETRIZATION_H
#define CGAL_QUAD_DOMAINS_SMOOTH_QUAD_DOMAIN_PARAMETRIZATION_H

#include <CGAL/Quad_domains/Interpolation_domain.h>
#include <CGAL/Quad_domains/Quad_domain.h>
#include <CGAL/Quad_domains/internal/Crease_snaps.h>
#include <CGAL/Quad_domains/parameters.h>
#include <CGAL/Quad_domains/parametrize_over_quad_domain.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Quad_domains {

/// \ingroup PkgQuadDomainsRef
/// What the smoothing did.
struct Smoothing_statistics
{
  std::vector<double> energy; ///< the conformal energy (sum of area times (s1/s2 + s2/s1) / 2) before the first pass and after each pass
  /// Per pass, how many Vertex, Edge and Face domains its partition had.
  std::vector<std::array<std::size_t, 3>> partition;
  std::vector<std::size_t> free_vertices; ///< per pass, the vertices free to move
  std::size_t flipped_before = 0;         ///< triangles of negative area in the initial parametrization
  std::size_t flipped_after = 0;          ///< and after smoothing
  std::size_t unlaid = 0;                 ///< triangles whose corners share no interpolation domain (after smoothing)
  std::size_t moved_to_other_rectangle = 0; ///< vertices that ended in another rectangle
  std::size_t snapped_edges = 0;    ///< crease edges matched to a side of the domain (Sec. 4.5)
  std::size_t snapped_vertices = 0; ///< their vertices, pulled onto the sides' lines
  /// After smoothing, the largest distance (in units of the domain) of a snapped vertex to its side.
  double snap_residual = 0;
};

/// \ingroup PkgQuadDomainsRef
/// What `smooth_quad_domain_parametrization()` tells its `smoothing_progress` after each pass.
struct Smoothing_progress
{
  std::size_t pass = 0;   ///< the pass just done, from 1
  std::size_t passes = 0; ///< at most this many
  double energy = 0;      ///< the energy after it
  double seconds = 0;     ///< since the smoothing started
};

namespace internal {

// The choice of the partitions (Sec. 4.4): per node and per pair of glued sides, how many
// passes in a row it lay on the boundary of the interpolation domain that held it.
class Domain_partitioner
{
public:
  explicit Domain_partitioner(const Interpolation_domains& domains)
    : domains_(domains), on_boundary_(domains.size(), 0)
  {}

  // Per rectangle, the domain of the next pass's partition.
  std::vector<std::size_t> next(std::size_t pass, std::array<std::size_t, 3>& kinds)
  {
    const Quad_domain& d = domains_.quad_domain();
    std::vector<std::size_t> order(domains_.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    // Kind first (Vertex, Edge, Face), then the longest on a boundary, then a rotating order
    // so that ties are broken differently from pass to pass.
    auto rank = [&](std::size_t e) { return 2 - int(domains_[e].kind()); };
    auto rotated = [&](std::size_t e) { return (e * 2654435761u + pass * 40503u) % 1000003u; };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if(rank(a) != rank(b)) return rank(a) < rank(b);
      if(on_boundary_[a] != on_boundary_[b]) return on_boundary_[a] > on_boundary_[b];
      return rotated(a) < rotated(b);
    });
    std::vector<std::size_t> of_rectangle(d.number_of_rectangles(), Interpolation_domains::none);
    std::vector<char> chosen(domains_.size(), 0);
    kinds = {{0, 0, 0}};
    for(std::size_t e : order) {
      const Interpolation_domain& domain = domains_[e];
      if(!domain.is_injective()) continue;

      bool free = true;
      for(std::size_t i = 0; i < domain.number_of_pieces() && free; ++i)
        free = of_rectangle[domain.piece(i).rectangle] == Interpolation_domains::none;
      if(!free) continue;
      for(std::size_t i = 0; i < domain.number_of_pieces(); ++i) of_rectangle[domain.piece(i).rectangle] = e;
      chosen[e] = 1;
      ++kinds[std::size_t(rank(e))];
    }
    // A node is inside only its own Vertex domain; the line between two glued sides inside its
    // Edge domain and the Vertex domains of its two ends.
    for(std::size_t e = 0; e < domains_.size(); ++e) {
      const Interpolation_domain& domain = domains_[e];
      if(domain.kind() == Interpolation_domain::face) continue;
      bool inside = chosen[e] != 0;
      if(domain.kind() == Interpolation_domain::edge) {
        const Quad_domain::Rectangle& r = d.rectangle(domain.piece(0).rectangle);
        const unsigned k = domain.piece(0).anchor;
        for(std::size_t node : {r.corners[k], r.corners[(k + 1) % 4]}) {
          const std::size_t v = domains_.vertex_domain(node); // none at a boundary node
          inside = inside || (v != Interpolation_domains::none && chosen[v]);
        }
      }
      on_boundary_[e] = inside ? 0 : on_boundary_[e] + 1;
    }
    return of_rectangle;
  }

private:
  const Interpolation_domains& domains_;
  std::vector<std::size_t> on_boundary_;
};

} // namespace internal

/// \ingroup PkgQuadDomainsRef
/// Smooths `parametrization` (from `parametrize_over_quad_domain()` on the same graph and
/// domain) in `passes` passes at most, stopping earlier when three passes in a row lower the
/// energy by less than `tolerance` times it each, on average. Updates its vertex points.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh of `graph`}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::vertex_descriptor` as key type and a CGAL `Point_3` as value type}
///     \cgalParamDefault{the mesh's points\, `get_const_property_map(CGAL::vertex_point\, graph.mesh())`}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_handling}
///     \cgalParamDescription{feature snapping (Sec. 4.5) is on with `Feature_handling::snap` or
///       `Feature_handling::freeze`\, with the creases in `edge_is_constrained_map`: every crease
///       edge within `snapping_distance` of a side and along it is pulled onto the side's line;
///       the energy then counts their squared distances too}
///     \cgalParamType{`Feature_handling`}
///     \cgalParamDefault{`Feature_handling::none` (no snapping)}
///   \cgalParamNEnd
///   \cgalParamNBegin{edge_is_constrained_map}
///     \cgalParamDescription{the creases\, for feature snapping (see `feature_handling`)}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::edge_descriptor` as key type and `bool` as value type}
///     \cgalParamDefault{no crease: a constant map whose value is `false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{snapping_distance}
///     \cgalParamDescription{how far from a side\, in units of the domain\, a crease edge along it is
///       pulled onto the side's line (see `feature_handling`)}
///     \cgalParamType{double}
///     \cgalParamDefault{1 (one unit of the domain)}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothing_progress}
///     \cgalParamDescription{called after each pass}
///     \cgalParamType{a callable taking a `const Smoothing_progress&`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Smoothing_statistics smooth_quad_domain_parametrization(const Separatrix_graph<PolygonMesh>& graph, const Quad_domain& domain,
                                                        Quad_domain_parametrization& parametrization,
                                                        std::size_t passes = 50, double tolerance = 1e-4,
                                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef std::array<double, 2> P2;
  const PolygonMesh& mesh = graph.mesh();
  const auto vpm = internal::vertex_point_map(mesh, np);
  const auto by_index = graph.indices().vertices_by_index(mesh);
  const std::size_t none = Quad_domain::none;
  std::vector<Domain_point>& points = parametrization.vertex_points;
  const std::vector<Parametrized_triangle>& triangles = parametrization.triangles;
  const Interpolation_domains domains(domain);

  // The cotangents of the 3D angles: the Dirichlet energy of a triangle is
  // sum over corners c of cot(c) |opposite edge in the chart|^2 / 4. And each triangle's area
  // and the inverse of its edge vectors in a frame of its plane, for the Jacobian of the map.
  std::vector<std::array<double, 3>> cot(triangles.size());
  std::vector<double> area3(triangles.size(), 0);
  std::vector<std::array<double, 4>> inverse_edges(triangles.size(), {{0, 0, 0, 0}});
  std::vector<std::vector<std::size_t>> around(points.size()); // triangles of each vertex
  std::vector<std::vector<std::size_t>> neighbours(points.size());
  for(std::size_t t = 0; t < triangles.size(); ++t) {
    std::array<typename boost::property_traits<decltype(vpm)>::value_type, 3> q;
    for(unsigned c = 0; c < 3; ++c) q[c] = get(vpm, by_index[triangles[t].vertices[c]]);
    for(unsigned c = 0; c < 3; ++c) {
      const auto a = q[(c + 1) % 3] - q[c], b = q[(c + 2) % 3] - q[c];
      const double cross = std::sqrt(CGAL::to_double(CGAL::cross_product(a, b).squared_length()));
      cot[t][c] = cross > 0 ? CGAL::to_double(a * b) / cross : 0.0;
      const std::size_t v = triangles[t].vertices[c];
      around[v].push_back(t);
      neighbours[v].push_back(triangles[t].vertices[(c + 1) % 3]);
      neighbours[v].push_back(triangles[t].vertices[(c + 2) % 3]);
    }
  }
  for(std::size_t t = 0; t < triangles.size(); ++t) {
    const auto p0 = get(vpm, by_index[triangles[t].vertices[0]]);
    const auto e1 = get(vpm, by_index[triangles[t].vertices[1]]) - p0, e2 = get(vpm, by_index[triangles[t].vertices[2]]) - p0;
    const double l1 = std::sqrt(CGAL::to_double(e1.squared_length()));
    const double twice = std::sqrt(CGAL::to_double(CGAL::cross_product(e1, e2).squared_length()));
    if(!(l1 > 0) || !(twice > 0)) continue; // a degenerate triangle of the input: no energy
    const double x2 = CGAL::to_double(e1 * e2) / l1, y2 = twice / l1; // e1 = (l1, 0), e2 = (x2, y2)
    area3[t] = 0.5 * twice;
    const double det = l1 * y2;
    inverse_edges[t] = {{y2 / det, -x2 / det, 0, l1 / det}}; // [e1 e2]^-1, row-major
  }
  for(auto& list : neighbours) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  auto lay = [&](std::size_t t) {
    const auto& v = triangles[t].vertices;
    return domains.lay({{points[v[0]], points[v[1]], points[v[2]]}});
  };
  // The conformal energy of Hormann and Greiner (MIPS): per triangle, its area times
  // (s1 / s2 + s2 / s1) / 2 for the singular values of the map's Jacobian, 1 where the map is
  // conformal. Invariant under the conformal power maps of the Vertex domains, so one measure
  // for every chart. Folded or flat triangles count `barrier` (also the cap).
  const double barrier = 1e4;
  auto mips = [&](std::size_t t, const P2& a, const P2& b, const P2& c) {
    const std::array<double, 4>& x = inverse_edges[t];
    const double p[4] = {b[0] - a[0], c[0] - a[0], b[1] - a[1], c[1] - a[1]};
    const double j[4] = {p[0] * x[0] + p[1] * x[2], p[0] * x[1] + p[1] * x[3], p[2] * x[0] + p[3] * x[2], p[2] * x[1] + p[3] * x[3]};
    const double det = j[0] * j[3] - j[1] * j[2];
    const double fro = j[0] * j[0] + j[1] * j[1] + j[2] * j[2] + j[3] * j[3];
    const double e = det > 0 ? fro / (2 * det) : barrier;
    return area3[t] * (std::isfinite(e) ? (std::min)(e, barrier) : barrier);
  };
  auto energy_of = [&](std::size_t t, const Laid_triangle& l) {
    return l.domain == Laid_triangle::none ? 0.0 : mips(t, l.uv[0], l.uv[1], l.uv[2]);
  };
  std::vector<Laid_triangle> laid(triangles.size());
  for(std::size_t t = 0; t < triangles.size(); ++t) laid[t] = lay(t);
  auto flipped = [&](const Laid_triangle& l) { return l.domain != Laid_triangle::none && l.signed_area() < 0; };

  // Feature snapping (Sec. 4.5): the crease edges matched to sides, and each vertex's penalty.
  internal::Crease_snaps snaps(domains);
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    typedef typename boost::graph_traits<PolygonMesh>::edge_descriptor edge_descriptor;
    const Feature_handling features = choose_parameter(get_parameter(np, internal_np::feature_handling), Feature_handling::none);
    const auto ecm = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained),
                                      CGAL::Static_boolean_property_map<edge_descriptor, false>());
    std::vector<internal::Crease_snaps::Crease_edge> creases;
    if(features != Feature_handling::none)
      for(edge_descriptor e : edges(mesh)) {
        if(!get(ecm, e)) continue;
        const auto a = source(e, mesh), b = target(e, mesh);
        creases.push_back({graph.indices()(a), graph.indices()(b)});
      }
    if(!creases.empty()) {
      std::vector<internal::Crease_snaps::Vertex_scale> scale(points.size());
      std::vector<std::size_t> edges_at(points.size(), 0);
      for(std::size_t t = 0; t < triangles.size(); ++t) {
        const auto& tv = triangles[t].vertices;
        for(unsigned c = 0; c < 3; ++c) {
          scale[tv[c]].area += area3[t] / 3;
          if(laid[t].domain == Laid_triangle::none) continue;
          const P2 &x = laid[t].uv[c], &y = laid[t].uv[(c + 1) % 3];
          const double in_domain = std::hypot(x[0] - y[0], x[1] - y[1]);
          const double on_surface = std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, by_index[tv[c]]), get(vpm, by_index[tv[(c + 1) % 3]]))));
          for(std::size_t v : {tv[c], tv[(c + 1) % 3]}) {
            scale[v].length += in_domain;
            scale[v].length3 += on_surface;
            ++edges_at[v];
          }
        }
      }
      for(std::size_t v = 0; v < points.size(); ++v)
        if(edges_at[v] > 0) scale[v].length /= double(edges_at[v]), scale[v].length3 /= double(edges_at[v]);
      snaps.assign(creases, points, scale, choose_parameter(get_parameter(np, internal_np::snapping_distance), 1.0));
    }
  }
  std::vector<double> pulled(points.size(), 0); // each vertex's snapping penalty where it is
  for(std::size_t v = 0; v < points.size(); ++v) pulled[v] = snaps.penalty(v, points[v]);
  auto total_energy = [&]() {
    double e = std::accumulate(pulled.begin(), pulled.end(), 0.0);
    for(std::size_t t = 0; t < triangles.size(); ++t) e += energy_of(t, laid[t]);
    return e;
  };

  Smoothing_statistics stats;
  stats.snapped_edges = snaps.number_of_edges();
  stats.snapped_vertices = snaps.number_of_vertices();
  for(const Laid_triangle& l : laid) stats.flipped_before += flipped(l) ? 1 : 0;
  stats.energy.push_back(total_energy());
  const auto start = std::chrono::steady_clock::now();
  const auto progress = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::smoothing_progress),
                                                           [](const Smoothing_progress&) {});
  std::vector<char> on_mesh_boundary(points.size(), 0);
  for(auto v : vertices(mesh)) on_mesh_boundary[graph.indices()(v)] = is_border(v, mesh) ? 1 : 0;
  // A point that a move left beyond an unglued side (Quad_domain::settled() keeps it there).
  auto off_domain = [&](const Domain_point& p) {
    const auto& size = domain.rectangle(p.rectangle).size;
    const double eps = 1e-9 * (1 + double((std::max)(size[0], size[1])));
    return p.u < -eps || p.v < -eps || p.u > double(size[0]) + eps || p.v > double(size[1]) + eps;
  };
  std::vector<std::size_t> home(points.size());
  for(std::size_t v = 0; v < points.size(); ++v) home[v] = points[v].rectangle;

  internal::Domain_partitioner partitioner(domains);
  std::vector<std::size_t> local(points.size(), none);
  typedef Eigen::SparseMatrix<double> Matrix;
  for(std::size_t pass = 0; pass < passes; ++pass) {
    std::array<std::size_t, 3> kinds;
    const std::vector<std::size_t> domain_of_rectangle = partitioner.next(pass, kinds);
    // A vertex on a side is also in the rectangle glued there (and one at a corner in every
    // rectangle around the node): it belongs to the domains of all of them. Free: every
    // neighbour in one same domain, the first such of the vertex's.
    auto on_border = [&](const Domain_point& p) {
      const auto& size = domain.rectangle(p.rectangle).size;
      const double eps = 1e-9 * (1 + double((std::max)(size[0], size[1])));
      return !(p.u > eps && p.v > eps && p.u < double(size[0]) - eps && p.v < double(size[1]) - eps);
    };
    auto same_points = [&](std::size_t v) {
      return on_border(points[v]) ? domains.equivalents(points[v]) : std::vector<Domain_point>{points[v]};
    };
    std::vector<std::array<std::size_t, 4>> member(points.size());
    for(std::size_t v = 0; v < points.size(); ++v) {
      member[v].fill(none);
      if(points[v].rectangle == none) continue;
      std::size_t k = 0;
      for(const Domain_point& q : same_points(v)) {
        const std::size_t e = domain_of_rectangle[q.rectangle];
        if(k < 4 && std::find(member[v].begin(), member[v].begin() + std::ptrdiff_t(k), e) == member[v].begin() + std::ptrdiff_t(k)) member[v][k++] = e;
      }
    }
    auto is_member = [&](std::size_t v, std::size_t e) { return std::find(member[v].begin(), member[v].end(), e) != member[v].end(); };
    std::vector<std::vector<std::size_t>> free_of(domains.size());
    std::size_t free_count = 0;
    for(std::size_t v = 0; v < points.size(); ++v) {
      if(neighbours[v].empty() || on_mesh_boundary[v]) continue;
      for(std::size_t e : member[v]) {
        if(e == none) break;
        bool inside = true;
        for(std::size_t w : neighbours[v]) inside = inside && is_member(w, e);
        if(!inside) continue;
        free_of[e].push_back(v);
        ++free_count;
        break;
      }
    }
    for(std::size_t e = 0; e < domains.size(); ++e) {
      std::vector<std::size_t>& free = free_of[e];
      if(free.empty()) continue;
      const Interpolation_domain& chart = domains[e];
      // The vertex's point in a rectangle of the chart (itself, or the same point across a
      // side), if any.
      auto point_in_chart = [&](std::size_t v, Domain_point& q) {
        if(chart.contains(points[v].rectangle)) {
          q = points[v];
          return true;
        }
        if(!on_border(points[v])) return false;
        for(const Domain_point& x : domains.equivalents(points[v]))
          if(chart.contains(x.rectangle)) {
            q = x;
            return true;
          }
        return false;
      };
      auto in_chart = [&](std::size_t v) {
        Domain_point q;
        return point_in_chart(v, q);
      };
      auto chart_point = [&](std::size_t v) {
        Domain_point p;
        const bool found = point_in_chart(v, p);
        CGAL_assertion(found);
        (void)found;
        std::size_t piece = 0;
        while(chart.piece(piece).rectangle != p.rectangle) ++piece; // injective: the only one
        return chart.to_chart(piece, p.u, p.v);
      };
      auto centroid_in_chart = [&](std::size_t t) {
        P2 c{{0, 0}};
        for(std::size_t v : triangles[t].vertices) {
          const P2 q = chart_point(v);
          c[0] += q[0] / 3;
          c[1] += q[1] / 3;
        }
        return c;
      };
      std::vector<std::size_t> touched; // the triangles of the free vertices
      auto touch = [&]() {
        touched.clear();
        for(std::size_t v : free) touched.insert(touched.end(), around[v].begin(), around[v].end());
        std::sort(touched.begin(), touched.end());
        touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      };
      touch();
      // A triangle torn in this chart (a corner that the chart shows twice, on a side glued to
      // the chart's own border, and whose copy here is not the triangle's) holds its corners.
      {
        std::vector<char> hold(points.size(), 0);
        bool torn = false;
        for(std::size_t t : touched) {
          const auto& tv = triangles[t].vertices;
          const Laid_triangle here = domains.lay_in(e, {{points[tv[0]], points[tv[1]], points[tv[2]]}});
          bool same = here.domain != Laid_triangle::none;
          for(unsigned c = 0; c < 3 && same; ++c) {
            const P2 q = chart_point(tv[c]);
            same = std::abs(q[0] - here.uv[c][0]) + std::abs(q[1] - here.uv[c][1]) <= 1e-9 * (1 + std::abs(q[0]) + std::abs(q[1]));
          }
          if(same) continue;
          torn = true;
          for(std::size_t v : tv) hold[v] = 1;
        }
        if(torn) {
          free.erase(std::remove_if(free.begin(), free.end(), [&](std::size_t v) { return hold[v] != 0; }), free.end());
          if(free.empty()) continue;
          touch();
        }
      }
      // The energy, folds and unlaid triangles among those touched: as they are, and laid anew
      // (into `trial`) from the points as they are now.
      struct Tally
      {
        double energy = 0;
        std::size_t flipped = 0, unlaid = 0;
        void add(double e, bool f, bool u)
        {
          energy += e;
          flipped += f ? 1 : 0;
          unlaid += u ? 1 : 0;
        }
        bool no_worse_than(const Tally& o) const { return flipped <= o.flipped && unlaid <= o.unlaid && energy <= o.energy; }
      };
      std::vector<Laid_triangle> trial(touched.size());
      std::vector<double> trial_pulled(free.size(), 0);
      auto tally_laid = [&]() {
        Tally x;
        for(std::size_t t : touched) x.add(energy_of(t, laid[t]), flipped(laid[t]), laid[t].domain == Laid_triangle::none);
        for(std::size_t v : free) x.energy += pulled[v];
        return x;
      };
      auto tally_trial = [&]() {
        Tally x;
        for(std::size_t k = 0; k < touched.size(); ++k) {
          trial[k] = lay(touched[k]);
          x.add(energy_of(touched[k], trial[k]), flipped(trial[k]), trial[k].domain == Laid_triangle::none);
        }
        for(std::size_t i = 0; i < free.size(); ++i) {
          x.energy += trial_pulled[i] = snaps.penalty(free[i], points[free[i]]);
          x.unlaid += off_domain(points[free[i]]) ? 1 : 0; // never taken: none is off before
        }
        return x;
      };
      auto keep_trial = [&]() {
        for(std::size_t k = 0; k < touched.size(); ++k) laid[touched[k]] = trial[k];
        for(std::size_t i = 0; i < free.size(); ++i) pulled[free[i]] = trial_pulled[i];
      };
      const Tally before = tally_laid();

      // The minimum in the chart: one sparse system for both coordinates; vertices of triangles
      // it folds are fixed in turn and the system solved again.
      std::vector<P2> old_position(free.size()), target(free.size());
      for(std::size_t i = 0; i < free.size(); ++i) old_position[i] = target[i] = chart_point(free[i]);
      std::vector<char> held(free.size(), 0);
      for(int round = 0; round < 4; ++round) {
        std::size_t n = 0;
        for(std::size_t i = 0; i < free.size(); ++i) local[free[i]] = held[i] ? none : n++;
        if(n == 0) break;
        std::vector<Eigen::Triplet<double>> entries;
        Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(n), 2);
        for(std::size_t t : touched) {
          // The chart's metric, frozen at the triangle where it is now.
          const P2 at = centroid_in_chart(t);
          const double scale = chart.metric(at);
          for(unsigned c = 0; c < 3; ++c) {
            const double w = 0.5 * cot[t][c] * scale;
            const std::size_t a = triangles[t].vertices[(c + 1) % 3], b = triangles[t].vertices[(c + 2) % 3];
            for(int side = 0; side < 2; ++side) {
              const std::size_t i = side == 0 ? a : b, j = side == 0 ? b : a;
              if(local[i] == none) continue;
              entries.emplace_back(Eigen::Index(local[i]), Eigen::Index(local[i]), w);
              if(local[j] != none) {
                entries.emplace_back(Eigen::Index(local[i]), Eigen::Index(local[j]), -w);
              } else {
                const P2 q = chart_point(j);
                rhs(Eigen::Index(local[i]), 0) += w * q[0];
                rhs(Eigen::Index(local[i]), 1) += w * q[1];
              }
            }
          }
        }
        // Snapped vertices: their sides' lines where they are straight lines of the chart, a
        // quadratic pull on one coordinate each; the two coordinates then solved apart.
        std::array<std::vector<Eigen::Triplet<double>>, 2> pulls;
        for(std::size_t i = 0; i < free.size(); ++i) {
          const std::size_t v = free[i];
          if(local[v] == none || !snaps.has(v)) continue;
          for(unsigned k = 0; k < snaps.number_of_sides(v); ++k) {
            unsigned j;
            double value;
            if(!snaps.axis_line(chart, snaps.sides(v)[k], j, value)) continue;
            pulls[j].emplace_back(Eigen::Index(local[v]), Eigen::Index(local[v]), snaps.solve_weight(v));
            rhs(Eigen::Index(local[v]), Eigen::Index(j)) += snaps.solve_weight(v) * value;
          }
        }
        const bool apart = !pulls[0].empty() || !pulls[1].empty();
        Eigen::MatrixXd x(Eigen::Index(n), 2);
        bool solved = true;
        for(unsigned j = 0; j < (apart ? 2u : 1u) && solved; ++j) {
          std::vector<Eigen::Triplet<double>> all = entries;
          all.insert(all.end(), pulls[j].begin(), pulls[j].end());
          Matrix h(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
          h.setFromTriplets(all.begin(), all.end());
          Eigen::SimplicialLDLT<Matrix> solver(h);
          solved = solver.info() == Eigen::Success;
          if(solved && apart) x.col(Eigen::Index(j)) = solver.solve(rhs.col(Eigen::Index(j)));
          else if(solved) x = solver.solve(rhs); // one solve for both coordinates
        }
        if(!solved || !x.allFinite()) break; // left as it is
        for(std::size_t i = 0; i < free.size(); ++i)
          target[i] = local[free[i]] == none ? old_position[i]
                                             : P2{{x(Eigen::Index(local[free[i]]), 0), x(Eigen::Index(local[free[i]]), 1)}};
        // The triangles the minimum folds in the chart: their vertices held for the next round.
        std::vector<P2> at(free.size());
        bool folds = false;
        for(std::size_t i = 0; i < free.size(); ++i) local[free[i]] = i;
        for(std::size_t t : touched) {
          std::array<P2, 3> p;
          for(unsigned c = 0; c < 3; ++c) {
            const std::size_t v = triangles[t].vertices[c];
            p[c] = local[v] != none ? target[local[v]] : chart_point(v);
          }
          const double area = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
          if(area < 0)
            for(unsigned c = 0; c < 3; ++c) {
              const std::size_t v = triangles[t].vertices[c];
              if(local[v] != none && !held[local[v]]) {
                held[local[v]] = 1;
                folds = true;
              }
            }
        }
        for(std::size_t v : free) local[v] = none;
        if(!folds) break;
      }
      for(std::size_t v : free) local[v] = none;

      // Along the segment to the minimum, the longest step that folds nothing new and lowers
      // the energy of the triangles laid where they now are.
      std::vector<Domain_point> old_points(free.size());
      for(std::size_t i = 0; i < free.size(); ++i) old_points[i] = points[free[i]];
      bool taken = false;
      double step = 1;
      for(int halvings = 0; halvings < 10 && !taken; ++halvings, step /= 2) {
        for(std::size_t i = 0; i < free.size(); ++i) {
          const P2 y{{old_position[i][0] + step * (target[i][0] - old_position[i][0]),
                      old_position[i][1] + step * (target[i][1] - old_position[i][1])}};
          points[free[i]] = chart.from_chart(domain, y);
        }
        taken = tally_trial().no_worse_than(before);
      }
      if(taken) {
        keep_trial();
      } else {
        for(std::size_t i = 0; i < free.size(); ++i) points[free[i]] = old_points[i];
      }

      // Then vertex by vertex, the conformal energy itself (not quadratic: a Newton step with
      // finite differences, shortened until it lowers the energy of the vertex's triangles
      // without folding one), which the linear solve only approaches.
      for(std::size_t i = 0; i < free.size(); ++i) old_points[i] = points[free[i]];
      std::vector<P2> position(free.size());
      for(std::size_t i = 0; i < free.size(); ++i) local[free[i]] = i;
      std::vector<char> movable(free.size(), 0);
      for(std::size_t i = 0; i < free.size(); ++i) {
        bool inside = in_chart(free[i]);
        for(std::size_t w : neighbours[free[i]]) inside = inside && in_chart(w);
        movable[i] = inside;
        if(inside) position[i] = chart_point(free[i]);
      }
      auto corner_at = [&](std::size_t v) { return local[v] != none ? position[local[v]] : chart_point(v); };
      bool moved = false;
      for(int sweep = 0; sweep < 2; ++sweep)
        for(std::size_t i = 0; i < free.size(); ++i) {
          if(!movable[i]) continue;
          const std::size_t v = free[i];
          bool ring_inside = true;
          for(std::size_t t : around[v])
            for(std::size_t w : triangles[t].vertices) ring_inside = ring_inside && (local[w] == none || movable[local[w]]);
          if(!ring_inside) continue;
          auto ring = [&](const P2& x, bool& folded) {
            const P2 keep = position[i];
            position[i] = x;
            double e = 0;
            folded = false;
            for(std::size_t t : around[v]) {
              const auto& tv = triangles[t].vertices;
              const P2 a = corner_at(tv[0]), b = corner_at(tv[1]), c = corner_at(tv[2]);
              folded = folded || (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) <= 0;
              e += mips(t, a, b, c);
            }
            position[i] = keep;
            return e + (snaps.has(v) ? snaps.penalty(v, chart.from_chart(domain, x)) : 0.0);
          };
          double reach = 0; // the ring's size in the chart, for the differences' step
          for(std::size_t w : neighbours[v]) {
            const P2 q = corner_at(w);
            reach = (std::max)(reach, std::hypot(q[0] - position[i][0], q[1] - position[i][1]));
          }
          if(!(reach > 0)) continue;
          bool folded_now = false;
          const P2 x0 = position[i];
          const double f0 = ring(x0, folded_now);
          const double hstep = 1e-4 * reach;
          bool f;
          const double fx1 = ring({{x0[0] + hstep, x0[1]}}, f), fx0 = ring({{x0[0] - hstep, x0[1]}}, f);
          const double fy1 = ring({{x0[0], x0[1] + hstep}}, f), fy0 = ring({{x0[0], x0[1] - hstep}}, f);
          const double fxy = ring({{x0[0] + hstep, x0[1] + hstep}}, f);
          const double g[2] = {(fx1 - fx0) / (2 * hstep), (fy1 - fy0) / (2 * hstep)};
          const double hxx = (fx1 - 2 * f0 + fx0) / (hstep * hstep), hyy = (fy1 - 2 * f0 + fy0) / (hstep * hstep);
          const double hxy = (fxy - fx1 - fy1 + f0) / (hstep * hstep);
          const double det = hxx * hyy - hxy * hxy;
          double d[2];
          if(hxx > 0 && det > 0) {
            d[0] = -(hyy * g[0] - hxy * g[1]) / det;
            d[1] = -(hxx * g[1] - hxy * g[0]) / det;
          } else { // not convex here: down the gradient, a tenth of the ring
            const double norm = std::hypot(g[0], g[1]);
            if(!(norm > 0)) continue;
            d[0] = -0.1 * reach * g[0] / norm;
            d[1] = -0.1 * reach * g[1] / norm;
          }
          const double length = std::hypot(d[0], d[1]);
          if(!std::isfinite(length) || length == 0) continue;
          if(length > 0.5 * reach) {
            d[0] *= 0.5 * reach / length;
            d[1] *= 0.5 * reach / length;
          }
          for(int halvings = 0; halvings < 8; ++halvings, d[0] /= 2, d[1] /= 2) {
            const P2 x{{x0[0] + d[0], x0[1] + d[1]}};
            bool folds = false;
            const double e = ring(x, folds);
            if(e < f0 && (!folds || folded_now)) {
              position[i] = x;
              moved = true;
              break;
            }
          }
        }
      if(moved) {
        for(std::size_t i = 0; i < free.size(); ++i)
          if(movable[i]) points[free[i]] = chart.from_chart(domain, position[i]);
        const Tally now = tally_laid();
        if(tally_trial().no_worse_than(now)) {
          keep_trial();
        } else {
          for(std::size_t i = 0; i < free.size(); ++i) points[free[i]] = old_points[i];
        }
      }
      for(std::size_t v : free) local[v] = none;
    }
    stats.partition.push_back(kinds);
    stats.free_vertices.push_back(free_count);
    stats.energy.push_back(total_energy());
    progress(Smoothing_progress{pass + 1, passes, stats.energy.back(),
                                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
    // Done when three passes in a row (three different partitions) gained little.
    const std::size_t last = stats.energy.size() - 1;
    if(last >= 3 && stats.energy[last - 3] - stats.energy[last] <= 3 * tolerance * stats.energy[last]) break;
  }
  for(const Laid_triangle& l : laid) {
    stats.flipped_after += flipped(l) ? 1 : 0;
    stats.unlaid += l.domain == Laid_triangle::none ? 1 : 0;
  }
  for(std::size_t v = 0; v < points.size(); ++v) {
    stats.moved_to_other_rectangle += points[v].rectangle != home[v] ? 1 : 0;
    stats.snap_residual = (std::max)(stats.snap_residual, snaps.residual(v, points[v]));
  }
  return stats;
}

} // namespace Quad_domains
} // namespace CGAL

#endif
