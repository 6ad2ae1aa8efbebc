# The Garza-Rios & Bernitsas (1997) FPSO tanker's frequency-domain database, for the
# turret case garzarios1997-fpso in waves (garzarios1997-fpso-waves) and the mean wave
# drift among its slow-motion loads (the turret case's waves: section).
# How the bundled NetCDF was made (once; tests never run the panel solve; 1300 panels
# with the lid, 7.5 minutes on a loaded 2-core machine):
#   moorsim hydro garzarios1997-tanker -o src/moorsim/cases/data/garzarios1997-tanker.nc
# Deep water: the paper's 1000 m is deep for every frequency here (k h >= 4.1 at
# 0.2 rad/s, tanh 0.9995), and the Aranha wave drift damping is the deep-water formula.
# Headings 0-180 deg every 15 deg: the hull is symmetric about its x-z plane and the
# loader mirrors a [0, 180] set onto the full circle, so the drift is known at every
# relative heading.
kind: hydro
name: garzarios1997-tanker
description: >-
  The 259.4 m FPSO tanker of Garza-Rios & Bernitsas (1997, Table 2) as moorsim's
  parametric ship hull in deep water: radiation, diffraction and far-field mean drift.
source: >-
  Garza-Rios & Bernitsas 1997 (shared/data/garzarios1997/tms_data.json): L 259.4 m,
  B 43.1 m (medium confidence), T 16.13 m, C_B 0.83. The paper gives no lines: the hull
  form is moorsim's parametric ship, LOW CONFIDENCE for the shape. ASSUMED: radii of
  gyration 0.35 B (roll) and 0.25 L (pitch, yaw: the turret case's yaw_gyradius_L), the
  centre of gravity at the centre of buoyancy.
gravity_mps2: 9.80665             # the turret case's (the line weights agree)
hull:
  shape: ship
  length_m: 259.4
  beam_m: 43.1
  draft_m: 16.13
  block_coefficient: 0.83
frequencies:                      # coarse: 0.05 rad/s resolves K(t) to 62.8 s
  omega_min_radps: 0.2
  omega_max_radps: 1.4
  count: 25
headings_deg: [180.0, 165.0, 150.0, 135.0, 120.0, 105.0, 90.0, 75.0, 60.0, 45.0, 30.0, 15.0, 0.0]
retardation:
  t_max_s: 60.0
  dt_s: 0.2
panels_per_wavelength: 5.0
inertia:
  radii_of_gyration_m: [15.1, 64.85, 64.85]
