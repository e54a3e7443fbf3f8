# Rehabilitation of the goat's displaced arch: the lower right arch sits 4 mm too low
# (scenarios/goat_rda_lowered_4mm.yaml); find the lift that restores the healthy jaw's
# distribution of the vertical load over the arches and joints, in the static clench and at the
# end of the stroke. Started at no lift (4 mm off); the answer is 4 mm. Coarse mesh and short runs
# so that an evaluation takes about two seconds.
name: goat_rda_rehab
case: ../scenarios/goat_rda_lowered_4mm.yaml
changes:
  geometry: {generator: goat_jaw, recipe: ../assets/goat/goat_jaw.yaml, recipe_overrides: {edge_mm: 1.0}}
  time: {duration_s: 0.08}
  output: {vtk_frames: 0}
  edits:
    - move: {jaw: lower, region: RDA, translate_mm: [0, "${lift_mm}", 0]}
parameters:
  - {name: lift_mm, initial: 0, lower: -2, upper: 8, step: 1.5}
target:
  scenario: ../scenarios/goat_grinding.yaml
  changes:
    geometry: {generator: goat_jaw, recipe: ../assets/goat/goat_jaw.yaml, recipe_overrides: {edge_mm: 1.0}}
    time: {duration_s: 0.08}
    output: {vtk_frames: 0}
  phases: [static_clench, stroke]
optimizer: {algorithm: cobyla, max_evaluations: 100, x_tolerance: 0.01}
