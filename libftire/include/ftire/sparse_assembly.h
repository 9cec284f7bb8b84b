#pragma once
// Assembly of a sparse matrix whose pattern repeats from call to call (the belt's Jacobians,
// DESIGN.md section 10): the first call sorts the triplets (setFromTriplets) and remembers where
// each triplet's value lands in the compressed storage; later calls with the same triplet
// positions in the same order only zero the values and add into them (O(nnz), no sort). A
// different triplet list falls back to a fresh setFromTriplets, so the result is always exact.
#include <Eigen/SparseCore>

#include <vector>

namespace ftire {

class TripletScatter {
 public:
  /// m = sum of the triplets (duplicates summed), rows x cols.
  void assemble(const std::vector<Eigen::Triplet<double>>& triplets, int rows, int cols,
                Eigen::SparseMatrix<double>& m);

 private:
  std::vector<int> rows_, cols_;  // the triplet positions of the remembered pattern
  std::vector<int> slot_;         // value index in the compressed matrix per triplet
  int n_rows_ = -1, n_cols_ = -1;
};

}  // namespace ftire
