#include "sciagraph/core/kernel.h"

#include "core/dyadic.h"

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

namespace {
// CGAL's default FT is one shared node (Lazy::zero()) whose interval is not set until its exact
// value is first asked for. Until then every number computed from a default FT carries a
// meaningless interval, and a filtered comparison can answer from it without the exact values:
// a std::map<int, FT> accumulator compared its 3 with another 3 as different (test
// depth_order_dag, once nothing else in the process happened to evaluate the shared zero).
// Asking once, when the library is loaded, sets it to [0, 0] for the whole process.
const bool default_ft_interval_set = (CGAL::exact(FT()), true);
}  // namespace

const FT& ft_zero() {
  static const FT zero(0);
  return zero;
}

const FT& ft_one() {
  static const FT one(1);
  return one;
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

FT pairwise_sum(std::vector<FT> terms) {
  if (terms.empty()) return FT(0);
  // Pairs, then pairs of pairs: the lazy DAG is ceil(log2 n) deep (a running sum is n deep, and
  // its first exact evaluation recurses n times: a stack overflow at 200,000 terms).
  while (terms.size() > 1) {
    std::vector<FT> next;
    next.reserve((terms.size() + 1) / 2);
    for (std::size_t i = 0; i + 1 < terms.size(); i += 2) next.push_back(terms[i] + terms[i + 1]);
    if (terms.size() % 2 == 1) next.push_back(terms.back());
    terms.swap(next);
  }
  return terms[0];
}

FT area(const Polygon2& p) {
  const std::size_t n = p.size();
  if (n < 3) return FT(0);
  std::vector<FT> terms;
  terms.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Point2& a = p[i];
    const Point2& b = p[(i + 1) % n];
    terms.push_back(a.x() * b.y() - b.x() * a.y());
  }
  return pairwise_sum(std::move(terms)) / 2;
}

FT area(const PolygonWithHoles2& p) {
  if (!p.has_holes()) return area(p.outer_boundary());
  std::vector<FT> terms{area(p.outer_boundary())};
  for (auto h = p.holes_begin(); h != p.holes_end(); ++h) terms.push_back(area(*h));  // holes are clockwise
  return pairwise_sum(std::move(terms));
}

FT area(const std::vector<PolygonWithHoles2>& ps) {
  std::vector<FT> terms;
  terms.reserve(ps.size());
  for (const auto& p : ps) terms.push_back(area(p));
  return pairwise_sum(std::move(terms));
}

namespace {

// Twice the signed area of a ring: its terms, in rationals, appended to `terms`. The edges
// between two vertices known to be doubles (scene vertices, and the ground's corners; dyadic.h)
// are summed in 128-bit integers, 64 at a time (products below 2^120, differences below 2^121);
// an edge with a constructed end (a crossing point) is one rational term. Measured (perf,
// summary.json of a one-mesh OBJ city of 10,000 boxes): the rational products and sums were half
// of the writer.
void twice_area_terms(const Polygon2& p, std::vector<mpq_class>& terms) {
  const std::size_t n = p.size();
  if (n < 3) return;
  std::vector<char> known(n);
  std::vector<double> x(n), y(n), xs, ys;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = CGAL::approx(p[i]);
    known[i] = detail::known_double(a.x(), x[i]) && detail::known_double(a.y(), y[i]);
    if (known[i]) {
      xs.push_back(x[i]);
      ys.push_back(y[i]);
    }
  }
  long ex = 0, ey = 0;
  const bool integers = xs.size() >= 2 && detail::common_exponent(xs, ex) && detail::common_exponent(ys, ey);
  std::vector<long long> X(n), Y(n);  // the known vertices' scaled integers, once each
  if (integers)
    for (std::size_t i = 0; i < n; ++i)
      if (known[i]) {
        X[i] = detail::scaled_integer(x[i], ex);
        Y[i] = detail::scaled_integer(y[i], ey);
      }
  __int128 sum = 0;
  int count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (integers && known[i] && known[j]) {
      sum += static_cast<__int128>(X[i]) * Y[j] - static_cast<__int128>(X[j]) * Y[i];
      if (++count == 64) {
        terms.push_back(detail::to_rational(sum, ex + ey));
        sum = 0;
        count = 0;
      }
      continue;
    }
    const auto& a = CGAL::exact(p[i]);
    const auto& b = CGAL::exact(p[j]);
    terms.emplace_back(a.x() * b.y() - b.x() * a.y());
  }
  if (count > 0) terms.push_back(detail::to_rational(sum, ex + ey));
}

// Half the sum of the terms, summed pairwise as pairwise_sum: terms with unrelated denominators
// (crossing points) keep the partial sums balanced instead of one growing sum.
FT half_sum_leaf(std::vector<mpq_class>& terms) {
  if (terms.empty()) return ft_zero();
  for (std::size_t width = 1; width < terms.size(); width *= 2)
    for (std::size_t i = 0; i + width < terms.size(); i += 2 * width) terms[i] += terms[i + width];
  if (terms[0] == 0) return ft_zero();
  terms[0] /= 2;
  return FT(terms[0]);
}

}  // namespace

FT area_leaf(const Polygon2& p) {
  std::vector<mpq_class> terms;
  twice_area_terms(p, terms);
  return half_sum_leaf(terms);
}

FT area_leaf(const std::vector<PolygonWithHoles2>& ps) {
  std::vector<mpq_class> terms;
  for (const auto& p : ps) {
    twice_area_terms(p.outer_boundary(), terms);
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) twice_area_terms(*h, terms);  // clockwise
  }
  return half_sum_leaf(terms);
}

ExactArea exact_area_of(const std::vector<PolygonWithHoles2>& ps, const FT& scale_sq) {
  // scale_sq as a leaf too: value()'s double then comes from the tightest intervals, the same
  // whatever was evaluated before (a lazy scale_sq's interval tightens once its exact value is
  // known, and moved the last digit of irrational areas in summary.json between runs).
  return ExactArea{area_leaf(ps), FT(CGAL::exact(scale_sq))};
}

double nearest_double(const FT& x) {
  const mpq_class& q = CGAL::exact(x);
  const double d = q.get_d();  // truncated toward zero
  if (!std::isfinite(d) || mpq_class(d) == q) return d;
  const double next = std::nextafter(d, q > 0 ? HUGE_VAL : -HUGE_VAL);
  return abs(q - mpq_class(next)) < abs(q - mpq_class(d)) ? next : d;
}

}  // namespace sciagraph
