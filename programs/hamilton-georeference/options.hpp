// hamilton-georeference's options: from the command line and, under them, from a configuration
// file of the same keys (`key = value` lines, `#` comments). Every bad option is a UsageError
// naming it (exit status 2).
#pragma once

#include <hamilton/core/scalar.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace georeference {

/// A command-line or configuration mistake (exit status 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class PointsFormat { binary, csv, las, optech_csd };
enum class Crs { utm, ecef, geodetic, enu };

struct Options {
  std::string trajectory, points, output, config;
  PointsFormat format = PointsFormat::binary;
  bool format_given = false;
  double boresight[3] = {0, 0, 0};  // roll, pitch, yaw, degrees
  bool boresight_given = false;
  double lever_arm[3] = {0, 0, 0};  // metres, body frame
  double time_offset = 0;           // s: INS time = sensor time + δt
  Crs crs = Crs::utm;
  int zone = 0;  // 0: from the trajectory's first epoch
  bool north = true;
  double enu_origin[3] = {0, 0, 0};  // degrees, degrees, metres
  bool slerp = false;
  int gps_week = -1;  // -1: times stay seconds of week
  bool drop_outside = false;
  unsigned threads = 0;  // 0: every hardware thread
  bool plus_wander = false;
  std::string uncertainty, smrmsg;
  bool help = false;
  bool progress = true;
};

/// The text of --help.
extern const char* const usage_text;

inline std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

/// A whole string as a finite double, or a UsageError naming the option.
inline double number(const std::string& option, const std::string& text) {
  const std::string t = trim(text);
  double v = 0;
  const char* first = t.data();
  if (!t.empty() && t[0] == '+') ++first;
  const auto r = std::from_chars(first, t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size() || !hamilton::detail::is_finite(v)) {
    throw UsageError(option + ": \"" + text + "\" is not a finite number");
  }
  return v;
}

/// k comma-separated numbers into out.
inline void numbers(const std::string& option, const std::string& text, double* out, std::size_t k) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const auto comma = text.find(',', start);
    parts.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (parts.size() != k) {
    throw UsageError(option + ": \"" + text + "\" is not " + std::to_string(k) + " comma-separated numbers");
  }
  for (std::size_t i = 0; i < k; ++i) out[i] = number(option, parts[i]);
}

inline int whole(const std::string& option, const std::string& text, int lo, int hi) {
  const double v = number(option, text);
  if (v != std::floor(v) || v < lo || v > hi) {
    throw UsageError(option + ": \"" + text + "\" is not a whole number from " + std::to_string(lo) + " to " +
                     std::to_string(hi));
  }
  return static_cast<int>(v);
}

/// Sets one option (key without the leading dashes) from its value.
inline void set_option(Options& o, const std::string& key, const std::string& value) {
  const std::string option = "--" + key;
  if (key == "trajectory") {
    o.trajectory = value;
  } else if (key == "points") {
    o.points = value;
  } else if (key == "output") {
    o.output = value;
  } else if (key == "points-format") {
    const std::string v = lower(value);
    if (v == "binary") o.format = PointsFormat::binary;
    else if (v == "csv") o.format = PointsFormat::csv;
    else if (v == "las") o.format = PointsFormat::las;
    else if (v == "optech-csd" || v == "csd") o.format = PointsFormat::optech_csd;
    else throw UsageError(option + ": \"" + value + "\" is not las, csv, binary or optech-csd");
    o.format_given = true;
  } else if (key == "boresight") {
    numbers(option, value, o.boresight, 3);
    o.boresight_given = true;
  } else if (key == "lever-arm") {
    numbers(option, value, o.lever_arm, 3);
  } else if (key == "time-offset") {
    o.time_offset = number(option, value);
  } else if (key == "crs") {
    const std::string v = lower(value);
    if (v == "utm") {
      o.crs = Crs::utm;
      o.zone = 0;
    } else if (v.rfind("utm:", 0) == 0 && v.size() >= 6 && (v.back() == 'n' || v.back() == 's')) {
      o.crs = Crs::utm;
      o.zone = whole(option, v.substr(4, v.size() - 5), 1, 60);
      o.north = v.back() == 'n';
    } else if (v == "ecef") {
      o.crs = Crs::ecef;
    } else if (v == "geodetic") {
      o.crs = Crs::geodetic;
    } else if (v.rfind("enu:", 0) == 0) {
      o.crs = Crs::enu;
      numbers(option, v.substr(4), o.enu_origin, 3);
      if (std::abs(o.enu_origin[0]) > 90) throw UsageError(option + ": the origin's latitude is beyond ±90°");
    } else {
      throw UsageError(option + ": \"" + value + "\" is not utm, utm:ZONE{N|S}, ecef, geodetic or enu:LAT,LON,H");
    }
  } else if (key == "interpolation") {
    const std::string v = lower(value);
    if (v != "spline" && v != "slerp") throw UsageError(option + ": \"" + value + "\" is not spline or slerp");
    o.slerp = v == "slerp";
  } else if (key == "gps-week") {
    o.gps_week = whole(option, value, 0, 100000);
  } else if (key == "outside") {
    const std::string v = lower(value);
    if (v != "fail" && v != "drop") throw UsageError(option + ": \"" + value + "\" is not fail or drop");
    o.drop_outside = v == "drop";
  } else if (key == "threads") {
    o.threads = static_cast<unsigned>(whole(option, value, 1, 1024));
  } else if (key == "wander") {
    const std::string v = lower(value);
    if (v != "minus" && v != "plus") throw UsageError(option + ": \"" + value + "\" is not minus or plus");
    o.plus_wander = v == "plus";
  } else if (key == "uncertainty") {
    o.uncertainty = value;
  } else if (key == "smrmsg") {
    o.smrmsg = value;
  } else {
    throw UsageError("unknown option " + option + " (hamilton-georeference --help lists them)");
  }
}

/// The options of a configuration file, under those already set on the command line (given).
inline void read_config(Options& o, const std::string& path, const std::map<std::string, bool>& given) {
  std::ifstream in(path);
  if (!in) throw UsageError("--config: cannot open " + path);
  std::string line;
  for (int number_of_line = 1; std::getline(in, line); ++number_of_line) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    if (trim(line).empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      throw UsageError(path + ", line " + std::to_string(number_of_line) + ": not a \"key = value\" line");
    }
    std::string key = lower(trim(line.substr(0, eq)));
    for (char& c : key) c = c == '_' ? '-' : c;
    if (key == "config" || key == "help") {
      throw UsageError(path + ", line " + std::to_string(number_of_line) + ": " + key + " cannot be set in a file");
    }
    if (given.count(key)) continue;  // the command line wins
    try {
      set_option(o, key, trim(line.substr(eq + 1)));
    } catch (const UsageError& e) {
      throw UsageError(path + ", line " + std::to_string(number_of_line) + ": " + e.what());
    }
  }
}

/// The options of a command line (--key value or --key=value), then of --config FILE.
inline Options parse_options(int argc, char** argv) {
  Options o;
  std::map<std::string, bool> given;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      o.help = true;
      return o;
    }
    if (a == "--no-progress") {
      o.progress = false;
      continue;
    }
    if (a.rfind("--", 0) != 0) throw UsageError("unexpected argument \"" + a + "\" (options start with --)");
    std::string key = a.substr(2), value;
    const auto eq = key.find('=');
    if (eq != std::string::npos) {
      value = key.substr(eq + 1);
      key.resize(eq);
    } else {
      if (i + 1 >= argc) throw UsageError("--" + key + " needs a value");
      value = argv[++i];
    }
    if (key == "config") {
      o.config = value;
    } else {
      set_option(o, key, value);
    }
    given[key] = true;
  }
  if (!o.config.empty()) read_config(o, o.config, given);
  if (o.points.empty()) throw UsageError("--points FILE is required");
  if (o.output.empty()) throw UsageError("--output FILE.las or FILE.csv is required");
  if (!o.format_given) {  // by the extension: .las, .csv, .csd; anything else binary
    const auto dot = o.points.find_last_of('.');
    const std::string ext = dot == std::string::npos ? "" : lower(o.points.substr(dot + 1));
    o.format = ext == "las" ? PointsFormat::las : ext == "csv" ? PointsFormat::csv
             : ext == "csd" ? PointsFormat::optech_csd : PointsFormat::binary;
  }
  if (!o.smrmsg.empty() && o.uncertainty.empty()) throw UsageError("--smrmsg needs --uncertainty BUDGET");
  if (o.trajectory.empty() && o.format != PointsFormat::optech_csd) {
    throw UsageError("--trajectory FILE.sbet is required (optional only with --points-format optech-csd)");
  }
  return o;
}

}  // namespace georeference
