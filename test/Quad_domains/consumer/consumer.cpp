// The whole pipeline from the installed headers, on a generated mesh: a valid pure-quad remesh
// with one quad per unit square of the domain.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/simplify_quad_domain.h>
#include <CGAL/Quad_domains/generate_quad_meshes.h>

#include <CGAL/boost/graph/helpers.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main()
{
  Mesh mesh;
  CGAL::Quad_domains::make_twisted_cube(8, 1, mesh);
  const auto r = CGAL::simplify_quad_domain(mesh);
  if(!r.has_domain) {
    std::cerr << "no domain: " << r.domain_error << '\n';
    return 1;
  }
  std::size_t cells = 0;
  for(std::size_t i = 0; i < r.domain.number_of_rectangles(); ++i)
    cells += r.domain.rectangle(i).size[0] * r.domain.rectangle(i).size[1];
  std::cout << r.before.patches << " -> " << r.after.patches << " patches, remesh of " << r.remesh.number_of_faces()
            << " quads\n";
  const bool ok = CGAL::is_valid_polygon_mesh(r.remesh) && CGAL::is_closed(r.remesh) && CGAL::is_quad_mesh(r.remesh) &&
                  r.remesh.number_of_faces() == cells && r.after.patches < r.before.patches;
  return ok ? 0 : 1;
}
