# A generic crown on F1's lower right first molar (46), moved along the TMJ seed's mastication
# curve exactly as the natural dentition is (human_f1_mastication_curve.yaml): the motion is the
# patient's, so it must not adapt to the crown. The crown is built high, as the wax table of a
# functionally generated path is: 2.1 mm above its first touch in the scan's pose, which the
# opening of 1.487 mm puts 0.61 mm proud of the natural dentition's rest, so that the carving
# shapes its whole occlusal table, not only a few cusp tips. The opening and the joint's limits are therefore fixed to the ones the natural
# dentition's run finds (its summary.json: opened_mm, motion.limits) instead of being searched
# again with the crown in place. studies/human_crown_46_functional.yaml carves this crown free of
# interference along the motion (the functionally generated path).
base: human_f1_mastication_curve.yaml
name: human_f1_crown_46_curve
description: F1 with a generic crown on 46 along the natural dentition's mastication curve
initial_penetration: {action: open, open_mm: 1.487126156640031}
edits:
  - crown: {jaw: lower, tooth: T46, height_from: touch, height_offset_mm: 2.1}
motion:
  joint:
    dofs:
      Rx: {rest_deg: 0, min_deg: -0.0006381360075105462, max_deg: 12.999936099472077, comfort_deg: [0, 12.999936099472077]}
      Ry: {rest_deg: 0, min_deg: -4.546633368651028, max_deg: 0.0003436116961422716, comfort_deg: [-4.546633368651028, 0.0003436116961422716]}
      Tz: {rest_mm: 0, min_mm: -0.9999949294606789, max_mm: 0.9999949294606789, comfort_mm: [0, 0.9999949294606789]}
  curve:
    cycles: 1
    end_points: {adapt_limits: false}
time:
  duration_s: 0.732       # one cycle: the curve repeats itself
