// Drag, gravity and buoyancy on every body (eq. 9-12), as wrenches about the inertial origin.
#include "uvms/hydrodynamics/external_forces.hpp"

#include "uvms/hydrodynamics/drag.hpp"

namespace uvms {

void external_forces(const Model& model, Data& data) {
  const Environment& env = model.environment;
  const Effects& fx = model.effects;
  for (int i = 0; i < model.nbodies(); ++i) {
    const Body& body = model.bodies[i];
    BodyData& bd = data.bodies[i];

    // gravity m g at the CoM, buoyancy −ρ V g at the CoB (eq. 11-12)
    bd.f_grav.setZero();
    if (fx.gravity) {
      const Vec3 G = body.mass * env.gravity;
      bd.f_grav.head<3>() += G;
      bd.f_grav.tail<3>() += bd.r.cross(G);
    }
    if (fx.buoyancy) {
      const Vec3 B = -env.fluid_density * body.volume * env.gravity;
      bd.f_grav.head<3>() += B;
      bd.f_grav.tail<3>() += bd.b.cross(B);
    }

    // drag from the velocity relative to the water, computed in the body frame, applied at the
    // frame origin (the vehicle's CoM, or a link's joint point)
    bd.f_drag.setZero();
    if (fx.drag) {
      const Vec3 v_rel = bd.R.transpose() * (bd.v_p - env.current);
      const Vec3 w_body = bd.R.transpose() * bd.omega;
      Vec3 f, n;
      if (body.shape == Shape::kBox) {
        box_drag(body, env.fluid_density, v_rel, w_body, f, n);
      } else {
        link_drag(body, env.fluid_density, v_rel, w_body, f, n);
      }
      const Vec3 F = bd.R * f;
      bd.f_drag.head<3>() = F;
      bd.f_drag.tail<3>() = bd.R * n + bd.p.cross(F);
    }
    bd.f_ext = bd.f_drag + bd.f_grav;
  }
}

Vec6 resultant_external_wrench(const Model& model, const Data& data) {
  Vec6 w = Vec6::Zero();
  for (int i = 0; i < model.nbodies(); ++i) w += data.bodies[i].f_ext;
  return w;
}

double drag_power(const Model& model, const Data& data) {
  // power of a wrench about the origin: f · (velocity of the point at the origin) + n · ω
  double P = 0.0;
  for (int i = 0; i < model.nbodies(); ++i) {
    const BodyData& bd = data.bodies[i];
    const Vec3 v_origin = bd.v_p - model.environment.current - bd.omega.cross(bd.p);
    P += bd.f_drag.head<3>().dot(v_origin) + bd.f_drag.tail<3>().dot(bd.omega);
  }
  return P;
}

}  // namespace uvms
