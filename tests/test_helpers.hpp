// Shared test helpers.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace jumpsim::testing {

// Element-wise |a − b| ≤ tol, reporting the first offending entry.
template <class A, class B>
::testing::AssertionResult expect_near(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b,
                                       double tol) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure() << "shape mismatch";
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      if (!(std::abs(a(i, j) - b(i, j)) <= tol))
        return ::testing::AssertionFailure() << "entry (" << i << "," << j << "): " << a(i, j)
                                             << " vs " << b(i, j) << ", tol " << tol;
  return ::testing::AssertionSuccess();
}

// The whole content of a file ("" if it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string source_path(const std::string& rel) {
  return std::string(JUMPSIM_SOURCE_DIR) + "/" + rel;
}

}  // namespace jumpsim::testing
