# One chewing cycle of the real F1 jaw on the seed's almond between 16 and 46
# (fe-kinetics-of-chewing-cycles.txt: opening, closing on the bolus, the power stroke; Hannam et
# al. 2008's 732 ms cycle). Peck muscles (the ArtiSynth jaw model's law), the hyoid fixed so that
# the digastric, mylohyoid and geniohyoid open the jaw; the almond crushes at half its thickness.
# The excitations are Quern's choice (no seed prints a full cycle's), so the path is reported
# against the seed's 4.88 mm width and 17 mm height, not fitted to it.
# Tests: tests/scenarios/human_f1_chewing_test.cpp.
base: human_f1_molar_bite.yaml
name: human_f1_chewing
description: F1 jaw, one chewing cycle on a 2 mm almond between 16 and 46 (right working side)

bolus:
  crush_strain: 0.5

muscles:
  law: peck
  bodies: {hyoid: fixed}
  only: [all]
  working_side: right

groups:
  jaw_openers: [lad, rad, lam, ram, lpm, rpm, lgh, rgh, lip, rip]

excitation:
  - {muscles: jaw_openers, law: table, t_s: [0, 0.05, 0.2, 0.26], u: [0, 0.25, 0.25, 0]}
  - {muscles: ipsilateral closers, law: table, t_s: [0, 0.22, 0.3, 0.45, 0.6, 0.68], u: [0.01, 0.01, 0.06, 0.16, 0.16, 0.01]}
  - {muscles: contralateral closers, law: table, t_s: [0, 0.22, 0.3, 0.45, 0.6, 0.68], u: [0.01, 0.01, 0.05, 0.12, 0.12, 0.01]}

time:
  duration_s: 0.75
  dt: auto                  # half the critical step (the clench base's 20 us is 5x finer)
  mass_damping_per_s: 200
  # Explicit (the reference, Bullet at dt_s): the implicit integrator agrees within the bounds of
  # tests/scenarios/integrator_cross_check_test (0.01 pp, 0.12 %) but is not faster at this
  # step (1.07 s against 1.01 s of integration on 2 loaded cores, summary.json run.wall_s); a
  # cycle that opens the jaw is no static problem.
  integrator: explicit

phases:
  - {name: opening, end_s: 0.22}
  - {name: closing, end_s: 0.4}
  - {name: power_stroke, end_s: 0.62}
  - {name: recovery, end_s: 0.75}
