// Tests of hamilton/gps_time.hpp: dates worked by hand (the GPS epoch, the last leap second,
// week 2048), the leap-second table against the days counted from the calendar, the round trips,
// the monotony across each leap second, LAS's adjusted standard time, the week rollover.
#include <hamilton/gps_time.hpp>

#include "support/tolerance.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

// Days from 1970-01-01 to y-m-d (proleptic Gregorian), counted independently of the table.
long days_from_civil(int y, int m, int d) {
  long days = 0;
  for (int year = 1970; year < y; ++year) days += (year % 4 == 0 && (year % 100 != 0 || year % 400 == 0)) ? 366 : 365;
  const int month_days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  for (int month = 1; month < m; ++month) {
    days += month_days[month - 1] + ((month == 2 && y % 4 == 0 && (y % 100 != 0 || y % 400 == 0)) ? 1 : 0);
  }
  return days + d - 1;
}

double posix(int y, int m, int d) { return 86400.0 * static_cast<double>(days_from_civil(y, m, d)); }

}  // namespace

TEST_CASE("GPS time: the epoch, the last leap second, week 2048, by hand", "[gps_time]") {
  CHECK(hamilton::gps_epoch_posix == posix(1980, 1, 6));
  CHECK(hamilton::gps_to_posix_utc(0) == posix(1980, 1, 6));
  CHECK(hamilton::gps_minus_utc(0) == 0);
  // 2017-01-01 00:00:00 UTC: 18 leap seconds, GPS week 1930 and 18 s.
  const double g = hamilton::posix_utc_to_gps(posix(2017, 1, 1));
  CHECK(g == posix(2017, 1, 1) - posix(1980, 1, 6) + 18);
  const hamilton::GpsWeekTime w = hamilton::to_gps_week(g);
  CHECK(w.week == 1930);
  CHECK(w.seconds == 18);
  CHECK(hamilton::gps_minus_utc(g) == 18);
  CHECK(hamilton::gps_minus_utc(g - 1.5) == 17);
  // Week 2048 (the second 10-bit rollover, 2019-04-07) is counted on, not wrapped.
  const hamilton::GpsWeekTime w2 = hamilton::to_gps_week(hamilton::posix_utc_to_gps(posix(2019, 4, 7)));
  CHECK(w2.week == 2048);
  CHECK(w2.seconds == 18);
  CHECK(hamilton::gps_seconds(2048, 18.0) == hamilton::posix_utc_to_gps(posix(2019, 4, 7)));
  // LAS adjusted standard GPS time.
  CHECK(hamilton::to_adjusted_standard_gps_time(1e9) == 0);
  CHECK(hamilton::from_adjusted_standard_gps_time(-5.5) == 1e9 - 5.5);
  CHECK_THROWS_AS(hamilton::gps_minus_utc(std::nan("")), std::invalid_argument);
  CHECK_THROWS_WITH(hamilton::posix_utc_to_gps(INFINITY), Catch::Contains("hamilton::posix_utc_to_gps"));
}

TEST_CASE("GPS time: every leap second of the table on its calendar date, UTC never decreases across it",
          "[gps_time]") {
  const int dates[18][3] = {{1981, 7, 1}, {1982, 7, 1}, {1983, 7, 1}, {1985, 7, 1}, {1988, 1, 1}, {1990, 1, 1},
                            {1991, 1, 1}, {1992, 7, 1}, {1993, 7, 1}, {1994, 7, 1}, {1996, 1, 1}, {1997, 7, 1},
                            {1999, 1, 1}, {2006, 1, 1}, {2009, 1, 1}, {2012, 7, 1}, {2015, 7, 1}, {2017, 1, 1}};
  for (int k = 0; k < 18; ++k) {
    const double boundary = posix(dates[k][0], dates[k][1], dates[k][2]);
    INFO("leap second " << k + 1);
    CHECK(hamilton::detail::leap_second_posix[k] == boundary);
    const double g = hamilton::posix_utc_to_gps(boundary);  // 00:00:00 UTC, after the leap second
    CHECK(hamilton::gps_minus_utc(g) == k + 1);
    CHECK(hamilton::gps_minus_utc(g - 1) == k);  // 23:59:60
    // 23:59:59.5, 23:59:60.0, 23:59:60.5, 00:00:00.5: never decreasing, the leap second held at 00:00:00.
    const double u0 = hamilton::gps_to_posix_utc(g - 1.5), u1 = hamilton::gps_to_posix_utc(g - 1);
    const double u2 = hamilton::gps_to_posix_utc(g - 0.5), u3 = hamilton::gps_to_posix_utc(g + 0.5);
    CHECK(u0 == boundary - 0.5);
    CHECK(u1 == boundary);
    CHECK(u2 == boundary);
    CHECK(u3 == boundary + 0.5);
  }
}

TEST_CASE("GPS time: round trips over 1980-2030, week and seconds, UTC", "[gps_time]") {
  std::mt19937_64 g(21);
  std::uniform_real_distribution<double> U(0, posix(2030, 1, 1) - posix(1980, 1, 6));
  for (int i = 0; i < 100000; ++i) {
    const double t = std::floor(U(g) * 1000) / 1000;  // milliseconds, as survey times are
    const hamilton::GpsWeekTime w = hamilton::to_gps_week(t);
    REQUIRE(w.seconds >= 0);
    REQUIRE(w.seconds < 604800);
    REQUIRE(std::abs(hamilton::gps_seconds(w.week, w.seconds) - t) <= 1e-6);
    const double u = hamilton::gps_to_posix_utc(t);
    if (hamilton::gps_minus_utc(t) == hamilton::gps_minus_utc(t + 1)) {  // (not in a leap second)
      REQUIRE(std::abs(hamilton::posix_utc_to_gps(u) - t) <= 1e-6);
    }
  }
}

TEST_CASE("GPS time: a week rollover in seconds of week unwrapped", "[gps_time]") {
  std::vector<double> t = {604799.990, 604799.995, 0.000, 0.005, 302400.0, 604799.0, 1.0};
  CHECK(hamilton::unwrap_week_rollover(t.data(), t.size()) == 2);
  CHECK_THAT(t[2], hamilton_test::within_abs(604800.0, 1e-9));
  CHECK_THAT(t[4], hamilton_test::within_abs(907200.0, 1e-9));
  CHECK_THAT(t[6], hamilton_test::within_abs(1209601.0, 1e-9));
  for (std::size_t i = 1; i < t.size(); ++i) CHECK(t[i] > t[i - 1]);
  std::vector<double> none = {10.0, 5.0, 20.0};  // a drop of less than half a week is not a rollover
  CHECK(hamilton::unwrap_week_rollover(none.data(), none.size()) == 0);
  CHECK(none[1] == 5.0);
}
