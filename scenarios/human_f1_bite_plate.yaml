# The lower incisors of the real F1 jaw on an orthodontic bite plate, by the method of
# individualized-masticatory-system-bite-plate.txt ("Bite force analysis with orthodontic bite
# plate", its Table 5): the mandible opened by the opening motion until the incisors are the
# plate's thickness apart, a flat plate fixed to the upper jaw between the anterior teeth, and the
# muscles pulling with the force their lengths at that opening give. The seed's plate loads are
# its Table 4: the forces of muscles stretched by the opening (a few newtons, rising with the
# opening), not the active clench of its Table 2 (hundreds of newtons). So the load set's muscles
# (the closers and the lateral pterygoids, as human_f1_muscle_clench.yaml) are Peck muscles
# (peck_muscle.h, F1's own law) without excitation: their passive force, zero at the closed pose
# (their optimal length) and growing with the stretch. studies/human_f1_bite_plate.yaml sweeps the
# thickness and the orientation; tests/scenarios/human_f1_bite_plate_test.cpp checks the trends.
base: ../tests/validation/human_f1_clench.yaml
name: human_f1_bite_plate
description: F1 lower incisors on a 3.5 mm bite plate, passive muscle forces at that opening

clench: {springs: []}

bite_plate:
  thickness_mm: 3.5
  orientation: vertical            # or incisor_axis
  teeth: [31, 32, 41, 42]
  left_condyle_mm: [51.78, 31.45, 79.64]     # F1's TMJ points: the hinge of the opening
  right_condyle_mm: [-51.78, 31.45, 79.64]
  incisor_point_mm: [0.0194, -46.9584, 41.7642]   # F1's lower incisor point
  margin_mm: 1

muscles:
  table: "${QUERN_ANATOMY_DIR:-../../shared/anatomy}/human-f1/muscles_mm.csv"
  law: peck
  only: [closers, lsp, rsp, lip, rip]

report_regions:
  lower_incisors: ["T31", "T32", "T41", "T42"]

# Static equilibrium: the forces do not change in time (no excitation), so a few load steps
# reach it; the jaw moves by micrometres from the opened pose.
time:
  duration_s: 0.1
  integrator: quasi_static
  quasi_static: {load_steps: 4}
  output_interval_s: 0.025

phases:
  - {name: plate, end_t_dimless: 1.0}

output: {vtk_frames: 2}
