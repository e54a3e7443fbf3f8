# How the displaced lower right arch redistributes the goat's load: the RDA -4 mm case with the
# arch lifted back in 0.5 mm steps (lift 4 mm restores the healthy jaw). The study runs on the
# coarse 1 mm mesh and a short run, so nine cases take a minute on two cores.
name: goat_rda_offset_sweep
case: ../scenarios/goat_rda_lowered_4mm.yaml
parameters:
  lift_mm: {from: 0, to: 4, step: 0.5}
changes:
  geometry:
    generator: goat_jaw
    recipe: ../assets/goat/goat_jaw.yaml
    recipe_overrides: {edge_mm: 1.0}
  time: {duration_s: 0.08}
  output: {vtk_frames: 0}
  edits:
    - move: {jaw: lower, region: RDA, translate_mm: [0, "${lift_mm}", 0]}
