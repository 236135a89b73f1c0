// The steps of smooth_quad_domain_parametrization() (Sec. 4.4), one member function each, and
// smooth(), the driver that runs them. Included by smooth_quad_domain_parametrization.h once it
// has defined Smoothing_statistics and Smoothing_progress, which this header fills and reports.
#ifndef CGAL_QUAD_DOMAINS_INTERNAL_PARAMETRIZATION_SMOOTHER_H
#define CGAL_QUAD_DOMAINS_INTERNAL_PARAMETRIZATION_SMOOTHER_H

#ifndef CGAL_QUAD_DOMAINS_SMOOTH_QUAD_DOMAIN_PARAMETRIZATION_H
#error "include <CGAL/Quad_domains/smooth_quad_domain_parametrization.h>, which defines what this header reports"
#endif

#include <CGAL/Quad_domains/Interpolation_domain.h>
#include <CGAL/Quad_domains/Quad_domain.h>
#include <CGAL/Quad_domains/internal/Crease_snaps.h>
#include <CGAL/Quad_domains/parameters.h>
#include <CGAL/Quad_domains/parametrize_over_quad_domain.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/property_map.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Quad_domains {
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

// Smooths the parametrization over its domain, in passes. smooth() runs the steps, as
// CGAL's ARAP_parameterizer_3::parameterize() does; they are public for the tests, which may
// call prepare() and then smooth_pass() themselves. The object updates the parametrization's
// vertex points, and refers to the graph, domain and parametrization while it lives.
template <class PolygonMesh, class VertexPointMap>
class Parametrization_smoother
{
public:
  typedef std::array<double, 2> P2;
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::edge_descriptor edge_descriptor;
  typedef typename boost::property_traits<VertexPointMap>::value_type Point_3;
  typedef Eigen::SparseMatrix<double> Matrix;
  static constexpr std::size_t none = Quad_domain::none;
  // What a folded or flat triangle costs per unit of area; also the cap of a triangle's energy.
  static constexpr double barrier = 1e4;

  // The energy, folds and unlaid triangles of some triangles.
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

  Parametrization_smoother(const Separatrix_graph<PolygonMesh>& graph, const Quad_domain& domain,
                           Quad_domain_parametrization& parametrization, const VertexPointMap& vpm,
                           double aspect_weight = default_smoothing_aspect_weight)
    : m_graph(graph), m_mesh(graph.mesh()), m_domain(domain), m_vpm(vpm), m_aspect_weight(aspect_weight),
      m_by_index(graph.indices().vertices_by_index(graph.mesh())), m_points(parametrization.vertex_points),
      m_triangles(parametrization.triangles), m_domains(domain), m_snaps(m_domains), m_partitioner(m_domains),
      m_local(m_points.size(), none)
  {}
  // Members refer to m_domains.
  Parametrization_smoother(const Parametrization_smoother&) = delete;
  Parametrization_smoother& operator=(const Parametrization_smoother&) = delete;

  // The driver: the set-up, passes until `smoothing_passes` or until three passes in a row
  // gained little, the statistics.
  template <class NamedParameters>
  Smoothing_statistics smooth(const NamedParameters& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    const std::size_t passes = choose_parameter(get_parameter(np, internal_np::smoothing_passes), std::size_t(50));
    const double tolerance = choose_parameter(get_parameter(np, internal_np::smoothing_tolerance), 1e-4);
    const auto progress = choose_parameter(get_parameter(np, internal_np::smoothing_progress), [](const Smoothing_progress&) {});
    const Feature_handling features = choose_parameter(get_parameter(np, internal_np::feature_handling), Feature_handling::none);
    const auto creases = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained),
                                          CGAL::Static_boolean_property_map<edge_descriptor, false>());
    prepare(creases, features, choose_parameter(get_parameter(np, internal_np::snapping_distance), 1.0));
    const auto start = std::chrono::steady_clock::now();
    for(std::size_t pass = 0; pass < passes; ++pass) {
      smooth_pass(pass);
      progress(Smoothing_progress{pass + 1, passes, m_stats.energy.back(),
                                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
      if(has_converged(tolerance)) break;
    }
    final_statistics();
    return m_stats;
  }

  // Everything before the first pass.
  template <class EdgeIsConstrainedMap>
  void prepare(const EdgeIsConstrainedMap& creases, Feature_handling features, double snapping_distance)
  {
    compute_triangle_metrics();
    lay_triangles();
    set_up_crease_snaps(creases, features, snapping_distance);
    record_initial_state();
  }

  // The cotangents of the 3D angles: the Dirichlet energy of a triangle is
  // sum over corners c of cot(c) |opposite edge in the chart|^2 / 4. And each triangle's area
  // and the inverse of its edge vectors in a frame of its plane, for the Jacobian of the map;
  // the triangles and the neighbours of each vertex.
  void compute_triangle_metrics()
  {
    m_cot.assign(m_triangles.size(), std::array<double, 3>());
    m_area3.assign(m_triangles.size(), 0);
    m_inverse_edges.assign(m_triangles.size(), {{0, 0, 0, 0}});
    m_around.assign(m_points.size(), std::vector<std::size_t>());
    m_neighbours.assign(m_points.size(), std::vector<std::size_t>());
    for(std::size_t t = 0; t < m_triangles.size(); ++t) {
      std::array<Point_3, 3> q;
      for(unsigned c = 0; c < 3; ++c) q[c] = get(m_vpm, m_by_index[m_triangles[t].vertices[c]]);
      for(unsigned c = 0; c < 3; ++c) {
        const auto a = q[(c + 1) % 3] - q[c], b = q[(c + 2) % 3] - q[c];
        const double cross = std::sqrt(CGAL::to_double(CGAL::cross_product(a, b).squared_length()));
        m_cot[t][c] = cross > 0 ? CGAL::to_double(a * b) / cross : 0.0;
        const std::size_t v = m_triangles[t].vertices[c];
        m_around[v].push_back(t);
        m_neighbours[v].push_back(m_triangles[t].vertices[(c + 1) % 3]);
        m_neighbours[v].push_back(m_triangles[t].vertices[(c + 2) % 3]);
      }
    }
    for(std::size_t t = 0; t < m_triangles.size(); ++t) {
      const auto p0 = get(m_vpm, m_by_index[m_triangles[t].vertices[0]]);
      const auto e1 = get(m_vpm, m_by_index[m_triangles[t].vertices[1]]) - p0;
      const auto e2 = get(m_vpm, m_by_index[m_triangles[t].vertices[2]]) - p0;
      const double l1 = std::sqrt(CGAL::to_double(e1.squared_length()));
      const double twice = std::sqrt(CGAL::to_double(CGAL::cross_product(e1, e2).squared_length()));
      if(!(l1 > 0) || !(twice > 0)) continue; // a degenerate triangle of the input: no energy
      const double x2 = CGAL::to_double(e1 * e2) / l1, y2 = twice / l1; // e1 = (l1, 0), e2 = (x2, y2)
      m_area3[t] = 0.5 * twice;
      const double det = l1 * y2;
      m_inverse_edges[t] = {{y2 / det, -x2 / det, 0, l1 / det}}; // [e1 e2]^-1, row-major
    }
    for(auto& list : m_neighbours) {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
  }

  // Each triangle in the interpolation domain where it lies now.
  void lay_triangles()
  {
    m_laid.assign(m_triangles.size(), Laid_triangle());
    for(std::size_t t = 0; t < m_triangles.size(); ++t) m_laid[t] = lay(t);
  }

  // Feature snapping (Sec. 4.5): the crease edges of `ecm` matched to sides, when `features`
  // is not `none`.
  template <class EdgeIsConstrainedMap>
  void set_up_crease_snaps(const EdgeIsConstrainedMap& ecm, Feature_handling features, double snapping_distance)
  {
    std::vector<Crease_snaps::Crease_edge> creases;
    if(features != Feature_handling::none)
      for(edge_descriptor e : edges(m_mesh)) {
        if(!get(ecm, e)) continue;
        const auto a = source(e, m_mesh), b = target(e, m_mesh);
        creases.push_back({m_graph.indices()(a), m_graph.indices()(b)});
      }
    if(!creases.empty()) m_snaps.assign(creases, m_points, vertex_scales(), snapping_distance);
  }

  // Per vertex, the scale of its snapping penalty: a third of its triangles' area, the mean
  // length of its edges in the domain and on the surface.
  std::vector<Crease_snaps::Vertex_scale> vertex_scales() const
  {
    std::vector<Crease_snaps::Vertex_scale> scale(m_points.size());
    std::vector<std::size_t> edges_at(m_points.size(), 0);
    for(std::size_t t = 0; t < m_triangles.size(); ++t) {
      const auto& tv = m_triangles[t].vertices;
      for(unsigned c = 0; c < 3; ++c) {
        scale[tv[c]].area += m_area3[t] / 3;
        if(m_laid[t].domain == Laid_triangle::none) continue;
        const P2 &x = m_laid[t].uv[c], &y = m_laid[t].uv[(c + 1) % 3];
        const double in_domain = std::hypot(x[0] - y[0], x[1] - y[1]);
        const double on_surface =
            std::sqrt(CGAL::to_double(CGAL::squared_distance(get(m_vpm, m_by_index[tv[c]]), get(m_vpm, m_by_index[tv[(c + 1) % 3]]))));
        for(std::size_t v : {tv[c], tv[(c + 1) % 3]}) {
          scale[v].length += in_domain;
          scale[v].length3 += on_surface;
          ++edges_at[v];
        }
      }
    }
    for(std::size_t v = 0; v < m_points.size(); ++v)
      if(edges_at[v] > 0) scale[v].length /= double(edges_at[v]), scale[v].length3 /= double(edges_at[v]);
    return scale;
  }

  // The snapping penalties, the statistics of the initial parametrization, and which vertices
  // never move (those on the mesh's boundary) or where they started.
  void record_initial_state()
  {
    m_pulled.assign(m_points.size(), 0);
    for(std::size_t v = 0; v < m_points.size(); ++v) m_pulled[v] = m_snaps.penalty(v, m_points[v]);
    m_stats = Smoothing_statistics();
    m_stats.snapped_edges = m_snaps.number_of_edges();
    m_stats.snapped_vertices = m_snaps.number_of_vertices();
    for(const Laid_triangle& l : m_laid) m_stats.flipped_before += flipped(l) ? 1 : 0;
    m_stats.energy.push_back(total_energy());
    m_on_mesh_boundary.assign(m_points.size(), 0);
    for(auto v : vertices(m_mesh)) m_on_mesh_boundary[m_graph.indices()(v)] = is_border(v, m_mesh) ? 1 : 0;
    m_home.resize(m_points.size());
    for(std::size_t v = 0; v < m_points.size(); ++v) m_home[v] = m_points[v].rectangle;
    find_cones_on_borders();
  }

  // Per interpolation domain, the singular corners (interior nodes of valence n != 4) on its
  // chart's border: corners of its pieces, but not a Vertex domain's own node. No chart shows
  // such a corner's neighbourhood (its other rectangles are missing), so a move there of the
  // triangles around it can leave the corner point uncovered (watch_cones()).
  void find_cones_on_borders()
  {
    m_cones_on_border.assign(m_domains.size(), std::vector<std::size_t>());
    for(std::size_t r = 0; r < m_domain.number_of_rectangles(); ++r)
      for(std::size_t n : m_domain.rectangle(r).corners) {
        if(m_domain.node_valence(n) == 4 || m_domain.is_boundary_node(n)) continue;
        for(std::size_t e : m_domains.domains_of_rectangle(r)) {
          std::vector<std::size_t>& cones = m_cones_on_border[e];
          if(e != m_domains.vertex_domain(n) && std::find(cones.begin(), cones.end(), n) == cones.end()) cones.push_back(n);
        }
      }
  }

  // The smoothing energy of triangle t at a, b, c in `chart`: its area times (1 / sin theta)
  // times ((r + 1/r) / 2)^aspect_weight, for theta the angle between the images on the surface
  // of its rectangle's u and v directions and r the ratio of their lengths. With weight 1 it is
  // the conformal energy of Hormann and Greiner (MIPS), (s1 / s2 + s2 / s1) / 2 for the singular
  // values of the map's Jacobian; with less, a map that stretches a rectangle along its sides
  // (as it must where the integer sizes cannot make every quad square) costs less than one that
  // shears it, which the remesh's right angles pay for. Quarter turns leave it as it is; in a
  // Vertex domain of valence n != 4 the chart is turned back to the rectangle's frame at the
  // triangle (`Interpolation_domain::turn()`: the power map is a turn and a scale there), so it
  // is one measure in every chart.
  // Folded or flat triangles count `barrier` (also the cap).
  double triangle_energy(std::size_t t, const P2& a, const P2& b, const P2& c, const Interpolation_domain& chart) const
  {
    const std::array<double, 4>& x = m_inverse_edges[t];
    const double p[4] = {b[0] - a[0], c[0] - a[0], b[1] - a[1], c[1] - a[1]};
    // Rows: the gradients on the surface of the chart's two coordinates.
    double j[4] = {p[0] * x[0] + p[1] * x[2], p[0] * x[1] + p[1] * x[3], p[2] * x[0] + p[3] * x[2], p[2] * x[1] + p[3] * x[3]};
    const double det = j[0] * j[3] - j[1] * j[2];
    double e = barrier;
    if(det > 0 && m_aspect_weight == 1) {
      e = (j[0] * j[0] + j[1] * j[1] + j[2] * j[2] + j[3] * j[3]) / (2 * det);
    } else if(det > 0) {
      const double turn = chart.turn({{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3}});
      if(turn != 0) { // the gradients of the rectangle's coordinates: the chart's turned back
        const double co = std::cos(turn), si = std::sin(turn);
        const double u[2] = {co * j[0] + si * j[2], co * j[1] + si * j[3]};
        const double v[2] = {-si * j[0] + co * j[2], -si * j[1] + co * j[3]};
        j[0] = u[0], j[1] = u[1], j[2] = v[0], j[3] = v[1];
      }
      // |grad u| |grad v| / det is 1 / sin theta; (r + 1/r) / 2 = (|grad u|^2 + |grad v|^2) / (2 |grad u| |grad v|).
      const double gu2 = j[0] * j[0] + j[1] * j[1], gv2 = j[2] * j[2] + j[3] * j[3], guv = std::sqrt(gu2 * gv2);
      const double aspect = 0.5 * (gu2 + gv2) / guv;
      if(guv > 0) e = guv / det * (m_aspect_weight == 0.5 ? std::sqrt(aspect) : std::pow(aspect, m_aspect_weight));
    }
    return m_area3[t] * (std::isfinite(e) ? (std::min)(e, barrier) : barrier);
  }

  // A triangle's energy where it is laid; none for an unlaid one.
  double energy_of(std::size_t t, const Laid_triangle& l) const
  {
    return l.domain == Laid_triangle::none ? 0.0 : triangle_energy(t, l.uv[0], l.uv[1], l.uv[2], m_domains[l.domain]);
  }

  // The snapping penalties and the energies of the triangles where they are laid.
  double total_energy() const
  {
    double e = std::accumulate(m_pulled.begin(), m_pulled.end(), 0.0);
    for(std::size_t t = 0; t < m_triangles.size(); ++t) e += energy_of(t, m_laid[t]);
    return e;
  }

  // One pass: each domain of the pass's partition moves its free vertices.
  void smooth_pass(std::size_t pass)
  {
    std::array<std::size_t, 3> kinds;
    const std::size_t free_count = partition_pass(pass, kinds);
    for(std::size_t e = 0; e < m_domains.size(); ++e)
      if(!m_free_of[e].empty()) move_in_chart(e);
    m_stats.partition.push_back(kinds);
    m_stats.free_vertices.push_back(free_count);
    m_stats.energy.push_back(total_energy());
  }

  // Done when three passes in a row (three different partitions) gained little.
  bool has_converged(double tolerance) const
  {
    const std::vector<double>& energy = m_stats.energy;
    const std::size_t last = energy.size() - 1;
    return last >= 3 && energy[last - 3] - energy[last] <= 3 * tolerance * energy[last];
  }

  // The partition of pass `pass` into interpolation domains (`kinds`: how many Vertex, Edge and
  // Face domains), and per domain its free vertices (free_vertices()); returns how many are free.
  // A vertex on a side is also in the rectangle glued there (and one at a corner in every
  // rectangle around the node): it belongs to the domains of all of them. Free: every
  // neighbour in one same domain, the first such of the vertex's.
  std::size_t partition_pass(std::size_t pass, std::array<std::size_t, 3>& kinds)
  {
    const std::vector<std::size_t> domain_of_rectangle = m_partitioner.next(pass, kinds);
    std::vector<std::array<std::size_t, 4>> member(m_points.size());
    for(std::size_t v = 0; v < m_points.size(); ++v) {
      member[v].fill(none);
      if(m_points[v].rectangle == none) continue;
      std::size_t k = 0;
      for(const Domain_point& q : same_points(v)) {
        const std::size_t e = domain_of_rectangle[q.rectangle];
        if(k < 4 && std::find(member[v].begin(), member[v].begin() + std::ptrdiff_t(k), e) == member[v].begin() + std::ptrdiff_t(k)) member[v][k++] = e;
      }
    }
    auto is_member = [&](std::size_t v, std::size_t e) { return std::find(member[v].begin(), member[v].end(), e) != member[v].end(); };
    m_free_of.assign(m_domains.size(), std::vector<std::size_t>());
    std::size_t free_count = 0;
    for(std::size_t v = 0; v < m_points.size(); ++v) {
      if(m_neighbours[v].empty() || m_on_mesh_boundary[v]) continue;
      for(std::size_t e : member[v]) {
        if(e == none) break;
        bool inside = true;
        for(std::size_t w : m_neighbours[v]) inside = inside && is_member(w, e);
        if(!inside) continue;
        m_free_of[e].push_back(v);
        ++free_count;
        break;
      }
    }
    return free_count;
  }

  // The move of domain e's free vertices in its chart (mapped back, maybe into another
  // rectangle): towards the minimum of the Dirichlet energy, then vertex by vertex down the
  // smoothing energy (triangle_energy()).
  void move_in_chart(std::size_t e)
  {
    m_chart = e;
    m_free = m_free_of[e];
    touch();
    if(!hold_torn_triangles()) return;
    m_trial.assign(m_touched.size(), Laid_triangle());
    m_trial_pulled.assign(m_free.size(), 0);
    watch_cones();
    m_before = tally_laid();
    solve_in_chart();
    search_toward_target();
    descend_vertices();
    for(std::size_t v : m_free) m_local[v] = none;
  }

  // The singular corners on this chart's border that its touched triangles cover, as their
  // Vertex domains lay them, and per corner those of the touched triangles that it lays. No
  // move may uncover such a corner (uncovered_cones()): the chart does not show the corner's
  // other rectangles, so it cannot see a triangle pass over the cone point, and a remesh's
  // sample there would lie in no triangle.
  void watch_cones()
  {
    m_watched_cones.clear();
    for(std::size_t n : m_cones_on_border[m_chart]) {
      const std::size_t e = m_domains.vertex_domain(n);
      std::vector<std::size_t> laid;
      bool covered = false;
      for(std::size_t t : m_touched) {
        const Laid_triangle l = lay_in(e, t);
        if(l.domain == Laid_triangle::none) continue;
        laid.push_back(t);
        covered = covered || covers_cone(l);
      }
      if(covered) m_watched_cones.push_back({e, std::move(laid)});
    }
  }

  // How many watched corners no triangle covers now.
  std::size_t uncovered_cones() const
  {
    std::size_t n = 0;
    for(const auto& w : m_watched_cones) {
      bool covered = false;
      for(std::size_t k = 0; k < w.second.size() && !covered; ++k) covered = covers_cone(lay_in(w.first, w.second[k]));
      n += covered ? 0 : 1;
    }
    return n;
  }

  // A triangle torn in this chart (a corner that the chart shows twice, on a side glued to
  // the chart's own border, and whose copy here is not the triangle's) holds its corners.
  // Whether a vertex is left free.
  bool hold_torn_triangles()
  {
    std::vector<char> hold(m_points.size(), 0);
    bool torn = false;
    for(std::size_t t : m_touched) {
      const auto& tv = m_triangles[t].vertices;
      const Laid_triangle here = lay_in(m_chart, t);
      bool same = here.domain != Laid_triangle::none;
      for(unsigned c = 0; c < 3 && same; ++c) {
        const P2 q = chart_point(tv[c]);
        same = std::abs(q[0] - here.uv[c][0]) + std::abs(q[1] - here.uv[c][1]) <= 1e-9 * (1 + std::abs(q[0]) + std::abs(q[1]));
      }
      if(same) continue;
      torn = true;
      for(std::size_t v : tv) hold[v] = 1;
    }
    if(!torn) return true;
    m_free.erase(std::remove_if(m_free.begin(), m_free.end(), [&](std::size_t v) { return hold[v] != 0; }), m_free.end());
    if(m_free.empty()) return false;
    touch();
    return true;
  }

  // The minimum in the chart: one sparse system for both coordinates; vertices of triangles
  // it folds are fixed in turn and the system solved again. Sets the free vertices' chart
  // positions and their targets.
  void solve_in_chart()
  {
    m_old_position.assign(m_free.size(), P2());
    m_target.assign(m_free.size(), P2());
    for(std::size_t i = 0; i < m_free.size(); ++i) m_old_position[i] = m_target[i] = chart_point(m_free[i]);
    std::vector<char> held(m_free.size(), 0);
    for(int round = 0; round < 4; ++round) {
      std::size_t n = 0;
      for(std::size_t i = 0; i < m_free.size(); ++i) m_local[m_free[i]] = held[i] ? none : n++;
      if(n == 0) break;
      if(!solve_dirichlet(n)) break; // left as it is
      if(!hold_folds(held)) break;
    }
    for(std::size_t v : m_free) m_local[v] = none;
  }

  // The minimum of the Dirichlet energy over the n vertices numbered by m_local (the other
  // free ones held), into m_target. False when the solve fails.
  bool solve_dirichlet(std::size_t n)
  {
    std::vector<Eigen::Triplet<double>> entries;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(n), 2);
    assemble_dirichlet(entries, rhs);
    std::array<std::vector<Eigen::Triplet<double>>, 2> pulls;
    add_snap_pulls(pulls, rhs);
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
    if(!solved || !x.allFinite()) return false;
    for(std::size_t i = 0; i < m_free.size(); ++i)
      m_target[i] = m_local[m_free[i]] == none ? m_old_position[i]
                                               : P2{{x(Eigen::Index(m_local[m_free[i]]), 0), x(Eigen::Index(m_local[m_free[i]]), 1)}};
    return true;
  }

  // The Dirichlet energy's system over the vertices numbered by m_local; the others' terms go
  // to the right-hand side.
  void assemble_dirichlet(std::vector<Eigen::Triplet<double>>& entries, Eigen::MatrixXd& rhs) const
  {
    for(std::size_t t : m_touched) {
      // The chart's metric, frozen at the triangle where it is now.
      const P2 at = centroid_in_chart(t);
      const double scale = chart().metric(at);
      for(unsigned c = 0; c < 3; ++c) {
        const double w = 0.5 * m_cot[t][c] * scale;
        const std::size_t a = m_triangles[t].vertices[(c + 1) % 3], b = m_triangles[t].vertices[(c + 2) % 3];
        for(int side = 0; side < 2; ++side) {
          const std::size_t i = side == 0 ? a : b, j = side == 0 ? b : a;
          if(m_local[i] == none) continue;
          entries.emplace_back(Eigen::Index(m_local[i]), Eigen::Index(m_local[i]), w);
          if(m_local[j] != none) {
            entries.emplace_back(Eigen::Index(m_local[i]), Eigen::Index(m_local[j]), -w);
          } else {
            const P2 q = chart_point(j);
            rhs(Eigen::Index(m_local[i]), 0) += w * q[0];
            rhs(Eigen::Index(m_local[i]), 1) += w * q[1];
          }
        }
      }
    }
  }

  // Snapped vertices: their sides' lines where they are straight lines of the chart, a
  // quadratic pull on one coordinate each (pulls[j] on coordinate j); the two coordinates are
  // then solved apart.
  void add_snap_pulls(std::array<std::vector<Eigen::Triplet<double>>, 2>& pulls, Eigen::MatrixXd& rhs) const
  {
    for(std::size_t i = 0; i < m_free.size(); ++i) {
      const std::size_t v = m_free[i];
      if(m_local[v] == none || !m_snaps.has(v)) continue;
      for(unsigned k = 0; k < m_snaps.number_of_sides(v); ++k) {
        unsigned j;
        double value;
        if(!m_snaps.axis_line(chart(), m_snaps.sides(v)[k], j, value)) continue;
        pulls[j].emplace_back(Eigen::Index(m_local[v]), Eigen::Index(m_local[v]), m_snaps.solve_weight(v));
        rhs(Eigen::Index(m_local[v]), Eigen::Index(j)) += m_snaps.solve_weight(v) * value;
      }
    }
  }

  // The triangles the minimum folds in the chart: their vertices held for the next round.
  // Whether there was a new one to hold.
  bool hold_folds(std::vector<char>& held)
  {
    bool folds = false;
    for(std::size_t i = 0; i < m_free.size(); ++i) m_local[m_free[i]] = i;
    for(std::size_t t : m_touched) {
      std::array<P2, 3> p;
      for(unsigned c = 0; c < 3; ++c) {
        const std::size_t v = m_triangles[t].vertices[c];
        p[c] = m_local[v] != none ? m_target[m_local[v]] : chart_point(v);
      }
      const double area = (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
      if(area < 0)
        for(unsigned c = 0; c < 3; ++c) {
          const std::size_t v = m_triangles[t].vertices[c];
          if(m_local[v] != none && !held[m_local[v]]) {
            held[m_local[v]] = 1;
            folds = true;
          }
        }
    }
    for(std::size_t v : m_free) m_local[v] = none;
    return folds;
  }

  // Along the segment to the minimum, the longest step that folds nothing new and lowers
  // the energy of the triangles laid where they now are.
  void search_toward_target()
  {
    m_old_points.assign(m_free.size(), Domain_point());
    for(std::size_t i = 0; i < m_free.size(); ++i) m_old_points[i] = m_points[m_free[i]];
    bool taken = false;
    double step = 1;
    for(int halvings = 0; halvings < 10 && !taken; ++halvings, step /= 2) {
      for(std::size_t i = 0; i < m_free.size(); ++i) {
        const P2 y{{m_old_position[i][0] + step * (m_target[i][0] - m_old_position[i][0]),
                    m_old_position[i][1] + step * (m_target[i][1] - m_old_position[i][1])}};
        m_points[m_free[i]] = chart().from_chart(m_domain, y);
      }
      taken = tally_trial().no_worse_than(m_before);
    }
    if(taken) {
      keep_trial();
    } else {
      for(std::size_t i = 0; i < m_free.size(); ++i) m_points[m_free[i]] = m_old_points[i];
    }
  }

  // Then vertex by vertex, the smoothing energy itself (not quadratic: a Newton step with
  // finite differences, shortened until it lowers the energy of the vertex's triangles
  // without folding one), which the linear solve only approaches.
  void descend_vertices()
  {
    for(std::size_t i = 0; i < m_free.size(); ++i) m_old_points[i] = m_points[m_free[i]];
    m_position.assign(m_free.size(), P2());
    for(std::size_t i = 0; i < m_free.size(); ++i) m_local[m_free[i]] = i;
    m_movable.assign(m_free.size(), 0);
    for(std::size_t i = 0; i < m_free.size(); ++i) {
      bool inside = in_chart(m_free[i]);
      for(std::size_t w : m_neighbours[m_free[i]]) inside = inside && in_chart(w);
      m_movable[i] = inside;
      if(inside) m_position[i] = chart_point(m_free[i]);
    }
    bool moved = false;
    for(int sweep = 0; sweep < 2; ++sweep)
      for(std::size_t i = 0; i < m_free.size(); ++i)
        if(m_movable[i] && newton_step(i)) moved = true;
    if(!moved) return;
    for(std::size_t i = 0; i < m_free.size(); ++i)
      if(m_movable[i]) m_points[m_free[i]] = chart().from_chart(m_domain, m_position[i]);
    const Tally now = tally_laid();
    if(tally_trial().no_worse_than(now)) {
      keep_trial();
    } else {
      for(std::size_t i = 0; i < m_free.size(); ++i) m_points[m_free[i]] = m_old_points[i];
    }
  }

  // One Newton step of the free vertex i in the chart, on the energy of its triangles; whether
  // it moved.
  bool newton_step(std::size_t i)
  {
    const std::size_t v = m_free[i];
    bool ring_inside = true;
    for(std::size_t t : m_around[v])
      for(std::size_t w : m_triangles[t].vertices) ring_inside = ring_inside && (m_local[w] == none || m_movable[m_local[w]]);
    if(!ring_inside) return false;
    double reach = 0; // the ring's size in the chart, for the differences' step
    for(std::size_t w : m_neighbours[v]) {
      const P2 q = corner_at(w);
      reach = (std::max)(reach, std::hypot(q[0] - m_position[i][0], q[1] - m_position[i][1]));
    }
    if(!(reach > 0)) return false;
    bool folded_now = false;
    const P2 x0 = m_position[i];
    const double f0 = ring_energy(i, x0, folded_now);
    const double hstep = 1e-4 * reach;
    bool f;
    const double fx1 = ring_energy(i, {{x0[0] + hstep, x0[1]}}, f), fx0 = ring_energy(i, {{x0[0] - hstep, x0[1]}}, f);
    const double fy1 = ring_energy(i, {{x0[0], x0[1] + hstep}}, f), fy0 = ring_energy(i, {{x0[0], x0[1] - hstep}}, f);
    const double fxy = ring_energy(i, {{x0[0] + hstep, x0[1] + hstep}}, f);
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
      if(!(norm > 0)) return false;
      d[0] = -0.1 * reach * g[0] / norm;
      d[1] = -0.1 * reach * g[1] / norm;
    }
    const double length = std::hypot(d[0], d[1]);
    if(!std::isfinite(length) || length == 0) return false;
    if(length > 0.5 * reach) {
      d[0] *= 0.5 * reach / length;
      d[1] *= 0.5 * reach / length;
    }
    for(int halvings = 0; halvings < 8; ++halvings, d[0] /= 2, d[1] /= 2) {
      const P2 x{{x0[0] + d[0], x0[1] + d[1]}};
      bool folds = false;
      const double e = ring_energy(i, x, folds);
      if(e < f0 && (!folds || folded_now)) {
        m_position[i] = x;
        return true;
      }
    }
    return false;
  }

  // The energy of the triangles around the free vertex i put at x in the chart, with its
  // snapping penalty; `folded` whether one of them folds or is flat.
  double ring_energy(std::size_t i, const P2& x, bool& folded)
  {
    const std::size_t v = m_free[i];
    const P2 keep = m_position[i];
    m_position[i] = x;
    double e = 0;
    folded = false;
    for(std::size_t t : m_around[v]) {
      const auto& tv = m_triangles[t].vertices;
      const P2 a = corner_at(tv[0]), b = corner_at(tv[1]), c = corner_at(tv[2]);
      folded = folded || (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) <= 0;
      e += triangle_energy(t, a, b, c, chart());
    }
    m_position[i] = keep;
    return e + (m_snaps.has(v) ? m_snaps.penalty(v, chart().from_chart(m_domain, x)) : 0.0);
  }

  // What the smoothing left: folds, unlaid triangles, rectangles changed, snapping residual.
  void final_statistics()
  {
    for(const Laid_triangle& l : m_laid) {
      m_stats.flipped_after += flipped(l) ? 1 : 0;
      m_stats.unlaid += l.domain == Laid_triangle::none ? 1 : 0;
    }
    for(std::size_t v = 0; v < m_points.size(); ++v) {
      m_stats.moved_to_other_rectangle += m_points[v].rectangle != m_home[v] ? 1 : 0;
      m_stats.snap_residual = (std::max)(m_stats.snap_residual, m_snaps.residual(v, m_points[v]));
    }
  }

  const Smoothing_statistics& statistics() const { return m_stats; }
  // Per interpolation domain, the vertices that the latest pass's partition left free.
  const std::vector<std::vector<std::size_t>>& free_vertices() const { return m_free_of; }
  const Interpolation_domains& interpolation_domains() const { return m_domains; }
  const std::vector<Laid_triangle>& laid_triangles() const { return m_laid; }

private:
  // Folded: clockwise by more than rounding. Where a separatrix turns at a regular vertex, two
  // edges of one quad lie on a side, and a triangle of it has its three corners there: flat in
  // any map, it can come out of a turned chart (a Vertex domain's power map) a rounding error
  // clockwise, as Interpolation_domains::lay() takes it for flat too.
  static bool flipped(const Laid_triangle& l)
  {
    if(l.domain == Laid_triangle::none) return false;
    double longest = 0;
    for(unsigned k = 0; k < 3; ++k) {
      const auto &a = l.uv[k], &b = l.uv[(k + 1) % 3];
      longest = (std::max)(longest, (b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]));
    }
    return l.signed_area() < -1e-12 * longest;
  }
  // Whether a triangle laid in a Vertex domain holds the chart's origin, the cone point (on its
  // border or at a corner too).
  static bool covers_cone(const Laid_triangle& l)
  {
    if(l.domain == Laid_triangle::none) return false;
    const double orientation = l.signed_area() < 0 ? -1 : 1;
    for(unsigned k = 0; k < 3; ++k) {
      const auto &a = l.uv[k], &b = l.uv[(k + 1) % 3];
      if(orientation * (a[0] * b[1] - a[1] * b[0]) < -1e-12 * std::hypot(a[0], a[1]) * std::hypot(b[0], b[1])) return false;
    }
    return true;
  }

  Laid_triangle lay(std::size_t t) const
  {
    const auto& v = m_triangles[t].vertices;
    return m_domains.lay({{m_points[v[0]], m_points[v[1]], m_points[v[2]]}});
  }
  // Triangle t where its points are now, in domain e (none if e does not hold it).
  Laid_triangle lay_in(std::size_t e, std::size_t t) const
  {
    const auto& tv = m_triangles[t].vertices;
    return m_domains.lay_in(e, {{m_points[tv[0]], m_points[tv[1]], m_points[tv[2]]}});
  }

  // Whether p is on the border of its rectangle.
  bool on_border(const Domain_point& p) const
  {
    const auto& size = m_domain.rectangle(p.rectangle).size;
    const double eps = Quad_domain::side_tolerance(size);
    return !(p.u > eps && p.v > eps && p.u < double(size[0]) - eps && p.v < double(size[1]) - eps);
  }

  // A point that a move left beyond an unglued side (Quad_domain::settled() keeps it there).
  bool off_domain(const Domain_point& p) const
  {
    const auto& size = m_domain.rectangle(p.rectangle).size;
    const double eps = Quad_domain::side_tolerance(size);
    return p.u < -eps || p.v < -eps || p.u > double(size[0]) + eps || p.v > double(size[1]) + eps;
  }

  // The points of all the rectangles where vertex v's point is.
  std::vector<Domain_point> same_points(std::size_t v) const
  {
    return on_border(m_points[v]) ? m_domains.equivalents(m_points[v]) : std::vector<Domain_point>{m_points[v]};
  }

  const Interpolation_domain& chart() const { return m_domains[m_chart]; }

  // The vertex's point in a rectangle of the chart (itself, or the same point across a
  // side), if any.
  bool point_in_chart(std::size_t v, Domain_point& q) const
  {
    if(chart().contains(m_points[v].rectangle)) {
      q = m_points[v];
      return true;
    }
    if(!on_border(m_points[v])) return false;
    for(const Domain_point& x : m_domains.equivalents(m_points[v]))
      if(chart().contains(x.rectangle)) {
        q = x;
        return true;
      }
    return false;
  }

  bool in_chart(std::size_t v) const
  {
    Domain_point q;
    return point_in_chart(v, q);
  }

  P2 chart_point(std::size_t v) const
  {
    Domain_point p;
    const bool found = point_in_chart(v, p);
    CGAL_assertion(found);
    (void)found;
    std::size_t piece = 0;
    while(chart().piece(piece).rectangle != p.rectangle) ++piece; // injective: the only one
    return chart().to_chart(piece, p.u, p.v);
  }

  P2 centroid_in_chart(std::size_t t) const
  {
    P2 c{{0, 0}};
    for(std::size_t v : m_triangles[t].vertices) {
      const P2 q = chart_point(v);
      c[0] += q[0] / 3;
      c[1] += q[1] / 3;
    }
    return c;
  }

  // Where the Newton descent has vertex v in the chart.
  P2 corner_at(std::size_t v) const { return m_local[v] != none ? m_position[m_local[v]] : chart_point(v); }

  // The triangles of the free vertices.
  void touch()
  {
    m_touched.clear();
    for(std::size_t v : m_free) m_touched.insert(m_touched.end(), m_around[v].begin(), m_around[v].end());
    std::sort(m_touched.begin(), m_touched.end());
    m_touched.erase(std::unique(m_touched.begin(), m_touched.end()), m_touched.end());
  }

  // The energy, folds and unlaid triangles among those touched: as they are, and laid anew
  // (into m_trial) from the points as they are now.
  Tally tally_laid() const
  {
    Tally x;
    for(std::size_t t : m_touched) x.add(energy_of(t, m_laid[t]), flipped(m_laid[t]), m_laid[t].domain == Laid_triangle::none);
    for(std::size_t v : m_free) x.energy += m_pulled[v];
    return x;
  }

  Tally tally_trial()
  {
    Tally x;
    for(std::size_t k = 0; k < m_touched.size(); ++k) {
      m_trial[k] = lay(m_touched[k]);
      x.add(energy_of(m_touched[k], m_trial[k]), flipped(m_trial[k]), m_trial[k].domain == Laid_triangle::none);
    }
    for(std::size_t i = 0; i < m_free.size(); ++i) {
      x.energy += m_trial_pulled[i] = m_snaps.penalty(m_free[i], m_points[m_free[i]]);
      x.unlaid += off_domain(m_points[m_free[i]]) ? 1 : 0; // never taken: none is off before
    }
    x.unlaid += uncovered_cones(); // never taken either: all are covered before
    return x;
  }

  void keep_trial()
  {
    for(std::size_t k = 0; k < m_touched.size(); ++k) m_laid[m_touched[k]] = m_trial[k];
    for(std::size_t i = 0; i < m_free.size(); ++i) m_pulled[m_free[i]] = m_trial_pulled[i];
  }

  // The input.
  const Separatrix_graph<PolygonMesh>& m_graph;
  const PolygonMesh& m_mesh;
  const Quad_domain& m_domain;
  VertexPointMap m_vpm;
  double m_aspect_weight; // the exponent of the aspect term of triangle_energy()
  std::vector<vertex_descriptor> m_by_index; // the mesh's vertex of each index
  std::vector<Domain_point>& m_points;       // the parametrization's, which the smoothing moves
  const std::vector<Parametrized_triangle>& m_triangles;
  Interpolation_domains m_domains;
  Crease_snaps m_snaps;
  Domain_partitioner m_partitioner;
  std::vector<std::size_t> m_local; // per vertex, its index in the chart's current numbering, or none

  // Per triangle.
  std::vector<std::array<double, 3>> m_cot;           // of the 3D angles at its corners
  std::vector<double> m_area3;                        // 3D area
  std::vector<std::array<double, 4>> m_inverse_edges; // [e1 e2]^-1 in a frame of its plane
  std::vector<Laid_triangle> m_laid;                  // where it lies now

  // Per vertex.
  std::vector<std::vector<std::size_t>> m_around;     // its triangles
  std::vector<std::vector<std::size_t>> m_neighbours; // sorted
  std::vector<double> m_pulled;                       // snapping penalty where it is now
  std::vector<char> m_on_mesh_boundary;               // never moves
  std::vector<std::size_t> m_home;                    // its rectangle before smoothing
  std::vector<std::vector<std::size_t>> m_cones_on_border; // per interpolation domain: find_cones_on_borders()
  std::vector<std::pair<std::size_t, std::vector<std::size_t>>> m_watched_cones; // of the chart being moved: watch_cones()

  // The latest pass's partition, and the chart being moved: its domain, its free vertices (less
  // those held by torn triangles) and their triangles.
  std::vector<std::vector<std::size_t>> m_free_of;
  std::size_t m_chart = 0;
  std::vector<std::size_t> m_free, m_touched;
  Tally m_before;                     // the touched triangles before the move
  std::vector<Laid_triangle> m_trial; // per touched triangle, laid from the points tried
  std::vector<double> m_trial_pulled; // per free vertex, its penalty at the point tried
  // Per free vertex: its chart position before the solve, the solve's target, its position
  // in the Newton descent, its point before a move, whether the descent may move it.
  std::vector<P2> m_old_position, m_target, m_position;
  std::vector<Domain_point> m_old_points;
  std::vector<char> m_movable;

  Smoothing_statistics m_stats;
};

} // namespace internal
} // namespace Quad_domains
} // namespace CGAL

#endif
