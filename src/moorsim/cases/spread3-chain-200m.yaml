# Three-line chain spread mooring in 200 m of water (the set-up of moorsim's statics
# benchmark against MoorPy): R4 studless chain 120 mm, lines at 0/120/240 deg, anchors at
# 800 m radius, fairleads on an elliptical hull outline 10 m below the surface.
kind: mooring
name: spread3-chain-200m
description: Three-line chain spread mooring, 200 m depth, steady 203 kN load
source: moorsim example (MoorPy test_basic-like geometry); line properties from diameter
depth_m: 200.0
line_types:
  chain120: {material: chain, diameter_m: 0.12, grade: R4}
lines:
  - {name: L1, type: chain120, length_m: 850.0, anchor_m: [800.0, 0.0, -200.0], fairlead_m: [40.0, 0.0, -10.0]}
  - {name: L2, type: chain120, length_m: 850.0, anchor_m: [-400.0, 692.8203, -200.0], fairlead_m: [-20.0, 12.9904, -10.0]}
  - {name: L3, type: chain120, length_m: 850.0, anchor_m: [-400.0, -692.8203, -200.0], fairlead_m: [-20.0, -12.9904, -10.0]}
loads:
  force_N: 2.0224e5              # 2.0e5 N along x and 3.0e4 N along y
  direction_deg: 8.5308
  moment_Nm: 1.0e6
hydrostatics:                    # a 5000 m^2 waterplane, GM_T 40 m and GM_L 975 m at 5125 t
  c33_Npm: 5.0259e7
  c44_Nmprad: 2.0e9
  c55_Nmprad: 5.0e10
hull:                            # for 'moorsim simulate' (illustrative 5125 t vessel)
  mass_kg: 5.125e6
  yaw_inertia_kgm2: 5.0e9
  added_mass_surge_kg: 5.0e5
  added_mass_sway_kg: 3.0e6
  added_inertia_yaw_kgm2: 1.0e9
