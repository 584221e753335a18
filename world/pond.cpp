#include "pond.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "units.h"

namespace swima::world {
namespace {

enum FixtureKind : uintptr_t { kWall = 1, kObstacle = 2, kSwimmer = 3 };

struct Swimmer {
  b2Body* body = nullptr;
  double thrust_n[2] = {0, 0};
  bool held = false;
  DisturbanceState disturbance;
  util::Rng rng;
  uint32_t wall_contacts = 0;
  uint32_t obstacle_contacts = 0;
};

b2Vec2 ToB2(const geom::Vec2& v) {
  return b2Vec2(static_cast<float>(units::ToBox2dLength(v.x)),
                static_cast<float>(units::ToBox2dLength(v.y)));
}

}  // namespace

struct Pond::Impl : public b2ContactListener {
  b2World world{b2Vec2(0.0f, 0.0f)};  // top view: no gravity
  std::vector<Swimmer> swimmers;

  void BeginContact(b2Contact* contact) override {
    Count(contact->GetFixtureA(), contact->GetFixtureB());
    Count(contact->GetFixtureB(), contact->GetFixtureA());
  }
  void Count(b2Fixture* self, b2Fixture* other) {
    if (self->GetUserData().pointer != kSwimmer) return;
    const uintptr_t index = self->GetBody()->GetUserData().pointer;
    if (index >= swimmers.size()) return;
    if (other->GetUserData().pointer == kWall) ++swimmers[index].wall_contacts;
    if (other->GetUserData().pointer == kObstacle) ++swimmers[index].obstacle_contacts;
  }

  void AddLoop(const geom::Polygon& poly, FixtureKind kind) {
    b2BodyDef bd;
    bd.type = b2_staticBody;
    b2Body* body = world.CreateBody(&bd);
    for (size_t i = 0; i < poly.size(); ++i) {
      b2EdgeShape edge;
      edge.SetTwoSided(ToB2(poly[i]), ToB2(poly[(i + 1) % poly.size()]));
      b2FixtureDef fd;
      fd.shape = &edge;
      fd.friction = 0.2f;  // wet carbon fibre on a wall (assumed)
      fd.userData.pointer = kind;
      body->CreateFixture(&fd);
    }
  }
};

Pond::Pond(const PondDef& def) : def_(def), impl_(std::make_unique<Impl>()) {
  if (def.boundary.size() < 3) throw std::invalid_argument("pond boundary needs >= 3 vertices");
  impl_->world.SetAllowSleeping(false);
  impl_->world.SetContactListener(impl_.get());
  impl_->AddLoop(def.boundary, kWall);
  for (const auto& ob : def.obstacles) {
    if (ob.size() < 3) throw std::invalid_argument("obstacle needs >= 3 vertices");
    impl_->AddLoop(ob, kObstacle);
  }
}

Pond::~Pond() {
  impl_->world.SetContactListener(nullptr);
}

BodyId Pond::AddSwimmer(double x_m, double y_m, double psi_rad) {
  const HullParams& h = def_.hull;
  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.position = ToB2({x_m, y_m});
  bd.angle = static_cast<float>(psi_rad);
  bd.userData.pointer = impl_->swimmers.size();
  b2Body* body = impl_->world.CreateBody(&bd);

  b2PolygonShape hull;
  hull.SetAsBox(static_cast<float>(units::ToBox2dLength(h.length_m / 2)),
                static_cast<float>(units::ToBox2dLength(h.width_m / 2)));
  b2FixtureDef fd;
  fd.shape = &hull;
  fd.density = 1.0f;  // replaced by the mass data below
  fd.friction = 0.2f;
  fd.restitution = 0.1f;  // soft, wet contact (assumed)
  fd.userData.pointer = kSwimmer;
  body->CreateFixture(&fd);

  // mass and inertia of a 40 mm x 16 mm plate of 900 mg (added mass of the water neglected)
  b2MassData md;
  md.mass = static_cast<float>(units::ToBox2dMass(h.mass_kg));
  md.center = b2Vec2(0.0f, 0.0f);
  md.I = static_cast<float>(
      units::ToBox2dInertia(h.mass_kg * (h.length_m * h.length_m + h.width_m * h.width_m) / 12.0));
  body->SetMassData(&md);

  Swimmer s;
  s.body = body;
  s.rng.Seed(util::StreamSeed(def_.seed, impl_->swimmers.size(), 2));
  impl_->swimmers.push_back(s);
  return BodyId{static_cast<uint32_t>(impl_->swimmers.size() - 1)};
}

size_t Pond::SwimmerCount() const {
  return impl_->swimmers.size();
}

void Pond::SetThrust(BodyId id, double t1, double t2) {
  auto& s = impl_->swimmers.at(id.index);
  s.thrust_n[0] = t1;
  s.thrust_n[1] = t2;
}

void Pond::SetHeld(BodyId id, bool held) {
  auto& s = impl_->swimmers.at(id.index);
  s.held = held;
  if (held) {
    s.body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    s.body->SetAngularVelocity(0.0f);
  }
}

void Pond::Turn(BodyId id, double psi_rad) {
  b2Body* b = impl_->swimmers.at(id.index).body;
  b->SetTransform(b->GetPosition(), static_cast<float>(psi_rad));
  b->SetAngularVelocity(0.0f);
}

void Pond::Step(double dt_s) {
  const HullParams& h = def_.hull;
  const HydroParams& w = def_.hydro;
  for (auto& s : impl_->swimmers) {
    b2Body* b = s.body;
    if (s.held) {
      b->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
      b->SetAngularVelocity(0.0f);
      continue;
    }
    const double psi = b->GetAngle();
    const double c = std::cos(psi), sn = std::sin(psi);
    const b2Vec2 v = b->GetLinearVelocity();
    const double vx = units::FromBox2dLength(v.x) - w.current_x_m_s;
    const double vy = units::FromBox2dLength(v.y) - w.current_y_m_s;
    const BodyVelocity bv{c * vx + sn * vy, -sn * vx + c * vy, b->GetAngularVelocity()};
    const BodyWrench drag = HydroDrag(h, w, bv);
    const BodyWrench thrust = TailThrust(h, s.thrust_n[0], s.thrust_n[1]);
    const double surge = drag.surge_n + thrust.surge_n;
    const double sway = drag.sway_n + thrust.sway_n;
    const double yaw = drag.yaw_nm + thrust.yaw_nm + StepDisturbance(w, s.disturbance, dt_s, s.rng);
    const double fx = c * surge - sn * sway, fy = sn * surge + c * sway;
    b->ApplyForceToCenter(b2Vec2(static_cast<float>(units::ToBox2dForce(fx)),
                                 static_cast<float>(units::ToBox2dForce(fy))),
                          true);
    b->ApplyTorque(static_cast<float>(units::ToBox2dTorque(yaw)), true);
  }
  impl_->world.Step(static_cast<float>(dt_s), 8, 3);
}

BodyState Pond::State(BodyId id) const {
  const b2Body* b = impl_->swimmers.at(id.index).body;
  const b2Vec2 p = b->GetPosition();
  const b2Vec2 v = b->GetLinearVelocity();
  const double psi = b->GetAngle();
  const double vx = units::FromBox2dLength(v.x), vy = units::FromBox2dLength(v.y);
  return {units::FromBox2dLength(p.x),
          units::FromBox2dLength(p.y),
          psi,
          vx,
          vy,
          b->GetAngularVelocity(),
          std::cos(psi) * vx + std::sin(psi) * vy};
}

uint32_t Pond::WallContacts(BodyId id) const {
  return impl_->swimmers.at(id.index).wall_contacts;
}
uint32_t Pond::ObstacleContacts(BodyId id) const {
  return impl_->swimmers.at(id.index).obstacle_contacts;
}

}  // namespace swima::world
