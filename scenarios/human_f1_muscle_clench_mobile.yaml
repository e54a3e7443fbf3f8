# The F1 muscle clench (human_f1_muscle_clench.yaml) with the posterior lower teeth on their
# periodontal ligament (engine/dynamics/mobile_tooth.h): the seed's Ogden PDL
# (fe-kinetics-of-chewing-cycles.txt Table 3), each root by its type (tooth_roots.h).
# Tests: tests/scenarios/human_f1_mobile_teeth_test.cpp.
base: human_f1_muscle_clench.yaml
name: human_f1_muscle_clench_mobile
description: F1 muscle clench with the lower premolars and molars mobile on their PDL

teeth:
  mobile: [34, 35, 36, 37, 38, 44, 45, 46, 47, 48]
