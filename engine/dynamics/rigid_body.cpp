#include "engine/dynamics/rigid_body.h"

#include <btBulletDynamicsCommon.h>

namespace quern {

namespace {

btVector3 toBt(const Vec3& v) {
  return btVector3(v.x(), v.y(), v.z());
}
Vec3 fromBt(const btVector3& v) {
  return Vec3(v.x(), v.y(), v.z());
}

}  // namespace

struct RigidBody::Impl {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  btEmptyShape shape;
  std::unique_ptr<btDefaultMotionState> motion_state;
  std::unique_ptr<btRigidBody> body;
  btVector3 force{0, 0, 0};
  btVector3 torque{0, 0, 0};

  static void preTick(btDynamicsWorld* world, btScalar) {
    auto* self = static_cast<Impl*>(world->getWorldUserInfo());
    self->body->clearForces();
    self->body->applyCentralForce(self->force);
    self->body->applyTorque(self->torque);
  }
};

RigidBody::RigidBody(const RigidBodySettings& s) : impl_(std::make_unique<Impl>()) {
  impl_->world.setGravity(btVector3(0, 0, 0));
  btTransform start;
  start.setIdentity();
  const Quat q(s.X_WL0.linear());
  start.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
  start.setOrigin(toBt(s.X_WL0.translation()));
  impl_->motion_state = std::make_unique<btDefaultMotionState>(start);
  btRigidBody::btRigidBodyConstructionInfo info(s.mass_kg, impl_->motion_state.get(), &impl_->shape,
                                                toBt(s.principal_inertia_kg_m2));
  info.m_linearDamping = 0;
  info.m_angularDamping = 0;
  info.m_linearSleepingThreshold = 0;
  info.m_angularSleepingThreshold = 0;
  impl_->body = std::make_unique<btRigidBody>(info);
  impl_->body->setActivationState(DISABLE_DEACTIVATION);
  impl_->body->setGravity(btVector3(0, 0, 0));
  impl_->world.addRigidBody(impl_->body.get(), /*group=*/0, /*mask=*/0);
  impl_->world.setInternalTickCallback(&Impl::preTick, impl_.get(), /*isPreTick=*/true);
}

RigidBody::~RigidBody() {
  impl_->world.removeRigidBody(impl_->body.get());
}

Iso3 RigidBody::pose() const {
  // getWorldTransform is the centre-of-mass frame; the motion state is interpolated and lags.
  const btTransform& t = impl_->body->getWorldTransform();
  const btQuaternion q = t.getRotation();
  Iso3 X = Iso3::Identity();
  X.linear() = Quat(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  X.translation() = fromBt(t.getOrigin());
  return X;
}

Vec3 RigidBody::linearVelocity() const {
  return fromBt(impl_->body->getLinearVelocity());
}
Vec3 RigidBody::angularVelocity() const {
  return fromBt(impl_->body->getAngularVelocity());
}

void RigidBody::setVelocity(const Vec3& v_W, const Vec3& w_W) {
  impl_->body->setLinearVelocity(toBt(v_W));
  impl_->body->setAngularVelocity(toBt(w_W));
}

void RigidBody::setState(const Iso3& X_WB, const Vec3& v_W, const Vec3& w_W) {
  const Quat q(X_WB.linear());
  btTransform t;
  t.setRotation(btQuaternion(q.x(), q.y(), q.z(), q.w()));
  t.setOrigin(toBt(X_WB.translation()));
  impl_->body->setWorldTransform(t);
  impl_->body->setCenterOfMassTransform(t);
  impl_->body->updateInertiaTensor();
  setVelocity(v_W, w_W);
}

Mat3 RigidBody::inertiaWorld() const {
  const btMatrix3x3 inv = impl_->body->getInvInertiaTensorWorld();
  Mat3 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = inv[i][j];
  return m.inverse();
}

double RigidBody::mass() const {
  return 1.0 / impl_->body->getInvMass();
}

void RigidBody::step(double dt_s, const Vec3& force_W, const Vec3& torque_W) {
  impl_->force = toBt(force_W);
  impl_->torque = toBt(torque_W);
  impl_->world.stepSimulation(dt_s, 0);
}

}  // namespace quern
