// uvms.Model and its parts: bodies, joints, thrusters, arms, the environment and the effect
// switches. Every parameter is read as a copy and written through validate(), so an edit from
// Python meets the rules of the model file (docs/model_format.md) and is undone if it breaks one.
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <string>
#include <vector>

#include "common.hpp"
#include "uvms/io/model_io.hpp"
#include "uvms/model/error.hpp"

namespace uvms::python {
namespace {

using namespace nb::literals;

// a part of a model held by Python: the model object (kept alive) and the part's index
struct PartRef {
  nb::object owner;
  PyModel* model;
  int index;
};
struct BodyRef : PartRef {};
struct JointRef : PartRef {};
struct ThrusterRef : PartRef {};
struct ArmRef : PartRef {};
struct EnvironmentRef : PartRef {};
struct EffectsRef : PartRef {};

Body& part(const BodyRef& r) { return r.model->bodies[r.index]; }
Joint& part(const JointRef& r) { return r.model->joints[r.index]; }
Thruster& part(const ThrusterRef& r) { return r.model->thrusters[r.index]; }
Arm& part(const ArmRef& r) { return r.model->arms[r.index]; }
Environment& part(const EnvironmentRef& r) { return r.model->environment; }
Effects& part(const EffectsRef& r) { return r.model->effects; }

// Python value → field value, with the property's name in messages
template <class V>
V from_python(nb::handle h, const char* name) {
  if constexpr (std::is_same_v<V, Vec3>) {
    return vec3_arg(h, "uvms.Model", name);
  } else if constexpr (std::is_same_v<V, Mat3>) {
    return mat3_arg(h, "uvms.Model", name);
  } else {
    V v;
    if (!nb::try_cast(h, v)) {
      throw nb::type_error(("uvms.Model: " + std::string(name) + " must be a " +
                            (std::is_same_v<V, std::string> ? "str" : "number") + ", got a " +
                            nb::cast<std::string>(nb::type_name(h.type())))
                               .c_str());
    }
    return v;
  }
}

// a property of a part: read as a copy; written, then the whole model validated (the edit
// undone if it breaks a rule) and, when the parameter is one Data caches (`cached`), counted
template <class Ref, class Owner, class V>
void part_property(nb::class_<Ref>& cls, const char* name, V Owner::*member, bool cached,
                   const char* doc) {
  cls.def_prop_rw(
      name, [member](const Ref& r) { return part(r).*member; },
      [member, name, cached](const Ref& r, nb::handle value) {
        V& field = part(r).*member;
        const V old = field;
        field = from_python<V>(value, name);
        try {
          if (cached) {
            r.model->validated_edit();
          } else {
            validate(*r.model);
          }
        } catch (...) {
          field = old;
          throw;
        }
      },
      doc);
}

template <class Ref, class Owner, class V>
void part_readonly(nb::class_<Ref>& cls, const char* name, V Owner::*member, const char* doc) {
  cls.def_prop_ro(
      name, [member](const Ref& r) { return part(r).*member; }, doc);
}

template <class Ref>
std::vector<Ref> parts(nb::handle owner, int n) {
  PyModel* m = nb::cast<PyModel*>(owner);
  std::vector<Ref> out;
  for (int i = 0; i < n; ++i) out.push_back(Ref{{nb::borrow(owner), m, i}});
  return out;
}

PyModel load(const std::string& path_or_name) { return PyModel(load_model(path_or_name)); }

}  // namespace

void bind_model(nb::module_& m) {
  nb::class_<BodyRef> body(m, "Body",
                           "A body of a model (the vehicle or a link), its parameters in its "
                           "own frame (docs/model_format.md). Edits are validated.");
  part_readonly(body, "name", &Body::name, "name");
  part_readonly(body, "parent", &Body::parent, "index of the parent body (-1: the vehicle)");
  part_readonly(body, "arm", &Body::arm, "arm index (-1: the vehicle)");
  part_property(body, "mass", &Body::mass, true, "m, kg (> 0)");
  part_property(body, "inertia", &Body::inertia, true, "I about the centre of mass, kg m²");
  part_property(body, "com", &Body::com, true, "a_g: centre of mass, m");
  part_property(body, "volume", &Body::volume, true, "displaced volume V, m³");
  part_property(body, "cob", &Body::cob, true, "a_b: centre of buoyancy, m");
  part_property(body, "added_mass", &Body::added_mass, true, "M_a at the centre of mass, kg");
  part_property(body, "added_inertia", &Body::added_inertia, true,
                "I_a about the centre of mass, kg m²");
  part_property(body, "box", &Body::box, true, "box edge lengths (vehicle), m");
  part_property(body, "drag_coefficients", &Body::drag_coefficients, true,
                "C_D per axis (box) or C_D in [0] (cylinder)");
  part_property(body, "tip", &Body::tip, true, "cylinder end point from the frame origin, m");
  part_property(body, "diameter", &Body::diameter, true, "cylinder diameter D, m");
  body.def_prop_ro(
      "shape", [](const BodyRef& r) { return part(r).shape == Shape::kBox ? "box" : "cylinder"; });
  body.def("__repr__", [](const BodyRef& r) {
    return "<uvms.Body " + std::to_string(r.index) + " '" + part(r).name + "'>";
  });

  nb::class_<JointRef> joint(m, "Joint", "A revolute joint (docs/model_format.md).");
  part_readonly(joint, "name", &Joint::name, "name");
  part_readonly(joint, "body", &Joint::body, "the body it moves");
  part_property(joint, "origin_xyz", &Joint::origin_xyz, true,
                "joint frame origin in the parent's frame, m");
  part_property(joint, "origin_R", &Joint::origin_R, true,
                "joint frame orientation in the parent's frame");
  part_property(joint, "axis", &Joint::axis, true, "unit axis in the joint frame");
  part_property(joint, "torque_limit", &Joint::torque_limit, false, "servo torque limit, N m");
  part_property(joint, "speed_limit", &Joint::speed_limit, false, "servo speed limit, rad/s");
  joint.def("__repr__", [](const JointRef& r) {
    return "<uvms.Joint " + std::to_string(r.index) + " '" + part(r).name + "'>";
  });

  nb::class_<ThrustCurve>(m, "ThrustCurve",
                          "F = a₂v² + a₁v + a₀ on each side of a dead band (design §2).")
      .def(nb::init<>())
      .def_rw("dead_band", &ThrustCurve::dead_band, "V")
      .def_rw("max_voltage", &ThrustCurve::max_voltage, "V")
      .def_rw("forward", &ThrustCurve::forward, "[a₂, a₁, a₀] for v > dead_band, N")
      .def_rw("reverse", &ThrustCurve::reverse, "[a₂, a₁, a₀] for v < -dead_band, N")
      .def("thrust", &ThrustCurve::thrust, "v"_a, "thrust for voltage v (clamped), N")
      .def_prop_ro("max_thrust", &ThrustCurve::max_thrust)
      .def_prop_ro("min_thrust", &ThrustCurve::min_thrust);

  nb::class_<ThrusterRef> thruster(m, "Thruster", "A thruster fixed to the vehicle.");
  part_readonly(thruster, "name", &Thruster::name, "name");
  part_property(thruster, "position", &Thruster::position, false, "in Σ_0, m");
  part_property(thruster, "direction", &Thruster::direction, false, "unit, in Σ_0");
  thruster.def_prop_rw(
      "curve", [](const ThrusterRef& r) { return part(r).curve; },
      [](const ThrusterRef& r, const ThrustCurve& c) {
        const ThrustCurve old = part(r).curve;
        part(r).curve = c;
        try {
          validate(*r.model);
        } catch (...) {
          part(r).curve = old;
          throw;
        }
      },
      "the voltage-to-thrust curve (a copy; assign a whole curve to change it)");

  nb::class_<ArmRef> arm(m, "Arm", "A chain of joints from the vehicle to an end-tip.");
  part_readonly(arm, "name", &Arm::name, "name");
  part_readonly(arm, "first_joint", &Arm::first_joint, "index of its first joint");
  part_readonly(arm, "njoints", &Arm::njoints, "number of joints");

  nb::class_<EnvironmentRef> env(m, "Environment", "Fluid and gravity (NED, g along +z).");
  part_property(env, "fluid_density", &Environment::fluid_density, false, "ρ, kg/m³");
  part_property(env, "gravity", &Environment::gravity, false, "g in Σ_I, m/s²");
  part_property(env, "current", &Environment::current, false, "water velocity in Σ_I, m/s");

  nb::class_<EffectsRef> effects(m, "Effects", "Which physical effects the dynamics include.");
  part_property(effects, "added_mass", &Effects::added_mass, false, "added mass and inertia");
  part_property(effects, "drag", &Effects::drag, false, "strip-theory and face drag");
  part_property(effects, "gravity", &Effects::gravity, false, "gravity");
  part_property(effects, "buoyancy", &Effects::buoyancy, false, "buoyancy");

  nb::class_<PyModel>(m, "Model",
                      "A vehicle-manipulator system (docs/model_format.md): body 0 the vehicle, "
                      "the links of each arm after it.")
      .def_static(
          "default", [] { return PyModel(default_model()); },
          "the paper's robot (models/paper_uvms.yaml)")
      .def_static("load", &load, "path_or_name"_a,
                  "a model file, or a built-in model by name; raises uvms.InputError")
      .def_static("builtin_names", &builtin_model_names)
      .def_prop_ro("name", [](const PyModel& s) { return s.name; })
      .def_prop_ro("nbodies", &PyModel::nbodies)
      .def_prop_ro("njoints", &PyModel::njoints)
      .def_prop_ro("narms", &PyModel::narms)
      .def_prop_ro("nv", &PyModel::nv, "generalized velocities: 6 + njoints")
      .def_prop_ro("nthrusters",
                   [](const PyModel& s) { return static_cast<int>(s.thrusters.size()); })
      .def_prop_ro(
          "bodies",
          [](nb::handle self) { return parts<BodyRef>(self, nb::cast<PyModel&>(self).nbodies()); })
      .def_prop_ro(
          "joints",
          [](nb::handle self) { return parts<JointRef>(self, nb::cast<PyModel&>(self).njoints()); })
      .def_prop_ro(
          "arms",
          [](nb::handle self) { return parts<ArmRef>(self, nb::cast<PyModel&>(self).narms()); })
      .def_prop_ro("thrusters",
                   [](nb::handle self) {
                     const PyModel& s = nb::cast<PyModel&>(self);
                     return parts<ThrusterRef>(self, static_cast<int>(s.thrusters.size()));
                   })
      .def_prop_ro("environment",
                   [](nb::handle self) {
                     return EnvironmentRef{{nb::borrow(self), nb::cast<PyModel*>(self), 0}};
                   })
      .def_prop_ro("effects",
                   [](nb::handle self) {
                     return EffectsRef{{nb::borrow(self), nb::cast<PyModel*>(self), 0}};
                   })
      .def_prop_rw(
          "reference_angles", [](const PyModel& s) { return s.reference_angles; },
          [](PyModel& s, nb::handle v) {
            ArgHold keep;
            const Eigen::VectorXd angles =
                vector_arg(v, "uvms.Model", "reference_angles", s.njoints(), "njoints", keep);
            s.reference_angles = angles;
          },
          "joint angles of the reference configuration, rad")
      .def("total_mass", &PyModel::total_mass, "kg, without added mass")
      .def("total_volume", &PyModel::total_volume, "m³")
      .def(
          "validate", [](const PyModel& s) { validate(s); },
          "check every rule of docs/model_format.md; raises uvms.InputError")
      .def("copy", [](const PyModel& s) { return PyModel(s); })
      .def("__copy__", [](const PyModel& s) { return PyModel(s); })
      .def(
          "__deepcopy__", [](const PyModel& s, nb::handle) { return PyModel(s); }, "memo"_a)
      .def("__repr__", [](const PyModel& s) {
        return "<uvms.Model '" + s.name + "': " + std::to_string(s.narms()) + " arms, " +
               std::to_string(s.njoints()) + " joints, nv = " + std::to_string(s.nv()) + ">";
      });

  m.def("load_model", &load, "path_or_name"_a,
        "uvms.Model.load: a model file or a built-in model by name");
  m.def("builtin_model_names", &builtin_model_names);
}

}  // namespace uvms::python
