# A crown on 46 carved free of interference along the motion: the functionally generated path
# (fe-kinetics-of-chewing-cycles.txt, issue 12 section 5). The generic crown of
# human_f1_crown_46_curve.yaml (built 0.61 mm proud of the natural dentition's rest) is carved by the
# envelope its antagonists sweep along the TMJ seed's mastication curve, then checked along the
# same motion (a kinematic run) and in F1's muscle clench against 36 (docs/motion.md).
name: human_crown_46_functional
case: ../scenarios/human_f1_crown_46_curve.yaml
carve:
  tooth: T46
  clearance_mm: 0.02     # about two articulating foils: the gap left to the envelope
  min_height_mm: 1.0     # the crown's occlusal surface stays 1 mm above its base at least
  tolerance_mm: 0.01     # the check along the motion: no interference deeper than this
clench:
  scenario: ../scenarios/human_f1_crown_46_clench.yaml
  min_contralateral_share_pct: 50
