# The goat study with the lower right dental arch 4 mm below its proper place (the seed's
# hypothetical displaced arch, Fig. 5b): everything else as in goat_grinding.yaml.
base: goat_grinding.yaml
name: goat_rda_lowered_4mm
description: Goat grinding with the lower right dental arch (RDA) moved 4 mm down (-y)

edits:
  - move: {jaw: lower, region: RDA, translate_mm: [0, -4, 0]}
