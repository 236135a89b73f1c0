// The whole pipeline in a few lines, at two densities: the remesh at the input's mean edge
// length, then at half of it (about four times the quads, over the same domain of rectangles).
// Usage: quad_remesh [INPUT.off|.obj|.ply [OUTPUT_PREFIX]]  (default: a generated twisted cube)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/simplify_quad_domain.h>

#include "example_mesh.h"

#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace QD = CGAL::Quad_domains;

int main(int argc, char** argv)
{
  Mesh mesh;
  if(!example_mesh(argc, argv, mesh)) return 2;
  const std::string prefix = argc > 2 ? argv[2] : "quad_remesh";

  double mean = 0;
  for(auto e : mesh.edges()) mean += CGAL::Polygon_mesh_processing::edge_length(e, mesh);
  mean /= double(mesh.number_of_edges());

  std::size_t faces[2] = {0, 0};
  for(int i = 0; i < 2; ++i) {
    const double length = i == 0 ? mean : mean / 2;
    const auto r = CGAL::simplify_quad_domain(mesh, QD::parameters::target_edge_length(length));
    if(!r.has_domain) {
      std::cerr << "no domain: " << r.domain_error << '\n';
      return 1;
    }
    const QD::Quad_mesh_quality& q = r.remesh_quality;
    std::cout << r.domain.number_of_rectangles() << " rectangles; edge length " << length << ": " << q.faces
              << " quads, " << q.irregular_vertices << " irregular vertices, " << q.angle_deviation_deg
              << " degrees from right angles, edge ratio " << q.edge_ratio << ", " << q.folded_quads << " folded\n";
    const std::string file = prefix + (i == 0 ? "_coarse.off" : "_fine.off");
    if(!CGAL::IO::write_polygon_mesh(file, r.remesh, CGAL::parameters::stream_precision(17))) {
      std::cerr << "cannot write " << file << '\n';
      return 1;
    }
    faces[i] = q.faces;
  }
  const double ratio = double(faces[1]) / double(faces[0]);
  std::cout << "half the edge length: " << ratio << " times the quads\n";
  return ratio > 2.5 && ratio < 6 ? 0 : 1;
}
