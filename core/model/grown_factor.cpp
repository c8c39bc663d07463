#include "model/grown_factor.hpp"

namespace mfal::model {

GrownFactor::GrownFactor(Eigen::MatrixXd base)
    : base_(std::make_shared<const Eigen::MatrixXd>(std::move(base))), extra_rows_(0, base_->cols()),
      extra_cols_(base_->rows(), 0) {}

Eigen::VectorXd GrownFactor::times(const Eigen::VectorXd &g) const {
  const Eigen::Index n0 = base_rows(), m0 = base_cols();
  Eigen::VectorXd out(rows());
  out.head(n0).noalias() = *base_ * g.head(m0);
  out.tail(extra_rows_.rows()).noalias() = extra_rows_ * g.head(m0);
  out.noalias() += extra_cols_ * g.tail(extra_cols_.cols());
  return out;
}

Eigen::VectorXd GrownFactor::transpose_times(const Eigen::VectorXd &v) const {
  const Eigen::Index n0 = base_rows(), m0 = base_cols();
  Eigen::VectorXd out(cols());
  out.head(m0).noalias() = base_->transpose() * v.head(n0);
  out.head(m0).noalias() += extra_rows_.transpose() * v.tail(extra_rows_.rows());
  out.tail(extra_cols_.cols()).noalias() = extra_cols_.transpose() * v;
  return out;
}

// A row or column of a matrix with no columns or rows is not taken: its
// data pointer is null, and Eigen's block would offset it (undefined).
void GrownFactor::add_row(const Eigen::VectorXd &g) {
  const Eigen::Index m0 = base_cols();
  extra_rows_.conservativeResize(extra_rows_.rows() + 1, m0);
  if (m0 > 0) extra_rows_.row(extra_rows_.rows() - 1) = g.head(m0).transpose();
  extra_cols_.conservativeResize(extra_cols_.rows() + 1, Eigen::NoChange);
  if (extra_cols_.cols() > 0) extra_cols_.row(extra_cols_.rows() - 1) = g.tail(extra_cols_.cols()).transpose();
}

void GrownFactor::add_column(const Eigen::VectorXd &c) {
  extra_cols_.conservativeResize(Eigen::NoChange, extra_cols_.cols() + 1);
  if (extra_cols_.rows() > 0) extra_cols_.col(extra_cols_.cols() - 1) = c;
}

}  // namespace mfal::model
