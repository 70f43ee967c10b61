#include "sciagraph/core/kernel.h"

#include <gmpxx.h>

#include <cmath>
#include <stdexcept>

namespace sciagraph {

FT exact(double x) {
  if (!std::isfinite(x)) throw std::invalid_argument("non-finite coordinate");
  return FT(x);
}

std::string rational_string(const FT& x) {
  const mpq_class& q = CGAL::exact(x);
  if (q.get_den() == 1) return q.get_num().get_str();
  return q.get_num().get_str() + "/" + q.get_den().get_str();
}

double to_double(const FT& x) { return CGAL::to_double(x); }

static bool rational_sqrt(const mpq_class& q, mpq_class& root) {
  if (q < 0) return false;
  if (!mpz_perfect_square_p(q.get_num().get_mpz_t()) || !mpz_perfect_square_p(q.get_den().get_mpz_t()))
    return false;
  mpz_class n, d;
  mpz_sqrt(n.get_mpz_t(), q.get_num().get_mpz_t());
  mpz_sqrt(d.get_mpz_t(), q.get_den().get_mpz_t());
  root = mpq_class(n, d);
  root.canonicalize();
  return true;
}

double ExactArea::value() const {
  return CGAL::to_double(planar) * std::sqrt(CGAL::to_double(scale_sq));
}

bool ExactArea::rational(FT& out) const {
  mpq_class root;
  if (!rational_sqrt(CGAL::exact(scale_sq), root)) return false;
  out = FT(mpq_class(CGAL::exact(planar) * root));
  return true;
}

std::string ExactArea::exact_string() const {
  if (CGAL::is_zero(planar)) return "0";
  FT r;
  if (rational(r)) return rational_string(r);
  return rational_string(planar) + "*sqrt(" + rational_string(scale_sq) + ")";
}

FT area(const PolygonWithHoles2& p) {
  FT a = p.outer_boundary().area();
  for (auto h = p.holes_begin(); h != p.holes_end(); ++h) a += h->area();  // holes are clockwise
  return a;
}

FT area(const std::vector<PolygonWithHoles2>& ps) {
  FT a = 0;
  for (const auto& p : ps) a += area(p);
  return a;
}

double nearest_double(const FT& x) {
  const mpq_class& q = CGAL::exact(x);
  const double d = q.get_d();  // truncated toward zero
  if (!std::isfinite(d) || mpq_class(d) == q) return d;
  const double next = std::nextafter(d, q > 0 ? HUGE_VAL : -HUGE_VAL);
  return abs(q - mpq_class(next)) < abs(q - mpq_class(d)) ? next : d;
}

}  // namespace sciagraph
