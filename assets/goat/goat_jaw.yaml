# Parametric jaw of an adult goat (Capra hircus): the four-part model of Skirbutis et al. 2015
# (lower/upper left and right cheek-tooth arches LDA/RDA, left/right joints LJ/RJ).
# Read by tools/generators/goat_jaw_recipe.cpp; every key is checked, every length has its unit.
# Frame: origin midway between the lower joint-surface centres, x anterior, y up (clench
# direction), z to the animal's right. Adult skull length ~220-240 mm (not a parameter: only the
# jaws' contact surfaces are modelled; incisors are omitted as in the seed).
#
# What it produces (measured with this recipe; checked by tests/tools/generators/goat_jaw_test.cpp):
#   edge 0.2 mm: 268,670 nodes, 537,308 triangles (seed model: ~280,000 nodes, ~550,000 shells)
#                generated in well under 0.1 s (Release build)
#   edge 0.5 mm:  43,302 nodes,  86,572 triangles
#   edge 1.0 mm:  10,970 nodes,  21,908 triangles
#   upper molars' buccal edge below the lingual edge: M1 4.1, M2 4.4, M3 4.9 mm (seed: up to 5 mm)
#   sphere fits (edge 0.5 mm): lower occlusal surface centre (82.9, -118.2, 0) mm, radius 80.6 mm;
#   lower articular surfaces centre (20.0, 142.5, 0) mm, radius 150 mm
#   rest pose: arches touch at enamel-ridge crossings (dentine surfaces ~0.9 mm apart elsewhere);
#   joint surfaces exactly joint_gap apart along the sphere normal

# --- meshing ---------------------------------------------------------------------------------
edge_mm: 0.5                # grid spacing of occlusal and articular surfaces (scenarios); 0.02-1.5 mm:
                            # coarser, the rows' 4 mm overlap spans under two cells
back_edge_factor: 2.0       # back faces and side walls at 2x edge: brings edge 0.2 mm to the seed's ~280k nodes

# --- skull-level layout ----------------------------------------------------------------------
bicondylar_width_mm: 85     # joint centre to joint centre; adult goat 80-90 mm
row_distal_x_mm: 45         # distal end of M3, 40-55 mm anterior of the joints (ramus length)
row_divergence_deg: 4       # rows diverge posteriorly (V-shaped mandible/palate), +-2.7 mm over a row

# --- cheek teeth, P2 P3 P4 M1 M2 M3 (mesio-distal crown lengths at the occlusal surface) ------
lower_tooth_lengths_mm: [8, 9, 10, 13, 15, 21]   # premolars 8-11, molars 13-17, lower M3 20-23 (3 lobes); row 76 mm (70-78)
upper_tooth_lengths_mm: [9, 10, 10, 14, 16, 16]  # upper M3 has two lobes; row 75 mm
m3_third_lobe_fraction: 0.6 # lower M3 hypoconulid (third, distal lobe) length relative to the other lobes
lower_row_z_mm: 20          # anisognathism: lower rows closer together ...
upper_row_z_mm: 26          # ... than the upper rows (|z| of the centre lines at the lower row's middle)
lower_tooth_width_mm: 8     # lower molars 7-9 mm bucco-lingually (premolars narrower in life; constant here)
upper_tooth_width_mm: 12    # upper molars 11-13 mm: lower buccal half (|z| 20-24) meets upper lingual third

# --- occlusal surface: one sphere below the lower jaw (seed, Fig. 7) plus selenodont relief ---
# One sphere (the seed's approximation) also curves the rows antero-posteriorly: the row ends lie
# ~10 mm below the row middle. Crescents: one per lobe, lower ones open lingually, upper ones
# buccally; contact at rest is where lower and upper enamel ridges cross.
occlusal_sphere_radius_mm: 80  # 60-80 mm; 80 makes the upper molars' buccal edges 4.1-4.9 mm below the lingual (seed: up to 5 mm)
occlusal_sphere_x_mm: 83    # centre under the middle of the rows, in the midsagittal plane (z = 0)
occlusal_depth_mm: 40       # lower occlusal surface 35-45 mm below the joint surfaces (mid-row, centre line)
enamel_ridge_height_mm: 0.45   # worn enamel crests stand 0.3-0.6 mm above the dentine
enamel_ridge_width_mm: 1.2     # Gaussian full width at half height; smooth, so contact converges with refinement
crescent_inset_mm: 1.0      # crescent apex 1 mm inside the crown edge, horns 1 mm inside the lobe ends
interdental_groove_depth_mm: 1.0  # small grooves between neighbouring crowns
interdental_groove_width_mm: 1.5
crown_margin_width_mm: 1.0  # crown edges rounded off (no sharp block edge in the occlusal overlap)
crown_margin_drop_mm: 0.4
arch_block_depth_mm: 10     # back face 10 mm behind the occlusal sphere

# --- temporomandibular joints: a larger sphere above the arches, displaced distally -----------
joint_sphere_radius_mm: 150 # 110-200 mm: the articular surfaces are comparatively flat (seed)
joint_sphere_x_mm: 30       # centre between the joints (x = 0) and the arches (x 45-121 mm), 15 mm distal of M3; y follows
condyle_length_mm: 12       # lower articular surface 10-14 mm antero-posterior ...
condyle_width_mm: 22        # ... by 20-24 mm medio-lateral
glenoid_length_mm: 20       # upper articular surface larger (18-22 x 28-32 mm), so the condyle slides under it
glenoid_width_mm: 30
glenoid_offset_x_mm: 0      # glenoid centred over the condyle at rest
joint_block_depth_mm: 8
joint_gap_mm: 1.4           # cartilage ~1.4 mm: the engine applies 0.7 mm offsets on each surface (seed)

# --- the whole mandible (not meshed), for its geometrical centre: the seed's control node NC ---
mandible_posterior_x_mm: -6   # posterior border of the condyles (condyle 12 mm antero-posterior)
mandible_anterior_x_mm: 165   # incisor tips: mandible length ~170 mm in a skull of 220-240 mm
mandible_top_y_mm: 15         # coronoid process rises 10-20 mm above the condyles
mandible_ventral_y_mm: -78    # ventral border ~30 mm below the alveolar margin, itself ~8 mm below the occlusal plane
