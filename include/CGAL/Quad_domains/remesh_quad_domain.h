// The quad remesh: every rectangle of the domain sampled at its integer points, each sample
// located in the parametrized triangles and interpolated on the surface. Samples on a side are
// made once for both rectangles and those at a corner once at the node, so the remesh is
// watertight and pure quad, and its irregular vertices are the domain's corners of valence
// other than 4.
#ifndef CGAL_QUAD_DOMAINS_REMESH_QUAD_DOMAIN_H
#define CGAL_QUAD_DOMAINS_REMESH_QUAD_DOMAIN_H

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
/// Writes into `remesh` (cleared first) the quad mesh of `domain` at its integer sizes: one
/// vertex per integer point of the domain, one quad per unit square of each rectangle, placed
/// on the surface by `parametrization`. Its faces get a property `"f:rectangle"` (the
/// rectangle they sample). A sample that falls in no triangle (next to a fold of the
/// parametrization) takes the nearest point of the nearest one, within half a unit; throws
/// `std::runtime_error` when there is none.
/// \param np optional `vertex_point_map` of the mesh of `graph`
template <class PolygonMesh, class Point_3, class NamedParameters = CGAL::parameters::Default_named_parameters>
void remesh_quad_domain(const Separatrix_graph<PolygonMesh>& graph, const Quad_domain& domain,
                        const Quad_domain_parametrization& parametrization, CGAL::Surface_mesh<Point_3>& remesh,
                        const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef CGAL::Surface_mesh<Point_3> Remesh;
  typedef typename Remesh::Vertex_index Remesh_vertex;
  const PolygonMesh& mesh = graph.mesh();
  const auto& index = graph.indices();
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, mesh));
  const auto by_index = index.vertices_by_index(mesh);
  auto point_of = [&](std::size_t vertex_index) { return get(vpm, by_index[vertex_index]); };

  remesh.clear();
  auto rectangle_of_face = remesh.template add_property_map<typename Remesh::Face_index, std::size_t>("f:rectangle", 0).first;

  // Corners: one vertex per node.
  std::vector<Remesh_vertex> node_vertex(graph.number_of_nodes());
  for(std::size_t n = 0; n < graph.number_of_nodes(); ++n)
    node_vertex[n] = remesh.add_vertex(Point_3(get(vpm, graph.node(n).vertex)));

  // Every integer point of every rectangle, on the surface: in the triangle where it lies
  // deepest, among the rectangle's own and those of its neighbours seen across the shared
  // sides (after smoothing, the surface near a side may be parametrized from either).
  std::vector<std::vector<Point_3>> grid_point(domain.number_of_rectangles());
  std::vector<std::vector<double>> grid_depth(domain.number_of_rectangles());
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r) {
    const long w = long(domain.rectangle(r).size[0]), h = long(domain.rectangle(r).size[1]);
    std::vector<double>& depth = grid_depth[r];
    std::vector<Point_3>& position = grid_point[r];
    depth.assign(std::size_t((w + 1) * (h + 1)), -std::numeric_limits<double>::infinity());
    position.resize(depth.size());
    auto try_triangle = [&](const Parametrized_triangle& t, const std::array<std::array<double, 2>, 3>& uv) {
      const auto& a = uv[0];
      const auto& b = uv[1];
      const auto& c = uv[2];
      const double area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      if(!(area > 0)) return;
      // Points a little outside still count, at the nearest point of the triangle, so that none
      // is lost to rounding or to a fold of the parametrization; the deepest wins.
      const double margin = 0.5;
      const long i0 = (std::max)(0L, long(std::ceil((std::min)({a[0], b[0], c[0]}) - margin)));
      const long i1 = (std::min)(w, long(std::floor((std::max)({a[0], b[0], c[0]}) + margin)));
      const long j0 = (std::max)(0L, long(std::ceil((std::min)({a[1], b[1], c[1]}) - margin)));
      const long j1 = (std::min)(h, long(std::floor((std::max)({a[1], b[1], c[1]}) + margin)));
      for(long i = i0; i <= i1; ++i)
        for(long j = j0; j <= j1; ++j) {
          const double x = double(i), y = double(j);
          double l0 = ((b[0] - x) * (c[1] - y) - (b[1] - y) * (c[0] - x)) / area;
          double l1 = ((c[0] - x) * (a[1] - y) - (c[1] - y) * (a[0] - x)) / area;
          double l2 = 1 - l0 - l1;
          const double d = (std::min)({l0, l1, l2});
          const std::size_t k = std::size_t(i * (h + 1) + j);
          if(d <= depth[k]) continue;
          depth[k] = d;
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
          position[k] = Point_3(CGAL::ORIGIN + (l0 * (p0 - CGAL::ORIGIN) + l1 * (p1 - CGAL::ORIGIN) + l2 * (p2 - CGAL::ORIGIN)));
        }
    };
    for(const Parametrized_triangle& t : parametrization.triangles[r]) try_triangle(t, t.uv);
    // Neighbours across a side, and theirs across one of their next sides (around the corners).
    for(unsigned k = 0; k < 4; ++k) {
      const Domain_side from = domain.glued({r, k});
      for(const Parametrized_triangle& t : parametrization.triangles[from.rectangle]) {
        std::array<std::array<double, 2>, 3> uv;
        for(unsigned c = 0; c < 3; ++c) uv[c] = domain.across(from, t.uv[c][0], t.uv[c][1]);
        try_triangle(t, uv);
      }
      for(unsigned turn : {1u, 3u}) {
        const Domain_side further = domain.glued({from.rectangle, (from.side + turn) % 4});
        if(further.rectangle == r) continue;
        for(const Parametrized_triangle& t : parametrization.triangles[further.rectangle]) {
          std::array<std::array<double, 2>, 3> uv;
          for(unsigned c = 0; c < 3; ++c) {
            const std::array<double, 2> q = domain.across(further, t.uv[c][0], t.uv[c][1]);
            uv[c] = domain.across(from, q[0], q[1]);
          }
          try_triangle(t, uv);
        }
      }
    }
    for(std::size_t k = 0; k < depth.size(); ++k)
      if(depth[k] == -std::numeric_limits<double>::infinity()) {
        std::ostringstream m;
        m << "remesh: the point (" << k / std::size_t(h + 1) << ", " << k % std::size_t(h + 1) << ") of rectangle " << r
          << " lies in no parametrized triangle";
        throw std::runtime_error(m.str());
      }
  }

  // Sides: the samples of each arc, made once, from the rectangle on the left of its forward
  // dart, from its source to its target.
  std::vector<std::vector<Remesh_vertex>> arc_samples(graph.number_of_arcs());
  for(std::size_t a = 0; a < graph.number_of_arcs(); ++a) {
    const Domain_side s = domain.side_of_dart(2 * a);
    const long w = long(domain.rectangle(s.rectangle).size[0]), h = long(domain.rectangle(s.rectangle).size[1]);
    const long steps = s.side % 2 == 0 ? w : h;
    std::vector<Remesh_vertex>& samples = arc_samples[a];
    samples.push_back(node_vertex[graph.arc(a).source_node]);
    for(long t = 1; t < steps; ++t) {
      long i = 0, j = 0;
      switch(s.side) {
      case 0: i = t; j = 0; break;
      case 1: i = w; j = t; break;
      case 2: i = w - t; j = h; break;
      default: i = 0; j = h - t; break;
      }
      samples.push_back(remesh.add_vertex(grid_point[s.rectangle][std::size_t(i * (h + 1) + j)]));
    }
    samples.push_back(node_vertex[graph.arc(a).target_node]);
  }

  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r) {
    const Quad_domain::Rectangle& rect = domain.rectangle(r);
    const long w = long(rect.size[0]), h = long(rect.size[1]);
    std::vector<Remesh_vertex> interior(std::size_t((std::max)(0L, w - 1) * (std::max)(0L, h - 1)));
    for(long i = 1; i < w; ++i)
      for(long j = 1; j < h; ++j)
        interior[std::size_t((i - 1) * (h - 1) + (j - 1))] = remesh.add_vertex(grid_point[r][std::size_t(i * (h + 1) + j)]);

    // The vertex at integer point (i, j) of the rectangle.
    auto on_side = [&](unsigned k, long t) {
      const std::size_t dart = rect.darts[k];
      const std::vector<Remesh_vertex>& s = arc_samples[dart / 2];
      return Separatrix_graph<PolygonMesh>::is_forward_dart(dart) ? s[std::size_t(t)] : s[s.size() - 1 - std::size_t(t)];
    };
    auto grid = [&](long i, long j) {
      if(j == 0) return on_side(0, i);
      if(i == w) return on_side(1, j);
      if(j == h) return on_side(2, w - i);
      if(i == 0) return on_side(3, h - j);
      return interior[std::size_t((i - 1) * (h - 1) + (j - 1))];
    };
    for(long i = 0; i < w; ++i)
      for(long j = 0; j < h; ++j) {
        const auto f = remesh.add_face(grid(i, j), grid(i + 1, j), grid(i + 1, j + 1), grid(i, j + 1));
        if(f == Remesh::null_face()) {
          std::ostringstream m;
          m << "remesh: the quad (" << i << ", " << j << ") of rectangle " << r << " would make the remesh non-manifold";
          throw std::runtime_error(m.str());
        }
        rectangle_of_face[f] = r;
      }
  }
}

} // namespace Quad_domains
} // namespace CGAL

#endif
