// Reads a quad mesh from an OFF, OBJ or PLY file with CGAL's readers, and says
// precisely what is wrong (file, line, element) when the file is not usable.
#ifndef CGAL_QUAD_DOMAINS_READ_QUAD_MESH_H
#define CGAL_QUAD_DOMAINS_READ_QUAD_MESH_H

#include <CGAL/Quad_domains/check_quad_mesh.h>
#include <CGAL/Quad_domains/internal/diagnose_mesh_file.h>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Quad_domains {
namespace internal {

// ----------------------------------------------------------------------------

inline std::string lower_case(std::string s)
{
  for(char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Reads `fname` into a soup with CGAL; on failure, the report says why.
template <class Point>
Input_report read_polygon_soup_file(const std::string& fname, std::vector<Point>& points,
                                    std::vector<std::vector<std::size_t> >& polygons)
{
  Input_report report;
  const std::string name = std::filesystem::path(fname).filename().string();
  const std::size_t dot = name.rfind('.');
  const std::string extension = (dot == std::string::npos || dot == 0) ? std::string() : lower_case(name.substr(dot));
  Mesh_file_format format;
  if(extension == ".off") format = Mesh_file_format::off;
  else if(extension == ".obj") format = Mesh_file_format::obj;
  else if(extension == ".ply") format = Mesh_file_format::ply;
  else {
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                     fname + ": " + (extension.empty() ? std::string("no file extension")
                                                       : "unsupported file extension '" + name.substr(dot) + "'") +
                     " (expected .off, .obj or .ply)");
    return report;
  }

  std::error_code ec;
  if(std::filesystem::is_directory(fname, ec)) {
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element, fname + ": is a directory");
    return report;
  }
  std::ifstream in(fname, std::ios::binary);
  if(!in) {
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element, fname + ": cannot open");
    return report;
  }
  std::string text;
  {
    char buffer[1 << 16];
    while(in.read(buffer, sizeof buffer) || in.gcount() > 0)
      text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if(in.bad()) {
      report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element, fname + ": cannot read");
      return report;
    }
  }
  if(is_blank(text)) {
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element, fname + ": the file is empty");
    return report;
  }

  Off_header header;
  if(format == Mesh_file_format::off) {
    join_split_noff_keyword(text);
    if(!parse_off_header(fname, text, header, report)) return report;
    if(!off_records_are_safe(fname, text, header, report)) {
      diagnose_off(fname, text, header, report); // names the line at fault
      if(!report.has_errors())
        report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                         fname + ": not a valid OFF file");
      return report;
    }
  }

  if(format == Mesh_file_format::ply && ply_needs_diagnosis_first(text)) {
    diagnose_ply(fname, text, report);
    if(report.has_errors()) return report;
  }

  bool ok = false;
  try {
    std::istringstream is(text);
    switch(format) {
    case Mesh_file_format::off:
      ok = CGAL::IO::read_OFF(is, points, polygons, CGAL::parameters::verbose(false));
      break;
    case Mesh_file_format::obj:
      ok = CGAL::IO::read_OBJ(is, points, polygons, CGAL::parameters::verbose(false));
      break;
    case Mesh_file_format::ply:
      CGAL::IO::set_mode(is, CGAL::IO::BINARY);
      ok = CGAL::IO::read_PLY(is, points, polygons, CGAL::parameters::verbose(false));
      break;
    }
  } catch(const std::exception&) {
    ok = false; // diagnosed below like any other failure
  }
  const auto diagnose = [&](Input_report& r) {
    switch(format) {
    case Mesh_file_format::off: diagnose_off(fname, text, header, r); break;
    case Mesh_file_format::obj: diagnose_obj(fname, text, r); break;
    case Mesh_file_format::ply: diagnose_ply(fname, text, r); break;
    }
  };
  if(ok) {
    // CGAL's readers turn an OBJ index 0 or a negative binary PLY index into some index past the
    // vertices: the file's own diagnosis names it as written.
    const bool past_the_vertices = std::any_of(polygons.begin(), polygons.end(), [&](const auto& polygon) {
      return std::any_of(polygon.begin(), polygon.end(), [&](std::size_t i) { return i >= points.size(); });
    });
    if(!past_the_vertices) return report;
    Input_report diagnosis;
    diagnose(diagnosis);
    if(!diagnosis.has_errors()) return report; // the soup check will say it
    points.clear();
    polygons.clear();
    return diagnosis;
  }

  points.clear();
  polygons.clear();
  diagnose(report);
  if(!report.has_errors())
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                     fname + ": not a valid " + format_name(format) + " file (CGAL's reader failed)");
  return report;
}

} // namespace internal

/// Reads an OFF, OBJ or PLY file (chosen by the extension, in any letter case)
/// into `mesh` and checks it with `check_quad_polygon_soup()`. Every message
/// starts with the file name ("FILE: " or "FILE:LINE: ") and names elements by
/// their 0-based index in the file. On any error `mesh` is left empty; with
/// warnings only it is built, vertex `i` and face `j` being those of the file
/// (isolated vertices included).
template <class PolygonMesh>
Input_report read_quad_mesh(const std::string& filename, PolygonMesh& mesh)
{
  typedef typename CGAL::GetVertexPointMap<PolygonMesh>::type Vertex_point_map;
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point_3;

  CGAL::clear(mesh);
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  Input_report report = internal::read_polygon_soup_file(filename, points, polygons);
  if(report.has_errors()) return report;

  report = check_quad_polygon_soup(points, polygons);
  for(Input_issue& issue : report.issues) issue.message = filename + ": " + issue.message;
  if(report.has_errors()) return report;

  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  // The checks above are what Euler::add_face needs; should they ever miss a
  // case, say so rather than hand back a mesh with faces missing.
  if(static_cast<std::size_t>(num_faces(mesh)) != polygons.size() ||
     static_cast<std::size_t>(num_vertices(mesh)) != points.size()) {
    const std::size_t built = static_cast<std::size_t>(num_faces(mesh));
    CGAL::clear(mesh);
    report.add_error(Input_issue_kind::non_manifold_vertex, Input_issue::no_element,
                     filename + ": CGAL could build only " + std::to_string(built) + " of the " +
                     std::to_string(polygons.size()) + " faces");
  }
  return report;
}

} // namespace Quad_domains
} // namespace CGAL

#endif // CGAL_QUAD_DOMAINS_READ_QUAD_MESH_H
