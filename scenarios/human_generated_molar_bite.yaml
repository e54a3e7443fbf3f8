# The unilateral molar bite of human_f1_molar_bite.yaml on the parametric human jaw
# (assets/human/human_jaw.yaml: the human FE seed's original model, 87 x 117 x 71 mm, placed like
# F1): the same almond between 16 and 46 and the same muscle forces (Table 4's final forces, on
# F1's muscle lines, which fit the template because it sits in F1's frame). The seed found its
# Table 5 subjects "almost identical" to its original: studies/human_subjects_molar_bite.yaml
# scales this jaw, muscles with it. Tests: tests/scenarios/human_generated_bite_test.cpp.
base: human_f1_molar_bite.yaml
name: human_generated_molar_bite
description: Parametric human jaw, unilateral bite on a 2 mm almond between 16 and 46, muscle forces of the seed's Table 4

parts: []                     # F1's meshes give way to the generated jaw
geometry:
  generator: human_jaw
  recipe: ../assets/human/human_jaw.yaml

muscles:
  follow_geometry_scaling: true   # identity here; the Table 5 subjects scale the muscles too
