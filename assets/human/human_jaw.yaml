# Parametric jaw of an adult human: one closed crown per tooth (FDI T11-T48), both condyles and
# both glenoid fossae with their articular eminences, in centric occlusion.
# Read by tools/generators/human_jaw_recipe.cpp; every key is checked, every length has its unit.
# Frame of ../shared/anatomy/human-f1 (F1): x to the subject's left, y posterior, z superior,
# mm here, metres in the meshes. Only the left side is designed; the right is its mirror image.
# The template is the original model of the human FE seed (fe-kinetics-of-chewing-cycles, Table 5:
# length 87, width 117, height 71 mm), placed like F1 (a 35-year-old male, CT).
#
# What it produces (measured with this recipe; checked by tests/tools/generators/human_jaw_test.cpp):
#   edge 0.5 mm: 28,576 nodes, 57,008 triangles (crowns 16,922 nodes, joints 11,654); F1's meshes:
#                27,205 + 17,992 triangles. Generated in 0.04-0.09 s (Release build, 2 cores)
#   edge 1.0 mm:  8,672 nodes, 17,200 triangles;  edge 0.25 mm: 110,892 nodes, 221,640 triangles, ~0.9 s
#   size: 87.0 x 117.0 x 71.0 mm (the scaling factors are 1.0000); landmarks near F1: incisal point
#   (0, -48.3, 44.8), condyle tops z 84.1, bite points (+-23.0, -21.7, 45.9) (F1 +-24.8, -20.4,
#   47.0), condyle-head centres (+-48.9, 33.2, 79.3) (F1's TMJ points +-51.8, 31.5, 79.6)
#   lower occlusal nodes' least-squares sphere: centre (0, -32.4, 143.6) mm, radius 101.8 mm
#   (rms under 1 mm; edge 1.0: 100.5 mm); curve of Spee 2.3 mm deep (first molar below the chord from
#   the canine tip to the third molar); lower molars' buccal cusps above the lingual ones (Wilson)
#   centric occlusion: every premolar and molar touches (smallest vertical gap 0, nowhere
#   negative); incisors and canines 0.30 mm apart vertically, 0.17 mm in closest approach;
#   overbite 2.3 mm, overjet 2.3 mm from the upper incisal edge (3.0 mm between labial faces);
#   lower buccal cusps and upper palatal cusps in the opposing fossae (upper M1's mesiopalatal
#   cusp in the lower M1's central fossa); upper crowns seated 0.5-3.3 mm from their designed
#   heights, no lower crown needed to rise
#   joints: condyle poles exactly 1.000 mm from the fossa roofs, the common normal there 11 deg
#   from vertical toward the midline (1.6 deg off it for the facets); occlusal plane (incisal
#   point, lower M1 mesiobuccal cusps) 3.1 deg to x-y; eminence posterior slope 30.3 deg to it
#   (33.4 deg to x-y; F1: 25-30 deg; 31.1 deg with upright condyles); the left condyle moved 4 mm
#   forward and 1 mm medially has to descend 2.2 mm to keep the joint gap
#   quern info's sphere fits (nodes within 2 mm of the antagonist): articular (LJ+RJ lower)
#   centre (0, 37.5, 347.3) mm, radius 270 mm (F1: (0.1, 16.0, 342.5), 267 mm; upright condyles:
#   a near-plane centred 4.4 m below); Monson (lower teeth + condyles) (0, -36.1, 152.6) mm,
#   110 mm; lower teeth alone (0, -34.2, 155.6) mm, 113 mm
#   Table 5 subjects (below): closed, in centric occlusion, joint gap 1.000 mm, size within
#   0.05 mm; scaling steepens what it stretches vertically: eminence slopes 39 / 34 / 45 / 40 deg,
#   least-squares occlusal spheres (now ellipsoids) of radius 64 / 89 / 53 / 66 mm
#
# Subjects of the seed's Table 5 (the seed scaled its mesh in the three directions; so does this
# generator, about the midpoint of the condyle-head centres (0, 33.2, 79.3) mm; the rest pose,
# joint_gap and anterior_clearance are then set again on the scaled meshes). As overrides:
#   subject 1 (28 F): {length_mm: 60, width_mm: 106, height_mm: 69}
#   subject 2 (42 M): {length_mm: 86, width_mm: 122, height_mm: 83}
#   subject 3 (23 F): {length_mm: 62, width_mm: 113, height_mm: 96}
#   subject 4 (23 M): {length_mm: 77, width_mm: 109, height_mm: 93}

# --- meshing ---------------------------------------------------------------------------------
edge_mm: 0.5               # grid spacing of occlusal and articular surfaces (cusps ~3.5 mm wide: 7 cells); 0.05-3 mm
back_edge_factor: 3.0      # crown backs and side walls 1.5 mm: they never touch; keeps ~50k triangles
teeth_per_jaw: 16          # full adult dentition; 14 drops the third molars (often missing or removed)

# --- subject size (seed, Table 5; the original model) -----------------------------------------
length_mm: 87              # posterior border of the condyles to the anterior of the mandible
width_mm: 117              # outer borders of the condyles
height_mm: 71              # condyle tops to the bottom of the mandibular body
# The body is not meshed. Its anterior end is taken at the lower central incisors' labial faces,
# the most anterior point of the F1 mandible (-48.3 mm; its chin lies 4 mm behind), which gives
# F1's 87.2 mm length; its bottom is the menton:
menton_y_mm: -39.8         # F1's lowest midline point of the symphysis: (0, -39.8, 7.3) mm
menton_z_mm: 13.1          # 71 mm below the condyle tops (seed's original; F1's body is 6 mm deeper)

# --- arch form (lower crowns' centre line; tangent angle rises along the arc, human_arch.h) --------
arch_front_y_mm: -45.3     # centre line at the midline: lower incisors' labial faces at y = -48.3 (F1 -48.4)
arch_divergence_deg: 16.4  # posterior segments diverge 16-18 deg from the midline (F1 premolars-molars: 17.5)
arch_corner_arc_mm: 13.5   # the arch turns at the canines, 13-14 mm of arc from the midline
arch_corner_length_mm: 2.4 # corner length scale; with the two above fits F1's lower crown centroids to <1.1 mm
upper_arch_offset_mm: 2.5  # upper centre line outside the lower: lower buccal cusps (1/4 of 10.5 mm
                           # from the centre) under the upper central fossae; incisor overjet ~2.5 mm

# --- crowns: central incisor, lateral incisor, canine, PM1, PM2, M1, M2, M3 ----------------------
# Mesio-distal and bucco-lingual crown diameters of typical adult teeth (Wheeler's Dental Anatomy,
# Physiology and Occlusion, 10th ed., Nelson 2015, tables of crown measurements).
lower_mesiodistal_mm:  [5.0, 5.5, 7.0, 7.0, 7.0, 11.0, 10.5, 10.0]
lower_buccolingual_mm: [6.0, 6.5, 7.5, 7.5, 8.0, 10.5, 10.0, 9.5]
upper_mesiodistal_mm:  [8.5, 6.5, 7.5, 7.0, 6.5, 10.0, 9.0, 8.5]
upper_buccolingual_mm: [7.0, 6.0, 8.0, 9.0, 9.0, 11.0, 11.0, 10.0]
crown_depth_mm: 4.0        # crown blocks reach 4 mm behind the occlusal table (occlusal and middle thirds)

# --- occlusal sphere: curves of Spee and Wilson (Monson 1920: a 4-inch sphere) -------------------
monson_radius_mm: 100      # Monson's 4 inches (101.6 mm); measured 90-110 mm in adults
monson_centre_y_mm: -30    # in the midsagittal plane above the premolars; with incisal_z, F1's M3 heights (~51 mm)
incisal_z_mm: 44.8         # lower incisal edges at the midline: F1's lower incisors reach z = 44.8

# --- posterior crowns: Gaussian cusps on the occlusal table ------------------------------------
cusp_height_mm: 1.5        # cusp tip over the fossa floor: worn adult molars 1-2 mm
molar_cusp_width_mm: 3.5   # full width at half height: four cusps on a 10 x 10.5 mm crown
premolar_cusp_width_mm: 3.0
crown_margin_width_mm: 1.2 # marginal ridges and crown edges rounded off over 1.2 mm ...
crown_margin_drop_mm: 0.6  # ... by 0.6 mm: embrasures between neighbours take the opposing cusps

# --- anterior crowns ---------------------------------------------------------------------------
incisal_guidance_deg: 60   # upper incisors' lingual surface, 50-65 deg to the occlusal plane: overbite ~2.4 mm
canine_guidance_deg: 55    # upper canines' lingual slope (the lower canines' labial face follows it).
                           # At the arch corner the laterotrusive path crosses this slope obliquely (~37 deg
                           # from the bucco-lingual direction), so its frontal-plane lateral guidance is
                           # flatter (estimated, not measured: near the clinical 40-50 deg). Canine guidance must disclude the
                           # posterior teeth in laterotrusion (Okeson, Management of Temporomandibular
                           # Disorders and Occlusion, ch. 5): with 45 deg, in scenarios/human_grinding.yaml
                           # the canines met late or the lower one slid past the upper tip, and the
                           # balancing molars (T38, T37) took the load
upper_edge_inset_mm: 0.7   # upper incisal edge / canine tip 0.7 mm inside the labial face: overjet ~2.5 mm
lower_canine_tip_inset_mm: 1.5  # lower canine cusp tip 1.5 mm inside its labial face
lingual_fossa_depth_mm: 2.0     # lower incisors' lingual fossa 2 mm below the incisal edge ...
lingual_fossa_width_mm: 1.5     # ... half of it 1.5 mm behind the edge
edge_rounding_mm: 0.5      # incisal edges and canine tips rounded over ~0.5 mm (3 cells at 0.5 mm: converges)
anterior_clearance_mm: 0.3 # incisors and canines 0.3 mm apart vertically in centric occlusion (normal 0.1-0.5 mm)

# --- temporomandibular joints ----------------------------------------------------------------
condyle_centre_x_mm: 48.896 # head centres (of the tilted condyles): lateral borders at +-58.5 mm, the seed's 117 mm width (F1: 117.7 mm)
condyle_centre_y_mm: 33.22 # F1 head 27.0-38.7 mm antero-posteriorly; posterior border 38.7 (F1 38.9)
condyle_top_z_mm: 84.1     # F1 condyle tops z = 84.1 (the tilted condyle's highest point; its pole is 0.4 mm lower)
condyle_mediolateral_mm: 20      # adult condylar head 18-22 mm medio-laterally ...
condyle_anteroposterior_mm: 10   # ... by 8-10 mm antero-posteriorly
condyle_vertical_mm: 9     # ellipsoid 9 mm tall: top radii 22 mm along the axis, 5.6 mm across it
condyle_axis_angle_deg: 15 # long axes 10-20 deg from the transverse, meeting behind the condyles
condyle_frontal_tilt_deg: 11 # condyle and fossa turned together about the antero-posterior axis through
                           # the pole: the articular surfaces face medially (superior surface inclined toward
                           # the midline in the frontal plane), so the two joints' normals meet above the jaw.
                           # F1: the functional condyle patches (nodes within 2 mm of the fossae, as quern
                           # info selects them, tests/validation/human_f1_clench.yaml) have area-weighted
                           # mean normals 11.7 deg (left) and 10.6 deg (right) from vertical toward the
                           # midline; their sphere fit (centre z 342.5 mm over patches at |x| 49.7, z 80.6)
                           # gives atan(49.7 / 261.9) = 10.7 deg
joint_gap_mm: 1.0          # cartilage 2 x 0.5 mm, applied by the engine as offsets on both surfaces
eminence_slope_deg: 30     # posterior slope of the eminence to the occlusal plane (25-40 deg; ~35 deg to F1's x-y plane)
eminence_height_mm: 7      # fossa roof 6-8 mm above the eminence crest
fossa_anteroposterior_radius_mm: 9  # roof curvature across the condyle axis: looser than the condyle (5.6 mm) + joint gap, also when scaled
fossa_mediolateral_radius_mm: 30    # ... and along it: looser than the condyle (22 mm) + joint gap
eminence_crest_radius_mm: 5 # rounded crest
postglenoid_slope_deg: 45  # behind the fossa the roof falls to the postglenoid process
fossa_margin_mm: 2.5       # the roof reaches 2.5 mm beyond the condyle medially, laterally, behind and beyond the crest
joint_block_depth_mm: 3    # fossa block 3 mm thick
