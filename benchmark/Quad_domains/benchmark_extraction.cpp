// Prints the time of separatrix graph extraction on every shared quad mesh (and on generated
// ones): the median of repeated runs, after reading.
// Usage: benchmark_extraction [DATA_DIR]   (default: the configured shared data folder)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Quad_domains/extract_separatrix_graph.h>
#include <CGAL/Quad_domains/generate_quad_meshes.h>
#include <CGAL/Quad_domains/read_quad_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace QD = CGAL::Quad_domains;

static void measure(const std::string& name, const Mesh& mesh)
{
  std::vector<double> ms;
  std::size_t patches = 0, crossings = 0;
  for(int run = 0; run < 15; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    const QD::Separatrix_graph<Mesh> g = QD::extract_separatrix_graph(mesh);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    patches = g.number_of_patches();
    crossings = g.number_of_crossings();
  }
  std::sort(ms.begin(), ms.end());
  std::printf("%-28s %9zu %9zu %9zu %10.3f %10.3f\n", name.c_str(), std::size_t(num_faces(mesh)), crossings,
              patches, ms[ms.size() / 2], ms.back());
}

int main(int argc, char** argv)
{
  const std::filesystem::path dir = std::filesystem::path(argc > 1 ? argv[1] : QUAD_DOMAINS_DATA_DIR) / "quad";
  std::printf("%-28s %9s %9s %9s %10s %10s\n", "mesh", "faces", "crossings", "patches", "median_ms", "max_ms");
  std::vector<std::filesystem::path> files;
  if(std::filesystem::is_directory(dir))
    for(const auto& e : std::filesystem::directory_iterator(dir)) files.push_back(e.path());
  else
    std::fprintf(stderr, "no shared data at %s: generated meshes only\n", dir.string().c_str());
  std::sort(files.begin(), files.end());
  for(const auto& f : files) {
    Mesh mesh;
    const QD::Input_report report = QD::read_quad_mesh(f.string(), mesh);
    if(report.has_errors()) {
      std::fprintf(stderr, "%s: %s\n", f.string().c_str(), report.first_error()->message.c_str());
      continue;
    }
    measure(f.filename().string(), mesh);
  }
  Mesh mesh;
  QD::make_twisted_cube(64, 5, mesh);
  measure("twisted_cube_64_5", mesh);
  QD::make_helical_torus(400, 250, 7, {{10, 10}, {200, 120}}, mesh);
  measure("helical_torus_400x250", mesh);
  return 0;
}
