// Prints the worst errors of hamilton and of Eigen's Geometry module on the same inputs
// (10^5 random + ~10^5 adversarial rotations, 10^5 SLERP pairs, Euler angles near and at
// lock and at random), as docs/accuracy.md's Markdown tables, in units of the type's epsilon.
//
//   accuracy_report                    print the tables
//   accuracy_report --check FILE       also hold FILE (docs/accuracy.md) to them: exit 1
//                                      if a row is missing there, if a measured figure
//                                      exceeds the bound FILE gives, if FILE's bound is not
//                                      the tests' bound, or, in the build FILE documents,
//                                      if a measured figure differs from FILE's (this
//                                      last with the document's 10^5 cases only)
//   accuracy_report --cases N ...      N random rotations and SLERP pairs instead of 10^5,
//                                      N/5 random Euler rotations per sequence instead of
//                                      20 000 (for the planted test of the check itself,
//                                      and CI's sanitizer pass: HAMILTON_TEST_ACCURACY_CASES)
//
// ctest runs it with --check in each build it is compiled for ("accuracy: …" tests).
#include <hamilton/hamilton.hpp>

#include "support/accuracy.hpp"
#include "support/euler_reference.hpp"
#include "support/slerp_reference.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace hamilton_test;

namespace {

// The builds whose figures docs/accuracy.md gives, figure for figure: its main table is
// GCC's optimised x86-64 baseline build (no FMA contraction, no -ffast-math) with Eigen
// 3.4.0; its -march=native table the same on an AVX-512 machine (the branch-free R → q
// kernel). Other builds are held to the bounds only (FMA moves figures by a few tenths).
#if defined(__GNUC__) && !defined(__clang__) && defined(__OPTIMIZE__) && defined(__x86_64__) && !defined(__FAST_MATH__)
constexpr bool gcc_optimised = true;
#else
constexpr bool gcc_optimised = false;
#endif
#if defined(__FMA__)
constexpr bool contracts = true;
#else
constexpr bool contracts = false;
#endif
constexpr bool eigen_340 = EIGEN_WORLD_VERSION == 3 && EIGEN_MAJOR_VERSION == 4 && EIGEN_MINOR_VERSION == 0;
constexpr bool documents_main_table = gcc_optimised && !contracts && eigen_340;
constexpr bool documents_native_table = gcc_optimised && HAMILTON_HAVE_AVX512VL_KERNELS != 0;
const char* const native_suffix = ", -march=native (AVX-512)";

struct Row {
  std::string label;
  double hamilton;
  double eigen;  // NaN where the row has no Eigen figure
  std::string bound;
  std::string eigen_note;  // printed after Eigen's figure
  bool exact;              // this build is the one the document gives the figures of
};

template <typename T>
Eigen::Quaternion<T> eig(const hamilton::Quaternion<T>& q) {
  return Eigen::Quaternion<T>(q.w(), q.x(), q.y(), q.z());
}
template <typename T>
hamilton::Quaternion<T> ham(const Eigen::Quaternion<T>& q) {
  return hamilton::Quaternion<T>(q.w(), q.x(), q.y(), q.z());
}

template <typename T>
void rotation_rows(const char* type, const std::vector<RotationCase>& cases, std::vector<Row>& rows) {
  using Q = hamilton::Quaternion<T>;
  using M = Mat3<T>;
  using V = Vec3<T>;
  auto h_to = [](const Q& q) { return hamilton::to_rotation_matrix(q); };
  auto e_to = [](const Q& q) { return M(eig(q).toRotationMatrix()); };
  auto h_from = [](const M& R) { return hamilton::from_rotation_matrix(R); };
  auto e_from = [](const M& R) { return ham(Eigen::Quaternion<T>(R)); };
  auto h_rot = [](const Q& q, const V& v) { return hamilton::rotate(q, v); };
  auto e_rot = [](const Q& q, const V& v) { return V(eig(q) * v); };
  const std::string t = std::string(" (") + type + ")";
  const bool x = documents_main_table;
  rows.push_back({"q → R, max abs entry error" + t, to_matrix_error<T>(cases, h_to), to_matrix_error<T>(cases, e_to), "3",
                  "", x});
  const FromMatrixError hf = from_matrix_error<T>(cases, h_from), ef = from_matrix_error<T>(cases, e_from);
  rows.push_back({"R → q, ‖q − q_ref‖∞" + t, hf.coefficients, ef.coefficients, "2", "", x});
  rows.push_back({"R → q, abs(‖q‖ − 1)" + t, hf.norm, ef.norm, "2", "", x});
  rows.push_back({"rotate, ‖v' − v'_ref‖∞ / ‖v‖" + t, rotate_error<T>(cases, h_rot), rotate_error<T>(cases, e_rot), "4",
                  "", x});
  const FromMatrixError hq = quaternion_round_trip_error<T>(cases, h_to, h_from);
  const FromMatrixError eq = quaternion_round_trip_error<T>(cases, e_to, e_from);
  rows.push_back({"q → R → q" + t, hq.coefficients, eq.coefficients, "2", "", x});
  rows.push_back({"R → q → R" + t, matrix_round_trip_error<T>(cases, h_to, h_from),
                  matrix_round_trip_error<T>(cases, e_to, e_from), "3", "", x});
}

// SLERP: worst ‖q − q_ref‖∞ over the pairs (t uniform in [0, 1], exact endpoints), and the
// norm error; Eigen's Quaternion::slerp on the same pairs and t (support/slerp_reference.hpp's
// slerp_errors, which test_slerp asserts).
template <typename T>
void slerp_rows(const char* type, std::size_t n, std::vector<Row>& rows) {
  const SlerpErrors h = slerp_errors<T>([](const auto& a, const auto& b, T t) { return hamilton::slerp(a, b, t); }, n);
  const SlerpErrors e = slerp_errors<T>([](const auto& a, const auto& b, T t) { return ham(eig(a).slerp(t, eig(b))); }, n);
  const std::string t = std::string(" (") + type + ")";
  rows.push_back({"slerp, ‖q − q_ref‖∞, angles 1e-12 … π" + t, h.worst, e.worst, "2", "", documents_main_table});
  rows.push_back({"slerp, abs(‖q‖ − 1)" + t, h.norm, e.norm, "2", "", documents_main_table});
}

// Euler angles: worst |R(angles) − R| over rotations near and at gimbal lock (where no lock
// is reported, and where one is: there the split rule drops the vanishing pair, so the row
// is the excess over lock_distance), and over random rotations, all twelve sequences;
// Eigen's R.eulerAngles on the same rotations.
void euler_rows(std::size_t n, std::vector<Row>& rows) {
  double h_near = 0, e_near = 0, h_locked = 0, e_locked = 0, h_rand = 0, e_rand = 0;
  std::mt19937_64 g(5);
  for (const hamilton::EulerSequence s : all_sequences()) {
    const auto l = letters(s);
    auto measure = [&](const hamilton::Quaterniond& q, double& h, double& e, double* h_lock, double* e_lock) {
      const Mat3L ref = reference_matrix(q);
      const hamilton::EulerAngles<double> r = hamilton::to_euler(s, q);
      const double err = in_eps<double>(max_abs_diff(product_of_elementary(s, r[0], r[1], r[2]), ref));
      const Eigen::Vector3d a = hamilton::to_rotation_matrix(q).eulerAngles(l[0], l[1], l[2]);
      const double eigen_err = in_eps<double>(max_abs_diff(product_of_elementary(s, a(0), a(1), a(2)), ref));
      if (r.gimbal_lock && h_lock != nullptr) {
        // The split rule (within 2 eps of the lock) moves R by up to lock_distance.
        const bool split = r[2] == 0 && r[1] == lock_value(s, proper(s) ? r[1] > 1 : r[1] > 0);
        *h_lock = std::max(*h_lock, err - (split ? in_eps<double>(r.lock_distance) : 0.0));
        *e_lock = std::max(*e_lock, eigen_err);
      } else {
        h = std::max(h, err);
        e = std::max(e, eigen_err);
      }
    };
    const std::size_t near = std::min<std::size_t>(400, n / 250 + 1);
    for (const hamilton::Quaterniond& q : near_lock_rotations(s, static_cast<int>(near), 63))
      measure(q, h_near, e_near, &h_locked, &e_locked);
    for (std::size_t k = 0; k < n / 5; ++k) measure(to<double>(haar_quaternion(g)), h_rand, e_rand, nullptr, nullptr);
  }
  const bool x = documents_main_table;
  rows.push_back({"Euler angles → R, abs(R(angles) − R), near lock, no lock reported, 12 sequences (double)", h_near,
                  e_near, "4", "", x});
  rows.push_back({"Euler angles → R, abs(R(angles) − R), lock reported (less lock_distance where split), 12 sequences (double)",
                  h_locked, e_locked, "3", " (no split)", x});
  rows.push_back({"Euler angles → R, abs(R(angles) − R), random rotations, 12 sequences (double)", h_rand, e_rand, "4",
                  "", x});
}

void print(const std::vector<Row>& rows, bool with_eigen) {
  if (with_eigen) {
    std::printf("| worst error, in eps | hamilton | Eigen %d.%d.%d | bound (tests) |\n|---|---|---|---|\n",
                EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
  } else {
    std::printf("| worst error, in eps | hamilton | bound (tests) |\n|---|---|---|\n");
  }
  for (const Row& r : rows) {
    if (with_eigen) {
      std::printf("| %s | %.2f | %.2f%s | %s |\n", r.label.c_str(), r.hamilton, r.eigen, r.eigen_note.c_str(),
                  r.bound.c_str());
    } else {
      std::printf("| %s | %.2f | %s |\n", r.label.c_str(), r.hamilton, r.bound.c_str());
    }
  }
  std::printf("\n");
}

/// The cells of every table row of the document, by its first cell.
std::map<std::string, std::vector<std::string>> table_rows(const char* path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "accuracy_report: cannot read %s\n", path);
    std::exit(2);
  }
  std::map<std::string, std::vector<std::string>> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 2 || line[0] != '|') continue;
    std::vector<std::string> cells;
    std::stringstream s(line.substr(1));
    std::string cell;
    while (std::getline(s, cell, '|')) {
      const std::size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
      cells.push_back(a == std::string::npos ? std::string() : cell.substr(a, b - a + 1));
    }
    if (!cells.empty()) out[cells[0]] = cells;
  }
  return out;
}

/// The leading number of a cell ("1.77 (no split)" → 1.77); NaN for none.
double number(const std::string& cell) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  return end == cell.c_str() ? std::nan("") : v;
}

/// The number of cases the document's figures are from.
constexpr std::size_t documented_cases = 100000;

/// Checks rows against the document at path; the figures themselves only where the build and
/// the number of cases are the document's (fewer cases: each still within its bound).
int check(const std::vector<Row>& rows, const char* path, bool documented_cases_drawn) {
  const auto doc = table_rows(path);
  int failures = 0;
  const auto fail = [&](const Row& r, const std::string& why) {
    std::printf("FAILED: %s: %s\n", r.label.c_str(), why.c_str());
    ++failures;
  };
  for (const Row& r : rows) {
    const auto it = doc.find(r.label);
    if (it == doc.end()) {
      fail(r, std::string("no such row in ") + path);
      continue;
    }
    const std::vector<std::string>& cells = it->second;
    const double bound = number(cells.back());
    char measured[64];
    std::snprintf(measured, sizeof measured, "%.2f", r.hamilton);
    if (!(bound == number(r.bound))) fail(r, "the document's bound " + cells.back() + " is not the tests' " + r.bound);
    if (!(r.hamilton <= bound)) fail(r, std::string("measured ") + measured + " eps exceeds the documented bound " + cells.back());
    if (r.exact && documented_cases_drawn) {
      // The figures of the build the document gives: equal to their two decimals.
      if (number(cells[1]) != number(measured))
        fail(r, std::string("measured ") + measured + ", the document says " + cells[1]);
      if (!std::isnan(r.eigen) && cells.size() == 4) {
        char eigen[64];
        std::snprintf(eigen, sizeof eigen, "%.2f", r.eigen);
        if (number(cells[2]) != number(eigen)) fail(r, std::string("Eigen measured ") + eigen + ", the document says " + cells[2]);
      }
    }
  }
  std::printf("%zu rows checked against %s (%s build): %d failed\n", rows.size(), path,
              documents_main_table ? "the documented" : (documents_native_table ? "the documented -march=native" : "another"),
              failures);
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const char* check_path = nullptr;
  std::size_t n_cases = documented_cases;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--check") == 0 && i + 1 < argc) {
      check_path = argv[++i];
    } else if (std::strcmp(argv[i], "--cases") == 0 && i + 1 < argc) {
      n_cases = static_cast<std::size_t>(std::strtoul(argv[++i], nullptr, 10));
    } else {
      std::fprintf(stderr, "usage: accuracy_report [--check docs/accuracy.md] [--cases N]\n");
      return 2;
    }
  }
  const std::vector<RotationCase> cases = rotation_cases(n_cases);
  std::vector<Row> rows;
  rotation_rows<double>("double", cases, rows);
  rotation_rows<float>("float", cases, rows);
  slerp_rows<double>("double", n_cases, rows);
  slerp_rows<float>("float", n_cases, rows);
  euler_rows(n_cases, rows);
  print(rows, true);
  // Where the build has the AVX-512 R → q kernel: the rows it moves, as the document's
  // -march=native table gives them.
  std::vector<Row> native;
  if (HAMILTON_HAVE_AVX512VL_KERNELS) {
    for (const Row& r : rows) {
      if (r.label.rfind("R → q", 0) == 0 || r.label.rfind("slerp", 0) == 0) {
        Row k = r;
        k.label += native_suffix;
        k.eigen = std::nan("");
        k.exact = documents_native_table;
        native.push_back(k);
      }
    }
    print(native, false);
  }
  std::printf("%zu rotations.\n", cases.size());
  if (check_path == nullptr) return 0;
  rows.insert(rows.end(), native.begin(), native.end());
  return check(rows, check_path, n_cases == documented_cases);
}
