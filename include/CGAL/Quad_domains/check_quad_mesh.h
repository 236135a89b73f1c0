// Checks that an input is a quad mesh the pipeline can work on, and reports
// every problem with the index of the face, vertex or edge at fault.
#ifndef CGAL_QUAD_DOMAINS_CHECK_QUAD_MESH_H
#define CGAL_QUAD_DOMAINS_CHECK_QUAD_MESH_H

#include <CGAL/Quad_domains/internal/Mesh_indices.h>

#include <CGAL/basic.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Surface_mesh/Surface_mesh_fwd.h>

#include <boost/functional/hash.hpp>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_domains {

/// What is wrong with an input. The first group are errors (the pipeline
/// cannot run), the second warnings (it runs, but the result may suffer).
enum class Input_issue_kind
{
  // errors
  unreadable_file,          // missing file, unknown format, syntax the reader rejects
  empty_mesh,               // no faces
  missing_vertex,           // a face index >= number of vertices
  non_quad_face,            // a face without exactly 4 vertices
  repeated_vertex,          // a face lists one vertex twice
  non_finite_coordinate,    // nan or inf in a vertex position
  non_manifold_edge,        // an edge in more than 2 faces
  inconsistent_orientation, // two faces run an edge in the same direction
  non_manifold_vertex,      // the faces around a vertex form more than one fan
  duplicate_face,           // a face on the same vertices as an earlier face
  coordinate_out_of_range,  // a coordinate beyond 1e50 in magnitude, or a box diagonal below 1e-50
  // warnings
  zero_length_edge,
  zero_area_face,
  duplicate_position,       // two vertices at one position
  ignored_file_content,     // what a reader skipped (OBJ statements without geometry, trailing NUL bytes, ...)
  isolated_vertex           // a vertex no face uses (keep it last: Input_report counts kinds up to it)
};

/// The name of the enumerator, e.g. "non_quad_face".
inline const char* to_string(Input_issue_kind k)
{
  switch(k) {
  case Input_issue_kind::unreadable_file:          return "unreadable_file";
  case Input_issue_kind::empty_mesh:               return "empty_mesh";
  case Input_issue_kind::missing_vertex:           return "missing_vertex";
  case Input_issue_kind::non_quad_face:            return "non_quad_face";
  case Input_issue_kind::repeated_vertex:          return "repeated_vertex";
  case Input_issue_kind::non_finite_coordinate:    return "non_finite_coordinate";
  case Input_issue_kind::non_manifold_edge:        return "non_manifold_edge";
  case Input_issue_kind::inconsistent_orientation: return "inconsistent_orientation";
  case Input_issue_kind::non_manifold_vertex:      return "non_manifold_vertex";
  case Input_issue_kind::duplicate_face:           return "duplicate_face";
  case Input_issue_kind::coordinate_out_of_range:  return "coordinate_out_of_range";
  case Input_issue_kind::zero_length_edge:         return "zero_length_edge";
  case Input_issue_kind::zero_area_face:           return "zero_area_face";
  case Input_issue_kind::duplicate_position:       return "duplicate_position";
  case Input_issue_kind::ignored_file_content:     return "ignored_file_content";
  case Input_issue_kind::isolated_vertex:          return "isolated_vertex";
  }
  return "unknown_issue";
}

/// One problem found in an input.
struct Input_issue
{
  /// `element` of issues that name no single element (a file that cannot be
  /// opened, "the mesh has no faces", what a reader ignored, the "... and N more" summary lines).
  static constexpr std::size_t no_element = static_cast<std::size_t>(-1);

  Input_issue_kind kind; ///< what is wrong
  bool is_error;         ///< an error (the pipeline cannot run) rather than a warning
  /// 0-based index of the element the message names: the face for face kinds
  /// (`missing_vertex`, `non_quad_face`, `repeated_vertex`, `duplicate_face` (the later of the
  /// two), `zero_area_face`),
  /// the vertex for vertex kinds (`non_finite_coordinate`, `coordinate_out_of_range` (`no_element`
  /// for a box diagonal too small), `non_manifold_vertex`, `isolated_vertex`, and the first of the
  /// two for `duplicate_position`),
  /// the smaller vertex of the edge for edge kinds (`non_manifold_edge`,
  /// `inconsistent_orientation`, `zero_length_edge`).
  std::size_t element;
  std::string message; ///< a sentence naming the element, e.g. "face 3 has zero area"
};

/// All problems found in an input, errors and warnings, in the order found.
/// At most `max_issues_per_kind` issues of each kind are listed, followed by one
/// line "... and N more <kind> issues", so that a huge broken file stays cheap.
struct Input_report
{
  /// How many issues of one kind are listed before they are folded into a summary line.
  static constexpr std::size_t max_issues_per_kind = 20;

  std::vector<Input_issue> issues; ///< in the order found, with a summary line per kind past the cap

  /// Whether any error was found.
  bool has_errors() const { return first_error() != nullptr; }

  /// Number of errors found, counting those folded into a summary line.
  std::size_t error_count() const { return count_if_error(true); }
  /// Number of warnings found, counting those folded into a summary line.
  std::size_t warning_count() const { return count_if_error(false); }

  /// The first error listed, or `nullptr` if there is none.
  const Input_issue* first_error() const
  {
    for(const Input_issue& i : issues)
      if(i.is_error)
        return &i;
    return nullptr;
  }

  /// Whether an issue of kind `k` was found.
  bool has(Input_issue_kind k) const
  {
    for(const Input_issue& i : issues)
      if(i.kind == k)
        return true;
    return false;
  }

  /// Records an error of kind `k` about `element` (or `Input_issue::no_element`).
  void add_error(Input_issue_kind k, std::size_t element, std::string message)
  {
    add(k, true, element, std::move(message));
  }

  /// Records a warning of kind `k` about `element` (or `Input_issue::no_element`).
  void add_warning(Input_issue_kind k, std::size_t element, std::string message)
  {
    add(k, false, element, std::move(message));
  }

private:
  // isolated_vertex is the last enumerator of Input_issue_kind.
  static constexpr std::size_t number_of_kinds = static_cast<std::size_t>(Input_issue_kind::isolated_vertex) + 1;
  static constexpr std::size_t no_summary = static_cast<std::size_t>(-1);

  static std::size_t slot(Input_issue_kind k) { return static_cast<std::size_t>(k); }

  void add(Input_issue_kind k, bool is_error, std::size_t element, std::string message)
  {
    const std::size_t s = slot(k);
    if(m_listed[s] < max_issues_per_kind) {
      ++m_listed[s];
      issues.push_back(Input_issue{k, is_error, element, std::move(message)});
      return;
    }
    // Past the cap: keep one summary line per kind up to date instead.
    ++m_folded[s];
    const std::string text = "... and " + std::to_string(m_folded[s]) + " more " + to_string(k) + " issues";
    if(m_summary[s] < issues.size() && issues[m_summary[s]].kind == k &&
       issues[m_summary[s]].element == Input_issue::no_element) {
      issues[m_summary[s]].message = text;
    } else {
      m_summary[s] = issues.size();
      issues.push_back(Input_issue{k, is_error, Input_issue::no_element, text});
    }
  }

  std::size_t count_if_error(bool want_error) const
  {
    std::size_t n = 0;
    for(std::size_t i = 0; i < issues.size(); ++i) {
      if(issues[i].is_error != want_error)
        continue;
      const std::size_t s = slot(issues[i].kind);
      n += (s < number_of_kinds && m_summary[s] == i) ? m_folded[s] : 1;
    }
    return n;
  }

  std::array<std::size_t, number_of_kinds> m_listed{};
  std::array<std::size_t, number_of_kinds> m_folded{};
  std::array<std::size_t, number_of_kinds> m_summary = no_summaries(); // index in `issues`

  static std::array<std::size_t, number_of_kinds> no_summaries()
  {
    std::array<std::size_t, number_of_kinds> a;
    a.fill(no_summary);
    return a;
  }
};

/// Thrown by callers that prefer exceptions to reports; `what()` is the
/// message of the first error.
class Bad_input : public std::runtime_error
{
public:
  /// Wraps `report`, which should hold an error (otherwise `what()` is "bad input").
  explicit Bad_input(Input_report report)
    : std::runtime_error(what_of(report)), m_report(std::move(report))
  {}

  /// The report the exception was thrown with.
  const Input_report& report() const noexcept { return m_report; }

private:
  static std::string what_of(const Input_report& r)
  {
    const Input_issue* e = r.first_error();
    return e != nullptr ? e->message : std::string("bad input");
  }

  Input_report m_report;
};

namespace internal {

// A polygon soup flattened to plain arrays: face f lists
// corners[offsets[f]] .. corners[offsets[f+1]-1]. Both public checks fill one
// of these so that the checks themselves exist only once.
struct Flat_soup
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::size_t> offsets{0};
  std::vector<std::size_t> corners;

  std::size_t number_of_faces() const { return offsets.size() - 1; }
};

// Shortest text that reads back to the same double; "nan" and "inf" included.
inline std::string format_number(double v)
{
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

inline std::string format_point(const std::array<double, 3>& p)
{
  return "(" + format_number(p[0]) + " " + format_number(p[1]) + " " + format_number(p[2]) + ")";
}

inline std::string there_are(std::size_t n)
{
  if(n == 0) return "there are no vertices";
  if(n == 1) return "there is only 1 vertex";
  return "there are only " + std::to_string(n) + " vertices";
}

inline std::string edge_name(std::size_t a, std::size_t b)
{
  return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")";
}

class Union_find
{
public:
  explicit Union_find(std::size_t n) : m_parent(n)
  {
    for(std::size_t i = 0; i < n; ++i) m_parent[i] = i;
  }

  std::size_t find(std::size_t i)
  {
    while(m_parent[i] != i) {
      m_parent[i] = m_parent[m_parent[i]];
      i = m_parent[i];
    }
    return i;
  }

  // true when a and b were in different sets
  bool unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if(a == b) return false;
    m_parent[b] = a;
    return true;
  }

private:
  std::vector<std::size_t> m_parent;
};

// Adds the issues of `soup` to `report` (which may hold what reading the file found).
inline Input_report check_flat_soup(const Flat_soup& soup, Input_report report = Input_report())
{
  typedef Input_issue_kind Kind;
  const std::size_t npos = static_cast<std::size_t>(-1);
  const std::size_t nv = soup.points.size();
  const std::size_t nf = soup.number_of_faces();
  const std::vector<std::size_t>& corners = soup.corners;
  const std::vector<std::size_t>& offsets = soup.offsets;

  if(nf == 0)
    report.add_error(Kind::empty_mesh, Input_issue::no_element, "the mesh has no faces");

  // Face by face: indices, size, repeats. A face that fails any of these is
  // left out of the topological checks, which need valid, distinct indices.
  std::vector<char> usable(nf, 0);
  std::vector<char> used(nv, 0);
  std::vector<std::size_t> stamp, multiplicity; // only for faces too long to compare pairwise
  auto report_repeat = [&](std::size_t f, std::size_t v, std::size_t m) {
    report.add_error(Kind::repeated_vertex, f,
                     "face " + std::to_string(f) + " lists vertex " + std::to_string(v) +
                     (m == 2 ? std::string(" twice") : " " + std::to_string(m) + " times"));
  };
  for(std::size_t f = 0; f < nf; ++f) {
    const std::size_t b = offsets[f], e = offsets[f + 1], n = e - b;
    bool ok = (n >= 3);
    for(std::size_t k = b; k < e; ++k) {
      const std::size_t v = corners[k];
      if(v < nv) {
        used[v] = 1;
        continue;
      }
      report.add_error(Kind::missing_vertex, f,
                       "face " + std::to_string(f) + " references vertex " + std::to_string(v) + ", but " +
                       there_are(nv));
      ok = false;
    }
    if(n != 4)
      report.add_error(Kind::non_quad_face, f,
                       "face " + std::to_string(f) + " has " + std::to_string(n) +
                       (n == 1 ? " vertex" : " vertices") + ", expected 4");
    // Repeats, each vertex once per face, in the order of first appearance.
    if(n <= 32) {
      for(std::size_t k = b; k < e; ++k) {
        const std::size_t v = corners[k];
        const std::size_t* c = corners.data();
        if(v >= nv || std::find(c + b, c + k, v) != c + k) continue;
        const std::size_t m = 1 + static_cast<std::size_t>(std::count(c + k + 1, c + e, v));
        if(m > 1) { report_repeat(f, v, m); ok = false; }
      }
    } else {
      if(stamp.empty()) { stamp.assign(nv, npos); multiplicity.assign(nv, 0); }
      for(std::size_t k = b; k < e; ++k) {
        const std::size_t v = corners[k];
        if(v >= nv) continue;
        if(stamp[v] != f) { stamp[v] = f; multiplicity[v] = 1; }
        else ++multiplicity[v];
      }
      for(std::size_t k = b; k < e; ++k) {
        const std::size_t v = corners[k];
        if(v >= nv || multiplicity[v] < 2) continue;
        report_repeat(f, v, multiplicity[v]);
        multiplicity[v] = 0;
        ok = false;
      }
    }
    usable[f] = ok ? 1 : 0;
  }

  // Faces on the same vertex set as an earlier face, whatever their order: left out of the
  // topological checks, so that a doubled face is one error rather than a non-manifold edge.
  {
    std::vector<std::pair<std::vector<std::size_t>, std::size_t>> keys;
    for(std::size_t f = 0; f < nf; ++f) {
      if(!usable[f]) continue;
      std::vector<std::size_t> key(corners.begin() + std::ptrdiff_t(offsets[f]), corners.begin() + std::ptrdiff_t(offsets[f + 1]));
      std::sort(key.begin(), key.end());
      keys.emplace_back(std::move(key), f);
    }
    std::sort(keys.begin(), keys.end());
    for(std::size_t i = 1; i < keys.size(); ++i) {
      if(keys[i].first != keys[i - 1].first) continue;
      std::size_t j = i - 1; // the first face of the run
      while(j > 0 && keys[j - 1].first == keys[i].first) --j;
      usable[keys[i].second] = 0;
      report.add_error(Kind::duplicate_face, keys[i].second,
                       "face " + std::to_string(keys[i].second) + " has the same vertices as face " +
                         std::to_string(keys[j].second));
    }
  }

  std::vector<char> finite(nv, 1);
  for(std::size_t v = 0; v < nv; ++v) {
    const std::array<double, 3>& p = soup.points[v];
    if(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) continue;
    finite[v] = 0;
    report.add_error(Kind::non_finite_coordinate, v,
                     "vertex " + std::to_string(v) + " has a non-finite coordinate " + format_point(p));
  }
  // Within 1e50 (and a box diagonal above 1e-50, below), the squared lengths and areas that the
  // checks and the pipeline compute stay in the range of a double.
  const double coordinate_limit = 1e50;
  for(std::size_t v = 0; v < nv; ++v) {
    const std::array<double, 3>& p = soup.points[v];
    if(!finite[v] || (std::abs(p[0]) <= coordinate_limit && std::abs(p[1]) <= coordinate_limit &&
                      std::abs(p[2]) <= coordinate_limit))
      continue;
    finite[v] = 0; // out of the geometric checks too
    report.add_error(Kind::coordinate_out_of_range, v,
                     "vertex " + std::to_string(v) + " has a coordinate beyond 1e50 in magnitude " + format_point(p));
  }

  // Edges: half-edges bucketed by their smaller vertex (a counting sort), so
  // that the uses of an edge meet in one short bucket; no hashing needed.
  struct Half_edge
  {
    std::size_t hi, corner, face; // corner: where the half-edge starts
  };
  std::vector<std::size_t> bucket(nv + 1, 0);
  std::vector<std::size_t> fans(nv, 0); // corners per vertex, minus fan merges below
  for(std::size_t f = 0; f < nf; ++f) {
    if(!usable[f]) continue;
    const std::size_t b = offsets[f], e = offsets[f + 1];
    for(std::size_t k = b; k < e; ++k) {
      const std::size_t from = corners[k], to = corners[k + 1 == e ? b : k + 1];
      ++bucket[(std::min)(from, to) + 1];
      ++fans[from];
    }
  }
  for(std::size_t v = 0; v < nv; ++v) bucket[v + 1] += bucket[v];
  std::vector<Half_edge> half_edges(bucket[nv]);
  {
    std::vector<std::size_t> fill(bucket.begin(), bucket.end() - 1);
    for(std::size_t f = 0; f < nf; ++f) {
      if(!usable[f]) continue;
      const std::size_t b = offsets[f], e = offsets[f + 1];
      for(std::size_t k = b; k < e; ++k) {
        const std::size_t from = corners[k], to = corners[k + 1 == e ? b : k + 1];
        half_edges[fill[(std::min)(from, to)]++] = Half_edge{(std::max)(from, to), k, f};
      }
    }
  }

  // The corner of face `f` at vertex `v`, given the corner `k` where an edge of
  // `f` that contains `v` starts.
  auto corner_at = [&](std::size_t f, std::size_t k, std::size_t v) {
    if(corners[k] == v) return k;
    return k + 1 == offsets[f + 1] ? offsets[f] : k + 1;
  };

  struct Edge
  {
    std::size_t a, b, face; // a < b; face: the first face using it
  };
  std::vector<Edge> edges;
  edges.reserve(half_edges.size() / 2 + 1);
  Union_find fan_of_corner(corners.size());
  std::vector<char> on_non_manifold_edge(nv, 0);
  auto by_hi_then_corner = [](const Half_edge& x, const Half_edge& y) {
    return x.hi < y.hi || (x.hi == y.hi && x.corner < y.corner);
  };
  for(std::size_t a = 0; a < nv; ++a) {
    if(bucket[a] == bucket[a + 1]) continue; // no half-edge (and maybe none at all: no pointer to offset)
    Half_edge* const first = half_edges.data() + bucket[a];
    Half_edge* const last = half_edges.data() + bucket[a + 1];
    // Buckets are as long as the vertex valence: insertion sort, unless a
    // vertex is the centre of a huge fan. Sorting on the corner too keeps the
    // faces of an edge in file order.
    if(last - first <= 32) {
      for(Half_edge* i = first + 1; i < last; ++i)
        for(Half_edge* j = i; j > first && by_hi_then_corner(*j, *(j - 1)); --j) std::swap(*j, *(j - 1));
    } else {
      std::sort(first, last, by_hi_then_corner);
    }
    for(Half_edge* g = first; g < last;) {
      Half_edge* g_end = g + 1;
      while(g_end < last && g_end->hi == g->hi) ++g_end;
      const std::size_t b = g->hi, uses = static_cast<std::size_t>(g_end - g);
      edges.push_back(Edge{a, b, g->face});
      if(uses > 2) {
        on_non_manifold_edge[a] = on_non_manifold_edge[b] = 1;
        std::string list;
        for(std::size_t u = 0; u < uses && u <= 10; ++u)
          list += (u == 0 ? "" : ", ") + (u < 10 ? std::to_string(g[u].face) : std::string("..."));
        report.add_error(Kind::non_manifold_edge, a,
                         edge_name(a, b) + " is shared by " + std::to_string(uses) + " faces (" + list + ")");
      } else if(uses == 2) {
        const std::size_t from = corners[g[0].corner];
        if(from == corners[g[1].corner])
          report.add_error(Kind::inconsistent_orientation, a,
                           "faces " + std::to_string(g[0].face) + " and " + std::to_string(g[1].face) +
                           " are inconsistently oriented: both run " + edge_name(a, b) + " from " +
                           std::to_string(from) + " to " + std::to_string(from == a ? b : a));
        // Either way the two faces are neighbours in the fans of both end vertices.
        for(std::size_t v : {a, b})
          if(fan_of_corner.unite(corner_at(g[0].face, g[0].corner, v), corner_at(g[1].face, g[1].corner, v)))
            --fans[v];
      }
      g = g_end;
    }
  }

  for(std::size_t v = 0; v < nv; ++v) {
    // A non-manifold edge is already reported; its end vertices have no fans to count.
    if(fans[v] <= 1 || on_non_manifold_edge[v]) continue;
    report.add_error(Kind::non_manifold_vertex, v,
                     "vertex " + std::to_string(v) + " is non-manifold: its faces form " +
                     std::to_string(fans[v]) + " separate fans");
  }

  // Geometry. Tolerances are relative to the bounding box so that the unit of
  // the file does not matter: an edge is of zero length when it is shorter than
  // 1e-12 times the box diagonal, a face of zero area when its area is below
  // 1e-12 times the squared diagonal. Non-finite points are left out.
  std::array<double, 3> lo{{0, 0, 0}}, hi{{0, 0, 0}};
  bool any_point = false;
  for(std::size_t v = 0; v < nv; ++v) {
    if(!finite[v]) continue;
    const std::array<double, 3>& p = soup.points[v];
    for(std::size_t c = 0; c < 3; ++c) {
      if(!any_point || p[c] < lo[c]) lo[c] = p[c];
      if(!any_point || p[c] > hi[c]) hi[c] = p[c];
    }
    any_point = true;
  }
  const double diag2 = (hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                       (hi[2] - lo[2]) * (hi[2] - lo[2]);
  {
    // The diagonal scaled by the largest extent: its square underflows long before it does.
    const double extent = (std::max)({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    const double diagonal = extent > 0 ? extent * std::hypot((hi[0] - lo[0]) / extent, (hi[1] - lo[1]) / extent,
                                                             (hi[2] - lo[2]) / extent)
                                       : 0.0;
    if(extent > 0 && diagonal < 1e-50)
      report.add_error(Kind::coordinate_out_of_range, Input_issue::no_element,
                       "the bounding box diagonal " + format_number(diagonal) + " is below 1e-50");
  }
  const double length2_tolerance = 1e-24 * diag2; // (1e-12 * diagonal)^2
  const double area_tolerance = 1e-12 * diag2;

  for(const Edge& edge : edges) {
    if(!finite[edge.a] || !finite[edge.b]) continue;
    const std::array<double, 3>& p = soup.points[edge.a];
    const std::array<double, 3>& q = soup.points[edge.b];
    const double l2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
    if(l2 <= length2_tolerance)
      report.add_warning(Kind::zero_length_edge, edge.a,
                         edge_name(edge.a, edge.b) + " of face " + std::to_string(edge.face) + " has zero length");
  }

  for(std::size_t f = 0; f < nf; ++f) {
    const std::size_t b = offsets[f];
    if(!usable[f] || offsets[f + 1] - b != 4) continue;
    const std::size_t i0 = corners[b], i1 = corners[b + 1], i2 = corners[b + 2], i3 = corners[b + 3];
    if(!finite[i0] || !finite[i1] || !finite[i2] || !finite[i3]) continue;
    // Half the norm of the cross product of the diagonals: the vector area of
    // the quad, exact for planar quads and the usual measure for skew ones.
    const std::array<double, 3>& p0 = soup.points[i0];
    const std::array<double, 3>& p1 = soup.points[i1];
    const std::array<double, 3>& p2 = soup.points[i2];
    const std::array<double, 3>& p3 = soup.points[i3];
    const double d[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
    const double g[3] = {p3[0] - p1[0], p3[1] - p1[1], p3[2] - p1[2]};
    const double c[3] = {d[1] * g[2] - d[2] * g[1], d[2] * g[0] - d[0] * g[2], d[0] * g[1] - d[1] * g[0]};
    const double area = 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    if(area <= area_tolerance)
      report.add_warning(Kind::zero_area_face, f, "face " + std::to_string(f) + " has zero area");
  }

  // Duplicate positions, exact: an open-addressing hash table of the finite
  // points, each compared with the earlier vertices that hash alike.
  {
    std::size_t size = 16;
    while(size < 2 * nv) size *= 2;
    std::vector<std::size_t> table(size, npos);
    auto bits = [](double x) {
      if(x == 0) x = 0; // -0 and +0 are one position
      std::uint64_t u;
      std::memcpy(&u, &x, sizeof u);
      return u;
    };
    for(std::size_t v = 0; v < nv; ++v) {
      if(!finite[v]) continue;
      const std::array<double, 3>& p = soup.points[v];
      // splitmix64-style mixing of the three coordinates
      std::uint64_t h = bits(p[0]) * 0x9E3779B97F4A7C15ull;
      h = (h ^ (h >> 29) ^ bits(p[1])) * 0xBF58476D1CE4E5B9ull;
      h = (h ^ (h >> 31) ^ bits(p[2])) * 0x94D049BB133111EBull;
      h ^= h >> 32;
      for(std::size_t slot = static_cast<std::size_t>(h) & (size - 1);; slot = (slot + 1) & (size - 1)) {
        const std::size_t w = table[slot];
        if(w == npos) { table[slot] = v; break; }
        if(soup.points[w] == p) {
          report.add_warning(Kind::duplicate_position, w,
                             "vertices " + std::to_string(w) + " and " + std::to_string(v) +
                             " are at the same position " + format_point(p));
          break;
        }
      }
    }
  }

  // Without faces every vertex is isolated; "no faces" already says it all.
  if(nf > 0)
    for(std::size_t v = 0; v < nv; ++v)
      if(!used[v])
        report.add_warning(Kind::isolated_vertex, v, "vertex " + std::to_string(v) + " is not used by any face");

  return report;
}

// Numbers the vertices of a mesh by their position in vertices(mesh).
template <class PolygonMesh>
class Vertex_numbering
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;

public:
  explicit Vertex_numbering(const PolygonMesh& mesh)
  {
    std::size_t i = 0;
    for(vertex_descriptor v : vertices(mesh)) m_number.emplace(v, i++);
  }
  std::size_t operator()(vertex_descriptor v) const { return m_number.find(v)->second; }

private:
  std::unordered_map<vertex_descriptor, std::size_t, boost::hash<vertex_descriptor> > m_number;
};

// Surface_mesh: a table on the raw index, which also works with removed
// (garbage) vertices, where position and index differ.
template <class P>
class Vertex_numbering<CGAL::Surface_mesh<P> >
{
  typedef CGAL::Surface_mesh<P> Mesh;
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;

public:
  explicit Vertex_numbering(const Mesh& mesh)
  {
    std::size_t slots = 0;
    for(vertex_descriptor v : vertices(mesh)) slots = (std::max)(slots, static_cast<std::size_t>(v.idx()) + 1);
    m_number.assign(slots, 0);
    std::size_t i = 0;
    for(vertex_descriptor v : vertices(mesh)) m_number[v.idx()] = i++;
  }
  std::size_t operator()(vertex_descriptor v) const { return m_number[v.idx()]; }

private:
  std::vector<std::size_t> m_number;
};

template <class PointRange, class PolygonRange>
Flat_soup flat_soup(const PointRange& points, const PolygonRange& polygons)
{
  Flat_soup soup;
  soup.points.reserve(static_cast<std::size_t>(std::distance(std::begin(points), std::end(points))));
  soup.offsets.reserve(static_cast<std::size_t>(std::distance(std::begin(polygons), std::end(polygons))) + 1);
  for(const auto& p : points)
    soup.points.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
  for(const auto& polygon : polygons) {
    for(const auto& v : polygon) soup.corners.push_back(static_cast<std::size_t>(v));
    soup.offsets.push_back(soup.corners.size());
  }
  return soup;
}

} // namespace internal

/// Checks a polygon soup: `points` is a range of points with `x()`, `y()`,
/// `z()` (any CGAL `Point_3`), `polygons` a range of ranges of indices into it.
/// Faces and vertices are named by their 0-based position in these ranges.
template <class PointRange, class PolygonRange>
Input_report check_quad_polygon_soup(const PointRange& points, const PolygonRange& polygons)
{
  return internal::check_flat_soup(internal::flat_soup(points, polygons));
}

/// Checks a polygon mesh with the same checks as `check_quad_polygon_soup()`:
/// vertex `i` is the `i`-th of `vertices(mesh)`, face `j` the `j`-th of
/// `faces(mesh)` (for a `Surface_mesh` without removed elements, their index).
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of `mesh`}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::vertex_descriptor` as key type and a point with `x()`\,
///       `y()` and `z()` (any CGAL `Point_3`) as value type}
///     \cgalParamDefault{the mesh's points\, `get_const_property_map(CGAL::vertex_point\, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Input_report check_quad_mesh(const PolygonMesh& mesh,
                             const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;

  const auto vpm = internal::vertex_point_map(mesh, np);

  internal::Flat_soup soup;
  soup.points.reserve(static_cast<std::size_t>(num_vertices(mesh)));
  soup.offsets.reserve(static_cast<std::size_t>(num_faces(mesh)) + 1);
  soup.corners.reserve(4 * static_cast<std::size_t>(num_faces(mesh)));
  for(vertex_descriptor v : vertices(mesh)) {
    const auto& p = get(vpm, v);
    soup.points.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
  }
  const internal::Vertex_numbering<PolygonMesh> number(mesh);
  for(face_descriptor f : faces(mesh)) {
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, mesh), mesh))
      soup.corners.push_back(number(target(h, mesh)));
    soup.offsets.push_back(soup.corners.size());
  }
  return internal::check_flat_soup(soup);
}

} // namespace Quad_domains
} // namespace CGAL

#endif // CGAL_QUAD_DOMAINS_CHECK_QUAD_MESH_H
