// The smoothing of the parametrization (Sec. 4.4) step by step, through
// internal::Parametrization_smoother: what each pass may and may not do, its energy re-derived
// from the 3D points and the domain points, and the named parameters that bound the passes.
#include "test_support.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h> // first: not every header includes a kernel
#include <CGAL/Surface_mesh.h>
#include <CGAL/simplify_quad_domain.h>

#include <CGAL/Quad_domains/Interpolation_domain.h>
#include <CGAL/Quad_domains/generate_quad_meshes.h>
#include <CGAL/Quad_domains/parametrize_over_quad_domain.h>
#include <CGAL/Quad_domains/read_quad_mesh.h>
#include <CGAL/Quad_domains/smooth_quad_domain_parametrization.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace {

namespace QD = CGAL::Quad_domains;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Edge_index edge_descriptor;
typedef boost::property_map<Mesh, CGAL::vertex_point_t>::const_type Vertex_point_map;
typedef QD::internal::Parametrization_smoother<Mesh, Vertex_point_map> Smoother;
typedef CGAL::Static_boolean_property_map<edge_descriptor, false> No_creases;
typedef Mesh::Property_map<edge_descriptor, bool> Crease_map;

// A generated mesh, its simplified graph and sized domain, and the parametrization over that
// domain before any smoothing.
struct Smoothing_case
{
  std::string name;
  Mesh mesh;
  std::unique_ptr<QD::Quad_domain_result<Mesh>> result; // refers to `mesh`
  QD::Quad_domain_parametrization initial;
  bool snap = false; // with the creases of "e:crease" snapped (Sec. 4.5)

  const QD::Separatrix_graph<Mesh>& graph() const { return result->simplified_graph; }
  const QD::Quad_domain& domain() const { return result->domain; }
  Vertex_point_map points() const { return get(CGAL::vertex_point, mesh); }
  Crease_map creases() const { return mesh.property_map<edge_descriptor, bool>("e:crease").first; }

  // A smoother of `parametrization` (a copy of `start`, by default `initial`), prepared for its
  // first pass.
  std::unique_ptr<Smoother> smoother(QD::Quad_domain_parametrization& parametrization,
                                     const QD::Quad_domain_parametrization* start = nullptr,
                                     double aspect_weight = QD::default_smoothing_aspect_weight) const
  {
    parametrization = start != nullptr ? *start : initial;
    std::unique_ptr<Smoother> s(new Smoother(graph(), domain(), parametrization, points(), aspect_weight));
    if(snap) s->prepare(creases(), QD::Feature_handling::snap, 1.0);
    else s->prepare(No_creases(), QD::Feature_handling::none, 1.0);
    return s;
  }
};

template <class NamedParameters>
std::unique_ptr<Smoothing_case> make_case(const std::string& name, const std::function<void(Mesh&)>& generate,
                                          const NamedParameters& np, bool snap = false)
{
  std::unique_ptr<Smoothing_case> c(new Smoothing_case);
  c->name = name;
  c->snap = snap;
  generate(c->mesh);
  if(snap) {
    Crease_map creases = c->mesh.add_property_map<edge_descriptor, bool>("e:crease", false).first;
    CGAL::Polygon_mesh_processing::detect_sharp_edges(c->mesh, 60, creases);
  }
  c->result.reset(new QD::Quad_domain_result<Mesh>(CGAL::simplify_quad_domain(c->mesh, np)));
  EXPECT_TRUE(c->result->has_domain) << name << ": " << c->result->domain_error;
  if(c->result->has_domain) c->initial = QD::parametrize_over_quad_domain(c->graph(), c->domain());
  return c;
}

// The generated meshes: a twisted cube (only Vertex domains in its partitions), a helical torus
// simplified little (Vertex, Edge and Face domains), a grid with holes (boundaries).
const std::vector<std::unique_ptr<Smoothing_case>>& cases()
{
  static std::vector<std::unique_ptr<Smoothing_case>> all;
  if(all.empty()) {
    all.push_back(make_case("twisted cube 8/1", [](Mesh& m) { QD::make_twisted_cube(8, 1, m); }, QD::parameters::default_values()));
    all.push_back(make_case("helical torus, 5 moves", [](Mesh& m) { QD::make_helical_torus(24, 16, 5, {{3, 3}, {15, 10}}, m); },
                            QD::parameters::max_moves(5)));
    all.push_back(make_case("grid 8x6, two holes", [](Mesh& m) { QD::make_quad_grid(8, 6, {{2, 2}, {5, 3}}, m); },
                            QD::parameters::default_values()));
  }
  return all;
}

// The twisted cube 16/3 with its creases snapped: the energy counts the snapping penalties.
const Smoothing_case& snapped_case()
{
  static const std::unique_ptr<Smoothing_case> c =
      make_case("twisted cube 16/3, creases snapped", [](Mesh& m) { QD::make_twisted_cube(16, 3, m); },
                QD::parameters::feature_handling(QD::Feature_handling::snap), true);
  return *c;
}

bool same_point(const QD::Domain_point& a, const QD::Domain_point& b)
{
  return a.rectangle == b.rectangle && a.u == b.u && a.v == b.v;
}

std::size_t count_different(const std::vector<QD::Domain_point>& a, const std::vector<QD::Domain_point>& b)
{
  EXPECT_EQ(a.size(), b.size());
  std::size_t n = 0;
  for(std::size_t i = 0; i < a.size() && i < b.size(); ++i) n += same_point(a[i], b[i]) ? 0 : 1;
  return n;
}

// Each triangle laid afresh from the points.
std::vector<QD::Laid_triangle> lay_all(const Smoothing_case& c, const QD::Quad_domain_parametrization& p)
{
  const QD::Interpolation_domains domains(c.domain());
  std::vector<QD::Laid_triangle> laid;
  for(const auto& t : p.triangles)
    laid.push_back(domains.lay({{p.vertex_points[t.vertices[0]], p.vertex_points[t.vertices[1]], p.vertex_points[t.vertices[2]]}}));
  return laid;
}

// `c.initial` with each vertex inside its rectangle moved by up to `amount` units of the domain
// along each axis (pseudo-randomly, the same each run), staying inside: a tangled start, with
// folds, where the guards of the moves matter.
QD::Quad_domain_parametrization jittered(const Smoothing_case& c, double amount)
{
  QD::Quad_domain_parametrization p = c.initial;
  unsigned long long state = 20110406;
  auto next = [&]() { // in [-1, 1)
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) / double(1ull << 52) - 1;
  };
  const double margin = 1e-3;
  for(QD::Domain_point& x : p.vertex_points) {
    if(x.rectangle == QD::Quad_domain::none) continue;
    const double w = double(c.domain().rectangle(x.rectangle).size[0]), h = double(c.domain().rectangle(x.rectangle).size[1]);
    if(!(x.u > margin && x.v > margin && x.u < w - margin && x.v < h - margin)) continue; // on a side: also elsewhere
    x.u = (std::min)((std::max)(x.u + amount * next(), margin), w - margin);
    x.v = (std::min)((std::max)(x.v + amount * next(), margin), h - margin);
  }
  return p;
}

std::set<std::size_t> folded(const std::vector<QD::Laid_triangle>& laid)
{
  std::set<std::size_t> out;
  for(std::size_t t = 0; t < laid.size(); ++t)
    if(laid[t].domain != QD::Laid_triangle::none && laid[t].signed_area() < 0) out.insert(t);
  return out;
}

// Per laid triangle, its 3D area and the Jacobian G = [g1 g2] of the map from its chart to the
// surface (the inverse of the map the smoothing differentiates), G = [p1 - p0, p2 - p0]
// [q1 - q0, q2 - q0]^-1; false for a folded or flat one.
bool chart_jacobian(const Smoothing_case& c, const QD::Quad_domain_parametrization& p, const QD::Laid_triangle& laid,
                    std::size_t t, double& area, K::Vector_3& g1, K::Vector_3& g2)
{
  const auto by_index = c.graph().indices().vertices_by_index(c.mesh);
  const auto& v = p.triangles[t].vertices;
  const K::Point_3 p0 = c.mesh.point(by_index[v[0]]);
  const K::Vector_3 e1 = c.mesh.point(by_index[v[1]]) - p0, e2 = c.mesh.point(by_index[v[2]]) - p0;
  area = 0.5 * std::sqrt(CGAL::cross_product(e1, e2).squared_length());
  const auto& q = laid.uv;
  const double a = q[1][0] - q[0][0], b = q[2][0] - q[0][0], cc = q[1][1] - q[0][1], d = q[2][1] - q[0][1];
  const double det = a * d - b * cc;
  if(!(det > 0)) return false;
  // [q1 - q0, q2 - q0]^-1 = [d -b; -cc a] / det; its columns combine e1 and e2.
  g1 = (d * e1 - cc * e2) / det;
  g2 = (-b * e1 + a * e2) / det;
  return true;
}

// The sum over the laid triangles of their 3D areas times `energy(laid, g1, g2)` for their
// Jacobians G = [g1 g2] (chart_jacobian()); folded or flat ones count the barrier; each capped by it.
double sum_over_laid(const Smoothing_case& c, const QD::Quad_domain_parametrization& p,
                     const std::function<double(const QD::Laid_triangle&, K::Vector_3, K::Vector_3)>& energy)
{
  const std::vector<QD::Laid_triangle> laid = lay_all(c, p);
  double sum = 0;
  for(std::size_t t = 0; t < p.triangles.size(); ++t) {
    if(laid[t].domain == QD::Laid_triangle::none) continue;
    double area;
    K::Vector_3 g1, g2;
    const double e = chart_jacobian(c, p, laid[t], t, area, g1, g2) ? energy(laid[t], g1, g2) : Smoother::barrier;
    sum += area * (std::min)(e, Smoother::barrier);
  }
  return sum;
}

// The MIPS energy re-derived (the smoothing's at aspect weight 1): per laid triangle, (s1/s2 +
// s2/s1)/2 for the singular values of G (the inverse of the map the smoothing differentiates:
// the same ratio), from the Gram matrix G^T G.
double mips_sum(const Smoothing_case& c, const QD::Quad_domain_parametrization& p)
{
  return sum_over_laid(c, p, [](const QD::Laid_triangle&, K::Vector_3 g1, K::Vector_3 g2) {
    const double m11 = g1 * g1, m12 = g1 * g2, m22 = g2 * g2;
    const double half_trace = 0.5 * (m11 + m22), root = std::sqrt((std::max)(0.0, half_trace * half_trace - (m11 * m22 - m12 * m12)));
    const double s1 = std::sqrt(half_trace + root), s2 = std::sqrt((std::max)(0.0, half_trace - root));
    return s2 > 0 ? 0.5 * (s1 / s2 + s2 / s1) : Smoother::barrier;
  });
}

// The smoothing energy at aspect weight w re-derived from the surface: per laid triangle, the
// images x_u and x_v on the surface of its rectangle's two directions (G turned back to the
// rectangle's frame where the chart is a power map, by the rectangle's u direction in the chart
// at the triangle's centroid), |x_u| |x_v| / |x_u x x_v| (1 / sin of their angle) times
// ((r + 1/r) / 2)^w for r = |x_u| / |x_v|.
double angle_and_aspect_sum(const Smoothing_case& c, const QD::Quad_domain_parametrization& p, double w)
{
  const QD::Interpolation_domains domains(c.domain());
  return sum_over_laid(c, p, [&](const QD::Laid_triangle& laid, K::Vector_3 xu, K::Vector_3 xv) {
    const QD::Interpolation_domain& chart = domains[laid.domain];
    if(chart.kind() == QD::Interpolation_domain::vertex && chart.number_of_pieces() != 4) {
      const auto& q = laid.uv;
      const QD::Interpolation_domain::Chart_point centroid{{(q[0][0] + q[1][0] + q[2][0]) / 3, (q[0][1] + q[1][1] + q[2][1]) / 3}};
      const std::size_t piece = chart.piece_at(c.domain(), centroid);
      const QD::Interpolation_domain::Chart_point in_rectangle = chart.from_chart(piece, centroid);
      const QD::Interpolation_domain::Chart_point ahead = chart.to_chart(piece, in_rectangle[0] + 1e-6, in_rectangle[1]);
      const double dx = ahead[0] - centroid[0], dy = ahead[1] - centroid[1], n = std::hypot(dx, dy);
      const K::Vector_3 along_u = (dx * xu + dy * xv) / n, along_v = (-dy * xu + dx * xv) / n;
      xu = along_u;
      xv = along_v;
    }
    const double lu = std::sqrt(xu * xu), lv = std::sqrt(xv * xv);
    const double cross = std::sqrt(CGAL::cross_product(xu, xv).squared_length());
    return cross > 0 ? lu * lv / cross * std::pow(0.5 * (lu / lv + lv / lu), w) : Smoother::barrier;
  });
}

TEST(Smoothing, NoPassRaisesTheEnergy)
{
  std::vector<const Smoothing_case*> all;
  for(const auto& c : cases()) all.push_back(c.get());
  all.push_back(&snapped_case());
  for(const Smoothing_case* c : all) {
    SCOPED_TRACE(c->name);
    QD::Quad_domain_parametrization p;
    const auto s = c->smoother(p);
    EXPECT_EQ(s->statistics().energy.size(), 1u);
    EXPECT_EQ(s->statistics().energy.front(), s->total_energy());
    if(c->snap) {
      EXPECT_GT(s->statistics().snapped_edges, 0u);
    }
    const double initial = s->total_energy();
    for(std::size_t pass = 0; pass < 6; ++pass) {
      const double before = s->total_energy();
      s->smooth_pass(pass);
      EXPECT_LE(s->total_energy(), before) << "pass " << pass;
      EXPECT_EQ(s->statistics().energy.back(), s->total_energy());
    }
    EXPECT_EQ(s->statistics().energy.size(), 7u);
    // Something happened (the grid's initial map is already conformal: equal is all it can do).
    if(c->name.find("grid") == std::string::npos) {
      EXPECT_LT(s->total_energy(), initial);
    }
  }
}

TEST(Smoothing, APassFoldsNoTriangleThatWasNotFolded)
{
  for(const auto& c : cases())
    for(double amount : {0.0, 0.3}) { // from the initial map, and from a tangled one
      SCOPED_TRACE(c->name + (amount > 0 ? ", jittered" : ""));
      const QD::Quad_domain_parametrization start = jittered(*c, amount);
      QD::Quad_domain_parametrization p;
      const auto s = c->smoother(p, &start);
      const std::size_t initially = folded(lay_all(*c, p)).size();
      EXPECT_EQ(initially, s->statistics().flipped_before);
      for(std::size_t pass = 0; pass < 6; ++pass) {
        const std::set<std::size_t> before = folded(lay_all(*c, p));
        s->smooth_pass(pass);
        for(std::size_t t : folded(lay_all(*c, p))) EXPECT_EQ(before.count(t), 1u) << "pass " << pass << " folds triangle " << t;
      }
      std::cout << c->name << (amount > 0 ? ", jittered" : "") << ": " << initially << " folded triangles, "
                << folded(lay_all(*c, p)).size() << " after 6 passes\n";
    }
}

// The singular corners (interior nodes of valence other than 4) whose corner point no triangle
// holds, every triangle laid in the corner's Vertex domain (the cone point is its origin; on a
// triangle's border or at its corner counts).
std::vector<std::size_t> uncovered_corners(const QD::Quad_domain& d, const QD::Quad_domain_parametrization& p)
{
  const QD::Interpolation_domains domains(d);
  std::vector<std::size_t> uncovered;
  for(std::size_t n = 0; n < d.number_of_nodes(); ++n) {
    if(d.node_valence(n) == 4 || d.is_boundary_node(n)) continue;
    bool covered = false;
    for(std::size_t t = 0; t < p.triangles.size() && !covered; ++t) {
      const auto& v = p.triangles[t].vertices;
      const QD::Laid_triangle l = domains.lay_in(domains.vertex_domain(n), {{p.vertex_points[v[0]], p.vertex_points[v[1]], p.vertex_points[v[2]]}});
      if(l.domain == QD::Laid_triangle::none) continue;
      const double sign = l.signed_area() < 0 ? -1 : 1;
      covered = true;
      for(unsigned k = 0; k < 3; ++k) {
        const auto &a = l.uv[k], &b = l.uv[(k + 1) % 3];
        covered = covered && sign * (a[0] * b[1] - a[1] * b[0]) >= -1e-12 * std::hypot(a[0], a[1]) * std::hypot(b[0], b[1]);
      }
    }
    if(!covered) uncovered.push_back(n);
  }
  return uncovered;
}

// No pass uncovers a singular corner's point: a chart that shows only some of the corner's
// rectangles (it lies on the chart's border) cannot see a triangle leave it. On drillhole
// simplified and mapped afresh at its final sizes, the first pass uncovered a valence-3 corner
// (the remesh's sample there then lay in no triangle, in a quad opened to 180 degrees).
TEST(Smoothing, NoPassUncoversASingularCorner)
{
  for(const auto& c : cases()) {
    SCOPED_TRACE(c->name);
    QD::Quad_domain_parametrization p;
    const auto s = c->smoother(p);
    EXPECT_TRUE(uncovered_corners(c->domain(), p).empty());
    for(std::size_t pass = 0; pass < 6; ++pass) {
      s->smooth_pass(pass);
      EXPECT_TRUE(uncovered_corners(c->domain(), p).empty()) << "pass " << pass;
    }
  }
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  Mesh m;
  ASSERT_FALSE(QD::read_quad_mesh((std::filesystem::path(dir) / "drillhole_quad.off").string(), m).has_errors());
  const QD::Quad_domain_result<Mesh> r = CGAL::simplify_quad_domain(m);
  ASSERT_TRUE(r.has_domain) << r.domain_error;
  QD::Quad_domain_parametrization p = QD::parametrize_over_quad_domain(r.simplified_graph, r.domain);
  EXPECT_TRUE(uncovered_corners(r.domain, p).empty());
  Smoother s(r.simplified_graph, r.domain, p, get(CGAL::vertex_point, m));
  s.prepare(No_creases(), QD::Feature_handling::none, 1.0);
  std::size_t corners = 0;
  for(std::size_t n = 0; n < r.domain.number_of_nodes(); ++n) corners += r.domain.node_valence(n) != 4 && !r.domain.is_boundary_node(n) ? 1 : 0;
  for(std::size_t pass = 0; pass < 6; ++pass) {
    s.smooth_pass(pass);
    const std::vector<std::size_t> uncovered = uncovered_corners(r.domain, p);
    EXPECT_TRUE(uncovered.empty()) << "pass " << pass << ": " << uncovered.size() << " of " << corners << " singular corners uncovered, the first node " << (uncovered.empty() ? 0 : uncovered[0]);
  }
  std::cout << "drillhole: " << r.domain.number_of_rectangles() << " rectangles, " << corners << " singular corners covered after 6 passes\n";
}

TEST(Smoothing, OnlyTheFreeVerticesOfAPassMove)
{
  for(const auto& c : cases()) {
    SCOPED_TRACE(c->name);
    QD::Quad_domain_parametrization p;
    const auto s = c->smoother(p);
    std::vector<char> on_boundary(p.vertex_points.size(), 0);
    for(auto v : c->mesh.vertices()) on_boundary[c->graph().indices()(v)] = CGAL::is_border(v, c->mesh) ? 1 : 0;
    std::size_t moved = 0;
    for(std::size_t pass = 0; pass < 6; ++pass) {
      const std::vector<QD::Domain_point> before = p.vertex_points;
      s->smooth_pass(pass);
      std::vector<char> free(p.vertex_points.size(), 0);
      std::size_t count = 0;
      for(const auto& list : s->free_vertices())
        for(std::size_t v : list) {
          EXPECT_EQ(free[v], 0) << "vertex " << v << " free in two domains";
          EXPECT_EQ(on_boundary[v], 0) << "vertex " << v << " on the mesh's boundary is free";
          free[v] = 1;
          ++count;
        }
      EXPECT_EQ(count, s->statistics().free_vertices.back());
      for(std::size_t v = 0; v < p.vertex_points.size(); ++v) {
        if(free[v]) moved += same_point(before[v], p.vertex_points[v]) ? 0 : 1;
        else EXPECT_TRUE(same_point(before[v], p.vertex_points[v])) << "pass " << pass << ": vertex " << v << " is not free but moved";
      }
    }
    if(c->name.find("grid") == std::string::npos) {
      EXPECT_GT(moved, 0u);
    }
  }
}

TEST(Smoothing, TotalEnergyIsTheSumOfTheTrianglesEnergies)
{
  for(const auto& c : cases())
    for(double weight : {1.0, 0.5, 0.0}) {
      SCOPED_TRACE(c->name + ", aspect weight " + std::to_string(weight));
      QD::Quad_domain_parametrization p;
      const auto s = c->smoother(p, nullptr, weight);
      for(std::size_t pass = 0; pass <= 3; ++pass) {
        if(pass > 0) s->smooth_pass(pass - 1);
        const double expected = angle_and_aspect_sum(*c, p, weight);
        EXPECT_GT(expected, 0);
        // The rectangle's direction is taken by a difference: good to about 1e-6 in power maps.
        EXPECT_NEAR(s->total_energy(), expected, 1e-6 * expected) << "after " << pass << " passes";
        if(weight == 1.0) {
          EXPECT_NEAR(s->total_energy(), mips_sum(*c, p), 1e-9 * expected) << "after " << pass << " passes";
        }
        // Where the smoother keeps each triangle laid is where it lies now.
        const std::vector<QD::Laid_triangle> fresh = lay_all(*c, p);
        std::size_t stale = 0;
        for(std::size_t t = 0; t < fresh.size(); ++t)
          stale += fresh[t].domain == s->laid_triangles()[t].domain && fresh[t].uv == s->laid_triangles()[t].uv ? 0 : 1;
        EXPECT_EQ(stale, 0u) << "after " << pass << " passes";
      }
    }
}

// A triangle stretched along its rectangle's sides costs what MIPS asks at aspect weight 1 and
// nothing more at 0; sheared, it costs more at every weight. The grid's initial map is its grid,
// a similarity on each triangle: the reference.
TEST(Smoothing, StretchCostsLessThanShearBelowWeightOne)
{
  const Smoothing_case& grid = *cases()[2];
  QD::Quad_domain_parametrization p;
  for(double weight : {0.0, 0.5, 1.0}) {
    SCOPED_TRACE("aspect weight " + std::to_string(weight));
    const auto s = grid.smoother(p, nullptr, weight);
    const std::size_t t = 0;
    const QD::Laid_triangle& l = s->laid_triangles()[t];
    ASSERT_NE(l.domain, QD::Laid_triangle::none);
    const QD::Interpolation_domain& chart = s->interpolation_domains()[l.domain];
    auto energy = [&](double a, double b, double shear) { // the chart corners mapped by [a shear; 0 b]
      std::array<Smoother::P2, 3> q = l.uv;
      for(auto& x : q) x = {{a * x[0] + shear * x[1], b * x[1]}};
      return s->triangle_energy(t, q[0], q[1], q[2], chart);
    };
    const double similar = energy(1, 1, 0);
    EXPECT_NEAR(energy(2, 1, 0) / similar, std::pow(1.25, weight), 1e-9);
    EXPECT_NEAR(energy(1, 3, 0) / similar, std::pow((3 + 1 / 3.0) / 2, weight), 1e-9);
    // Shear 1/2: 1 / sin theta = sqrt(1.25), the aspect term (r + 1/r) / 2 for r = sqrt(1.25).
    EXPECT_NEAR(energy(1, 1, 0.5) / similar, std::sqrt(1.25) * std::pow((std::sqrt(1.25) + 1 / std::sqrt(1.25)) / 2, weight), 1e-9);
    EXPECT_GT(energy(1, 1, 0.5), 1.1 * similar);
  }
}

TEST(Smoothing, PassesAndToleranceAreNamedParameters)
{
  for(const auto& c : cases()) {
    SCOPED_TRACE(c->name);
    std::vector<QD::Smoothing_progress> reports;
    const std::function<void(const QD::Smoothing_progress&)> record = [&](const QD::Smoothing_progress& r) { reports.push_back(r); };

    QD::Quad_domain_parametrization none = c->initial;
    const QD::Smoothing_statistics zero = QD::smooth_quad_domain_parametrization(
        c->graph(), c->domain(), none, QD::parameters::smoothing_passes(0).smoothing_progress(record));
    EXPECT_EQ(count_different(none.vertex_points, c->initial.vertex_points), 0u);
    EXPECT_EQ(zero.energy.size(), 1u);
    EXPECT_TRUE(zero.partition.empty());
    EXPECT_TRUE(reports.empty());

    QD::Quad_domain_parametrization one = c->initial;
    const QD::Smoothing_statistics first = QD::smooth_quad_domain_parametrization(
        c->graph(), c->domain(), one, QD::parameters::smoothing_passes(1).smoothing_progress(record));
    EXPECT_EQ(first.energy.size(), 2u);
    EXPECT_EQ(first.partition.size(), 1u);
    ASSERT_EQ(reports.size(), 1u);
    EXPECT_EQ(reports[0].pass, 1u);
    EXPECT_EQ(reports[0].passes, 1u);
    EXPECT_EQ(reports[0].energy, first.energy.back());
    // The same as one pass of the class's own.
    QD::Quad_domain_parametrization by_step;
    const auto s = c->smoother(by_step);
    s->smooth_pass(0);
    EXPECT_EQ(count_different(one.vertex_points, by_step.vertex_points), 0u);
    EXPECT_EQ(first.energy.back(), s->total_energy());
    if(c->name.find("grid") == std::string::npos) {
      EXPECT_GT(count_different(one.vertex_points, c->initial.vertex_points), 0u);
    }

    // A tolerance nothing reaches: the earliest stop, after three passes.
    QD::Quad_domain_parametrization loose = c->initial;
    EXPECT_EQ(QD::smooth_quad_domain_parametrization(c->graph(), c->domain(), loose, QD::parameters::smoothing_tolerance(1e9)).energy.size(), 4u);

    // The defaults are 50 passes and 1e-4.
    QD::Quad_domain_parametrization by_default = c->initial, explicit_ = c->initial;
    const QD::Smoothing_statistics a = QD::smooth_quad_domain_parametrization(c->graph(), c->domain(), by_default);
    const QD::Smoothing_statistics b = QD::smooth_quad_domain_parametrization(
        c->graph(), c->domain(), explicit_, QD::parameters::smoothing_passes(50).smoothing_tolerance(1e-4));
    EXPECT_EQ(a.energy, b.energy);
    EXPECT_EQ(count_different(by_default.vertex_points, explicit_.vertex_points), 0u);
    EXPECT_LE(a.energy.size(), 51u);
  }
  // The aspect weight: by default 1 (MIPS), 0.5 another energy, none outside [0, 1].
  const Smoothing_case& cube = *cases()[0];
  QD::Quad_domain_parametrization half = cube.initial, by_default = cube.initial, mips = cube.initial;
  const QD::Smoothing_statistics at_one =
      QD::smooth_quad_domain_parametrization(cube.graph(), cube.domain(), mips, QD::parameters::smoothing_aspect_weight(1.0));
  EXPECT_EQ(at_one.energy, QD::smooth_quad_domain_parametrization(cube.graph(), cube.domain(), by_default).energy);
  EXPECT_NEAR(at_one.energy.front(), mips_sum(cube, cube.initial), 1e-9 * at_one.energy.front());
  const QD::Smoothing_statistics at_half =
      QD::smooth_quad_domain_parametrization(cube.graph(), cube.domain(), half, QD::parameters::smoothing_aspect_weight(0.5));
  EXPECT_NEAR(at_half.energy.front(), angle_and_aspect_sum(cube, cube.initial, 0.5), 1e-6 * at_half.energy.front());
  EXPECT_GT(count_different(half.vertex_points, mips.vertex_points), 0u);
  for(double bad : {-0.1, 1.5, std::nan("")}) {
    QD::Quad_domain_parametrization q = cube.initial;
    EXPECT_THROW(QD::smooth_quad_domain_parametrization(cube.graph(), cube.domain(), q, QD::parameters::smoothing_aspect_weight(bad)),
                 std::invalid_argument);
    EXPECT_EQ(count_different(q.vertex_points, cube.initial.vertex_points), 0u); // nothing written
  }

  // With no tolerance, the torus runs all its passes (it gains every time).
  const Smoothing_case& torus = *cases()[1];
  QD::Quad_domain_parametrization p = torus.initial;
  EXPECT_EQ(QD::smooth_quad_domain_parametrization(torus.graph(), torus.domain(), p,
                                                   QD::parameters::smoothing_passes(6).smoothing_tolerance(0.0))
                .energy.size(),
            7u);
}

} // namespace
