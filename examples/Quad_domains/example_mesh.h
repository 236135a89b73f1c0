// The input of the examples: the quad mesh file given on the command line, or else a
// generated twisted cube (Quad_domains::make_twisted_cube()).
#ifndef QUAD_DOMAINS_EXAMPLE_MESH_H
#define QUAD_DOMAINS_EXAMPLE_MESH_H

#include <CGAL/Quad_domains/generate_quad_meshes.h>
#include <CGAL/Quad_domains/read_quad_mesh.h>

#include <iostream>

// False (with the reason on stderr) when the file cannot be read as a valid quad mesh.
template <class Mesh>
bool example_mesh(int argc, char** argv, Mesh& mesh, std::size_t n = 16, std::size_t twist = 3)
{
  if(argc < 2) {
    CGAL::Quad_domains::make_twisted_cube(n, twist, mesh);
    return true;
  }
  const CGAL::Quad_domains::Input_report report = CGAL::Quad_domains::read_quad_mesh(argv[1], mesh);
  if(report.has_errors()) std::cerr << report.first_error()->message << '\n';
  return !report.has_errors();
}

#endif
