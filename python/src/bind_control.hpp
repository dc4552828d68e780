#pragma once
// The adapter through which the C++ runner calls a controller written in Python.

#include "common.hpp"
#include "uvms/control/controller.hpp"

namespace uvms::python {

/// Calls `tick(k, t, measurement)` (a Python callable) at each controller tick, with the GIL
/// taken for the call only, and copies the uvms.ControlCommand it returns (checked against the
/// model's sizes and the joint mode). A Python exception is kept (error()) and stops the run:
/// the runner ends it with outcome controller_error and the exception's type and text.
class PythonController final : public Controller {
 public:
  PythonController(nb::object tick, int njoints, int nthrusters, bool joint_torque)
      : tick_(std::move(tick)), cmd_(njoints, nthrusters) {
    cmd_.joint_torque = joint_torque;
  }
  const ControlCommand& update(const Measurement& m, int k, double t) override;
  /// The exception the controller raised, or None.
  nb::object error() const { return error_.is_valid() ? error_ : nb::none(); }

 private:
  nb::object tick_;
  nb::object error_;
  ControlCommand cmd_;
};

}  // namespace uvms::python
