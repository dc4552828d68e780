// A RigidTree as a pinocchio::Model, and aba and rnea on stored states (bench/pinocchio_tree.hpp).
// Compiled twice (bench/CMakeLists.txt): into uvms_pinocchio_wheel, with Pinocchio's explicit
// template instantiations, so that aba and rnea are the wheel's libpinocchio_default.so; and into
// uvms_pinocchio_native, header-only with uvms's flags. UVMS_PINOCCHIO_FACTORY names the factory.
#include "pinocchio_tree.hpp"

#include <Eigen/Core>
#include <cstdio>
#include <memory>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/spatial.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef UVMS_PINOCCHIO_FACTORY
#error "UVMS_PINOCCHIO_FACTORY must name the factory (bench/CMakeLists.txt)"
#endif

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;
using Ref = Eigen::Ref<const VectorXd>;

Matrix3d matrix3(const double* m) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m);
}

// the revolute joint about `axis`: Pinocchio's specialised RX, RY, RZ for a unit axis (as its
// URDF parser chooses), the general one otherwise
pinocchio::JointModel revolute(const double* axis) {
  const Vector3d a(axis[0], axis[1], axis[2]);
  if (a == Vector3d::UnitX()) return pinocchio::JointModelRX();
  if (a == Vector3d::UnitY()) return pinocchio::JointModelRY();
  if (a == Vector3d::UnitZ()) return pinocchio::JointModelRZ();
  return pinocchio::JointModelRevoluteUnaligned(a);
}

class Tree final : public uvms::bench::PinocchioTree {
 public:
  explicit Tree(const uvms::bench::RigidTree& tree) {
    // body i moves with joint i + 1 (joint 0 is Pinocchio's universe)
    for (size_t i = 0; i < tree.bodies.size(); ++i) {
      const uvms::bench::RigidBody& b = tree.bodies[i];
      pinocchio::JointIndex joint;
      if (i == 0) {
        if (b.parent != -1) throw std::invalid_argument("pinocchio_tree: body 0 must be the base");
        joint = model_.addJoint(0, pinocchio::JointModelFreeFlyer(), pinocchio::SE3::Identity(),
                                "base");
      } else {
        if (b.parent < 0 || b.parent >= static_cast<int>(i))
          throw std::invalid_argument("pinocchio_tree: parents must come before their children");
        const pinocchio::SE3 placement(matrix3(b.origin_R),
                                       Vector3d(b.origin_xyz[0], b.origin_xyz[1], b.origin_xyz[2]));
        joint = model_.addJoint(static_cast<pinocchio::JointIndex>(b.parent + 1), revolute(b.axis),
                                placement, "joint_" + std::to_string(i));
      }
      model_.appendBodyToJoint(
          joint,
          pinocchio::Inertia(b.mass, Vector3d(b.com[0], b.com[1], b.com[2]), matrix3(b.inertia)));
    }
    model_.gravity.linear(Vector3d(tree.gravity[0], tree.gravity[1], tree.gravity[2]));
    model_.gravity.angular().setZero();
    data_ = std::make_unique<pinocchio::Data>(model_);
  }

  int nq() const override { return model_.nq; }
  int nv() const override { return model_.nv; }

  std::string describe() const override {
    char text[200];
    std::snprintf(text, sizeof text, "Pinocchio %s, %s, Eigen %d.%d.%d, static alignment %d bytes",
                  PINOCCHIO_VERSION,
#ifdef PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION
                  "aba/rnea from the wheel's libpinocchio_default.so",
#else
                  "aba/rnea compiled here from the headers",
#endif
                  EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION,
                  static_cast<int>(EIGEN_MAX_STATIC_ALIGN_BYTES));
    return text;
  }

  void set_states(const std::vector<std::vector<double>>& q,
                  const std::vector<std::vector<double>>& v,
                  const std::vector<std::vector<double>>& tau,
                  const std::vector<std::vector<double>>& a) override {
    auto copy = [](const std::vector<std::vector<double>>& from, int n, std::vector<VectorXd>& to) {
      to.clear();
      for (const std::vector<double>& x : from) {
        if (static_cast<int>(x.size()) != n)
          throw std::invalid_argument("pinocchio_tree: wrong size");
        to.push_back(Eigen::Map<const VectorXd>(x.data(), n));
      }
    };
    copy(q, model_.nq, q_);
    copy(v, model_.nv, v_);
    copy(tau, model_.nv, tau_);
    copy(a, model_.nv, a_);
  }

  // Ref<const VectorXd> arguments: the signature the wheel instantiates (pinocchio/src/algorithm/
  // aba.hxx, rnea.hxx), so that the call is the library's
  const double* aba(int k, bool world) override {
    return pinocchio::aba(model_, *data_, Ref(q_[k]), Ref(v_[k]), Ref(tau_[k]),
                          world ? pinocchio::Convention::WORLD : pinocchio::Convention::LOCAL)
        .data();
  }

  const double* rnea(int k) override {
    return pinocchio::rnea(model_, *data_, Ref(q_[k]), Ref(v_[k]), Ref(a_[k])).data();
  }

 private:
  pinocchio::Model model_;
  std::unique_ptr<pinocchio::Data> data_;
  std::vector<VectorXd> q_, v_, tau_, a_;
};

}  // namespace

// the library's one exported symbol (compiled with -fvisibility=hidden)
extern "C" [[gnu::visibility("default")]] uvms::bench::PinocchioTree* UVMS_PINOCCHIO_FACTORY(
    const uvms::bench::RigidTree& tree) {
  return new Tree(tree);
}
