// The TNLP adapter: forwards Ipopt's callbacks to the NonlinearProgram.
#include "ipopt_adapter.hpp"

#include <exception>

namespace catchopt::detail::ipopt {

using Ipopt::Index;
using Ipopt::Number;
using ConstMap = Eigen::Map<const Eigen::VectorXd>;
using Map = Eigen::Map<Eigen::VectorXd>;

namespace {
// The first `count` entries of a pattern in Ipopt's triplet form (Ipopt's
// structure call of eval_jac_g and eval_h, values == nullptr).
void copyPattern(const SparsityPattern& pattern, Index count, Index* iRow, Index* jCol) {
  for (Index k = 0; k < count; ++k) {
    iRow[k] = pattern.rows[static_cast<std::size_t>(k)];
    jCol[k] = pattern.cols[static_cast<std::size_t>(k)];
  }
}

// Ipopt asks for f, grad f and g at the same x more than once: each is
// evaluated on the first call after newPoint() cleared its flag.
template <class Evaluate>
void evaluateOnce(bool& evaluated, Evaluate evaluate) {
  if (!evaluated) {
    evaluate();
    evaluated = true;
  }
}
}  // namespace

NlpAdapter::NlpAdapter(const NonlinearProgram& problem, StartPoint start)
    : problem_(problem), start_(std::move(start)), n_(problem.numVariables()), m_(problem.numConstraints()) {
  grad_.resize(n_);
  g_.resize(m_);
}

void NlpAdapter::newPoint(bool new_x) {
  if (new_x) have_f_ = have_grad_ = have_g_ = false;
}

bool NlpAdapter::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = n_;
  m = m_;
  nnz_jac_g = problem_.jacobianStructure().size();
  nnz_h_lag = problem_.hessianStructure().size();
  index_style = TNLP::C_STYLE;
  return true;
}

bool NlpAdapter::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) {
  // kInfinity is Ipopt's nlp_upper_bound_inf (1e19): the bounds pass as they are.
  problem_.variableBounds(Map(x_l, n), Map(x_u, n));
  problem_.constraintBounds(Map(g_l, m), Map(g_u, m));
  return true;
}

bool NlpAdapter::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                                    bool init_lambda, Number* lambda) {
  if (init_x) Map(x, n) = start_.x;
  if (init_z || init_lambda) {
    if (!start_.has_multipliers) return false;  // only asked for with warm_start_init_point
    if (init_z) {
      Map(z_L, n) = start_.z_lower;
      Map(z_U, n) = start_.z_upper;
    }
    if (init_lambda) Map(lambda, m) = start_.lambda;
  }
  return true;
}

// A problem that throws (it should not) is an evaluation failure for Ipopt,
// which then reports an error status instead of unwinding through Fortran.
#define CATCHOPT_IPOPT_GUARD(body) \
  try {                            \
    body;                          \
    return true;                   \
  } catch (const std::exception&) { \
    return false;                  \
  }

bool NlpAdapter::eval_f(Index n, const Number* x, bool new_x, Number& obj_value) {
  newPoint(new_x);
  CATCHOPT_IPOPT_GUARD({
    evaluateOnce(have_f_, [&] { f_ = problem_.objective(ConstMap(x, n)); });
    obj_value = f_;
  })
}

bool NlpAdapter::eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) {
  newPoint(new_x);
  CATCHOPT_IPOPT_GUARD({
    evaluateOnce(have_grad_, [&] { problem_.objectiveGradient(ConstMap(x, n), grad_); });
    Map(grad_f, n) = grad_;
  })
}

bool NlpAdapter::eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) {
  newPoint(new_x);
  CATCHOPT_IPOPT_GUARD({
    evaluateOnce(have_g_, [&] { problem_.constraints(ConstMap(x, n), g_); });
    Map(g, m) = g_;
  })
}

bool NlpAdapter::eval_jac_g(Index n, const Number* x, bool new_x, Index /*m*/, Index nele_jac, Index* iRow,
                            Index* jCol, Number* values) {
  if (values == nullptr) {
    copyPattern(problem_.jacobianStructure(), nele_jac, iRow, jCol);
    return true;
  }
  newPoint(new_x);
  CATCHOPT_IPOPT_GUARD(problem_.jacobianValues(ConstMap(x, n), Map(values, nele_jac)))
}

bool NlpAdapter::eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m, const Number* lambda,
                        bool /*new_lambda*/, Index nele_hess, Index* iRow, Index* jCol, Number* values) {
  if (values == nullptr) {
    copyPattern(problem_.hessianStructure(), nele_hess, iRow, jCol);
    return true;
  }
  newPoint(new_x);
  CATCHOPT_IPOPT_GUARD(problem_.hessianValues(ConstMap(x, n), obj_factor, ConstMap(lambda, m), Map(values, nele_hess)))
}

#undef CATCHOPT_IPOPT_GUARD

void NlpAdapter::finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L,
                                   const Number* z_U, Index m, const Number* /*g*/, const Number* lambda,
                                   Number obj_value, const Ipopt::IpoptData* /*ip_data*/,
                                   Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) {
  final_.status = status;
  final_.objective = obj_value;
  if (x != nullptr) final_.x = ConstMap(x, n);
  if (z_L != nullptr) final_.z_lower = ConstMap(z_L, n);
  if (z_U != nullptr) final_.z_upper = ConstMap(z_U, n);
  if (lambda != nullptr) final_.lambda = ConstMap(lambda, m);
}

}  // namespace catchopt::detail::ipopt
