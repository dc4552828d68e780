// The algorithms, named as in C++ and the paper: kinematics (eq. 1-3, 6-7), momentum (eq. 4-8),
// external forces (eq. 9-12), inverse and forward dynamics and the mass matrix (eq. 13). Each
// takes (model, data, ...) like Pinocchio's, checks that data fits the model as it is now,
// releases the GIL while it computes, and returns a read-only view into data.
#include <nanobind/stl/pair.h>

#include "common.hpp"
#include "uvms/dynamics/forward_dynamics.hpp"
#include "uvms/dynamics/inverse_dynamics.hpp"
#include "uvms/dynamics/mass_matrix.hpp"
#include "uvms/hydrodynamics/external_forces.hpp"
#include "uvms/kinematics/kinematics.hpp"
#include "uvms/model/state.hpp"
#include "uvms/momentum/momentum.hpp"

namespace uvms::python {
namespace {

using namespace nb::literals;
using Release = nb::gil_scoped_release;

PyData& fit(const char* fn, const PyModel& model, nb::handle data) {
  PyData& d = nb::cast<PyData&>(data);
  check_fit(fn, model, d);
  return d;
}

// fn(model, data, state, vector) of eq. 13, returning a view of the data vector it fills
using Eq13Fn = const Eigen::VectorXd& (*)(const Model&, Data&, const State&,
                                          const Eigen::Ref<const Eigen::VectorXd>&);
template <Eq13Fn kAlgorithm>
void def_eq13(nb::module_& m, const char* name, const char* arg, const char* doc) {
  m.def(
      name,
      [name, arg](const PyModel& model, nb::handle data, const State& state, nb::handle v) {
        PyData& d = fit(name, model, data);
        ArgHold keep;
        const auto in = vector_arg(v, name, arg, model.nv(), "nv", keep);
        const Eigen::VectorXd* out = nullptr;
        {
          Release r;
          out = &kAlgorithm(model, d, state, in);
        }
        return vector_view(const_cast<Eigen::VectorXd&>(*out), data, false);
      },
      "model"_a, "data"_a, "state"_a, nb::arg(arg).none(), doc);
}

// a stage that fills data at a state, fn(model, data, state), or from what is in data already,
// fn(model, data); returns nothing
using StateStageFn = void (*)(const Model&, Data&, const State&);
using DataStageFn = void (*)(const Model&, Data&);
template <StateStageFn kStage>
void def_stage(nb::module_& m, const char* name, const char* doc) {
  m.def(
      name,
      [name](const PyModel& model, nb::handle data, const State& state) {
        PyData& d = fit(name, model, data);
        Release r;
        kStage(model, d, state);
      },
      "model"_a, "data"_a, "state"_a, doc);
}
template <DataStageFn kStage>
void def_stage(nb::module_& m, const char* name, const char* doc) {
  m.def(
      name,
      [name](const PyModel& model, nb::handle data) {
        PyData& d = fit(name, model, data);
        Release r;
        kStage(model, d);
      },
      "model"_a, "data"_a, doc);
}

}  // namespace

void bind_algorithms(nb::module_& m) {
  def_stage<&forward_kinematics>(
      m, "forward_kinematics",
      "body poses and end-tips into data (eq. 1-2); reads state.r0, q0, phi");
  def_stage<&forward_velocities>(m, "forward_velocities",
                                 "body velocities (eq. 6-7); needs forward_kinematics");
  def_stage<&body_inertias>(m, "body_inertias", "M_T and I_T of every body in Σ_I (eq. 4-5)");
  def_stage<&external_forces>(m, "external_forces",
                              "drag, gravity and buoyancy on every body (eq. 9-12)");
  m.def(
      "arm_jacobians",
      [](const PyModel& model, nb::handle data, int arm) {
        PyData& d = fit("arm_jacobians", model, data);
        if (arm < 0 || arm >= model.narms()) {
          throw nb::index_error(("arm_jacobians: arm must be in [0, " +
                                 std::to_string(model.narms()) + "), got " + std::to_string(arm))
                                    .c_str());
        }
        Mat6 A;
        Eigen::MatrixXd B(6, model.arms[arm].njoints);
        arm_jacobians(model, d, arm, A, B);
        return std::make_pair(A, B);
      },
      "model"_a, "data"_a, "arm"_a,
      "(A, B) of eq. 3, ν_e = A ν_0 + B φ̇ of the arm; needs forward_kinematics");
  m.def(
      "momentum_matrices",
      [](const PyModel& model, nb::handle data) {
        PyData& d = fit("momentum_matrices", model, data);
        {
          Release r;
          momentum_matrices(model, d);
        }
        return std::make_pair(matrix_view(d.C, data, false), matrix_view(d.D, data, false));
      },
      "model"_a, "data"_a, "(C, D) of s = C ν_0 + D φ̇ (eq. 8); needs body_inertias");
  m.def(
      "momentum",
      [](const PyModel& model, nb::handle data) {
        PyData& d = fit("momentum", model, data);
        {
          Release r;
          momentum(model, d);
        }
        return vector_view(d.s, data, false);
      },
      "model"_a, "data"_a, "s = [η; μ] about the inertial origin (eq. 4-5); needs velocities");
  m.def(
      "kinetic_energy",
      [](const PyModel& model, nb::handle data) {
        return kinetic_energy(model, fit("kinetic_energy", model, data));
      },
      "model"_a, "data"_a, "with added mass, J");
  m.def(
      "resultant_external_wrench",
      [](const PyModel& model, nb::handle data) {
        return resultant_external_wrench(model, fit("resultant_external_wrench", model, data));
      },
      "model"_a, "data"_a, "sum of the external wrenches about the inertial origin");
  m.def(
      "drag_power",
      [](const PyModel& model, nb::handle data) {
        return drag_power(model, fit("drag_power", model, data));
      },
      "model"_a, "data"_a, "power of the drag forces, W (≤ 0 in still water)");
  m.def(
      "bias_pass",
      [](const PyModel& model, nb::handle data) {
        PyData& d = fit("bias_pass", model, data);
        {
          Release r;
          bias_pass(model, d);
        }
        return vector_view(d.bias, data, false);
      },
      "model"_a, "data"_a,
      "N ζ + f_D (inverse dynamics at ζ̇ = 0) on the stages already in data; a view of "
      "data.bias");
  m.def(
      "mass_matrix",
      [](const PyModel& model, nb::handle data) {
        PyData& d = fit("mass_matrix", model, data);
        {
          Release r;
          mass_matrix(model, d);
        }
        return matrix_view(d.M, data, false);
      },
      "model"_a, "data"_a,
      "M(q) by composite rigid bodies, added mass inside; needs forward_kinematics and "
      "body_inertias; a view of data.M");
  def_eq13<&inverse_dynamics>(
      m, "inverse_dynamics", "zeta_dot",
      "u = M ζ̇ + N ζ + f_D (eq. 13) by recursive Newton-Euler; a view of data.tau");
  def_eq13<&forward_dynamics>(
      m, "forward_dynamics", "u",
      "ζ̇ of eq. 13 by the articulated-body algorithm; a view of data.zeta_dot");
  def_eq13<&forward_dynamics_crba>(
      m, "forward_dynamics_crba", "u",
      "ζ̇ of eq. 13 through M and its tree factorization (fills data.M and data.bias too); a "
      "view of data.zeta_dot");
}

}  // namespace uvms::python
