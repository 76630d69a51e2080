#pragma once
// The TNLP adapter: Ipopt's view of a NonlinearProgram. Private to the backend.
#include <IpTNLP.hpp>

#include <Eigen/Core>

#include "catchopt/problems/nonlinear_program.hpp"

namespace catchopt::detail::ipopt {

/// Start point handed to Ipopt; multipliers only for a warm start.
struct StartPoint {
  Eigen::VectorXd x;
  bool has_multipliers = false;
  Eigen::VectorXd lambda, z_lower, z_upper;
};

/// What finalize_solution reports.
struct FinalPoint {
  Ipopt::SolverReturn status = Ipopt::UNASSIGNED;
  Eigen::VectorXd x, lambda, z_lower, z_upper;
  double objective = 0.0;
};

class NlpAdapter final : public Ipopt::TNLP {
 public:
  NlpAdapter(const NonlinearProgram& problem, StartPoint start);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g,
                         const Ipopt::Number* lambda, Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  const FinalPoint& finalPoint() const { return final_; }

 private:
  /// new_x from Ipopt: forget what was cached for the previous x.
  void newPoint(bool new_x);

  const NonlinearProgram& problem_;
  StartPoint start_;
  FinalPoint final_;
  int n_ = 0, m_ = 0;
  // Ipopt asks for f and grad f (and g and its Jacobian) at one x in separate
  // calls, sometimes more than once; these cache the values per x.
  bool have_f_ = false, have_grad_ = false, have_g_ = false;
  double f_ = 0.0;
  Eigen::VectorXd grad_, g_;
};

}  // namespace catchopt::detail::ipopt
