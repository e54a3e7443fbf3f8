# studies/goat_rda_rehab.yaml at the shipped scenarios' own resolution (0.5 mm mesh, 0.4 s runs):
# the lift of the lowered lower right arch that restores the healthy jaw's distribution of the
# vertical load, in the static clench and at the end of the stroke. About 4 s an evaluation on
# two cores.
name: goat_rda_rehab_full
case: ../scenarios/goat_rda_lowered_4mm.yaml
changes:
  output: {vtk_frames: 0}
  edits:
    - move: {jaw: lower, region: RDA, translate_mm: [0, "${lift_mm}", 0]}
parameters:
  - {name: lift_mm, initial: 0, lower: -2, upper: 8, step: 1.5}
target:
  scenario: ../scenarios/goat_grinding.yaml
  changes:
    output: {vtk_frames: 0}
  phases: [static_clench, stroke]
optimizer: {algorithm: cobyla, max_evaluations: 100, x_tolerance: 0.01}
