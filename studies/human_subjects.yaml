# The parametric human jaw scaled to the subjects of the human FE seed's Table 5
# (fe-kinetics-of-chewing-cycles: mandible length, width across the condyles' outer borders,
# height), each run through the human grinding scenario: one table (sweep.csv) of every subject's
# joint and bite forces at the end of the clench and of the excursion. Case 0 is the seed's
# original model (87 x 117 x 71 mm).
name: human_subjects
case: ../scenarios/human_grinding.yaml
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
