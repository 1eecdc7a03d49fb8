// The seed's quaternion algebra and its 4×4 product matrices, printed.
#include <hamilton/hamilton.hpp>

#include <iostream>

int main() {
  using hamilton::Quaterniond;
  const Quaterniond i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
  std::cout << "Hamilton's rules (scalar first, (w; x, y, z)):\n"
            << "  i*i = " << i * i << "   j*j = " << j * j << "   k*k = " << k * k << "   i*j*k = " << i * j * k
            << "\n  i*j = " << i * j << "   j*i = " << j * i << "\n  j*k = " << j * k << "   k*i = " << k * i
            << "\n\n";

  const Quaterniond a(1, 2, 3, 4), b(0.5, -1, 0.25, 2);
  std::cout << "a = " << a << ", b = " << b << "\n"
            << "a b = " << a * b << "\nb a = " << b * a << "   (not commutative)\n"
            << "a* = " << a.conjugate() << ", |a|^2 = " << a.squared_norm() << ", a a* = " << a * a.conjugate()
            << "\na^-1 = " << a.inverse() << ", a a^-1 = " << a * a.inverse() << "\n"
            << "a . b = " << hamilton::dot(a, b) << "\n\n";

  const Eigen::IOFormat fmt(4, 0, "  ", "\n", "    [", "]");
  std::cout << "C_a (left product matrix), so that a b = C_a b:\n" << hamilton::left_matrix(a).format(fmt) << "\n"
            << "C-bar_b (right product matrix), so that a b = C-bar_b a:\n"
            << hamilton::right_matrix(b).format(fmt) << "\n"
            << "C_a b     = " << (hamilton::left_matrix(a) * b.coeffs()).transpose() << "\n"
            << "C-bar_b a = " << (hamilton::right_matrix(b) * a.coeffs()).transpose() << "\n\n";

  const Quaterniond q = a.normalized();
  std::cout << "For the unit q = a/|a| = " << q << ":\n"
            << "C-bar_q^T C_q = diag(1, R(q)):\n"
            << (hamilton::right_matrix(q).transpose() * hamilton::left_matrix(q)).format(fmt) << "\n"
            << "R(q):\n" << hamilton::to_rotation_matrix(q).format(fmt) << "\n";
  return 0;
}
