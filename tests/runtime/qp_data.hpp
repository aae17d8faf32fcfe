// Test and benchmark helper: the CBF-QP sequences of tests/data/qp (copied from
// the shared benchmark set; format in tests/data/qp/README.md).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace ltl2cbf::testing {

struct QpStep {
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> A;
  Eigen::VectorXd b, f, xref;
};

struct QpSequence {
  int robots = 0, n = 0, m = 0;
  bool box = false;
  double umax = 0;
  std::vector<QpStep> steps;
  std::vector<int> rowptr, colidx;          ///< CSR pattern of A
  std::vector<std::vector<double>> values;  ///< per step, CSR values
};

/// Reads `path`; an empty sequence (no steps) when the file is missing or short.
/// `dense`: also build each step's A as a dense matrix (not for XL: 98 MB a step).
inline QpSequence load_qp_sequence(const std::string& path, bool dense = true) {
  QpSequence s;
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return s;
  std::vector<unsigned char> data;
  unsigned char buf[65536];
  for (std::size_t k; (k = std::fread(buf, 1, sizeof buf, file)) > 0;) data.insert(data.end(), buf, buf + k);
  std::fclose(file);
  std::size_t at = 0;
  auto read = [&](void* out, std::size_t bytes) {
    if (at + bytes > data.size()) return false;
    std::memcpy(out, data.data() + at, bytes);
    at += bytes;
    return true;
  };
  std::int32_t header[6];
  if (!read(header, sizeof header) || !read(&s.umax, 8)) return s;
  s.robots = header[0], s.n = header[1], s.m = header[2];
  const int nnz = header[3], steps = header[4];
  s.box = header[5] != 0;
  std::vector<std::int32_t> rowptr(static_cast<std::size_t>(s.m + 1)), colidx(static_cast<std::size_t>(nnz));
  if (!read(rowptr.data(), rowptr.size() * 4) || !read(colidx.data(), colidx.size() * 4)) return s;
  s.rowptr.assign(rowptr.begin(), rowptr.end());
  s.colidx.assign(colidx.begin(), colidx.end());
  for (int k = 0; k < steps; ++k) {
    QpStep st;
    std::vector<double> vals(static_cast<std::size_t>(nnz));
    st.b.resize(s.m);
    st.f.resize(s.n);
    st.xref.resize(s.n);
    if (!read(vals.data(), vals.size() * 8) || !read(st.b.data(), static_cast<std::size_t>(s.m) * 8) ||
        !read(st.f.data(), static_cast<std::size_t>(s.n) * 8) ||
        !read(st.xref.data(), static_cast<std::size_t>(s.n) * 8))
      return QpSequence{};
    if (dense) st.A = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>::Zero(s.m, s.n);
    for (int i = 0; i < s.m && dense; ++i)
      for (int j = s.rowptr[static_cast<std::size_t>(i)]; j < s.rowptr[static_cast<std::size_t>(i) + 1]; ++j)
        st.A(i, s.colidx[static_cast<std::size_t>(j)]) = vals[static_cast<std::size_t>(j)];
    s.values.push_back(std::move(vals));
    s.steps.push_back(std::move(st));
  }
  return s;
}

}  // namespace ltl2cbf::testing
