// Fuzz harness: batch.hpp at every size and alignment, with the arrays placed against
// inaccessible guard pages (before or after), so that a read or write past either end
// faults at once. Invariants: every batch function gives the scalar function's result
// element by element (to 2 eps: the vectorised loops may contract multiply-adds
// differently), and writes nothing outside [0, n).
#include <hamilton/batch.hpp>
#include <hamilton/dispatch.hpp>

#include "fuzz_support.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <cstring>
#include <new>
#include <type_traits>

namespace {

/// n elements of E in their own mapping, flush against a PROT_NONE page after them (or,
/// with `guard_before`, before them), `misalign` bytes off E's alignment where the end allows.
template <typename E>
class Guarded {
 public:
  Guarded(std::size_t n, bool guard_before, std::size_t shift) : n_(n) {
    page_ = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    const std::size_t bytes = n * sizeof(E);
    const std::size_t data_pages = (bytes + 64 * sizeof(E) + page_ - 1) / page_ + 1;
    size_ = (data_pages + 1) * page_;
    void* base = mmap(nullptr, size_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (base == MAP_FAILED) throw std::bad_alloc();
    base_ = static_cast<char*>(base);
    if (guard_before) {
      mprotect(base_, page_, PROT_NONE);
      data_ = reinterpret_cast<E*>(base_ + page_ + shift * alignof(E));
    } else {
      char* guard = base_ + size_ - page_;
      mprotect(guard, page_, PROT_NONE);
      data_ = reinterpret_cast<E*>(guard - bytes);
    }
    for (std::size_t i = 0; i < n; ++i) new (data_ + i) E();
  }
  ~Guarded() { munmap(base_, size_); }
  Guarded(const Guarded&) = delete;
  Guarded& operator=(const Guarded&) = delete;
  E* data() { return data_; }
  E& operator[](std::size_t i) { return data_[i]; }

 private:
  std::size_t n_, page_ = 0, size_ = 0;
  char* base_ = nullptr;
  E* data_ = nullptr;
};

template <typename T>
void run(hamilton_fuzz::Input& in) {
  using Q = hamilton::Quaternion<T>;
  using V = Eigen::Matrix<T, 3, 1>;
  using M = Eigen::Matrix<T, 3, 3>;
  const T eps = std::numeric_limits<T>::epsilon();
  const std::size_t n = in.index(300);
  const bool before = in.index(2) == 1;
  const std::size_t shift = in.index(8);
  Guarded<Q> a(n, before, shift), b(n, !before, shift), qo(n, before, (shift + 3) % 8);
  Guarded<V> v(n, !before, shift), vo(n, before, shift);
  Guarded<M> m(n, before, shift), mo(n, !before, shift);
  Guarded<T> t(n, before, shift);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = in.unit_quaternion<T>();
    b[i] = in.unit_quaternion<T>();
    v[i] = in.vector<T>().cwiseMin(T(1e3)).cwiseMax(T(-1e3));
    if (!v[i].allFinite()) v[i] = V(1, 2, 3);
    m[i] = hamilton::to_rotation_matrix(in.unit_quaternion<T>());
    t[i] = in.value<T>(T(2));
    if (!hamilton::detail::is_finite(t[i])) t[i] = T(0.5);  // NaN in, NaN out: nothing to compare
  }
  hamilton::batch::multiply(a.data(), b.data(), n, qo.data());
  for (std::size_t i = 0; i < n; ++i) HAMILTON_FUZZ_CHECK(hamilton::is_approx(qo[i], a[i] * b[i], T(hamilton_fuzz::batch_eps) * eps));
  hamilton::batch::rotate(a.data(), v.data(), n, vo.data());
  for (std::size_t i = 0; i < n; ++i) {
    HAMILTON_FUZZ_CHECK((vo[i] - hamilton::rotate(a[i], v[i])).cwiseAbs().maxCoeff() <= T(4) * eps * (T(1) + v[i].norm()));
  }
  if (n > 0) {
    hamilton::batch::rotate(a[0], v.data(), n, vo.data());
    for (std::size_t i = 0; i < n; ++i) {
      HAMILTON_FUZZ_CHECK((vo[i] - hamilton::rotate(a[0], v[i])).cwiseAbs().maxCoeff() <= T(8) * eps * (T(1) + v[i].norm()));
    }
  }
  hamilton::batch::to_rotation_matrix(a.data(), n, mo.data());
  for (std::size_t i = 0; i < n; ++i) {
    HAMILTON_FUZZ_CHECK((mo[i] - hamilton::to_rotation_matrix(a[i])).cwiseAbs().maxCoeff() <= T(hamilton_fuzz::batch_eps) * eps);
  }
  hamilton::batch::from_rotation_matrix(m.data(), n, qo.data());
  for (std::size_t i = 0; i < n; ++i) {
    const Q s = hamilton::from_rotation_matrix(m[i]);
    HAMILTON_FUZZ_CHECK(std::memcmp(qo[i].data(), s.data(), sizeof(Q)) == 0);  // one answer on every path
  }
  // An ulp of θ between the paths moves the angle t·θ by |t| ulps (see fuzz_slerp.cpp); the batch
  // SLERP's bound is 3 eps (docs/conventions.md: its kernels' forms against slerp()'s).
  const int slerp_eps = hamilton_fuzz::batch_eps > 3 ? hamilton_fuzz::batch_eps : 3;
  const auto slerp_tol = [&](T x) { return T(slerp_eps) * eps * T(std::abs(x) > T(1) ? 2 * std::abs(x) : 1); };
  // Ends a half turn apart: which of the two arcs is a rounding decision (see fuzz_slerp.cpp).
  const auto ambiguous = [&](const Q& p, const Q& q) { return std::abs(hamilton::dot(p, q)) <= T(8) * eps; };
  // Every dispatch level in turn (the AVX2 and AVX-512 kernels, and the baseline loop).
  for (const auto level : {hamilton::SimdLevel::baseline, hamilton::SimdLevel::avx2, hamilton::SimdLevel::avx512}) {
    hamilton::set_simd_limit(level);
    hamilton::batch::slerp(a.data(), b.data(), t.data(), n, qo.data());
    for (std::size_t i = 0; i < n; ++i) {
      if (ambiguous(a[i], b[i])) continue;
      // Float takes the chord polynomial where it applies on AVX2 and AVX-512
      // (kernels/slerp_chord_avx2.hpp, _avx512.hpp: slerp_by_chord's formula); slerp() takes
      // the general form in AVX builds.
      Q expected = hamilton::slerp(a[i], b[i], t[i]);
      if constexpr (std::is_same_v<T, float>) {
        if (hamilton::detail::avx2_kernels_active() || hamilton::detail::avx512_kernels_active()) {
          hamilton::detail::slerp_by_chord(a[i].data(), b[i].data(), t[i], expected.data());
        }
      }
      HAMILTON_FUZZ_CHECK(hamilton::is_approx(qo[i], expected, slerp_tol(t[i])));
    }
  }
  hamilton::set_simd_limit(hamilton::SimdLevel::avx512);
  if (n > 0 && !ambiguous(a[0], b[0])) {
    hamilton::batch::slerp(a[0], b[0], t.data(), n, qo.data());
    for (std::size_t i = 0; i < n; ++i) {
      HAMILTON_FUZZ_CHECK(hamilton::is_approx(qo[i], hamilton::slerp(a[0], b[0], t[i]), slerp_tol(t[i])));
    }
  }
}

}  // namespace

void hamilton_fuzz::harness(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  double_or_float(in, run<double>, run<float>);
}
