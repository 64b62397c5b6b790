# Every parameter, sweep grid, assumed value and tolerance of the reproduction.
# Validated against workflow/schemas/config.schema.yaml before anything runs.

results_dir: results

# A local run starts one pre-imported job server (servorepro.jobserver) that forks a child
# per job, so no job pays the 1-2.5 s of imports; false runs every job in its own process.
# Cluster runs never use it.
job_server: true

# Bounds of the work this config may ask for, checked before anything runs: the values of
# one list, and the cases of one computation (the product of its grids). Raise them for a
# deliberate large run.
limits: {max_points: 500000, max_items: 200}

# 000 池谷・梶井「油圧式ソフトサーボ機構非線形モデルの数値解析」 (NAL TR-462, 1976)
hydraulic:
  # Model treatment used by every target: as_written (the report's model) or relief_clip
  # (P clipped to [-1, 1] by a relief valve, valve input Z clipped to [-1, 1]).
  treatment: as_written
  # Table 1 grid, plus tau 0.6 and 0.8 (used by the text and Table 2).
  grid:
    tau: [0.1, 0.15, 0.2, 0.3, 0.4, 0.6, 0.7, 0.8, 1.0, 1.5, 2.0, 3.0, 4.0, 7.0, 10.0]
    C_L: [0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 7.0, 10.0]
    R_f: [0.0, 0.1, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8, 2.0]
  # Jobs the grid sweep is scattered over (cases i::n, gathered in grid order); raise it on
  # a cluster or for a finer grid.
  sweep_chunks: 1
  # Numerical settings (not from the report): fast grid solver and per-case reference.
  fast: {h_rel: 2.5e-3, eta: 5.0e-2, lock_resolution: 0.05, amp_stop: 1.0e-6, t_max: 2000.0}
  reference: {method: BDF, rtol: 1.0e-10, atol: 1.0e-12, eps_lock: 1.0e-7, amp_stop: 1.0e-7, t_max: 2000.0}
  fig7: {C_L: 0.25, tau: [0.3, 0.8], R_f: [0.0, 0.2, 0.4, 0.6, 1.0], t_end: 8.0}
  fig8: {tau_fixed: [0.3, 0.4, 0.8], C_L_family: [0.25, 0.5, 0.75, 1.0],
         C_L_fixed: [0.25, 0.5, 1.0], tau_family: [0.3, 0.4, 0.6, 0.8]}
  fig9: {C_L: [0.25, 0.5, 1.0], tau: [0.3, 0.4, 0.8], R_f: [0.0, 0.2, 0.4, 0.6, 1.0]}
  # Overshoot criterion of Table 2 and of "no ΔY" in §5.2 (assumption table2_criterion):
  # delta_Y <= delta_y_max, read on the R_f grid that Table 1 prints (= grid.R_f). The
  # cells (tau, C_L) are the at: of the table2.* entries in config/reference/hydraulic.yaml.
  table2: {delta_y_max: 0.03}
  # Section 5 values: every evaluation point is the at: of its reference entry.
  text_values: {}

# 001 平井「非線形要素を持つサーボ機構の振動現象に関する研究」 (1962), chapters 1-5
hirai:
  # 001 平井「非線形要素を持つサーボ機構の振動現象に関する研究」
  ch1_2:
    # Chapter 1, second-order servo with Coulomb friction (normalised, omega = omega_a/omega_0)
    fig1_6: {omega: 2.0, zeta: 0.6, f: 0.2, n_points: 801}        # printed (L265)
    fig1_7:
      zeta: [0.2, 0.4, 0.6, 0.8, 1.0]                             # assumed (a1_fig1_7_zeta)
      omega: {start: 0.1, stop: 10.0, num: 2000}
    fig1_8_9:                                                     # shared by Figs 1.8, 1.9
      zeta: 0.6                                                   # assumed (a1_fig1_8_9_family)
      f: [0.0, 0.1, 0.2, 0.3, 0.4]                                # assumed (a1_fig1_8_9_family)
      omega: {start: 0.1, stop: 5.0, num: 300}
    fig1_10_11:                                                   # theory overlay only
      omega0: 18.8                                                # printed (L367)
      zeta: 0.6                                                   # assumed (rig not given)
      f: [0.0, 0.1, 0.2, 0.3, 0.4]                                # assumed
      omega: {start: 0.1, stop: 5.0, num: 200}
    fig1_14:
      cases: [[0.4, 0.5], [0.4, 1.5]]                             # printed (L470)
      omega: {start: 0.05, stop: 10.0, num: 2000}
    # Chapter 2, relay servo with Coulomb friction (dimensional, rad/s)
    relay: {KM: 50.0, T1: 0.1}                                    # printed (L610)
    fig2_5: {h: 10.0, alpha: {start: 0.0, stop: 0.95, num: 96}}   # alpha = F/M
    fig2_6: {h: 10.0, alpha: 0.2}                                 # printed (L621)
    fig2_8:
      h: 10.0                                                     # printed (L690)
      alpha: [0.0, 0.2, 0.4, 0.6, 0.8]                            # assumed (a2_fig2_8_9_parameters)
      omega: {start: 1.0, stop: 100.0, num: 1200}
    fig2_9:
      h: 0.0                                                      # printed (L697, "k=0")
      alpha: [0.0, 0.2, 0.4, 0.6, 0.8]                            # assumed (a2_fig2_8_9_parameters)
      omega: {start: 1.0, stop: 100.0, num: 400}
    fig2_10: {alpha: 0.1, A: 10.0, omega: 20.0, h: 0.0}           # h assumed (a5_fig2_10_h)
    fig2_11:
      h: 0.0                                                      # printed (L723)
      A: 10.0                                                     # assumed (a2_a6_fig2_11)
      alpha: [0.0, 0.2, 0.4, 0.6, 0.8]                            # assumed (a2_a6_fig2_11)
      omega: {start: 1.0, stop: 1000.0, num: 600}
    stability:
      self_h: 10.0
      self_alpha: [0.1, 0.2, 0.5, 0.9]
      forced:                                                     # [A, omega, alpha, h]
        - [10.0, 20.0, 0.1, 0.0]
        - [10.0, 20.0, 0.1, 10.0]
        - [10.0, 8.0, 0.4, 0.0]
        - [10.0, 5.0, 0.2, 10.0]
    fig2_13:
      h: 10.0                                                     # assumed (a3_fig2_13_14_h)
      alpha: [0.0, 0.2, 0.4, 0.6, 0.8]                            # assumed
      omega: {start: 0.5, stop: 12.0, num: 400}
    fig2_14: {h: 10.0, alpha: {start: 0.0, stop: 0.9, num: 91}}   # h assumed (a3_fig2_13_14_h)
    appendix: {omega0: 1.7, zeta: 0.3, T: 1.3, T1: 0.4, n_points: 201}
  ch3:
    # Chapter 3, Part A: dead time in the electrical part, normalised (3.3)
    zeta: [0.2, 0.4, 0.6, 0.8, 1.0]                               # assumed (ch3_a4_parta_families)
    omega: {start: 0.02, stop: 0.9995, num: 1500}                 # DF frequency grid (0, 1)
    dde: {dt: 0.002, tau_end: 200.0, n_grid: 24, n_pass: 2}       # threshold search (6.1)
    fig3_5: {eps0: 2.0, sim: [[0.4, 1.0], [0.4, 1.5], [0.4, 2.0], [0.2, 1.0]]}  # assumed (ch3_a4_parta_families, ch3_a_sim_points); sim = [zeta, L]
    fig3_6: {zeta: 0.4, eps0: [1.0, 2.0, 3.0], sim: [[1.0, 1.0], [1.0, 1.5]]}   # assumed (ch3_a4_parta_families, ch3_a_sim_points); sim = [eps0, L]
    fig3_10: {zeta: 0.4, L: [0.4, 1.0], x0: 2.0, dtau: 0.2, tau_end: 20.0, dt: 5.0e-4}  # printed (L1188; ch3_c_delta_method_zeta)
    fig3_11: {zeta: 0.4, fk: 0.5, L: 1.0, eps0: 2.0, dtau: 0.2, tau_end: 12.0, dt: 5.0e-4}  # printed (L1207)
    # Part B: relay with switching dead time, dimensional (s, rad/s)
    relay: {KM: 50.0, T1: 0.1, L: 0.05}                           # printed (L1343)
    fig3_16:
      alpha: [0.0, 0.1, 0.2, 0.3, 0.4]                            # assumed (ch3_b2_fig3_16_parameters)
      omega: {start: 0.5, stop: 62.5, num: 1241}
    fig3_17: {A: 10.0, omega: 20.0, alpha: [0.1, 0.4]}            # printed (L1343-1351)
    fig3_19: {A: 10.0, omega: 20.0, alpha: 0.6}                   # printed (L1414-1420)
    L_family: [0.01, 0.02, 0.05, 0.1]                             # assumed (ch3_b3_l_family)
    fig3_20: {alpha_num: 400}
    fig3_21: {L: {start: 0.005, stop: 0.5, num: 100}}
    fig3_22_23: {alpha_num: 60}
    fig3_24: {alpha: 0.1}                                         # printed (L1503-1507)
  ch4_5:
    # Chapter 4, relay + backlash servo (rad/s). KM, T1 printed for Figs 4.4, 4.11, 4.12,
    # 4.20, 4.21 (L1730, L1928, L2060); used for every ch. 4 figure (assumption ch4_a2_KM_T1).
    # Families of b, h, L not printed: assumed (ch4_a2_b_family, ch4_a2_h_values,
    # ch4_a2_L_family). The reference entries are evaluated at their own
    # at: points (config/reference/hirai.yaml).
    motor: {KM: 50.0, T1: 0.1}
    fig4_4: {omega: 5.0, n_points: 401}                           # printed (L1730)
    fig4_6:
      h: 0.0
      L: 0.0
      b: [0.0, 0.5, 1.0, 2.0]                                     # assumed (ch4_a2_b_family)
      omega: {start: 1.0, stop: 40.0, num: 2000}
      A_range: [0.01, 50.0]
    fig4_7:
      h: 2.0                                                      # printed (L1830)
      L: 0.0
      b: [0.0, 0.5, 1.0, 2.0]                                     # assumed (ch4_a2_b_family)
      omega: {start: 1.0, stop: 40.0, num: 2000}
      A_range: [0.01, 50.0]
    fig4_11:
      h: 0.0
      L: 0.2                                                      # printed (L1928)
      b: [0.0, 0.5, 1.0, 2.0]                                     # assumed (ch4_a2_b_family)
      omega: {start: 1.0, stop: 16.0, num: 2000}
      A_range: [0.01, 50.0]
    fig4_12:
      h: 0.0
      L: 0.1                                                      # printed (L1928)
      b: [0.0, 0.5, 1.0, 2.0]                                     # assumed (ch4_a2_b_family)
      omega: {start: 1.0, stop: 32.0, num: 2000}
      A_range: [0.01, 50.0]
    fig4_13:
      h: 0.0
      b: 1.0                                                      # assumed (ch4_a2_L_family)
      L: [0.0, 0.05, 0.1, 0.2]                                    # assumed (ch4_a2_L_family)
      omega: {start: 1.0, stop: 30.0, num: 2000}
      A_range: [0.01, 50.0]
    fig4_14:
      h: 2.0                                                      # assumed (ch4_a2_h_values)
      L: 0.1                                                      # printed (L1963)
      b: [0.0, 0.5, 1.0, 2.0]                                     # assumed (ch4_a2_b_family)
      omega: {start: 1.0, stop: 32.0, num: 2000}
      A_range: [0.01, 50.0]
    fig4_15:
      h: 2.0                                                      # assumed (ch4_a2_h_values)
      L: 0.2                                                      # printed (L1963)
      b: [0.0, 0.5, 1.0, 2.0]                                     # assumed (ch4_a2_b_family)
      omega: {start: 1.0, stop: 16.0, num: 2000}
      A_range: [0.01, 50.0]
    fig4_16:
      h: 2.0                                                      # assumed (ch4_a2_h_values)
      b: 1.0                                                      # assumed (ch4_a2_L_family)
      L: [0.0, 0.05, 0.1, 0.2]                                    # assumed (ch4_a2_L_family)
      omega: {start: 1.0, stop: 30.0, num: 2000}
      A_range: [0.01, 50.0]
    # self-oscillation frequency; check: {label: [b, h, L]}; sim: [b, h, L]
    fig4_8:
      L: 0.0
      h: [0.0, 1.0, 2.0, 5.0]                                     # assumed (ch4_a2_h_values)
      b: {start: 0.0, stop: 3.0, num: 61}
      omega_max: 40.0
      sim: [1.0, 0.0, 0.0]
    fig4_17:
      L: 0.1                                                      # assumed (ch4_a2_L_fig4_17)
      h: [0.0, 1.0, 2.0, 5.0]                                     # assumed (ch4_a2_h_values)
      b: {start: 0.0, stop: 3.0, num: 61}
      omega_max: 16.0
      sim: [1.0, 0.0, 0.1]
    fig4_18:
      h: 2.0                                                      # assumed (ch4_a2_h_values)
      L: [0.0, 0.05, 0.1, 0.2]                                    # assumed (ch4_a2_L_family)
      b: {start: 0.0, stop: 3.0, num: 61}
      omega_max: 20.0
      sim: [1.0, 2.0, 0.05]
    fig4_20:
      b: 1.0                                                      # printed (L2060)
      omega: {start: 8.0, stop: 60.0, num: 600}
      a: {start: 1.0005, stop: 8.0, num: 600}
      omega_marks: [10.0, 12.0, 15.8, 20.0, 25.0, 40.0]
      a_marks: [1.5, 2.0, 3.0, 5.0]
      re_range: [-0.08, 0.0]
      im_range: [-0.06, 0.0]
      # Stability is asserted for every b and with hysteresis (L2070, L2123), no other case
      # printed: the families are ASSUMED (ch4_a18_stability_family), fixed before any
      # result was computed.
      family:
        b: [0.25, 0.5, 1.0, 2.0, 4.0]                             # assumed (ch4_a18_stability_family)
        h: [0.5, 1.0, 2.0]                                        # assumed (ch4_a18_stability_family); grid b x h
        probe: 0.1            # Loeb probes a_P (1 -+ probe k/n_probe), k = 1..n_probe
        n_probe: 5
        sim_start: [0.1, 3.0] # from rest at z = theta = s z_peak (exact cycle): below, above
        sim_periods: 10       # simulated periods (of the exact cycle) per start
        sim_last: 2           # last periods compared
        sim_rtol: 1.0e-04     # converged: last peaks and periods within this of the exact cycle
    fig4_21:
      b: 1.0                                                      # printed (L2113)
      L: 0.1                                                      # printed (L2113)
      omega_p: [8.0, 9.0, 9.6, 11.0, 12.0]
      omega: {start: 6.0, stop: 60.0, num: 600}
      a: {start: 1.0005, stop: 8.0, num: 600}
      omega_marks: [8.0, 9.6, 12.0, 15.0, 20.0]
      a_marks: [2.0, 3.0, 5.0]
      re_range: [-0.12, 0.0]
      im_range: [-0.1, 0.0]
      # The same ASSUMED families (ch4_a18_stability_family) with the printed L = 0.1
      # (L2115, L2123), fixed before any result was computed.
      family:
        b: [0.25, 0.5, 1.0, 2.0, 4.0]                             # assumed (ch4_a18_stability_family)
        h: [0.5, 1.0, 2.0]                                        # assumed (ch4_a18_stability_family); grid b x h
        probe: 0.1            # Loeb probes a_P (1 -+ probe k/n_probe), k = 1..n_probe
        n_probe: 5
        sim_start: [0.1, 3.0] # from rest at z = theta = s z_peak (exact cycle): below, above
        sim_periods: 10       # simulated periods (of the exact cycle) per start
        sim_last: 2           # last periods compared
        sim_rtol: 1.0e-04     # converged: last peaks and periods within this of the exact cycle
    # Chapter 5 section 2 (inertial load): only theta_B printed (L2340, L2344); the rest
    # assumed (assumption ch5_a9_inertial_parameters), labelled on the figures.
    inertial: {zeta: 0.1, m: 1.0, n: 1.0, F_over_K: 0.2, FM_over_K: 0.1}
    fig5_4: {theta_B: 0.5, theta_L0: 2.0, tau_max: 60.0}
    fig5_5: {theta_B: 2.5, theta_L0: 2.0, tau_max: 300.0, tau_plot: 40.0, tau_sim: 300.0,
             theta_L0_all: [0.5, 1.0, 2.0, 4.0]}
    # Chapter 5 section 3 (massless load), normalised T1 = b = 1
    fig5_7:
      k: 7.0                                                      # printed (L2441)
      F_over_KA: 0.2                                              # printed (L2441)
      u: {start: 0.46, stop: 3.0, num: 400}
      delta: {start: 0.0, stop: 0.95, num: 400}
      u_marks: [0.5, 0.75, 1.0, 1.23, 1.5, 2.0, 3.0]
      delta_marks: [0.3, 0.5, 0.745, 0.9]
      re_range: [-5.0, 0.0]
      im_range: [-16.0, 0.0]
    fig5_8:
      F_over_KA: [0.0, 0.1, 0.2, 0.3]                             # assumed (ch5_a16_friction_family)
      u: {start: 0.05, stop: 4.0, num: 1500}
      k_max: 20.0
      a_max: 2.5
    fig5_10:
      u: {start: 0.05, stop: 20.0, num: 400}

# 002 檜崎「安定制御のための一計算法」 (NAL TM-80, 1966), section 3.
rootshift:
  example1:
    # f(x) = x^3 + (-0.26 + K) x^2 + (-0.26 + K/2) x + 0.0013   (eq. 3.3)
    # D rows: [constant, dC_i/dK] for C_1, C_2, C_3
    D: [[-0.26, 1.0], [-0.26, 0.5], [0.0013, 0.0]]
    K0: [0.6]
    shifted_root: 3        # alpha_3 is pushed (1-based root number)
    cases:
      a: {alpha0: [0.10, 0.11, 0.12], increments: [1.0e-2, 1.0e-3, 1.0e-4, 1.0e-4, 0, 0, 0, 0]}
      b: {alpha0: [0.25, 0.24, 0.23], increments: [1.0e-2, 1.0e-3, 1.0e-4, 1.0e-4, 0, 0, 0, 0]}
      c: {alpha0: [0.050, 0.051, 0.052], increments: [1.0e-2, 1.0e-3, 1.0e-4, 0, 0, 0]}
      d: {alpha0: [0.10, 0.11, 0.12],
          increments: ["±1e-2", "±1e-2", "±1e-3", 1.0e-4, "±1e-4", "±1e-4", 0, 0, 0]}
      e: {alpha0: [0.10, 0.11, 0.12],
          increments: ["±1e-2", "±1e-2", 1.0e-3, "±1e-3", "±1e-4", "±1e-4", "±1e-5", "±1e-5",
                       0, 0]}
      f: {alpha0: [0.10, 0.11, 0.12],
          increments: ["±1e-2", "±1e-2", "±1e-2", "±1e-3", "±1e-3", "±1e-3", "±1e-4", 1.0e-4,
                       "±1e-5", "±1e-5"]}
  example2:
    # f(x) = x^3 + (2 + K1/2 + K2/2) x^2 + (3 + K1/2 + K2) x + 0.021   (eq. 3.5)
    D: [[2.0, 0.5, 0.5], [3.0, 0.5, 1.0], [0.021, 0.0, 0.0]]
    K0: [-0.88, -2.57]
    # alpha_A = a1 + j a4, alpha_B = a2 + j a5, alpha_C = a3 (eq. 3.6)
    alpha0_real: [0.100, 0.101, 0.102]
    alpha0_imag: [0.103, -0.104, 0.0]
    steps: 10              # j delta_1 = 10^-(j+1), j = 1..steps (the paper does not say how many)
  basin:
    # Convergence-basin map of case (a)'s schedule: initial guesses alpha1_0, alpha2_0 on a
    # grid, alpha3_0 = 0.12, K0 = 0.6; compared with least squares on the full system.
    alpha1: {start: 0.0, stop: 0.3, num: 61}
    alpha2: {start: 0.0, stop: 0.3, num: 61}
    alpha3_0: 0.12
    residual_tol: 1.0e-10   # max |g_i| (and coefficient residual) counted as converged

# 003 柳原「サーボ機構の Sensitivity 設計法 (第1報)」
sensitivity:
  xi0: 0.5                 # damping of the dominant pair (section 3-1, 4)
  # Section 4 examples, as printed. omega_0 = P / P' (= 25 rad/s for both); the printed
  # K1' = 0.016 is inconsistent with K1/omega_0^2 = 0.16 (recorded in the reference file).
  examples:
    ex1: {K1: 100.0, P: 10.0, P_prime: 0.4, K1_prime: 0.016, KVN: 1.2}
    ex2: {K1: 100.0, P: 20.0, P_prime: 0.8, K1_prime: 0.016, KVN: 1.2}
  fd_rel_step: 1.0e-5      # central-difference step dP'/P' for the sensitivity cross-checks
  frequency:               # normalised w' grid bracketing the peak of |S(jw')| (Ms)
    log10_min: -3.0
    log10_max: 3.0
    num: 4000
  fig4:
    # "KVN = 1.2 内外": family not printed (assumed), with 0.9/1.1 next to the boundary 1.
    # The claim predicates (KVN, P' range, thresholds) are the at: of the fig4.* entries.
    KVN: [0.6, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4]
    P_prime_grid: {start: 0.01, stop: 2.0, num: 200}
  transient:
    P_factors: [0.9, 1.0, 1.1]   # drawn: plant pole P -> factor * P, compensator fixed (assumed)
    t_end: 30.0                  # normalised time t' = omega_0 t
    num: 3001
    rise_levels: [0.1, 0.9]
    settling_band: 0.02          # drawn; the entries carry their own band and bound in at:

# 004 谷藤・永江「鉄道車両のアクティブ制振 … H∞制御則」 (JSME C 62-602, 1996)
railway:
  # Vehicle of section 2.2 as printed (SI units; b = half of the printed 2b = 0.400 m).
  vehicle: {m1: 30.0, m2: 30.2, I: 1.04, kL1: 2.30e+5, kL2: 1.80e+4, kV2: 1.06e+4,
            b: 0.200, h1: 0.169, h2: 0.200, As: 1.25e-4, rP: 1.27e+11}
  # Weights: eqs 10-15 are lost in the OCR; every value but roll_factor (printed 20x) and
  # bogie (eq 16, 1e-8) is assumed (reference file, assumptions). W_u gain: calibrated so
  # that the type-2 central controller loses stability at gamma = 95 (the threshold
  # scales exactly as 1/gain; entry fig5.type2_threshold is a calibration).
  weights:
    corner_hz: {A: 3.0, B: 15.0}
    roll_factor: 20.0
    bogie: 1.0e-8
    W_u: {gain: 1.661e-4, zero_hz: 8.0, pole_hz: 0.5, order: 2}
    # Fictitious measurement disturbance (eq 9): printed for y2 only (section 3.1), so the
    # as-printed types 3/4 have none (D21 = 0, singular: designed by the LMI synthesis).
    noise: {y2: [1.0, 0.1], y3: []}
    # Assumption variant: the regularised Riccati design of types 3/4 with d = eps * shape
    # on y3 (eps = 1e-3 was the old primary design); eps_study shows eps -> 0 (Table 2).
    y3_variant: {shape: [1.0, 1.0, 0.1], eps: 1.0e-3,
                 eps_study: [1.0e-1, 1.0e-2, 1.0e-3, 1.0e-4, 1.0e-5, 1.0e-6]}
  backoff: 1.01              # central controller at 1.01 x the optimal level (assumed)
  design_gamma: {type1: 150.0, type2: 95.0, type3: 75.0, type4: 40.0}   # Table 2
  frequency_hz: {start: 1.0, stop: 40.0, num: 600}   # Figs 6-8 axis (1-40 Hz, geometric)
  fig4: {gamma: 50.0, frequency_hz: {start: 0.1, stop: 100.0, num: 600}}
  # Band between the two natural frequencies (2.2, 11.8 Hz) where W_yB should help
  # ("中間周波数領域"); chosen before the responses were computed.
  # The experiments of Fig. 6 ran at 5 ms sampling (4.1.2: 「サンプリング周期は5msとし」):
  # the sampled-data loops are drawn beside the continuous ones.
  fig6: {mid_band_hz: [3.0, 10.0], sampling_ms: 5.0}
  fig9: {flat_range: [0.6, 1.66]}   # the experimental range 30.2/50.2 .. 50.2/30.2
  # Shared gamma sweep (Figs 5, 7, Table 2): types 2 and 4, log grid on [1, 200].
  gamma_sweep: {gamma: {start: 1.0, stop: 200.0, num: 24}, types: [2, 4]}
  # Syntheses drawn: the Riccati central controller (the paper's method) and, when listed,
  # the LMI controller beside it.
  methods: [riccati, lmi]
  sampling:
    periods_ms: [1.0, 5.0]
    methods: [tustin, zoh]
    delays: [false, true]
    # The DSP implementation is not described: the variant drawn and checked in Figs 6-8
    # (all variants are reported in Fig. 7); must be one of methods x delays.
    reference: {method: tustin, delay: true}
    fig7: {type: 4, gamma_5ms: 40.0, gamma_1ms: 10.0}
  mass:
    roll_inertia: fixed      # I kept at 1.04 kg m^2 when m2 varies (assumed; 'scaled' noted)
    type: 4
    gamma: 10.0
    sampling_ms: 1.0         # Fig. 8 experiments: 「サンプリング周期は1 ms(γ=10)」 (4.2)
    design_m2: [30.2, 50.2]
    fig8_m2: [30.2, 40.2, 50.2]
    ratio: {start: 0.2, stop: 4.0, num: 77}   # geometric
    range_search: {lo: 0.05, hi: 10.0}
  # Beyond the paper: one factor at a time (type-2 threshold and type-4 limit).
  weight_study:
    roll_factor: [10.0, 40.0]
    corner_B_hz: [10.0, 20.0]
    W_u_shapes: [[2.0, 0.1]]      # (zero, pole) [Hz]; the variant of study.wu_variant_type4_limit
    noise_scale: [0.1, 10.0]
    backoff: [1.001, 1.1]
    grid: {start: 0.1, stop: 1000.0, num: 9}   # gamma, geometric
    xtol: 2.0e-2
  lqg:                       # ref (4) not available: own tuning (assumed)
    measured: y3
    rho: 1.0e-6
    roll_factor: 20.0
    w_intensity: 1.0
    v_intensity: [1.0e-4, 1.0e-4, 1.0e-4]
