// hamilton/gps_time.hpp — GPS time as surveys carry it: seconds of the GPS week (SBET, smrmsg),
// week and seconds, GPS seconds since the GPS epoch, LAS's adjusted standard GPS time, and UTC
// through the leap-second table; a week rollover in a run of seconds of week unwrapped.
//
// Conventions (docs/geodesy.md): the GPS epoch is 1980-01-06 00:00:00 UTC, when GPS time and UTC
// agreed; GPS time has no leap seconds, so GPS − UTC grows by one at each (18 s since
// 2017-01-01). A GPS week is 604 800 s, numbered from the epoch without the broadcast's 10-bit
// wrap (week 2048 is week 2048). LAS 1.4's adjusted standard GPS time is GPS seconds since the
// epoch less 10⁹. UTC is given as POSIX time (seconds since 1970-01-01 00:00:00 UTC, a leap second
// not counted): the GPS epoch is POSIX 315 964 800.
// The leap-second table holds every leap second to date (the last, 2016-12-31 23:59:60; none has
// been announced since, IERS Bulletin C); a later one needs a new entry.
#pragma once

#include <hamilton/core/scalar.hpp>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace hamilton {

/// Seconds in a GPS week.
inline constexpr double gps_week_seconds = 604800.0;
/// The GPS epoch, 1980-01-06 00:00:00 UTC, as POSIX time.
inline constexpr double gps_epoch_posix = 315964800.0;
/// LAS 1.4's offset: adjusted standard GPS time = GPS seconds since the epoch − 10⁹.
inline constexpr double las_adjusted_standard_offset = 1e9;

/// A GPS time as week and seconds of week.
struct GpsWeekTime {
  int week = 0;         ///< weeks since the GPS epoch (no 1024-week wrap)
  double seconds = 0;   ///< seconds of the week, [0, 604 800)
};

/// GPS seconds since the epoch of a week and seconds of week.
inline double gps_seconds(int week, double seconds_of_week) {
  return static_cast<double>(week) * gps_week_seconds + seconds_of_week;
}

/// The week and seconds of week of GPS seconds since the epoch (seconds of week in [0, 604 800)).
inline GpsWeekTime to_gps_week(double gps_seconds_since_epoch) {
  const double week = std::floor(gps_seconds_since_epoch / gps_week_seconds);
  GpsWeekTime w;
  w.week = static_cast<int>(week);
  w.seconds = gps_seconds_since_epoch - week * gps_week_seconds;
  if (w.seconds >= gps_week_seconds) {  // (rounding of the division)
    w.seconds -= gps_week_seconds;
    ++w.week;
  }
  return w;
}

/// LAS adjusted standard GPS time of GPS seconds since the epoch, and back.
inline double to_adjusted_standard_gps_time(double gps_seconds_since_epoch) {
  return gps_seconds_since_epoch - las_adjusted_standard_offset;
}
/// GPS seconds since the epoch of a LAS adjusted standard GPS time.
inline double from_adjusted_standard_gps_time(double adjusted) { return adjusted + las_adjusted_standard_offset; }

namespace detail {

/// The POSIX times (UTC) at which GPS − UTC became 1, 2, …, 18 s: each 1 January or 1 July
/// after a leap second.
inline constexpr double leap_second_posix[] = {
    362793600,   // 1981-07-01
    394329600,   // 1982-07-01
    425865600,   // 1983-07-01
    489024000,   // 1985-07-01
    567993600,   // 1988-01-01
    631152000,   // 1990-01-01
    662688000,   // 1991-01-01
    709948800,   // 1992-07-01
    741484800,   // 1993-07-01
    773020800,   // 1994-07-01
    820454400,   // 1996-01-01
    867715200,   // 1997-07-01
    915148800,   // 1999-01-01
    1136073600,  // 2006-01-01
    1230768000,  // 2009-01-01
    1341100800,  // 2012-07-01
    1435708800,  // 2015-07-01
    1483228800,  // 2017-01-01
};
inline constexpr int leap_seconds = static_cast<int>(sizeof(leap_second_posix) / sizeof(leap_second_posix[0]));

}  // namespace detail

/// GPS − UTC in whole seconds at GPS seconds since the epoch (0 before the first leap second,
/// 18 from 2017-01-01). Throws std::invalid_argument for a non-finite time.
inline int gps_minus_utc(double gps_seconds_since_epoch) {
  if (!detail::is_finite(gps_seconds_since_epoch)) {  // (a bit test: holds under -ffast-math too)
    throw std::invalid_argument("hamilton::gps_minus_utc: GPS time " + std::to_string(gps_seconds_since_epoch) +
                                " s is not a finite time");
  }
  int n = 0;
  // The k-th leap second takes effect at GPS time posix_k − epoch + k (GPS − UTC is k from there).
  while (n < detail::leap_seconds &&
         gps_seconds_since_epoch >= detail::leap_second_posix[n] - gps_epoch_posix + static_cast<double>(n + 1)) {
    ++n;
  }
  return n;
}

/// UTC as POSIX time of GPS seconds since the epoch. During a leap second (23:59:60, which POSIX
/// time cannot name) it holds 00:00:00 of the next day, so that the result never decreases.
inline double gps_to_posix_utc(double gps_seconds_since_epoch) {
  const int n = gps_minus_utc(gps_seconds_since_epoch);
  const double posix = gps_seconds_since_epoch + gps_epoch_posix - static_cast<double>(n);
  return (n < detail::leap_seconds && posix > detail::leap_second_posix[n]) ? detail::leap_second_posix[n] : posix;
}

/// GPS seconds since the epoch of UTC as POSIX time. Throws std::invalid_argument for a non-finite
/// time.
inline double posix_utc_to_gps(double posix_seconds) {
  if (!detail::is_finite(posix_seconds)) {
    throw std::invalid_argument("hamilton::posix_utc_to_gps: POSIX time " + std::to_string(posix_seconds) +
                                " s is not a finite time");
  }
  int n = 0;
  while (n < detail::leap_seconds && posix_seconds >= detail::leap_second_posix[n]) ++n;
  return posix_seconds - gps_epoch_posix + static_cast<double>(n);
}

/// Unwrap GPS week rollovers in a run of seconds of week, in place: where a time is more than half
/// a week below the one before it, 604 800 s are added to it and to every later one. Returns how
/// many rollovers it unwrapped.
inline int unwrap_week_rollover(double* seconds_of_week, std::size_t n) {
  int rollovers = 0;
  double offset = 0;
  for (std::size_t i = 1; i < n; ++i) {
    double t = seconds_of_week[i] + offset;
    if (t < seconds_of_week[i - 1] - gps_week_seconds / 2) {
      offset += gps_week_seconds;
      t += gps_week_seconds;
      ++rollovers;
    }
    seconds_of_week[i] = t;
  }
  return rollovers;
}

}  // namespace hamilton
