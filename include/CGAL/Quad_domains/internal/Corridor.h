// The corridor of an open port (Sec. 3.5), walked over the rotation system of the graph as it
// stands in the middle of a cycle: the left wall starts at t1'' (t1 the port next to t
// counter-clockwise, t1' the other end of its arc, t1'' the port next to t1' counter-clockwise)
// and at each node skips one port and takes the next; the right wall is the same clockwise.
// A wall goes straight through crossings, so it follows a separatrix to its end, then turns at
// the singular node there. Those nodes, through the port pointing back along the corridor, are
// the paper's continuation targets. The path search takes the separatrix a continuation
// deletes among those of the walls (of this port's corridor and of the other open port's):
// it then finds every move to the paper's targets, with the energy the unrestricted search
// finds, and most of the moves R1-R4 allow beyond them (test_corridors.cpp measures both).
#ifndef CGAL_QUAD_DOMAINS_INTERNAL_CORRIDOR_H
#define CGAL_QUAD_DOMAINS_INTERNAL_CORRIDOR_H

#include <CGAL/Quad_domains/internal/Separatrix_layout.h>

#include <vector>

namespace CGAL {
namespace Quad_domains {
namespace internal {

template <class PolygonMesh>
class Corridor
{
  typedef Separatrix_layout<PolygonMesh> Layout;
  typedef typename Layout::Id Id;
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  static constexpr Id none = Layout::none;

public:
  explicit Corridor(const Layout& layout) : layout_(&layout), mesh_(&layout.mesh()) {}

  /// Walks both walls of the corridor of open port `t`, and of `other_open` unless null.
  /// Returns false when the rotation system does not make a corridor (an open port next to a
  /// wall's start, a wall reaching the boundary): then no separatrix can be ruled out.
  bool walk(halfedge_descriptor t, halfedge_descriptor other_open)
  {
    walls_.clear();
    targets_.clear();
    if(++stamp_ == 0) { // wrapped around: the marks must be cleared for real
      marks_.assign(marks_.size(), Mark());
      stamp_ = 1;
    }
    marks_.resize(layout_->number_of_separatrices());
    return walk_wall(t, +1) && walk_wall(t, -1) &&
           (other_open == halfedge_descriptor() || (walk_wall(other_open, +1) && walk_wall(other_open, -1)));
  }

  /// The separatrices on the walls, and those of the arcs t1 and t-1 at the corridors' starts.
  const std::vector<Id>& wall_separatrices() const { return walls_; }
  bool on_wall(Id s) const { return s < marks_.size() && marks_[s].stamp == stamp_; }
  /// The paper's continuation targets: at each singular node on a wall, the port pointing back
  /// along the corridor (a port of a wall separatrix, so the path search reaches it).
  const std::vector<halfedge_descriptor>& target_ports() const { return targets_; }

private:
  struct Mark
  {
    unsigned stamp = 0;
    unsigned char directions = 0; // bit 1: walked from its first port on, bit 2: from its last
  };

  // The outgoing halfedge next to `h` around its source, counter-clockwise (+1) or clockwise (-1).
  halfedge_descriptor rotate(halfedge_descriptor h, int turn) const
  {
    return turn > 0 ? opposite(prev(h, *mesh_), *mesh_) : next(opposite(h, *mesh_), *mesh_);
  }

  void mark(Id s)
  {
    if(marks_[s].stamp != stamp_) {
      marks_[s] = Mark{stamp_, 0};
      walls_.push_back(s);
    }
  }

  // Along separatrix `s` from its port `h`: the halfedge that reaches the first crossing, or
  // its far port.
  halfedge_descriptor first_arc_end(Id s, halfedge_descriptor h) const
  {
    const auto& chain = layout_->separatrix(s).halfedges;
    const bool forward = chain.front() == h;
    for(std::size_t i = 0; i < chain.size(); ++i) {
      const halfedge_descriptor g = forward ? chain[i] : opposite(chain[chain.size() - 1 - i], *mesh_);
      if(i + 1 == chain.size() || layout_->passage_count(target(g, *mesh_)) == 2) return g;
    }
    return h;
  }

  bool walk_wall(halfedge_descriptor t, int turn)
  {
    const halfedge_descriptor t1 = rotate(t, turn);
    const Id s1 = layout_->port_owner(t1);
    if(s1 == none) return false;
    mark(s1);
    // The arc of t1 ends at the first crossing along its separatrix, or at its far port.
    halfedge_descriptor in = first_arc_end(s1, t1);
    halfedge_descriptor g = rotate(opposite(in, *mesh_), turn); // t1''
    for(std::size_t steps = 0; steps <= 2 * layout_->number_of_separatrices(); ++steps) {
      const Id s = layout_->edge_owner(g);
      if(s == none) return false;
      const unsigned char direction = g == layout_->first_port(s) || (g != layout_->last_port(s) && is_forward(s, g)) ? 1 : 2;
      mark(s);
      if(marks_[s].directions & direction) return true; // the wall closed on itself
      marks_[s].directions |= direction;
      in = direction == 1 ? layout_->separatrix(s).halfedges.back() : opposite(layout_->separatrix(s).halfedges.front(), *mesh_);
      const vertex_descriptor w = target(in, *mesh_);
      if(layout_->is_on_border(w)) return false;
      const halfedge_descriptor back = opposite(in, *mesh_);
      targets_.push_back(back);
      // Skip one port, take the next; an open port there is the other open port: its arc is
      // gone, so the wall goes on along the next port.
      g = rotate(rotate(back, turn), turn);
      if(layout_->port_owner(g) == none) g = rotate(g, turn);
      if(g == back || layout_->port_owner(g) == none) return false;
    }
    return true;
  }

  bool is_forward(Id s, halfedge_descriptor h) const
  {
    for(halfedge_descriptor c : layout_->separatrix(s).halfedges)
      if(c == h) return true;
    return false;
  }

  const Layout* layout_;
  const PolygonMesh* mesh_;
  std::vector<Mark> marks_;
  unsigned stamp_ = 0;
  std::vector<Id> walls_;
  std::vector<halfedge_descriptor> targets_;
};

} // namespace internal
} // namespace Quad_domains
} // namespace CGAL

#endif
