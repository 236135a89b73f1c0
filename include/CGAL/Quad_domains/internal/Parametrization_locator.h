// Finds where a point of the domain lies on the surface: the parametrized triangle that holds
// it, seen in its interpolation domain, through a grid of unit cells per rectangle.
#ifndef CGAL_QUAD_DOMAINS_INTERNAL_PARAMETRIZATION_LOCATOR_H
#define CGAL_QUAD_DOMAINS_INTERNAL_PARAMETRIZATION_LOCATOR_H

#include <CGAL/Quad_domains/Interpolation_domain.h>
#include <CGAL/Quad_domains/Quad_domain.h>
#include <CGAL/Quad_domains/parametrize_over_quad_domain.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_domains {
namespace internal {

class Parametrization_locator
{
public:
  /// Where a point lies: barycentric coordinates in a triangle of the parametrization.
  struct Hit
  {
    bool found = false;
    bool preferred = false; ///< inside a triangle of the Vertex domain of a singular corner near the point
    double depth = -std::numeric_limits<double>::infinity(); ///< the least barycentric coordinate, negative outside
    std::size_t triangle = 0;
    std::array<double, 3> weights{}; ///< clamped to the triangle when the point is a little outside

    /// Whether this hit is better than `o`: one in the preferred chart first, then the deeper.
    bool better_than(const Hit& o) const
    {
      if(found != o.found) return found;
      if(preferred != o.preferred) return preferred;
      return depth > o.depth;
    }
  };

  Parametrization_locator(const Interpolation_domains& domains, const Quad_domain_parametrization& parametrization)
    : domains_(domains), domain_(domains.quad_domain())
  {
    const Quad_domain& d = domain_;
    const auto& P = parametrization.vertex_points;
    auto longest_edge = [](const Laid_triangle& l) {
      double e = 0;
      for(unsigned c = 0; c < 3; ++c) e = (std::max)(e, std::hypot(l.uv[c][0] - l.uv[(c + 1) % 3][0], l.uv[c][1] - l.uv[(c + 1) % 3][1]));
      return e;
    };
    std::vector<Laid_triangle> laid(parametrization.triangles.size());
    double unit = 0;
    std::size_t counted = 0;
    for(std::size_t t = 0; t < laid.size(); ++t) {
      const auto& v = parametrization.triangles[t].vertices;
      laid[t] = domains.lay({{P[v[0]], P[v[1]], P[v[2]]}});
      if(laid[t].domain == Laid_triangle::none) continue;
      unit += longest_edge(laid[t]);
      ++counted;
    }
    // Samples near a singular corner are taken from its Vertex domain whenever it has them: one
    // chart for the whole neighbourhood, rather than a mix of the power map and rigid layings
    // (which place the same point at different places of the surface) chosen by depth alone.
    // The neighbourhood: three of the triangles' edges in the domain, at least three units.
    prefer_radius_ = 3 * (std::max)(1.0, counted > 0 ? unit / double(counted) : 1.0);

    cell_offset_.assign(d.number_of_rectangles() + 1, 0);
    for(std::size_t r = 0; r < d.number_of_rectangles(); ++r)
      cell_offset_[r + 1] = cell_offset_[r] + d.rectangle(r).size[0] * d.rectangle(r).size[1];
    std::vector<std::pair<std::size_t, Entry>> in_cell;
    for(std::size_t t = 0; t < laid.size(); ++t) {
      const auto& v = parametrization.triangles[t].vertices;
      const std::array<Domain_point, 3> at{{P[v[0]], P[v[1]], P[v[2]]}};
      // In its interpolation domain, and also in the Vertex domain of every singular corner near
      // its corners: there the triangles laid by the power map and those laid rigidly leave
      // slivers between them, which the Vertex domain alone covers without gaps.
      std::vector<Laid_triangle> layings{laid[t]};
      // Near enough: the triangle may cover a sample of the corner's neighbourhood.
      const double near = prefer_radius_ + (laid[t].domain != Laid_triangle::none ? 2 * longest_edge(laid[t]) : 2.0);
      for(const Domain_point& p : at)
        for(unsigned k = 0; k < 4; ++k) {
          const std::size_t node = d.rectangle(p.rectangle).corners[k];
          if(d.node_valence(node) == 4 || d.is_boundary_node(node)) continue; // regular, or no Vertex domain
          const std::array<double, 2> corner = d.corner_point(p.rectangle, k);
          if(std::hypot(p.u - corner[0], p.v - corner[1]) > near) continue;
          const std::size_t e = domains.vertex_domain(node);
          bool known = false;
          for(const Laid_triangle& x : layings) known = known || x.domain == e;
          if(!known) layings.push_back(domains.lay_in(e, at));
        }
      for(const Laid_triangle& l : layings) {
        if(l.domain == Laid_triangle::none || !(l.signed_area() > 0)) continue;
        const std::size_t index = layings_.size();
        layings_.push_back(l);
        triangle_of_laying_.push_back(t);
        register_cells(index, in_cell);
      }
    }
    // The cells' entries in one array, by cell.
    std::stable_sort(in_cell.begin(), in_cell.end(),
              [](const std::pair<std::size_t, Entry>& a, const std::pair<std::size_t, Entry>& b) { return a.first < b.first; });
    entry_offset_.assign(cell_offset_.back() + 1, 0);
    entries_.reserve(in_cell.size());
    for(const auto& x : in_cell) {
      ++entry_offset_[x.first + 1];
      entries_.push_back(x.second);
    }
    for(std::size_t c = 0; c + 1 < entry_offset_.size(); ++c) entry_offset_[c + 1] += entry_offset_[c];
  }

  /// The best triangle for the point (u, v) of rectangle `r` among those whose box, half a unit
  /// wider, holds it.
  Hit locate(std::size_t r, double u, double v) const
  {
    const auto& size = domain_.rectangle(r).size;
    const std::size_t preferred = preferred_domain(r, u, v);
    const std::size_t ci = std::size_t((std::min)((std::max)(0.0, std::floor(u)), double(size[0] - 1)));
    const std::size_t cj = std::size_t((std::min)((std::max)(0.0, std::floor(v)), double(size[1] - 1)));
    const std::size_t cell = cell_offset_[r] + ci * size[1] + cj;
    Hit best;
    for(std::size_t x = entry_offset_[cell]; x < entry_offset_[cell + 1]; ++x) {
      const Entry& e = entries_[x];
      const Laid_triangle& l = layings_[e.laying];
      const std::array<double, 2> q = domains_[l.domain].to_chart(e.piece, u, v);
      const auto& a = l.uv[0];
      const auto& b = l.uv[1];
      const auto& c = l.uv[2];
      const double area = 2 * l.signed_area();
      Hit h;
      h.found = true;
      h.weights[0] = ((b[0] - q[0]) * (c[1] - q[1]) - (b[1] - q[1]) * (c[0] - q[0])) / area;
      h.weights[1] = ((c[0] - q[0]) * (a[1] - q[1]) - (c[1] - q[1]) * (a[0] - q[0])) / area;
      h.weights[2] = 1 - h.weights[0] - h.weights[1];
      h.depth = (std::min)({h.weights[0], h.weights[1], h.weights[2]});
      h.preferred = l.domain == preferred && h.depth >= -1e-9;
      if(!h.better_than(best)) continue;
      h.triangle = triangle_of_laying_[e.laying];
      best = h;
    }
    if(best.found && best.depth < 0) { // outside: the nearest point of the triangle, roughly
      double sum = 0;
      for(double& w : best.weights) sum += (w = (std::max)(0.0, w));
      for(double& w : best.weights) w /= sum;
    }
    return best;
  }

  /// The Vertex domain of the singular corner of `r` nearest to (u, v) within
  /// `preference_radius()`, if any (`Interpolation_domains::none`): a point between two
  /// singular corners is placed by the chart of the nearer one, whatever the order of the
  /// rectangle's corners.
  std::size_t preferred_domain(std::size_t r, double u, double v) const
  {
    std::size_t e = Interpolation_domains::none;
    double nearest = std::numeric_limits<double>::infinity();
    for(unsigned k = 0; k < 4; ++k) {
      const std::size_t node = domain_.rectangle(r).corners[k];
      if(domain_.node_valence(node) == 4 || domain_.is_boundary_node(node) || !domains_[domains_.vertex_domain(node)].is_injective()) continue;
      const std::array<double, 2> corner = domain_.corner_point(r, k);
      const double d = std::hypot(u - corner[0], v - corner[1]);
      if(d <= prefer_radius_ && d < nearest) {
        nearest = d;
        e = domains_.vertex_domain(node);
      }
    }
    return e;
  }

  /// How near a singular corner a point is taken from its Vertex domain, in units.
  double preference_radius() const { return prefer_radius_; }

private:
  struct Entry
  {
    std::size_t laying;
    std::size_t piece;
  };

  // Lists laying `index` in every cell of every rectangle of its chart that its box, half a
  // unit wider, meets (a point a little outside still finds it, at the nearest point, so that
  // none is lost to rounding).
  void register_cells(std::size_t index, std::vector<std::pair<std::size_t, Entry>>& in_cell) const
  {
    const Laid_triangle& l = layings_[index];
    const Interpolation_domain& chart = domains_[l.domain];
    for(std::size_t piece = 0; piece < chart.number_of_pieces(); ++piece) {
      const std::size_t r = chart.piece(piece).rectangle;
      const auto& size = domain_.rectangle(r).size;
      double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
      double hi[2] = {-lo[0], -lo[1]};
      for(const auto& x : l.uv) {
        const std::array<double, 2> q = chart.from_chart(piece, x);
        for(int k = 0; k < 2; ++k) {
          lo[k] = (std::min)(lo[k], q[k] - 0.5);
          hi[k] = (std::max)(hi[k], q[k] + 0.5);
        }
      }
      if(hi[0] < 0 || hi[1] < 0 || lo[0] > double(size[0]) || lo[1] > double(size[1])) continue;
      const std::size_t i0 = std::size_t((std::min)(double(size[0] - 1), (std::max)(0.0, std::floor(lo[0]))));
      const std::size_t j0 = std::size_t((std::min)(double(size[1] - 1), (std::max)(0.0, std::floor(lo[1]))));
      const std::size_t i1 = std::size_t((std::min)(double(size[0] - 1), std::floor(hi[0])));
      const std::size_t j1 = std::size_t((std::min)(double(size[1] - 1), std::floor(hi[1])));
      for(std::size_t i = i0; i <= i1; ++i)
        for(std::size_t j = j0; j <= j1; ++j) in_cell.push_back({cell_offset_[r] + i * size[1] + j, Entry{index, piece}});
    }
  }

  const Interpolation_domains& domains_;
  const Quad_domain& domain_;
  double prefer_radius_ = 3;
  std::vector<Laid_triangle> layings_;
  std::vector<std::size_t> triangle_of_laying_;
  std::vector<std::size_t> cell_offset_;  // per rectangle, its first cell
  std::vector<std::size_t> entry_offset_; // per cell, its first entry
  std::vector<Entry> entries_;
};

} // namespace internal
} // namespace Quad_domains
} // namespace CGAL

#endif
