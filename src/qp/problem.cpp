#include "afmpc/qp/problem.hpp"

namespace afmpc::qp {

Problem Problem::sized(int num_variables, int num_constraints) {
  Problem p;
  p.hessian = Eigen::MatrixX<Real>::Zero(num_variables, num_variables);
  p.gradient = Eigen::VectorX<Real>::Zero(num_variables);
  p.constraint_matrix = Eigen::MatrixX<Real>::Zero(num_constraints, num_variables);
  p.constraint_lower = Eigen::VectorX<Real>::Constant(num_constraints, -kInfinity);
  p.constraint_upper = Eigen::VectorX<Real>::Constant(num_constraints, kInfinity);
  p.variable_lower = Eigen::VectorX<Real>::Constant(num_variables, -kInfinity);
  p.variable_upper = Eigen::VectorX<Real>::Constant(num_variables, kInfinity);
  return p;
}

}  // namespace afmpc::qp
