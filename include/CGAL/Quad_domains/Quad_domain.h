// The abstract domain of Sec. 4.1: one rectangle per patch of the simplified graph, each side
// one arc of the graph, glued to exactly one side of one rectangle by a rotation by a multiple
// of 90 degrees plus a translation, or to none when its arc lies on the mesh's boundary;
// corners meet at the graph's nodes.
#ifndef CGAL_QUAD_DOMAINS_QUAD_DOMAIN_H
#define CGAL_QUAD_DOMAINS_QUAD_DOMAIN_H

#include <CGAL/Quad_domains/Separatrix_graph.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Quad_domains {

/// \ingroup PkgQuadDomainsRef
/// One side of a rectangle of a `Quad_domain`. Sides are numbered counter-clockwise: 0 from
/// corner (0, 0) to (w, 0), 1 from (w, 0) to (w, h), 2 from (w, h) to (0, h), 3 from (0, h) to (0, 0).
struct Domain_side
{
  std::size_t rectangle = 0; ///< index of the rectangle in the `Quad_domain`
  unsigned side = 0;         ///< 0 to 3, as above
  /// Whether both name the same side of the same rectangle.
  bool operator==(const Domain_side& o) const { return rectangle == o.rectangle && side == o.side; }
  /// Whether they name different sides.
  bool operator!=(const Domain_side& o) const { return !(*this == o); }
};

/// \ingroup PkgQuadDomainsRef
/// A point of the domain: a rectangle and coordinates `u` in [0, width], `v` in [0, height].
struct Domain_point
{
  std::size_t rectangle = 0; ///< index of the rectangle in the `Quad_domain`; `Quad_domain::none`: no point
  /// \var u
  /// the first coordinate, along side 0 (in [0, width])
  /// \var v
  /// the second coordinate, along side 1 (in [0, height])
  double u = 0, v = 0;
};

/// \ingroup PkgQuadDomainsRef
/// The abstract domain D of Sec. 4.1: rectangles glued side to side. Built from a separatrix
/// graph whose patches are all rectangles (`make_quad_domain()`); the integer sizes come later
/// (`size_quad_domain()`, Sec. 4.6).
class Quad_domain
{
public:
  /// The index of no rectangle, patch or side (e.g. `Domain_point::rectangle` of a point not placed).
  static constexpr std::size_t none = std::size_t(-1);
  /// What `Rectangle::glued` holds for a side on the mesh's boundary: no side (rectangle `none`).
  static constexpr Domain_side unglued{none, 0};

  /// A rectangle of the domain, [0, w] x [0, h] in its own (u, v) frame, standing for one patch of the graph.
  struct Rectangle
  {
    std::size_t patch = none;            ///< the patch of the graph
    std::array<std::size_t, 4> darts{};  ///< the graph's dart along each side, counter-clockwise
    std::array<std::size_t, 4> corners{}; ///< the graph node at corner k: (0,0), (w,0), (w,h), (0,h)
    /// The side that each side is glued to; `Quad_domain::unglued` for a side on the mesh's
    /// boundary (its arc has this rectangle on one side only).
    std::array<Domain_side, 4> glued{};
    std::array<std::size_t, 2> size{{0, 0}}; ///< integer width and height, 0 until sized
  };

  /// How near a side of a rectangle of this `size` a point is on it: 1e-9 of the larger size
  /// (plus 1e-9), so that it scales with the rectangle.
  static double side_tolerance(const std::array<std::size_t, 2>& size)
  {
    return 1e-9 * (1 + double((std::max)(size[0], size[1])));
  }

  /// The number of rectangles, one per patch of the graph.
  std::size_t number_of_rectangles() const { return rectangles_.size(); }
  /// Rectangle `r`, in [0, `number_of_rectangles()`).
  const Rectangle& rectangle(std::size_t r) const { return rectangles_[r]; }
  /// The rectangle of a patch of the graph.
  std::size_t rectangle_of_patch(std::size_t patch) const { return rectangle_of_patch_[patch]; }
  /// The side that lies along a dart of the graph (the rectangle on the dart's left).
  Domain_side side_of_dart(std::size_t dart) const { return side_of_dart_[dart]; }
  /// The side that side `s` is glued to (the other side of its arc); `unglued` on the boundary.
  Domain_side glued(Domain_side s) const { return rectangles_[s.rectangle].glued[s.side]; }
  /// Whether side `s` is glued to a side (its arc is not on the mesh's boundary).
  bool is_glued(Domain_side s) const { return glued(s).rectangle != none; }
  /// Whether a node is an end of a side on the boundary: its rectangles make a fan that does
  /// not close, and its valence counts them (2 where the boundary is straight).
  bool is_boundary_node(std::size_t node) const { return boundary_node_[node] != 0; }
  /// Whether some side is on the mesh's boundary (glued to none).
  bool has_boundary() const { return std::find(boundary_node_.begin(), boundary_node_.end(), 1) != boundary_node_.end(); }
  /// The number of nodes of the graph (node indices are those of the graph).
  std::size_t number_of_nodes() const { return node_valence_.size(); }
  /// How many rectangle corners meet at a node of the graph.
  std::size_t node_valence(std::size_t node) const { return node_valence_[node]; }

  /// Sides that must have equal lengths, opposite sides of a rectangle and glued sides, form
  /// classes (Sec. 4.6); one size per class.
  std::size_t number_of_side_classes() const { return number_of_classes_; }
  /// The side class of side `s`, in [0, `number_of_side_classes()`).
  std::size_t side_class(Domain_side s) const { return side_class_[4 * s.rectangle + s.side]; }

  /// Sets the sizes from one integer (at least 1) per side class.
  void set_sizes(const std::vector<std::size_t>& per_class)
  {
    CGAL_precondition(per_class.size() == number_of_classes_);
    for(std::size_t r = 0; r < rectangles_.size(); ++r)
      for(unsigned k = 0; k < 2; ++k) {
        CGAL_precondition(per_class[side_class({r, k})] >= 1);
        rectangles_[r].size[k] = per_class[side_class({r, k})];
      }
  }

  /// Corner `k` of rectangle `r` in its own coordinates.
  std::array<double, 2> corner_point(std::size_t r, unsigned k) const
  {
    const double w = double(rectangles_[r].size[0]), h = double(rectangles_[r].size[1]);
    switch(k % 4) {
    case 0: return {0, 0};
    case 1: return {w, 0};
    case 2: return {w, h};
    default: return {0, h};
    }
  }

  /// The gluing across side `s` (Sec. 4.1): maps coordinates of rectangle `s.rectangle` to
  /// those of the rectangle glued there, so that the shared side lines up (the rectangle itself
  /// lands outside the other one, across the side). A rotation by `quarter_turns(s)` quarter
  /// turns plus a translation.
  /// \pre `is_glued(s)`
  std::array<double, 2> across(Domain_side s, double u, double v) const
  {
    CGAL_precondition(is_glued(s));
    const Domain_side g = glued(s);
    const std::array<double, 2> from = corner_point(s.rectangle, s.side), to = corner_point(g.rectangle, g.side + 1);
    const std::array<double, 2> d = rotate(quarter_turns(s), u - from[0], v - from[1]);
    return {to[0] + d[0], to[1] + d[1]};
  }

  /// Side `s` runs along direction `s.side` (quarter turns from +u); the glued side runs the
  /// other way along the shared arc.
  unsigned quarter_turns(Domain_side s) const { return (glued(s).side + 6 - s.side) % 4; }

  /// The point `p` brought into the rectangle where it lies: while it is beyond a side of its
  /// rectangle, it is carried across the side it is farthest beyond (four times at most, so a
  /// point far beyond a corner of valence other than 4 lands near it, maybe still outside). A
  /// point beyond an unglued side stays there, outside its rectangle: nothing is across.
  Domain_point settled(Domain_point p) const
  {
    for(int steps = 0; steps < 4; ++steps) {
      const double w = double(rectangles_[p.rectangle].size[0]), h = double(rectangles_[p.rectangle].size[1]);
      const std::array<double, 4> beyond{{-p.v, p.u - w, p.v - h, -p.u}};
      const unsigned side = unsigned(std::max_element(beyond.begin(), beyond.end()) - beyond.begin());
      if(!(beyond[side] > 0) || !is_glued({p.rectangle, side})) break;
      const std::array<double, 2> q = across({p.rectangle, side}, p.u, p.v);
      p = Domain_point{glued({p.rectangle, side}).rectangle, q[0], q[1]};
    }
    return p;
  }

  /// The vector (x, y) turned counter-clockwise by `quarter_turns` times 90 degrees.
  static std::array<double, 2> rotate(unsigned quarter_turns, double x, double y)
  {
    switch(quarter_turns % 4) {
    case 0: return {x, y};
    case 1: return {-y, x};
    case 2: return {-x, -y};
    default: return {y, -x};
    }
  }

private:
  template <class PolygonMesh>
  friend Quad_domain make_quad_domain(const Separatrix_graph<PolygonMesh>& graph);

  std::vector<Rectangle> rectangles_;
  std::vector<std::size_t> rectangle_of_patch_;
  std::vector<Domain_side> side_of_dart_;
  std::vector<std::size_t> node_valence_;
  std::vector<char> boundary_node_;
  std::vector<std::size_t> side_class_; // per 4 * rectangle + side
  std::size_t number_of_classes_ = 0;
};

/// \ingroup PkgQuadDomainsRef
/// The domain of a separatrix graph whose patches are all rectangles (Sec. 4.1); a side whose arc
/// lies on the mesh's boundary is `Quad_domain::unglued`. Throws `std::invalid_argument` naming a
/// patch that is not one, or when the graph has slanted crossings (not taken yet).
template <class PolygonMesh>
Quad_domain make_quad_domain(const Separatrix_graph<PolygonMesh>& graph)
{
  Quad_domain d;
  const std::size_t none = Quad_domain::none;
  // The parametrization maps every arc along its mesh edges, and a slanted crossing's edge
  // would run along two perpendicular sides at once.
  if(graph.number_of_slanted_crossings() > 0)
    throw std::invalid_argument("the separatrix graph has " + std::to_string(graph.number_of_slanted_crossings()) +
                                " slanted crossings (R1'), which the domain of rectangles does not take yet");
  d.rectangle_of_patch_.assign(graph.number_of_patches(), none);
  d.side_of_dart_.assign(graph.number_of_darts(), Domain_side{none, 0});
  for(std::size_t p = 0; p < graph.number_of_patches(); ++p) {
    const auto& patch = graph.patch(p);
    if(!patch.is_rectangle() || patch.boundary.front().size() != 4) {
      std::ostringstream m;
      m << "patch " << p << " of the separatrix graph is not a rectangle (" << patch.corners << " corners, "
        << patch.boundary.size() << " boundary loops, " << patch.singular_inside << " singular vertices inside)";
      throw std::invalid_argument(m.str());
    }
    // Side 0 along the patch's smallest dart, so that the domain depends on the graph alone.
    const std::vector<std::size_t>& loop = patch.boundary.front();
    const std::size_t first = std::size_t(std::min_element(loop.begin(), loop.end()) - loop.begin());
    Quad_domain::Rectangle r;
    r.patch = p;
    for(unsigned k = 0; k < 4; ++k) {
      r.darts[k] = loop[(first + k) % 4];
      r.corners[k] = graph.dart_origin(r.darts[k]);
      d.side_of_dart_[r.darts[k]] = Domain_side{d.rectangles_.size(), k};
    }
    d.rectangle_of_patch_[p] = d.rectangles_.size();
    d.rectangles_.push_back(r);
  }
  for(Quad_domain::Rectangle& r : d.rectangles_)
    for(unsigned k = 0; k < 4; ++k) {
      // No rectangle across: the arc is on the boundary (side_of_dart_ of such a dart is unglued).
      r.glued[k] = d.side_of_dart_[Separatrix_graph<PolygonMesh>::opposite_dart(r.darts[k])];
    }
  d.node_valence_.assign(graph.number_of_nodes(), 0);
  d.boundary_node_.assign(graph.number_of_nodes(), 0);
  for(const Quad_domain::Rectangle& r : d.rectangles_)
    for(unsigned k = 0; k < 4; ++k) {
      ++d.node_valence_[r.corners[k]];
      if(r.glued[k].rectangle == none) d.boundary_node_[r.corners[k]] = d.boundary_node_[r.corners[(k + 1) % 4]] = 1;
    }

  // Side classes: union-find over the 4 sides of every rectangle.
  std::vector<std::size_t> parent(4 * d.rectangles_.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&parent](std::size_t x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto join = [&](std::size_t a, std::size_t b) { parent[find(a)] = find(b); };
  for(std::size_t r = 0; r < d.rectangles_.size(); ++r)
    for(unsigned k = 0; k < 4; ++k) {
      if(k < 2) join(4 * r + k, 4 * r + k + 2);
      const Domain_side g = d.rectangles_[r].glued[k];
      if(g.rectangle != none) join(4 * r + k, 4 * g.rectangle + g.side); // unglued: through the opposite side only
    }
  std::vector<std::size_t> class_of_root(parent.size(), none);
  d.side_class_.resize(parent.size());
  for(std::size_t i = 0; i < parent.size(); ++i) {
    std::size_t& c = class_of_root[find(i)];
    if(c == none) c = d.number_of_classes_++;
    d.side_class_[i] = c;
  }
  return d;
}

} // namespace Quad_domains
} // namespace CGAL

#endif
