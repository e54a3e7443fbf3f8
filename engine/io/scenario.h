// A scenario: the study a user writes in YAML (scenarios/*.yaml), read into settings with every
// default resolved. io/model_builder compiles it into a Model. A setting that fills a runtime
// setting takes its default from it (the spring's from ClenchSpringSettings, the time's and the
// skin's from IntegratorSettings, a crown's from CrownSettings, the contact law is ContactLaw):
// each default is written once, beside the code that uses it.
//
// A scenario may name a `base:` scenario and change only what differs: its keys override the
// base's (a list replaces the base's list), and its `edits:` (geometric changes such as moving a
// region) are applied after the base's. Paths are relative to the file that names them, and
// `${VAR:-default}` expands from the environment.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/jaw.h"
#include "engine/core/types.h"
#include "engine/geometry/crown.h"
#include "engine/io/bite_plate_settings.h"
#include "engine/io/motion_settings.h"
#include "engine/io/muscle_settings.h"
#include "engine/model/clench_spring.h"
#include "engine/model/contact_law.h"
#include "engine/model/integrator_settings.h"
#include "engine/model/load_law.h"
#include "engine/model/pdl_settings.h"

namespace quern::io {

// Which triangles of a mesh file a part takes. Every criterion given must hold.
struct SelectSettings {
  enum class Components { kAll, kClosed, kOpen };
  Components components = Components::kAll;  // connected components by closedness
  std::vector<int> component_indices;        // or by index (order of first appearance in the file)
  std::optional<Vec3> box_min, box_max;      // triangle centroid inside the box (world, m)
  std::vector<std::pair<Vec3, Vec3>> half_spaces;  // (point, normal): centroid on the normal's side
  std::vector<int> vertices;  // triangles whose corners are all listed (indices as loaded, welded)
  std::vector<std::string> groups;  // triangles of the file's named groups (glob patterns)
  bool any() const {
    return components != Components::kAll || !component_indices.empty() || box_min ||
           !half_spaces.empty() || !vertices.empty() || !groups.empty();
  }
};

// FDI numbering of the teeth of a jaw from their place in the arch
// (engine/geometry/tooth_numbering.h).
struct FdiSettings {
  Vec3 left_W = Vec3::UnitX();       // toward the subject's left
  Vec3 anterior_W = -Vec3::UnitY();  // toward the incisors
};

struct PartSettings {
  std::string name;
  Jaw jaw = Jaw::kLower;
  std::string
      region;  // the part's label, or "fdi": one part per selected component, labelled T11 ... T48
  std::string mesh_path;  // resolved
  double unit_m = 1e-3;   // length of one file unit
  // A part outside the sizes of jaws and teeth (1 mm to 1 m across) is refused as a likely
  // wrong unit unless this says the size is meant.
  bool allow_unusual_size = false;
  bool closed = true;  // require a closed solid
  SelectSettings select;
  bool flip = false;          // side: back (the open patch's other side faces the antagonist)
  double max_depth_m = 2e-3;  // one-sided layer depth for open patches
  FdiSettings fdi;
  std::string file;  // where it was written, for messages
  int line = -1;
};

// Where a setting was written (a derived scenario may take it from its base), for messages.
struct WrittenAt {
  std::string file;
  int line = -1;
};

struct GeneratorSettings {
  std::string name;         // registered generator, e.g. "goat_jaw"
  std::string recipe_path;  // resolved
  YAML::Node overrides;     // recipe keys given inline in the scenario
  std::string overrides_file;
  WrittenAt at;  // the `generator` key
};

struct MassSettings {
  bool from_meshes = true;
  double density_kg_per_m3 = 1900.0;
  double mass_kg = 0;
  Vec3 p_com_W = Vec3::Zero();
  Mat3 inertia_kg_m2 = Mat3::Zero();  // about the centre of mass, world axes
};

struct RegionSettings {
  std::string name;
  double offset_upper_m = 0;
  double offset_lower_m = 0;
  // Seat: the offsets fill the joint space at the start pose (after any opening), so that the
  // surfaces just touch; the layer is split between the jaws by seat_upper_fraction. For scans
  // whose cartilage and disc were not segmented.
  bool seat = false;
  double seat_upper_fraction = 0.5;
  WrittenAt written{};
};

enum class ContactMode { kTwoWay, kLowerNodes, kUpperNodes };

// A time given in seconds or as a fraction of the duration (t_dimless), resolved at build so that
// a derived scenario that changes the duration keeps its phases in proportion.
struct TimeValue {
  double value = 0;
  bool dimless = false;
  double seconds(double duration_s) const { return dimless ? value * duration_s : value; }
};

struct LawSettings {
  LoadLaw::Kind kind = LoadLaw::Kind::kZero;
  TimeValue start, t0, t1;
  double value_N = 0, from_N = 0, to_N = 0;
  double amplitude_N = 0, frequency_Hz = 0, phase_rad = 0, offset_N = 0;
  std::vector<double> table_t;
  bool table_dimless = false;
  std::vector<double> table_F_N;
  WrittenAt at;  // a ramp's, for t1 < t0 found once the duration is known
  LoadLaw resolve(double duration_s) const;
};

// One excitation (the `excitation` key): a law (load_law.h, values in [0, 1]) for the muscles an
// expression names (muscle_groups.h), or every column of a table file.
struct ExcitationSettings {
  std::string target;      // a muscle, group or expression
  LawSettings law;         // unless a table
  std::string table_path;  // resolved; its columns name the targets
  int line = -1;
};

struct PairSettings {
  std::string name;
  std::vector<std::string> upper, lower;  // label patterns (glob: T1?, T*) of each side
  ContactLaw law;  // resolved from the scenario's contact defaults and overrides
  ContactMode mode = ContactMode::kTwoWay;
  YAML::Node overrides;  // the pair's own keys, applied over the defaults
  WrittenAt written{};
  bool shares_parts = false;  // a bolus pair: its lower tooth serves the teeth's pair as well
};

struct ReportRegionSettings {
  std::string name;
  std::vector<std::string> labels;  // glob patterns over the part labels
  WrittenAt written{};
};

// Teeth that overlap at the start (real scans often do): what a run does about it.
struct InitialPenetrationSettings {
  enum class Action { kReport, kOpen, kSeparate, kError };
  static constexpr const char* kActionNames[] = {"report", "open", "separate",
                                                 "error"};  // as the scenario writes them
  Action action = Action::kReport;
  double open_m = 0;  // kOpen: opening along the clench axis
  // How close to touching kSeparate stops; an overlap no deeper than this counts as touching
  // (surfaces seated or offset to meet exactly overlap by rounding, a fraction of a micrometre).
  double tolerance_m = 1e-6;
  WrittenAt written{};
};

struct NodeSettings {
  std::string name;
  std::string landmark;     // either a landmark name ...
  std::optional<Vec3> p_W;  // ... or a point
  WrittenAt written{};
};

struct SpringSettings {
  std::string node;
  double stiffness_N_per_m = ClenchSpringSettings{}.stiffness_N_per_m;
  double prestrain_m = ClenchSpringSettings{}.prestrain_m;
  WrittenAt at;  // its `node` key
};

struct LoadSettings {
  std::string node;
  std::array<LawSettings, 3> force;
  WrittenAt at;  // its `node` key
};

// A change to the geometry of a base case: move or rotate a region (or a tooth), remove parts
// (missing teeth), add a part from a mesh, or put a generated crown on a tooth's footprint.
struct EditSettings {
  enum class Kind { kMove, kRemove, kAddPart, kCrown };
  Kind kind = Kind::kMove;
  Jaw jaw = Jaw::kLower;
  std::string region;  // label (a glob pattern for remove); the tooth for a crown
  Vec3 translation_m = Vec3::Zero();
  Vec3 rotation_axis = Vec3::UnitZ();
  double rotation_rad = 0;
  Vec3 rotation_centre_m = Vec3::Zero();
  std::optional<PartSettings> part;  // kAddPart
  double crown_height_offset_m = 0;  // kCrown: crown rim above the original tooth's top ...
  bool crown_from_touch =
      false;  // ... or above the height at which the crown touches the antagonist
  bool crown_mirror =
      false;  // the contralateral tooth mirrored (CAD practice) instead of the generic shape
  double crown_fossa_depth_m = CrownSettings{}.fossa_depth_m;
  double crown_inset_m = CrownSettings{}.inset_m;
  bool implant = false;  // kCrown: a crown on an implant, rigidly fixed to the bone
  std::string file;      // where it was written, for messages
  int line = -1;
};

// Lower teeth on their periodontal ligament (dynamics/mobile_tooth.h); none by default.
struct TeethSettings {
  std::vector<int> mobile;  // FDI numbers (31-38, 41-48)
  bool all_mobile = false;  // every natural lower tooth present
  PdlSettings pdl;          // material and thickness; each tooth's root by its type (tooth_roots.h)
  WrittenAt at;             // teeth.mobile (where the listed teeth were written)
  bool any() const { return all_mobile || !mobile.empty(); }
};

struct TimeSettings {
  double duration_s = IntegratorSettings{}.duration_s;
  IntegratorKind integrator = IntegratorSettings{}.kind;  // io/read_integrator.h
  ImplicitSettings implicit;
  QuasiStaticSettings quasi_static;
  NewtonSettings newton;
  std::optional<double> dt_s;  // explicit; empty: automatic (a fraction of the critical step)
  double dt_safety = 0.5;      // automatic dt = safety x critical
  double output_interval_s = IntegratorSettings{}.output_interval_s;
  double mass_damping_per_s = IntegratorSettings{}.mass_damping_per_s;
  Vec3 gravity_W = IntegratorSettings{}.gravity_W;
  WrittenAt duration_at, dt_at, output_interval_at;
};

struct PhaseSettings {
  std::string name;
  TimeValue end;
  WrittenAt at;
};

struct OutputSettings {
  int vtk_frames = 40;  // VTK frames over the run (0: none)
  WrittenAt vtk_frames_at;
};

struct Scenario {
  std::string file;  // the scenario file (absolute)
  std::string name;
  std::string description;
  std::vector<std::string> bases;  // the chain of base files, nearest first
  std::optional<GeneratorSettings> generator;
  std::vector<PartSettings> parts;
  MassSettings mass;
  std::vector<RegionSettings> regions;  // offsets
  ContactLaw default_law;
  ContactMode default_mode = ContactMode::kTwoWay;
  double skin_m = IntegratorSettings{}.skin_m;
  std::vector<PairSettings> pairs;
  std::vector<ReportRegionSettings> report_regions;
  InitialPenetrationSettings initial_penetration;
  Vec3 clench_axis_W = Vec3::UnitY();
  std::vector<NodeSettings> nodes;
  std::vector<SpringSettings> springs;
  std::vector<LoadSettings> loads;
  std::vector<EditSettings> edits;
  TimeSettings time;
  std::vector<PhaseSettings> phases;
  OutputSettings output;
  MusclesSettings muscles;
  std::vector<MuscleGroupSettings> groups;
  std::vector<ExcitationSettings> excitations;  // in order: a later one overrides an earlier
  BolusSettings bolus;
  BitePlateSettings bite_plate;          // an orthodontic bite plate (bite_plate_settings.h)
  TeethSettings teeth;                   // mobile teeth
  std::optional<MotionSettings> motion;  // the jaw driven by a motion instead of forces
};

// Reads a scenario file (following its base chain). Throws InputError naming file, key and line.
Scenario loadScenario(const std::string& path);

// Applies scenario keys (a map as a derived scenario file would hold, without `base`) onto s, as
// if they were the next file in its chain: `file` names them in errors, paths are relative to dir.
void applyScenarioKeys(Scenario& s, const YAML::Node& keys, const std::string& file,
                       const std::string& dir);

// "${VAR:-default}" and "${VAR}" expanded from the environment; relative paths joined to dir.
std::string resolvePath(const std::string& text, const std::string& relative_to_dir);

}  // namespace quern::io
