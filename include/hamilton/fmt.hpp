// hamilton/fmt.hpp — {fmt} formatters for Quaternion<T> and EulerAngles<T>, optional: include
// it only where {fmt} ≥ 9 is available (Debian's libfmt-dev; CMake: find_package(fmt) and link
// fmt::fmt). Not part of <hamilton/hamilton.hpp>, which needs nothing beyond Eigen.
//
//   fmt::format("{}", q)        "(w; x, y, z)", as operator<< writes it (scalar first, then ';')
//   fmt::format("{:.3f}", q)    the spec applies to each coefficient: "(1.000; 0.000, 0.000, 0.000)"
//   fmt::format("{:.2e}", e)    EulerAngles: "(a, b, c)" in sequence order, radians, and
//                               " gimbal lock" after it when the angles were split at a lock
//
// Any spec valid for T (width, precision, presentation type) is accepted, and an invalid one is
// refused at compile time (fmt::format with a literal format string) as for T itself.
#pragma once

#include <hamilton/euler.hpp>
#include <hamilton/quaternion.hpp>

#include <fmt/format.h>

namespace fmt {

/// Formats a hamilton::Quaternion<T> as "(w; x, y, z)", each coefficient with T's format spec.
template <typename T>
struct formatter<hamilton::Quaternion<T>> : formatter<T> {
  /// Writes q through the coefficient formatter parsed from the spec.
  template <typename FormatContext>
  auto format(const hamilton::Quaternion<T>& q, FormatContext& ctx) const -> decltype(ctx.out()) {
    const fmt::formatter<T>& coefficient = *this;
    auto out = fmt::format_to(ctx.out(), "(");
    ctx.advance_to(out);
    out = coefficient.format(q[0], ctx);
    for (int i = 1; i < 4; ++i) {
      out = fmt::format_to(out, i == 1 ? "; " : ", ");
      ctx.advance_to(out);
      out = coefficient.format(q[i], ctx);
    }
    return fmt::format_to(out, ")");
  }
};

/// Formats hamilton::EulerAngles<T> as "(a, b, c)" (sequence order, radians), each angle with
/// T's format spec, followed by " gimbal lock" where the angles were split at a lock.
template <typename T>
struct formatter<hamilton::EulerAngles<T>> : formatter<T> {
  /// Writes the angles through the formatter parsed from the spec.
  template <typename FormatContext>
  auto format(const hamilton::EulerAngles<T>& e, FormatContext& ctx) const -> decltype(ctx.out()) {
    const fmt::formatter<T>& angle = *this;
    auto out = fmt::format_to(ctx.out(), "(");
    for (std::size_t i = 0; i < 3; ++i) {
      if (i > 0) out = fmt::format_to(out, ", ");
      ctx.advance_to(out);
      out = angle.format(e.angles[i], ctx);
    }
    out = fmt::format_to(out, ")");
    if (e.gimbal_lock) out = fmt::format_to(out, " gimbal lock");
    return out;
  }
};

}  // namespace fmt
