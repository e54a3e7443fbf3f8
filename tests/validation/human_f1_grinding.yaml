# The F1 jaw ground to the subject's right: the static clench of human_f1_clench.yaml, then a
# lateral force at the mandible's centre toward the right (-x), rising to 150 N, slides the lower
# jaw about 1 mm into a right working-side excursion (more than ~200 N against the 300 N clench
# lets the molars slip past each other into a crossbite). Simulates 1 s.
base: human_f1_clench.yaml
name: human_f1_grinding
description: F1 jaw, clench then a lateral excursion to the right (working side right)

loads:
  - node: NC
    Fx: {law: ramp, from_N: 0, to_N: -150, t0_t_dimless: 0.3, t1_t_dimless: 0.8}

time: {duration_s: 1.0}

phases:
  - {name: clench, end_t_dimless: 0.3}
  - {name: excursion, end_t_dimless: 1.0}
