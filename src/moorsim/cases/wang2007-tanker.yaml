kind: hydro
name: wang2007-tanker
description: >-
  The 289 m tanker of Wang et al. (2007) in 50 m of water: radiation, diffraction and the
  far-field mean drift of moorsim's parametric ship hull, for the SPM in waves.
source: >-
  Wang, Li, Li & Zhou 2007, J. Ocean Univ. China 6(3):310-314, Table 1 (length 289 m,
  breadth 35 m, draught 13 m, displaced volume 78 617 m^3, so C_B = 0.598; inertia
  I_xx 1.62e10, I_yy 5.0e11, I_zz 5.04e11 kg m^2 about the CG). The hull form is
  moorsim's parametric ship (the paper gives no lines): LOW CONFIDENCE for the shape.
water_depth_m: 50.0
hull:
  shape: ship
  length_m: 289.0
  beam_m: 35.0
  draft_m: 13.0
  block_coefficient: 0.598
frequencies:
  omega_min_radps: 0.1
  omega_max_radps: 1.4
  count: 27
headings_deg: [180.0, 150.0, 120.0, 90.0, 60.0, 30.0, 0.0]
retardation:
  t_max_s: 60.0                   # the 0.05 rad/s step resolves K(t) to 62.8 s
  dt_s: 0.2
panels_per_wavelength: 6.0
inertia:                          # Table 1: sqrt(I / m), m = 80 583 t
  radii_of_gyration_m: [14.2, 78.8, 79.1]
