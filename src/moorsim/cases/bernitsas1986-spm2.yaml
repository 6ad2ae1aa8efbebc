# SPM #2 of Bernitsas & Papoulias (1986), "Stability of single point mooring systems",
# Applied Ocean Research 8(1):49-58: barge with propeller on a polyester hawser (Table 1 case 2).
# Data: Table 3 (prime system), rope constants eqs. (48)-(50); items marked RECONSTRUCTED
# are not printed in the paper but were recovered by reproducing its Tables 1-2
# (shared/data/bernitsas1986/model_equations.md, section 5). Each names the printed entries
# it was FITTED (or SELECTED) on; the tests hold those as fitted and every other entry of
# Tables 1-2 as a prediction (docs/validation.md).
name: bernitsas1986-spm2
description: Barge, propeller, polyester rope (Bernitsas & Papoulias 1986, SPM 2)
source: Bernitsas & Papoulias 1986, Tables 1-3 and eqs. (48)-(57)
water_density_kgpm3: 1025.0
vessel:
  name: barge
  length_m: 58.3875            # 191.56 ft (Table 3)
  fairlead_x_m: 29.4857        # xp/L = 0.505 (Table 3)
  manoeuvring:
    normalisation: bernitsas1986
    reference_speed_kn: 2.5          # Uc = 2.5 kn = 1.286 m/s, the speed of the prime system
    mass: 0.017                      # m/(rho/2 L^3), Table 3
    yaw_inertia: 0.00188             # (Izz - N_rdot)/(rho/2 L^5), Table 3 gives the sum only
    added_mass:
      X_udot: -0.00136
      Y_vdot: -0.01383
      Y_rdot: 0.0
      N_vdot: 0.0
      N_rdot: 0.0                    # included in yaw_inertia above
    hull:
      X:
        u|u|: -0.001387   # RECONSTRUCTED resistance X = -R' u|u|; FITTED on Table 2 case 3, 1st
                          # point: Re lambda_1,2 = -0.0755 = -R'/(m - X_udot)
        vv: -0.00081      # RECONSTRUCTED X_vv (eq. 30 and App. B carry it); FITTED on Table 1
                          # case 3, 2nd/3rd point y/L = +-0.7131 (refit on it: -0.000811)
        vr: -0.017        # RECONSTRUCTED X_vr = -m: the tables carry no m v r term in surge;
                          # SELECTED (no value tuned) on Table 2 case 3, 2nd/3rd point lambda_3,4
      Y:
        v: -0.01153
        r: 0.00238
        vvv: -0.3005
        vvr: 0.01931      # printed Y_vvr (medium confidence)
        vrr: -0.045       # low confidence; no effect on Tables 1-2
        rrr: 0.0
      N:
        v: -0.007285
        r: -0.00128
        vvv: -0.009669
        vvr: -0.0111      # medium confidence
        vrr: 0.01025      # low confidence; no effect on Tables 1-2
        rrr: 0.0
    propeller:
      # Table 3: Y0 = 7.46e-5, N0 = -1.509e-5. RECONSTRUCTED: Table 1 leaves Y0 out of the
      # static sway balance but keeps a1 = N0 - xp Y0 (eq. 40); the propeller is therefore
      # carried as an effective yaw moment N0 - xp Y0 = -5.2763e-5 and no side force.
      # SELECTED on Table 1 case 6 y/L (with Y0 in sway: -0.147, printed -0.0710); the
      # barge points with a propeller are predictions of this choice.
      Y:
        "0": 0.0
      N:
        "0": -5.2763e-5
hawser:
  law: power
  working_length_m: 58.3875      # lw/L = 1.0 (Table 3)
  breaking_strength_N: 2702295.0 # Sb = 607 500 lbf, polyester (eq. 53)
  p: 176.0                       # eq. (51)
  q: 1.86                        # eq. (52)
terminal: {x_m: 0.0, y_m: 0.0}
current:
  speed_kn: 2.5
  direction_deg: 180.0           # along -x: the terminal is upstream of the vessel
simulation:
  t_end_s: 3405.0                # 75 L/Uc (57 min), the span of the paper's figures
  initial:                       # released at rest from the unstable 1st critical point,
    from_equilibrium: 1          # heading turned 3 deg: attracted by the 2nd (Fig. 2)
    dpsi_deg: 3.0
