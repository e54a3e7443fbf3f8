// The compiled model: everything a run needs that does not change during the run (MuJoCo's
// mjModel). Built from a scenario by io/model_builder, or directly by tests. The changing state
// lives in Simulation.
//
// Frames: W is the world, fixed to the upper jaw, with the scenario's axes (the seed's x
// antero-posterior, y vertical = clench direction, z lateral, +z the right). L is the lower jaw's
// body frame: its centre of mass and principal axes (what Bullet needs). Upper surfaces are held
// in W, lower surfaces in L.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/model/bolus_model.h"
#include "engine/model/clench_spring.h"
#include "engine/model/contact_pair.h"
#include "engine/model/integrator_settings.h"
#include "engine/model/mobile_tooth_model.h"
#include "engine/model/motion_model.h"
#include "engine/model/named_node.h"
#include "engine/model/phase.h"
#include "engine/model/point_load.h"
#include "engine/model/region_model.h"
#include "engine/model/rigid_body_settings.h"
#include "engine/model/surface_model.h"

namespace quern {

// The muscles (dynamics/musculature.h), declared only: the model folder precedes dynamics.
struct Musculature;

struct Model {
  std::string name;
  RigidBodySettings lower_body;
  Iso3 X_LW0 = Iso3::Identity();  // inverse of lower_body.X_WL0
  std::vector<SurfaceModel> surfaces;
  std::vector<ContactPairModel> pairs;  // which surfaces touch which
  std::vector<std::string> labels;      // part labels; atoms are labels on a jaw
  std::vector<RegionModel> regions;     // what is reported
  std::vector<ClenchSpring> springs;
  std::vector<PointLoad> loads;
  std::vector<NamedNode> nodes;  // auxiliary nodes on the lower jaw (NC, NR, NL, ...)
  std::shared_ptr<const Musculature> musculature;  // none: a run without muscles
  std::vector<BolusModel> boluses;
  std::vector<MobileToothModel> mobile_teeth;  // lower teeth on their PDL (none: all rigid)
  IntegratorSettings integrator;
  std::vector<Phase> phases;
  Vec3 vertical_W = Vec3::UnitY();  // the direction of the "vertical" shares (clench axis)
  MotionModel motion;               // the jaw driven by a motion (mode kNone: by forces)

  double initialClenchForce_N() const {
    Vec3 f = Vec3::Zero();
    for (const ClenchSpring& s : springs) f += s.initialForce_N() * s.axis_W;
    return f.norm();
  }
  const NamedNode* findNode(const std::string& node_name) const {
    for (const NamedNode& n : nodes)
      if (n.name == node_name) return &n;
    return nullptr;
  }
};

}  // namespace quern
