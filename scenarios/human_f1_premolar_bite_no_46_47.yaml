# fe-kinetics-of-chewing-cycles.txt section 8: with the lower right first and second molars (46,
# 47) lost, the bite moves forward onto the premolars. The molar bite's muscles and almond, the
# bolus now between 15 and 45. Compare with human_f1_molar_bite.yaml and
# human_f1_implants_46_47.yaml (quern compare; tests/scenarios/human_f1_muscles_test.cpp).
base: human_f1_molar_bite.yaml
name: human_f1_premolar_bite_no_46_47
description: F1 jaw without 46 and 47, unilateral bite on the almond between 15 and 45

edits:
  - remove: {jaw: lower, region: "T4[67]"}

bolus:
  between: [15, 45]

time:
  # Implicit (TR-BDF2): the fastest integrator that agrees with the explicit reference within
  # 0.5 percentage points and 1 % on every region at the phase ends (integrator_cross_check_test
  # in tests/scenarios); 0.34 s against 0.65 s of integration on 2 loaded
  # cores (summary.json run.wall_s). Quasi-static stepping follows another path under friction.
  integrator: implicit
