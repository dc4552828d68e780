// Integrator::etdrk4 and exprk4: exponential Runge-Kutta methods (Cox and Matthews' ETDRK4, J.
// Comput. Phys. 176, 2002; Hochbruck and Ostermann's method of stiff order 4, SIAM J. Numer.
// Anal. 43, 2005) with the joint servos' linear part taken exactly.
//
// The state splits in two. The inner part w = (ζ, z), the velocities and (when the inputs say
// so) the servos' rate-error integrals z, obeys ẇ = A w + N(w, x) with the linear operator
// declared at the step's start (JointDamping: u_(6+j) = −d_j (φ̇_j − c z_j) + …, ż_j = −φ̇_j + …):
//   A (ζ, z) = (−M⁻¹ S D (Sᵀ ζ − c z), −E Sᵀ ζ),
// M the mass matrix where it was built (below), S the selector of the joint rates in ζ, D = diag(d)
// and E the selector of the damped joints. With √D (Sᵀ M⁻¹ S) √D = Q Λ Qᵀ, W = M⁻¹ S √D Q and the
// modal coordinates p = Qᵀ √D Sᵀ ζ, s = Qᵀ √D z, A = X Yᵀ with Yᵀ w = (p, s) and
//   X (α, β) = (W (c β − α), −√D⁺ Q α),
// and Yᵀ X is block diagonal: mode k's 2 × 2 block is [[−λ_k, c λ_k], [−1, 0]] (p_k's damping
// λ_k and its integral's restoring term, r̈ + λ ṙ + c λ r = 0). Any f(hA) = f(0) I + h X F(Z) Yᵀ
// with F(z) = (f(z) − f(0))/z and Z = h Yᵀ X, so each function of the method costs nj 2 × 2
// matrix functions, from the two eigenvalues of each block (Sylvester's formula). They are built
// at a step's start and kept over the steps after it while h, the damping declared and the
// configuration hold (linear_part_holds): A may be any fixed operator, what it leaves out of the
// stiff part being in N.
//
// The outer part x = (r_0, q, φ, and z when it is not inner) obeys ẋ = G ζ + N_x with G fixed
// over the step (ṙ_0 = v_0, φ̇ = Sᵀ ζ, q̇ = ½ [0; ω_0] ⊗ q_n with the step's start quaternion q_n).
// The method (its tableau below) runs on (x, w) with the operator [[0, G], [0, A]]: x moves by
// G y, y the same formulas' integrals of ζ (each function f replaced by h (f(z) − f(0))/z),
// plus the weights at z = 0 of N_x. Taking x by RK4's weights of the stages' ζ instead (etdrk4's
// first form) integrates the servo transients by Simpson's rule, and leaving z in N leaves its
// fast part (the integral of the transient) to the polynomial stages; both were measured to cost
// accuracy at h = T/2 (docs/simulation.md).
#include "exponential_rk.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "../dynamics/unchecked.hpp"
#include "uvms/math/tree_cholesky.hpp"

namespace uvms::detail {
namespace {

using Complex = std::complex<double>;

constexpr int kPhiOrders = 7;  // φ0 … φ6

// φ_k(z) = Σ_m z^m / (m + k)! for k = 0..6 (φ0 = e^z): for |z| < 2, φ6 by its series and the
// others by φ_(k−1) = z φ_k + 1/(k−1)!, which is stable downwards; else e^z and
// φ_k = (φ_(k−1) − 1/(k−1)!)/z upwards
void phi_functions(Complex z, Complex phi[kPhiOrders]) {
  constexpr int top = kPhiOrders - 1;
  if (std::abs(z) < 2.0) {
    Complex sum = 0.0, term = 1.0;  // z^m / (m + 6)!
    double factorial = 1.0;         // 6!
    for (int k = 2; k <= top; ++k) factorial *= k;
    term /= factorial;
    for (int m = 0; m < 24; ++m) {  // 2^24 / 30! < 1e-25
      sum += term;
      term *= z / static_cast<double>(m + top + 1);
    }
    phi[top] = sum;
    for (int k = top; k > 0; --k) {
      factorial /= k;  // (k − 1)!
      phi[k - 1] = z * phi[k] + 1.0 / factorial;
    }
    return;
  }
  phi[0] = std::exp(z);
  double inverse_factorial = 1.0;  // 1/(k − 1)!
  for (int k = 1; k < kPhiOrders; ++k) {
    phi[k] = (phi[k - 1] - inverse_factorial) / z;
    inverse_factorial /= static_cast<double>(k);
  }
}

// φ_k[μ1, μ2] = (φ_k(μ1) − φ_k(μ2))/(μ1 − μ2) for k = 0..5; where the points are close, the
// mean of φ_k' = φ_k − k φ_(k+1) over the segment by six-point Gauss-Legendre (exact to rounding
// for |μ1 − μ2| < 1/2)
void phi_divided_differences(Complex mu1, Complex mu2, Complex dd[kPhiOrders - 1]) {
  const Complex delta = mu1 - mu2;
  Complex a[kPhiOrders], b[kPhiOrders];
  if (std::abs(delta) >= 0.5) {
    phi_functions(mu1, a);
    phi_functions(mu2, b);
    for (int k = 0; k < kPhiOrders - 1; ++k) dd[k] = (a[k] - b[k]) / delta;
    return;
  }
  constexpr double node[3] = {0.2386191860831969, 0.6612093864662645, 0.9324695142031521};
  constexpr double weight[3] = {0.4679139345726910, 0.3607615730481386, 0.1713244923791704};
  for (int k = 0; k < kPhiOrders - 1; ++k) dd[k] = 0.0;
  const Complex mid = 0.5 * (mu1 + mu2);
  for (int i = 0; i < 3; ++i) {
    for (const double side : {-1.0, 1.0}) {
      phi_functions(mid + (0.5 * side * node[i]) * delta, a);
      // ∫_0^1 g = ½ Σ w_i g(½ ± ½ x_i)
      for (int k = 0; k < kPhiOrders - 1; ++k) {
        dd[k] += (0.5 * weight[i]) * (a[k] - static_cast<double>(k) * a[k + 1]);
      }
    }
  }
}

// A coefficient of an exponential Runge-Kutta method: Σ_k half[k] φ_k(z/2) + full[k] φ_k(z).
struct Coefficient {
  double half[4] = {0.0, 0.0, 0.0, 0.0};
  double full[4] = {0.0, 0.0, 0.0, 0.0};
  bool zero() const {
    for (int k = 0; k < 4; ++k) {
      if (half[k] != 0.0 || full[k] != 0.0) return false;
    }
    return true;
  }
};

// An explicit exponential Runge-Kutta method (Hochbruck and Ostermann, Acta Numerica 19, 2010):
// stage i is U_i = e^(c_i hA) w_n + h Σ_(j<i) a_ij(hA) N_j, the step e^(hA) w_n + h Σ b_i(hA) N_i.
struct ExpTableau {
  int stages;
  double c[5];
  Coefficient a[5][5];
  Coefficient b[5];
};

// Cox and Matthews' ETDRK4 (J. Comput. Phys. 176, 2002), its third stage c = e^(hA/2) a +
// h/2 φ1(hA/2) (2 N_b − N_n) written in this form by e^(z/2) φ1(z/2) = 2 φ1(z) − φ1(z/2)
constexpr ExpTableau kCoxMatthews = {4,
                                     {0.0, 0.5, 0.5, 1.0},
                                     {{},
                                      {{{0.0, 0.5}, {}}},
                                      {{}, {{0.0, 0.5}, {}}},
                                      {{{0.0, -1.0}, {0.0, 1.0}}, {}, {{0.0, 1.0}, {}}}},
                                     {{{}, {0.0, 1.0, -3.0, 4.0}},
                                      {{}, {0.0, 0.0, 2.0, -4.0}},
                                      {{}, {0.0, 0.0, 2.0, -4.0}},
                                      {{}, {0.0, 0.0, -1.0, 4.0}}}};

// Hochbruck and Ostermann's five-stage method of stiff order four (SIAM J. Numer. Anal. 43,
// 2005, eq. 5.19), with φ_(k,i) = φ_k(c_i z):
//   a21 = ½ φ1,2;  a31 = ½ φ1,3 − φ2,3, a32 = φ2,3;  a41 = φ1,4 − 2 φ2,4, a42 = a43 = φ2,4;
//   a52 = a53 = ½ φ2,5 − φ3,4 + ¼ φ2,4 − ½ φ3,5, a54 = ¼ φ2,5 − a52, a51 = ½ φ1,5 − 2 a52 − a54;
//   b1 = φ1 − 3 φ2 + 4 φ3, b4 = −φ2 + 4 φ3, b5 = 4 φ2 − 8 φ3
// (c = 0, ½, ½, 1, ½; in a52 … a51 the φ_k,4 terms are at z, the others at z/2)
constexpr Coefficient kA52 = {{0.0, 0.0, 0.5, -0.5}, {0.0, 0.0, 0.25, -1.0}};
constexpr Coefficient kA54 = {{0.0, 0.0, 0.25 - 0.5, 0.5}, {0.0, 0.0, -0.25, 1.0}};
constexpr Coefficient kA51 = {{0.0, 0.5, -2.0 * 0.5 - (0.25 - 0.5), 2.0 * 0.5 - 0.5},
                              {0.0, 0.0, -2.0 * 0.25 + 0.25, 2.0 * 1.0 - 1.0}};
constexpr ExpTableau kHochbruckOstermann = {
    5,
    {0.0, 0.5, 0.5, 1.0, 0.5},
    {{},
     {{{0.0, 0.5}, {}}},
     {{{0.0, 0.5, -1.0}, {}}, {{0.0, 0.0, 1.0}, {}}},
     {{{}, {0.0, 1.0, -2.0}}, {{}, {0.0, 0.0, 1.0}}, {{}, {0.0, 0.0, 1.0}}},
     {kA51, kA52, kA52, kA54}},
    {{{}, {0.0, 1.0, -3.0, 4.0}},
     {},
     {},
     {{}, {0.0, 0.0, -1.0, 4.0}},
     {{}, {0.0, 0.0, 4.0, -8.0}}}};

static_assert(kCoxMatthews.stages <= RkWorkspace::kMaxExpStages &&
              kHochbruckOstermann.stages <= RkWorkspace::kMaxExpStages);

const ExpTableau& exp_tableau(Integrator method) {
  return method == Integrator::exprk4 ? kHochbruckOstermann : kCoxMatthews;
}

// e^(c z) as a Coefficient (c = ½ or 1)
Coefficient exponential(double c) {
  Coefficient e;
  (c == 1.0 ? e.full : e.half)[0] = 1.0;
  return e;
}

constexpr double kInverseFactorial[kPhiOrders] = {1.0,        1.0,         0.5,        1.0 / 6.0,
                                                  1.0 / 24.0, 1.0 / 120.0, 1.0 / 720.0};

// φ_m(cZ) for m = 1..5, c = ½ and 1, of each mode's Z = h [[−λ, c λ], [−1, 0]], by Sylvester's
// formula with Z's eigenvalues μ1, μ2 (a complex pair when λ < 4c): φ(cZ) = φ[cμ1, cμ2] (cZ −
// cμ2 I) + φ(cμ2) I. Stored as (F11, F21, F12, F22), Eigen's column order.
void mode_functions(double h, double lambda, double ratio, RkWorkspace& work, int k) {
  const double z11 = -h * lambda, z12 = h * ratio * lambda, z21 = -h;
  const double half_trace = 0.5 * z11, det = -z12 * z21;
  const Complex root = std::sqrt(Complex(half_trace * half_trace - det));
  const Complex mu1 = half_trace + root, mu2 = half_trace - root;
  for (int scale = 0; scale < 2; ++scale) {
    const double c = scale == 0 ? 0.5 : 1.0;
    Complex at[kPhiOrders], dd[kPhiOrders];
    phi_functions(c * mu2, at);
    phi_divided_differences(c * mu1, c * mu2, dd);
    auto* out = scale == 0 ? work.phi_half : work.phi_full;
    for (int m = 1; m < RkWorkspace::kPhiMatrices + 1; ++m) {
      auto F = out[m - 1].col(k);
      F[0] = std::real(dd[m] * (c * z11 - c * mu2) + at[m]);
      F[1] = std::real(dd[m]) * c * z21;
      F[2] = std::real(dd[m]) * c * z12;
      F[3] = std::real(-dd[m] * (c * mu2) + at[m]);
    }
  }
}

// f(hA) (v, v_z) = f(0) (v, v_z) + h X F(Z) (p, s), with F(z) = (f(z) − f(0))/z and (p, s) =
// Yᵀ (v, v_z): F(Z) as each mode's 2 × 2 (Eigen's column order), and f(0) returned. With
// `integral`, f is replaced by its own (f(z) − f(0))/z: φ_k(cz) by c φ_(k+1)(cz) (the positions'
// integrals of ζ).
double mode_matrix(const RkWorkspace& work, const Coefficient& f, bool integral,
                   Eigen::Matrix<double, 4, Eigen::Dynamic>& F) {
  const int d = integral ? 1 : 0;
  // F(Z) = Σ_k half_k ½^(d+1) φ_(k+1+d)(Z/2) + full_k φ_(k+1+d)(Z)
  double f0 = 0.0;
  F.setZero();
  for (int k = 0; k < 4; ++k) {
    const double wh = f.half[k] * (d == 0 ? 0.5 : 0.25), wf = f.full[k];
    f0 += (f.half[k] * (d == 0 ? 1.0 : 0.5) + f.full[k]) * kInverseFactorial[k + d];
    if (wh != 0.0) F += wh * work.phi_half[k + d];
    if (wf != 0.0) F += wf * work.phi_full[k + d];
  }
  return f0;
}

// the mode matrices and f(0) of every coefficient of the tableau, as accumulate reads them: row
// i's e^(c_i hA) at slot 0 and a_ij(hA) at slot j + 1 (the last row: the weights b_j), each
// plain ([0]) and integrated ([1])
void build_terms(RkWorkspace& work, const ExpTableau& t) {
  for (int i = 0; i <= t.stages; ++i) {
    const bool last = i == t.stages;
    const Coefficient* row = last ? t.b : t.a[i];
    const double c = last ? 1.0 : t.c[i];
    auto& term = work.etd_terms[i];
    for (int integral = 0; integral < 2; ++integral) {
      if (c != 0.0) {
        term.f0[0][integral] =
            mode_matrix(work, exponential(c), integral == 1, term.F[0][integral]);
      }
      for (int j = 0; j < (last ? t.stages : i); ++j) {
        if (row[j].zero()) continue;
        term.f0[j + 1][integral] =
            mode_matrix(work, row[j], integral == 1, term.F[j + 1][integral]);
      }
    }
  }
}

// whether the linear part in the workspace was built for this step: the same h and declared
// damping, and a configuration within work.linear_part_angle of the one it was built at (M
// depends on the joint angles and, its base rows being in Σ_I, on the vehicle's attitude)
bool linear_part_holds(const RkWorkspace& work, Integrator method, const State& state, double h) {
  const LinearPartKey& key = work.linear_part;
  const JointDamping& jd = work.damping;
  if (!key.valid || key.method != method || key.h != h || key.damping.d != jd.d ||
      key.damping.integrals != jd.integrals || key.damping.integral_ratio != jd.integral_ratio) {
    return false;
  }
  const double limit = work.linear_part_angle;
  return (state.phi - key.phi).cwiseAbs().maxCoeff() <= limit &&
         state.q0.angularDistance(key.q0) <= limit;
}

// the functions of the declared linear part: M from the step's start configuration and its
// tree factor, M⁻¹ S column by column, the eigenpairs of √D (Sᵀ M⁻¹ S) √D = Q Λ Qᵀ, W and each
// mode's φ_m; kept from an earlier step while linear_part_holds
bool prepare(Integrator method, const Model& model, Data& data, RkWorkspace& work,
             const State& state, const Eigen::VectorXd& aux, StageInputs& inputs, double h) {
  const int nj = model.njoints();
  JointDamping& jd = work.damping;
  jd.integrals = false;
  jd.integral_ratio = 0.0;
  if (nj == 0 || !inputs.joint_damping(state, aux, jd)) return false;
  if (jd.integrals && aux.size() != nj) jd.integrals = false;
  if (!jd.integrals) jd.integral_ratio = 0.0;
  jd.integral_ratio = std::max(jd.integral_ratio, 0.0);
  if (linear_part_holds(work, method, state, h)) return true;
  LinearPartKey& key = work.linear_part;
  key.valid = false;
  poses_and_velocities(model, data, state);
  body_inertias(model, data);
  data.L = mass_matrix(model, data);
  if (!tree_ldlt_factor(data.tree, data.L)) return false;
  for (int j = 0; j < nj; ++j) {
    auto col = work.minv_s.col(j);
    col.setZero();
    col[6 + j] = 1.0;
    tree_ldlt_solve(data.tree, data.L, col);
  }
  work.sqrt_damping = jd.d.cwiseMax(0.0).cwiseSqrt();
  work.B.noalias() =
      work.sqrt_damping.asDiagonal() * work.minv_s.bottomRows(nj) * work.sqrt_damping.asDiagonal();
  if (!work.eigen.compute(work.B)) return false;
  for (int k = 0; k < nj; ++k) {
    mode_functions(h, std::max(work.eigen.eigenvalues()[k], 0.0), jd.integral_ratio, work, k);
  }
  for (int j = 0; j < nj; ++j) work.minv_s.col(j) *= work.sqrt_damping[j];
  work.W.noalias() = work.minv_s * work.eigen.eigenvectors();
  build_terms(work, exp_tableau(method));
  key.valid = true;
  key.method = method;
  key.h = h;
  key.damping = jd;
  key.phi = state.phi;
  key.q0 = state.q0;
  ++key.builds;
  return true;
}

// the modal coordinates Qᵀ √D v of a joint-space vector, through work.etd_scaled (a product
// whose operand is an expression would evaluate it into a heap temporary)
void modal(RkWorkspace& work, const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::VectorXd& out) {
  work.etd_scaled = work.sqrt_damping.cwiseProduct(v);
  // coefficient-wise: at n_joints × n_joints a matrix-vector kernel's dispatch costs more than the
  // products
  out.noalias() = work.eigen.eigenvectors().transpose().lazyProduct(work.etd_scaled);
}

// adds coef F(Z) (p, s) of a term to (alpha, beta) and returns coef f(0), the factor of
// (v, v_z) itself
double accumulate(const RkWorkspace& work, int row, int slot, bool integral, double coef,
                  const Eigen::VectorXd& p, const Eigen::VectorXd& s, Eigen::VectorXd& alpha,
                  Eigen::VectorXd& beta) {
  const int k = integral ? 1 : 0;
  const auto& F = work.etd_terms[row].F[slot][k];
  alpha += coef * (F.row(0).transpose().cwiseProduct(p) + F.row(2).transpose().cwiseProduct(s));
  beta += coef * (F.row(1).transpose().cwiseProduct(p) + F.row(3).transpose().cwiseProduct(s));
  return coef * work.etd_terms[row].f0[slot][k];
}

// out (+ out_z) += h X (alpha, beta), X (α, β) = (W (c β − α), −√D⁺ Q α): the terms that
// accumulate() gathered, taken back from the modes at once (beta is overwritten)
void finish(RkWorkspace& work, int nj, double h, const Eigen::VectorXd& alpha,
            Eigen::VectorXd& beta, Eigen::VectorXd& out, Eigen::VectorXd* out_z) {
  beta = work.damping.integral_ratio * beta - alpha;
  out.noalias() += h * work.W.lazyProduct(beta);
  if (out_z == nullptr) return;
  work.p.noalias() = work.eigen.eigenvectors().lazyProduct(alpha);
  for (int j = 0; j < nj; ++j) {
    const double r = work.sqrt_damping[j];
    if (r > 0.0) (*out_z)[j] -= h * work.p[j] / r;
  }
}

}  // namespace

// The step: stage i, (ζ, z)_i = e^(c_i hA) w_n + h Σ_j a_ij(hA) N_j, and x_i = x_n + G y_i +
// h Σ_j a_ij(0) N_x,j, y_i = the ζ part of h c_i φ1(c_i hA) w_n + h² Σ_j ((a_ij(z) −
// a_ij(0))/z)(hA) N_j; then the remainders at the stage: N = ζ̇ − A_ζ w, N_z = ż − A_z w (inner z),
// N_x = ẋ − G ζ (0 for r_0 and φ; the quaternion's ½ [0; ω] ⊗ (q − q_n); an outer aux's whole
// rate).
bool exponential_rk_step(Integrator method, const Model& model, Data& data, RkWorkspace& work,
                         State& state, Eigen::VectorXd& aux, StageInputs& inputs, double h) {
  if (!prepare(method, model, data, work, state, aux, inputs, h)) return false;
  const ExpTableau& t = exp_tableau(method);
  const int nj = model.njoints();
  const bool has_aux = aux.size() > 0;
  const bool inner = has_aux && work.damping.integrals;  // z in w
  const bool outer_aux = has_aux && !inner;
  State& s = work.stage;
  const Eigen::Quaterniond q_n = state.q0;
  const Eigen::Vector4d q_n_coeffs = q_n.coeffs();
  Eigen::VectorXd& y = work.etd_y;
  Eigen::VectorXd& n_aux = work.etd_forcing_z;  // an outer aux's Σ h a_ij(0) N_aux,j
  // the modal coordinates of w_n, and below of each stage's remainder, once
  Eigen::VectorXd &alpha = work.alpha, &beta = work.beta;
  Eigen::VectorXd &alpha_y = work.etd_alpha_y, &beta_y = work.etd_beta_y;
  modal(work, state.zeta.tail(nj), work.etd_p[0]);
  if (inner) {
    modal(work, aux, work.etd_s[0]);
  } else {
    work.etd_s[0].setZero();
  }
  Eigen::Vector4d q_stage, n_q;
  for (int i = 0; i <= t.stages; ++i) {
    const bool last = i == t.stages;  // the step itself
    const Coefficient* row = last ? t.b : t.a[i];
    const double c = last ? 1.0 : t.c[i];
    // w and y
    Eigen::VectorXd& zeta = last ? work.etd_forcing : s.zeta;
    Eigen::VectorXd* z_out = inner ? (last ? &work.etd_next_z : &work.aux) : nullptr;
    if (c == 0.0) {
      zeta = state.zeta;
      if (inner) *z_out = aux;
      y.setZero();
    } else {
      alpha.setZero();
      beta.setZero();
      alpha_y.setZero();
      beta_y.setZero();
      const double e0 =
          accumulate(work, i, 0, false, 1.0, work.etd_p[0], work.etd_s[0], alpha, beta);
      zeta = e0 * state.zeta;
      if (inner) *z_out = e0 * aux;
      y = accumulate(work, i, 0, true, h, work.etd_p[0], work.etd_s[0], alpha_y, beta_y) *
          state.zeta;
    }
    // the earlier stages' remainders (none at c = 0, which only the first stage has)
    n_q.setZero();
    if (outer_aux) n_aux.setZero();
    for (int j = 0; j < (last ? t.stages : i); ++j) {
      if (row[j].zero()) continue;
      const Eigen::VectorXd &p = work.etd_p[j + 1], &sz = work.etd_s[j + 1];
      // h a_ij(0): the remainder's weight in the terms that are not in the modes
      const double a0 = accumulate(work, i, j + 1, false, h, p, sz, alpha, beta);
      zeta += a0 * work.zeta_dot[j];
      if (inner) *z_out += a0 * work.aux_dot[j];
      y += accumulate(work, i, j + 1, true, h * h, p, sz, alpha_y, beta_y) * work.zeta_dot[j];
      n_q += a0 * work.q_dot[j];
      if (outer_aux) n_aux += a0 * work.aux_dot[j];
    }
    if (c != 0.0) {
      finish(work, nj, h, alpha, beta, zeta, z_out);
      finish(work, nj, h, alpha_y, beta_y, y, nullptr);
    }
    // x = x_n + G y + the remainders' part (coefficient-wise, so the result may be the base)
    Vec3& r0 = last ? state.r0 : s.r0;
    Eigen::VectorXd& phi = last ? state.phi : s.phi;
    r0 = state.r0 + y.head<3>();
    q_stage = q_n_coeffs + quaternion_rate(q_n, y.segment<3>(3)) + n_q;
    phi = state.phi + y.tail(nj);
    if (last) {
      state.q0.coeffs() = q_stage.normalized();
      state.zeta = zeta;
      if (inner) aux = work.etd_next_z;
      if (outer_aux) aux += n_aux;
      return true;
    }
    if (outer_aux) work.aux = aux + n_aux;
    s.q0.coeffs() = q_stage;
    s.q0.normalize();
    work.zeta[i] = s.zeta;
    inputs.evaluate(c * h, s, work.aux, work.u[i], work.aux_dot[i]);
    work.zeta_dot[i] = forward_dynamics(model, data, s, work.u[i]);
    if (c == 0.0) work.base_acceleration_start = work.zeta_dot[i].head<6>();
    if (c == 1.0) work.base_acceleration_end = work.zeta_dot[i].head<6>();
    // −A_ζ w = W (p − c s), from the stage's own modal coordinates
    modal(work, s.zeta.tail(nj), work.p);
    if (inner) {
      modal(work, work.aux, work.s);
      work.beta = work.p - work.damping.integral_ratio * work.s;
    } else {
      work.beta = work.p;
    }
    work.zeta_dot[i].noalias() += work.W.lazyProduct(work.beta);
    if (inner) {
      for (int j = 0; j < nj; ++j) {
        if (work.sqrt_damping[j] > 0.0) work.aux_dot[i][j] += s.zeta[6 + j];
      }
    }
    modal(work, work.zeta_dot[i].tail(nj), work.etd_p[i + 1]);
    if (inner) {
      modal(work, work.aux_dot[i], work.etd_s[i + 1]);
    } else {
      work.etd_s[i + 1].setZero();
    }
    const Eigen::Quaterniond q_unnormalised(q_stage);
    work.q_dot[i] = quaternion_rate(q_unnormalised, s.zeta.segment<3>(3)) -
                    quaternion_rate(q_n, s.zeta.segment<3>(3));
  }
  return true;
}

}  // namespace uvms::detail
