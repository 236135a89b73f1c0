// Procedural quad meshes whose separatrix graphs are known by hand: the project's own demo and
// test inputs.
#ifndef CGAL_QUAD_DOMAINS_GENERATE_QUAD_MESHES_H
#define CGAL_QUAD_DOMAINS_GENERATE_QUAD_MESHES_H

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_domains {

/// \ingroup PkgQuadDomainsRef
/// Makes the surface of an `n` x `n` x `n` grid cube whose upper half (from height `n / 2` up)
/// is turned by `twist` grid steps along the belt of side faces before being glued back
/// (the paper's Fig. 4). The 8 cube corners are the only irregular vertices (valence 3); with
/// `twist == 0` the graph is the 12 cube edges and 6 patches, otherwise it is entangled.
/// Faces are oriented outwards; the seam quads are sheared by `twist` steps.
/// \pre `n >= 2` and `0 <= twist < 4n`
template <class PolygonMesh>
void make_twisted_cube(std::size_t n, std::size_t twist, PolygonMesh& mesh)
{
  if(n < 2) throw std::invalid_argument("twisted cube: the grid size must be at least 2");
  if(twist >= 4 * n) throw std::invalid_argument("twisted cube: the twist must be below 4 times the grid size");
  typedef typename boost::property_traits<typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type Point;
  const std::size_t belt = 4 * n, cut = n / 2;

  std::vector<Point> points;
  std::vector<std::array<std::size_t, 4>> quads;
  // Belt position t -> (x, y) on the square's perimeter, counter-clockwise seen from above.
  auto perimeter = [n](std::size_t t) -> std::pair<std::size_t, std::size_t> {
    if(t < n) return {t, 0};
    if(t < 2 * n) return {n, t - n};
    if(t < 3 * n) return {3 * n - t, n};
    return {0, 4 * n - t};
  };
  auto add_point = [&points](double x, double y, double z) {
    points.emplace_back(x, y, z);
    return points.size() - 1;
  };

  // Bottom (z = 0) and top (z = n) grids.
  std::vector<std::size_t> bottom((n + 1) * (n + 1)), top((n + 1) * (n + 1));
  for(std::size_t y = 0; y <= n; ++y)
    for(std::size_t x = 0; x <= n; ++x) {
      bottom[y * (n + 1) + x] = add_point(double(x), double(y), 0.);
      top[y * (n + 1) + x] = add_point(double(x), double(y), double(n));
    }
  // Rings r = 0..n of the belt; ring 0 and ring n are the boundaries of the bottom and top grids.
  std::vector<std::vector<std::size_t>> ring(n + 1, std::vector<std::size_t>(belt));
  for(std::size_t r = 0; r <= n; ++r)
    for(std::size_t t = 0; t < belt; ++t) {
      const auto xy = perimeter(t);
      const std::size_t g = xy.second * (n + 1) + xy.first;
      ring[r][t] = r == 0 ? bottom[g] : r == n ? top[g] : add_point(double(xy.first), double(xy.second), double(r));
    }

  for(std::size_t y = 0; y < n; ++y)
    for(std::size_t x = 0; x < n; ++x) {
      auto b = [&](std::size_t i, std::size_t j) { return bottom[j * (n + 1) + i]; };
      auto u = [&](std::size_t i, std::size_t j) { return top[j * (n + 1) + i]; };
      quads.push_back({b(x, y), b(x, y + 1), b(x + 1, y + 1), b(x + 1, y)}); // normal -z
      quads.push_back({u(x, y), u(x + 1, y), u(x + 1, y + 1), u(x, y + 1)}); // normal +z
    }
  // Side quads; the row below the cut glues lower position t to upper position t + twist.
  for(std::size_t r = 0; r < n; ++r)
    for(std::size_t t = 0; t < belt; ++t) {
      const std::size_t shift = r + 1 == cut ? twist : 0;
      quads.push_back({ring[r][t], ring[r][(t + 1) % belt], ring[r + 1][(t + 1 + shift) % belt],
                       ring[r + 1][(t + shift) % belt]});
    }

  mesh.clear();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, quads, mesh);
}

/// \ingroup PkgQuadDomainsRef
/// Makes a `u_size` x `v_size` quad grid on a torus whose rows are glued with a helical shift:
/// leaving the grid at `u = u_size` re-enters it at `u = 0`, `shift` rows further. Each quad
/// `(i, j)` of `collapses` is removed by merging its corners `(i, j)` and `(i+1, j+1)` (a diagonal
/// collapse), which makes one vertex of valence 6 and two of valence 3. The collapsed quads
/// must share no vertex.
/// \pre `u_size >= 3`, `v_size >= 3`
template <class PolygonMesh>
void make_helical_torus(std::size_t u_size, std::size_t v_size, std::size_t shift,
                        const std::vector<std::pair<std::size_t, std::size_t>>& collapses, PolygonMesh& mesh)
{
  if(u_size < 3 || v_size < 3) throw std::invalid_argument("helical torus: the grid must be at least 3 x 3");
  typedef typename boost::property_traits<typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type Point;
  const double pi = 3.14159265358979323846, big = 3.0, small = 1.0;
  shift %= v_size;

  // Grid vertex (u, v) for any integer u, v, with the helical gluing.
  auto id = [&](std::size_t u, std::size_t v) {
    const std::size_t wraps = u / u_size;
    return (u % u_size) * v_size + (v + wraps * shift) % v_size;
  };
  std::vector<Point> points;
  for(std::size_t u = 0; u < u_size; ++u)
    for(std::size_t v = 0; v < v_size; ++v) {
      const double theta = 2 * pi * double(u) / double(u_size);
      const double phi = 2 * pi * (double(v) + double(shift) * double(u) / double(u_size)) / double(v_size);
      points.emplace_back((big + small * std::cos(phi)) * std::cos(theta),
                          (big + small * std::cos(phi)) * std::sin(theta), small * std::sin(phi));
    }

  std::vector<std::size_t> merged_into(points.size());
  for(std::size_t i = 0; i < merged_into.size(); ++i) merged_into[i] = i;
  std::set<std::size_t> touched, removed;
  for(const auto& q : collapses) {
    const std::size_t i = q.first % u_size, j = q.second % v_size;
    const std::array<std::size_t, 4> corners{id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
    for(std::size_t c : corners)
      if(!touched.insert(c).second)
        throw std::invalid_argument("helical torus: collapsed quads (" + std::to_string(i) + ", " +
                                    std::to_string(j) + ") and another share a vertex");
    merged_into[corners[2]] = corners[0];
    const auto& a = points[corners[0]];
    const auto& c = points[corners[2]];
    points[corners[0]] = Point((a.x() + c.x()) / 2, (a.y() + c.y()) / 2, (a.z() + c.z()) / 2);
    removed.insert(i * v_size + j);
  }

  std::vector<std::array<std::size_t, 4>> quads;
  for(std::size_t u = 0; u < u_size; ++u)
    for(std::size_t v = 0; v < v_size; ++v) {
      if(removed.count(u * v_size + v)) continue;
      quads.push_back({merged_into[id(u, v)], merged_into[id(u + 1, v)], merged_into[id(u + 1, v + 1)],
                       merged_into[id(u, v + 1)]});
    }
  // Drop the vertices merged away, renumbering the rest in order.
  std::vector<std::size_t> renumber(points.size(), std::size_t(-1));
  std::vector<Point> kept;
  for(std::size_t i = 0; i < points.size(); ++i)
    if(merged_into[i] == i) {
      renumber[i] = kept.size();
      kept.push_back(points[i]);
    }
  for(auto& q : quads)
    for(std::size_t& c : q) c = renumber[c];

  mesh.clear();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(kept, quads, mesh);
}

/// \ingroup PkgQuadDomainsRef
/// Makes a flat `nx` x `ny` grid of unit quads in the plane z = 0, without the quads `(i, j)`
/// listed in `holes`: a mesh with boundaries. Its corners have valence 2 and the corners of a
/// one-quad hole valence 4 on the boundary: both are singular.
/// \pre `nx >= 1`, `ny >= 1`
template <class PolygonMesh>
void make_quad_grid(std::size_t nx, std::size_t ny, const std::vector<std::pair<std::size_t, std::size_t>>& holes,
                    PolygonMesh& mesh)
{
  if(nx < 1 || ny < 1) throw std::invalid_argument("grid: the grid must be at least 1 x 1");
  typedef typename boost::property_traits<typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type Point;
  std::set<std::pair<std::size_t, std::size_t>> removed(holes.begin(), holes.end());
  std::vector<Point> points;
  for(std::size_t y = 0; y <= ny; ++y)
    for(std::size_t x = 0; x <= nx; ++x) points.emplace_back(double(x), double(y), 0.);
  std::vector<std::array<std::size_t, 4>> quads;
  for(std::size_t y = 0; y < ny; ++y)
    for(std::size_t x = 0; x < nx; ++x)
      if(!removed.count({x, y}))
        quads.push_back({y * (nx + 1) + x, y * (nx + 1) + x + 1, (y + 1) * (nx + 1) + x + 1, (y + 1) * (nx + 1) + x});
  if(quads.empty()) throw std::invalid_argument("grid: every quad is a hole");
  mesh.clear();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, quads, mesh);
}

/// \ingroup PkgQuadDomainsRef
/// Cuts `mesh` open: removes the faces whose positions in the order of `faces(mesh)` are listed
/// in `positions` (out of range ones ignored), and the vertices left without a face, and
/// rebuilds it compact (faces in order, vertices in the order the faces first use them). The top face of
/// `make_twisted_cube(n, t, m)` is made of the quads at odd positions below `2 n^2`.
/// \pre what is left is a manifold polygon mesh (no two removed faces meet at a vertex alone)
template <class PolygonMesh>
void remove_quads(const std::vector<std::size_t>& positions, PolygonMesh& mesh)
{
  typedef typename boost::property_traits<typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type Point;
  const std::set<std::size_t> removed(positions.begin(), positions.end());
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  std::map<typename boost::graph_traits<PolygonMesh>::vertex_descriptor, std::size_t> renumber;
  std::size_t position = 0;
  for(auto f : faces(mesh)) {
    if(removed.count(position++)) continue;
    std::vector<std::size_t> polygon;
    for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh)) {
      const auto known = renumber.emplace(v, points.size());
      if(known.second) points.push_back(get(CGAL::vertex_point, mesh, v));
      polygon.push_back(known.first->second);
    }
    polygons.push_back(std::move(polygon));
  }
  if(polygons.empty()) throw std::invalid_argument("remove_quads: every face is removed");
  mesh.clear();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
}

} // namespace Quad_domains
} // namespace CGAL

#endif
