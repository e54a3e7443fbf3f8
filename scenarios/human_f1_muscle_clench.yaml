# Intercuspal clench of the real F1 jaw by its closing muscles: the load set of
# individualized-masticatory-system-bite-plate.txt (its Table 2: Force = PCS x P x scaling factor,
# P = 0.37 MPa) on the F1 muscles (../shared/anatomy/human-f1/muscles_mm.csv, whose max_force_N
# is PCS x 40 N/cm^2, so PCS = max_force_N / 40 N/cm^2). The seed's scaling factors are its
# subject's; its PCS values are too, so the F1 table's own cross-sections are taken. Springs: none.
# Tests: tests/scenarios/human_f1_muscles_test.cpp.
base: ../tests/validation/human_f1_clench.yaml
name: human_f1_muscle_clench
description: F1 jaw clenched in intercuspal position by the bite-plate seed's muscle load set

clench:
  springs: []

muscles:
  table: "${QUERN_ANATOMY_DIR:-../../shared/anatomy}/human-f1/muscles_mm.csv"
  law: given                  # a force along each line of action (given_force_muscle.h)
  given_pressure_MPa: 0.37    # the seed's P
  only: [closers, lsp, rsp, lip, rip]   # the load set's muscles: the hyoid muscles stay off

groups:                       # F1's muscles under the seed's names (Table 2)
  temporalis: [lat, rat, lmt, rmt, lpt, rpt]
  superficial_masseter: [lsm, rsm]
  deep_masseter: [ldm, rdm]
  medial_pterygoid: [lmp, rmp]
  superior_lateral_pterygoid: [lsp, rsp]
  inferior_lateral_pterygoid: [lip, rip]

excitation:                   # the seed's scaling factors, reached over the first 50 ms and held
  - {muscles: temporalis, law: ramp, to: 1.0, t0_s: 0, t1_s: 0.05}
  - {muscles: superficial_masseter, law: ramp, to: 0.98, t0_s: 0, t1_s: 0.05}
  - {muscles: deep_masseter, law: ramp, to: 0.94, t0_s: 0, t1_s: 0.05}
  - {muscles: medial_pterygoid, law: ramp, to: 0.76, t0_s: 0, t1_s: 0.05}
  - {muscles: superior_lateral_pterygoid, law: ramp, to: 0.59, t0_s: 0, t1_s: 0.05}
  - {muscles: inferior_lateral_pterygoid, law: ramp, to: 0.27, t0_s: 0, t1_s: 0.05}

time:
  # Implicit (TR-BDF2): the fastest integrator that agrees with the explicit reference within
  # 0.5 percentage points and 1 % on every region at the phase end (integrator_cross_check_test
  # in tests/scenarios: 0.01 pp, 0.05 %); 0.38 s against 0.86 s of integration on 2 loaded cores
  # (summary.json run.wall_s). Quasi-static stepping lands the teeth under friction on another
  # path (the incisors 11 % off).
  integrator: implicit
