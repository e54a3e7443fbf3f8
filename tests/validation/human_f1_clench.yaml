# Static clench of a real human jaw (ArtiSynth jaw model F1: cone-beam CT of a 35-year-old male,
# ../shared/anatomy/human-f1, BSD-style licence with a citation clause) on the pre-strained
# springs alone. Checked against the individualized seed's T-Scan finding: premolars and molars
# carry the bite, the incisors next to nothing (tests/validation/human_f1_test.cpp).
name: human_f1_clench
description: F1 mandible and maxilla, 32 FDI-numbered teeth and both TMJs, static clench

parts:
  # Every closed component of the meshes is a tooth, numbered FDI from its place in the arch.
  - name: lower
    jaw: lower
    region: fdi
    mesh: "${QUERN_ANATOMY_DIR:-../../../shared/anatomy}/human-f1/jaw_t.obj"
    unit: mm
    select: {components: closed}
  - name: upper
    jaw: upper
    region: fdi
    mesh: "${QUERN_ANATOMY_DIR:-../../../shared/anatomy}/human-f1/maxilla.obj"
    unit: mm
    select: {components: closed}
  # The joints: the condyle heads (open bone patches of the mandible, facing up) and the glenoid
  # fossae with the articular eminences (open patches of the maxilla model, facing down).
  - name: lower_LJ
    jaw: lower
    region: LJ
    mesh: "${QUERN_ANATOMY_DIR:-../../../shared/anatomy}/human-f1/jaw_t.obj"
    unit: mm
    closed: false
    select: {components: open, box: {min_mm: [38, 5, 79], max_mm: [62, 40, 90]}}
  - name: lower_RJ
    jaw: lower
    region: RJ
    mesh: "${QUERN_ANATOMY_DIR:-../../../shared/anatomy}/human-f1/jaw_t.obj"
    unit: mm
    closed: false
    select: {components: open, box: {min_mm: [-62, 5, 79], max_mm: [-38, 40, 90]}}
  - name: upper_LJ
    jaw: upper
    region: LJ
    mesh: "${QUERN_ANATOMY_DIR:-../../../shared/anatomy}/human-f1/maxilla.obj"
    unit: mm
    closed: false
    select: {components: open, box: {min_mm: [36, 10, 78], max_mm: [66, 48, 96]}}
  - name: upper_RJ
    jaw: upper
    region: RJ
    mesh: "${QUERN_ANATOMY_DIR:-../../../shared/anatomy}/human-f1/maxilla.obj"
    unit: mm
    closed: false
    select: {components: open, box: {min_mm: [-66, 10, 78], max_mm: [-36, 48, 96]}}

lower_jaw:                  # the F1 model's own figures (its README): 0.2 kg, COM, inertia
  mass_from: given
  mass_kg: 0.2
  centre_of_mass_mm: [0, -9.5, 36.1]
  inertia_kg_mm2: [182.2, 92.19, 125.2, 1.122, -10.7, -1.345]

regions:
  # The scan holds no cartilage or disc: a layer on each joint surface fills the joint space at
  # the start pose (seat), half on each side.
  LJ: {seat: true}
  RJ: {seat: true}

initial_penetration: {action: separate}   # the F1 teeth overlap by up to ~1.2 mm as scanned

contact:
  mode: two_way
  stiffness_N_per_m: 60000
  friction: {mu: 0.1}
  pairs:
    - {name: teeth, upper: ["T*"], lower: ["T*"]}
    - LJ
    - RJ

report_regions:             # label patterns (quoted: '?' is special in YAML flow lists)
  teeth: ["T*"]             # the whole bite
  LDA: ["T2?", "T3?"]           # left dental arch (upper and lower left teeth)
  RDA: ["T1?", "T4?"]
  incisors: ["T?1", "T?2"]
  canines: ["T?3"]
  premolars: ["T?4", "T?5"]
  molars: ["T?6", "T?7", "T?8"]

nodes:
  NC: {point_mm: [0, -9.5, 36.1]}       # the mandible's centre of mass
  NL: {point_mm: [51.78, 31.45, 79.64]} # TMJ reference points of the F1 model
  NR: {point_mm: [-51.78, 31.45, 79.64]}

clench:
  axis: [0, 0, 1]           # superior
  springs:                  # 3 x 100 N: a moderate clench
    - {node: NC, stiffness_N_per_m: 10000, prestrain_mm: 10}
    - {node: NL, stiffness_N_per_m: 10000, prestrain_mm: 10}
    - {node: NR, stiffness_N_per_m: 10000, prestrain_mm: 10}

time:
  duration_s: 0.2
  dt_s: 2.0e-5
  output_interval_s: 2.0e-3
  mass_damping_per_s: 2000

phases:
  - {name: clench, end_t_dimless: 1.0}

output: {vtk_frames: 20}
