# The missing 46 and 47 restored with crowns: each the contralateral molar (36, 37) mirrored, as
# CAD systems propose it, built up to where it first touches its antagonist (height_offset_mm 0
# from the touch; studies/human_crowns_rehab.yaml finds the offsets that best restore the full
# dentition's tooth shares, and they come out at 0 within a micrometre).
base: human_missing_46_47.yaml
name: human_crowns_46_47
description: Parametric human jaw with mirrored crowns restoring 46 and 47
edits:
  - crown: {jaw: lower, tooth: T46, shape: mirror, height_from: touch, height_offset_mm: 0}
  - crown: {jaw: lower, tooth: T47, shape: mirror, height_from: touch, height_offset_mm: 0}
