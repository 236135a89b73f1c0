// Feature snapping (Sec. 4.5): each crease edge of M is matched to the side of a rectangle of
// the domain that runs near it and along it, and the smoothing pulls its two vertices onto that
// side's straight line. The pull is a penalty added to the conformal energy, so the smoothing's
// energy still only decreases; it is scaled like that energy (area of the vertex's triangles
// times a squared relative length), so that it wins over the distortion it costs.
#ifndef CGAL_QUAD_DOMAINS_INTERNAL_CREASE_SNAPS_H
#define CGAL_QUAD_DOMAINS_INTERNAL_CREASE_SNAPS_H

#include <CGAL/Quad_domains/Interpolation_domain.h>
#include <CGAL/Quad_domains/Quad_domain.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Quad_domains {
namespace internal {

class Crease_snaps
{
public:
  struct Crease_edge
  {
    std::size_t a, b; // vertex indices
  };
  // Per vertex: a third of the area of its triangles, and the mean length of its edges in the
  // domain and on the surface (the penalty's scale).
  struct Vertex_scale
  {
    double area = 0, length = 0, length3 = 0;
  };

  // How much a unit of relative distance to the line costs, against the conformal energy's 1 per
  // unit of area where the map is conformal.
  static constexpr double stiffness = 100;

  explicit Crease_snaps(const Interpolation_domains& domains) : domains_(domains) {}

  // Matches each crease edge to the side nearest along it, among those within `reach` (in
  // units of the domain) of both its vertices and less than 45 degrees from it; an edge already
  // on a side gets that one.
  void assign(const std::vector<Crease_edge>& creases, const std::vector<Domain_point>& points,
              const std::vector<Vertex_scale>& scale, double reach)
  {
    slot_.assign(points.size(), none);
    snaps_.clear();
    matched_edges_ = 0;
    struct Choice
    {
      Domain_side side;
      double score;
    };
    std::vector<std::vector<Choice>> choices(points.size());
    for(const Crease_edge& c : creases) {
      if(points[c.a].rectangle == Quad_domain::none || points[c.b].rectangle == Quad_domain::none) continue;
      const std::vector<Domain_point> ea = domains_.equivalents(points[c.a]), eb = domains_.equivalents(points[c.b]);
      bool found = false;
      Choice best{Domain_side(), (std::numeric_limits<double>::max)()};
      for(const std::vector<Domain_point>* list : {&ea, &eb})
        for(const Domain_point& q : *list)
          for(unsigned k = 0; k < 4; ++k) {
            const Domain_side s = canonical({q.rectangle, k});
            std::array<double, 2> ta{{0, 0}}, tb{{0, 0}};
            if(!coordinates(s, ea, ta) || !coordinates(s, eb, tb)) continue;
            const double da = segment_distance(s, ta), db = segment_distance(s, tb);
            const double score = (std::max)(da, db);
            if(score > reach || std::abs(ta[1] - tb[1]) > std::abs(ta[0] - tb[0]) || score >= best.score) continue;
            best = {s, score};
            found = true;
          }
      if(!found) continue;
      ++matched_edges_;
      choices[c.a].push_back(best);
      choices[c.b].push_back(best);
    }
    const Quad_domain& d = domains_.quad_domain();
    for(std::size_t v = 0; v < points.size(); ++v) {
      std::vector<Choice>& list = choices[v];
      if(list.empty() || !(scale[v].length > 0) || !(scale[v].length3 > 0)) continue;
      std::sort(list.begin(), list.end(), [](const Choice& x, const Choice& y) { return x.score < y.score; });
      Snap snap;
      for(const Choice& x : list) {
        if(snap.count == 2) break;
        if(snap.count == 1) {
          // A second side only at a corner of the first: a crease turning there.
          if(x.side == snap.sides[0] || !share_a_node(d, x.side, snap.sides[0])) continue;
        }
        snap.sides[snap.count++] = x.side;
      }
      snap.weight = stiffness * scale[v].area / (scale[v].length * scale[v].length);
      snap.solve_weight = stiffness * scale[v].area / (scale[v].length3 * scale[v].length3);
      slot_[v] = snaps_.size();
      snaps_.push_back(snap);
    }
  }

  bool empty() const { return snaps_.empty(); }
  bool has(std::size_t v) const { return v < slot_.size() && slot_[v] != none; }
  std::size_t number_of_vertices() const { return snaps_.size(); }
  std::size_t number_of_edges() const { return matched_edges_; }
  const std::array<Domain_side, 2>& sides(std::size_t v) const { return snaps_[slot_[v]].sides; }
  std::size_t number_of_sides(std::size_t v) const { return snaps_[slot_[v]].count; }
  // The coefficient of the squared distance in the Dirichlet energy of the linear solve, whose
  // scale is the chart's: the penalty's weight times the squared stretch, 3D to chart.
  double solve_weight(std::size_t v) const { return snaps_[slot_[v]].solve_weight; }

  // The penalty of vertex `v` at point `p`: its weight times the squared distances to its
  // sides. 0 for a vertex without crease to snap.
  double penalty(std::size_t v, const Domain_point& p) const
  {
    const std::array<double, 2> x = distances(v, p);
    const double weight = has(v) ? snaps_[slot_[v]].weight : 0.0;
    return weight * (x[0] * x[0] + x[1] * x[1]);
  }

  // The largest distance of vertex `v` at `p` to one of its sides.
  double residual(std::size_t v, const Domain_point& p) const
  {
    const std::array<double, 2> x = distances(v, p);
    return (std::max)(x[0], x[1]);
  }

  // The line of side `s` in the chart, when it is straight, parallel to an axis and the chart
  // rigid (not a power map): coordinate `j` equals `value` on it.
  bool axis_line(const Interpolation_domain& chart, Domain_side s, unsigned& j, double& value) const
  {
    if(chart.metric({{1, 1}}) != 1.0) return false;
    const Quad_domain& d = domains_.quad_domain();
    for(const Domain_side t : {s, d.is_glued(s) ? d.glued(s) : s})
      for(std::size_t i = 0; i < chart.number_of_pieces(); ++i) {
        if(chart.piece(i).rectangle != t.rectangle) continue;
        const std::array<double, 2> p = d.corner_point(t.rectangle, t.side), q = d.corner_point(t.rectangle, t.side + 1);
        const auto a = chart.to_chart(i, p[0], p[1]), b = chart.to_chart(i, q[0], q[1]);
        const double eps = 1e-9 * (1 + std::abs(a[0]) + std::abs(a[1]) + std::abs(b[0]) + std::abs(b[1]));
        for(j = 0; j < 2; ++j)
          if(std::abs(a[j] - b[j]) <= eps) {
            value = a[j];
            return true;
          }
        return false;
      }
    return false;
  }

private:
  static constexpr std::size_t none = std::size_t(-1);
  struct Snap
  {
    std::array<Domain_side, 2> sides{};
    unsigned count = 0;
    double weight = 0, solve_weight = 0;
  };

  // The distances of vertex `v` at `p` to its sides (0 for sides it does not have).
  std::array<double, 2> distances(std::size_t v, const Domain_point& p) const
  {
    std::array<double, 2> x{{0, 0}};
    if(!has(v)) return x;
    const Snap& s = snaps_[slot_[v]];
    const std::vector<Domain_point> same = domains_.equivalents(p);
    for(unsigned i = 0; i < s.count; ++i) x[i] = distance(s.sides[i], same);
    return x;
  }

  Domain_side canonical(Domain_side s) const
  {
    const Domain_side g = domains_.quad_domain().glued(s);
    if(g == Quad_domain::unglued) return s;
    return (g.rectangle < s.rectangle || (g.rectangle == s.rectangle && g.side < s.side)) ? g : s;
  }

  static bool share_a_node(const Quad_domain& d, Domain_side a, Domain_side b)
  {
    const auto& ra = d.rectangle(a.rectangle).corners;
    const auto& rb = d.rectangle(b.rectangle).corners;
    for(unsigned i = 0; i < 2; ++i)
      for(unsigned j = 0; j < 2; ++j)
        if(ra[(a.side + i) % 4] == rb[(b.side + j) % 4]) return true;
    return false;
  }

  double side_length(Domain_side s) const
  {
    return double(domains_.quad_domain().rectangle(s.rectangle).size[s.side % 2]);
  }

  // Along side `s` of its rectangle and into it, from the side's first corner: (t, d) of the
  // point (u, v) of that rectangle.
  std::array<double, 2> local(Domain_side s, double u, double v) const
  {
    const auto& size = domains_.quad_domain().rectangle(s.rectangle).size;
    const double w = double(size[0]), h = double(size[1]);
    switch(s.side % 4) {
    case 0: return {u, v};
    case 1: return {v, w - u};
    case 2: return {w - u, h - v};
    default: return {h - v, u};
    }
  }

  // The coordinates along side `s` and across it (positive into its rectangle) of the point
  // given by its equivalents `same`, read in the rectangle of `s` or the one glued there; the
  // nearest reading to the side when there are several.
  bool coordinates(Domain_side s, const std::vector<Domain_point>& same, std::array<double, 2>& out) const
  {
    const Domain_side g = domains_.quad_domain().glued(s);
    const double length = side_length(s);
    bool found = false;
    for(const Domain_point& q : same) {
      std::array<double, 2> x{{0, 0}};
      if(q.rectangle == s.rectangle) {
        x = local(s, q.u, q.v);
        if(!found || std::abs(x[1]) < std::abs(out[1])) out = x, found = true;
      }
      if(g != Quad_domain::unglued && q.rectangle == g.rectangle) {
        const std::array<double, 2> y = local(g, q.u, q.v);
        x = {length - y[0], -y[1]};
        if(!found || std::abs(x[1]) < std::abs(out[1])) out = x, found = true;
      }
    }
    return found;
  }

  double segment_distance(Domain_side s, const std::array<double, 2>& x) const
  {
    const double length = side_length(s);
    const double over = x[0] < 0 ? -x[0] : x[0] > length ? x[0] - length : 0.0;
    return std::hypot(x[1], over);
  }

  // The distance to side `s` of the point given by its equivalents; away from the two
  // rectangles of the side, the larger half-perimeter of theirs (no reading there is farther).
  double distance(Domain_side s, const std::vector<Domain_point>& same) const
  {
    std::array<double, 2> x{{0, 0}};
    if(coordinates(s, same, x)) return segment_distance(s, x);
    const Quad_domain& d = domains_.quad_domain();
    const auto& a = d.rectangle(s.rectangle).size;
    const auto& b = d.rectangle(d.is_glued(s) ? d.glued(s).rectangle : s.rectangle).size;
    return double((std::max)(a[0] + a[1], b[0] + b[1]));
  }

  const Interpolation_domains& domains_;
  std::vector<std::size_t> slot_;
  std::vector<Snap> snaps_;
  std::size_t matched_edges_ = 0;
};

} // namespace internal
} // namespace Quad_domains
} // namespace CGAL

#endif
