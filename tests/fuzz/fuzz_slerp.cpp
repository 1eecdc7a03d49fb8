// Fuzz harness: slerp.hpp and the SLERP batch forms. Invariants: for unit ends and any
// finite t the result is finite and unit, for NaN or ±∞ t it has a NaN (every path); t = 0
// gives q1 exactly and t = 1 gives ±q2 exactly; the batch forms give the scalar results.
#include <hamilton/batch.hpp>
#include <hamilton/slerp.hpp>

#include "fuzz_support.hpp"

#include <vector>

using hamilton_fuzz::finite;
using hamilton_fuzz::unit;

namespace {

template <typename T>
void run(hamilton_fuzz::Input& in) {
  using Q = hamilton::Quaternion<T>;
  const T eps = std::numeric_limits<T>::epsilon();
  const Q a = in.unit_quaternion<T>();
  // Ends equal, nearly equal, antipodal or nearly antipodal, or independent.
  Q b = in.unit_quaternion<T>();
  switch (in.index(5)) {
    case 0: b = a; break;
    case 1: b = Q(-a); break;
    case 2: b = Q(a.w(), std::nextafter(a.x(), T(2)), a.y(), a.z()); break;
    case 3: b = Q(-a.w(), -a.x(), std::nextafter(-a.y(), T(2)), -a.z()); break;
    default: break;
  }
  const std::size_t n = 1 + in.index(24);
  std::vector<T> t(n);
  for (T& x : t) x = in.index(3) == 0 ? in.any_value<T>() : in.value<T>(T(3));
  std::vector<Q> out(n), out1(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Q q = hamilton::slerp(a, b, t[i]);
    if (hamilton::detail::is_finite(t[i])) {
      HAMILTON_FUZZ_CHECK(finite(q));
      HAMILTON_FUZZ_CHECK(unit(q, T(8)));
    } else {
      HAMILTON_FUZZ_CHECK(hamilton_fuzz::has_nan(q));  // docs/input_policy.md: NaN or ±∞ t gives NaN
    }
    if (t[i] == T(0)) HAMILTON_FUZZ_CHECK(q == a);
    if (t[i] == T(1)) HAMILTON_FUZZ_CHECK(q == b || q == Q(-b));
  }
  const std::vector<Q> as(n, a), bs(n, b);
  hamilton::batch::slerp(as.data(), bs.data(), t.data(), n, out.data());
  hamilton::batch::slerp(a, b, t.data(), n, out1.data());
  for (std::size_t i = 0; i < n; ++i) {
    if (!hamilton::detail::is_finite(t[i])) {
      HAMILTON_FUZZ_CHECK(hamilton_fuzz::has_nan(out[i]));
      HAMILTON_FUZZ_CHECK(hamilton_fuzz::has_nan(out1[i]));
    }
  }
  // Ends a half turn apart (q1·q2 within rounding of 0) have two shortest arcs; every path
  // takes the same one (the dot product that decides is formed alike on every path,
  // slerp.hpp's arc_dot), so the paths are compared there too.
  for (std::size_t i = 0; i < n; ++i) {
    if (!hamilton::detail::is_finite(t[i])) continue;
    const Q q = hamilton::slerp(a, b, t[i]);
    // θ may differ by an ulp between the paths (FMA contraction, the batch loops' errno-free
    // square root), which moves the angle t·θ by |t| ulps of θ: the bound grows with |t|.
    const T at = t[i] < T(0) ? T(-t[i]) : t[i];
    const T tol = T(hamilton_fuzz::batch_eps) * eps * (at > T(1) ? T(2) * at : T(1));
    HAMILTON_FUZZ_CHECK(hamilton::is_approx(out[i], q, tol));
    HAMILTON_FUZZ_CHECK(hamilton::is_approx(out1[i], q, tol));
  }
}

}  // namespace

void hamilton_fuzz::harness(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  double_or_float(in, run<double>, run<float>);
}
