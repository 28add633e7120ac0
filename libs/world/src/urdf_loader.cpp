// URDF -> KinematicModel through urdfdom: joints, limits and collision geometry (primitives and
// meshes, package:// names resolved under the caller's mesh directory).
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "manava/core/error.h"
#include "manava/world/kinematics.h"
#include "manava/world/limits.h"
#include "manava/world/shape.h"

namespace manava::world {

namespace fs = std::filesystem;

namespace {

/// Collects urdfdom's console messages during one parse, so that the InputError can say why the
/// parse failed instead of urdfdom printing to stderr. The console handler is process-global, so
/// parses are serialised.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/, int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (!errors.empty()) errors += "; ";
      errors += text;
    }
  }
  std::string errors;
};

std::mutex& parseMutex() {
  static std::mutex m;
  return m;
}

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& expected,
                       const std::string& got) {
  throw InputError(InputIssue{{source, 0, 0}, key, expected, got});
}

bool finite(const urdf::Vector3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

Pose toPose(const urdf::Pose& p, const std::string& source, const std::string& key) {
  const urdf::Rotation& r = p.rotation;
  if (!finite(p.position) || !std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z) || !std::isfinite(r.w)) {
    fail(source, key, "finite numbers in <origin xyz rpy>", "a non-finite value");
  }
  Pose X = Pose::Identity();
  X.linear() = Quat(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  X.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  return X;
}

/// The candidate files for a URDF mesh name, most likely first.
std::vector<fs::path> meshCandidates(const std::string& name, const fs::path& mesh_base) {
  std::vector<fs::path> out;
  const std::string kPackage = "package://";
  const std::string kFile = "file://";
  if (name.rfind(kFile, 0) == 0) {
    out.emplace_back(name.substr(kFile.size()));
    return out;
  }
  if (name.rfind(kPackage, 0) == 0) {
    const std::string rest = name.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    const std::string pkg = slash == std::string::npos ? std::string() : rest.substr(0, slash);
    const fs::path rel = slash == std::string::npos ? fs::path(rest) : fs::path(rest.substr(slash + 1));
    out.push_back(mesh_base / rel);
    if (!pkg.empty()) out.push_back(mesh_base / pkg / rel);
    // A description unpacked at its package's sub-folder (mesh_base = <pkg>/urdf, names
    // package://pkg/urdf/meshes/...): drop leading folders of the relative path one at a time.
    std::vector<fs::path> parts(rel.begin(), rel.end());
    for (std::size_t k = 1; k < parts.size(); ++k) {
      fs::path p;
      for (std::size_t i = k; i < parts.size(); ++i) p /= parts[i];
      out.push_back(mesh_base / p);
    }
    return out;
  }
  const fs::path p(name);
  out.push_back(p.is_absolute() ? p : mesh_base / p);
  return out;
}

Shape convertGeometry(const urdf::Geometry& g, const std::string& source, const std::string& key,
                      const fs::path& mesh_base, std::map<std::string, std::shared_ptr<const TriMesh>>& cache) {
  auto positive = [&](double v, const char* what) {
    if (!std::isfinite(v) || v <= 0.0) {
      fail(source, key, std::string("a positive finite ") + what, std::to_string(v));
    }
    return v;
  };
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      return Box{Vec3(positive(b.dim.x, "box size"), positive(b.dim.y, "box size"), positive(b.dim.z, "box size"))};
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      return Cylinder{positive(c.radius, "cylinder radius"), positive(c.length, "cylinder length")};
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(g);
      return Sphere{positive(s.radius, "sphere radius")};
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      const Vec3 scale(positive(m.scale.x, "mesh scale"), positive(m.scale.y, "mesh scale"),
                       positive(m.scale.z, "mesh scale"));
      const std::vector<fs::path> candidates = meshCandidates(m.filename, mesh_base);
      fs::path found;
      for (const fs::path& c : candidates) {
        std::error_code ec;
        if (fs::is_regular_file(c, ec)) {
          found = c;
          break;
        }
      }
      if (found.empty()) {
        std::string tried;
        for (const fs::path& c : candidates) tried += (tried.empty() ? "" : ", ") + c.string();
        fail(source, key, "a readable mesh file (tried " + tried + ")", "'" + m.filename + "'");
      }
      const std::string cache_key = found.string() + "|" + std::to_string(scale.x()) + "," + std::to_string(scale.y()) +
                                    "," + std::to_string(scale.z());
      auto it = cache.find(cache_key);
      if (it == cache.end()) it = cache.emplace(cache_key, loadMesh(found, scale)).first;
      return MeshShape{it->second, found.string()};
    }
  }
  fail(source, key, "box, cylinder, sphere or mesh geometry", "an unknown geometry type");
}

JointType convertJointType(const urdf::Joint& j, const std::string& source) {
  switch (j.type) {
    case urdf::Joint::REVOLUTE: return JointType::Revolute;
    case urdf::Joint::CONTINUOUS: return JointType::Continuous;
    case urdf::Joint::PRISMATIC: return JointType::Prismatic;
    case urdf::Joint::FIXED: return JointType::Fixed;
    case urdf::Joint::FLOATING:
      fail(source, "joint '" + j.name + "'", "type revolute, continuous, prismatic or fixed", "floating");
    case urdf::Joint::PLANAR:
      fail(source, "joint '" + j.name + "'", "type revolute, continuous, prismatic or fixed", "planar");
    default: break;
  }
  fail(source, "joint '" + j.name + "'", "type revolute, continuous, prismatic or fixed", "an unknown type");
}

/// A cycle among the joints' parent -> child links, found in the XML before urdfdom reads it:
/// urdfdom links every joint's parent and child before it looks for the root, and when a cycle
/// leaves no single root, urdf::parseURDF returns null with the links of the cycle owning each
/// other (child_links holds shared pointers): a leak inside urdfdom (fuzz_urdf). A cycle with a root
/// comes back and is unlinked below; one without cannot be reached, so no cycle is given to urdfdom.
/// Returns the link where the cycle closes; nullopt for a tree or XML that urdfdom will refuse.
std::optional<std::string> jointCycleLink(const std::string& urdf_xml) {
  TiXmlDocument doc;
  doc.Parse(urdf_xml.c_str());
  const TiXmlElement* robot = doc.Error() ? nullptr : doc.FirstChildElement("robot");
  if (!robot) return std::nullopt;
  std::map<std::string, std::vector<std::string>> children;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const TiXmlElement* parent = j->FirstChildElement("parent");
    const TiXmlElement* child = j->FirstChildElement("child");
    const char* p = parent ? parent->Attribute("link") : nullptr;
    const char* c = child ? child->Attribute("link") : nullptr;
    if (p && c) children[p].push_back(c);
  }
  // Depth-first colouring: a link met again while it is on the current path closes a cycle.
  enum class Mark { OnPath, Done };
  std::map<std::string, Mark> mark;
  for (const auto& start : children) {
    if (mark.count(start.first)) continue;
    std::vector<std::pair<std::string, std::size_t>> path{{start.first, 0}};
    mark[start.first] = Mark::OnPath;
    while (!path.empty()) {
      auto& [link, next] = path.back();
      const auto it = children.find(link);
      if (it == children.end() || next >= it->second.size()) {
        mark[link] = Mark::Done;
        path.pop_back();
        continue;
      }
      const std::string child = it->second[next++];
      const auto m = mark.find(child);
      if (m != mark.end() && m->second == Mark::OnPath) return child;
      if (m == mark.end()) {
        mark[child] = Mark::OnPath;
        path.emplace_back(child, 0);
      }
    }
  }
  return std::nullopt;
}

}  // namespace

KinematicModel modelFromUrdf(const std::string& urdf_xml, const std::string& source, const fs::path& mesh_base) {
  if (const auto link = jointCycleLink(urdf_xml)) {
    fail(source, "link '" + *link + "'", "a kinematic tree (each link the child of one joint, no cycles)",
         "joints whose parent and child links form a cycle through '" + *link + "'");
  }
  urdf::ModelInterfaceSharedPtr urdf_model;
  std::string parse_errors;
  {
    std::lock_guard<std::mutex> lock(parseMutex());
    CapturingHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      urdf_model = urdf::parseURDF(urdf_xml);
    } catch (const std::exception& e) {
      handler.errors += (handler.errors.empty() ? "" : "; ") + std::string(e.what());
      urdf_model.reset();
    }
    console_bridge::restorePreviousOutputHandler();
    parse_errors = handler.errors;
  }
  if (!urdf_model) {
    fail(source, "", "a well-formed URDF <robot> description",
         parse_errors.empty() ? "text urdfdom could not parse" : "'" + parse_errors + "'");
  }
  // A joint cycle makes urdfdom's links own each other (child_links holds shared pointers), so the
  // model would never be freed: the links are unlinked on every way out of this function.
  struct UnlinkOnExit {
    urdf::ModelInterfaceSharedPtr model;
    ~UnlinkOnExit() {
      for (auto& entry : model->links_) {
        entry.second->child_links.clear();
        entry.second->child_joints.clear();
      }
    }
  } unlink_on_exit{urdf_model};
  const urdf::LinkConstSharedPtr root = urdf_model->getRoot();
  if (!root) fail(source, "", "a URDF with a root link", "no links");

  KinematicModel model;
  std::map<std::string, int> link_index;
  std::map<std::string, std::shared_ptr<const TriMesh>> mesh_cache;

  if (urdf_model->links_.size() > kMaxUrdfLinks || urdf_model->joints_.size() > kMaxUrdfLinks) {
    fail(source, "", "a robot of at most " + std::to_string(kMaxUrdfLinks) + " links and joints",
         std::to_string(urdf_model->links_.size()) + " links, " + std::to_string(urdf_model->joints_.size()) +
             " joints");
  }
  // Depth-first from the root in the file's child order (finalize() then sorts parent-first).
  // A joint whose parent is one of its own descendants makes the child lists a cycle: each link is
  // visited once, and a second visit is that cycle (the walk would otherwise never end).
  std::vector<urdf::LinkConstSharedPtr> stack{root};
  while (!stack.empty()) {
    urdf::LinkConstSharedPtr l = stack.back();
    stack.pop_back();
    if (link_index.count(l->name)) {
      fail(source, "link '" + l->name + "'", "a kinematic tree (each link the child of one joint, no cycles)",
           "a link reached twice from root '" + root->name + "'");
    }
    Link link;
    link.name = l->name;
    std::vector<urdf::CollisionSharedPtr> collisions = l->collision_array;
    if (collisions.empty() && l->collision) collisions.push_back(l->collision);
    for (std::size_t c = 0; c < collisions.size(); ++c) {
      if (!collisions[c] || !collisions[c]->geometry) continue;
      const std::string key = "link '" + l->name + "' collision " + std::to_string(c);
      LinkGeometry g;
      g.shape = convertGeometry(*collisions[c]->geometry, source, key, mesh_base, mesh_cache);
      g.X_LG = toPose(collisions[c]->origin, source, key + " origin");
      link.geometry.push_back(std::move(g));
    }
    link_index[link.name] = static_cast<int>(model.links.size());
    model.links.push_back(std::move(link));
    for (auto it = l->child_links.rbegin(); it != l->child_links.rend(); ++it) stack.push_back(*it);
  }

  for (const auto& [name, l] : urdf_model->links_) {
    if (!link_index.count(name))
      fail(source, "link '" + name + "'", "a link connected to root '" + root->name + "'", "a separate tree");
  }

  for (const auto& [name, uj] : urdf_model->joints_) {
    const std::string key = "joint '" + name + "'";
    Joint j;
    j.name = name;
    j.type = convertJointType(*uj, source);
    j.X_PJ = toPose(uj->parent_to_joint_origin_transform, source, key + " origin");
    const auto parent = link_index.find(uj->parent_link_name);
    const auto child = link_index.find(uj->child_link_name);
    if (parent == link_index.end()) fail(source, key + " parent", "an existing link", "'" + uj->parent_link_name + "'");
    if (child == link_index.end()) fail(source, key + " child", "an existing link", "'" + uj->child_link_name + "'");
    j.parent_link = parent->second;
    j.child_link = child->second;
    if (j.type != JointType::Fixed) {
      const Vec3 axis(uj->axis.x, uj->axis.y, uj->axis.z);
      if (!finite(uj->axis) || axis.norm() < 1e-9) {
        fail(source, key + " axis", "a non-zero finite axis",
             "(" + std::to_string(axis.x()) + ", " + std::to_string(axis.y()) + ", " + std::to_string(axis.z()) + ")");
      }
      j.axis = axis.normalized();
    }
    if (j.type == JointType::Revolute || j.type == JointType::Prismatic) {
      if (!uj->limits) fail(source, key + " limit", "a <limit lower upper> element", "none");
      j.lower = uj->limits->lower;
      j.upper = uj->limits->upper;
      if (!std::isfinite(j.lower) || !std::isfinite(j.upper) || j.lower > j.upper) {
        fail(source, key + " limit", "finite limits with lower <= upper",
             "lower " + std::to_string(j.lower) + ", upper " + std::to_string(j.upper));
      }
    } else if (j.type == JointType::Continuous) {
      // Not enforced (clamp and withinLimits skip continuous joints); one turn for display.
      j.lower = -kPi;
      j.upper = kPi;
    }
    model.joints.push_back(std::move(j));
  }

  try {
    model.finalize();
  } catch (const std::invalid_argument& e) {
    fail(source, "", "a kinematic tree", e.what());
  }
  return model;
}

}  // namespace manava::world
