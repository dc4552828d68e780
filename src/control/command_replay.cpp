// Recording and replaying controller commands, for studies of the plant alone.
#include "uvms/control/command_replay.hpp"

#include <stdexcept>
#include <string>

namespace uvms {

const ControlCommand& CommandRecorder::update(const Measurement& m, int k, double t) {
  commands_.push_back(inner_.update(m, k, t));
  return commands_.back();
}

const ControlCommand& CommandReplay::update(const Measurement&, int k, double) {
  if (k < 0 || k >= static_cast<int>(commands_.size())) {
    throw std::out_of_range("CommandReplay: no command recorded for tick " + std::to_string(k));
  }
  return commands_[k];
}

}  // namespace uvms
