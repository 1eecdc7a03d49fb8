// Fuzz harness: rotation_matrix.hpp and batch::from_rotation_matrix. Invariants:
// checked_from_rotation_matrix throws std::invalid_argument (naming a non-finite entry) or
// returns a unit quaternion whose matrix is the input to the tolerance, and accepts every
// rotation matrix; from_rotation_matrix gives NaN for a NaN entry, non-finite for ±∞; nearest_rotation throws only for non-finite entries
// and returns a unit quaternion with the sign rule; for rotation matrices every path (the
// kernel, the plain code, row-major storage, the batch at any index) gives the same bits.
#include <hamilton/batch.hpp>
#include <hamilton/rotation_matrix.hpp>

#include "fuzz_support.hpp"

#include <cstring>
#include <stdexcept>
#include <vector>

using hamilton_fuzz::finite;
using hamilton_fuzz::unit;

namespace {

template <typename T>
bool sign_rule(const hamilton::Quaternion<T>& q) {
  for (int i = 0; i < 4; ++i) {
    if (q[i] != T(0)) return q[i] > T(0);
  }
  return true;
}

template <typename T>
void run(hamilton_fuzz::Input& in) {
  using Q = hamilton::Quaternion<T>;
  using M = Eigen::Matrix<T, 3, 3>;
  const T eps = std::numeric_limits<T>::epsilon();
  const int kind = static_cast<int>(in.index(3));
  M m;
  if (kind == 0) {  // any nine values
    for (int i = 0; i < 9; ++i) m.data()[i] = in.value<T>(T(2));
  } else {  // a rotation, possibly perturbed
    const Q u = in.unit_quaternion<T>();
    m = hamilton::to_rotation_matrix(u);
    if (kind == 2) {
      const T noise = in.value<T>(T(1e-3));
      for (int i = 0; i < 9; ++i) m.data()[i] += noise * in.value<T>();
    }
  }
  const bool all_finite = m.allFinite();

  try {
    const Q q = hamilton::checked_from_rotation_matrix(m);
    HAMILTON_FUZZ_CHECK(all_finite);
    HAMILTON_FUZZ_CHECK(unit(q, T(4)));
    HAMILTON_FUZZ_CHECK(q.w() >= T(0));
    const T tol = hamilton::default_orthonormality_tolerance<T>();
    HAMILTON_FUZZ_CHECK((hamilton::to_rotation_matrix(q) - m).cwiseAbs().maxCoeff() <= T(8) * tol);
  } catch (const std::invalid_argument& e) {
    // A rotation matrix (kind 1: R(u), orthonormal to a few eps) is always accepted; a
    // non-finite entry is refused by name.
    HAMILTON_FUZZ_CHECK(kind != 1);
    if (!all_finite) HAMILTON_FUZZ_CHECK(std::strstr(e.what(), "is not finite") != nullptr);
  }
  if (!all_finite) {  // unchecked: NaN in, NaN out; ±∞: NaN or ∞ components
    const Q q = hamilton::from_rotation_matrix(m);
    HAMILTON_FUZZ_CHECK(!finite(q));
    bool nan_entry = false;
    for (int i = 0; i < 9; ++i) nan_entry = nan_entry || hamilton::detail::is_nan(m.data()[i]);
    if (nan_entry) HAMILTON_FUZZ_CHECK(hamilton_fuzz::has_nan(q));
  }

  try {
    const Q q = hamilton::nearest_rotation(m);
    HAMILTON_FUZZ_CHECK(all_finite);
    HAMILTON_FUZZ_CHECK(unit(q, T(16)));
    HAMILTON_FUZZ_CHECK(sign_rule(q));
  } catch (const std::invalid_argument&) {
    HAMILTON_FUZZ_CHECK(!all_finite);
  }

  if (kind == 1) {
    // An exact rotation matrix (to rounding): one answer on every path.
    const Q q = hamilton::from_rotation_matrix(m);
    Q plain;
    hamilton::detail::quaternion_from_entries<T>(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1),
                                                 m(2, 2), plain.w(), plain.x(), plain.y(), plain.z());
    HAMILTON_FUZZ_CHECK(std::memcmp(q.data(), plain.data(), sizeof(Q)) == 0);
    const Eigen::Matrix<T, 3, 3, Eigen::RowMajor> row_major = m;
    const Q qr = hamilton::from_rotation_matrix(row_major);
    HAMILTON_FUZZ_CHECK(std::memcmp(qr.data(), plain.data(), sizeof(Q)) == 0);
    HAMILTON_FUZZ_CHECK(sign_rule(q));
    // u is unit only to rounding, so m is orthonormal only to e = max |mᵀm − I| (up to 4 eps):
    // for m = R(u) with |u|² = 1 + δ the extraction gives |q|² − 1 = δ (1 − q_k²) / q_k², at most
    // 3δ with q_k² ≥ ¼, while e ≥ (8/3)(1 − q_k²)|δ|, so 1.5 e, plus the extraction's own rounding
    // (≤ 4 eps on exact rotations) and e's (a few eps).
    const T e = hamilton::orthonormality_error(m);
    HAMILTON_FUZZ_CHECK(std::abs(q.squared_norm() - T(1)) <= T(8) * eps + T(2) * e);
    const std::size_t n = 1 + in.index(40), offset = in.index(8);
    const std::vector<M> ms(n, m);
    std::vector<Q> out(n + offset);
    hamilton::batch::from_rotation_matrix(ms.data(), n, out.data() + offset);
    for (std::size_t i = 0; i < n; ++i) {
      HAMILTON_FUZZ_CHECK(std::memcmp(out[offset + i].data(), plain.data(), sizeof(Q)) == 0);
    }
  }
}

}  // namespace

void hamilton_fuzz::harness(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  double_or_float(in, run<double>, run<float>);
}
