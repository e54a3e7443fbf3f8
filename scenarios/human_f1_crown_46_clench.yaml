# The crown of human_f1_crown_46_curve.yaml (generic, on 46, 2.1 mm above its first touch in the
# scan's pose: 0.61 mm proud of the natural dentition's rest), uncarved, in F1's intercuspal muscle
# clench.
# studies/human_crown_46_functional.yaml writes the same clench with the carved crown beside it,
# for `quern compare`.
base: human_f1_muscle_clench.yaml
name: human_f1_crown_46_clench
description: F1 muscle clench with a generic crown on 46
edits:
  - crown: {jaw: lower, tooth: T46, height_from: touch, height_offset_mm: 2.1}
