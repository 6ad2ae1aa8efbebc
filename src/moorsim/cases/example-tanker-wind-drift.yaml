# Example (not a paper case): the SPM #6 tanker of Bernitsas & Papoulias (1986) in current,
# steady wind and a mean wave drift force, moored by a tabulated load-elongation curve.
# It exercises the wind model of eqs. (18)-(20), the drift force and the table hawser.
# Vessel data as in bernitsas1986-spm6 (see that file for sources and reconstructions).
# Data: Table 3 (prime system), rope constants eqs. (48)-(50); items marked RECONSTRUCTED
# are not printed in the paper but were recovered by reproducing its Tables 1-2
# (shared/data/bernitsas1986/model_equations.md, section 5).
name: example-tanker-wind-drift
description: Example - SPM 6 tanker in current, wind and drift on a tabulated hawser
source: vessel Bernitsas & Papoulias 1986; wind OCIMF 1977 VLCC loaded (see wind)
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
        u|u|: -0.000586   # RECONSTRUCTED resistance R' from Table 1 case 6 (T cos omega)
        vr: -0.0181       # RECONSTRUCTED X_vr = -m: the tables carry no m v r term in surge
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
      Y:
        "0": 0.0
      N:
        "0": -1.7752e-5
hawser:
  law: table
  working_length_m: 58.5
  # the nylon law of the paper (Sb p eps^q with 1.414 Sb, p 9.78, q 1.93) sampled at these
  # strains; between the points a monotone cubic, beyond the last one the end slope
  strain: [0.0, 0.005, 0.01, 0.02, 0.04, 0.06, 0.08, 0.10, 0.15, 0.20]
  tension_N: [0, 1517, 5779, 22023, 83919, 183533, 319776, 491906, 1075818, 1874435]
  breaking_strength_N: 4280985.0
terminal: {x_m: 0.0, y_m: 0.0}
current:
  speed_kn: 2.5
  direction_deg: 180.0
wind:
  speed_mps: 20.0
  direction_deg: 210.0           # blowing towards 210 deg: 30 deg off the current
  air_density_kgpm3: 1.225
  transverse_area_m2: 1000.0     # estimated for a loaded 325 m VLCC (illustrative)
  lateral_area_m2: 3500.0        # estimated: L x freeboard plus superstructure (illustrative)
  coefficients:
    # OCIMF (1977) VLCC loaded, converted to moorsim's convention: angle of attack the
    # wind comes from, counter-clockwise from the bow; Y to port, N bow-to-port about the
    # CG (taken at midship). 0-180 deg: port side as tabulated; 180-360 deg: mirrored.
    attack_deg: [0, 20, 40, 60, 80, 100, 120, 140, 160, 180, 200, 220, 240, 260, 280, 300, 320, 340]
    cx: [-0.95, -0.83, -0.60, -0.34, -0.08, 0.15, 0.28, 0.50, 0.75, 0.76, 0.75, 0.50, 0.28, 0.15, -0.08, -0.34, -0.60, -0.83]
    cy: [0.0, -0.19, -0.42, -0.63, -0.71, -0.72, -0.68, -0.50, -0.28, 0.0, 0.28, 0.50, 0.68, 0.72, 0.71, 0.63, 0.42, 0.19]
    cz: [0.0, 0.017, 0.050, 0.080, 0.103, 0.127, 0.163, 0.160, 0.100, 0.0, -0.100, -0.160, -0.163, -0.127, -0.103, -0.080, -0.050, -0.017]
drift:
  force_N: 150000.0              # illustrative mean wave drift force
  direction_deg: 200.0
  moment_Nm: 0.0
simulation:
  t_end_s: 50000.0
  initial:
    from_equilibrium: 1
    dpsi_deg: 5.0
