// The quad remesh: every rectangle of the domain sampled at its integer points, each sample
// located in the parametrized triangles and interpolated on the surface. Samples on a side are
// made once for both rectangles and those at a corner once at the node, so the remesh is
// watertight and pure quad, and its irregular vertices are the domain's corners of valence
// other than 4.
#ifndef CGAL_QUAD_DOMAINS_REMESH_QUAD_DOMAIN_H
#define CGAL_QUAD_DOMAINS_REMESH_QUAD_DOMAIN_H

#include <CGAL/Quad_domains/Interpolation_domain.h>
#include <CGAL/Quad_domains/Quad_domain.h>
#include <CGAL/Quad_domains/parametrize_over_quad_domain.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Quad_domains {

/// \ingroup PkgQuadDomainsRef
/// Writes into `remesh` (replaced) the quad mesh of `domain` at its integer sizes: one
/// vertex per integer point of the domain, one quad per unit square of each rectangle, placed
/// on the surface by `parametrization`. Its faces get a property `"f:rectangle"` (the
/// rectangle they sample). A sample that falls in no triangle (next to a fold of the
/// parametrization) takes the nearest point of the nearest one, within half a unit; throws
/// `std::runtime_error` when there is none, leaving `remesh` as it was.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh of `graph`}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::vertex_descriptor` as key type and a CGAL `Point_3` as value type}
///     \cgalParamDefault{the mesh's points\, `get_const_property_map(CGAL::vertex_point\, graph.mesh())`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class PolygonMesh, class Point_3, class NamedParameters = CGAL::parameters::Default_named_parameters>
void remesh_quad_domain(const Separatrix_graph<PolygonMesh>& graph, const Quad_domain& domain,
                        const Quad_domain_parametrization& parametrization, CGAL::Surface_mesh<Point_3>& remesh,
                        const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef CGAL::Surface_mesh<Point_3> Remesh;
  typedef typename Remesh::Vertex_index Remesh_vertex;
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
    const Domain_side s = domain.side_of_dart(2 * a);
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

  // Every sample on the surface: in the triangle of M where it lies deepest, each triangle
  // seen in its interpolation domain from every rectangle of that domain.
  const Interpolation_domains domains(domain);
  std::vector<double> depth(out.number_of_vertices(), -std::numeric_limits<double>::infinity());
  // Samples near a singular corner are taken from its Vertex domain whenever it has them: one
  // chart for the whole neighbourhood, rather than a mix of the power map and rigid layings
  // (which place the same point at different places of the surface) chosen by depth alone.
  std::vector<Laid_triangle> laid(parametrization.triangles.size());
  double unit = 0;
  std::size_t counted = 0;
  auto longest_edge = [](const Laid_triangle& l) {
    double e = 0;
    for(unsigned c = 0; c < 3; ++c) e = (std::max)(e, std::hypot(l.uv[c][0] - l.uv[(c + 1) % 3][0], l.uv[c][1] - l.uv[(c + 1) % 3][1]));
    return e;
  };
  for(std::size_t t = 0; t < laid.size(); ++t) {
    const auto& v = parametrization.triangles[t].vertices;
    laid[t] = domains.lay({{parametrization.vertex_points[v[0]], parametrization.vertex_points[v[1]], parametrization.vertex_points[v[2]]}});
    if(laid[t].domain == Laid_triangle::none) continue;
    unit += longest_edge(laid[t]);
    ++counted;
  }
  // The neighbourhood: three of the triangles' edges in the domain, at least three units.
  const double prefer_radius = 3 * (std::max)(1.0, counted > 0 ? unit / double(counted) : 1.0);
  std::vector<std::size_t> preferred(out.number_of_vertices(), Interpolation_domains::none);
  std::vector<char> in_preferred(out.number_of_vertices(), 0);
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r) {
    const long h = long(domain.rectangle(r).size[1]);
    for(unsigned k = 0; k < 4; ++k) {
      const std::size_t node = domain.rectangle(r).corners[k];
      if(domain.node_valence(node) == 4 || !domains[domains.vertex_domain(node)].is_injective()) continue;
      const std::array<double, 2> corner = domain.corner_point(r, k);
      for(std::size_t x = 0; x < sample[r].size(); ++x) {
        const double i = double(x / std::size_t(h + 1)), j = double(x % std::size_t(h + 1));
        if(std::hypot(i - corner[0], j - corner[1]) <= prefer_radius) preferred[std::size_t(sample[r][x])] = domains.vertex_domain(node);
      }
    }
  }
  auto sample_triangle = [&](const Parametrized_triangle& t, const Laid_triangle& l, double area) {
    const auto& a = l.uv[0];
    const auto& b = l.uv[1];
    const auto& c = l.uv[2];
    const Interpolation_domain& chart = domains[l.domain];
    for(std::size_t piece = 0; piece < chart.number_of_pieces(); ++piece) {
      const std::size_t r = chart.piece(piece).rectangle;
      const long w = long(domain.rectangle(r).size[0]), h = long(domain.rectangle(r).size[1]);
      // The integer points of the rectangle near the triangle (a little outside still count,
      // at the nearest point of the triangle, so that none is lost to rounding).
      double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
      double hi[2] = {-lo[0], -lo[1]};
      for(const auto& x : l.uv) {
        const std::array<double, 2> q = chart.from_chart(piece, x);
        for(int k = 0; k < 2; ++k) {
          lo[k] = (std::min)(lo[k], q[k]);
          hi[k] = (std::max)(hi[k], q[k]);
        }
      }
      const double margin = 0.5;
      const long i0 = (std::max)(0L, long(std::ceil(lo[0] - margin))), i1 = (std::min)(w, long(std::floor(hi[0] + margin)));
      const long j0 = (std::max)(0L, long(std::ceil(lo[1] - margin))), j1 = (std::min)(h, long(std::floor(hi[1] + margin)));
      for(long i = i0; i <= i1; ++i)
        for(long j = j0; j <= j1; ++j) {
          const std::array<double, 2> x = chart.to_chart(piece, double(i), double(j));
          double l0 = ((b[0] - x[0]) * (c[1] - x[1]) - (b[1] - x[1]) * (c[0] - x[0])) / area;
          double l1 = ((c[0] - x[0]) * (a[1] - x[1]) - (c[1] - x[1]) * (a[0] - x[0])) / area;
          double l2 = 1 - l0 - l1;
          const double d = (std::min)({l0, l1, l2});
          const Remesh_vertex v = sample[r][std::size_t(i * (h + 1) + j)];
          const bool prefer = l.domain == preferred[std::size_t(v)] && d >= -1e-9;
          const bool had = in_preferred[std::size_t(v)] != 0;
          if(had && !prefer) continue;                          // found in the preferred chart already
          if(had == prefer && d <= depth[std::size_t(v)]) continue; // of the same rank: the deeper
          depth[std::size_t(v)] = d;
          in_preferred[std::size_t(v)] = prefer ? 1 : 0;
          if(d < 0) { // outside: the nearest point of the triangle, roughly
            l0 = (std::max)(0.0, l0);
            l1 = (std::max)(0.0, l1);
            l2 = (std::max)(0.0, l2);
            const double sum = l0 + l1 + l2;
            l0 /= sum;
            l1 /= sum;
            l2 /= sum;
          }
          const auto p0 = point_of(t.vertices[0]), p1 = point_of(t.vertices[1]), p2 = point_of(t.vertices[2]);
          out.point(v) = Point_3(CGAL::ORIGIN + (l0 * (p0 - CGAL::ORIGIN) + l1 * (p1 - CGAL::ORIGIN) + l2 * (p2 - CGAL::ORIGIN)));
        }
    }
  };
  for(std::size_t ti = 0; ti < parametrization.triangles.size(); ++ti) {
    const Parametrized_triangle& t = parametrization.triangles[ti];
    const std::array<Domain_point, 3> at{{parametrization.vertex_points[t.vertices[0]], parametrization.vertex_points[t.vertices[1]],
                                          parametrization.vertex_points[t.vertices[2]]}};
    // In its interpolation domain, and also in the Vertex domain of every singular corner near
    // its corners: there the triangles laid by the power map and those laid rigidly leave
    // slivers between them, which the Vertex domain alone covers without gaps.
    std::vector<Laid_triangle> layings{laid[ti]};
    // Near enough: the triangle may cover a sample of the corner's neighbourhood.
    const double near = prefer_radius + (layings[0].domain != Laid_triangle::none ? 2 * longest_edge(layings[0]) : 2.0);
    for(const Domain_point& p : at)
      for(unsigned k = 0; k < 4; ++k) {
        const std::size_t node = domain.rectangle(p.rectangle).corners[k];
        if(domain.node_valence(node) == 4) continue;
        const std::array<double, 2> corner = domain.corner_point(p.rectangle, k);
        if(std::hypot(p.u - corner[0], p.v - corner[1]) > near) continue;
        const std::size_t e = domains.vertex_domain(node);
        bool known = false;
        for(const Laid_triangle& x : layings) known = known || x.domain == e;
        if(!known) layings.push_back(domains.lay_in(e, at));
      }
    for(const Laid_triangle& l : layings) {
      if(l.domain == Laid_triangle::none) continue;
      const double area = 2 * l.signed_area();
      if(area > 0) sample_triangle(t, l, area);
    }
  }
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r) {
    const long h = long(domain.rectangle(r).size[1]);
    for(std::size_t k = 0; k < sample[r].size(); ++k)
      if(depth[std::size_t(sample[r][k])] == -std::numeric_limits<double>::infinity()) {
        std::ostringstream m;
        m << "remesh: the point (" << k / std::size_t(h + 1) << ", " << k % std::size_t(h + 1) << ") of rectangle " << r
          << " lies in no parametrized triangle";
        throw std::runtime_error(m.str());
      }
  }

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
      }
  }
  remesh = std::move(out);
}

} // namespace Quad_domains
} // namespace CGAL

#endif
