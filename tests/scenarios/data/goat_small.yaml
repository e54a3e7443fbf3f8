# A short, coarse goat run for the command-line and output tests (seconds, not a study).
base: ../../../scenarios/goat_grinding.yaml
name: goat_small
geometry:
  generator: goat_jaw
  recipe: ../../../assets/goat/goat_jaw.yaml
  recipe_overrides: {edge_mm: 1.0}
time: {duration_s: 0.04, output_interval_s: 0.002}
output: {vtk_frames: 4}
