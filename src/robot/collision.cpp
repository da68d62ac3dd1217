#include "robot/collision.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/ellipsoid.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string_view>

#include "sim/world.hpp"

namespace oac::robot {

namespace {

// Queries keep the robot's frames in fixed arrays on the stack (no allocation,
// no shared scratch); the RX60 + FTACL + PG70 chain has 13 bodies and 17 geoms.
constexpr int kMaxRobotBodies = 32;
constexpr int kMaxRobotGeoms = 64;

// A MuJoCo primitive: its mjtGeom type and geom_size (radii and half-lengths).
struct ShapeSpec {
  int type = mjGEOM_SPHERE;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

std::shared_ptr<fcl::CollisionGeometryd> make_fcl_shape(const ShapeSpec& s) {
  // FCL takes full lengths where MuJoCo takes half-lengths.
  switch (s.type) {
    case mjGEOM_SPHERE: return std::make_shared<fcl::Sphered>(s.size[0]);
    case mjGEOM_CAPSULE: return std::make_shared<fcl::Capsuled>(s.size[0], 2 * s.size[1]);
    case mjGEOM_CYLINDER: return std::make_shared<fcl::Cylinderd>(s.size[0], 2 * s.size[1]);
    case mjGEOM_BOX: return std::make_shared<fcl::Boxd>(2 * s.size[0], 2 * s.size[1], 2 * s.size[2]);
    case mjGEOM_ELLIPSOID: return std::make_shared<fcl::Ellipsoidd>(s.size[0], s.size[1], s.size[2]);
    default: break;
  }
  throw sim::ModelError("the collision checker has no FCL primitive for MuJoCo geom type " + std::to_string(s.type));
}

// Calls f with a stack copy of the shape. fcl::CollisionObject's constructor
// writes the local bounding box into its geometry, so a query object must not
// share the world's geometry with other threads.
template <class F>
void with_local_shape(const ShapeSpec& s, F&& f) {
  switch (s.type) {
    case mjGEOM_SPHERE: { fcl::Sphered g(s.size[0]); f(g); return; }
    case mjGEOM_CAPSULE: { fcl::Capsuled g(s.size[0], 2 * s.size[1]); f(g); return; }
    case mjGEOM_CYLINDER: { fcl::Cylinderd g(s.size[0], 2 * s.size[1]); f(g); return; }
    case mjGEOM_BOX: { fcl::Boxd g(2 * s.size[0], 2 * s.size[1], 2 * s.size[2]); f(g); return; }
    case mjGEOM_ELLIPSOID: { fcl::Ellipsoidd g(s.size[0], s.size[1], s.size[2]); f(g); return; }
    default: throw std::logic_error("unsupported shape in a query");
  }
}

double bounding_radius(const ShapeSpec& s) {
  switch (s.type) {
    case mjGEOM_SPHERE: return s.size[0];
    case mjGEOM_CAPSULE: return s.size[0] + s.size[1];
    case mjGEOM_CYLINDER: return std::hypot(s.size[0], s.size[1]);
    case mjGEOM_BOX: return s.size.norm();
    case mjGEOM_ELLIPSOID: return s.size.maxCoeff();
    default: return std::numeric_limits<double>::infinity();
  }
}

// Lowest world Z of a primitive at a pose: the support point along -Z, which
// is what a half-space test computes, exact for every primitive here.
double lowest_z(const ShapeSpec& s, const Eigen::Isometry3d& pose) {
  const double cz = pose.translation().z();
  const Eigen::Vector3d zrow = pose.linear().row(2).transpose();  // world Z of each local axis
  switch (s.type) {
    case mjGEOM_SPHERE: return cz - s.size[0];
    case mjGEOM_CAPSULE: return cz - std::abs(zrow[2]) * s.size[1] - s.size[0];
    case mjGEOM_CYLINDER:
      return cz - std::abs(zrow[2]) * s.size[1] - s.size[0] * std::sqrt(std::max(0.0, 1.0 - zrow[2] * zrow[2]));
    case mjGEOM_BOX: return cz - zrow.cwiseAbs().dot(s.size);
    case mjGEOM_ELLIPSOID: return cz - zrow.cwiseProduct(s.size).norm();
    default: return -std::numeric_limits<double>::infinity();
  }
}

bool bitmask_allows(int contype1, int conaffinity1, int contype2, int conaffinity2) {
  return (contype1 & conaffinity2) || (contype2 & conaffinity1);
}

Eigen::Isometry3d pose_of(const double* pos, const double* quat) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  return T;
}

Eigen::Isometry3d pose_of_xmat(const double* pos, const double* xmat) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) T.linear()(i, j) = xmat[3 * i + j];
  T.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  return T;
}

std::string geom_name(const mjModel* m, int g) {
  const char* n = mj_id2name(m, mjOBJ_GEOM, g);
  if (n && *n) return n;
  const char* b = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
  return std::string(b ? b : "body") + "#geom" + std::to_string(g);
}

// The child of the world that a body hangs from.
int top_body(const mjModel* m, int b) {
  while (b > 0 && m->body_parentid[b] != 0) b = m->body_parentid[b];
  return b;
}

bool is_object_body(const mjModel* m, int b) {
  const int top = top_body(m, b);
  if (top <= 0) return false;
  const char* n = mj_id2name(m, mjOBJ_BODY, top);
  return n && std::string_view(n).rfind("obj_", 0) == 0;
}

}  // namespace

// ---------------------------------------------------------------------------
// The robot and the static cell, built once per model.

struct CollisionWorld::RobotModel {
  enum class Drive { fixed, arm, finger };
  struct Body {
    int parent = -1;  // index in `bodies`, -1: fixed to the world
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();  // in the parent body frame, at qpos0
    Drive drive = Drive::fixed;
    int arm_index = -1;       // 0..5 for rx60_j1..j6
    int joint_type = -1;      // mjJNT_HINGE or mjJNT_SLIDE
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ(), anchor = Eigen::Vector3d::Zero();
    double qpos0 = 0;
  };
  struct Geom {
    std::string name;
    int body = 0;  // index in `bodies`
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    ShapeSpec shape;
    std::shared_ptr<const fcl::CollisionGeometryd> geometry;  // shared, read-only
    double radius = 0;  // bounding sphere about the geom origin
    int contype = 0, conaffinity = 0;
    bool moving = true;  // false for the base, which stands on the pedestal
  };
  struct CellGeom {
    std::string name;
    Eigen::Isometry3d pose;
    ShapeSpec shape;
    int contype = 0, conaffinity = 0;
  };

  std::vector<Body> bodies;
  std::vector<Geom> geoms;
  std::vector<std::pair<int, int>> self_pairs;
  std::vector<CellGeom> cell;
  struct ObjectGeom {
    int geom_id = -1, body_id = -1;  // in the model
    std::string name;
    ShapeSpec shape;
    int contype = 0, conaffinity = 0;
  };
  std::vector<ObjectGeom> object_geoms;  // the oracle's candidates, posed from an mjData
  int model_ngeom = 0;
  bool has_floor = false;
  double floor_height = -std::numeric_limits<double>::infinity();
  double max_opening = 0;
  CollisionOptions options;

  // Geom poses for a configuration; `out` holds geoms.size() entries.
  void geom_poses(const Joints& q, double jaw_opening, Eigen::Isometry3d* out) const {
    if (!(jaw_opening >= -1e-9 && jaw_opening <= max_opening + 1e-9))
      throw std::invalid_argument("jaw opening " + std::to_string(jaw_opening) + " m outside [0, " +
                                  std::to_string(max_opening) + "]");
    std::array<Eigen::Isometry3d, kMaxRobotBodies> frame;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      const Body& body = bodies[b];
      Eigen::Isometry3d T = body.parent < 0 ? body.local : frame[static_cast<std::size_t>(body.parent)] * body.local;
      if (body.drive != Drive::fixed) {
        const double value = body.drive == Drive::arm ? q[static_cast<std::size_t>(body.arm_index)] : jaw_opening / 2;
        const double delta = value - body.qpos0;
        // As mj_kinematics: a hinge turns the body about its axis through the
        // joint anchor, a slide moves it along the axis.
        if (body.joint_type == mjJNT_HINGE) {
          T = T * Eigen::Translation3d(body.anchor) * Eigen::AngleAxisd(delta, body.axis) *
              Eigen::Translation3d(-body.anchor);
        } else {
          T = T * Eigen::Translation3d(delta * body.axis);
        }
      }
      frame[b] = T;
    }
    for (std::size_t g = 0; g < geoms.size(); ++g)
      out[g] = frame[static_cast<std::size_t>(geoms[g].body)] * geoms[g].local;
  }
};

struct CollisionWorld::Environment {
  struct Entry {
    CollisionKind kind;
    std::string name;
    int contype = 1, conaffinity = 1;
  };
  ObjectKnowledge knowledge = ObjectKnowledge::none;
  std::size_t known_geoms = 0;
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometries;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  std::vector<Entry> entries;  // per object; the object's user data is its index here
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> manager;

  void add(std::shared_ptr<fcl::CollisionGeometryd> geometry, const Eigen::Isometry3d& pose, Entry entry) {
    auto obj = std::make_unique<fcl::CollisionObjectd>(geometry, pose);
    obj->setUserData(reinterpret_cast<void*>(static_cast<std::uintptr_t>(entries.size())));
    geometries.push_back(std::move(geometry));
    objects.push_back(std::move(obj));
    entries.push_back(std::move(entry));
  }
  void finish() {
    manager = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
    std::vector<fcl::CollisionObjectd*> raw;
    for (auto& o : objects) raw.push_back(o.get());
    manager->registerObjects(raw);
    manager->setup();
  }
};

namespace {

using RobotModel = CollisionWorld::RobotModel;
using Environment = CollisionWorld::Environment;

std::shared_ptr<Environment> make_environment(const RobotModel& robot, ObjectKnowledge knowledge) {
  auto env = std::make_shared<Environment>();
  env->knowledge = knowledge;
  for (const auto& c : robot.cell)
    env->add(make_fcl_shape(c.shape), c.pose, {CollisionKind::cell, c.name, c.contype, c.conaffinity});
  return env;
}

std::size_t env_index(const fcl::CollisionObjectd* o) {
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(o->getUserData()));
}

// Walks the query through the environment tree; the tree passes each
// candidate whose bounding box overlaps the query's.
struct CollideQuery {
  const RobotModel* robot;
  const Environment* env;
  const fcl::CollisionObjectd* query;
  int robot_geom;
  bool collect_all;
  std::vector<CollisionPair>* found;
  bool hit = false;
};

bool collide_callback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
  auto* cq = static_cast<CollideQuery*>(data);
  const fcl::CollisionObjectd* other = a == cq->query ? b : a;
  const auto& entry = cq->env->entries[env_index(other)];
  const auto& geom = cq->robot->geoms[static_cast<std::size_t>(cq->robot_geom)];
  if (!bitmask_allows(geom.contype, geom.conaffinity, entry.contype, entry.conaffinity)) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(cq->query, other, request, result);
  if (!result.isCollision()) return false;
  cq->hit = true;
  if (cq->found) cq->found->push_back({entry.kind, geom.name, entry.name});
  return !cq->collect_all;  // true stops the traversal
}

struct DistanceQuery {
  const RobotModel* robot;
  const Environment* env;
  const fcl::CollisionObjectd* query;
  int robot_geom;
  double min_distance = std::numeric_limits<double>::infinity();
};

bool distance_callback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data, double& dist) {
  auto* dq = static_cast<DistanceQuery*>(data);
  const fcl::CollisionObjectd* other = a == dq->query ? b : a;
  const auto& entry = dq->env->entries[env_index(other)];
  const auto& geom = dq->robot->geoms[static_cast<std::size_t>(dq->robot_geom)];
  if (bitmask_allows(geom.contype, geom.conaffinity, entry.contype, entry.conaffinity)) {
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(dq->query, other, request, result);
    dq->min_distance = std::min(dq->min_distance, std::max(0.0, result.min_distance));
  }
  dist = dq->min_distance;  // lets the tree prune farther boxes
  return dq->min_distance <= 0;
}

// The shared collision sweep: floor, self, then cell and objects. Stops at
// the first pair unless `collect_all`.
bool sweep(const RobotModel& robot, const Environment& env, const Joints& q, double jaw_opening, bool collect_all,
           std::vector<CollisionPair>* found) {
  std::array<Eigen::Isometry3d, kMaxRobotGeoms> pose;
  robot.geom_poses(q, jaw_opening, pose.data());
  bool hit = false;
  const std::size_t n = robot.geoms.size();

  if (robot.has_floor) {
    for (std::size_t g = 0; g < n; ++g) {
      const auto& geom = robot.geoms[g];
      if (!geom.moving) continue;
      if (lowest_z(geom.shape, pose[g]) < robot.floor_height) {
        hit = true;
        if (found) found->push_back({CollisionKind::floor, geom.name, "floor"});
        if (!collect_all) return true;
      }
    }
  }

  fcl::CollisionRequestd request;
  for (const auto& [i, j] : robot.self_pairs) {
    const auto& a = robot.geoms[static_cast<std::size_t>(i)];
    const auto& b = robot.geoms[static_cast<std::size_t>(j)];
    const Eigen::Isometry3d& pa = pose[static_cast<std::size_t>(i)];
    const Eigen::Isometry3d& pb = pose[static_cast<std::size_t>(j)];
    const double reach = a.radius + b.radius;
    if ((pa.translation() - pb.translation()).squaredNorm() > reach * reach) continue;
    fcl::CollisionResultd result;
    fcl::collide(a.geometry.get(), pa, b.geometry.get(), pb, request, result);
    if (result.isCollision()) {
      hit = true;
      if (found) found->push_back({CollisionKind::self, a.name, b.name});
      if (!collect_all) return true;
    }
  }

  if (env.manager && !env.objects.empty()) {
    for (std::size_t g = 0; g < n; ++g) {
      const auto& geom = robot.geoms[g];
      if (!geom.moving) continue;
      bool stop = false;
      with_local_shape(geom.shape, [&](fcl::CollisionGeometryd& local) {
        // Non-owning handle to the stack shape: no reference counting.
        std::shared_ptr<fcl::CollisionGeometryd> handle(std::shared_ptr<void>(), &local);
        fcl::CollisionObjectd query(handle, pose[g]);
        CollideQuery cq{&robot, &env, &query, static_cast<int>(g), collect_all, found};
        env.manager->collide(&query, &cq, collide_callback);
        if (cq.hit) {
          hit = true;
          stop = !collect_all;
        }
      });
      if (stop) return true;
    }
  }
  return hit;
}

}  // namespace

// ---------------------------------------------------------------------------

const char* to_string(ObjectKnowledge k) {
  switch (k) {
    case ObjectKnowledge::none: return "none";
    case ObjectKnowledge::oracle: return "oracle";
    case ObjectKnowledge::perceived: return "perceived";
  }
  return "?";
}

const char* to_string(CollisionKind k) {
  switch (k) {
    case CollisionKind::floor: return "floor";
    case CollisionKind::cell: return "cell";
    case CollisionKind::object: return "object";
    case CollisionKind::perceived_point: return "perceived_point";
    case CollisionKind::self: return "self";
  }
  return "?";
}

CollisionWorld::CollisionWorld(std::shared_ptr<const RobotModel> robot, std::shared_ptr<const Environment> env)
    : robot_(std::move(robot)), env_(std::move(env)) {}

CollisionWorld::CollisionWorld(const mjModel* m, const CollisionOptions& options) {
  auto robot = std::make_shared<RobotModel>();
  robot->options = options;

  // The robot is the body tree that carries rx60_j1.
  const int j1 = sim::require_id(m, mjOBJ_JOINT, "rx60_j1");
  const int root = top_body(m, m->jnt_bodyid[j1]);
  std::vector<int> body_index(static_cast<std::size_t>(m->nbody), -1);
  for (int b = root; b < m->nbody; ++b) {
    // MuJoCo numbers bodies depth-first, parents before children.
    const bool in_robot = b == root || (m->body_parentid[b] >= 0 && body_index[static_cast<std::size_t>(m->body_parentid[b])] >= 0);
    if (!in_robot) continue;
    RobotModel::Body body;
    body.parent = b == root ? -1 : body_index[static_cast<std::size_t>(m->body_parentid[b])];
    body.local = pose_of(m->body_pos + 3 * b, m->body_quat + 4 * b);
    if (m->body_jntnum[b] > 1)
      throw sim::ModelError(std::string("robot body '") + mj_id2name(m, mjOBJ_BODY, b) + "' has more than one joint");
    if (m->body_jntnum[b] == 1) {
      const int j = m->body_jntadr[b];
      const std::string name = mj_id2name(m, mjOBJ_JOINT, j) ? mj_id2name(m, mjOBJ_JOINT, j) : "";
      body.joint_type = m->jnt_type[j];
      body.axis = Eigen::Vector3d(m->jnt_axis + 3 * j).normalized();
      body.anchor = Eigen::Vector3d(m->jnt_pos + 3 * j);
      body.qpos0 = m->qpos0[m->jnt_qposadr[j]];
      if (body.joint_type == mjJNT_HINGE && name.size() == 7 && name.rfind("rx60_j", 0) == 0 && name[6] >= '1' &&
          name[6] <= '6') {
        body.drive = RobotModel::Drive::arm;
        body.arm_index = name[6] - '1';
      } else if (body.joint_type == mjJNT_SLIDE) {
        // The PG70's two jaws; the coupling keeps them equal.
        body.drive = RobotModel::Drive::finger;
        robot->max_opening = std::max(robot->max_opening, 2 * m->jnt_range[2 * j + 1]);
      } else {
        throw sim::ModelError("robot joint '" + name + "' is neither an RX60 joint nor a gripper jaw");
      }
    }
    body_index[static_cast<std::size_t>(b)] = static_cast<int>(robot->bodies.size());
    robot->bodies.push_back(body);
  }
  if (robot->bodies.size() > static_cast<std::size_t>(kMaxRobotBodies))
    throw sim::ModelError("the robot has more bodies than the collision checker's query buffers");

  // Rigid groups as MuJoCo's collision filter sees them (body_weldid), with
  // the base, welded to the world, as a group of its own.
  auto link_of = [&](int b) { return m->body_weldid[b] == 0 ? root : m->body_weldid[b]; };
  auto parent_link_of = [&](int link) { return link == root ? -1 : link_of(m->body_parentid[link]); };
  std::vector<int> geom_body;  // MuJoCo body per robot geom
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (body_index[static_cast<std::size_t>(b)] < 0) continue;
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;  // visual only, e.g. a test payload
    RobotModel::Geom geom;
    geom.name = geom_name(m, g);
    geom.body = body_index[static_cast<std::size_t>(b)];
    geom.local = pose_of(m->geom_pos + 3 * g, m->geom_quat + 4 * g);
    geom.shape = {m->geom_type[g], Eigen::Vector3d(m->geom_size + 3 * g)};
    geom.geometry = make_fcl_shape(geom.shape);
    geom.radius = bounding_radius(geom.shape);
    geom.contype = m->geom_contype[g];
    geom.conaffinity = m->geom_conaffinity[g];
    geom.moving = link_of(b) != root;
    robot->geoms.push_back(std::move(geom));
    geom_body.push_back(b);
  }
  if (robot->geoms.size() > static_cast<std::size_t>(kMaxRobotGeoms))
    throw sim::ModelError("the robot has more geoms than the collision checker's query buffers");

  // Self-collision pairs: MuJoCo's own filter (mj_collision), so that the
  // checker and the physics agree on what may touch. Left out are geoms of
  // one rigid group (the flange, FTACL halves, adapter and PG70 housing are
  // welded together and touch by construction), groups joined by a joint
  // (each link and the next share a joint axis and overlap around it; the
  // jaws slide on the PG70), the pairs the MJCF excludes (the two jaws, which
  // meet when closed) and pairs whose contype/conaffinity never collide.
  auto excluded = [&](int b1, int b2) {
    for (int e = 0; e < m->nexclude; ++e) {
      const int sig = m->exclude_signature[e];
      if (sig == (b1 << 16) + b2 || sig == (b2 << 16) + b1) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < robot->geoms.size(); ++i) {
    for (std::size_t j = i + 1; j < robot->geoms.size(); ++j) {
      const int bi = geom_body[i], bj = geom_body[j];
      const int li = link_of(bi), lj = link_of(bj);
      if (li == lj || parent_link_of(li) == lj || parent_link_of(lj) == li) continue;
      if (excluded(bi, bj)) continue;
      const auto& a = robot->geoms[i];
      const auto& b = robot->geoms[j];
      if (!bitmask_allows(a.contype, a.conaffinity, b.contype, b.conaffinity)) continue;
      robot->self_pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  }

  // The static cell: collidable geoms welded to the world that are neither
  // robot nor object; planes are the floor.
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (body_index[static_cast<std::size_t>(b)] >= 0 || m->body_weldid[b] != 0 || is_object_body(m, b)) continue;
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    // Compiled world-body geoms: body_pos/quat of welded bodies compose with
    // geom_pos/quat; mj_kinematics' result at qpos0 is the same for static geoms.
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    for (int a = b; a > 0; a = m->body_parentid[a]) pose = pose_of(m->body_pos + 3 * a, m->body_quat + 4 * a) * pose;
    pose = pose * pose_of(m->geom_pos + 3 * g, m->geom_quat + 4 * g);
    if (m->geom_type[g] == mjGEOM_PLANE) {
      if (std::abs(pose.linear()(2, 2) - 1.0) > 1e-9)
        throw sim::ModelError("the collision checker takes only a horizontal floor plane ('" + geom_name(m, g) + "')");
      const double z = pose.translation().z() - options.floor_lowering;
      robot->floor_height = robot->has_floor ? std::max(robot->floor_height, z) : z;
      robot->has_floor = true;
      continue;
    }
    robot->cell.push_back({geom_name(m, g), pose, {m->geom_type[g], Eigen::Vector3d(m->geom_size + 3 * g)},
                           m->geom_contype[g], m->geom_conaffinity[g]});
    make_fcl_shape(robot->cell.back().shape);  // rejects unsupported types now rather than per query
  }

  // The objects (bodies obj_*, free or fixed), for oracle knowledge.
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (!is_object_body(m, b)) continue;
    if (m->geom_contype[g] == 0 && m->geom_conaffinity[g] == 0) continue;
    RobotModel::ObjectGeom og{g, b, geom_name(m, g), {m->geom_type[g], Eigen::Vector3d(m->geom_size + 3 * g)},
                              m->geom_contype[g], m->geom_conaffinity[g]};
    make_fcl_shape(og.shape);
    robot->object_geoms.push_back(std::move(og));
  }
  robot->model_ngeom = m->ngeom;

  auto env = make_environment(*robot, ObjectKnowledge::none);
  env->finish();
  robot_ = std::move(robot);
  env_ = std::move(env);
}

CollisionWorld CollisionWorld::with_oracle_objects(const mjData* truth, const std::vector<int>& ignore_bodies) const {
  if (!truth) throw std::invalid_argument("oracle knowledge needs an mjData");
  auto env = make_environment(*robot_, ObjectKnowledge::oracle);
  for (const auto& og : robot_->object_geoms) {
    if (std::find(ignore_bodies.begin(), ignore_bodies.end(), og.body_id) != ignore_bodies.end()) continue;
    const int g = og.geom_id;
    env->add(make_fcl_shape(og.shape), pose_of_xmat(truth->geom_xpos + 3 * g, truth->geom_xmat + 9 * g),
             {CollisionKind::object, og.name, og.contype, og.conaffinity});
    ++env->known_geoms;
  }
  env->finish();
  return CollisionWorld(robot_, env);
}

CollisionWorld CollisionWorld::with_perceived_points(const std::vector<Eigen::Vector3d>& points) const {
  auto env = make_environment(*robot_, ObjectKnowledge::perceived);
  const double e = robot_->options.perceived_cube_edge;
  std::shared_ptr<fcl::CollisionGeometryd> cube = std::make_shared<fcl::Boxd>(e, e, e);
  for (std::size_t i = 0; i < points.size(); ++i) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = points[i];
    env->add(cube, pose, {CollisionKind::perceived_point, "perceived_point_" + std::to_string(i), 1, 1});
  }
  env->known_geoms = points.size();
  env->finish();
  return CollisionWorld(robot_, env);
}

CollisionWorld CollisionWorld::without_objects() const {
  auto env = make_environment(*robot_, ObjectKnowledge::none);
  env->finish();
  return CollisionWorld(robot_, env);
}

ObjectKnowledge CollisionWorld::knowledge() const { return env_->knowledge; }
std::size_t CollisionWorld::known_object_geoms() const { return env_->known_geoms; }
const CollisionOptions& CollisionWorld::options() const { return robot_->options; }
double CollisionWorld::floor_height() const { return robot_->floor_height; }

bool CollisionWorld::in_collision(const Joints& q, double jaw_opening) const {
  return sweep(*robot_, *env_, q, jaw_opening, false, nullptr);
}

std::optional<CollisionPair> CollisionWorld::first_collision(const Joints& q, double jaw_opening) const {
  std::vector<CollisionPair> found;
  if (!sweep(*robot_, *env_, q, jaw_opening, false, &found) || found.empty()) return std::nullopt;
  return found.front();
}

std::vector<CollisionPair> CollisionWorld::all_collisions(const Joints& q, double jaw_opening) const {
  std::vector<CollisionPair> found;
  sweep(*robot_, *env_, q, jaw_opening, true, &found);
  return found;
}

double CollisionWorld::clearance(const Joints& q, double jaw_opening) const {
  const RobotModel& robot = *robot_;
  std::array<Eigen::Isometry3d, kMaxRobotGeoms> pose;
  robot.geom_poses(q, jaw_opening, pose.data());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t g = 0; g < robot.geoms.size(); ++g) {
    const auto& geom = robot.geoms[g];
    if (!geom.moving) continue;
    if (robot.has_floor) best = std::min(best, std::max(0.0, lowest_z(geom.shape, pose[g]) - robot.floor_height));
    if (best <= 0) return 0;
    if (!env_->manager || env_->objects.empty()) continue;
    with_local_shape(geom.shape, [&](fcl::CollisionGeometryd& local) {
      std::shared_ptr<fcl::CollisionGeometryd> handle(std::shared_ptr<void>(), &local);
      fcl::CollisionObjectd query(handle, pose[g]);
      DistanceQuery dq{&robot, env_.get(), &query, static_cast<int>(g)};
      env_->manager->distance(&query, &dq, distance_callback);
      best = std::min(best, dq.min_distance);
    });
    if (best <= 0) return 0;
  }
  return best;
}

std::vector<RobotGeomPose> CollisionWorld::robot_geom_poses(const Joints& q, double jaw_opening) const {
  std::array<Eigen::Isometry3d, kMaxRobotGeoms> pose;
  robot_->geom_poses(q, jaw_opening, pose.data());
  std::vector<RobotGeomPose> out;
  for (std::size_t g = 0; g < robot_->geoms.size(); ++g) out.push_back({robot_->geoms[g].name, pose[g]});
  return out;
}

std::vector<std::pair<std::string, std::string>> CollisionWorld::self_collision_pairs() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [i, j] : robot_->self_pairs)
    out.emplace_back(robot_->geoms[static_cast<std::size_t>(i)].name, robot_->geoms[static_cast<std::size_t>(j)].name);
  return out;
}

}  // namespace oac::robot
