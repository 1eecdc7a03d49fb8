// hamilton/sensor_returns.hpp — a scanner's returns in its own frame, read from the two plain
// formats hamilton-georeference takes besides LAS and Optech CSD (docs/command_line.md):
//
//   binary: little-endian records of four IEEE doubles, 32 bytes: time (seconds, the
//           trajectory's time base), x, y, z (metres, sensor frame); no header;
//   CSV:    a header line naming the columns, comma-separated; the columns named time, x, y and z
//           (any order, names trimmed and matched without case) are the return, every other
//           column is carried through as text. A field may be quoted as RFC 4180 has it (as R's
//           write.csv and spreadsheets write them): "a, ""b""" is the text a, "b"; blanks
//           around the quotes are allowed; a quoted field does not span lines. Lines end in
//           LF or CR LF; empty lines are skipped.
//
// Both stream the file in blocks (memory bounded whatever its size) and check every record,
// throwing std::runtime_error that names the file and the record (counted from 0; for CSV also
// the line, counted from 1): a missing or unreadable file, a binary size that is not a whole
// number of records, a CSV without a header naming time, x, y and z, a line with another number
// of fields than the header, a quote not closed on its line or followed by text before the
// next comma, a field of the four that is not a number (the whole field, spaces around it
// allowed), a time or coordinate that is not finite, a line over 1 MiB.
#pragma once

#include <hamilton/core/scalar.hpp>
#include <hamilton/sbet.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <deque>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hamilton {

/// One return in the sensor frame at the sensor's time.
struct SensorReturn {
  double time = 0;                                  ///< seconds, the trajectory's time base
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< sensor frame, metres
};

/// The columns of a CSV returns file, from its header line.
struct CsvReturnsHeader {
  std::vector<std::string> names;                  ///< every column's name, trimmed, in order
  std::size_t time = 0;                            ///< the position of the time column in names
  std::size_t x = 0;                               ///< the position of the x column in names
  std::size_t y = 0;                               ///< the position of the y column in names
  std::size_t z = 0;                               ///< the position of the z column in names
  std::vector<std::size_t> extra;                  ///< the positions of the others, in order
  std::vector<std::string> extra_names() const {  ///< the names of the others, in order
    std::vector<std::string> out;
    for (const std::size_t k : extra) out.push_back(names[k]);
    return out;
  }
};

namespace detail {

[[noreturn]] inline void returns_fail(const std::string& reader, const std::string& path, const std::string& what) {
  throw std::runtime_error("hamilton::" + reader + ": " + path + ": " + what);
}

/// s without leading and trailing spaces and tabs.
inline std::string_view trim_view(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

/// The fields of a line split at commas, into fields, with RFC 4180's quoting undone: a field
/// whose first character other than a blank is " holds the text up to the closing " ("" inside
/// standing for one "), blanks allowed after it. The fields view the line, or for a quoted field
/// with "" inside, a string kept in unescaped. Returns nullptr, or what is wrong: a quote not
/// closed on the line, or text between a closing quote and the next comma.
inline const char* split_fields(std::string_view line, std::vector<std::string_view>& fields,
                                std::deque<std::string>& unescaped) {
  fields.clear();
  unescaped.clear();
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  for (std::size_t i = 0;;) {
    std::size_t open = i;
    while (open < line.size() && blank(line[open])) ++open;
    if (open == line.size() || line[open] != '"') {  // unquoted: up to the next comma
      const std::size_t comma = line.find(',', i);
      fields.push_back(line.substr(i, comma == std::string_view::npos ? std::string_view::npos : comma - i));
      if (comma == std::string_view::npos) return nullptr;
      i = comma + 1;
      continue;
    }
    std::size_t close = open + 1;
    bool doubled = false;
    for (;; close += 2, doubled = true) {
      close = line.find('"', close);
      if (close == std::string_view::npos) return "a quoted field is not closed on its line";
      if (close + 1 == line.size() || line[close + 1] != '"') break;
    }
    std::string_view text = line.substr(open + 1, close - open - 1);
    if (doubled) {
      std::string& u = unescaped.emplace_back();
      for (std::size_t k = 0; k < text.size(); ++k) {
        u += text[k];
        if (text[k] == '"') ++k;  // "" stands for one "
      }
      text = u;
    }
    fields.push_back(text);
    std::size_t after = close + 1;
    while (after < line.size() && blank(line[after])) ++after;
    if (after == line.size()) return nullptr;
    if (line[after] != ',') return "text follows a quoted field's closing quote";
    i = after + 1;
  }
}

/// A whole field as a double (spaces around it allowed); false if it is not one.
inline bool parse_double(std::string_view field, double& value) {
  field = trim_view(field);
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);  // from_chars takes no '+'
  if (field.empty()) return false;
  const auto r = std::from_chars(field.data(), field.data() + field.size(), value);
  return r.ec == std::errc() && r.ptr == field.data() + field.size();
}

/// The header of a CSV returns file from its first line.
inline CsvReturnsHeader csv_returns_header(std::string_view line, const std::string& path) {
  CsvReturnsHeader h;
  std::vector<std::string_view> fields;
  std::deque<std::string> unescaped;
  if (const char* wrong = split_fields(line, fields, unescaped)) {
    returns_fail("read_csv_returns", path, "line 1: " + std::string(wrong));
  }
  const std::size_t none = fields.size();
  std::size_t found[4] = {none, none, none, none};
  const char* wanted[4] = {"time", "x", "y", "z"};
  for (std::size_t k = 0; k < fields.size(); ++k) {
    std::string name(trim_view(fields[k]));
    std::string lower = name;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    bool core = false;
    for (int j = 0; j < 4; ++j) {
      if (lower == wanted[j]) {
        if (found[j] != none) returns_fail("read_csv_returns", path, "line 1 names column " + lower + " twice");
        found[j] = k;
        core = true;
      }
    }
    if (!core) h.extra.push_back(k);
    h.names.push_back(std::move(name));
  }
  for (int j = 0; j < 4; ++j) {
    if (found[j] == none) {
      returns_fail("read_csv_returns", path,
                   "line 1 is not a header naming the columns time, x, y and z (no column " + std::string(wanted[j]) +
                       ")");
    }
  }
  h.time = found[0];
  h.x = found[1];
  h.y = found[2];
  h.z = found[3];
  return h;
}

/// Parses the complete lines of text[0, n) (each ending in '\n') as CSV rows; `line` counts lines
/// read so far (the header is line 1), `record` rows. Rows go to returns and their extra fields,
/// as text, to extra (extra_count a row).
inline void csv_returns_rows(const char* text, std::size_t n, const CsvReturnsHeader& h, const std::string& path,
                             std::size_t& line, std::size_t& record, std::vector<SensorReturn>& returns,
                             std::vector<std::string>& extra) {
  std::vector<std::string_view> fields;
  std::deque<std::string> unescaped;
  for (std::size_t start = 0; start < n;) {
    const std::size_t end = static_cast<std::size_t>(static_cast<const char*>(std::memchr(text + start, '\n', n - start)) - text);
    std::string_view row(text + start, end - start);
    start = end + 1;
    ++line;
    if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
    if (trim_view(row).empty()) continue;
    const char* wrong = split_fields(row, fields, unescaped);
    const std::string where = "line " + std::to_string(line) + " (record " + std::to_string(record) + ")";
    if (wrong != nullptr) returns_fail("read_csv_returns", path, where + ": " + wrong);
    if (fields.size() != h.names.size()) {
      returns_fail("read_csv_returns", path,
                   where + " has " + std::to_string(fields.size()) + " fields, the header " + std::to_string(h.names.size()));
    }
    SensorReturn r;
    const std::size_t at[4] = {h.time, h.x, h.y, h.z};
    double v[4];
    for (int j = 0; j < 4; ++j) {
      if (!parse_double(fields[at[j]], v[j]) || !is_finite(v[j])) {
        returns_fail("read_csv_returns", path,
                     where + ": column " + h.names[at[j]] + " is not a finite number: \"" + std::string(fields[at[j]]) + "\"");
      }
    }
    r.time = v[0];
    r.point = Eigen::Vector3d(v[1], v[2], v[3]);
    returns.push_back(r);
    for (const std::size_t k : h.extra) extra.emplace_back(fields[k]);
    ++record;
  }
}

}  // namespace detail

/// text as one CSV field that read_csv_returns_blocks gives back as text: as it is, or quoted
/// (RFC 4180, " doubled) where it holds a comma, a quote or a line break (a field with a line
/// break is valid CSV, but that reader takes no quoted line breaks).
inline std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char c : text) {
    out += c;
    if (c == '"') out += '"';
  }
  return out += '"';
}

/// Streams a binary returns file (see the header) to block(returns, n) in blocks of up to 65 536.
/// Throws std::runtime_error naming the file and the record (see the header).
inline void read_binary_returns_blocks(const std::string& path,
                                       const std::function<void(const SensorReturn*, std::size_t)>& block) {
  std::vector<SensorReturn> out;
  out.reserve(65536);
  detail::read_records(
      path, "hamilton::read_binary_returns", 4, [](std::size_t) {},
      [&](std::size_t index, const double* v) {
        for (int k = 0; k < 4; ++k) {
          if (!detail::is_finite(v[k])) {
            detail::returns_fail("read_binary_returns", path,
                                 "record " + std::to_string(index) + ": " + (k == 0 ? "time" : "coordinate") +
                                     " is not finite");
          }
        }
        SensorReturn r;
        r.time = v[0];
        r.point = Eigen::Vector3d(v[1], v[2], v[3]);
        out.push_back(r);
        if (out.size() == 65536) {
          block(out.data(), out.size());
          out.clear();
        }
      });
  if (!out.empty()) block(out.data(), out.size());
}

namespace detail {

/// read_csv_returns_blocks on an open stream (a file, or bytes in memory for the fuzzer); `path`
/// names it in errors.
inline void csv_returns_stream(std::FILE* f, const std::string& path,
                               const std::function<void(const CsvReturnsHeader&)>& header,
                               const std::function<void(const SensorReturn*, const std::string*, std::size_t)>& block) {
  constexpr std::size_t chunk = std::size_t(1) << 16, longest = std::size_t(1) << 20;
  std::vector<char> text;
  std::size_t used = 0, line = 0, record = 0;
  bool have_header = false, at_end = false;
  CsvReturnsHeader h;
  std::vector<SensorReturn> returns;
  std::vector<std::string> extra;
  while (!at_end) {
    text.resize(used + chunk);
    const std::size_t got = std::fread(text.data() + used, 1, chunk, f);
    if (got < chunk) {
      if (std::ferror(f)) returns_fail("read_csv_returns", path, "read error");
      at_end = true;
    }
    used += got;
    if (at_end && used > 0 && text[used - 1] != '\n') text[used++] = '\n';  // the last line, unterminated
    std::size_t complete = used;
    while (complete > 0 && text[complete - 1] != '\n') --complete;
    if (complete == 0 && used > longest) {
      returns_fail("read_csv_returns", path, "line " + std::to_string(line + 1) + " is over 1 MiB");
    }
    std::size_t begin = 0;
    if (!have_header && complete > 0) {
      const std::size_t end =
          static_cast<std::size_t>(static_cast<const char*>(std::memchr(text.data(), '\n', complete)) - text.data());
      std::string_view first(text.data(), end);
      if (!first.empty() && first.back() == '\r') first.remove_suffix(1);
      h = csv_returns_header(first, path);
      header(h);
      have_header = true;
      line = 1;
      begin = end + 1;
    }
    // Rows in blocks of up to 65 536.
    for (std::size_t s = begin; s < complete;) {
      std::size_t e = s, rows = 0;
      while (e < complete && rows < 65536) {
        e = static_cast<std::size_t>(static_cast<const char*>(std::memchr(text.data() + e, '\n', complete - e)) -
                                     text.data()) + 1;
        ++rows;
      }
      returns.clear();
      extra.clear();
      csv_returns_rows(text.data() + s, e - s, h, path, line, record, returns, extra);
      if (!returns.empty()) block(returns.data(), extra.data(), returns.size());
      s = e;
    }
    std::memmove(text.data(), text.data() + complete, used - complete);
    used -= complete;
  }
  if (!have_header) returns_fail("read_csv_returns", path, "empty: no header line naming time, x, y and z");
}

}  // namespace detail

/// Streams a CSV returns file (see the header): header(h) once, then block(returns, extra, n) in
/// blocks of up to 65 536 rows, extra holding each row's other columns as text, h.extra.size()
/// a row. Throws std::runtime_error naming the file, the line and the record (see the header).
inline void read_csv_returns_blocks(
    const std::string& path, const std::function<void(const CsvReturnsHeader&)>& header,
    const std::function<void(const SensorReturn*, const std::string*, std::size_t)>& block) {
  detail::BinaryFile file(path);
  if (file.f == nullptr) detail::returns_fail("read_csv_returns", path, "cannot open");
  detail::csv_returns_stream(file.f, path, header, block);
}

/// The header of a CSV returns file (its first line). Throws as read_csv_returns_blocks does.
inline CsvReturnsHeader read_csv_returns_header(const std::string& path) {
  detail::BinaryFile file(path);
  if (file.f == nullptr) detail::returns_fail("read_csv_returns", path, "cannot open");
  std::string line;
  for (int c; (c = std::fgetc(file.f)) != EOF && c != '\n';) {
    line += static_cast<char>(c);
    if (line.size() > (std::size_t(1) << 20)) detail::returns_fail("read_csv_returns", path, "line 1 is over 1 MiB");
  }
  if (line.empty() && std::feof(file.f)) {
    detail::returns_fail("read_csv_returns", path, "empty: no header line naming time, x, y and z");
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return detail::csv_returns_header(line, path);
}

}  // namespace hamilton
