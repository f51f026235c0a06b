// Boolean operations on regions with CGAL's exact-constructions kernel (Epeck): intersection points are
// exact, and the result's area is computed exactly before it is rounded to a double once.
#include <algorithm>
#include <iterator>
#include <vector>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include "region_internal.h"

namespace seahop {
namespace {

using EK = CGAL::Exact_predicates_exact_constructions_kernel;
using EPolygon = CGAL::Polygon_2<EK>;
using EPolygonWithHoles = CGAL::Polygon_with_holes_2<EK>;
using ESet = CGAL::Polygon_set_2<EK>;

EPolygon exact(const Ring& ring) {
  EPolygon p;
  for (const auto& [x, y] : ring) p.push_back(EK::Point_2(x, y));
  return p;
}

// A lazy exact number keeps the DAG of the expression it came from, and CGAL evaluates and frees that DAG
// recursively: the area of a ring summed as one chain of n terms (Polygon_2::area()) is a DAG n deep, and
// freeing it overflowed the stack near 300,000 vertices. Sums are therefore chains of at most kChain terms,
// added left to right from 0 as Polygon_2::area() does (so that a ring of up to kChain vertices gets the
// very same number), whose sums are added likewise: kChain deep per level, log_kChain(n) levels.
constexpr std::size_t kChain = 1024;

EK::FT chain_sum(std::vector<EK::FT>::const_iterator first, std::vector<EK::FT>::const_iterator last) {
  EK::FT sum = EK::FT(0);
  for (; first != last; ++first) sum = sum + *first;
  return sum;
}

EK::FT shallow_sum(std::vector<EK::FT> terms) {
  while (terms.size() > kChain) {
    std::vector<EK::FT> sums;
    for (std::size_t i = 0; i < terms.size(); i += kChain)
      sums.push_back(chain_sum(terms.begin() + long(i), terms.begin() + long(std::min(i + kChain, terms.size()))));
    terms = std::move(sums);
  }
  return chain_sum(terms.begin(), terms.end());
}

// The signed area of a ring: the fan of triangles about its first vertex, as Polygon_2::area().
EK::FT ring_area(const EPolygon& p) {
  const auto triangle = EK().compute_area_2_object();
  std::vector<EK::FT> terms;
  for (std::size_t i = 2; i < p.size(); ++i) terms.push_back(triangle(p[0], p[i - 1], p[i]));
  return shallow_sum(std::move(terms));
}

Ring rounded(const EPolygon& p) {
  Ring r;
  r.reserve(p.size());
  for (auto v = p.vertices_begin(); v != p.vertices_end(); ++v)
    r.emplace_back(CGAL::to_double(v->x()), CGAL::to_double(v->y()));
  return r;
}

// Each piece is its outer ring minus its holes, and the pieces are joined: this is correct even for pieces
// that overlap or holes that poke out (from_pieces accepts both), at little cost for the common case.
ESet exact(const Region& r) {
  ESet set;
  for (const auto& piece : r.pieces()) {
    ESet p(exact(piece.outer));  // counter-clockwise
    for (const auto& h : piece.holes) {
      EPolygon hole = exact(h);  // clockwise as stored; Boolean operands must be counter-clockwise
      hole.reverse_orientation();
      p.difference(hole);
    }
    set.join(p);
  }
  return set;
}

Region rounded(const ESet& set) {
  std::vector<EPolygonWithHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  std::vector<RegionPiece> pieces;
  std::vector<EK::FT> areas;  // of every ring, in order
  for (const auto& pwh : parts) {
    if (pwh.is_unbounded()) continue;  // cannot arise from bounded operands
    RegionPiece piece{rounded(pwh.outer_boundary()), {}};
    areas.push_back(ring_area(pwh.outer_boundary()));
    for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h) {
      piece.holes.push_back(rounded(*h));
      areas.push_back(ring_area(*h));  // holes are clockwise: negative area
    }
    pieces.push_back(std::move(piece));
  }
  return RegionBuilder::make(std::move(pieces), CGAL::to_double(shallow_sum(std::move(areas))));
}

}  // namespace

Region Region::from_pieces(const std::vector<RegionPiece>& pieces) {
  if (pieces.empty()) return empty(RegionStatus::empty_input);
  std::vector<RegionPiece> clean = pieces;
  for (auto& piece : clean) {
    const RegionStatus s = region_detail::normalise_ring(piece.outer, true);
    if (s != RegionStatus::ok) return empty(s == RegionStatus::empty_input ? RegionStatus::not_simple : s);
    for (auto& h : piece.holes) {
      const RegionStatus hs = region_detail::normalise_ring(h, false);
      if (hs != RegionStatus::ok) return empty(RegionStatus::not_simple);
    }
  }
  return rounded(exact(RegionBuilder::make(std::move(clean), 0.0)));
}

Region intersection(const Region& a, const Region& b) {
  ESet s = exact(a);
  s.intersection(exact(b));
  return rounded(s);
}

Region difference(const Region& a, const Region& b) {
  ESet s = exact(a);
  s.difference(exact(b));
  return rounded(s);
}

Region union_of(const Region& a, const Region& b) {
  ESet s = exact(a);
  s.join(exact(b));
  return rounded(s);
}

}  // namespace seahop
