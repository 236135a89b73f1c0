// Reading and checking input meshes: every kind of issue, in each file format,
// with the index of the offending element in the message; and the tool's
// exit code and single error line for the same files.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Quad_domains/check_quad_mesh.h>
#include <CGAL/Quad_domains/read_quad_mesh.h>

#include "test_support.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace qd = CGAL::Quad_domains;
typedef qd::Input_issue_kind Kind;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef std::vector<std::vector<std::size_t> > Polygons;

const double nan = std::numeric_limits<double>::quiet_NaN();

// ---------------------------------------------------------------------------
// Helpers

std::string dump(const qd::Input_report& r)
{
  std::ostringstream s;
  s << r.issues.size() << " issue(s):\n";
  for(const qd::Input_issue& i : r.issues)
    s << "  [" << qd::to_string(i.kind) << (i.is_error ? ", error" : ", warning") << ", element "
      << static_cast<long long>(i.element) << "] " << i.message << "\n";
  return s.str();
}

// An issue of kind `k` with that severity whose message contains `fragment`.
::testing::AssertionResult has_issue(const qd::Input_report& r, Kind k, bool is_error, const std::string& fragment)
{
  for(const qd::Input_issue& i : r.issues)
    if(i.kind == k && i.is_error == is_error && i.message.find(fragment) != std::string::npos)
      return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "no " << (is_error ? "error " : "warning ") << qd::to_string(k)
                                       << " containing \"" << fragment << "\" in " << dump(r);
}

bool test_dir_made = false;

const std::filesystem::path& test_dir()
{
  static const std::filesystem::path dir = quad_domains_test::fresh_dir("test_input");
  test_dir_made = true;
  return dir;
}

// ctest runs each test in its own process: remove each process's folder.
class Remove_test_dir : public ::testing::Environment
{
public:
  void TearDown() override
  {
    std::error_code ec;
    if(test_dir_made) std::filesystem::remove_all(test_dir(), ec);
  }
};

::testing::Environment* const remove_test_dir = ::testing::AddGlobalTestEnvironment(new Remove_test_dir);

std::string write_file(const std::string& name, const std::string& content)
{
  const std::filesystem::path p = test_dir() / name;
  std::ofstream out(p, std::ios::binary);
  out << content;
  return p.string();
}

// A soup as file text: vertex lines are written verbatim, so that "nan 1 0"
// or "abc 0 0" can be put in a file.
struct Text_soup
{
  std::vector<std::string> vertices;
  std::vector<std::vector<long long> > faces;
};

std::string off_text(const Text_soup& s, const std::string& keyword = "OFF")
{
  std::ostringstream o;
  o << keyword << "\n" << s.vertices.size() << " " << s.faces.size() << " 0\n";
  for(const std::string& v : s.vertices) o << v << "\n";
  for(const auto& f : s.faces) {
    o << f.size();
    for(long long i : f) o << " " << i;
    o << "\n";
  }
  return o.str();
}

std::string obj_text(const Text_soup& s)
{
  std::ostringstream o;
  o << "# written by test_input\n";
  for(const std::string& v : s.vertices) o << "v " << v << "\n";
  for(const auto& f : s.faces) {
    o << "f";
    for(long long i : f) o << " " << i + 1;
    o << "\n";
  }
  return o.str();
}

std::string ply_text(const Text_soup& s)
{
  std::ostringstream o;
  o << "ply\nformat ascii 1.0\nelement vertex " << s.vertices.size()
    << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << s.faces.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  for(const std::string& v : s.vertices) o << v << "\n";
  for(const auto& f : s.faces) {
    o << f.size();
    for(long long i : f) o << " " << i;
    o << "\n";
  }
  return o.str();
}

// Binary little-endian PLY with float coordinates: values that text cannot
// smuggle past CGAL's reader, such as NaN, arrive in the soup.
std::string binary_ply(const std::vector<std::array<float, 3> >& points, const Polygons& faces)
{
  std::ostringstream o;
  o << "ply\nformat binary_little_endian 1.0\nelement vertex " << points.size()
    << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << faces.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&](const void* p, std::size_t n) {
    // The test machines are little-endian (x86-64, arm64).
    o.write(static_cast<const char*>(p), static_cast<std::streamsize>(n));
  };
  for(const auto& p : points) put(p.data(), 12);
  for(const auto& f : faces) {
    const unsigned char n = static_cast<unsigned char>(f.size());
    put(&n, 1);
    for(std::size_t i : f) {
      const std::int32_t v = static_cast<std::int32_t>(i);
      put(&v, 4);
    }
  }
  return o.str();
}

std::vector<std::string> with_normals(const std::vector<std::string>& vertices)
{
  std::vector<std::string> r;
  for(const std::string& v : vertices) r.push_back(v + " 0 0 1");
  return r;
}

// Two unit quads side by side:  3 - 4 - 5
//                               | 0 | 1 |
//                               0 - 1 - 2
const std::vector<std::string> grid_vertices = {"0 0 0", "1 0 0", "2 0 0", "0 1 0", "1 1 0", "2 1 0"};

Text_soup grid() { return Text_soup{grid_vertices, {{0, 1, 4, 3}, {1, 2, 5, 4}}}; }

// Two quads far apart: two components.
Text_soup two_components()
{
  return Text_soup{{"0 0 0", "1 0 0", "1 1 0", "0 1 0", "5 5 5", "6 5 5", "6 6 5", "5 6 5"},
                   {{0, 1, 2, 3}, {4, 5, 6, 7}}};
}

// The bad inputs, one per error kind. Each `fragment` names the element.
struct Bad_case
{
  std::string name;
  Text_soup soup;
  Kind kind;
  std::string fragment;
};

std::vector<Bad_case> bad_cases()
{
  std::vector<Bad_case> cases;
  cases.push_back({"non_quad", Text_soup{grid_vertices, {{0, 1, 4, 3}, {1, 2, 4}}}, Kind::non_quad_face,
                   "face 1 has 3 vertices, expected 4"});
  cases.push_back({"repeated", Text_soup{grid_vertices, {{0, 1, 4, 3}, {1, 2, 2, 4}}}, Kind::repeated_vertex,
                   "face 1 lists vertex 2 twice"});
  cases.push_back({"missing", Text_soup{grid_vertices, {{0, 1, 4, 3}, {1, 2, 9, 4}}}, Kind::missing_vertex,
                   "face 1 references vertex 9"});
  cases.push_back({"nan", Text_soup{{"0 0 0", "1 0 0", "2 0 0", "nan 1 0", "1 1 0", "2 1 0"},
                                    {{0, 1, 4, 3}, {1, 2, 5, 4}}},
                   Kind::non_finite_coordinate, "vertex 3 has a non-finite coordinate"});
  cases.push_back({"edge3", Text_soup{{"0 0 0", "1 0 0", "1 1 0", "0 1 0", "1 -1 0", "0 -1 0", "1 0 1", "0 0 1"},
                                      {{0, 1, 2, 3}, {1, 0, 5, 4}, {0, 1, 6, 7}}},
                   Kind::non_manifold_edge, "edge (0, 1) is shared by 3 faces (0, 1, 2)"});
  cases.push_back({"flipped", Text_soup{grid_vertices, {{0, 1, 4, 3}, {4, 5, 2, 1}}}, Kind::inconsistent_orientation,
                   "faces 0 and 1 are inconsistently oriented: both run edge (1, 4) from 1 to 4"});
  cases.push_back({"bowtie", Text_soup{{"0 0 0", "1 0 0", "1 1 0", "0 1 0", "2 1 0", "2 2 0", "1 2 0"},
                                       {{0, 1, 2, 3}, {2, 4, 5, 6}}},
                   Kind::non_manifold_vertex, "vertex 2 is non-manifold: its faces form 2 separate fans"});
  cases.push_back({"empty", Text_soup{{"0 0 0", "1 0 0", "1 1 0", "0 1 0"}, {}}, Kind::empty_mesh, "no faces"});
  // Face 2 is face 0 again, reversed: on its own a closed "pillow", here also a non-manifold edge.
  cases.push_back({"duplicate", Text_soup{grid_vertices, {{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 1, 0}}},
                   Kind::duplicate_face, "face 2 has the same vertices as face 0"});
  cases.push_back({"pillow", Text_soup{{"0 0 0", "1 0 0", "1 1 0", "0 1 0"}, {{0, 1, 2, 3}, {3, 2, 1, 0}}},
                   Kind::duplicate_face, "face 1 has the same vertices as face 0"});
  cases.push_back({"huge", Text_soup{{"0 0 0", "1 0 0", "2 0 0", "0 1e300 0", "1 1 0", "2 1 0"},
                                     {{0, 1, 4, 3}, {1, 2, 5, 4}}},
                   Kind::coordinate_out_of_range, "vertex 3 has a coordinate beyond 1e50 in magnitude (0 1e+300 0)"});
  cases.push_back({"tiny", Text_soup{{"0 0 0", "1e-300 0 0", "2e-300 0 0", "0 1e-300 0", "1e-300 1e-300 0", "2e-300 1e-300 0"},
                                     {{0, 1, 4, 3}, {1, 2, 5, 4}}},
                   Kind::coordinate_out_of_range, "the bounding box diagonal 2.2360679774997"});
  return cases;
}

// ---------------------------------------------------------------------------
// The report itself

TEST(Input_report, counts_first_error_and_names)
{
  qd::Input_report r;
  EXPECT_FALSE(r.has_errors());
  EXPECT_EQ(r.first_error(), nullptr);
  r.add_warning(Kind::isolated_vertex, 3, "vertex 3 is not used by any face");
  r.add_error(Kind::non_quad_face, 1, "face 1 has 3 vertices, expected 4");
  r.add_error(Kind::repeated_vertex, 2, "face 2 lists vertex 5 twice");
  EXPECT_TRUE(r.has_errors());
  EXPECT_EQ(r.error_count(), 2u);
  EXPECT_EQ(r.warning_count(), 1u);
  ASSERT_NE(r.first_error(), nullptr);
  EXPECT_EQ(r.first_error()->element, 1u);
  EXPECT_TRUE(r.has(Kind::isolated_vertex));
  EXPECT_FALSE(r.has(Kind::empty_mesh));
  EXPECT_STREQ(qd::to_string(Kind::non_quad_face), "non_quad_face");
  EXPECT_STREQ(qd::to_string(Kind::inconsistent_orientation), "inconsistent_orientation");
  EXPECT_STREQ(qd::to_string(Kind::isolated_vertex), "isolated_vertex");
}

TEST(Input_report, caps_each_kind_and_summarises_the_rest)
{
  // 30 triangles: 20 listed, then one summary line; the count stays exact.
  std::vector<Point> points;
  Polygons polygons;
  for(std::size_t i = 0; i < 30; ++i) {
    points.push_back(Point(double(i), 0, 0));
    points.push_back(Point(double(i), 1, 0));
    points.push_back(Point(double(i) + 0.5, 0, 1));
    polygons.push_back({3 * i, 3 * i + 1, 3 * i + 2});
  }
  const qd::Input_report r = qd::check_quad_polygon_soup(points, polygons);
  std::size_t listed = 0;
  for(const qd::Input_issue& i : r.issues)
    if(i.kind == Kind::non_quad_face) ++listed;
  EXPECT_EQ(listed, qd::Input_report::max_issues_per_kind + 1) << dump(r);
  EXPECT_EQ(r.error_count(), 30u);
  EXPECT_TRUE(has_issue(r, Kind::non_quad_face, true, "... and 10 more non_quad_face issues"));
  EXPECT_TRUE(has_issue(r, Kind::non_quad_face, true, "face 19 has 3 vertices"));
  EXPECT_FALSE(has_issue(r, Kind::non_quad_face, true, "face 20 has"));
}

TEST(Input_report, bad_input_exception_carries_the_report)
{
  std::vector<Point> points = {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0)};
  Polygons polygons = {{0, 1, 2}};
  const qd::Input_report r = qd::check_quad_polygon_soup(points, polygons);
  try {
    throw qd::Bad_input(r);
  } catch(const qd::Bad_input& e) {
    EXPECT_STREQ(e.what(), "face 0 has 3 vertices, expected 4");
    EXPECT_EQ(e.report().issues.size(), r.issues.size());
    EXPECT_TRUE(e.report().has(Kind::non_quad_face));
  }
}

// ---------------------------------------------------------------------------
// check_quad_polygon_soup: exact messages and elements

std::vector<Point> grid_points()
{
  return {Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0), Point(0, 1, 0), Point(1, 1, 0), Point(2, 1, 0)};
}

const qd::Input_issue* find(const qd::Input_report& r, Kind k)
{
  for(const qd::Input_issue& i : r.issues)
    if(i.kind == k) return &i;
  return nullptr;
}

void expect_only(const qd::Input_report& r, Kind k, bool is_error, std::size_t element, const std::string& message)
{
  ASSERT_EQ(r.issues.size(), 1u) << dump(r);
  EXPECT_EQ(r.issues[0].kind, k) << dump(r);
  EXPECT_EQ(r.issues[0].is_error, is_error);
  EXPECT_EQ(r.issues[0].element, element);
  EXPECT_EQ(r.issues[0].message, message);
}

TEST(Check_soup, a_clean_grid_has_no_issue)
{
  const qd::Input_report r = qd::check_quad_polygon_soup(grid_points(), Polygons{{0, 1, 4, 3}, {1, 2, 5, 4}});
  EXPECT_TRUE(r.issues.empty()) << dump(r);
}

TEST(Check_soup, several_components_are_fine)
{
  std::vector<Point> p = grid_points();
  for(int i = 0; i < 4; ++i) p.push_back(Point(10 + (i == 1 || i == 2), 10 + (i >= 2), 0));
  const qd::Input_report r = qd::check_quad_polygon_soup(p, Polygons{{0, 1, 4, 3}, {1, 2, 5, 4}, {6, 7, 8, 9}});
  EXPECT_TRUE(r.issues.empty()) << dump(r);
}

TEST(Check_soup, each_error_kind_names_its_element)
{
  const std::vector<Point> g = grid_points();
  {
    // The triangle shares edge (1, 4) with face 0; vertex 5 is left unused.
    const qd::Input_report r = qd::check_quad_polygon_soup(g, Polygons{{0, 1, 4, 3}, {1, 2, 4}});
    const qd::Input_issue* i = find(r, Kind::non_quad_face);
    ASSERT_NE(i, nullptr) << dump(r);
    EXPECT_EQ(i->message, "face 1 has 3 vertices, expected 4");
    EXPECT_EQ(i->element, 1u);
    EXPECT_TRUE(i->is_error);
    EXPECT_EQ(r.error_count(), 1u) << dump(r);
    EXPECT_TRUE(has_issue(r, Kind::isolated_vertex, false, "vertex 5 is not used by any face"));
  }
  {
    // A triangle that touches face 0 only at vertex 1 also pinches that vertex.
    const qd::Input_report r = qd::check_quad_polygon_soup(g, Polygons{{0, 1, 4, 3}, {1, 2, 5}});
    EXPECT_TRUE(has_issue(r, Kind::non_quad_face, true, "face 1 has 3 vertices, expected 4"));
    EXPECT_TRUE(has_issue(r, Kind::non_manifold_vertex, true, "vertex 1 is non-manifold"));
  }
  {
    // Face 1 is out of the topology checks; vertex 5 is then unused.
    const qd::Input_report r = qd::check_quad_polygon_soup(g, Polygons{{0, 1, 4, 3}, {1, 2, 2, 4}});
    const qd::Input_issue* i = find(r, Kind::repeated_vertex);
    ASSERT_NE(i, nullptr) << dump(r);
    EXPECT_EQ(i->message, "face 1 lists vertex 2 twice");
    EXPECT_EQ(i->element, 1u);
    EXPECT_EQ(r.error_count(), 1u) << dump(r);
  }
  {
    const qd::Input_report r = qd::check_quad_polygon_soup(g, Polygons{{0, 1, 4, 3}, {1, 2, 12, 4}});
    const qd::Input_issue* i = find(r, Kind::missing_vertex);
    ASSERT_NE(i, nullptr) << dump(r);
    EXPECT_EQ(i->message, "face 1 references vertex 12, but there are only 6 vertices");
    EXPECT_EQ(i->element, 1u);
    EXPECT_EQ(r.error_count(), 1u) << dump(r);
  }
  {
    std::vector<Point> p = g;
    p[3] = Point(nan, 1, 0);
    const qd::Input_report r = qd::check_quad_polygon_soup(p, Polygons{{0, 1, 4, 3}, {1, 2, 5, 4}});
    expect_only(r, Kind::non_finite_coordinate, true, 3, "vertex 3 has a non-finite coordinate (nan 1 0)");
  }
  {
    const std::vector<Point> p = {Point(0, 0, 0), Point(1, 0, 0),  Point(1, 1, 0), Point(0, 1, 0),
                                  Point(1, -1, 0), Point(0, -1, 0), Point(1, 0, 1), Point(0, 0, 1)};
    expect_only(qd::check_quad_polygon_soup(p, Polygons{{0, 1, 2, 3}, {1, 0, 5, 4}, {0, 1, 6, 7}}),
                Kind::non_manifold_edge, true, 0, "edge (0, 1) is shared by 3 faces (0, 1, 2)");
  }
  expect_only(qd::check_quad_polygon_soup(g, Polygons{{0, 1, 4, 3}, {4, 5, 2, 1}}), Kind::inconsistent_orientation,
              true, 1, "faces 0 and 1 are inconsistently oriented: both run edge (1, 4) from 1 to 4");
  {
    const std::vector<Point> p = {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0),
                                  Point(2, 1, 0), Point(2, 2, 0), Point(1, 2, 0)};
    expect_only(qd::check_quad_polygon_soup(p, Polygons{{0, 1, 2, 3}, {2, 4, 5, 6}}), Kind::non_manifold_vertex,
                true, 2, "vertex 2 is non-manifold: its faces form 2 separate fans");
  }
  {
    // No faces: every vertex is unused, but only the one error is worth saying.
    const qd::Input_report r = qd::check_quad_polygon_soup(g, Polygons{});
    expect_only(r, Kind::empty_mesh, true, qd::Input_issue::no_element, "the mesh has no faces");
  }
}

TEST(Check_soup, a_face_with_several_problems_reports_each)
{
  const qd::Input_report r = qd::check_quad_polygon_soup(grid_points(), Polygons{{0, 1, 4, 3}, {1, 7, 1}});
  EXPECT_TRUE(has_issue(r, Kind::missing_vertex, true, "face 1 references vertex 7, but there are only 6 vertices"));
  EXPECT_TRUE(has_issue(r, Kind::non_quad_face, true, "face 1 has 3 vertices"));
  EXPECT_TRUE(has_issue(r, Kind::repeated_vertex, true, "face 1 lists vertex 1 twice"));
}

TEST(Check_soup, non_manifold_vertex_inside_a_closed_surface)
{
  // Two cubes (6 quads each) glued at one corner: vertex 0 has two fans,
  // both closed, and every edge has exactly two faces.
  std::vector<Point> p;
  Polygons f;
  const int cube[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for(int c = 0; c < 2; ++c) {
    const double s = (c == 0) ? 1 : -1;
    std::size_t id[8];
    for(int v = 0; v < 8; ++v) {
      const double x = (v == 1 || v == 2 || v == 5 || v == 6) ? s : 0;
      const double y = (v == 2 || v == 3 || v == 6 || v == 7) ? s : 0;
      const double z = (v >= 4) ? s : 0;
      if(c == 1 && v == 0) { id[v] = 0; continue; } // the shared corner
      id[v] = p.size();
      p.push_back(Point(x, y, z));
    }
    for(const auto& q : cube) {
      // Mirroring by -1 flips orientation; undo it for the second cube.
      if(c == 0) f.push_back({id[q[0]], id[q[1]], id[q[2]], id[q[3]]});
      else f.push_back({id[q[3]], id[q[2]], id[q[1]], id[q[0]]});
    }
  }
  expect_only(qd::check_quad_polygon_soup(p, f), Kind::non_manifold_vertex, true, 0,
              "vertex 0 is non-manifold: its faces form 2 separate fans");
}

TEST(Check_soup, each_warning_kind_names_its_element)
{
  {
    std::vector<Point> p = grid_points();
    p[4] = p[1]; // edge (1, 4) collapses; vertices 1 and 4 coincide
    const qd::Input_report r = qd::check_quad_polygon_soup(p, Polygons{{0, 1, 4, 3}, {1, 2, 5, 4}});
    EXPECT_FALSE(r.has_errors()) << dump(r);
    ASSERT_EQ(r.issues.size(), 2u) << dump(r);
    EXPECT_EQ(r.issues[0].kind, Kind::zero_length_edge);
    EXPECT_EQ(r.issues[0].message, "edge (1, 4) of face 0 has zero length");
    EXPECT_EQ(r.issues[0].element, 1u);
    EXPECT_EQ(r.issues[1].kind, Kind::duplicate_position);
    EXPECT_EQ(r.issues[1].message, "vertices 1 and 4 are at the same position (1 0 0)");
    EXPECT_EQ(r.issues[1].element, 1u);
  }
  {
    const std::vector<Point> p = {Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0), Point(3, 0, 0)};
    expect_only(qd::check_quad_polygon_soup(p, Polygons{{0, 1, 2, 3}}), Kind::zero_area_face, false, 0,
                "face 0 has zero area");
  }
  {
    // Two quads touching at a corner position, not through a shared vertex.
    const std::vector<Point> p = {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0),  Point(0, 1, 0),
                                  Point(1, 0, 0), Point(2, 0, 0), Point(2, -1, 0), Point(1, -1, 0)};
    expect_only(qd::check_quad_polygon_soup(p, Polygons{{0, 1, 2, 3}, {4, 7, 6, 5}}), Kind::duplicate_position,
                false, 1, "vertices 1 and 4 are at the same position (1 0 0)");
  }
  {
    std::vector<Point> p = grid_points();
    p.push_back(Point(5, 5, 5));
    expect_only(qd::check_quad_polygon_soup(p, Polygons{{0, 1, 4, 3}, {1, 2, 5, 4}}), Kind::isolated_vertex, false,
                6, "vertex 6 is not used by any face");
  }
}

TEST(Check_soup, zero_length_is_relative_to_the_bounding_box)
{
  // A grid 1000 units wide: 1e-10 is below 1e-12 * diagonal, 1e-6 is not.
  std::vector<Point> p = {Point(0, 0, 0), Point(500, 0, 0), Point(1000, 0, 0),
                          Point(0, 500, 0), Point(500, 1e-10, 0), Point(1000, 500, 0)};
  const Polygons f = {{0, 1, 4, 3}, {1, 2, 5, 4}};
  qd::Input_report r = qd::check_quad_polygon_soup(p, f);
  EXPECT_TRUE(has_issue(r, Kind::zero_length_edge, false, "edge (1, 4) of face 0 has zero length"));
  EXPECT_FALSE(r.has(Kind::duplicate_position)) << dump(r); // exact comparison only
  p[4] = Point(500, 1e-6, 0);
  r = qd::check_quad_polygon_soup(p, f);
  EXPECT_FALSE(r.has(Kind::zero_length_edge)) << dump(r);
}

TEST(Check_soup, infinite_coordinate_is_reported_and_kept_out_of_geometry)
{
  std::vector<Point> p = grid_points();
  p[5] = Point(2, std::numeric_limits<double>::infinity(), 0);
  const qd::Input_report r = qd::check_quad_polygon_soup(p, Polygons{{0, 1, 4, 3}, {1, 2, 5, 4}});
  // An infinite point in the box would make every edge "zero length".
  expect_only(r, Kind::non_finite_coordinate, true, 5, "vertex 5 has a non-finite coordinate (2 inf 0)");
}

// ---------------------------------------------------------------------------
// check_quad_mesh on a Surface_mesh

Mesh grid_mesh()
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(const Point& p : grid_points()) v.push_back(m.add_vertex(p));
  m.add_face(v[0], v[1], v[4], v[3]);
  m.add_face(v[1], v[2], v[5], v[4]);
  return m;
}

TEST(Check_mesh, a_clean_surface_mesh_has_no_issue)
{
  const Mesh m = grid_mesh();
  const qd::Input_report r = qd::check_quad_mesh(m);
  EXPECT_TRUE(r.issues.empty()) << dump(r);
}

TEST(Check_mesh, triangle_face)
{
  Mesh m = grid_mesh();
  const Mesh::Vertex_index a = m.add_vertex(Point(3, 0, 0));
  m.add_face(Mesh::Vertex_index(2), a, Mesh::Vertex_index(5));
  const qd::Input_report r = qd::check_quad_mesh(m);
  expect_only(r, Kind::non_quad_face, true, 2, "face 2 has 3 vertices, expected 4");
}

TEST(Check_mesh, nan_point)
{
  Mesh m = grid_mesh();
  m.point(Mesh::Vertex_index(2)) = Point(nan, 0, 0);
  const qd::Input_report r = qd::check_quad_mesh(m);
  expect_only(r, Kind::non_finite_coordinate, true, 2, "vertex 2 has a non-finite coordinate (nan 0 0)");
}

TEST(Check_mesh, reads_the_vertex_point_map_named_parameter)
{
  Mesh m = grid_mesh();
  Mesh::Property_map<Mesh::Vertex_index, Point> other = m.add_property_map<Mesh::Vertex_index, Point>("v:other").first;
  for(Mesh::Vertex_index v : m.vertices()) other[v] = m.point(v);
  other[Mesh::Vertex_index(4)] = Point(1, nan, 0);
  EXPECT_TRUE(qd::check_quad_mesh(m).issues.empty());
  const qd::Input_report r = qd::check_quad_mesh(m, CGAL::parameters::vertex_point_map(other));
  expect_only(r, Kind::non_finite_coordinate, true, 4, "vertex 4 has a non-finite coordinate (1 nan 0)");
}

TEST(Check_mesh, numbers_vertices_by_position_when_some_were_removed)
{
  Mesh m;
  const Mesh::Vertex_index gone = m.add_vertex(Point(9, 9, 9));
  std::vector<Mesh::Vertex_index> v;
  for(const Point& p : grid_points()) v.push_back(m.add_vertex(p));
  m.add_face(v[0], v[1], v[4], v[3]);
  m.add_face(v[1], v[2], v[5], v[4]);
  m.remove_vertex(gone); // garbage: index 3 is now the third vertex, not the fourth
  ASSERT_TRUE(m.has_garbage());
  m.point(v[3]) = Point(nan, 1, 0);
  const qd::Input_report r = qd::check_quad_mesh(m);
  expect_only(r, Kind::non_finite_coordinate, true, 3, "vertex 3 has a non-finite coordinate (nan 1 0)");
}

TEST(Check_mesh, pinched_vertex_in_a_surface_mesh)
{
  // Surface_mesh accepts two border fans at one vertex; the check does not.
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(const Point& p : {Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0), Point(2, 1, 0),
                        Point(2, 2, 0), Point(1, 2, 0)})
    v.push_back(m.add_vertex(p));
  m.add_face(v[0], v[1], v[2], v[3]);
  const Mesh::Face_index f = m.add_face(v[2], v[4], v[5], v[6]);
  if(f == Mesh::null_face()) GTEST_SKIP() << "this Surface_mesh refuses pinched vertices";
  expect_only(qd::check_quad_mesh(m), Kind::non_manifold_vertex, true, 2,
              "vertex 2 is non-manifold: its faces form 2 separate fans");
}

// ---------------------------------------------------------------------------
// read_quad_mesh: each error kind in OFF, OBJ and PLY

struct Format
{
  const char* extension;
  std::string (*text)(const Text_soup&);
};

std::string off_default(const Text_soup& s) { return off_text(s); }

const Format formats[] = {{"off", &off_default}, {"obj", &obj_text}, {"ply", &ply_text}};

TEST(Read_mesh, every_error_kind_in_every_format)
{
  for(const Bad_case& c : bad_cases()) {
    for(const Format& f : formats) {
      SCOPED_TRACE(c.name + "." + f.extension);
      const std::string file = write_file(c.name + "." + f.extension, f.text(c.soup));
      Mesh m = grid_mesh(); // must come back empty
      const qd::Input_report r = qd::read_quad_mesh(file, m);
      EXPECT_TRUE(has_issue(r, c.kind, true, c.fragment));
      ASSERT_NE(r.first_error(), nullptr);
      EXPECT_EQ(r.first_error()->kind, c.kind) << dump(r);
      EXPECT_EQ(r.first_error()->message.rfind(file, 0), 0u) << "message does not start with the file name";
      EXPECT_EQ(num_vertices(m), 0u);
      EXPECT_EQ(num_faces(m), 0u);
    }
  }
}

TEST(Read_mesh, missing_vertex_messages_per_format)
{
  // Every index past the vertices is named by the file's diagnosis, with its line in a text file
  // and as written there: CGAL's readers fail on some and wrap others around.
  const Text_soup s{grid_vertices, {{0, 1, 4, 3}, {1, 2, 9, 4}}};
  qd::Input_report r;
  Mesh m;
  std::string f = write_file("missing_lines.off", off_text(s));
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::missing_vertex, true,
                        f + ":10: face 1 references vertex 9, but there are only 6 vertices"));
  f = write_file("missing_lines.obj", obj_text(s));
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::missing_vertex, true,
                        f + ":9: face 1 references vertex 9 (written 10 in the file), but there are only 6 vertices"));
  const Text_soup one_past{grid_vertices, {{0, 1, 4, 3}, {1, 2, 6, 4}}};
  f = write_file("one_past.obj", obj_text(one_past));
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::missing_vertex, true,
                        f + ":9: face 1 references vertex 6 (written 7 in the file), but there are only 6 vertices"));
  f = write_file("zero.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 0\n");
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::missing_vertex, true,
                        f + ":5: face 0 references vertex 0, which does not exist in OBJ (indices start at 1)"));
  f = write_file("missing_lines.ply", ply_text(s));
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::missing_vertex, true, f + ":17: face 1 references vertex 9, but there are only 6 vertices"));
  const std::vector<std::array<float, 3>> p = {{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}};
  f = write_file("negative_binary.ply", binary_ply(p, Polygons{{0, 1, std::size_t(-2), 3}}));
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::missing_vertex, true, f + ": face 0 references vertex -2, but there are only 4 vertices"));
  f = write_file("past_binary.ply", binary_ply(p, Polygons{{0, 1, 4, 3}}));
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::missing_vertex, true, f + ": face 0 references vertex 4, but there are only 4 vertices"));
  EXPECT_EQ(num_vertices(m), 0u);
}

TEST(Read_mesh, non_finite_tokens_name_the_line)
{
  Mesh m;
  for(const char* token : {"nan", "inf", "-inf", "1e400", "NaN"}) {
    SCOPED_TRACE(token);
    Text_soup s = grid();
    s.vertices[3] = std::string(token) + " 1 0";
    // OFF: header on lines 1-2, vertex 3 on line 6.
    std::string f = write_file(std::string("token_") + (token[0] == '-' ? "minus" : token) + ".off", off_text(s));
    qd::Input_report r = qd::read_quad_mesh(f, m);
    EXPECT_TRUE(has_issue(r, Kind::non_finite_coordinate, true,
                          f + ":6: vertex 3 has a non-finite coordinate '" + token + "'"));
    // OBJ: a comment on line 1, vertex 3 on line 5.
    f = write_file(std::string("token_") + (token[0] == '-' ? "minus" : token) + ".obj", obj_text(s));
    r = qd::read_quad_mesh(f, m);
    EXPECT_TRUE(has_issue(r, Kind::non_finite_coordinate, true,
                          f + ":5: vertex 3 has a non-finite coordinate '" + token + "'"));
    // ASCII PLY: 9 header lines, vertex 3 on line 13.
    f = write_file(std::string("token_") + (token[0] == '-' ? "minus" : token) + ".ply", ply_text(s));
    r = qd::read_quad_mesh(f, m);
    EXPECT_TRUE(has_issue(r, Kind::non_finite_coordinate, true,
                          f + ":13: vertex 3 has a non-finite coordinate '" + token + "'"));
    EXPECT_EQ(num_vertices(m), 0u);
  }
}

TEST(Read_mesh, float_overflow_in_ascii_ply_is_non_finite)
{
  Text_soup s = grid();
  s.vertices[2] = "2 1e39 0";
  std::string text = ply_text(s);
  for(std::size_t at; (at = text.find("property double")) != std::string::npos;)
    text.replace(at, std::strlen("property double"), "property float");
  const std::string f = write_file("float_overflow.ply", text);
  Mesh m;
  const qd::Input_report r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::non_finite_coordinate, true, "vertex 2 has a non-finite coordinate '1e39'"));
}

TEST(Read_mesh, nan_in_binary_ply_is_caught_by_the_soup_check)
{
  const float q = std::numeric_limits<float>::quiet_NaN();
  const std::vector<std::array<float, 3> > p = {{{0, 0, 0}}, {{1, 0, 0}}, {{2, 0, 0}},
                                               {{q, 1, 0}}, {{1, 1, 0}}, {{2, 1, 0}}};
  const std::string f = write_file("nan_binary.ply", binary_ply(p, Polygons{{0, 1, 4, 3}, {1, 2, 5, 4}}));
  Mesh m;
  const qd::Input_report r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::non_finite_coordinate, true, f + ": vertex 3 has a non-finite coordinate (nan 1 0)"));
  EXPECT_EQ(num_vertices(m), 0u);
}

TEST(Read_mesh, a_clean_binary_ply_reads)
{
  const std::vector<std::array<float, 3> > p = {{{0, 0, 0}}, {{1, 0, 0}}, {{2, 0, 0}},
                                               {{0, 1, 0}}, {{1, 1, 0}}, {{2, 1, 0}}};
  const std::string f = write_file("clean_binary.ply", binary_ply(p, Polygons{{0, 1, 4, 3}, {1, 2, 5, 4}}));
  Mesh m;
  const qd::Input_report r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(r.issues.empty()) << dump(r);
  EXPECT_EQ(num_faces(m), 2u);
  EXPECT_EQ(m.point(Mesh::Vertex_index(5)), Point(2, 1, 0));
}

// Found by fuzzing (issue 6): CGAL's PLY reader crashes on a property declared before any
// element, and sizes a binary list from its count before reading it.
TEST(Read_mesh, ply_headers_and_binary_counts_that_crash_or_exhaust_the_reader)
{
  Mesh m;
  std::string f = write_file("property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nelement vertex 0\nend_header\n");
  qd::Input_report r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, f + ":3: a property before any element")) << dump(r);

  // Found by fuzzing too: a negative vertex index in an OFF face, which CGAL's reader casts to
  // an unsigned index (undefined behaviour).
  f = write_file("negative_index.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 -1 2 3\n");
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::missing_vertex, true, f + ":7: face 0 references vertex -1")) << dump(r);
  EXPECT_EQ(num_vertices(m), 0u);

  // Also found by fuzzing: a negative element count, which CGAL's reader takes for a huge one.
  std::string text = ply_text(grid());
  text.replace(text.find("element vertex 6"), std::strlen("element vertex 6"), "element vertex -5");
  f = write_file("negative_count.ply", text);
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, "bad element count '-5'")) << dump(r);
  text = ply_text(grid());
  text.replace(text.find("element vertex 6"), std::strlen("element vertex 6"), "element vertex 2000000000");
  f = write_file("huge_count.ply", text);
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, "header declares 2000000000 vertices and 2 faces but the file ends after")) << dump(r);

  const std::vector<std::array<float, 3> > p = {{{0, 0, 0}}, {{1, 0, 0}}, {{2, 0, 0}},
                                               {{0, 1, 0}}, {{1, 1, 0}}, {{2, 1, 0}}};
  std::string wide = binary_ply(p, Polygons{{0, 1, 4, 3}, {1, 2, 5, 4}});
  wide.replace(wide.find("list uchar int"), std::strlen("list uchar int"), "list uint int");
  // The first face's count is now the 4 bytes 04 00 00 00 00 ... read as a little-endian uint:
  // set them to two billion.
  const std::size_t records = wide.find("end_header\n") + std::strlen("end_header\n") + 6 * 12;
  const std::uint32_t two_billion = 2000000000u;
  std::string body = wide.substr(0, records);
  body.append(reinterpret_cast<const char*>(&two_billion), 4);
  body.append(std::string(32, '\0'));
  f = write_file("huge_binary_list.ply", body);
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true,
                        f + ": the file ends inside face 0 of the 2 its header declares (a list of 2000000000 values)")) << dump(r);
  EXPECT_EQ(num_vertices(m), 0u);

  // Found by fuzzing again: a binary header whose end_header line is the file's last, without a
  // newline, so that the records would start past the end of the file.
  f = write_file("header_only.ply", "ply\nformat binary_little_endian 1.0\nelement face 15\n"
                                    "property list uchar int vertex_indices\nend_header v1 0 0pl ");
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, f + ": the file ends inside face 0 of the 15 its header declares")) << dump(r);
  EXPECT_EQ(num_vertices(m), 0u);

  const std::string clean = binary_ply(p, Polygons{{0, 1, 4, 3}, {1, 2, 5, 4}});
  f = write_file("cut_binary.ply", clean.substr(0, clean.size() - 3));
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, f + ": the file ends inside face 1 of the 2 its header declares")) << dump(r);
  f = write_file("unknown_type.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty quad x\nend_header\nabcd");
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, f + ": the property 'x' of 'vertex' has the unknown type 'quad'")) << dump(r);
}

// A mesh whose faces are all unusable leaves the half-edge table empty (no pointer arithmetic on
// it: the sanitizers would object).
TEST(Check_soup, no_usable_face)
{
  const std::vector<Point> points = {Point(0, 0, 0), Point(1, 0, 0)};
  const qd::Input_report r = qd::check_quad_polygon_soup(points, Polygons{{0, 1}});
  EXPECT_TRUE(r.has_errors());
}

TEST(Read_mesh, a_coordinate_that_is_not_a_number)
{
  Text_soup s = grid();
  s.vertices[4] = "1 abc 0";
  const std::string f = write_file("abc.off", off_text(s));
  Mesh m;
  const qd::Input_report r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, f + ":7: vertex 4 has a coordinate 'abc' that is not a number"));
}

TEST(Read_mesh, truncated_off_with_a_huge_declared_count)
{
  Mesh m;
  std::string f = write_file("truncated.off", "OFF\n4000 1 0\n0 0 0\n1 0 0\n");
  qd::Input_report r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true,
                        f + ": header declares 4000 vertices and 1 faces but the file ends after 2 vertex lines"));
  // Counts a corrupt header might hold: answered without allocating for them.
  f = write_file("huge.off", "OFF\n2000000000 2000000000 0\n0 0 0\n1 0 0\n");
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true,
                        "header declares 2000000000 vertices and 2000000000 faces but the file ends after 2 vertex lines"));
  // Vertices complete, faces missing.
  f = write_file("no_faces_left.off", "OFF\n4 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, "but the file ends after 1 face lines"));
  f = write_file("negative.off", "OFF\n-4 1 0\n0 0 0\n");
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, "a negative count"));
  EXPECT_EQ(num_vertices(m), 0u);
}

TEST(Read_mesh, truncated_ply)
{
  std::string text = ply_text(grid());
  text.replace(text.find("element vertex 6"), std::strlen("element vertex 6"), "element vertex 4000");
  const std::string f = write_file("truncated.ply", text);
  Mesh m;
  const qd::Input_report r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, "header declares 4000 vertices and 2 faces but the file ends after"));
}

std::string big_endian_int32(std::int32_t v)
{
  const std::uint32_t u = static_cast<std::uint32_t>(v);
  std::string s(4, '\0');
  for(int i = 0; i < 4; ++i) s[static_cast<std::size_t>(i)] = static_cast<char>((u >> (24 - 8 * i)) & 0xff);
  return s;
}

std::string big_endian_float(float f)
{
  std::int32_t i;
  std::memcpy(&i, &f, 4);
  return big_endian_int32(i);
}

TEST(Read_mesh, malformed_records_are_named)
{
  Mesh m;
  const std::string square = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  std::string f = write_file("two_coordinates.off", "OFF\n4 1 0\n0 0 0\n1 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  qd::Input_report r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, f + ":4: vertex 1 has 2 coordinates, expected 3"));
  // A face size CGAL would allocate before noticing the indices are not there.
  f = write_file("huge_face.off", "OFF\n4 1 0\n" + square + "2000000000 0 1 2 3\n");
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, f + ":7: face 0 declares 2000000000 vertices but lists 4"));
  f = write_file("negative_face.off", "OFF\n4 1 0\n" + square + "-1 0 1 2 3\n");
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, f + ":7: face 0 starts with '-1', which is not a vertex count"));

  // 'l' (a polyline) is ignored with a warning now (issue 16); a keyword OBJ does not have is not.
  f = write_file("unknown_statement.obj", obj_text(grid()) + "xyz 1 2\n");
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, f + ":10: unsupported OBJ statement 'xyz'"));
  f = write_file("two_coordinates.obj", "v 0 0 0\nv 1 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, f + ":2: vertex 1 has 2 coordinates, expected 3"));

  // ASCII PLY with int list sizes: walked before CGAL sizes the list.
  std::string ply = ply_text(grid());
  ply.replace(ply.find("list uchar int"), std::strlen("list uchar int"), "list int int");
  ply.replace(ply.rfind("4 1 2 5 4"), std::strlen("4 1 2 5 4"), "2000000000 1 2 5 4");
  f = write_file("huge_list.ply", ply);
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, "but the file ends inside face 1"));
  // Binary PLY cut short: its records walked as the header declares them.
  const std::string good = binary_ply({{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}}, Polygons{{0, 1, 2, 3}});
  f = write_file("cut.ply", good.substr(0, good.size() - 6));
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, f + ": the file ends inside face 0 of the 1 its header declares (a list of 4 values)"));
  EXPECT_EQ(num_vertices(m), 0u);
}

TEST(Read_mesh, binary_off)
{
  std::string body;
  for(float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f}) body += big_endian_float(c);
  for(std::int32_t i : {4, 0, 1, 2, 3}) body += big_endian_int32(i);
  const std::string counts = big_endian_int32(4) + big_endian_int32(1) + big_endian_int32(0);
  Mesh m;
  qd::Input_report r = qd::read_quad_mesh(write_file("binary.off", "OFF BINARY\n" + counts + body), m);
  EXPECT_TRUE(r.issues.empty()) << dump(r);
  EXPECT_EQ(num_faces(m), 1u);
  EXPECT_EQ(m.point(Mesh::Vertex_index(2)), Point(1, 1, 0));
  // Counts a corrupt header might hold, checked against the bytes present.
  const std::string huge = big_endian_int32(2000000000) + big_endian_int32(1) + big_endian_int32(0);
  const std::string f = write_file("binary_huge.off", "OFF BINARY\n" + huge + body);
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true,
                        f + ": header declares 2000000000 vertices and 1 faces but the binary file holds only 68 bytes"));
}

TEST(Read_mesh, missing_file_unknown_extension_empty_file)
{
  Mesh m = grid_mesh();
  const std::string missing = (test_dir() / "no_such_file.off").string();
  qd::Input_report r = qd::read_quad_mesh(missing, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, missing + ": cannot open"));
  EXPECT_EQ(num_vertices(m), 0u);

  const std::string stl = write_file("mesh.stl", "solid x\nendsolid x\n");
  r = qd::read_quad_mesh(stl, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, stl + ": unsupported file extension '.stl'"));
  const std::string none = write_file("mesh_without_extension", off_text(grid()));
  r = qd::read_quad_mesh(none, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, "no file extension"));

  for(const char* ext : {"off", "obj", "ply"}) {
    const std::string empty = write_file(std::string("empty_file.") + ext, "");
    r = qd::read_quad_mesh(empty, m);
    EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, empty + ": the file is empty")) << ext;
  }
  const std::string not_off = write_file("not_off.off", "hello 4 1 0\n");
  r = qd::read_quad_mesh(not_off, m);
  EXPECT_TRUE(has_issue(r, Kind::unreadable_file, true, not_off + ":1: not an OFF file"));
}

TEST(Read_mesh, empty_mesh_per_format)
{
  const Text_soup s{{"0 0 0", "1 0 0", "1 1 0", "0 1 0"}, {}};
  for(const Format& f : formats) {
    SCOPED_TRACE(f.extension);
    const std::string file = write_file(std::string("no_faces.") + f.extension, f.text(s));
    Mesh m;
    const qd::Input_report r = qd::read_quad_mesh(file, m);
    EXPECT_TRUE(has_issue(r, Kind::empty_mesh, true, file + ": the mesh has no faces"));
    EXPECT_FALSE(r.has(Kind::isolated_vertex)) << dump(r);
  }
}

// ---------------------------------------------------------------------------
// read_quad_mesh: files that read, with or without warnings

void expect_grid(const Mesh& m)
{
  ASSERT_EQ(num_vertices(m), 6u);
  ASSERT_EQ(num_faces(m), 2u);
  const std::vector<Point> g = grid_points();
  for(std::size_t i = 0; i < 6; ++i) EXPECT_EQ(m.point(Mesh::Vertex_index(i)), g[i]) << "vertex " << i;
}

TEST(Read_mesh, clean_files_in_every_format)
{
  for(const Format& f : formats) {
    SCOPED_TRACE(f.extension);
    const std::string file = write_file(std::string("grid.") + f.extension, f.text(grid()));
    Mesh m;
    const qd::Input_report r = qd::read_quad_mesh(file, m);
    EXPECT_TRUE(r.issues.empty()) << dump(r);
    expect_grid(m);
  }
}

TEST(Read_mesh, off_header_variants)
{
  Text_soup normals = grid();
  normals.vertices = with_normals(grid_vertices);
  const std::map<std::string, std::string> files = {
    {"noff.off", off_text(normals, "NOFF")},
    {"n_space_off.off", off_text(normals, "N OFF")},
    {"n_newline_off.off", off_text(normals, "N\nOFF")},
    {"comments.off", "# a comment\n" + off_text(grid(), "OFF # trailing\n# another")},
    {"upper_case.OFF", off_text(grid())},
    {"counts_on_keyword_line.off", off_text(grid(), "OFF").replace(3, 1, " ")}};
  for(const auto& file : files) {
    SCOPED_TRACE(file.first);
    Mesh m;
    const qd::Input_report r = qd::read_quad_mesh(write_file(file.first, file.second), m);
    EXPECT_TRUE(r.issues.empty()) << dump(r);
    expect_grid(m);
  }
}

TEST(Read_mesh, n_off_keeps_line_numbers_in_diagnoses)
{
  Text_soup s = grid();
  s.vertices = with_normals(grid_vertices);
  s.vertices[3] = "nan 1 0 0 0 1";
  const std::string f = write_file("n_newline_nan.off", off_text(s, "N\nOFF"));
  Mesh m;
  const qd::Input_report r = qd::read_quad_mesh(f, m);
  // "N", "OFF", counts: vertex 3 is on line 7.
  EXPECT_TRUE(has_issue(r, Kind::non_finite_coordinate, true, f + ":7: vertex 3 has a non-finite coordinate 'nan'"));
}

TEST(Read_mesh, obj_with_texture_and_normal_indices)
{
  const std::string text =
    "mtllib missing.mtl\no grid\n"
    "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n"
    "vt 0 0\nvn 0 0 1\nusemtl none\ns off\n"
    "f 1/1/1 2/1/1 5/1/1 4/1/1\nf 2//1 3//1 6//1 5//1\n";
  Mesh m;
  const std::string f = write_file("slashes.obj", text);
  const qd::Input_report r = qd::read_quad_mesh(f, m);
  // Read, with the one warning naming what was left out (issue 16).
  expect_only(r, Kind::ignored_file_content, false, qd::Input_issue::no_element,
              f + ": ignored: 1 'mtllib', 1 'o', 1 'vt', 1 'vn', 1 'usemtl', 1 's'");
  expect_grid(m);
}

// ---------------------------------------------------------------------------
// read_quad_mesh: what common tools write and read (issue 16)

// The one issue is the warning naming what was ignored, and the grid is read as written.
void expect_grid_and_one_ignored_warning(const std::string& file, const std::string& text, const std::string& ignored)
{
  Mesh m;
  const std::string f = write_file(file, text);
  const qd::Input_report r = qd::read_quad_mesh(f, m);
  expect_only(r, Kind::ignored_file_content, false, qd::Input_issue::no_element, f + ": ignored: " + ignored);
  expect_grid(m);
  // The faces as written too: a reader splitting at the wrong characters would change them.
  ASSERT_EQ(num_faces(m), 2u);
  const Polygons expected = {{0, 1, 4, 3}, {1, 2, 5, 4}};
  for(std::size_t face = 0; face < 2; ++face) {
    std::vector<std::size_t> corners;
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(Mesh::Face_index(face)), m))
      corners.push_back(static_cast<std::size_t>(v));
    std::rotate(corners.begin(), std::find(corners.begin(), corners.end(), expected[face][0]), corners.end());
    EXPECT_EQ(corners, expected[face]) << "face " << face;
  }
}

std::string with_crlf(const std::string& text)
{
  std::string crlf;
  for(char c : text) crlf += (c == '\n') ? std::string("\r\n") : std::string(1, c);
  return crlf;
}

TEST(Read_mesh, obj_ending_in_a_nul_byte_line_reads_with_one_warning)
{
  // As in a public OBJ that MeshLab and Blender open: a last line holding one NUL byte.
  const std::string text = obj_text(grid());
  expect_grid_and_one_ignored_warning("nul_line.obj", text + std::string(1, '\0'), "1 trailing NUL byte");
  expect_grid_and_one_ignored_warning("nul_line_newline.obj", text + std::string("\0\n", 2), "1 trailing NUL byte");
  expect_grid_and_one_ignored_warning("nuls.obj", text + std::string("\0\0\n\0", 4), "3 trailing NUL bytes");
  // On the last record's own line.
  expect_grid_and_one_ignored_warning("nuls_on_last_line.obj", text.substr(0, text.size() - 1) + std::string("\0\0", 2),
                                      "2 trailing NUL bytes");
}

TEST(Read_mesh, obj_trailing_blank_lines_read_with_one_warning)
{
  const std::string text = obj_text(grid());
  expect_grid_and_one_ignored_warning("blank_lines.obj", text + "\n \n\n", "3 trailing blank lines");
  expect_grid_and_one_ignored_warning("blank_line.obj", text + "\n", "1 trailing blank line");
  // Blank lines before a last comment (as in files that end "# End of File") are not trailing.
  Mesh m;
  const qd::Input_report r = qd::read_quad_mesh(write_file("blank_then_comment.obj", text + "\n\n# End of File\n"), m);
  EXPECT_TRUE(r.issues.empty()) << dump(r);
  expect_grid(m);
}

TEST(Read_mesh, obj_crlf_line_ends_read_with_one_warning)
{
  const std::string text = obj_text(grid()); // a comment, 6 vertices, 2 faces: 9 lines
  ASSERT_EQ(std::count(text.begin(), text.end(), '\n'), 9);
  expect_grid_and_one_ignored_warning("crlf.obj", with_crlf(text), "9 carriage returns (CRLF line ends)");
}

TEST(Read_mesh, obj_tabs_as_separators_read_with_one_warning)
{
  // CGAL's reader skips from one face index to the next space: without the cleaning, a face
  // separated by tabs would keep its first vertex only.
  std::string text = obj_text(grid());
  std::replace(text.begin(), text.end(), ' ', '\t');
  text.replace(text.find("f\t1\t2"), std::strlen("f\t1\t2"), "f\t1/1\t2/1"); // with texture indices too
  const std::size_t tabs = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\t'));
  expect_grid_and_one_ignored_warning("tabs.obj", text, std::to_string(tabs) + " tabs (read as spaces)");
}

TEST(Read_mesh, each_ignored_obj_statement_reads_with_one_warning)
{
  const std::vector<std::string> statements = {
    "o grid", "g group", "s 1", "usemtl red", "mtllib a.mtl", "vt 0.5 0.5 0", "vn 0 0 1", "vp 0.5", "l 1 2 5",
    "cstype bspline", "deg 3", "bmat u 1 0", "step 1", "curv 0 1 1 2", "curv2 1 2", "surf 0 1 0 1 1 2 4 5",
    "parm u 0 1", "trim 0 1 1", "hole 0 1 1", "scrv 0 1 1", "sp 1", "end", "con 1 0 1 1 2 0 1 1", "mg 1 0.5",
    "bevel off", "c_interp on", "d_interp on", "lod 10", "maplib a.map", "usemap map", "shadow_obj s.obj",
    "trace_obj t.obj", "ctech cparm 1", "stech cparm 1 1", "p 1"};
  const std::string text = obj_text(grid());
  const std::size_t faces_begin = text.find("f ");
  for(const std::string& statement : statements) {
    const std::string keyword = statement.substr(0, statement.find(' '));
    SCOPED_TRACE(keyword);
    // Among the records, where it could disturb them.
    const std::string with = text.substr(0, faces_begin) + statement + "\n" + text.substr(faces_begin);
    expect_grid_and_one_ignored_warning("statement_" + keyword + ".obj", with, "1 '" + keyword + "'");
  }
}

TEST(Read_mesh, obj_mixing_what_is_ignored_reads_with_one_warning)
{
  const std::string text =
    "mtllib grid.mtl\no grid\n"
    "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n"
    "vt 0 0\nvt 1 0 0\nvt 1 1\nvn 0 0 1\nusemtl red\ns off\nl 1 2 3\n"
    "f\t1/1/1 2/2/1 5/3/1 4/1/1\nusemtl blue\nf 2//1 3//1 6//1 5//1\n\n";
  expect_grid_and_one_ignored_warning("mixed.obj", with_crlf(text) + std::string("\0", 1),
                                      "1 'mtllib', 1 'o', 3 'vt', 1 'vn', 2 'usemtl', 1 's', 1 'l', 1 trailing NUL byte, "
                                      "1 trailing blank line, 19 carriage returns (CRLF line ends), 1 tab (read as a space)");
}

TEST(Read_mesh, structural_errors_stay_errors_next_to_ignored_content)
{
  // CRLF, tabs and a NUL line, so that line numbers must survive the cleaning.
  const std::string head = "vt 0 0 0\r\nv 0 0 0\r\nv 1 0 0\r\nusemtl a\r\nl 1 2\r\n";
  const std::string tail = std::string("\r\n\0", 3);
  Mesh m = grid_mesh();
  std::string f = write_file("ignored_and_missing.obj", head + "v 1 1 0\r\nv 0 1 0\r\nf\t1 2 3 9\r\n" + tail);
  qd::Input_report r = qd::read_quad_mesh(f, m);
  ASSERT_NE(r.first_error(), nullptr) << dump(r);
  EXPECT_EQ(r.first_error()->message,
            f + ":8: face 0 references vertex 8 (written 9 in the file), but there are only 4 vertices");
  EXPECT_EQ(num_vertices(m), 0u);
  // An index one past the last vertex, which CGAL's reader lets through.
  f = write_file("ignored_and_one_past.obj", head + "v 1 1 0\r\nv 0 1 0\r\nf 1 2 3 5\r\n" + tail);
  r = qd::read_quad_mesh(f, m);
  EXPECT_TRUE(has_issue(r, Kind::missing_vertex, true, f + ":8: face 0 references vertex 4 (written 5 in the file)"));
  EXPECT_EQ(num_vertices(m), 0u);
  f = write_file("ignored_and_two_coordinates.obj", head + "v 1 1\r\nv 0 1 0\r\nf 1 2 3 4\r\n" + tail);
  r = qd::read_quad_mesh(f, m);
  ASSERT_NE(r.first_error(), nullptr) << dump(r);
  EXPECT_EQ(r.first_error()->message, f + ":6: vertex 2 has 2 coordinates, expected 3");
  EXPECT_EQ(num_vertices(m), 0u);
  // A NUL byte between records is no trailing junk.
  std::string nul_line = obj_text(grid());
  nul_line.insert(nul_line.find("f "), std::string("\0\n", 2));
  f = write_file("nul_between_records.obj", nul_line);
  r = qd::read_quad_mesh(f, m);
  ASSERT_NE(r.first_error(), nullptr) << dump(r);
  EXPECT_EQ(r.first_error()->message, f + ":8: unsupported OBJ statement '\\0'");
}

TEST(Read_mesh, off_and_ascii_ply_ending_in_nul_bytes_read_with_one_warning)
{
  for(const Format& format : formats) {
    if(std::string(format.extension) == "obj") continue;
    SCOPED_TRACE(format.extension);
    const std::string text = format.text(grid());
    expect_grid_and_one_ignored_warning(std::string("nuls.") + format.extension, text + std::string("\0\n\0", 3),
                                        "2 trailing NUL bytes");
    // Blank lines, CRLF and tabs CGAL reads in these formats without help, and its OFF writer
    // ends a file on a blank line: not worth a warning.
    std::string tabs = with_crlf(text) + "\r\n\n";
    std::replace(tabs.begin(), tabs.end(), ' ', '\t');
    Mesh m;
    const qd::Input_report r = qd::read_quad_mesh(write_file(std::string("crlf_tabs.") + format.extension, tabs), m);
    EXPECT_TRUE(r.issues.empty()) << dump(r);
    expect_grid(m);
  }
}

// Whether a message holds a byte below 0x20 or DEL, printed raw.
bool has_raw_control_character(const qd::Input_report& r)
{
  for(const qd::Input_issue& i : r.issues)
    for(char c : i.message)
      if(static_cast<unsigned char>(c) < 0x20 || c == '\x7f') return true;
  return false;
}

TEST(Read_mesh, messages_show_control_characters_escaped)
{
  struct Case
  {
    std::string file, text, message; // message: after "FILE" (and the line)
  };
  std::string off = off_text(grid());
  off.replace(off.rfind("4\n"), 2, std::string("4\x01\n"));
  std::string ply = ply_text(grid());
  ply.replace(ply.find("element vertex 6"), std::strlen("element vertex 6"), "element vertex 6\x07");
  std::string binary = binary_ply({{{0, 0, 0}}}, Polygons{});
  binary.replace(binary.find("property float x"), std::strlen("property float x"), "property fl\x7f" "oat\x1b x");
  const std::vector<Case> cases = {
    {"escape.obj", obj_text(grid()) + "\x1b[31m red\n", ":10: unsupported OBJ statement '\\x1b[31m'"},
    {"escape_header.off", "\x1b" + off_text(grid()), ":1: not an OFF file: expected an OFF header, found '\\x1bOFF'"},
    {"escape_index.off", off, ":10: face 1 has a vertex index '4\\x01' that is not an integer"},
    {"escape_count.ply", ply, ":3: bad element count '6\\x07'"},
    {"escape_type.ply", binary, ": the property 'x' of 'vertex' has the unknown type 'fl\\x7foat\\x1b'"}};
  for(const Case& c : cases) {
    SCOPED_TRACE(c.file);
    Mesh m;
    const std::string f = write_file(c.file, c.text);
    const qd::Input_report r = qd::read_quad_mesh(f, m);
    ASSERT_NE(r.first_error(), nullptr) << dump(r);
    EXPECT_EQ(r.first_error()->message, f + c.message);
    EXPECT_FALSE(has_raw_control_character(r)) << dump(r);
  }
}

// Faces of the sizes asked for, each on vertices of its own (no topological error to come first).
Text_soup polygons_of_sizes(const std::vector<std::size_t>& sizes)
{
  Text_soup s;
  for(std::size_t n : sizes) {
    std::vector<long long> face;
    const std::size_t first = s.vertices.size();
    for(std::size_t k = 0; k < n; ++k) {
      const double a = 6.283185307179586 * double(k) / double(n);
      s.vertices.push_back(std::to_string(std::cos(a) + 3.0 * double(first)) + " " + std::to_string(std::sin(a)) + " 0");
      face.push_back(static_cast<long long>(first + k));
    }
    s.faces.push_back(face);
  }
  return s;
}

TEST(Read_mesh, triangle_and_mixed_meshes_are_told_what_they_are)
{
  const std::string needed = "; the input must be a quad mesh, e.g. from a field-aligned quad remesher";
  // Each quad of the grid cut along a diagonal.
  const Text_soup triangles{grid_vertices, {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}}};
  std::vector<std::size_t> sizes(30, 3); // past the 20 listed issues: the counts stay exact
  sizes.insert(sizes.begin() + 1, {4, 5, 4, 4, 6});
  const Text_soup pentagon = polygons_of_sizes({5});
  const std::vector<std::pair<Text_soup, std::string> > cases = {
    {triangles, "a triangle mesh: 4 triangles, no quads (face 0 has 3 vertices, expected 4)"},
    {bad_cases()[0].soup, "a mixed mesh: 1 triangle, 1 quad (face 1 has 3 vertices, expected 4)"},
    {polygons_of_sizes(sizes), "a mixed mesh: 30 triangles, 3 quads, 2 polygons of more sides "
                               "(face 0 has 3 vertices, expected 4)"},
    {polygons_of_sizes({4, 4, 5}), "a mixed mesh: 2 quads, 1 polygon of more sides (face 2 has 5 vertices, expected 4)"},
    {pentagon, "a polygon mesh: 1 polygon of more sides, no quads (face 0 has 5 vertices, expected 4)"}};
  std::size_t n = 0;
  for(const auto& c : cases) {
    for(const Format& format : formats) {
      SCOPED_TRACE(c.second + " in " + format.extension);
      Mesh m;
      const std::string f = write_file("kinds_" + std::to_string(n) + "." + format.extension, format.text(c.first));
      const qd::Input_report r = qd::read_quad_mesh(f, m);
      ASSERT_NE(r.first_error(), nullptr) << dump(r);
      EXPECT_EQ(r.first_error()->kind, Kind::non_quad_face);
      EXPECT_EQ(r.first_error()->message, f + ": " + c.second + needed);
      EXPECT_EQ(num_faces(m), 0u);
    }
    ++n;
  }
}

TEST(Read_mesh, shared_triangle_meshes_are_told_what_they_are)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  // F as listed in data/SOURCES.md.
  const std::map<std::string, std::size_t> faces = {
    {"fandisk_tri.off", 12946}, {"kitten_tri.obj", 18550}, {"spot_tri.obj", 5856}};
  for(const auto& entry : faces) {
    SCOPED_TRACE(entry.first);
    const std::string f = (std::filesystem::path(dir).parent_path() / "tri" / entry.first).string();
    Mesh m;
    const qd::Input_report r = qd::read_quad_mesh(f, m);
    ASSERT_NE(r.first_error(), nullptr) << dump(r);
    EXPECT_EQ(r.first_error()->message, f + ": a triangle mesh: " + std::to_string(entry.second) +
                                          " triangles, no quads (face 0 has 3 vertices, expected 4); the input must be "
                                          "a quad mesh, e.g. from a field-aligned quad remesher");
  }
}

TEST(Read_mesh, shared_obj_files_name_what_they_ignore)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  // Counted with grep.
  const std::map<std::string, std::string> ignored = {
    {"holes3_quad.obj", "933 'vn'"}, {"joint_quad.obj", "1 'mtllib', 37 'usemtl'"}, {"bunny_quad.obj", ""}};
  for(const auto& entry : ignored) {
    SCOPED_TRACE(entry.first);
    const std::string f = (std::filesystem::path(dir) / entry.first).string();
    Mesh m;
    const qd::Input_report r = qd::read_quad_mesh(f, m);
    if(entry.second.empty())
      EXPECT_TRUE(r.issues.empty()) << dump(r);
    else
      expect_only(r, Kind::ignored_file_content, false, qd::Input_issue::no_element, f + ": ignored: " + entry.second);
  }
}

TEST(Read_mesh, several_components_read_fine)
{
  for(const Format& f : formats) {
    SCOPED_TRACE(f.extension);
    Mesh m;
    const qd::Input_report r = qd::read_quad_mesh(write_file(std::string("two.") + f.extension, f.text(two_components())), m);
    EXPECT_TRUE(r.issues.empty()) << dump(r);
    EXPECT_EQ(num_vertices(m), 8u);
    EXPECT_EQ(num_faces(m), 2u);
  }
}

TEST(Read_mesh, warnings_keep_the_mesh)
{
  struct Warning_case
  {
    std::string name;
    Text_soup soup;
    Kind kind;
    std::string fragment;
    std::size_t vertices, faces;
  };
  Text_soup collapsed = grid();
  collapsed.vertices[4] = "1 0 0";
  Text_soup isolated = grid();
  isolated.vertices.push_back("5 5 5");
  const std::vector<Warning_case> cases = {
    {"zero_length", collapsed, Kind::zero_length_edge, "edge (1, 4) of face 0 has zero length", 6, 2},
    {"same_position", collapsed, Kind::duplicate_position, "vertices 1 and 4 are at the same position (1 0 0)", 6, 2},
    {"zero_area", Text_soup{{"0 0 0", "1 0 0", "2 0 0", "3 0 0"}, {{0, 1, 2, 3}}}, Kind::zero_area_face,
     "face 0 has zero area", 4, 1},
    {"touching", Text_soup{{"0 0 0", "1 0 0", "1 1 0", "0 1 0", "1 0 0", "2 0 0", "2 -1 0", "1 -1 0"},
                           {{0, 1, 2, 3}, {4, 7, 6, 5}}},
     Kind::duplicate_position, "vertices 1 and 4 are at the same position (1 0 0)", 8, 2},
    {"isolated", isolated, Kind::isolated_vertex, "vertex 6 is not used by any face", 7, 2}};
  for(const Warning_case& c : cases) {
    for(const Format& f : formats) {
      SCOPED_TRACE(c.name + "." + f.extension);
      Mesh m;
      const std::string file = write_file("warn_" + c.name + "." + f.extension, f.text(c.soup));
      const qd::Input_report r = qd::read_quad_mesh(file, m);
      EXPECT_FALSE(r.has_errors()) << dump(r);
      EXPECT_TRUE(has_issue(r, c.kind, false, file + ": " + c.fragment));
      EXPECT_EQ(num_vertices(m), c.vertices);
      EXPECT_EQ(num_faces(m), c.faces);
    }
  }
  // The isolated vertex is kept, in its place.
  Mesh m;
  qd::read_quad_mesh(write_file("isolated_kept.off", off_text(isolated)), m);
  ASSERT_EQ(num_vertices(m), 7u);
  EXPECT_EQ(m.point(Mesh::Vertex_index(6)), Point(5, 5, 5));
}

// ---------------------------------------------------------------------------
// The shared quad meshes

TEST(Read_mesh, every_shared_quad_mesh_reads_without_error)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  // V and F as listed in data/SOURCES.md, counted there by a separate script.
  const std::map<std::string, std::pair<std::size_t, std::size_t> > expected = {
    {"fertility_quad.off", {3351, 3357}}, {"fertility_fine_quad.obj", {13129, 13135}},
    {"holes3_quad.obj", {933, 937}},      {"rockerarm_quad.obj", {23846, 23846}},
    {"bunny_quad.obj", {10866, 10864}},   {"drillhole_quad.off", {1950, 1948}},
    {"fandisk_quad.off", {766, 764}},     {"joint_quad.obj", {5475, 5477}},
    {"sculpt_quad.obj", {4060, 4062}},    {"bolt_quad.obj", {8870, 8868}},
    {"torus_regular_quad.off", {288, 288}}};
  std::size_t read = 0;
  for(const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if(ext != ".off" && ext != ".obj") continue;
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    Mesh m;
    const qd::Input_report r = qd::read_quad_mesh(entry.path().string(), m);
    EXPECT_FALSE(r.has_errors()) << dump(r);
    // SOURCES.md: no degenerate faces, duplicate positions or unused vertices (the 'vn', 'mtllib'
    // and 'usemtl' lines of some files are one more warning).
    EXPECT_EQ(r.warning_count() - (r.has(Kind::ignored_file_content) ? 1 : 0), 0u) << dump(r);
    const auto e = expected.find(name);
    if(e != expected.end()) {
      EXPECT_EQ(num_vertices(m), e->second.first);
      EXPECT_EQ(num_faces(m), e->second.second);
    } else {
      EXPECT_GT(num_faces(m), 0u);
    }
    ++read;
  }
  EXPECT_GE(read, expected.size());
}

// ---------------------------------------------------------------------------
// The tool: `quad_domains stats FILE` exits 2 with one error line on bad input

std::string quote(const std::string& s) { return "'" + s + "'"; }

void expect_tool_error(const std::string& file, const std::string& fragment, const std::string& command = "stats ",
                       const std::string& options = "")
{
  const quad_domains_test::Tool_result t = quad_domains_test::run_tool(command + quote(file) + options);
  EXPECT_EQ(t.exit_code, 2) << "stderr: " << t.err;
  const std::string prefix = "quad_domains: error: ";
  EXPECT_EQ(t.err.rfind(prefix, 0), 0u) << "stderr: " << t.err;
  EXPECT_EQ(std::count(t.err.begin(), t.err.end(), '\n'), 1) << "stderr: " << t.err;
  EXPECT_FALSE(t.err.empty() || t.err.back() != '\n') << "stderr: " << t.err;
  EXPECT_NE(t.err.find(fragment), std::string::npos) << "stderr: " << t.err;
}

TEST(Tool, stats_exits_2_with_one_line_for_each_error_kind)
{
  ASSERT_TRUE(std::filesystem::exists(QUAD_DOMAINS_TOOL)) << "tool not built: " << QUAD_DOMAINS_TOOL;
  for(const Bad_case& c : bad_cases()) {
    for(const Format& f : formats) {
      SCOPED_TRACE(c.name + "." + f.extension);
      expect_tool_error(write_file("tool_" + c.name + "." + f.extension, f.text(c.soup)), c.fragment);
    }
  }
}

TEST(Tool, stats_exits_2_on_unreadable_files)
{
  ASSERT_TRUE(std::filesystem::exists(QUAD_DOMAINS_TOOL)) << "tool not built: " << QUAD_DOMAINS_TOOL;
  const std::string missing = (test_dir() / "tool_no_such_file.off").string();
  expect_tool_error(missing, "cannot open");
  expect_tool_error(write_file("tool_mesh.stl", "solid x\nendsolid x\n"), "unsupported file extension '.stl'");
  expect_tool_error(write_file("tool_truncated.off", "OFF\n4000 1 0\n0 0 0\n1 0 0\n"),
                    "header declares 4000 vertices and 1 faces but the file ends after 2 vertex lines");
  Text_soup s = grid();
  s.vertices[3] = "nan 1 0";
  expect_tool_error(write_file("tool_nan_line.off", off_text(s)), ":6: vertex 3 has a non-finite coordinate 'nan'");
}

TEST(Tool, stats_exits_0_on_an_obj_ending_in_a_nul_byte_with_one_warning)
{
  ASSERT_TRUE(std::filesystem::exists(QUAD_DOMAINS_TOOL)) << "tool not built: " << QUAD_DOMAINS_TOOL;
  const std::string f = write_file("tool_nul_line.obj", obj_text(grid()) + std::string(1, '\0'));
  const quad_domains_test::Tool_result t = quad_domains_test::run_tool("stats " + quote(f));
  EXPECT_EQ(t.exit_code, 0) << "stderr: " << t.err;
  EXPECT_EQ(t.err, "quad_domains: warning: " + f + ": ignored: 1 trailing NUL byte\n");
  EXPECT_NE(t.out.find("faces"), std::string::npos) << t.out;
}

TEST(Tool, stats_exits_2_on_a_triangle_mesh_with_one_line_saying_so)
{
  ASSERT_TRUE(std::filesystem::exists(QUAD_DOMAINS_TOOL)) << "tool not built: " << QUAD_DOMAINS_TOOL;
  const Text_soup triangles{grid_vertices, {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}}};
  const std::string f = write_file("tool_triangles.off", off_text(triangles));
  expect_tool_error(f, f + ": a triangle mesh: 4 triangles, no quads (face 0 has 3 vertices, expected 4); the input "
                           "must be a quad mesh, e.g. from a field-aligned quad remesher");
  // A control character in the file stays escaped on the terminal.
  const std::string escape = write_file("tool_escape.obj", obj_text(grid()) + "\x1b[2J\n");
  expect_tool_error(escape, escape + ":10: unsupported OBJ statement '\\x1b[2J'");
}

// A failed run leaves the output folder as it was: not made when missing, its files untouched.
TEST(Tool, simplify_writes_nothing_on_bad_input)
{
  ASSERT_TRUE(std::filesystem::exists(QUAD_DOMAINS_TOOL)) << "tool not built: " << QUAD_DOMAINS_TOOL;
  const std::filesystem::path fresh = test_dir() / "simplify_fresh", kept = test_dir() / "simplify_kept";
  std::filesystem::create_directories(kept);
  write_file("simplify_kept/summary.json", "earlier run\n");
  for(const Bad_case& c : bad_cases()) {
    SCOPED_TRACE(c.name);
    const std::string file = write_file("simplify_" + c.name + ".off", off_default(c.soup));
    expect_tool_error(file, c.fragment, "simplify ", " -o " + quote(fresh.string()));
    EXPECT_FALSE(std::filesystem::exists(fresh));
    expect_tool_error(file, c.fragment, "simplify ", " -o " + quote(kept.string()) + " --report");
    std::size_t files = 0;
    for(const auto& e : std::filesystem::directory_iterator(kept)) files += e.path().filename() == "summary.json" ? 1 : 100;
    EXPECT_EQ(files, 1u);
    EXPECT_EQ(quad_domains_test::slurp(kept / "summary.json"), "earlier run\n");
  }
}

TEST(Tool, stats_exits_0_on_good_files)
{
  ASSERT_TRUE(std::filesystem::exists(QUAD_DOMAINS_TOOL)) << "tool not built: " << QUAD_DOMAINS_TOOL;
  for(const Format& f : formats) {
    SCOPED_TRACE(f.extension);
    const quad_domains_test::Tool_result t =
      quad_domains_test::run_tool("stats " + quote(write_file(std::string("tool_grid.") + f.extension, f.text(grid()))));
    EXPECT_EQ(t.exit_code, 0) << "stderr: " << t.err;
  }
  Text_soup isolated = grid();
  isolated.vertices.push_back("5 5 5"); // a warning does not fail the run
  const quad_domains_test::Tool_result t = quad_domains_test::run_tool("stats " + quote(write_file("tool_warn.off", off_text(isolated))));
  EXPECT_EQ(t.exit_code, 0) << "stderr: " << t.err;
}

} // namespace
