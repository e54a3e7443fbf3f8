# The unilateral molar bite (scenarios/human_generated_molar_bite.yaml) on the parametric human
# jaw scaled to the subjects of the human FE seed's Table 5 (fe-kinetics-of-chewing-cycles:
# mandible length, width across the condyles' outer borders, height), the muscle lines scaled
# with each jaw: one table (sweep.csv) of every subject's bite and joint forces. Case 0 is the
# seed's original model (87 x 117 x 71 mm). The seed: the subjects' results were "almost
# identical"; tests/scenarios/human_generated_bite_test.cpp holds what this study gives.
name: human_subjects_molar_bite
case: ../scenarios/human_generated_molar_bite.yaml
mode: zip
parameters:
  subject: [0, 1, 2, 3, 4]
  length_mm: [87, 60, 86, 62, 77]
  width_mm: [117, 106, 122, 113, 109]
  height_mm: [71, 69, 83, 96, 93]
changes:
  geometry:
    generator: human_jaw
    recipe: ../assets/human/human_jaw.yaml
    recipe_overrides: {length_mm: "${length_mm}", width_mm: "${width_mm}", height_mm: "${height_mm}"}
  output: {vtk_frames: 0}
