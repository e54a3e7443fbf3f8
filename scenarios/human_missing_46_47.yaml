# The human grinding case with the lower right first and second molars (46, 47) missing.
base: human_grinding.yaml
name: human_missing_46_47
description: Parametric human jaw without teeth 46 and 47
edits:
  - remove: {jaw: lower, region: "T4[67]"}
