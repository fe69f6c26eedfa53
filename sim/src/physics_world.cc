#include "trackgym/sim/physics_world.h"

#include <spdlog/spdlog.h>

#include <Eigen/Geometry>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "trackgym/sim/rotor_allocation.h"

namespace trackgym::sim {

namespace {

constexpr double kGravity = 9.81;

// Geom kinds, stored as geom data.
int kGroundTag = static_cast<int>(Contact::kGround);
int kObstacleTag = static_cast<int>(Contact::kObstacle);
int kTargetTag = static_cast<int>(Contact::kTarget);

std::string Format(const char* fmt, va_list ap) {
  char buffer[1024];
  std::vsnprintf(buffer, sizeof(buffer), fmt, ap);
  return buffer;
}

void OdeError(int num, const char* fmt, va_list ap) {
  spdlog::critical("ODE error {}: {}", num, Format(fmt, ap));
  std::abort();
}
void OdeDebug(int num, const char* fmt, va_list ap) {
  spdlog::critical("ODE internal error {}: {}", num, Format(fmt, ap));
  std::abort();
}
void OdeMessage(int num, const char* fmt, va_list ap) {
  spdlog::warn("ODE message {}: {}", num, Format(fmt, ap));
}

struct ContactQuery {
  Contact found = Contact::kNone;
};

void NearCallback(void* data, dGeomID a, dGeomID b) {
  auto* query = static_cast<ContactQuery*>(data);
  dContactGeom contact;
  if (dCollide(a, b, 1, &contact, sizeof(contact)) == 0) return;
  const dGeomID other = dGeomGetBody(a) ? b : a;
  const auto kind = static_cast<Contact>(*static_cast<int*>(dGeomGetData(other)));
  if (kind == Contact::kTarget || query->found == Contact::kNone ||
      (kind == Contact::kObstacle && query->found == Contact::kGround)) {
    query->found = kind;
  }
}

}  // namespace

void InstallOdeMessageHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetErrorHandler(OdeError);
    dSetDebugHandler(OdeDebug);
    dSetMessageHandler(OdeMessage);
  });
}

PhysicsWorld::PhysicsWorld(const PhysicsConfig& physics, const QuadrotorConfig& vehicle,
                           double target_size)
    : physics_(physics), vehicle_(vehicle), allocation_(RotorAllocation(vehicle)) {
  InstallOdeMessageHandlers();
  dAllocateODEDataForThread(dAllocateMaskAll);
  world_ = dWorldCreate();
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_), threading_);
  dWorldSetGravity(world_, 0, 0, -kGravity);
  space_ = dHashSpaceCreate(nullptr);

  agent_body_ = dBodyCreate(world_);
  dMass mass;
  dMassSetZero(&mass);
  mass.mass = vehicle.mass;
  mass.I[0] = vehicle.inertia_xx;   // I is 3×4 row-major in ODE
  mass.I[5] = vehicle.inertia_yy;
  mass.I[10] = vehicle.inertia_zz;
  dBodySetMass(agent_body_, &mass);
  dBodySetGyroscopicMode(agent_body_, 1);
  agent_geom_ = dCreateSphere(nullptr, vehicle.collision_radius);  // not in space_: tested against it
  dGeomSetBody(agent_geom_, agent_body_);

  ground_ = dCreatePlane(space_, 0, 0, 1, 0);
  dGeomSetData(ground_, &kGroundTag);
  target_geom_ = dCreateBox(space_, target_size, target_size, target_size * 0.3);
  dGeomSetData(target_geom_, &kTargetTag);
}

PhysicsWorld::~PhysicsWorld() {
  dGeomDestroy(agent_geom_);
  dSpaceDestroy(space_);  // destroys the geoms in it
  dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
  dThreadingFreeImplementation(threading_);
  dWorldDestroy(world_);
}

void PhysicsWorld::ClearObstacles() {
  for (dGeomID g : obstacles_) dGeomDestroy(g);
  obstacles_.clear();
}

void PhysicsWorld::SetScene(const Scene& scene) {
  ClearObstacles();
  for (const Obstacle& o : scene.obstacles) {
    dGeomID g = nullptr;
    switch (o.shape) {
      case ShapeKind::kBox: g = dCreateBox(space_, o.size.x(), o.size.y(), o.size.z()); break;
      case ShapeKind::kCylinder: g = dCreateCylinder(space_, o.size.x(), o.size.z()); break;
      case ShapeKind::kSphere: g = dCreateSphere(space_, o.size.x()); break;
    }
    dGeomSetPosition(g, o.center.x(), o.center.y(), o.center.z());
    dMatrix3 r;
    dRFromAxisAndAngle(r, 0, 0, 1, o.yaw);
    dGeomSetRotation(g, r);
    dGeomSetData(g, &kObstacleTag);
    obstacles_.push_back(g);
  }
}

void PhysicsWorld::ResetAgent(const Eigen::Vector3d& position, double yaw) {
  dBodySetPosition(agent_body_, position.x(), position.y(), position.z());
  const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  const dQuaternion dq = {q.w(), q.x(), q.y(), q.z()};
  dBodySetQuaternion(agent_body_, dq);
  dBodySetLinearVel(agent_body_, 0, 0, 0);
  dBodySetAngularVel(agent_body_, 0, 0, 0);
  rotor_thrusts_.setConstant(vehicle_.mass * kGravity / 4);
}

void PhysicsWorld::SetTargetPose(const Eigen::Vector3d& position, double yaw) {
  dGeomSetPosition(target_geom_, position.x(), position.y(), position.z());
  dMatrix3 r;
  dRFromAxisAndAngle(r, 0, 0, 1, yaw);
  dGeomSetRotation(target_geom_, r);
}

void PhysicsWorld::Step(const Eigen::Vector4d& rotor_commands) {
  const double dt = physics_.dt;
  // First-order motor lag (exact discretisation), then the thrust limits.
  const double alpha = 1.0 - std::exp(-dt / vehicle_.motor_time_constant);
  rotor_thrusts_ += alpha * (rotor_commands - rotor_thrusts_);
  rotor_thrusts_ = rotor_thrusts_.cwiseMax(0.0).cwiseMin(vehicle_.max_rotor_thrust);

  const Eigen::Vector4d wrench = allocation_ * rotor_thrusts_;  // T, τx, τy, τz (body)
  dBodyAddRelForce(agent_body_, 0, 0, wrench[0]);
  dBodyAddRelTorque(agent_body_, wrench[1], wrench[2], wrench[3]);
  const dReal* v = dBodyGetLinearVel(agent_body_);
  dBodyAddForce(agent_body_, -vehicle_.linear_drag * v[0], -vehicle_.linear_drag * v[1],
                -vehicle_.linear_drag * v[2]);
  const dReal* w = dBodyGetAngularVel(agent_body_);
  dBodyAddTorque(agent_body_, -vehicle_.angular_drag * w[0], -vehicle_.angular_drag * w[1],
                 -vehicle_.angular_drag * w[2]);
  dWorldStep(world_, dt);
}

RigidBodyState PhysicsWorld::agent_state() const {
  RigidBodyState s;
  const dReal* p = dBodyGetPosition(agent_body_);
  const dReal* v = dBodyGetLinearVel(agent_body_);
  const dReal* q = dBodyGetQuaternion(agent_body_);
  const dReal* w = dBodyGetAngularVel(agent_body_);  // world frame in ODE
  s.position = Eigen::Vector3d(p[0], p[1], p[2]);
  s.velocity = Eigen::Vector3d(v[0], v[1], v[2]);
  s.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  s.angular_velocity = s.orientation.conjugate() * Eigen::Vector3d(w[0], w[1], w[2]);
  return s;
}

Contact PhysicsWorld::AgentContact() const {
  ContactQuery query;
  dSpaceCollide2(agent_geom_, reinterpret_cast<dGeomID>(space_), &query, NearCallback);
  return query.found;
}

}  // namespace trackgym::sim
