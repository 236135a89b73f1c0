// The side classes of the patches while the graph is simplified, before any domain exists: the
// sides of the patches (runs of separatrix or boundary edges between two corners) tied by being
// opposite in a patch or shared by two, as the domain's sizing ties them (Sec. 4.6), and how far
// apart the numbers of input edges of a class's sides are. What the simplifier's shape guard
// bounds (DESIGN.md section 4b). Counted in edges, not measured on the surface: the input layout
// is the mesh's own grid, whose tied sides have equal numbers of edges (spread 1), so the spread
// is the strain the simplification made, apart from how unevenly the input's quads are sized (a
// mesh with a few near-degenerate edges has a spread of lengths in the thousands).
#ifndef CGAL_QUAD_DOMAINS_INTERNAL_SIDE_CLASS_SPREAD_H
#define CGAL_QUAD_DOMAINS_INTERNAL_SIDE_CLASS_SPREAD_H

#include <CGAL/Quad_domains/internal/Separatrix_layout.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Quad_domains {
namespace internal {

template <class PolygonMesh>
class Side_class_spread
{
  typedef Separatrix_layout<PolygonMesh> Layout;
  typedef typename Layout::halfedge_descriptor halfedge_descriptor;
  typedef typename Layout::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;

public:
  explicit Side_class_spread(const Layout& layout)
    : layout_(layout), face_stamp_(layout.indices().face_bound(), 0), side_of_(layout.indices().halfedge_bound(), 0),
      side_stamp_(layout.indices().halfedge_bound(), 0), by_index_(layout.indices().face_bound())
  {
    for(face_descriptor f : faces(layout.mesh())) by_index_[index(f)] = f;
  }

  /// The largest spread of a side class of the current layout, the edges of its longest side
  /// over those of its shortest (1 without classes). A patch that is no disk with four corners
  /// ties nothing.
  double largest()
  {
    ++stamp_;
    edges_.clear();
    parent_.clear();
    sided_.clear();
    for(face_descriptor f : faces(layout_.mesh()))
      if(face_stamp_[index(f)] != stamp_) add_patch(f);
    for(halfedge_descriptor h : sided_) {
      const halfedge_descriptor o = opposite(h, layout_.mesh());
      // (Not across a slanted crossing's edge: the sides along it there belong to other arcs.)
      if(side_stamp_[hindex(o)] == stamp_ && layout_.second_owner(h) == Layout::none) unite(side_of_[hindex(h)], side_of_[hindex(o)]);
    }
    shortest_.assign(edges_.size(), std::numeric_limits<double>::infinity());
    longest_.assign(edges_.size(), 0);
    for(std::size_t s = 0; s < edges_.size(); ++s) {
      const std::size_t c = find(s);
      shortest_[c] = (std::min)(shortest_[c], edges_[s]);
      longest_[c] = (std::max)(longest_[c], edges_[s]);
    }
    double spread = 1;
    for(std::size_t c = 0; c < edges_.size(); ++c)
      if(longest_[c] > 0) spread = (std::max)(spread, longest_[c] / shortest_[c]);
    return spread;
  }

private:
  std::size_t index(face_descriptor f) const { return layout_.indices()(f); }
  std::size_t hindex(halfedge_descriptor h) const { return layout_.indices()(h); }
  bool wall(halfedge_descriptor h) const { return layout_.edge_owner(h) != Layout::none || is_border_edge(h, layout_.mesh()); }
  // A node of the graph: where a patch with one face there has a corner. A separatrix turning at a
  // regular vertex (next to an S step) leaves one face on its convex side and three on its concave
  // side, turns that cancel along one side of each patch.
  bool is_node(vertex_descriptor v) const
  {
    return layout_.is_singular(v) || layout_.passage_count(v) == 2 || is_border(v, layout_.mesh());
  }

  // Gathers the faces of the patch of `seed` (reached without crossing a separatrix or the
  // boundary), walks its border once from a corner and, if it is one loop with four corners,
  // makes its four sides and ties the opposite ones.
  void add_patch(face_descriptor seed)
  {
    const PolygonMesh& mesh = layout_.mesh();
    patch_.assign(1, index(seed));
    walls_.clear();
    face_stamp_[index(seed)] = stamp_;
    for(std::size_t i = 0; i < patch_.size(); ++i)
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(by_index_[patch_[i]], mesh), mesh)) {
        if(wall(h)) {
          walls_.push_back(h);
          continue;
        }
        const std::size_t g = index(face(opposite(h, mesh), mesh));
        if(face_stamp_[g] == stamp_) continue;
        face_stamp_[g] = stamp_;
        patch_.push_back(g);
      }
    auto next_wall = [&](halfedge_descriptor h, int& faces_at_vertex) {
      halfedge_descriptor g = next(h, mesh);
      for(faces_at_vertex = 1; !wall(g); ++faces_at_vertex) g = next(opposite(g, mesh), mesh);
      return g;
    };
    auto corner_after = [&](halfedge_descriptor h) {
      int faces_at_vertex = 0;
      next_wall(h, faces_at_vertex);
      return faces_at_vertex == 1 && is_node(target(h, mesh));
    };
    const auto start = std::find_if(walls_.begin(), walls_.end(), corner_after);
    if(start == walls_.end()) return;
    // The border from the corner at the end of *start: each side ends at a corner.
    run_.clear();
    std::array<std::size_t, 4> ends; // in run_, past each side
    std::size_t corners = 0;
    halfedge_descriptor h = *start;
    do {
      int faces_at_vertex = 0;
      h = next_wall(h, faces_at_vertex);
      run_.push_back(h);
      if(corner_after(h)) {
        if(corners == 4) return; // more than four corners
        ends[corners++] = run_.size();
      }
    } while(h != *start && run_.size() <= walls_.size());
    if(h != *start || run_.size() != walls_.size() || corners != 4) return; // several loops, or not four corners
    std::array<std::size_t, 4> sides;
    for(std::size_t k = 0; k < 4; ++k) sides[k] = make_side(k == 0 ? 0 : ends[k - 1], ends[k]);
    unite(sides[0], sides[2]);
    unite(sides[1], sides[3]);
  }

  // The side of the border halfedges run_[first, last).
  std::size_t make_side(std::size_t first, std::size_t last)
  {
    const std::size_t s = edges_.size();
    for(std::size_t i = first; i < last; ++i) {
      const halfedge_descriptor h = run_[i];
      side_of_[hindex(h)] = std::uint32_t(s);
      side_stamp_[hindex(h)] = stamp_;
      sided_.push_back(h);
    }
    edges_.push_back(double(last - first));
    parent_.push_back(s);
    return s;
  }

  std::size_t find(std::size_t s)
  {
    while(parent_[s] != s) s = parent_[s] = parent_[parent_[s]];
    return s;
  }
  void unite(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

  const Layout& layout_;
  std::vector<std::uint32_t> face_stamp_; // per face, the evaluation that reached it last
  std::vector<std::uint32_t> side_of_;    // per border halfedge, its side
  std::vector<std::uint32_t> side_stamp_; // per halfedge, the evaluation that gave it a side
  std::uint32_t stamp_ = 0;
  std::vector<face_descriptor> by_index_;
  std::vector<std::size_t> patch_;
  std::vector<halfedge_descriptor> walls_, run_, sided_;
  std::vector<double> edges_;     // per side, its number of edges
  std::vector<std::size_t> parent_; // union-find of the sides into classes
  std::vector<double> shortest_, longest_;
};

} // namespace internal
} // namespace Quad_domains
} // namespace CGAL

#endif
