// The pipeline with property maps of your own on a Surface_mesh: the points it reads (here a
// scaled copy of the mesh's, in a vertex property), the creases (an edge property you filled),
// and where it writes each vertex's domain point (another vertex property).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/simplify_quad_domain.h>

#include <CGAL/Quad_domains/generate_quad_meshes.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace QD = CGAL::Quad_domains;

int main()
{
  Mesh mesh;
  QD::make_twisted_cube(8, 1, mesh);

  // The geometry to use: the mesh scaled by 10, kept beside its own points.
  auto scaled = mesh.add_property_map<Mesh::Vertex_index, K::Point_3>("v:scaled").first;
  for(auto v : mesh.vertices()) scaled[v] = CGAL::ORIGIN + 10.0 * (mesh.point(v) - CGAL::ORIGIN);
  // Creases: here the edges between faces whose normals differ much, flagged by hand.
  auto feature = mesh.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
  std::size_t creases = 0;
  for(auto e : mesh.edges()) {
    const auto h = mesh.halfedge(e);
    auto normal = [&](Mesh::Halfedge_index g) {
      const auto p = scaled[mesh.source(g)], q = scaled[mesh.target(g)], r = scaled[mesh.target(mesh.next(g))];
      return CGAL::cross_product(q - p, r - q);
    };
    const K::Vector_3 a = normal(h), b = normal(mesh.opposite(h));
    feature[e] = a * b < 0.5 * std::sqrt(a.squared_length() * b.squared_length()); // over 60 degrees
    creases += feature[e] ? 1 : 0;
  }
  // Where the domain points go.
  auto domain_point = mesh.add_property_map<Mesh::Vertex_index, QD::Domain_point>("v:domain_point").first;

  const auto r = CGAL::simplify_quad_domain(mesh, QD::parameters::vertex_point_map(scaled)
                                                      .edge_is_constrained_map(feature)
                                                      .feature_handling(QD::Feature_handling::freeze)
                                                      .vertex_domain_point_map(domain_point));
  if(!r.has_domain) {
    std::cerr << "no domain: " << r.domain_error << '\n';
    return 1;
  }
  const Mesh::Vertex_index v0 = *mesh.vertices().begin();
  const QD::Domain_point& p = domain_point[v0];
  std::cout << creases << " crease edges; " << r.after.patches << " patches; vertex " << std::size_t(v0)
            << " at (rectangle " << p.rectangle << ", u " << p.u << ", v " << p.v << ")\n";
  // The remesh is made of the scaled points: its bounding box is 10 times the mesh's.
  const CGAL::Bbox_3 a = CGAL::bbox_3(mesh.points().begin(), mesh.points().end());
  const CGAL::Bbox_3 b = CGAL::bbox_3(r.remesh.points().begin(), r.remesh.points().end());
  std::cout << "bounding box widths: mesh " << a.xmax() - a.xmin() << ", remesh " << b.xmax() - b.xmin() << '\n';
  const bool scaled_remesh = std::abs((b.xmax() - b.xmin()) - 10 * (a.xmax() - a.xmin())) < 0.5 * (a.xmax() - a.xmin());
  bool inside = true; // every domain point within its rectangle
  for(auto v : mesh.vertices()) {
    const QD::Domain_point& q = domain_point[v];
    const auto& size = r.domain.rectangle(q.rectangle).size;
    inside = inside && q.u > -1e-9 && q.v > -1e-9 && q.u < double(size[0]) + 1e-9 && q.v < double(size[1]) + 1e-9;
  }
  return scaled_remesh && inside ? 0 : 1;
}
