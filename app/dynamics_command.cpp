// `uvms dynamics MODEL --state STATE.json`: eq. 13 at one state, as JSON for scripting and
// cross-checks (design §8): M, the bias N ζ + f_D, ζ̇ = M⁻¹ (u − N ζ − f_D), the momentum
// s = [η; μ] with eq. 8's C and D, the external wrench, the kinetic energy, the drag power and
// the end-tip poses (eq. 1-2).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "commands.hpp"
#include "json_output.hpp"
#include "uvms/dynamics/forward_dynamics.hpp"
#include "uvms/hydrodynamics/external_forces.hpp"
#include "uvms/io/model_io.hpp"
#include "uvms/io/state_io.hpp"
#include "uvms/math/rotation.hpp"
#include "uvms/model/data.hpp"
#include "uvms/model/error.hpp"
#include "uvms/momentum/momentum.hpp"

namespace uvms::app {

namespace {

struct DynamicsOptions {
  std::string model;
  std::string state;
  std::string u_file;  // empty: u from the state file, or zero
  bool no_added_mass = false;
  bool no_drag = false;
  bool no_gravity = false;
  bool no_buoyancy = false;
};

void run_dynamics(const DynamicsOptions& opt) {
  // model with the effects the flags switch off
  Model model = load_model(opt.model);
  if (opt.no_added_mass) model.effects.added_mass = false;
  if (opt.no_drag) model.effects.drag = false;
  if (opt.no_gravity) model.effects.gravity = false;
  if (opt.no_buoyancy) model.effects.buoyancy = false;

  // state and input: --u wins over the state's `u`; neither gives u = 0
  Eigen::VectorXd u;
  const State state = load_state(opt.state, model, &u);
  if (!opt.u_file.empty()) u = load_input(opt.u_file, model);
  if (u.size() == 0) u = Eigen::VectorXd::Zero(model.nv());

  // eq. 13: M, bias and ζ̇ through M, which is printed; this leaves the kinematics, velocities,
  // inertias and forces in data
  Data data(model);
  forward_dynamics_crba(model, data, state, u);
  if (!data.M.allFinite() || !data.bias.allFinite() || !u.allFinite()) {
    throw std::runtime_error(
        "M or the bias is not finite at this state (an overflow: the state's velocities or the "
        "model's masses, volumes or gravity are too large for double precision)");
  }
  if (!data.zeta_dot.allFinite()) {
    throw std::runtime_error("the mass matrix is not positive definite at this state");
  }

  // momentum (eq. 8), energy and the external wrench about the inertial origin: drag, gravity
  // and buoyancy plus the base input u_0 = [f_0; τ_0] moved from r_0 to the origin
  momentum_matrices(model, data);
  const Vec6 s = momentum(model, data);
  Vec6 wrench = resultant_external_wrench(model, data);
  const Vec3 f0 = u.head<3>();
  wrench.head<3>() += f0;
  wrench.tail<3>() += u.segment<3>(3) + state.r0.cross(f0);

  nlohmann::ordered_json out;
  out["model"] = model.name;
  out["effects"] = {{"added_mass", model.effects.added_mass},
                    {"drag", model.effects.drag},
                    {"gravity", model.effects.gravity},
                    {"buoyancy", model.effects.buoyancy}};
  out["nv"] = model.nv();
  out["M"] = json_matrix(data.M);
  out["bias"] = json_vector(data.bias);
  out["u"] = json_vector(u);
  out["zeta_dot"] = json_vector(data.zeta_dot);
  out["momentum"] = json_vector(s);
  out["C"] = json_matrix(data.C);
  out["D"] = json_matrix(data.D);
  out["external_wrench"] = json_vector(wrench);
  out["kinetic_energy"] = kinetic_energy(model, data);
  out["drag_power"] = drag_power(model, data);
  out["tips"] = nlohmann::ordered_json::array();
  for (int a = 0; a < model.narms(); ++a) {
    out["tips"].push_back({{"arm", model.arms[a].name},
                           {"position", json_vector(data.tip_position[a])},
                           {"rpy", json_vector(matrix_to_rpy(data.tip_R[a]))}});
  }
  std::cout << out.dump(2) << '\n';
}

}  // namespace

void add_dynamics(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "dynamics", "Print M, bias, zeta_dot, momentum and end-tip poses at one state (JSON)");
  auto opt = std::make_shared<DynamicsOptions>();
  cmd->add_option("MODEL", opt->model, "Model file (YAML) or built-in name (paper_uvms, default)")
      ->required();
  cmd->add_option("--state", opt->state, "State file (JSON): pose, joint angles, velocities, u")
      ->required()
      ->type_name("STATE.json");
  cmd->add_option("--u", opt->u_file,
                  "Input u = [f_0; tau_0; tau_m]: a JSON list of nv numbers or {\"u\": [...]}; "
                  "overrides the state file's u")
      ->type_name("U.json");
  cmd->add_flag("--no-added-mass", opt->no_added_mass, "Leave added mass and inertia out of M");
  cmd->add_flag("--no-drag", opt->no_drag, "Switch drag off");
  cmd->add_flag("--no-gravity", opt->no_gravity, "Switch gravity off");
  cmd->add_flag("--no-buoyancy", opt->no_buoyancy, "Switch buoyancy off");
  cmd->callback([opt]() { run_dynamics(*opt); });
}

}  // namespace uvms::app
