# SPM #6 of Bernitsas & Papoulias (1986), "Stability of single point mooring systems",
# Applied Ocean Research 8(1):49-58: tanker with propeller on a nylon hawser (Table 1 case 6).
# Data: Table 3 (prime system), rope constants eqs. (48)-(50); items marked RECONSTRUCTED
# are not printed in the paper but were recovered by reproducing its Tables 1-2
# (shared/data/bernitsas1986/model_equations.md, section 5). Each names the printed entries
# it was FITTED (or SELECTED) on; the tests hold those as fitted and every other entry of
# Tables 1-2 as a prediction (docs/validation.md).
name: bernitsas1986-spm6
description: Tanker, propeller, nylon rope (Bernitsas & Papoulias 1986, SPM 6)
source: Bernitsas & Papoulias 1986, Tables 1-3 and eqs. (48)-(57)
water_density_kgpm3: 1025.0
vessel:
  name: supertanker            # 325 m VLCC (m' = 2 Cb B T / L^2 fits Esso Osaka; an inference)
  length_m: 325.008            # 1066.3 ft (Table 3)
  fairlead_x_m: 152.2012       # xp/L = 0.4683 (Table 3)
  manoeuvring:
    normalisation: bernitsas1986
    reference_speed_kn: 2.5          # Uc = 2.5 kn = 1.286 m/s, the speed of the prime system
    mass: 0.0181
    yaw_inertia: 0.00222             # (Izz - N_rdot)/(rho/2 L^5), Table 3 gives the sum only
    added_mass:
      X_udot: -0.0009                # medium confidence (weakly determined by Table 2)
      Y_vdot: -0.0171                # sign restored (OCR shows 0.0171; positive is unphysical)
      Y_rdot: 0.0
      N_vdot: 0.0
      N_rdot: 0.0
    hull:
      # The tanker's nonlinear cells of Table 3 other than Y_vvv = N_vvv = 0 could not be
      # recovered from the OCR (low confidence); they do not influence Tables 1-2 and are
      # left at zero here.
      X:
        u|u|: -0.000586   # RECONSTRUCTED resistance R'; FITTED on Table 1 case 6 T' = 0.00064
                          # (T cos omega = R')
        vr: -0.0181       # RECONSTRUCTED X_vr = -m: the tables carry no m v r term in surge
                          # (selected on the barge, case 3; not fitted here)
      Y:
        v: -0.0261
        r: 0.00365
        vvv: 0.0
      N:
        v: -0.0105
        r: -0.0048
        vvv: 0.0
    propeller:
      # Table 3: Y0 = -0.00056, N0 = -0.00028. RECONSTRUCTED: as for the barge, Table 1 omits
      # Y0 in the static sway balance while a1 = N0 - xp Y0 (eq. 40) sets the drift angle;
      # carried as the effective yaw moment N0 - xp Y0 = -1.7752e-5 and no side force.
      # SELECTED on Table 1 case 6 y/L (with Y0 in sway: -0.147, printed -0.0710).
      Y:
        "0": 0.0
      N:
        "0": -1.7752e-5
hawser:
  law: power
  working_length_m: 58.5         # text: lw = 58.5 m (Table 3 prints lw/L = 0.1796); 0.1800 L
                                 # reproduces Table 1 l and Table 2 best (data notes 5.6):
                                 # SELECTED (the text's value over Table 3's) with the rope
                                 # factor below on the same two entries
  breaking_strength_N: 4280985.0 # RECONSTRUCTED 1.414 x Sb (Sb = 680 625 lbf = 3027571 N,
                                 # eq. 50): Table 1 l and Table 2 lambda_1,2 need the factor
                                 # (two-parameter fit, cause unknown; medium confidence):
                                 # FITTED with lw/L on Table 1 case 6 l/L = 0.1859 and Table 2
                                 # case 6 Im lambda_1,2 = 3.5840 (two numbers, two entries)
  p: 9.78                        # eq. (48)
  q: 1.93                        # eq. (49)
terminal: {x_m: 0.0, y_m: 0.0}
current:
  speed_kn: 2.5
  direction_deg: 180.0           # along -x: the terminal is upstream of the vessel
simulation:
  t_end_s: 75810.0               # 300 L/Uc: the paper shows 75 (5 h 16 min) of the approach to the
                                 # limit cycle (Figs. 10-12); 300 lets the verdict see it settle
  initial:                       # released at rest on the current axis, heading along it
    x_m: -211.0
    y_m: 0.0
    psi_deg: 0.0
