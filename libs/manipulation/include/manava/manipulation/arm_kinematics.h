// One robot arm as a KDL chain (liborocos-kdl) for inverse kinematics: random restarts of the
// Levenberg-Marquardt solver (or Newton-Raphson, see IkSolverKind), inside joint limits, bounded in time and attempts
// (the original planner's randomized IK, 3000 tries, spec ch07 §2.7). Forward kinematics of the whole robot stays with
// world::forwardKinematics; the chain only moves the arm's joints.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "manava/core/deadline.h"
#include "manava/core/math.h"
#include "manava/core/params.h"
#include "manava/core/random.h"
#include "manava/world/agent_model.h"

namespace manava::manipulation {

/// KDL's Levenberg-Marquardt solver (ChainIkSolverPos_LMA) or Newton-Raphson with joint limits
/// (ChainIkSolverPos_NR_JL over the pinv velocity solver).
enum class IkSolverKind : std::uint8_t { kLma, kNrJl };
/// Whether KDL's LMA can run in this process: its Eigen SVD symbols bind to KDL's own copy, not
/// to libompl's older-Eigen one (an ODR clash, see arm_kinematics.cpp). Decided once.
bool kdlLmaSafe();
/// The solver that runs when `wanted` is asked for: LMA falls back to NR_JL where it is not safe.
IkSolverKind effectiveSolver(IkSolverKind wanted);
/// "kdl-lma" or "kdl-nr-jl".
const char* ikSolverName(IkSolverKind k);
/// The library whose Eigen::JacobiSVD<MatrixXd>::allocate the process binds ("" when none exports it).
std::string ikSolverLibrary();

/// IK attempts (planner.yaml `ik`): the original planner's randomized IK tried up to 3000 times;
/// here the attempt count is the reproducible limit and the time budget a safety cap.
struct IkParams {
  int restarts = 8;          ///< random restarts after the seeded attempt
  int iterations = 80;       ///< solver iterations per attempt
  double tolerance = 0.002;  ///< m position error; the same in rad for orientation
  double budget_ms = 1000;   ///< safety cap per query (the attempt count is the limit)
  IkSolverKind solver = IkSolverKind::kLma;

  template <class Self, class Visit>
  static void fields(Self& p, Visit&& v) {
    v("restarts", p.restarts, params::between(0, 10000));
    v("iterations", p.iterations, params::between(1, 100000));
    v("tolerance", p.tolerance, params::positive());
    v("budget_ms", p.budget_ms, params::positive());
    v("solver", p.solver, params::names<IkSolverKind>({{"lma", IkSolverKind::kLma}, {"nr-jl", IkSolverKind::kNrJl}}));
  }
};

class ArmKinematics {
 public:
  /// The chain from the robot's root link to `arm.hand_link`; joints not in the arm are frozen at
  /// their values in q_ref (e.g. the PR2 torso lift).
  ArmKinematics(const world::AgentModel& model, int arm, const Eigen::VectorXd& q_ref);
  ~ArmKinematics();
  ArmKinematics(ArmKinematics&&) noexcept;
  ArmKinematics& operator=(ArmKinematics&&) noexcept;

  int arm() const { return arm_; }
  int dof() const { return static_cast<int>(q_index_.size()); }
  /// Configuration-vector index of each arm joint, shoulder first.
  const std::vector<int>& qIndex() const { return q_index_; }
  double lower(int i) const { return lower_[i]; }
  double upper(int i) const { return upper_[i]; }

  /// Arm joints of a full configuration, and back.
  Eigen::VectorXd armOf(const Eigen::VectorXd& q) const;
  void setArm(Eigen::VectorXd& q, const Eigen::VectorXd& qa) const;

  /// Hand-link pose in the robot's root frame (FK through KDL).
  Pose handInRoot(const Eigen::VectorXd& qa) const;

  /// Arm joints putting the hand link at X_RH (root frame), first from `seed`, then from random
  /// starts drawn from `rng`, until a solution `accept`s (e.g. collision-free: the original
  /// planner's randomized collision-free IK), the attempt count, the time budget or the deadline.
  /// `rejected` counts solutions found but not accepted.
  std::optional<Eigen::VectorXd> solve(const Pose& X_RH, const Eigen::VectorXd& seed, Rng& rng, const IkParams& p,
                                       const Deadline& deadline,
                                       const std::function<bool(const Eigen::VectorXd&)>& accept = {},
                                       int* rejected = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int arm_ = 0;
  std::vector<int> q_index_;
  std::vector<double> lower_, upper_;
};

}  // namespace manava::manipulation
