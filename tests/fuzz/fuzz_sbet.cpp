// Fuzz harness: sbet.hpp's record checks and geodetic_trajectory.hpp on the records they accept.
// The bytes are SBET records of 17 little-endian doubles, as a file holds them (any bit pattern).
// Invariants: a record is accepted or refused with std::runtime_error naming it; an accepted one
// has finite fields, |latitude| ≤ π/2 and a time after the previous record's (after the week
// unwrapping); the accepted records' ECEF poses are finite unit quaternions and finite positions
// (wherever the positions are on Earth's scale), and a pose trajectory built from two or more
// of them either constructs or throws std::invalid_argument; no sanitizer finding.
#include <hamilton/geodetic_trajectory.hpp>
#include <hamilton/sbet.hpp>

#include "fuzz_support.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace hamilton_fuzz {

#define FUZZ_CHECK(c) ((c) ? (void)0 : hamilton_fuzz::fail(#c, __FILE__, __LINE__))

void harness(const std::uint8_t* data, std::size_t size) {
  Input in(data, size);
  hamilton::SbetReadOptions options;
  options.unwrap_week_rollover = in.index(2) == 0;
  options.require_increasing_time = in.index(4) != 0;
  hamilton::detail::RecordTimes times("fuzz.sbet", "hamilton::read_sbet", options);
  std::vector<hamilton::SbetRecord> records;
  double previous = -std::numeric_limits<double>::infinity();
  for (std::size_t index = 0; !in.empty() && index < 64; ++index) {
    double v[17];
    for (double& x : v) x = in.value<double>(index % 3 == 0 ? 1e6 : 2.0);
    v[0] = 345600 + 0.005 * static_cast<double>(index) + in.value<double>(0.01);  // mostly increasing times
    try {
      const hamilton::SbetRecord r = hamilton::detail::sbet_record(index, v, times);
      FUZZ_CHECK(hamilton::detail::is_finite(r.time) && std::abs(r.latitude) <= 1.5707963267948966);
      if (options.require_increasing_time) FUZZ_CHECK(r.time > previous);
      previous = r.time;
      records.push_back(r);
    } catch (const std::runtime_error& e) {
      FUZZ_CHECK(std::string(e.what()).find("record " + std::to_string(index)) != std::string::npos);
      break;  // (as the readers stop at the first bad record)
    }
  }
  if (records.empty()) return;
  // Positions on Earth's scale: the poses must then be finite.
  bool earthly = true;
  for (const hamilton::SbetRecord& r : records) earthly = earthly && std::abs(r.height) < 1e7;
  const hamilton::EcefPoses p = hamilton::to_ecef_poses(records);
  FUZZ_CHECK(p.times.size() == records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    const hamilton::Quaterniond& q = p.attitudes[i];
    if (std::abs(records[i].roll) < 1e6 && std::abs(records[i].pitch) < 1e6 && std::abs(records[i].heading) < 1e6 &&
        std::abs(records[i].wander) < 1e6) {
      FUZZ_CHECK(finite(q) && unit(q, 16.0));
    }
    if (earthly && std::abs(records[i].longitude) < 1e6) FUZZ_CHECK(p.positions[i].allFinite());
  }
  if (records.size() >= 2 && options.require_increasing_time && earthly) {
    try {
      const hamilton::PoseTrajectory<double> t = hamilton::ecef_pose_trajectory(records);
      (void)t.pose(records.front().time);
    } catch (const std::invalid_argument&) {
    }
  }
}

}  // namespace hamilton_fuzz
