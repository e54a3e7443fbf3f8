# Crowns for the missing lower right first and second molars (46, 47): find the crown heights
# that restore the full dentition's tooth-by-tooth shares of the bite (the virtual T-Scan) in the
# static clench. Each crown is the generic one on the lost tooth's footprint (not the mirrored
# 36/37, which on this mirror-symmetric jaw would be the removed tooth itself and restore it by
# construction); its height counts from where it first touches its antagonist, as a dentist
# builds a crown to occlusion and then adjusts it. A shallow fossa (0.3 mm): with the default
# 1.5 mm the upper 17's cusps sit in 47's fossa without meeting it and the crown's load goes to 16
# alone, so no height restores 17's share. The search starts with both crowns 0.05 mm short of
# first touch (barely loaded: 46 and 47 far below their shares); the bounds keep them within
# 0.1 mm of touch, beyond which a crown props the bite open, carries most of it, and the residual
# no longer tells one height from another.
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
    - crown: {jaw: lower, tooth: T46, height_from: touch, fossa_depth_mm: 0.3, height_offset_mm: "${h46_mm}"}
    - crown: {jaw: lower, tooth: T47, height_from: touch, fossa_depth_mm: 0.3, height_offset_mm: "${h47_mm}"}
parameters:
  - {name: h46_mm, initial: -0.05, lower: -0.1, upper: 0.1, step: 0.03}
  - {name: h47_mm, initial: -0.05, lower: -0.1, upper: 0.1, step: 0.03}
target:
  scenario: ../scenarios/human_grinding.yaml
  changes:
    time: {duration_s: 0.2}
    phases: [{name: clench, end_t_dimless: 1.0}]
    loads: []
    output: {vtk_frames: 0}
  teeth: true
optimizer: {algorithm: bobyqa, max_evaluations: 100, x_tolerance: 0.001}
