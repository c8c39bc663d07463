// G = K_fu L_uu⁻ᵀ of a sparse GP (sparse_gp.hpp) as appended() grows it:
// the build's n0 × m0 block, shared by every model grown from that build,
// then the rows added since (over the build's columns) and the columns added
// since (over every row). Growing by a row or a column copies O(n k + k m)
// for k additions, never the n × m whole, so a campaign's model between
// refits costs O(n m) per new observation.
#pragma once

#include <Eigen/Core>

#include <memory>

namespace mfal::model {

class GrownFactor {
 public:
  GrownFactor() = default;
  explicit GrownFactor(Eigen::MatrixXd base);

  Eigen::Index rows() const { return base_rows() + extra_rows_.rows(); }
  Eigen::Index cols() const { return base_cols() + extra_cols_.cols(); }
  // The build's block (B's bulk is computed from it in one rank update).
  const Eigen::MatrixXd &base() const { return *base_; }

  Eigen::VectorXd times(const Eigen::VectorXd &g) const;            // G g
  Eigen::VectorXd transpose_times(const Eigen::VectorXd &v) const;  // Gᵀ v
  void add_row(const Eigen::VectorXd &g);     // cols() values
  void add_column(const Eigen::VectorXd &c);  // rows() values

 private:
  Eigen::Index base_rows() const { return base_ ? base_->rows() : 0; }
  Eigen::Index base_cols() const { return base_ ? base_->cols() : 0; }

  std::shared_ptr<const Eigen::MatrixXd> base_;
  Eigen::MatrixXd extra_rows_;  // (rows() - n0) × m0
  Eigen::MatrixXd extra_cols_;  // rows() × (cols() - m0)
};

}  // namespace mfal::model
