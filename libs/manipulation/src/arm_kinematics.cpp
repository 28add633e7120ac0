#include "manava/manipulation/arm_kinematics.h"

#include <dlfcn.h>

#include <algorithm>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <string>

namespace manava::manipulation {
namespace {

KDL::Frame toKdl(const Pose& X) {
  const Mat3& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
}

Pose fromKdl(const KDL::Frame& F) {
  Pose X = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = F.M(r, c);
    X.translation()[r] = F.p[r];
  }
  return X;
}

/// Motion of a joint frame by value v (the child frame relative to the joint frame).
Pose jointMotion(const world::Joint& j, double v) {
  Pose M = Pose::Identity();
  if (j.type == world::JointType::Revolute || j.type == world::JointType::Continuous)
    M.linear() = Eigen::AngleAxisd(v, j.axis).toRotationMatrix();
  else if (j.type == world::JointType::Prismatic)
    M.translation() = v * j.axis;
  return M;
}

// KDL's LMA solver keeps an Eigen::JacobiSVD<MatrixXd> whose allocate() is a weak, exported
// template instance. Debian's libompl exports the same symbol, compiled against an older Eigen
// whose SVDBase has no m_info member: its allocate() writes the computeU/V flags 4 bytes lower.
// Whichever library comes first in a binary's load order wins every call; where libompl wins,
// KDL reads computeThinU == false and its Eigen assertion aborts (docs/manipulation.md "IK").
// The link options of this library put liborocos-kdl first; this checks the outcome at run time.
constexpr const char* kSvdAllocate = "_ZN5Eigen9JacobiSVDINS_6MatrixIdLin1ELin1ELi0ELin1ELin1EEELi2EE8allocateEllj";

std::string resolveKdlSvd() {
  void* sym = dlsym(RTLD_DEFAULT, kSvdAllocate);
  if (!sym) return "";  // not exported by anyone: each user binds its own copy
  Dl_info info{};
  if (!dladdr(sym, &info) || !info.dli_fname) return "?";
  return info.dli_fname;
}

}  // namespace

bool kdlLmaSafe() {
  static const bool safe = [] {
    const std::string lib = resolveKdlSvd();
    return lib.empty() || lib.find("orocos-kdl") != std::string::npos;
  }();
  return safe;
}

IkSolverKind effectiveSolver(IkSolverKind wanted) {
  return wanted == IkSolverKind::kLma && !kdlLmaSafe() ? IkSolverKind::kNrJl : wanted;
}

std::string ikSolverLibrary() { return resolveKdlSvd(); }

const char* ikSolverName(IkSolverKind k) { return k == IkSolverKind::kLma ? "kdl-lma" : "kdl-nr-jl"; }

struct ArmKinematics::Impl {
  KDL::Chain chain;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  // LMA (weighted Levenberg-Marquardt): about ten times faster than NR_JL here; NR_JL over KDL's
  // own Householder SVD only where the LMA's Eigen SVD would bind to a foreign copy (above).
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> lma;
  std::unique_ptr<KDL::ChainIkSolverVel_pinv> ik_vel;
  std::unique_ptr<KDL::ChainIkSolverPos_NR_JL> nr;
  KDL::ChainIkSolverPos* ik = nullptr;
  int iterations = -1;
  IkSolverKind kind = IkSolverKind::kLma;
  Eigen::Matrix<double, 6, 1> weights;
};

ArmKinematics::ArmKinematics(const world::AgentModel& model, int arm, const Eigen::VectorXd& q_ref)
    : impl_(std::make_unique<Impl>()), arm_(arm) {
  const world::KinematicModel& km = model.kinematics;
  const world::Arm& a = model.semantics.arms.at(static_cast<std::size_t>(arm));
  std::vector<int> path;  // links from the hand up to (excluding) the root
  for (int l = a.hand_link; l > 0; l = km.joints[km.links[l].parent_joint].parent_link) path.push_back(l);
  std::reverse(path.begin(), path.end());
  for (int l : path) {
    const world::Joint& j = km.joints[km.links[l].parent_joint];
    const bool in_arm = std::find(a.joints.begin(), a.joints.end(), km.links[l].parent_joint) != a.joints.end();
    const KDL::Frame F = toKdl(j.X_PJ);
    if (in_arm && j.q_index >= 0) {
      const KDL::Vector axis = F.M * KDL::Vector(j.axis.x(), j.axis.y(), j.axis.z());
      const auto type = j.type == world::JointType::Prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis;
      impl_->chain.addSegment(KDL::Segment(km.links[l].name, KDL::Joint(j.name, F.p, axis, type), F));
      q_index_.push_back(j.q_index);
      const bool continuous = j.type == world::JointType::Continuous;
      lower_.push_back(continuous ? -kPi : j.lower);
      upper_.push_back(continuous ? kPi : j.upper);
    } else {
      const double v = j.q_index >= 0 ? q_ref[j.q_index] : 0.0;
      impl_->chain.addSegment(
          KDL::Segment(km.links[l].name, KDL::Joint(KDL::Joint::None), toKdl(j.X_PJ * jointMotion(j, v))));
    }
  }
  impl_->fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(impl_->chain);
  impl_->weights << 1, 1, 1, 0.1, 0.1, 0.1;  // metres vs radians: 0.1 rad weighs like 1 cm
}

ArmKinematics::~ArmKinematics() = default;
ArmKinematics::ArmKinematics(ArmKinematics&&) noexcept = default;
ArmKinematics& ArmKinematics::operator=(ArmKinematics&&) noexcept = default;

Eigen::VectorXd ArmKinematics::armOf(const Eigen::VectorXd& q) const {
  Eigen::VectorXd qa(dof());
  for (int i = 0; i < dof(); ++i) qa[i] = q[q_index_[i]];
  return qa;
}

void ArmKinematics::setArm(Eigen::VectorXd& q, const Eigen::VectorXd& qa) const {
  for (int i = 0; i < dof(); ++i) q[q_index_[i]] = qa[i];
}

Pose ArmKinematics::handInRoot(const Eigen::VectorXd& qa) const {
  KDL::JntArray j(static_cast<unsigned>(dof()));
  for (int i = 0; i < dof(); ++i) j(i) = qa[i];
  KDL::Frame F;
  impl_->fk->JntToCart(j, F);
  return fromKdl(F);
}

std::optional<Eigen::VectorXd> ArmKinematics::solve(const Pose& X_RH, const Eigen::VectorXd& seed, Rng& rng,
                                                    const IkParams& p, const Deadline& deadline,
                                                    const std::function<bool(const Eigen::VectorXd&)>& accept,
                                                    int* rejected) const {
  const unsigned n = static_cast<unsigned>(dof());
  // Non-finite input would only waste the restarts: refuse it here.
  if (!X_RH.matrix().allFinite() || !seed.head(n).allFinite()) return std::nullopt;
  const KDL::Frame target = toKdl(X_RH);
  const Stopwatch watch;
  KDL::JntArray init(n), out(n);
  for (unsigned i = 0; i < n; ++i) init(i) = std::clamp(seed[i], lower_[i], upper_[i]);
  const IkSolverKind kind = effectiveSolver(p.solver);
  if (impl_->iterations != p.iterations || impl_->kind != kind || !impl_->ik) {
    impl_->kind = kind;
    if (kind == IkSolverKind::kLma) {
      impl_->lma = std::make_unique<KDL::ChainIkSolverPos_LMA>(impl_->chain, impl_->weights, 1e-6, p.iterations, 1e-12);
      impl_->ik = impl_->lma.get();
    } else {
      KDL::JntArray q_min(n), q_max(n);
      for (unsigned i = 0; i < n; ++i) {
        q_min(i) = lower_[i];
        q_max(i) = upper_[i];
      }
      impl_->ik_vel = std::make_unique<KDL::ChainIkSolverVel_pinv>(impl_->chain);
      impl_->nr = std::make_unique<KDL::ChainIkSolverPos_NR_JL>(impl_->chain, q_min, q_max, *impl_->fk, *impl_->ik_vel,
                                                                p.iterations, 1e-6);
      impl_->ik = impl_->nr.get();
    }
    impl_->iterations = p.iterations;
  }
  for (int attempt = 0; attempt <= p.restarts; ++attempt) {
    if (attempt > 0) {
      if (watch.elapsedMs() > p.budget_ms || deadline.expired()) break;
      for (unsigned i = 0; i < n; ++i) init(i) = rng.uniform(lower_[i], upper_[i]);
    }
    impl_->ik->CartToJnt(init, target, out);
    // Continuous joints are wrapped, then every joint must be inside its limits.
    Eigen::VectorXd qa(n);
    bool inside = true;
    for (unsigned i = 0; i < n; ++i) {
      double v = out(i);
      if (lower_[i] == -kPi && upper_[i] == kPi) v = wrapAngle(v);
      if (v < lower_[i] - 1e-9 || v > upper_[i] + 1e-9) inside = false;
      qa[i] = std::clamp(v, lower_[i], upper_[i]);
    }
    if (!inside) continue;
    const Pose X = handInRoot(qa);
    const double dp = (X.translation() - X_RH.translation()).norm();
    const double dr = Eigen::AngleAxisd(X.linear().transpose() * X_RH.linear()).angle();
    if (dp > p.tolerance || dr > p.tolerance) continue;
    if (!accept || accept(qa)) return qa;
    if (rejected) ++*rejected;
  }
  return std::nullopt;
}

}  // namespace manava::manipulation
