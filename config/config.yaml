# Every parameter, sweep grid, assumed value and tolerance of the reproduction.
# Validated against workflow/schemas/config.schema.yaml before anything runs.

results_dir: results

# 000 池谷・梶井「油圧式ソフトサーボ機構非線形モデルの数値解析」 (NAL TR-462, 1976)
hydraulic: {}

# 001 平井「非線形要素を持つサーボ機構の振動現象に関する研究」 (1962), chapters 1-5
hirai:
  # 001 平井「非線形要素を持つサーボ機構の振動現象に関する研究」 (spec shared/spec/001_*.md)
  ch1_2:
    # Chapter 1, second-order servo with Coulomb friction (normalised, omega = omega_a/omega_0)
    fig1_6: {omega: 2.0, zeta: 0.6, f: 0.2, n_points: 801}        # printed (L265)
    fig1_7:
      zeta: [0.2, 0.4, 0.6, 0.8, 1.0]                             # assumed (A1)
      omega: {start: 0.1, stop: 10.0, num: 2000}
    fig1_8_9:                                                     # shared by Figs 1.8, 1.9
      zeta: 0.6                                                   # assumed (A1)
      f: [0.0, 0.1, 0.2, 0.3, 0.4]                                # assumed (A1)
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
      alpha: [0.0, 0.2, 0.4, 0.6, 0.8]                            # assumed (A2)
      omega: {start: 1.0, stop: 100.0, num: 1200}
    fig2_9:
      h: 0.0                                                      # printed (L697, "k=0")
      alpha: [0.0, 0.2, 0.4, 0.6, 0.8]                            # assumed (A2)
      omega: {start: 1.0, stop: 100.0, num: 400}
    fig2_10: {alpha: 0.1, A: 10.0, omega: 20.0, h: 0.0}           # h assumed (A5)
    fig2_11:
      h: 0.0                                                      # printed (L723)
      A: 10.0                                                     # assumed (A2)
      alpha: [0.0, 0.2, 0.4, 0.6, 0.8]                            # assumed (A2)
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
      h: 10.0                                                     # assumed (A3)
      alpha: [0.0, 0.2, 0.4, 0.6, 0.8]                            # assumed
      omega: {start: 0.5, stop: 12.0, num: 400}
    fig2_14: {h: 10.0, alpha: {start: 0.0, stop: 0.9, num: 91}}   # h assumed (A3)
    appendix: {omega0: 1.7, zeta: 0.3, T: 1.3, T1: 0.4, n_points: 201}

# 002 檜崎「安定制御のための一計算法」 (NAL TM-80, 1966), section 3.
rootshift:
  example1:
    # f(x) = x^3 + (-0.26 + K) x^2 + (-0.26 + K/2) x + 0.0013   (eq. 3.3)
    # D rows: [constant, dC_i/dK] for C_1, C_2, C_3
    D: [[-0.26, 1.0], [-0.26, 0.5], [0.0013, 0.0]]
    K0: [0.6]
    shifted_root: 3        # alpha_3 is pushed (1-based root number)
    region: [0.12, 0.133]  # desired region of alpha_3 printed for case (a)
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
    KVN: [0.6, 0.8, 1.0, 1.2, 1.4]             # "KVN = 1.2 内外": family not printed (assumed)
    P_prime_grid: {start: 0.01, stop: 2.0, num: 200}
    claim_range: [0.0, 1.0]  # P' interval (P < omega_0, the examples' regime) of the predicate
    flat_max_spread: 0.10    # "nearly constant": (max-min)/mean <= 10 % (within +-5 % of mean)
    strong_min_spread: 0.20  # "varies strongly": (max-min)/mean >= 20 % (twice the flat bound)
  transient:
    P_factors: [0.9, 1.0, 1.1]   # plant pole P -> factor * P, compensator fixed (assumed +-10 %)
    claim_factor: 1.1            # perturbation the printed claim is evaluated at
    t_end: 30.0                  # normalised time t' = omega_0 t
    num: 3001
    rise_levels: [0.1, 0.9]
    settling_band: 0.02
    settling_max_rel_change: 0.10  # "hardly changes": |dt_s|/t_s <= |dP|/P (= 10 %)

# 004 谷藤・永江「鉄道車両のアクティブ制振 … H∞制御則」 (JSME C 62-602, 1996)
railway: {}
