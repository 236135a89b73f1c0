// Interpolation domains (Sec. 4.2): a few rectangles of the domain assembled in one plane
// region (a chart), by closed-form maps with closed-form inverses, so that positions in
// different rectangles can be interpolated. A Face domain is one rectangle; an Edge domain two
// rectangles glued along a side (the second turned and moved onto the first's continuation); a
// Vertex domain the n rectangles around a corner, each quadrant opened or closed by the power
// map z -> z^(4/n) so that the n of them fill the disk around the corner.
#ifndef CGAL_QUAD_DOMAINS_INTERPOLATION_DOMAIN_H
#define CGAL_QUAD_DOMAINS_INTERPOLATION_DOMAIN_H

#include <CGAL/Quad_domains/Quad_domain.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Quad_domains {

namespace internal {

// p' = rotate(turns, p) + shift: how a point of one rectangle's frame is seen from another frame.
struct Rigid_map
{
  unsigned turns = 0;
  std::array<double, 2> shift{{0, 0}};
  std::array<double, 2> operator()(const std::array<double, 2>& p) const
  {
    const std::array<double, 2> r = Quad_domain::rotate(turns, p[0], p[1]);
    return {r[0] + shift[0], r[1] + shift[1]};
  }
  Rigid_map inverse() const
  {
    Rigid_map m;
    m.turns = (4 - turns % 4) % 4;
    const std::array<double, 2> s = Quad_domain::rotate(m.turns, shift[0], shift[1]);
    m.shift = {-s[0], -s[1]};
    return m;
  }
};

// The gluing across side `s` as a Rigid_map (into the frame of the rectangle glued there).
inline Rigid_map rigid_across(const Quad_domain& d, Domain_side s)
{
  Rigid_map m;
  m.turns = d.quarter_turns(s);
  m.shift = d.across(s, 0, 0);
  return m;
}

} // namespace internal

/// \ingroup PkgQuadDomainsRef
/// One interpolation domain E (Sec. 4.2): rectangles of a `Quad_domain` (its pieces) placed in
/// one chart by the invertible map g_E. A rectangle may be a piece more than once (a rectangle
/// glued to itself, a node at two of its corners): each piece is then one copy of it.
class Interpolation_domain
{
public:
  /// A position (x, y) in the chart.
  typedef std::array<double, 2> Chart_point;
  /// The kind of domain: Face (one rectangle), Edge (two glued along a side), Vertex (those around a node).
  enum Kind { face = 0, edge = 1, vertex = 2 };

  /// One rectangle of the domain as placed in the chart.
  struct Piece
  {
    std::size_t rectangle = 0; ///< index of the rectangle in the `Quad_domain`
    /// Face: 0. Edge: the side along the shared line. Vertex: the corner at the node.
    unsigned anchor = 0;
    /// Face and Edge: the rectangle's frame into the chart. Vertex: into the corner's own frame
    /// (x along side `anchor`, y along side `anchor - 1` towards the previous corner).
    internal::Rigid_map frame;
  };

  /// Face, Edge or Vertex.
  Kind kind() const { return kind_; }
  /// 1 for a Face domain, 2 for an Edge domain, the number of corners at the node for a Vertex domain.
  std::size_t number_of_pieces() const { return pieces_.size(); }
  /// Piece `i`, in [0, `number_of_pieces()`); those of a Vertex domain run counter-clockwise around the node.
  const Piece& piece(std::size_t i) const { return pieces_[i]; }
  /// Whether no rectangle is a piece twice: then g_E is one-to-one on whole rectangles.
  bool is_injective() const
  {
    for(std::size_t i = 0; i < pieces_.size(); ++i)
      for(std::size_t j = 0; j < i; ++j)
        if(pieces_[i].rectangle == pieces_[j].rectangle) return false;
    return true;
  }
  /// Whether rectangle `rectangle` is a piece (at least once).
  bool contains(std::size_t rectangle) const
  {
    for(const Piece& p : pieces_)
      if(p.rectangle == rectangle) return true;
    return false;
  }

  /// g_E on piece `i`: the chart position of the point (u, v) of its rectangle.
  Chart_point to_chart(std::size_t i, double u, double v) const
  {
    const Piece& p = pieces_[i];
    const Chart_point local = p.frame({u, v});
    if(kind_ != vertex) return local;
    const std::size_t n = pieces_.size();
    if(n == 4) return Quad_domain::rotate(unsigned(i), local[0], local[1]); // rigid: exact
    const double rho = std::hypot(local[0], local[1]);
    if(rho == 0) return {0, 0};
    const double pi = 3.14159265358979323846;
    const double phi = std::atan2(local[1], local[0]) * 4.0 / double(n) + 2 * pi * double(i) / double(n);
    const double radius = std::pow(rho, 4.0 / double(n));
    return {radius * std::cos(phi), radius * std::sin(phi)};
  }

  /// The inverse of g_E on piece `i`, extended beyond the rectangle (for a Vertex domain, to the
  /// angles within half a turn of the piece): the point of the rectangle's frame, maybe outside it.
  Chart_point from_chart(std::size_t i, const Chart_point& x) const
  {
    const Piece& p = pieces_[i];
    Chart_point local = x;
    const std::size_t n = pieces_.size();
    if(kind_ == vertex) {
      if(n == 4) {
        local = Quad_domain::rotate(unsigned(4 - i) % 4, x[0], x[1]);
      } else {
        const double pi = 3.14159265358979323846;
        const double radius = std::hypot(x[0], x[1]);
        if(radius == 0) {
          local = {0, 0};
        } else {
          const double centre = 2 * pi * (double(i) + 0.5) / double(n);
          const double offset = std::remainder(std::atan2(x[1], x[0]) - centre, 2 * pi); // in [-pi, pi]
          const double theta = (offset + pi / double(n)) * double(n) / 4.0;
          const double rho = std::pow(radius, double(n) / 4.0);
          local = {rho * std::cos(theta), rho * std::sin(theta)};
        }
      }
    }
    return p.frame.inverse()(local);
  }

  /// The factor by which lengths squared in the rectangles exceed those in the chart near `x`:
  /// 1 but in a Vertex domain of valence n != 4, where it is |dz/dw|^2 = (n/4)^2 |w|^(n/2 - 2)
  /// for the power map w = z^(4/n). Energies measured in the chart, weighted by it, are those
  /// of the rectangles' frames.
  double metric(const Chart_point& x) const
  {
    const std::size_t n = pieces_.size();
    if(kind_ != vertex || n == 4) return 1;
    const double radius = std::hypot(x[0], x[1]);
    if(radius == 0) return 1;
    return double(n * n) / 16.0 * std::pow(radius, double(n) / 2.0 - 2.0);
  }

  /// The angle by which the chart turns the frames of its rectangles near `x`, up to quarter
  /// turns: 0 but in a Vertex domain of valence n != 4, where the power map w = z^(4/n) turns
  /// them by arg(dw/dz) = (4/n - 1) arg z = (1 - n/4) arg w (a quarter turn more per piece, and
  /// the same up to quarter turns on every branch of arg w).
  double turn(const Chart_point& x) const
  {
    const std::size_t n = pieces_.size();
    if(kind_ != vertex || n == 4 || (x[0] == 0 && x[1] == 0)) return 0;
    return (1 - double(n) / 4) * std::atan2(x[1], x[0]);
  }

  /// The piece that the chart position `x` lies on: across the shared line for an Edge domain,
  /// by angle for a Vertex domain.
  std::size_t piece_at(const Quad_domain& d, const Chart_point& x) const
  {
    if(kind_ == face) return 0;
    if(kind_ == edge) {
      const Piece& p = pieces_[0];
      return beyond(d, p.rectangle, p.anchor, x) > 0 ? 1 : 0;
    }
    const double pi = 3.14159265358979323846;
    double phi = std::atan2(x[1], x[0]);
    if(phi < 0) phi += 2 * pi;
    const std::size_t n = pieces_.size();
    return (std::min)(n - 1, std::size_t(phi * double(n) / (2 * pi)));
  }

  /// g_E^-1: the domain point at chart position `x` (brought into the rectangle it lies in
  /// when it is beyond the pieces, see `Quad_domain::settled()`).
  Domain_point from_chart(const Quad_domain& d, const Chart_point& x) const
  {
    const std::size_t i = piece_at(d, x);
    const Chart_point p = from_chart(i, x);
    return d.settled(Domain_point{pieces_[i].rectangle, p[0], p[1]});
  }

  /// How far the point `x` of rectangle `r`'s frame is beyond its side `k` (negative: inside).
  static double beyond(const Quad_domain& d, std::size_t r, unsigned k, const Chart_point& x)
  {
    const auto& size = d.rectangle(r).size;
    switch(k % 4) {
    case 0: return -x[1];
    case 1: return x[0] - double(size[0]);
    case 2: return x[1] - double(size[1]);
    default: return -x[0];
    }
  }

  /// The Face domain of rectangle `r`.
  static Interpolation_domain face_domain(std::size_t r)
  {
    Interpolation_domain e(face);
    Piece p;
    p.rectangle = r;
    e.pieces_.push_back(p);
    return e;
  }

  /// The Edge domain of side `s` and the side glued to it, in the frame of `s.rectangle`.
  /// \pre `d.is_glued(s)`
  static Interpolation_domain edge_domain(const Quad_domain& d, Domain_side s)
  {
    CGAL_precondition(d.is_glued(s));
    Interpolation_domain e(edge);
    Piece a, b;
    a.rectangle = s.rectangle;
    a.anchor = s.side;
    const Domain_side g = d.glued(s);
    b.rectangle = g.rectangle;
    b.anchor = g.side;
    b.frame = internal::rigid_across(d, g);
    e.pieces_ = {a, b};
    return e;
  }

  /// The Vertex domain of the node at corner `k` of rectangle `r`: its rectangles
  /// counter-clockwise around the node, starting there.
  /// \pre the node is not a boundary node (its fan of rectangles closes)
  static Interpolation_domain vertex_domain(const Quad_domain& d, std::size_t r, unsigned k)
  {
    CGAL_precondition(!d.is_boundary_node(d.rectangle(r).corners[k % 4]));
    Interpolation_domain e(vertex);
    Domain_side at{r, k % 4};
    do {
      Piece p;
      p.rectangle = at.rectangle;
      p.anchor = at.side;
      // The corner's frame: its point at the origin, side `anchor` along +x.
      const std::array<double, 2> c = d.corner_point(at.rectangle, at.side);
      p.frame.turns = (4 - at.side) % 4;
      const std::array<double, 2> s = Quad_domain::rotate(p.frame.turns, c[0], c[1]);
      p.frame.shift = {-s[0], -s[1]};
      e.pieces_.push_back(p);
      // The next quadrant counter-clockwise: across the side that arrives at this corner, at
      // the corner where the glued side starts.
      at = d.glued({at.rectangle, (at.side + 3) % 4});
      CGAL_assertion(e.pieces_.size() <= 4 * d.number_of_rectangles());
    } while(!(at.rectangle == r && at.side == k % 4));
    return e;
  }

private:
  explicit Interpolation_domain(Kind k) : kind_(k) {}
  Kind kind_;
  std::vector<Piece> pieces_;
};

/// \ingroup PkgQuadDomainsRef
/// A triangle of the mesh laid in one interpolation domain: the chart positions of its corners.
struct Laid_triangle
{
  /// The value of `domain` when no interpolation domain holds the triangle.
  static constexpr std::size_t none = std::size_t(-1);
  std::size_t domain = none;                 ///< in `Interpolation_domains`; `none`: no domain holds it
  std::array<std::size_t, 3> piece{};          ///< the piece each corner is seen through
  std::array<std::array<double, 2>, 3> uv{};   ///< chart positions
  /// The signed area of the triangle in the chart: negative when it is folded (clockwise).
  double signed_area() const
  {
    return 0.5 * ((uv[1][0] - uv[0][0]) * (uv[2][1] - uv[0][1]) - (uv[1][1] - uv[0][1]) * (uv[2][0] - uv[0][0]));
  }
};

/// \ingroup PkgQuadDomainsRef
/// All the interpolation domains of a `Quad_domain`: one Face domain per rectangle, one Edge
/// domain per pair of glued sides (none across an unglued side), one Vertex domain per node
/// inside the mesh (none at a boundary node, whose fan of rectangles does not close).
class Interpolation_domains
{
public:
  /// The index of no domain (for `lay_in()`: all domains).
  static constexpr std::size_t none = std::size_t(-1);

  /// Builds all the domains of `d` with its current sizes (the frames depend on them). Keeps a
  /// reference to `d`, which must outlive this object.
  explicit Interpolation_domains(const Quad_domain& d) : domain_(&d)
  {
    const std::size_t m = d.number_of_rectangles();
    edge_of_side_.assign(4 * m, none);
    vertex_of_node_.assign(d.number_of_nodes(), none);
    of_rectangle_.resize(m);
    for(std::size_t r = 0; r < m; ++r) add(Interpolation_domain::face_domain(r));
    for(std::size_t r = 0; r < m; ++r)
      for(unsigned k = 0; k < 4; ++k) {
        if(edge_of_side_[4 * r + k] != none || !d.is_glued({r, k})) continue;
        const Domain_side g = d.glued({r, k});
        edge_of_side_[4 * r + k] = edge_of_side_[4 * g.rectangle + g.side] = domains_.size();
        add(Interpolation_domain::edge_domain(d, {r, k}));
      }
    for(std::size_t r = 0; r < m; ++r)
      for(unsigned k = 0; k < 4; ++k) {
        std::size_t& v = vertex_of_node_[d.rectangle(r).corners[k]];
        if(v != none || d.is_boundary_node(d.rectangle(r).corners[k])) continue;
        v = domains_.size();
        add(Interpolation_domain::vertex_domain(d, r, k));
      }
    simple_.assign(m, 1);
    for(const Interpolation_domain& e : domains_)
      if(!e.is_injective())
        for(std::size_t i = 0; i < e.number_of_pieces(); ++i) simple_[e.piece(i).rectangle] = 0;
  }

  /// The domain these are the interpolation domains of.
  const Quad_domain& quad_domain() const { return *domain_; }
  /// The number of domains: the Face domains, then the Edge domains, then the Vertex domains.
  std::size_t size() const { return domains_.size(); }
  /// Domain `i`, in [0, `size()`).
  const Interpolation_domain& operator[](std::size_t i) const { return domains_[i]; }
  /// The index of the Face domain of rectangle `r`: `r` itself.
  std::size_t face_domain(std::size_t r) const { return r; }
  /// The index of the Edge domain of side `s`, the same as that of the side glued to it (its chart
  /// is in the frame of whichever of the two comes first by rectangle, then side); `none` for an
  /// unglued side.
  std::size_t edge_domain(Domain_side s) const { return edge_of_side_[4 * s.rectangle + s.side]; }
  /// The index of the Vertex domain of node `node` of the graph; `none` for a node at no corner
  /// or on the boundary.
  std::size_t vertex_domain(std::size_t node) const { return vertex_of_node_[node]; }
  /// The domains that have rectangle `r` as a piece.
  const std::vector<std::size_t>& domains_of_rectangle(std::size_t r) const { return of_rectangle_[r]; }

  /// Lays the triangle whose corners are at the domain points `p` in the domain where it is the
  /// smallest and unfolded: the least spread (its perimeter, with quadrants unfolded rigidly),
  /// unfolded before folded or flat among those at most 4 times the least, the simplest kind among
  /// equals, Face before Edge before Vertex. A point on a side is also the point of
  /// the rectangle glued there, and one at a corner that of every rectangle around the node:
  /// whichever fits. Corners in no common domain (a triangle spanning rectangles with no shared
  /// corner) give `domain == none`.
  Laid_triangle lay(const std::array<Domain_point, 3>& p) const
  {
    // Most triangles: inside one rectangle that no domain holds twice, off its sides. Every
    // domain then shows them the same (rigidly), so the Face domain is the one.
    const std::size_t r = p[0].rectangle;
    if(p[1].rectangle == r && p[2].rectangle == r && simple_[r]) {
      const auto& size = domain_->rectangle(r).size;
      const double eps = Quad_domain::side_tolerance(size);
      bool inside = true;
      for(const Domain_point& q : p)
        inside = inside && q.u > eps && q.v > eps && q.u < double(size[0]) - eps && q.v < double(size[1]) - eps;
      if(inside) {
        Laid_triangle l;
        l.domain = face_domain(r);
        l.piece = {{0, 0, 0}};
        for(unsigned k = 0; k < 3; ++k) l.uv[k] = {{p[k].u, p[k].v}};
        return l;
      }
    }
    return lay_in(none, p);
  }

  /// The same, in domain `e` only (all domains if `e == none`).
  Laid_triangle lay_in(std::size_t e, const std::array<Domain_point, 3>& p) const
  {
    std::array<std::vector<Domain_point>, 3> same;
    for(unsigned k = 0; k < 3; ++k) same[k] = equivalents(p[k]);
    std::vector<Candidate> candidates;
    if(e != none) {
      candidates_in(e, same, candidates);
    } else {
      std::vector<std::size_t> tried;
      for(const Domain_point& first : same[0])
        for(std::size_t f : of_rectangle_[first.rectangle]) {
          if(std::find(tried.begin(), tried.end(), f) != tried.end()) continue;
          tried.push_back(f);
          candidates_in(f, same, candidates);
        }
    }
    // Among the layings not much larger than the smallest, an unfolded one first (a triangle
    // across a strip glued to itself looks the same size, mirrored, in the wrong rectangle),
    // then the smallest, then the simplest kind (the order of the candidates).
    double least = std::numeric_limits<double>::infinity();
    for(const Candidate& x : candidates) least = (std::min)(least, x.spread);
    const Candidate* best = nullptr;
    for(const Candidate& x : candidates) {
      if(x.spread > 4 * least + 1e-12) continue;
      if(best == nullptr) {
        best = &x;
        continue;
      }
      // Flat counts as folded: a triangle whose corners all lie on one side is flat in the
      // rectangle beside it and a sliver, its true shape, in the rectangle it belongs to.
      auto degenerate = [](const Candidate& c) { return !(c.laid.signed_area() > 1e-12 * c.spread * c.spread); };
      const bool folded = degenerate(x), best_folded = degenerate(*best);
      if(folded != best_folded) {
        if(!folded) best = &x;
      } else if(x.spread < best->spread * (1 - 1e-9) - 1e-12) {
        best = &x;
      }
    }
    return best != nullptr ? best->laid : Laid_triangle();
  }

  /// The point `p` and, when it lies on sides, the same point in the rectangles glued there
  /// (none across an unglued side).
  std::vector<Domain_point> equivalents(const Domain_point& p) const
  {
    const Quad_domain& d = *domain_;
    std::vector<Domain_point> all{p};
    for(std::size_t i = 0; i < all.size() && all.size() <= 4 * d.number_of_rectangles(); ++i) {
      const Domain_point q = all[i];
      const auto& size = d.rectangle(q.rectangle).size;
      const double eps = Quad_domain::side_tolerance(size);
      for(unsigned k = 0; k < 4; ++k) {
        if(std::abs(Interpolation_domain::beyond(d, q.rectangle, k, {q.u, q.v})) > eps || !d.is_glued({q.rectangle, k})) continue;
        const std::array<double, 2> x = d.across({q.rectangle, k}, q.u, q.v);
        const Domain_point o{d.glued({q.rectangle, k}).rectangle, x[0], x[1]};
        bool known = false;
        for(const Domain_point& z : all) known = known || (z.rectangle == o.rectangle && std::abs(z.u - o.u) <= eps && std::abs(z.v - o.v) <= eps);
        if(!known) all.push_back(o);
      }
    }
    return all;
  }

private:
  struct Candidate
  {
    Laid_triangle laid;
    double spread;
  };

  // Every laying in domain `e` of the corners, each through any of its equivalent points.
  void candidates_in(std::size_t e, const std::array<std::vector<Domain_point>, 3>& same, std::vector<Candidate>& out) const
  {
    const Interpolation_domain& domain = domains_[e];
    std::array<std::vector<std::pair<std::size_t, std::size_t>>, 3> options; // (piece, equivalent)
    for(unsigned k = 0; k < 3; ++k) {
      for(std::size_t i = 0; i < domain.number_of_pieces(); ++i)
        for(std::size_t q = 0; q < same[k].size(); ++q)
          if(domain.piece(i).rectangle == same[k][q].rectangle) options[k].emplace_back(i, q);
      if(options[k].empty()) return;
    }
    for(const auto& a : options[0])
      for(const auto& b : options[1])
        for(const auto& c : options[2]) {
          Candidate x;
          x.laid.domain = e;
          x.laid.piece = {{a.first, b.first, c.first}};
          const std::array<Domain_point, 3> at{{same[0][a.second], same[1][b.second], same[2][c.second]}};
          x.spread = spread(domain, x.laid.piece, at);
          for(unsigned k = 0; k < 3; ++k) x.laid.uv[k] = domain.to_chart(x.laid.piece[k], at[k].u, at[k].v);
          out.push_back(x);
        }
  }

  void add(const Interpolation_domain& e)
  {
    for(std::size_t i = 0; i < e.number_of_pieces(); ++i) {
      std::vector<std::size_t>& list = of_rectangle_[e.piece(i).rectangle];
      if(list.empty() || list.back() != domains_.size()) list.push_back(domains_.size());
    }
    domains_.push_back(e);
  }

  // The perimeter of the triangle with the pieces' quadrants unfolded rigidly around the
  // corner of the first (exact for one or two neighbouring quadrants), so that the spreads of
  // all kinds of domains compare in the rectangles' own units.
  static double spread(const Interpolation_domain& e, const std::array<std::size_t, 3>& pieces,
                       const std::array<Domain_point, 3>& p)
  {
    std::array<std::array<double, 2>, 3> x;
    const long n = long(e.number_of_pieces());
    for(unsigned k = 0; k < 3; ++k) {
      const Interpolation_domain::Piece& piece = e.piece(pieces[k]);
      x[k] = piece.frame({p[k].u, p[k].v});
      if(e.kind() == Interpolation_domain::vertex) {
        long turns = (long(pieces[k]) - long(pieces[0]) + n) % n;
        if(2 * turns > n) turns -= n;
        x[k] = Quad_domain::rotate(unsigned((turns % 4 + 4) % 4), x[k][0], x[k][1]);
      }
    }
    double s = 0;
    for(unsigned k = 0; k < 3; ++k) s += std::hypot(x[(k + 1) % 3][0] - x[k][0], x[(k + 1) % 3][1] - x[k][1]);
    return s;
  }

  const Quad_domain* domain_;
  std::vector<Interpolation_domain> domains_;
  std::vector<std::size_t> edge_of_side_;   // per 4 * rectangle + side
  std::vector<std::size_t> vertex_of_node_;
  std::vector<std::vector<std::size_t>> of_rectangle_;
  std::vector<char> simple_; // per rectangle: no domain has it twice
};

} // namespace Quad_domains
} // namespace CGAL

#endif
