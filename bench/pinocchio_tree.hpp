#pragma once
// The benchmark's door to Pinocchio (bench/engines_bench.cpp): a rigid tree described in plain
// numbers, built as a pinocchio::Model inside a shared library of its own, with aba and rnea
// called there on states handed over once.
//
// Why a door and not Pinocchio's headers in the benchmark itself: Pinocchio's Model and Data hold
// Eigen's fixed-size types, whose alignment, and so the structs' layout, follow the compiler's
// flags. The PyPI wheel's libpinocchio_default.so is built for generic x86-64 (16-byte
// alignment), uvms and the benchmark with -march=native (AVX-512: 64). Code of both in one
// program would break the one-definition rule (the same inline Eigen and Pinocchio functions
// compiled two ways, one copy kept by the linker). So each variant of the door is a shared
// library with its own flags that exports its factory only (a linker version script, bench/
// CMakeLists.txt), and nothing of Eigen or Pinocchio crosses it:
//   - uvms_pinocchio_wheel: compiled like the wheel (no -march), with Pinocchio's explicit
//     template instantiations on, so aba and rnea run in the wheel's libpinocchio_default.so;
//   - uvms_pinocchio_native: Pinocchio's templates compiled here with uvms's flags (-O3
//     -march=native), header-only, for a comparison on equal compilers.

#include <string>
#include <vector>

namespace uvms::bench {

/// One body of a tree of revolute joints on a free-flying base, in the body's frame (SI units).
/// Body 0 is the base (its joint is a free flyer at the world origin); body i > 0 hangs from
/// body `parent` by a revolute joint whose frame is (origin_R, origin_xyz) in the parent's frame
/// and which turns about `axis` of that frame, as uvms::Joint.
struct RigidBody {
  int parent = -1;
  double mass = 0.0;
  double com[3] = {0, 0, 0};
  double inertia[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};  // about the CoM, row-major
  double origin_xyz[3] = {0, 0, 0};
  double origin_R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  // row-major
  double axis[3] = {0, 0, 1};
};

struct RigidTree {
  std::vector<RigidBody> bodies;  // parents before children
  double gravity[3] = {0, 0, 0};  // in the world frame, m/s²
};

/// Pinocchio's model of a RigidTree and the states it is timed on, in Pinocchio's coordinates:
/// q = [r (3); quaternion x, y, z, w; φ], v = [base twist in the base frame (linear, angular); φ̇],
/// tau the generalized forces conjugate to v, a = v̇.
class PinocchioTree {
 public:
  virtual ~PinocchioTree() = default;
  virtual int nq() const = 0;
  virtual int nv() const = 0;
  /// Pinocchio's version, the build (wheel library or headers) and Eigen's static alignment.
  virtual std::string describe() const = 0;
  /// Stores the states (each q of nq, v, tau and a of nv entries); no Pinocchio call.
  virtual void set_states(const std::vector<std::vector<double>>& q,
                          const std::vector<std::vector<double>>& v,
                          const std::vector<std::vector<double>>& tau,
                          const std::vector<std::vector<double>>& a) = 0;
  /// aba on state k (q, v, tau), in Pinocchio's LOCAL (default) or WORLD convention; returns
  /// data.ddq (nv entries). Allocates nothing.
  virtual const double* aba(int k, bool world) = 0;
  /// rnea on state k (q, v, a); returns data.tau (nv entries). Allocates nothing.
  virtual const double* rnea(int k) = 0;
};

}  // namespace uvms::bench

// the factories, one per library (extern "C": the version script exports these names only)
extern "C" uvms::bench::PinocchioTree* uvms_pinocchio_wheel(const uvms::bench::RigidTree& tree);
extern "C" uvms::bench::PinocchioTree* uvms_pinocchio_native(const uvms::bench::RigidTree& tree);
