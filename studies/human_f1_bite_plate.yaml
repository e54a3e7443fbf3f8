# The bite-plate study of individualized-masticatory-system-bite-plate.txt (its Table 5) on the
# real F1 jaw: a flat plate fixed to the upper jaw between the anterior teeth, 2.3, 3.5, 5.0 and
# 6.3 mm thick, the jaw opened by as much, the muscles pulling with the force their lengths at
# that opening give (scenarios/human_f1_bite_plate.yaml says why passive). Two orientations: the
# plate's faces perpendicular to the model's vertical, and to the lower incisors' mean long axis
# (the seed ran that one at 3.5 mm only; here every thickness). sweep.csv has a row per case and
# region, the lower incisors T31, T32, T41, T42 among them (Fx_N, Fy_N, Fz_N, F_N: the force on
# the upper jaw, so minus the force on the tooth). README.md has Table 5 beside it.
name: human_f1_bite_plate
case: ../scenarios/human_f1_bite_plate.yaml
parameters:
  thickness_mm: [2.3, 3.5, 5.0, 6.3]
  orientation: [vertical, incisor_axis]
changes:
  bite_plate: {thickness_mm: "${thickness_mm}", orientation: "${orientation}"}
  output: {vtk_frames: 0}
plot_regions: [T31, T32, T41, T42, lower_incisors, LJ, RJ]
