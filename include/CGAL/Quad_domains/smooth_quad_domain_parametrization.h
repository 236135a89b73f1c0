// Global smoothing of the parametrization over the domain (Sec. 4.4). Every triangle of M is
// laid in the frame of its patch's rectangle; a vertex kept in another rectangle (one on the
// patch's border) reaches that frame by the gluing of the side between them, a rotation by
// quarter turns plus a translation, which preserves the conformal (Dirichlet) energy. So the
// energy of the whole parametrization is one quadratic form of the free positions, with the
// vertices at the domain's corners fixed; passes step towards its minimum by a sparse solve,
// each step shortened until no triangle flips, so the energy never increases. A vertex may end
// beyond the sides of its rectangle: it is then moved into the rectangle where it lies.
#ifndef CGAL_QUAD_DOMAINS_SMOOTH_QUAD_DOMAIN_PARAMETRIZATION_H
#define CGAL_QUAD_DOMAINS_SMOOTH_QUAD_DOMAIN_PARAMETRIZATION_H

#include <CGAL/Quad_domains/Quad_domain.h>
#include <CGAL/Quad_domains/parametrize_over_quad_domain.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/properties.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Quad_domains {

/// \ingroup PkgQuadDomainsRef
/// What the smoothing did.
struct Smoothing_statistics
{
  std::vector<double> energy;     ///< the Dirichlet energy before the first pass and after each pass
  std::vector<double> step;       ///< per pass, the fraction of the step to the minimum taken (0: a vertex-by-vertex pass)
  std::size_t flipped_before = 0; ///< triangles of negative area in the initial parametrization
  std::size_t flipped_after = 0;  ///< and after smoothing
  std::size_t moved_to_other_rectangle = 0; ///< vertices that ended in another rectangle
};

namespace internal {

// p' = rotate(turns, p) + shift: how a point of one rectangle's frame is seen from a neighbour's.
struct Rigid_map
{
  unsigned turns = 0;
  std::array<double, 2> shift{{0, 0}};
  std::array<double, 2> operator()(const std::array<double, 2>& p) const
  {
    const std::array<double, 2> r = Quad_domain::rotate(turns, p[0], p[1]);
    return {r[0] + shift[0], r[1] + shift[1]};
  }
};

// The map across side `s`, as a Rigid_map.
inline Rigid_map rigid_across(const Quad_domain& d, Domain_side s)
{
  Rigid_map m;
  m.turns = d.quarter_turns(s);
  m.shift = d.across(s, 0, 0);
  return m;
}

} // namespace internal

/// \ingroup PkgQuadDomainsRef
/// Smooths `parametrization` (from `parametrize_over_quad_domain()` on the same graph and
/// domain) in `passes` passes at most, stopping earlier when a pass lowers the energy by less
/// than `tolerance` times it. Updates its vertex points and triangles.
/// \param np optional `vertex_point_map` of the mesh of `graph`
template <class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Smoothing_statistics smooth_quad_domain_parametrization(const Separatrix_graph<PolygonMesh>& graph, const Quad_domain& domain,
                                                        Quad_domain_parametrization& parametrization,
                                                        std::size_t passes = 8, double tolerance = 1e-4,
                                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef std::array<double, 2> P2;
  const PolygonMesh& mesh = graph.mesh();
  const auto& index = graph.indices();
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, mesh));
  const auto by_index = index.vertices_by_index(mesh);
  const std::size_t none = Quad_domain::none;
  std::vector<Domain_point>& points = parametrization.vertex_points;

  // Unknowns: every vertex that is not at a corner of the domain.
  std::vector<std::size_t> unknown(points.size(), none);
  std::size_t n = 0;
  for(std::size_t v = 0; v < points.size(); ++v)
    if(points[v].rectangle != none && graph.node_of_vertex(by_index[v]) == Separatrix_graph<PolygonMesh>::none)
      unknown[v] = n++;

  // Each triangle corner: its vertex's unknown seen through a rigid map, or a fixed point.
  struct Corner
  {
    std::size_t unknown;    // none: fixed at `fixed`
    internal::Rigid_map map; // from the vertex's rectangle into the triangle's
    P2 fixed;
  };
  struct Triangle
  {
    std::size_t rectangle;
    std::array<Corner, 3> corners;
    std::array<double, 3> cot; // of the 3D angle at each corner
  };
  std::vector<Triangle> triangles;
  // A vertex whose rectangle is not across a side from one of its triangles' (it can only be
  // next to a corner) stays where it is: one look for them, then the triangles for good.
  std::vector<std::size_t> unmatched;
  for(int round = 0; round < 2; ++round) {
  triangles.clear();
  unmatched.clear();
  for(std::size_t r = 0; r < parametrization.triangles.size(); ++r)
    for(const Parametrized_triangle& t : parametrization.triangles[r]) {
      Triangle tri;
      tri.rectangle = r;
      for(unsigned c = 0; c < 3; ++c) {
        const std::size_t v = t.vertices[c];
        Corner& k = tri.corners[c];
        k.unknown = unknown[v];
        k.fixed = t.uv[c];
        if(k.unknown == none) continue;
        const Domain_point& p = points[v];
        const P2 at{p.u, p.v};
        auto near = [&](const P2& q) { return std::abs(q[0] - t.uv[c][0]) + std::abs(q[1] - t.uv[c][1]) < 1e-6 * (1 + std::abs(q[0]) + std::abs(q[1])); };
        bool found = p.rectangle == r && near(at);
        for(unsigned s = 0; s < 4 && !found; ++s) {
          const Domain_side from = domain.glued({r, s});
          if(from.rectangle != p.rectangle) continue;
          const internal::Rigid_map m = internal::rigid_across(domain, from);
          if(near(m(at))) {
            k.map = m;
            found = true;
          }
        }
        if(!found) unmatched.push_back(v);
      }
      std::array<typename boost::property_traits<decltype(vpm)>::value_type, 3> q;
      for(unsigned c = 0; c < 3; ++c) q[c] = get(vpm, by_index[t.vertices[c]]);
      for(unsigned c = 0; c < 3; ++c) {
        const auto a = q[(c + 1) % 3] - q[c], b = q[(c + 2) % 3] - q[c];
        const double cross = std::sqrt(CGAL::to_double(CGAL::cross_product(a, b).squared_length()));
        tri.cot[c] = cross > 0 ? CGAL::to_double(a * b) / cross : 0.0;
      }
      triangles.push_back(tri);
    }
  if(unmatched.empty()) break;
  for(std::size_t v : unmatched) unknown[v] = none;
  n = 0;
  for(std::size_t v = 0; v < points.size(); ++v)
    if(unknown[v] != none) unknown[v] = n++;
  }

  std::vector<double> x(2 * n);
  for(std::size_t v = 0; v < points.size(); ++v)
    if(unknown[v] != none) {
      x[2 * unknown[v]] = points[v].u;
      x[2 * unknown[v] + 1] = points[v].v;
    }
  auto position = [&](const Corner& k, const std::vector<double>& at) -> P2 {
    if(k.unknown == none) return k.fixed;
    return k.map({at[2 * k.unknown], at[2 * k.unknown + 1]});
  };
  auto energy = [&](const std::vector<double>& at) {
    double e = 0;
    for(const Triangle& t : triangles)
      for(unsigned c = 0; c < 3; ++c) {
        const P2 a = position(t.corners[(c + 1) % 3], at), b = position(t.corners[(c + 2) % 3], at);
        e += 0.5 * t.cot[c] * ((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]));
      }
    return 0.5 * e;
  };
  auto flipped = [&](const std::vector<double>& at) {
    std::size_t f = 0;
    for(const Triangle& t : triangles) {
      const P2 a = position(t.corners[0], at), b = position(t.corners[1], at), c = position(t.corners[2], at);
      f += (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) < 0 ? 1 : 0;
    }
    return f;
  };

  Smoothing_statistics stats;
  stats.flipped_before = flipped(x);
  stats.energy.push_back(energy(x));

  // The minimum: the energy is sum over edges of w |p'_i - p'_j|^2 / 2 with p' = R x + t, so its
  // gradient is linear in x; assemble H x = b once.
  typedef Eigen::SparseMatrix<double> Matrix;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Eigen::Index(2 * n));
  auto rotation = [](unsigned turns) {
    const P2 cx = Quad_domain::rotate(turns, 1, 0), cy = Quad_domain::rotate(turns, 0, 1);
    return std::array<double, 4>{cx[0], cy[0], cx[1], cy[1]}; // row-major 2x2
  };
  for(const Triangle& t : triangles)
    for(unsigned c = 0; c < 3; ++c) {
      // The edge opposite corner c, weighted by cot / 2 (the energy's 1/2 folded in).
      const double w = 0.5 * t.cot[c];
      const Corner& i = t.corners[(c + 1) % 3];
      const Corner& j = t.corners[(c + 2) % 3];
      for(int side = 0; side < 2; ++side) {
        const Corner& a = side == 0 ? i : j;
        const Corner& b = side == 0 ? j : i;
        if(a.unknown == none) continue;
        // d/dx_a of w |R_a x_a + t_a - p_b|^2 / 2 ... = w R_a^T (R_a x_a + t_a - p_b)
        const std::array<double, 4> ra = rotation(a.map.turns);
        for(int r = 0; r < 2; ++r)
          entries.emplace_back(Eigen::Index(2 * a.unknown + r), Eigen::Index(2 * a.unknown + r), w);
        P2 constant = a.map.shift;
        if(b.unknown == none) {
          constant[0] -= b.fixed[0];
          constant[1] -= b.fixed[1];
        } else {
          const std::array<double, 4> rb = rotation(b.map.turns);
          // - w R_a^T R_b x_b
          for(int r = 0; r < 2; ++r)
            for(int col = 0; col < 2; ++col) {
              const double m = ra[0 * 2 + r] * rb[0 * 2 + col] + ra[1 * 2 + r] * rb[1 * 2 + col];
              if(m != 0) entries.emplace_back(Eigen::Index(2 * a.unknown + r), Eigen::Index(2 * b.unknown + col), -w * m);
            }
          constant[0] -= b.map.shift[0];
          constant[1] -= b.map.shift[1];
        }
        for(int r = 0; r < 2; ++r)
          rhs[Eigen::Index(2 * a.unknown + r)] -= w * (ra[0 * 2 + r] * constant[0] + ra[1 * 2 + r] * constant[1]);
      }
    }
  std::vector<double> best(x);
  Matrix h(Eigen::Index(2 * n), Eigen::Index(2 * n));
  h.setFromTriplets(entries.begin(), entries.end());
  if(n > 0) {
    Eigen::SimplicialLDLT<Matrix> solver(h);
    if(solver.info() != Eigen::Success) throw std::runtime_error("smoothing: the energy's system could not be factored");
    const Eigen::VectorXd solution = solver.solve(rhs);
    for(std::size_t i = 0; i < 2 * n; ++i) best[i] = solution[Eigen::Index(i)];
  }

  // First one step towards the minimum, halved until no more triangles are flipped than before;
  // along that segment the (convex) energy only decreases. Then passes that move one vertex at
  // a time to its best place given the others (the energy decreases at each), kept only where
  // none of its triangles flips: what a single solve cannot reach without folding.
  for(std::size_t pass = 0; pass < 1 && n > 0; ++pass) {
    double alpha = 1;
    std::vector<double> trial(x.size());
    bool taken = false;
    for(int halvings = 0; halvings < 12; ++halvings, alpha /= 2) {
      for(std::size_t i = 0; i < x.size(); ++i) trial[i] = x[i] + alpha * (best[i] - x[i]);
      if(flipped(trial) <= stats.flipped_before && energy(trial) <= stats.energy.back()) {
        taken = true;
        break;
      }
    }
    if(!taken) break;
    x.swap(trial);
    stats.step.push_back(alpha);
    stats.energy.push_back(energy(x));
    if(alpha == 1 || stats.energy[stats.energy.size() - 2] - stats.energy.back() <= tolerance * stats.energy.back()) break;
  }
  std::vector<std::vector<std::size_t>> around(n); // triangles of each unknown
  for(std::size_t t = 0; t < triangles.size(); ++t)
    for(const Corner& k : triangles[t].corners)
      if(k.unknown != none && (around[k.unknown].empty() || around[k.unknown].back() != t)) around[k.unknown].push_back(t);
  auto positive = [&](std::size_t t, const std::vector<double>& at) {
    const P2 a = position(triangles[t].corners[0], at), b = position(triangles[t].corners[1], at), c = position(triangles[t].corners[2], at);
    return !((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) < 0);
  };
  for(std::size_t pass = 0; pass < passes && n > 0; ++pass) {
    const std::vector<double> before = x;
    for(std::size_t a = 0; a < n; ++a) {
      // Rows 2a, 2a + 1 of H x = b, solved for x_a (H is symmetric: read its columns).
      double haa[2][2] = {{0, 0}, {0, 0}};
      double r[2] = {rhs[Eigen::Index(2 * a)], rhs[Eigen::Index(2 * a + 1)]};
      for(int row = 0; row < 2; ++row)
        for(Matrix::InnerIterator it(h, Eigen::Index(2 * a + row)); it; ++it) {
          const std::size_t col = std::size_t(it.row());
          if(col / 2 == a) haa[row][col % 2] += it.value();
          else r[row] -= it.value() * x[col];
        }
      const double det = haa[0][0] * haa[1][1] - haa[0][1] * haa[1][0];
      if(!(haa[0][0] > 0) || !(det > 0)) continue;
      const double old_u = x[2 * a], old_v = x[2 * a + 1];
      std::size_t bad_before = 0;
      for(std::size_t t : around[a]) bad_before += positive(t, x) ? 0 : 1;
      x[2 * a] = (haa[1][1] * r[0] - haa[0][1] * r[1]) / det;
      x[2 * a + 1] = (haa[0][0] * r[1] - haa[1][0] * r[0]) / det;
      std::size_t bad_after = 0;
      for(std::size_t t : around[a]) bad_after += positive(t, x) ? 0 : 1;
      if(bad_after > bad_before || (bad_after > 0 && bad_after == bad_before)) {
        x[2 * a] = old_u;
        x[2 * a + 1] = old_v;
      }
    }
    const double e = energy(x);
    if(!(e <= stats.energy.back())) { // rounding only: each move lowers the energy
      x = before;
      break;
    }
    stats.step.push_back(0);
    stats.energy.push_back(e);
    if(stats.energy[stats.energy.size() - 2] - stats.energy.back() <= tolerance * stats.energy.back()) break;
  }
  stats.flipped_after = flipped(x);

  // Back into the parametrization: triangles in their rectangle's frame, then each vertex in the
  // rectangle where it now lies (across the side it went beyond, as often as needed).
  // A triangle whose centre went beyond its rectangle's sides is laid in the rectangle where
  // the centre now is, so that each rectangle lists the triangles over it.
  auto beyond_side = [&](std::size_t r, const P2& p) {
    const auto& size = domain.rectangle(r).size;
    const std::array<double, 4> beyond{-p[1], p[0] - double(size[0]), p[1] - double(size[1]), -p[0]};
    unsigned side = 0;
    for(unsigned k = 1; k < 4; ++k)
      if(beyond[k] > beyond[side]) side = k;
    return beyond[side] > 0 ? int(side) : -1;
  };
  std::vector<std::vector<Parametrized_triangle>> laid(parametrization.triangles.size());
  std::size_t ti = 0;
  for(std::size_t r = 0; r < parametrization.triangles.size(); ++r)
    for(Parametrized_triangle t : parametrization.triangles[r]) {
      for(unsigned c = 0; c < 3; ++c) t.uv[c] = position(triangles[ti].corners[c], x);
      ++ti;
      std::size_t at = r;
      for(int steps = 0; steps < 4; ++steps) {
        const P2 centre{(t.uv[0][0] + t.uv[1][0] + t.uv[2][0]) / 3, (t.uv[0][1] + t.uv[1][1] + t.uv[2][1]) / 3};
        const int side = beyond_side(at, centre);
        if(side < 0) break;
        const Domain_side s{at, unsigned(side)};
        for(unsigned c = 0; c < 3; ++c) t.uv[c] = domain.across(s, t.uv[c][0], t.uv[c][1]);
        at = domain.glued(s).rectangle;
      }
      laid[at].push_back(t);
    }
  parametrization.triangles.swap(laid);
  for(std::size_t v = 0; v < points.size(); ++v) {
    if(unknown[v] == none) continue;
    Domain_point p{points[v].rectangle, x[2 * unknown[v]], x[2 * unknown[v] + 1]};
    const std::size_t home = p.rectangle;
    for(int steps = 0; steps < 4; ++steps) {
      const int side = beyond_side(p.rectangle, {p.u, p.v}); // the side it is farthest beyond
      if(side < 0) break;
      const P2 q = domain.across({p.rectangle, unsigned(side)}, p.u, p.v);
      p = Domain_point{domain.glued({p.rectangle, unsigned(side)}).rectangle, q[0], q[1]};
    }
    stats.moved_to_other_rectangle += p.rectangle != home ? 1 : 0;
    points[v] = p;
  }
  return stats;
}

} // namespace Quad_domains
} // namespace CGAL

#endif
