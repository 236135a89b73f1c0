// libFuzzer target (issue 6): the bytes are a mesh file, read as PLY, OFF or OBJ by its first
// word; then checked, its graph of separatrices extracted and simplified on a small budget.
// Anything but a clean return is a finding: a crash, a sanitizer report, a leak or a hang.
// Built and run by `make fuzz`.
#include <CGAL/Quad_domains/extract_separatrix_graph.h>
#include <CGAL/Quad_domains/read_quad_mesh.h>
#include <CGAL/Quad_domains/simplify_separatrix_graph.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

namespace QD = CGAL::Quad_domains;
typedef CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3> Mesh;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t start = text.find_first_not_of(" \t\r\n");
  const std::string head = start == std::string::npos ? "" : text.substr(start, 4);
  const char* extension = head.rfind("ply", 0) == 0 ? ".ply" : head.find("OFF") != std::string::npos ? ".off" : ".obj";
  // The reader takes a file name: one file per process, written anew for each input.
  const std::string path = "/tmp/quad_domains_fuzz_" + std::to_string(::getpid()) + extension;
  {
    std::ofstream os(path, std::ios::binary);
    os.write(text.data(), std::streamsize(text.size()));
  }
  Mesh mesh;
  const QD::Input_report report = QD::read_quad_mesh(path, mesh);
  std::remove(path.c_str());
  if(report.has_errors() || num_faces(mesh) > 5000) return 0;
  auto graph = QD::extract_separatrix_graph(mesh);
  QD::simplify_separatrix_graph(graph, QD::parameters::max_moves(200).time_limit(2.0).number_of_threads(1));
  return 0;
}
