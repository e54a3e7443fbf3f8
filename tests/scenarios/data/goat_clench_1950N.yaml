# The goat study read with the seed's 50000 N/m for each of the three springs (1950 N of clench)
# and the lateral force scaled alike: every force three times the default scenario's.
base: ../../../scenarios/goat_grinding.yaml
name: goat_clench_1950N
clench:
  springs:
    - {node: NC, stiffness_N_per_m: 50000, prestrain_mm: 13}
    - {node: NR, stiffness_N_per_m: 50000, prestrain_mm: 13}
    - {node: NL, stiffness_N_per_m: 50000, prestrain_mm: 13}
loads:
  - node: NC
    Fz: {law: ramp, from_N: 0, to_N: 1200, t0_t_dimless: 0.5, t1_t_dimless: 0.8}
