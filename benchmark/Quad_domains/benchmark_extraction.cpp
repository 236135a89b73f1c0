// Prints the time of separatrix graph extraction on every shared quad mesh (and on generated
// ones): the median and the maximum of 15 runs, after reading.
// Usage: benchmark_extraction [DATA_DIR]   (default: the configured shared data folder)
#include "shared_meshes.h"

#include <CGAL/Quad_domains/extract_separatrix_graph.h>

#include <chrono>

namespace QD = CGAL::Quad_domains;
using quad_domains_benchmark::Mesh;

int main(int argc, char** argv)
{
  std::printf("%-26s %9s %9s %9s %10s %10s\n", "mesh", "faces", "crossings", "patches", "median_ms", "max_ms");
  quad_domains_benchmark::for_each_mesh(argc > 1 ? argv[1] : QUAD_DOMAINS_DATA_DIR, [](const std::string& name, const Mesh& mesh) {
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
    std::printf("%-26s %9zu %9zu %9zu %10.3f %10.3f\n", name.c_str(), std::size_t(num_faces(mesh)), crossings, patches,
                ms[ms.size() / 2], ms.back());
  });
  Mesh mesh;
  QD::make_helical_torus(400, 250, 7, {{10, 10}, {200, 120}}, mesh);
  const auto t0 = std::chrono::steady_clock::now();
  const QD::Separatrix_graph<Mesh> g = QD::extract_separatrix_graph(mesh);
  std::printf("%-26s %9zu %9zu %9zu %10.3f\n", "helical_torus_400x250", std::size_t(num_faces(mesh)), g.number_of_crossings(),
              g.number_of_patches(), std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}
