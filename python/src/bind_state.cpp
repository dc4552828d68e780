// uvms.State (q, ζ of eq. 13) and uvms.Data (what the algorithms compute), their arrays NumPy
// views into the C++ memory; uvms.load_state reads the CLI's state files.
#include <nanobind/stl/pair.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "common.hpp"
#include "uvms/io/state_io.hpp"
#include "uvms/math/rotation.hpp"
#include "uvms/model/state.hpp"

namespace uvms::python {
namespace {

using namespace nb::literals;

// a body's entry of a Data, for read-only views of its quantities
struct BodyDataRef {
  nb::object owner;
  BodyData* bd;
};

template <class Derived>
void set_sized(Eigen::PlainObjectBase<Derived>& dst, nb::handle v, const char* name,
               const char* size_name) {
  ArgHold keep;
  dst = vector_arg(v, "uvms.State", name, dst.size(), size_name, keep);
}

}  // namespace

void bind_state(nb::module_& m) {
  nb::class_<State>(m, "State",
                    "The plant state: base position r0 (Σ_I, m), attitude q0 as a unit "
                    "quaternion [w, x, y, z] (^I R_0), joint angles phi (rad) and generalized "
                    "velocity zeta = [ṙ_0; ω_0; φ̇] (Σ_I). r0, phi and zeta are writable views.")
      .def(
          "__init__", [](State* s, const PyModel& model) { new (s) State(model); }, "model"_a,
          "the zero state of `model`: at the origin, level, at rest, joints at zero")
      .def_prop_rw(
          "r0", [](nb::handle self) { return vector_view(nb::cast<State&>(self).r0, self); },
          [](State& s, nb::handle v) { set_sized(s.r0, v, "r0", "3"); })
      .def_prop_rw(
          "phi", [](nb::handle self) { return vector_view(nb::cast<State&>(self).phi, self); },
          [](State& s, nb::handle v) { set_sized(s.phi, v, "phi", "njoints"); })
      .def_prop_rw(
          "zeta", [](nb::handle self) { return vector_view(nb::cast<State&>(self).zeta, self); },
          [](State& s, nb::handle v) { set_sized(s.zeta, v, "zeta", "nv"); })
      .def_prop_rw(
          "q0",
          [](const State& s) { return Eigen::Vector4d(s.q0.w(), s.q0.x(), s.q0.y(), s.q0.z()); },
          [](State& s, nb::handle v) {
            ArgHold keep;
            const Eigen::Vector4d q = vector_arg(v, "uvms.State", "q0", 4, "4", keep);
            if (!(std::abs(q.norm() - 1.0) <= 1e-6)) {
              throw nb::value_error(("uvms.State: q0 must be a unit quaternion [w, x, y, z] "
                                     "(norm within 1e-6 of 1), has norm " +
                                     std::to_string(q.norm()))
                                        .c_str());
            }
            s.q0 = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
          },
          "attitude ^I R_0 as [w, x, y, z] (a copy; set a unit quaternion, stored normalised)")
      .def_prop_rw(
          "rpy", [](const State& s) { return matrix_to_rpy(s.q0.toRotationMatrix()); },
          [](State& s, nb::handle v) {
            s.q0 = Eigen::Quaterniond(rpy_to_matrix(vec3_arg(v, "uvms.State", "rpy")));
          },
          "attitude as roll-pitch-yaw ψ_0, rad (a copy)")
      .def_prop_ro(
          "R0", [](const State& s) { return Mat3(s.q0.toRotationMatrix()); }, "^I R_0 (a copy)")
      .def("copy", [](const State& s) { return State(s); })
      .def("__copy__", [](const State& s) { return State(s); })
      .def(
          "__deepcopy__", [](const State& s, nb::handle) { return State(s); }, "memo"_a);

  nb::class_<BodyDataRef>(m, "BodyData",
                          "One body's quantities in Σ_I after the algorithms ran (read-only "
                          "views into its Data); the wrenches f_drag, f_grav, f_ext are "
                          "[force; moment] about the vehicle's frame origin r_0")
      .def_prop_ro("R", [](const BodyDataRef& r) { return matrix_view(r.bd->R, r.owner, false); })
      .def_prop_ro("p", [](const BodyDataRef& r) { return vector_view(r.bd->p, r.owner, false); })
      .def_prop_ro("r", [](const BodyDataRef& r) { return vector_view(r.bd->r, r.owner, false); })
      .def_prop_ro("omega",
                   [](const BodyDataRef& r) { return vector_view(r.bd->omega, r.owner, false); })
      .def_prop_ro("v", [](const BodyDataRef& r) { return vector_view(r.bd->v, r.owner, false); })
      .def_prop_ro("M_T",
                   [](const BodyDataRef& r) { return matrix_view(r.bd->M_T, r.owner, false); })
      .def_prop_ro("I_T",
                   [](const BodyDataRef& r) { return matrix_view(r.bd->I_T, r.owner, false); })
      .def_prop_ro("f_drag",
                   [](const BodyDataRef& r) { return vector_view(r.bd->f_drag, r.owner, false); })
      .def_prop_ro("f_grav",
                   [](const BodyDataRef& r) { return vector_view(r.bd->f_grav, r.owner, false); })
      .def_prop_ro("f_ext",
                   [](const BodyDataRef& r) { return vector_view(r.bd->f_ext, r.owner, false); });

  nb::class_<PyData>(m, "Data",
                     "Workspace and results of the algorithms for one model (as Pinocchio's "
                     "Data, MuJoCo's mjData). Its arrays are read-only views, overwritten by "
                     "the next call; copy() one to keep it. Build a new Data after editing the "
                     "model's bodies or joints: the algorithms refuse a stale one.")
      .def(nb::init<const PyModel&>(), "model"_a)
      .def_prop_ro("bodies",
                   [](nb::handle self) {
                     PyData& d = nb::cast<PyData&>(self);
                     std::vector<BodyDataRef> out;
                     for (BodyData& bd : d.bodies) out.push_back({nb::borrow(self), &bd});
                     return out;
                   })
      .def_prop_ro(
          "tip_position",
          [](nb::handle self) {
            PyData& d = nb::cast<PyData&>(self);
            std::vector<nb::object> out;
            for (Vec3& p : d.tip_position) out.push_back(vector_view(p, self, false));
            return out;
          },
          "p_e per arm, Σ_I, m")
      .def_prop_ro(
          "tip_R",
          [](nb::handle self) {
            PyData& d = nb::cast<PyData&>(self);
            std::vector<nb::object> out;
            for (Mat3& R : d.tip_R) out.push_back(matrix_view(R, self, false));
            return out;
          },
          "^I R_e per arm")
      .def_prop_ro(
          "M", [](nb::handle self) { return matrix_view(nb::cast<PyData&>(self).M, self, false); },
          "mass matrix M(q), nv × nv (mass_matrix)")
      .def_prop_ro(
          "bias",
          [](nb::handle self) { return vector_view(nb::cast<PyData&>(self).bias, self, false); },
          "N(q, ζ) ζ + f_D (bias_pass)")
      .def_prop_ro(
          "tau",
          [](nb::handle self) { return vector_view(nb::cast<PyData&>(self).tau, self, false); },
          "u from inverse_dynamics")
      .def_prop_ro(
          "zeta_dot",
          [](nb::handle self) {
            return vector_view(nb::cast<PyData&>(self).zeta_dot, self, false);
          },
          "ζ̇ from forward_dynamics")
      .def_prop_ro(
          "C", [](nb::handle self) { return matrix_view(nb::cast<PyData&>(self).C, self, false); },
          "s = C ν_0 + D φ̇ (eq. 8)")
      .def_prop_ro(
          "D", [](nb::handle self) { return matrix_view(nb::cast<PyData&>(self).D, self, false); })
      .def_prop_ro(
          "s", [](nb::handle self) { return vector_view(nb::cast<PyData&>(self).s, self, false); },
          "momentum [η; μ] about the inertial origin (momentum)")
      .def_ro("indefinite_pivots", &PyData::indefinite_pivots,
              "forward-dynamics solves that met an inertia not positive definite");

  m.def(
      "load_state",
      [](const PyModel& model, const std::string& path, bool return_input) -> nb::object {
        Eigen::VectorXd u;
        State s = load_state(path, model, &u);
        if (return_input) return nb::make_tuple(s, u);
        return nb::cast(s);
      },
      "model"_a, "path"_a, "return_input"_a = false,
      "a state file (docs/model_format.md, \"State files\"); with return_input, (state, u)");
  m.def("rpy_to_matrix", &rpy_to_matrix, "rpy"_a, "Rz(yaw) Ry(pitch) Rx(roll)");
  m.def("matrix_to_rpy", &matrix_to_rpy, "R"_a);
}

}  // namespace uvms::python
