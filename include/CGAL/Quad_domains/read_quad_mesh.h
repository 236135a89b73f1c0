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
#include <utility>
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

// The format named by the extension of `fname`, in any letter case; false (and an error) for others.
inline bool mesh_file_format(const std::string& fname, Mesh_file_format& format, Input_report& report)
{
  const std::string name = std::filesystem::path(fname).filename().string();
  const std::size_t dot = name.rfind('.');
  const std::string extension = (dot == std::string::npos || dot == 0) ? std::string() : lower_case(name.substr(dot));
  if(extension == ".off") format = Mesh_file_format::off;
  else if(extension == ".obj") format = Mesh_file_format::obj;
  else if(extension == ".ply") format = Mesh_file_format::ply;
  else {
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                     fname + ": " + (extension.empty() ? std::string("no file extension")
                                                       : "unsupported file extension " + quoted(name.substr(dot))) +
                     " (expected .off, .obj or .ply)");
    return false;
  }
  return true;
}

// The whole file in `text`; false (and an error) when it cannot be read or holds nothing.
inline bool read_file_text(const std::string& fname, std::string& text, Input_report& report)
{
  std::error_code ec;
  if(std::filesystem::is_directory(fname, ec)) {
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element, fname + ": is a directory");
    return false;
  }
  std::ifstream in(fname, std::ios::binary);
  if(!in) {
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element, fname + ": cannot open");
    return false;
  }
  char buffer[1 << 16];
  while(in.read(buffer, sizeof buffer) || in.gcount() > 0)
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
  if(in.bad()) {
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element, fname + ": cannot read");
    return false;
  }
  if(is_blank(text)) {
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element, fname + ": the file is empty");
    return false;
  }
  return true;
}

// Makes `text` what CGAL's reader can take, noting in `ignored` what that leaves out, and runs
// the checks that must come before CGAL; false when the report already holds the error.
inline bool prepare_text(const std::string& fname, Mesh_file_format format, std::string& text, Off_header& header,
                         Ignored_content& ignored, Input_report& report)
{
  switch(format) {
  case Mesh_file_format::obj:
    text = clean_obj_text(text, ignored);
    return true;
  case Mesh_file_format::ply:
    // Blank lines, CRLF and tabs CGAL reads, as it does in OFF (whose own writer ends on a blank line).
    if(ply_format_is_ascii(text)) cut_trailing_junk(text, false, ignored);
    if(!ply_needs_diagnosis_first(text)) return true;
    diagnose_ply(fname, text, report);
    return !report.has_errors();
  case Mesh_file_format::off:
    join_split_noff_keyword(text);
    if(!parse_off_header(fname, text, header, report)) return false;
    if(!header.binary) cut_trailing_junk(text, false, ignored);
    if(off_records_are_safe(fname, text, header, report)) return true;
    diagnose_off(fname, text, header, report); // names the line at fault
    if(!report.has_errors())
      report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element, fname + ": not a valid OFF file");
    return false;
  }
  return false;
}

template <class Point>
bool read_soup_with_cgal(Mesh_file_format format, const std::string& text, std::vector<Point>& points,
                         std::vector<std::vector<std::size_t> >& polygons)
{
  try {
    std::istringstream is(text);
    switch(format) {
    case Mesh_file_format::off: return CGAL::IO::read_OFF(is, points, polygons, CGAL::parameters::verbose(false));
    case Mesh_file_format::obj: return CGAL::IO::read_OBJ(is, points, polygons, CGAL::parameters::verbose(false));
    case Mesh_file_format::ply:
      CGAL::IO::set_mode(is, CGAL::IO::BINARY);
      return CGAL::IO::read_PLY(is, points, polygons, CGAL::parameters::verbose(false));
    }
  } catch(const std::exception&) {
    // diagnosed like any other failure
  }
  return false;
}

// Reads `fname` into a soup with CGAL; on failure, the report says why. What was left out
// (see Ignored_content) is one warning, also next to an error, which it may explain.
template <class Point>
Input_report read_polygon_soup_file(const std::string& fname, std::vector<Point>& points,
                                    std::vector<std::vector<std::size_t> >& polygons)
{
  Input_report report;
  Mesh_file_format format;
  std::string text;
  if(!mesh_file_format(fname, format, report) || !read_file_text(fname, text, report)) return report;
  Off_header header;
  Ignored_content ignored;
  const bool prepared = prepare_text(fname, format, text, header, ignored, report);
  if(!ignored.empty())
    report.add_warning(Input_issue_kind::ignored_file_content, Input_issue::no_element,
                       fname + ": ignored: " + ignored.summary());
  if(!prepared) return report;

  const bool ok = read_soup_with_cgal(format, text, points, polygons);
  // CGAL's readers turn an OBJ index 0 or a negative binary PLY index into some index past the
  // vertices: the file's own diagnosis names it as written.
  const bool past_the_vertices = ok && std::any_of(polygons.begin(), polygons.end(), [&](const auto& polygon) {
    return std::any_of(polygon.begin(), polygon.end(), [&](std::size_t i) { return i >= points.size(); });
  });
  if(ok && !past_the_vertices) return report;
  switch(format) { // adds errors only
  case Mesh_file_format::off: diagnose_off(fname, text, header, report); break;
  case Mesh_file_format::obj: diagnose_obj(fname, text, report); break;
  case Mesh_file_format::ply: diagnose_ply(fname, text, report); break;
  }
  if(ok && !report.has_errors()) return report; // the soup check will say it
  points.clear();
  polygons.clear();
  if(!report.has_errors())
    report.add_error(Input_issue_kind::unreadable_file, Input_issue::no_element,
                     fname + ": not a valid " + format_name(format) + " file (CGAL's reader failed)");
  return report;
}

// "a mixed mesh: 120 triangles, 3000 quads, 4 polygons of more sides"
template <class PolygonRange>
std::string describe_face_sizes(const PolygonRange& polygons)
{
  std::size_t fewer = 0, triangles = 0, quads = 0, more = 0;
  for(const auto& polygon : polygons) {
    const std::size_t n = static_cast<std::size_t>(polygon.size());
    ++(n < 3 ? fewer : n == 3 ? triangles : n == 4 ? quads : more);
  }
  std::string list;
  auto add = [&](std::size_t n, const char* one, const char* many) {
    if(n > 0) list += (list.empty() ? "" : ", ") + std::to_string(n) + " " + (n == 1 ? one : many);
  };
  add(triangles, "triangle", "triangles");
  add(quads, "quad", "quads");
  add(more, "polygon of more sides", "polygons of more sides");
  add(fewer, "face of fewer than 3 vertices", "faces of fewer than 3 vertices");
  if(quads == 0) list += ", no quads";
  const char* what = quads > 0 ? "a mixed mesh: " : (fewer + more == 0) ? "a triangle mesh: " : "a polygon mesh: ";
  return what + list;
}

// A mesh with faces that are not quads is told what it is and what is needed, in the message
// that names its first such face (the one the tool prints when it is the first error).
template <class PolygonRange>
void explain_non_quad_faces(const PolygonRange& polygons, Input_report& report)
{
  for(Input_issue& issue : report.issues) {
    if(issue.kind != Input_issue_kind::non_quad_face || issue.element == Input_issue::no_element) continue;
    issue.message = describe_face_sizes(polygons) + " (" + issue.message +
                    "); the input must be a quad mesh, e.g. from a field-aligned quad remesher";
    return;
  }
}

} // namespace internal

/// Reads an OFF, OBJ or PLY file (chosen by the extension, in any letter case)
/// into `mesh` and checks it with `check_quad_polygon_soup()`. Every message
/// starts with the file name ("FILE: " or "FILE:LINE: ") and names elements by
/// their 0-based index in the file. On any error `mesh` is left empty; with
/// warnings only it is built, vertex `i` and face `j` being those of the file
/// (isolated vertices included). What the reader skips (in OBJ: statements other than
/// `v` and `f`, CRLF line ends, tabs, trailing blank lines; in any text file: trailing
/// NUL bytes) is one `ignored_file_content` warning naming it, e.g. "FILE: ignored:
/// 3 'vt', 1 'usemtl', 2 trailing NUL bytes". The first `non_quad_face` error says what
/// the mesh is ("a triangle mesh: 12946 triangles, no quads (face 0 has ...)"). File
/// content in messages shows its control characters escaped as in C string literals.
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

  // The reader's warnings (already naming the file) first, then the soup's.
  const std::size_t read_issues = report.issues.size();
  report = internal::check_flat_soup(internal::flat_soup(points, polygons), std::move(report));
  internal::explain_non_quad_faces(polygons, report);
  for(std::size_t i = read_issues; i < report.issues.size(); ++i)
    report.issues[i].message = filename + ": " + report.issues[i].message;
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
