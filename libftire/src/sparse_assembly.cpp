// Repeated-pattern sparse assembly (ftire/sparse_assembly.h).
#include "ftire/sparse_assembly.h"

#include <algorithm>

namespace ftire {

void TripletScatter::assemble(const std::vector<Eigen::Triplet<double>>& t, int rows, int cols,
                              Eigen::SparseMatrix<double>& m) {
  bool same = rows == n_rows_ && cols == n_cols_ && t.size() == rows_.size() &&
              m.rows() == rows && m.cols() == cols && m.isCompressed();
  for (std::size_t k = 0; same && k < t.size(); ++k)
    same = t[k].row() == rows_[k] && t[k].col() == cols_[k];
  if (same) {
    double* values = m.valuePtr();
    std::fill(values, values + m.nonZeros(), 0.0);
    for (std::size_t k = 0; k < t.size(); ++k) values[slot_[k]] += t[k].value();
    return;
  }
  // a new pattern: build it, then find each triplet's slot in the compressed columns
  m.resize(rows, cols);
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  n_rows_ = rows;
  n_cols_ = cols;
  rows_.resize(t.size());
  cols_.resize(t.size());
  slot_.resize(t.size());
  const int* outer = m.outerIndexPtr();
  const int* inner = m.innerIndexPtr();
  for (std::size_t k = 0; k < t.size(); ++k) {
    rows_[k] = t[k].row();
    cols_[k] = t[k].col();
    const int* begin = inner + outer[cols_[k]];
    const int* end = inner + outer[cols_[k] + 1];
    slot_[k] = static_cast<int>(std::lower_bound(begin, end, rows_[k]) - inner);
  }
}

}  // namespace ftire
