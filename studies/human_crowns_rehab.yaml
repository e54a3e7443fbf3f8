# Crowns for the missing lower right first and second molars (46, 47): find the crown heights
# that restore the full dentition's tooth-by-tooth shares of the bite (the virtual T-Scan) in the
# static clench. Each crown is the contralateral molar (36, 37) mirrored, as CAD systems propose
# it; its height counts from where it first touches its antagonist, as a dentist builds a crown to
# occlusion and then adjusts it. The search starts from crowns that came back 0.3 mm high.
name: human_crowns_rehab
case: ../scenarios/human_missing_46_47.yaml
changes:
  time: {duration_s: 0.2}
  phases: [{name: clench, end_t_dimless: 1.0}]
  loads: []
  output: {vtk_frames: 0}
  # A crown that is too high is bitten on first: the jaw opens until nothing overlaps, then closes.
  initial_penetration: {action: separate}
  edits:
    - crown: {jaw: lower, tooth: T46, shape: mirror, height_from: touch, height_offset_mm: "${h46_mm}"}
    - crown: {jaw: lower, tooth: T47, shape: mirror, height_from: touch, height_offset_mm: "${h47_mm}"}
parameters:
  - {name: h46_mm, initial: 0.3, lower: -0.5, upper: 0.5, step: 0.1}
  - {name: h47_mm, initial: 0.3, lower: -0.5, upper: 0.5, step: 0.1}
target:
  scenario: ../scenarios/human_grinding.yaml
  changes:
    time: {duration_s: 0.2}
    phases: [{name: clench, end_t_dimless: 1.0}]
    loads: []
    output: {vtk_frames: 0}
  teeth: true
optimizer: {algorithm: bobyqa, max_evaluations: 100, x_tolerance: 0.001}
