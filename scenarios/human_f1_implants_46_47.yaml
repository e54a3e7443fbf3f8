# fe-kinetics-of-chewing-cycles.txt section 8: 46 and 47 restored by implants (crowns fixed
# rigidly to the bone: the contralateral molars mirrored, where the lost teeth stood), the molar
# bite on the almond between 16 and the implant on 46 again. Compare with human_f1_molar_bite.yaml
# and human_f1_premolar_bite_no_46_47.yaml (tests/scenarios/human_f1_muscles_test.cpp).
base: human_f1_molar_bite.yaml
name: human_f1_implants_46_47
description: F1 jaw with implants on 46 and 47, unilateral bite on the almond between 16 and 46

edits:
  - remove: {jaw: lower, region: "T4[67]"}
  - implant: {jaw: lower, tooth: T46, shape: mirror}
  - implant: {jaw: lower, tooth: T47, shape: mirror}

time:
  # Implicit (TR-BDF2): the fastest integrator that agrees with the explicit reference within
  # 0.5 percentage points and 1 % on every region at the phase ends (integrator_cross_check_test
  # in tests/scenarios); 0.31 s against 0.59 s of integration on 2 loaded
  # cores (summary.json run.wall_s). Quasi-static stepping follows another path under friction.
  integrator: implicit
