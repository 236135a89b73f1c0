// The meshes every benchmark runs on: each shared quad mesh (read and checked), then a few
// generated ones.
#ifndef QUAD_DOMAINS_BENCHMARK_SHARED_MESHES_H
#define QUAD_DOMAINS_BENCHMARK_SHARED_MESHES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Quad_domains/generate_quad_meshes.h>
#include <CGAL/Quad_domains/read_quad_mesh.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace quad_domains_benchmark {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

// Calls f(name, mesh) for every mesh of `data_dir`/quad in name order, then for the generated ones.
template <class F>
void for_each_mesh(const std::string& data_dir, const F& f)
{
  namespace QD = CGAL::Quad_domains;
  const std::filesystem::path dir = std::filesystem::path(data_dir) / "quad";
  std::vector<std::filesystem::path> files;
  if(std::filesystem::is_directory(dir))
    for(const auto& e : std::filesystem::directory_iterator(dir)) files.push_back(e.path());
  else
    std::fprintf(stderr, "no shared data at %s: generated meshes only\n", dir.string().c_str());
  std::sort(files.begin(), files.end());
  for(const auto& file : files) {
    Mesh mesh;
    const QD::Input_report report = QD::read_quad_mesh(file.string(), mesh);
    if(report.has_errors()) {
      std::fprintf(stderr, "%s\n", report.first_error()->message.c_str());
      continue;
    }
    f(file.filename().string(), mesh);
  }
  Mesh mesh;
  QD::make_twisted_cube(8, 1, mesh);
  f("twisted_cube_8_1", mesh);
  QD::make_twisted_cube(16, 3, mesh);
  f("twisted_cube_16_3", mesh);
  QD::make_twisted_cube(64, 5, mesh);
  f("twisted_cube_64_5", mesh);
  QD::make_helical_torus(24, 16, 5, {{3, 3}, {15, 10}}, mesh);
  f("helical_torus_24x16", mesh);
}

} // namespace quad_domains_benchmark

#endif
