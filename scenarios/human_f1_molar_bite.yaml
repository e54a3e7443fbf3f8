# Unilateral molar bite of the real F1 jaw on a food bolus between 16 and 46 (the right first
# molars), driven by muscles to the final forces of fe-kinetics-of-chewing-cycles.txt Table 4
# (ipsilateral = right, the bolus side). The bolus is the seed's almond: 2 mm, E = 20 MPa,
# nu = 0.47 (its section 3.1.6), an elastic-foundation layer (contact/elastic_foundation.h).
# Given-force muscles (given_force_muscle.h) at full activation pull with the F1 table's
# max_force_N; each excitation is the seed's final force over that maximum, so the forces reach
# Table 4's at the end of the ramp. F1's middle temporalis has no row in Table 4 and stays off.
# Tests: tests/scenarios/human_f1_muscles_test.cpp.
base: ../tests/validation/human_f1_clench.yaml
name: human_f1_molar_bite
description: F1 jaw, unilateral bite on a 2 mm almond between 16 and 46, muscle forces of the seed's Table 4

clench:
  springs: []

bolus:
  between: [16, 46]
  thickness_mm: 2
  E_MPa: 20
  nu: 0.47

muscles:
  table: "${QUERN_ANATOMY_DIR:-../../shared/anatomy}/human-f1/muscles_mm.csv"
  law: given
  only: [closers]
  working_side: right

excitation:                   # Table 4 final force / F1 max_force_N, ramped over 0.05-0.25 s
  - {muscles: rsm, law: ramp, to: 0.1313, t0_s: 0.05, t1_s: 0.25}   #  25 N / 190.4 N
  - {muscles: lsm, law: ramp, to: 0.1313, t0_s: 0.05, t1_s: 0.25}   #  25 N
  - {muscles: rdm, law: ramp, to: 0.0368, t0_s: 0.05, t1_s: 0.25}   #   3 N / 81.6 N
  - {muscles: ldm, law: ramp, to: 0.0490, t0_s: 0.05, t1_s: 0.25}   #   4 N
  - {muscles: rat, law: ramp, to: 0.3101, t0_s: 0.05, t1_s: 0.25}   #  49 N / 158 N
  - {muscles: lat, law: ramp, to: 0.3165, t0_s: 0.05, t1_s: 0.25}   #  50 N
  - {muscles: rpt, law: ramp, to: 0.4365, t0_s: 0.05, t1_s: 0.25}   #  33 N / 75.6 N
  - {muscles: lpt, law: ramp, to: 0.4365, t0_s: 0.05, t1_s: 0.25}   #  33 N
  - {muscles: rmp, law: ramp, to: 0.1030, t0_s: 0.05, t1_s: 0.25}   #  18 N / 174.8 N
  - {muscles: lmp, law: ramp, to: 0.1087, t0_s: 0.05, t1_s: 0.25}   #  19 N

report_regions:
  teeth: ["T*"]
  LDA: ["T2?", "T3?"]
  RDA: ["T1?", "T4?"]
  incisors: ["T?1", "T?2"]
  canines: ["T?3"]
  premolars: ["T?4", "T?5"]
  molars: ["T?6", "T?7", "T?8"]

time:
  duration_s: 0.3
  # Explicit (the reference, Bullet at dt_s): the implicit integrator agrees within the bounds of
  # tests/scenarios/integrator_cross_check_test (0.09 pp, 0.01 %) but is not faster here (0.60 s
  # against 0.58 s of integration on 2 loaded cores, summary.json run.wall_s); quasi-static
  # stepping lands the jaw under friction on another path (the joints 5.6 % off).
  integrator: explicit
  # When the bite settles on the almond, friction there turns from slip to stick and Newton's
  # residual stalls at 0.5-0.7 N of a 470 N force scale, above the default stall tolerance
  # (1e-3: 0.47 N) and within Abaqus's 0.5 %; this and the cases based on it accept 0.3 %.
  newton: {stall_tolerance: 3.0e-3}

phases:
  - {name: close, end_s: 0.05}
  - {name: bite, end_s: 0.3}
