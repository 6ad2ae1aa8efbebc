kind: turret
name: garzarios1997-fpso
description: >-
  Turret-moored FPSO tanker of Garza-Rios & Bernitsas (1997, Table 2) in 1000 m, four
  catenary legs at 90 deg, P_H 1 % ABS, turret 0.40 L ahead of midship (their Fig. 6).
source: >-
  Garza-Rios & Bernitsas 1997 (shared/data/garzarios1997/tms_data.json): L 259.4 m,
  T 16.13 m, C_B 0.83, displacement 153 740 t, ABS 5159 kN, w 1510 N/m, legs 5 h, 2 kn;
  B 43.1 m and turret diameter 22.5 m medium confidence. The paper's fifth-order current
  derivatives are not public: the Leite et al. (1998) model replaces them, with C_Y 0.754
  (Hoerner at B/2T = 1.336), l_Y 0.05 L and S 16 393 m^2 (estimates). ASSUMED: Clarke (1983)
  added masses, yaw gyradius 0.25 L, EA 1e10 N (the paper's legs are inextensible),
  fairleads at the keel, turret inertia 1e9 kg m^2 and bearing damping 1e9 N m s/rad.
depth_m: 1000.0
hull:
  length_m: 259.4
  beam_m: 43.1
  draft_m: 16.13
  block_coefficient: 0.83
  displacement_kg: 153.74e6
  yaw_gyradius_L: 0.25
current_model:
  model: leite1998
  wetted_area_m2: 16393.0
  cross_flow_cy: 0.754
  cross_flow_lever_L: 0.05
current:
  speed_kn: 2.0
  direction_deg: 180.0
turret:
  x_L: 0.40
  radius_m: 11.25
  inertia_kgm2: 1.0e9
  damping_Nmsprad: 1.0e9
legs:
  count: 4
  first_angle_deg: 45.0
  length_over_depth: 5.0
  line_type:
    material: custom
    diameter_m: 0.1
    mass_kgpm: 162.027479334491
    ea_N: 1.0e10
    mbl_N: 5.159e6
  pretension:
    percent_mbl: 1.0
# A sea state for the slow motions: the mean wave drift (and, with drift_damping, the
# wave drift damping) of the hull's drift table (hydro case garzarios1997-tanker, solved
# and bundled) join the current and line loads. Hs 0: calm water, the paper's case
# exactly; set waves.hs_m (and direction_deg, towards; the current flows towards 180 deg)
# to put the FPSO in a sea (moorsim stability/equilibria/chart vary them as parameters).
hydro:
  database: data/garzarios1997-tanker.nc
waves:
  spectrum: jonswap
  hs_m: 0.0
  tp_s: 10.0
  gamma: 3.3
  direction_deg: 180.0
  drift_damping: false
