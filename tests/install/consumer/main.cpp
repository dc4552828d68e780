// Uses the installed uvms package: loads the embedded default model and runs forward dynamics.
#include <cstdio>
#include <uvms/dynamics/forward_dynamics.hpp>
#include <uvms/io/model_io.hpp>
#include <uvms/model/data.hpp>
#include <uvms/model/state.hpp>

int main() {
  const uvms::Model model = uvms::default_model();
  uvms::Data data(model);
  uvms::State state(model);
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(model.nv());
  const Eigen::VectorXd& zeta_dot = uvms::forward_dynamics(model, data, state, u);
  std::printf("%s: %d bodies, |zeta_dot| = %g\n", model.name.c_str(), model.nbodies(),
              zeta_dot.norm());
  return zeta_dot.allFinite() && model.nv() == 12 ? 0 : 1;
}
