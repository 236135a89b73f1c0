// Extracts the graph of separatrices of a quad mesh and walks its rotation system.
// Usage: extract_separatrix_graph [INPUT.off|.obj|.ply]  (default: a generated twisted cube)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Quad_domains/extract_separatrix_graph.h>
#include "example_mesh.h"

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace QD = CGAL::Quad_domains;

int main(int argc, char** argv)
{
  Mesh mesh;
  if(!example_mesh(argc, argv, mesh, 8, 1)) return 2;

  const QD::Separatrix_graph<Mesh> graph = QD::extract_separatrix_graph(mesh);
  std::cout << "singular nodes: " << graph.number_of_singular_nodes() << '\n'
            << "crossings:      " << graph.number_of_crossings() << '\n'
            << "separatrices:   " << graph.number_of_separatrices() << '\n'
            << "patches:        " << graph.number_of_patches() << " ("
            << graph.number_of_rectangular_patches() << " rectangles)\n";

  // The ports of the first singular node, counter-clockwise, with where each arc leads.
  for(std::size_t n = 0; n < graph.number_of_nodes(); ++n) {
    if(graph.node(n).kind != QD::Node_kind::singular) continue;
    std::cout << "node " << n << " (valence " << graph.node(n).valence << "), ports counter-clockwise:\n";
    for(std::size_t d : graph.rotation(n))
      std::cout << "  arc " << graph.arc_of_dart(d) << " to node " << graph.dart_target(d) << ", patch on its left "
                << graph.dart_left_patch(d) << '\n';
    break;
  }

  // Euler's identity on a closed mesh: P = X + S + A - 2c + 2g (A: anchors of tori without singularities).
  const long expected = long(graph.number_of_crossings()) + graph.patch_floor();
  return long(graph.number_of_patches()) == expected ? 0 : 1;
}
