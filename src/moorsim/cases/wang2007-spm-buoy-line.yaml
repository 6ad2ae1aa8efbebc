# The SPM mooring line of Wang, Li, Li & Zhou (2007), "Nonlinear coupled analysis of a
# single point mooring system", J. Ocean Univ. China 6(3):310-314 (seed 001): an anchor at
# (-300, 0, -50) m, a 72 m seabed segment (0.10 m, 40 kg/m), a buoy (1500 kg, 3.5 m^3),
# a 90 m vessel segment (0.08 m, 6 kg/m) to the fairlead (-150, 0, 8) m of the 289 m
# tanker (coordinates relative to its CG), in 50 m of water.
# The paper gives no axial stiffness, breaking load or drag: EA = 5.12e7 N (both
# segments) is FITTED on one entry, chosen so that the fairlead tension at the Table 3
# case A offset (X = 5.62 m) is the paper's 1288 kN: case A is therefore a fit, not a
# prediction (tests/verification/test_multisegment.py; docs/validation.md). The paper's
# case B/C tensions (831/1094 kN at X = 5.21/5.45 m) are NOT reproduced with it
# quasi-statically (1167/1238 kN): they need the wave drift of the time-domain work and
# belong to the moorings-in-waves issue (low confidence). The breaking loads are
# placeholders.
kind: mooring
name: wang2007-spm-buoy-line
description: Wang et al. 2007 SPM line with a submerged buoy (EA fitted to case A; see file)
source: Wang et al. 2007, Table 2 and section 3 (geometry, masses, buoy); EA fitted to Table 3 case A
depth_m: 50.0
line_types:
  seg-seabed: {material: custom, diameter_m: 0.10, mass_kgpm: 40.0, ea_N: 5.1216e7, mbl_N: 5.0e6}
  seg-vessel: {material: custom, diameter_m: 0.08, mass_kgpm: 6.0, ea_N: 5.1216e7, mbl_N: 5.0e6}
lines:
  - name: SPM line
    segments:
      - {type: seg-seabed, length_m: 72.0}
      - {type: seg-vessel, length_m: 90.0}
    connectors:
      - {mass_kg: 1500.0, volume_m3: 3.5}   # the floating buoy
    anchor_m: [-300.0, 0.0, -50.0]
    fairlead_m: [-150.0, 0.0, 8.0]
loads:                           # holds the vessel at the case A offset X = 5.62 m
  force_N: 1.20827e6
  direction_deg: 0.0
hull:                            # for stability and simulate (slow horizontal motion)
  # Table 1: 78 617 m^3 displaced (80 583 t at 1.025 t/m^3; the printed 8058.3 t is taken
  # as a misplaced decimal) and I_zz = 5.04e11 kg m^2; the sway and yaw added masses are
  # Clarke et al. (1983) for L 289 m, B 35 m, T 13 m, CB 0.598 (ESTIMATED; the paper gives
  # none), the surge added mass 5 % of the mass (ESTIMATED); no damping given: zero.
  mass_kg: 8.0583e7
  yaw_inertia_kgm2: 5.04e11
  added_mass_surge_kg: 4.03e6
  added_mass_sway_kg: 9.30e7
  added_inertia_yaw_kgm2: 4.65e11
