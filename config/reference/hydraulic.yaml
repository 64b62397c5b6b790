# Digitized reference data of 000 池谷・梶井「油圧式ソフトサーボ機構非線形モデルの数値解析」
# NAL TR-462 (1976). Figs 7-9 are lost; what is checked are the numbers of §5.1/§5.2, the
# 16 cells of Table 2 (on the R_f grid 表1 prints), the statements of §5.1-§5.3 as
# predicates, and derived cross-checks (solvers against each other, counts of an earlier
# independent reproduction). Everything else printed is under not_carried.
doc: hydraulic
seed: 000_bd3a6df4a22966c3.txt

corrections:
  - id: eq17_acceleration
    targets: [hydraulic_table1, hydraulic_fig7, hydraulic_fig8, hydraulic_fig9, hydraulic_table2, hydraulic_text_values]
    where: "§3.2, eq (17)"
    printed: "Ẏ = X sqrt(1 - C_L Ẏ sgn X)"
    corrected: "Ẏ = X sqrt(1 - C_L Ÿ sgn X)  (C_L times the acceleration d²Y/dT²)"
    reason: >-
      Eq (10), which (17) non-dimensionalises, has m/(a p_S) times the acceleration ÿ
      (eq 8: a p_L = m ÿ), and C_L (eq 18) is exactly that coefficient after scaling ÿ by
      k_S² k_a k_fy/z_0. The literal reading contradicts the initial state (19) (Ẏ = 1 at
      X = 1 would need C_L = 0; it gives Ẏ = 0.883, 0.781, 0.618 for C_L = 0.25, 0.5, 1).
    effect: "Defines the model of every computed target."
  - id: eq2_sign
    targets: [hydraulic_table1]
    where: "§3.1, eq (2), last line"
    printed: "k_a c - k_a k_fy (y - r_f ẏ)"
    corrected: "k_a c - k_a k_fy (y + r_f ẏ)"
    reason: "The line above is k_a (c - k_fy y - k_fv ẏ) with r_f = k_fv/k_fy; (13) has Z = I - Y - R_f Ẏ."
    effect: "None on the numbers (the model uses (13)); matters for the conversion functions."

assumptions:
  - id: signed_orifice
    targets: [hydraulic_table1, hydraulic_fig7, hydraulic_fig8, hydraulic_fig9, hydraulic_table2, hydraulic_text_values]
    parameter: "explicit form of eq (17)"
    value: "C_L dV/dT = sgn X - V|V|/X^2 (signed orifice law)"
    reason: >-
      Solving (17) for the acceleration by squaring loses the sign of V and adds a spurious
      runaway branch; the signed form is eq (6) with (4) and (8) (flow direction follows the
      pressure drop). Identical to (17) wherever (17) has a real solution, so it decides no
      entry (the squared form is not another reading of (17) but a different equation).
    decides: []
  - id: shock_acceleration
    targets: [hydraulic_table1, hydraulic_fig8, hydraulic_text_values]
    parameter: "G"
    value: "max |d²Y/dT²| over the whole braking transient from eq (19) to settling, including both one-sided limits at every lock crossing"
    reason: "symbol table (G = |Ÿ|max, line 92 「G = |Ÿ|max」) and the footnote of ch. 2 (line 231 「系の全挙動間に現われるものの絶対値の最大値」)"
    decides: [fig8.g_decreases_with_rf, fig8.g_decreases_with_tau, fig8.g_increases_with_cl,
              fig8.g_tau_decrease_saturates, text.ratio_rf, text.ratio_tau, text.ratio_cl,
              text.s53_g_grows_with_cl, text.s53_g_falls_with_tau, text.s53_g_falls_with_rf]
  - id: fig8_families
    targets: [hydraulic_fig8]
    parameter: "curve families of Fig. 8 (the figure is lost; only the panel captions remain)"
    value: "(a) τ = 0.3, 0.4, 0.8 (captions), family C_L = 0.25, 0.5, 0.75, 1.0; (b) C_L = 0.25, 0.5, 1.0 (captions), family τ = 0.3, 0.4, 0.6, 0.8; R_f on the 表1 grid (config fig8)"
    reason: >-
      The families are not printed: the Table 2 columns (C_L) and rows (τ) are used, the
      range the §5.1 ratios speak of (τ 0.3-0.8, C_L 0.25-1.0).
    decides: [fig8.g_decreases_with_rf, fig8.g_decreases_with_tau, fig8.g_increases_with_cl]
    readings: >-
      Over the whole 表1 grid instead, G is not monotone in τ (text.s53_g_falls_with_tau:
      discrepancy) nor in C_L at τ 0.1/0.15 (text.s53_g_grows_with_cl: discrepancy); G
      falls with R_f everywhere (text.s53_g_falls_with_rf).
  - id: ratio_fixed_values
    targets: [hydraulic_text_values, hydraulic_fig8]
    parameter: "fixed parameters of the §5.1 ratios"
    value: "τ = 0.3, C_L = 0.25, R_f = 0 for the parameters not varied (the entries' at:)"
    reason: >-
      Not printed. Chosen before computing: the first panel of Fig. 8 (τ = 0.3, the
      smallest C_L of the figure) and R_f = 0 (no velocity feedback). The spread over the
      other grid values is reported in each entry's note.
    decides: [text.ratio_rf, text.ratio_tau, text.ratio_cl, fig8.g_tau_decrease_saturates]
    readings: >-
      Underdetermined: the τ ratio 0.83 is met (within 0.005) at C_L 0.25 with R_f 0.3 or 0.4
      (0.826, 0.833), at C_L 0.5 with R_f 0.2 (0.833) and at C_L 0.75 with R_f 0 (0.826); the
      C_L ratio 1.25 lies between R_f 0 and 0.1 at τ 0.4 (1.263, 1.240) and is met at τ 0.8 with
      R_f 0.3 (1.254); the R_f ratio is 0.54-0.65 over τ 0.3-0.8 and C_L 0.25-1.0. Three fixed
      points of the grid meet all three printed ratios to half a unit of their last printed
      digit: (τ 0.6, C_L 0.5, R_f 0.2), (τ 0.7, C_L 0.25, R_f 0.3), (τ 0.8, C_L 0.25, R_f 0.3)
      (entry text.ratios_consistent_points); picking one of them now would be a calibration, so
      the point chosen before computing stays. The saturation of the τ effect holds at C_L 0.25
      but not at C_L >= 0.75 (note of fig8.g_tau_decrease_saturates).
  - id: overshoot_tau
    targets: [hydraulic_text_values]
    parameter: "τ of the §5.2 overshoots"
    value: "0.6 (and 0.8, the τ of the nearby Fig. 9 panels, reported as well)"
    reason: >-
      The text gives no τ. The Fig. 9 panels are τ = 0.3, 0.4, 0.8, where R_f = 0 gives
      0.0028/0.0355/0.232 (C_L 0.25) and 0.021/0.076/0.300 (C_L 1.0): no panel gives 0.13
      or 0.19. τ = 0.6 (a Table 2 row) reproduces 0.13, so the 0.13 entry is a calibration
      (it fixes τ) and 0.19 at the same τ is the prediction.
    decides: [text.overshoot_cl025_tau06, text.overshoot_cl1_tau06, text.overshoot_cl025_tau08,
              text.overshoot_cl1_tau08]
    readings: "τ = 0.4 (0.036, 0.076), 0.6 (0.133, 0.192), 0.7 (0.183, 0.247), 0.8 (0.232, 0.300) at C_L 0.25, 1.0, R_f 0"
  - id: table2_criterion
    targets: [hydraulic_table2, hydraulic_fig9]
    parameter: "overshoot criterion of Table 2 (and of 'no ΔY' in §5.2)"
    value: "Delta Y <= 0.03 (a visibility threshold), read on the R_f grid that 表1 prints (0.0-0.4 in steps of 0.1, then 0.6-2.0 in steps of 0.2)"
    reason: >-
      The report says only ΔY を生じない. Exactly no overshoot is reached only at
      R_f >= 2 sqrt(τ) - 1 (the linear tail oscillates otherwise), independent of C_L, which
      the printed table is not. The threshold 0.03 comes from an earlier independent analysis
      of ours; it was found on an R_f
      grid of step 0.2 inferred from the printed answers (14 of 16 cells), a grid that
      contradicts 表1 (lines 442–447; its R_f row, line 447 「位置、速度フィードバック比」) and is withdrawn. It is kept unchanged on the 表1 grid,
      because re-choosing a threshold now, with the results known, would be tuning.
    decides: [table2.tau03_cl025, table2.tau03_cl05, table2.tau03_cl075, table2.tau03_cl1,
              table2.tau04_cl025, table2.tau04_cl05, table2.tau04_cl075, table2.tau04_cl1,
              table2.tau06_cl025, table2.tau06_cl05, table2.tau06_cl075, table2.tau06_cl1,
              table2.tau08_cl025, table2.tau08_cl05, table2.tau08_cl075, table2.tau08_cl1,
              table2.cells_matching, table2.hard_servo_tau_threshold,
              fig9.small_cl_tau_no_visible_overshoot, fig9.larger_cl_no_visible_overshoot,
              fig9.large_tau_overshoots]
    readings: >-
      On the 表1 grid: ΔY = 0 (any overshoot) matches 0 of 16 cells (and makes the two
      fig9 "no ΔY" claims fail: ΔY 0.0028 and 0.021 at R_f 0); ΔY <= 0.005 (below the
      report's printed resolution of ΔY, 0.01) 8 cells; <= 0.01 11; <= 0.03 8; the best
      single threshold 12 cells (table2.best_threshold_cells, t in [0.0064, 0.0092) or
      [0.0127, 0.0140)), which then fails fig9.larger_cl_no_visible_overshoot (0.021). On the withdrawn 0.2 grid:
      0.03 gives 14 cells, 0.046 15. No single threshold reproduces all 16 cells on either
      grid.

entries:
  # ---------------------------------------------------------------- 表1 (sweep)
  - id: table1.n_runs
    target: hydraulic_table1
    quantity: "number of runs of the grid (13 τ of 表1 + 0.6, 0.8) x 12 C_L x 13 R_f"
    value: 2340
    compare: eq
    source:
      where: '表1 (lines 442-447): τ 0.1~10 [13 values], C_L 0.25~10 [12 values], R_f 0.0~2.0 [0.1 steps to 0.4, then 0.2]; τ 0.6, 0.8 (not in 表1) from 表2 and the captions'
    kind: derived
    note: "the grid read back (an input): derived"
  - id: table1.all_settled
    target: hydraulic_table1
    quantity: "every run of the grid settles (amplitude below the stop level) within the time limit"
    value: true
    source:
      where: §4.1
      line: 430
      quote: シリンダはこの Y = -1 - R_f, Ẏ = 1 を初期値として Ẏ の変化(減速)が始まり、Y = 0, Ẏ = 0 に整定する
      more:
        - line: 461
          quote: Y = -1 - R_f, Ẏ = 1 からスタートして、Y = 0, Ẏ = 0 に収斂、整定するに至る
      paraphrase: "from Y = -1 - R_f, Ẏ = 1 the cylinder decelerates and settles at Y = 0, Ẏ = 0"
    kind: claim
    note: >-
      Not by construction: the stop rule needs the amplitude to fall below 1e-6 before
      T = 2000; the relief-clip variant without valve saturation grows without bound in
      149 runs (counted by an earlier independent reproduction of the grid).
  - id: table1.n_cavitating
    target: hydraulic_table1
    quantity: "runs with max |P| > 1 (a chamber below zero pressure), model as written"
    value: 1294
    compare: eq
    source:
      where: 'count of an earlier independent reproduction of the 表1 grid: 1294 of the 2340 runs; against assumption iv of §3.1 (line 265 「キャビテーションを生ずることもない」)'
    kind: derived
  - id: table1.n_resaturating
    target: hydraulic_table1
    quantity: "runs in which the valve input leaves [-1, 1] again (max |Z| > 1), model as written"
    value: 444
    compare: eq
    source:
      where: 'count of an earlier independent reproduction of the 表1 grid: valve re-saturation in 444 runs'
    kind: derived
  # ---------------------------------------------------------------- 図7
  - id: fig7.z0_is_one
    target: hydraulic_fig7
    quantity: "max |Z(0) - 1| over the plotted runs"
    value: 1.0e-12
    compare: le
    tolerance_reason: "eq (19) gives Z = 1 exactly; float rounding only"
    source:
      where: 'eq (19), line 414: Z = 1, X = 1, Ẋ = 0, Y = -1 - R_f, Ẏ = 1, Ÿ = 0 (the input read back)'
    kind: derived
  - id: fig7.acc0_is_zero
    target: hydraulic_fig7
    quantity: "max |d²Y/dT²(0)| over the plotted runs"
    value: 1.0e-9
    compare: le
    tolerance_reason: "eq (19) gives Ÿ = 0 exactly at X = V = 1; float rounding only"
    source:
      where: 'eq (19), line 414: Ÿ = 0 (the input read back)'
    kind: derived
  - id: fig7.settled
    target: hydraulic_fig7
    quantity: "every run plotted (reference solver) settles"
    value: true
    source:
      where: 'project cross-check: the reference solver settles too; the claim of line 430 「Y = 0, Ẏ = 0 に整定する」 is carried by table1.all_settled'
    kind: derived
  - id: fig7.fast_vs_reference_g
    target: hydraulic_fig7
    quantity: "max relative difference of G, fast grid solver (sweep) vs reference solver"
    value: 1.0e-4
    compare: le
    tolerance_reason: "the accuracy required of the fast solver (worst case 1e-4 relative)"
    source:
      where: project cross-check of the fast grid solver against the reference solver
    kind: derived
  # ---------------------------------------------------------------- 図8
  - id: fig8.g_decreases_with_rf
    target: hydraulic_fig8
    quantity: "G strictly decreasing in R_f on every curve of Fig. 8(a)"
    value: true
    source:
      where: §5.1
      line: 455
      quote: R_f を増加すると G が次第に小さくなり
    kind: claim
  - id: fig8.g_decreases_with_tau
    target: hydraulic_fig8
    quantity: "G strictly decreasing in τ at every R_f and C_L of Fig. 8(b)"
    value: true
    source:
      where: §5.1
      line: 455
      quote: 又サーボ弁時定数 τ を大きくしても G は小さくなる
    kind: claim
    expect: discrepancy
    explanation: >-
      Holds on every Fig. 8(b) curve except one point: at C_L = 1.0, R_f = 2.0,
      G(τ 0.3) = 0.38582 < G(τ 0.4) = 0.38602 (reference solver 0.385823 / 0.386023, so a
      real 5e-4 rise, 50x the solver error), then decreasing. The predicate (strict
      monotonicity at every plotted point) was fixed before computing. Over the whole 表1
      grid the claim fails widely (text.s53_g_falls_with_tau).
  - id: fig8.g_increases_with_cl
    target: hydraulic_fig8
    quantity: "G strictly increasing in C_L at every R_f and τ of Fig. 8(a)"
    value: true
    source:
      where: §5.1
      line: 455
      quote: 逆に負荷係数 C_L を増加すると当然予想されるように G が大きくなり
    kind: claim
  - id: fig8.g_tau_decrease_saturates
    target: hydraulic_fig8
    quantity: "-dG/dτ positive and strictly shrinking from one τ interval to the next, τ = 0.3, 0.4, 0.6, 0.7, 0.8, at the point of the τ ratio"
    at: {tau: [0.3, 0.4, 0.6, 0.7, 0.8], C_L: 0.25, R_f: 0.0}
    value: true
    source:
      where: §5.1
      line: 455
      quote: この場合に G_{τ} = 0.8 / G_{τ} = 0.3 は約0.83とその変化は比較的小さく、しかもその低下傾向は次第に飽和しかけることが示される
      reading: "G_{τ=0.8}/G_{τ=0.3} ≈ 0.83"
      paraphrase: "in this case the decrease of G with τ is small and gradually saturates"
    kind: claim
    note: >-
      "in this case" = the point of text.ratio_tau (assumption ratio_fixed_values). The
      strict inequality needs no threshold (the slopes differ by far more than the solver
      error). At C_L >= 0.75 the decrease per unit τ grows from (0.3, 0.4) to (0.4, 0.8)
      instead, at most R_f (27 of 52 Fig. 8(a) points).
  # ---------------------------------------------------------------- 図9
  - id: fig9.small_cl_tau_no_visible_overshoot
    target: hydraulic_fig9
    quantity: "largest Delta Y over the 表1 R_f grid at C_L = 0.25, τ = 0.3"
    at: {tau: 0.3, C_L: [0.25]}
    value: 0.03
    compare: le
    tolerance_reason: >-
      the 'no ΔY' criterion of Table 2 (assumption table2_criterion); the exact overshoot is not
      zero (0.0028 at R_f = 0), so the literal reading ΔY = 0 fails
    source:
      where: §5.2
      line: 463
      quote: C_L, τ が共に小さければ、各軌道は殆んど直線になっており、ΔY を生ずることなくおだやかにシリンダが整定することが判る
    kind: claim
  - id: fig9.larger_cl_no_overshoot
    target: hydraulic_fig9
    quantity: "largest Delta Y over the 表1 R_f grid at τ = 0.3, C_L = 0.5 and 1.0 (panels b,i and c,i)"
    at: {tau: 0.3, C_L: [0.5, 1.0]}
    value: 0.005
    compare: le
    tolerance_reason: >-
      'ΔY は生じない' at the report's own resolution: it prints ΔY to two decimals (0.13, 0.19 on the
      same line), so no ΔY is a ΔY that prints as 0.00, below half a unit of that digit; the
      literal ΔY = 0 is stricter still
    source:
      where: §5.2
      line: 463
      quote: ここで C_L を大きくしても ΔY は生じないが
    kind: claim
    expect: discrepancy
    explanation: >-
      The claim as printed fails: ΔY = 0.021 at C_L 1.0, R_f 0 (0.0064 at C_L 0.5), which
      the report would print as 0.02; the literal reading, exactly zero overshoot, fails
      too (ΔY > 0 at R_f 0 for every C_L of the panels). Likely cause: the claim
      is read off the Fig. 9 phase plane, where 0.021 is a small excursion past Y = 0. It
      holds only under the visibility criterion ΔY <= 0.03 of assumption table2_criterion
      (fig9.larger_cl_no_visible_overshoot, a derived entry, not agreement).
  - id: fig9.larger_cl_no_visible_overshoot
    target: hydraulic_fig9
    quantity: "largest Delta Y over the 表1 R_f grid at τ = 0.3, C_L = 0.5 and 1.0 (panels b,i and c,i)"
    at: {tau: 0.3, C_L: [0.5, 1.0]}
    value: 0.03
    compare: le
    tolerance_reason: >-
      the visibility criterion of Table 2 (assumption table2_criterion), the weaker reading
      of the claim fig9.larger_cl_no_overshoot, which fails as printed
    source:
      where: §5.2
      line: 463
      quote: ここで C_L を大きくしても ΔY は生じないが
    kind: derived
    note: >-
      Derived, not agreement with the report: the printed claim (no ΔY) fails at the
      report's resolution and literally (fig9.larger_cl_no_overshoot, discrepancy); only
      this weakened statement, with a threshold fixed for Table 2, passes.
  - id: fig9.large_tau_overshoots
    target: hydraulic_fig9
    quantity: "Delta Y at C_L = 0.25, τ = 0.8, R_f = 0"
    at: {tau: 0.8, C_L: 0.25, R_f: 0.0}
    value: 0.03
    compare: ge
    tolerance_reason: "the visibility criterion of Table 2 (assumption table2_criterion); 0.232, far above any of its readings"
    source:
      where: §5.2
      line: 463
      quote: 又 τ を大きくすれば、C_L が小さくても R_f が小さい場合には ΔY を生ずる
    kind: claim
  - id: fig9.overshoot_decreases_with_rf
    target: hydraulic_fig9
    quantity: "on the large-τ panels (C_L 0.25 and 1.0, τ 0.8), Delta Y strictly decreasing over the 表1 R_f grid until it is zero, then zero; at least 3 positive values per panel"
    at: {panels: [[0.25, 0.8], [1.0, 0.8]], min_positive: 3}
    value: true
    source:
      where: §5.2
      line: 463
      quote: しかし R_f を大きくすればダンピングが利いて軌道の変化は次第におだやかになる
      more:
        - line: 463
          quote: ここでも R_f を大きくすれば系の挙動は格段におだやかになる
    kind: claim
    note: >-
      Evaluated on the two panels the two sentences speak of (τ large), each with 6
      positive ΔY values on the 表1 grid, so the test can fail (the earlier version ran on
      every panel and passed vacuously where at most one ΔY was positive). A panel with
      fewer than min_positive positive values makes the entry fail rather than pass.
  - id: fig9.overshoot_grows_with_cl_tau
    target: hydraulic_fig9
    quantity: "ΔY(C_L 1.0, τ 0.8) - ΔY(C_L 0.25, τ 0.8) at R_f = 0"
    at: {from: {tau: 0.8, C_L: 0.25}, to: {tau: 0.8, C_L: 1.0}, R_f: 0.0}
    value: 1.0e-4
    compare: ge
    tolerance_reason: "a rise larger than the sweep's ΔY accuracy (1e-4, fast vs reference) is real"
    source:
      where: §5.2
      line: 463
      quote: 更に C_L, τ を共に大きくすれば、Ẏ の変化は極めて顕著になり、ΔY も著るしくなる
    kind: claim
  - id: fig9.fast_vs_reference_dy
    target: hydraulic_fig9
    quantity: "max |Delta Y(fast sweep) - Delta Y(reference)| over the plotted runs"
    value: 1.0e-4
    compare: le
    tolerance_reason: "a tenth of the last printed digit of the §5.2 overshoots (0.01)"
    source:
      where: project cross-check of the fast grid solver against the reference solver
    kind: derived
  # ---------------------------------------------------------------- §5.1 / §5.2 / §5.3
  - id: text.ratio_rf
    target: hydraulic_text_values
    quantity: "G(R_f = 1.0) / G(R_f = 0.0) at τ = 0.3, C_L = 0.25"
    at: {check: ratio, vary: R_f, pair: [0.0, 1.0], tau: 0.3, C_L: 0.25, spread_over: tau}
    value: 0.6
    tolerance: {abs: 0.05}
    tolerance_reason: "約0.6: one printed digit, half a unit of it"
    source:
      where: §5.1
      line: 455
      quote: 比 G_{R_f} = 1.0 / G_{R_f} = 0.0 は約0.6に低下する
      reading: "G_{R_f=1.0}/G_{R_f=0.0} ≈ 0.6"
    kind: text
  - id: text.ratio_tau
    target: hydraulic_text_values
    quantity: "G(τ = 0.8) / G(τ = 0.3) at C_L = 0.25, R_f = 0"
    at: {check: ratio, vary: tau, pair: [0.3, 0.8], C_L: 0.25, R_f: 0.0, spread_over: R_f}
    value: 0.83
    tolerance: {abs: 0.005}
    tolerance_reason: "約0.83: two printed digits, half a unit of the last"
    source:
      where: §5.1
      line: 455
      quote: G_{τ} = 0.8 / G_{τ} = 0.3 は約0.83とその変化は比較的小さく
      reading: "G_{τ=0.8}/G_{τ=0.3} ≈ 0.83"
    kind: text
    expect: discrepancy
    explanation: >-
      0.798 at the fixed values chosen before computing (C_L 0.25, R_f 0). Underdetermined
      (assumption ratio_fixed_values): the ratio rises with R_f and C_L and is 0.826-0.833
      at (C_L 0.25, R_f 0.3-0.4), (C_L 0.5, R_f 0.2), (C_L 0.75, R_f 0); picking one of
      those afterwards would be a calibration. Solver accuracy ~1e-5, far below the gap.
  - id: text.ratio_cl
    target: hydraulic_text_values
    quantity: "G(C_L = 1.0) / G(C_L = 0.25) at τ = 0.3, R_f = 0"
    at: {check: ratio, vary: C_L, pair: [0.25, 1.0], tau: 0.3, R_f: 0.0, spread_over: tau}
    value: 1.25
    tolerance: {abs: 0.005}
    tolerance_reason: "1.25: two printed decimals, half a unit of the last"
    source:
      where: §5.1
      line: 457
      quote: G_{C_L} = 1.0 / G_{C_L} = 0.25 は1.25とかなり大きくなることが判る
      reading: "G_{C_L=1.0}/G_{C_L=0.25} = 1.25"
    kind: text
    expect: discrepancy
    explanation: >-
      1.233 at the fixed values chosen before computing (τ 0.3, R_f 0); underdetermined
      (assumption ratio_fixed_values): 1.263 at τ 0.4, 1.254 at (τ 0.8, R_f 0.3), from 1.09
      to 1.30 over the τ grid at R_f 0, so 1.25 lies within the spread but not at the
      stated-before choice.
  - id: text.ratios_consistent_points
    target: hydraulic_text_values
    quantity: "number of grid points (τ, C_L, R_f) at which all three §5.1 ratios meet their tolerances (half a unit of the last printed digit) at once"
    at: {check: ratio_consistency, ratios: [text.ratio_rf, text.ratio_tau, text.ratio_cl]}
    value: 3
    compare: eq
    source:
      where: 'project scan of the reading of the unstated fixed values (assumption ratio_fixed_values); the points are in the note'
    kind: derived
    note: "shows the fixed values are underdetermined, not that the report used any of these points"
  - id: text.overshoot_cl025_tau06
    target: hydraulic_text_values
    quantity: "Delta Y at R_f = 0, C_L = 0.25, τ = 0.6"
    at: {check: overshoot, tau: 0.6, C_L: 0.25, R_f: 0.0}
    value: 0.13
    tolerance: {abs: 0.005}
    tolerance_reason: "two printed decimals, half a unit of the last"
    source:
      where: §5.2
      line: 463
      quote: 又 τ を大きくすれば、C_L が小さくても R_f が小さい場合には ΔY を生ずる( R_f = 0.0 においては ΔY = 0.13 )
    kind: calibration
    note: "fixes τ = 0.6 (assumption overshoot_tau); not counted as agreement"
  - id: text.overshoot_cl1_tau06
    target: hydraulic_text_values
    quantity: "Delta Y at R_f = 0, C_L = 1.0, τ = 0.6"
    at: {check: overshoot, tau: 0.6, C_L: 1.0, R_f: 0.0}
    value: 0.19
    tolerance: {abs: 0.005}
    tolerance_reason: "two printed decimals, half a unit of the last"
    source:
      where: §5.2
      line: 463
      quote: 更に C_L, τ を共に大きくすれば、Ẏ の変化は極めて顕著になり、ΔY も著るしくなる( R_f = 0.0 においては ΔY = 0.19 )
    kind: text
    note: "prediction at the τ fixed by text.overshoot_cl025_tau06; C_L = 1.0 is the largest of Fig. 9"
  - id: text.overshoot_cl025_tau08
    target: hydraulic_text_values
    quantity: "Delta Y at R_f = 0, C_L = 0.25, τ = 0.8 (the largest τ of the Fig. 9(a) panels)"
    at: {check: overshoot, tau: 0.8, C_L: 0.25, R_f: 0.0}
    value: 0.13
    tolerance: {abs: 0.005}
    tolerance_reason: "two printed decimals, half a unit of the last"
    source:
      where: §5.2, read with the Fig. 9 panel captions (line 532, τ = 0.8)
      line: 463
      quote: 又 τ を大きくすれば、C_L が小さくても R_f が小さい場合には ΔY を生ずる( R_f = 0.0 においては ΔY = 0.13 )
      more:
        - line: 532
          quote: (a, iii) γ = 0.8
      reading: "γ in the caption is τ (OCR)"
    kind: text
    expect: discrepancy
    explanation: >-
      Delta Y = 0.232 at τ = 0.8 (0.036 at the other larger panel τ = 0.4; 0.133 at
      τ = 0.6). The sentence discusses Fig. 9, whose C_L 0.25 panels are τ 0.3, 0.4, 0.8;
      the printed 0.13 matches none of them, only τ = 0.6, a row of Table 2.
  - id: text.overshoot_cl1_tau08
    target: hydraulic_text_values
    quantity: "Delta Y at R_f = 0, C_L = 1.0, τ = 0.8 (the τ of Fig. 9(c, iii))"
    at: {check: overshoot, tau: 0.8, C_L: 1.0, R_f: 0.0}
    value: 0.19
    tolerance: {abs: 0.005}
    tolerance_reason: "two printed decimals, half a unit of the last"
    source:
      where: §5.2, read with the Fig. 9(c, iii) caption (line 608, τ = 0.8)
      line: 463
      quote: 更に C_L, τ を共に大きくすれば、Ẏ の変化は極めて顕著になり、ΔY も著るしくなる( R_f = 0.0 においては ΔY = 0.19 )
      more:
        - line: 608
          quote: (c, iii) γ = 0.8
      reading: "γ in the caption is τ (OCR)"
    kind: text
    expect: discrepancy
    explanation: "Delta Y = 0.300 at τ = 0.8 (0.192 at τ = 0.6); the only C_L 1.0 panel caption that survives is τ = 0.8."
  - id: text.fast_vs_reference_dy
    target: hydraulic_text_values
    quantity: "max |Delta Y(fast sweep) - Delta Y(reference solver)| over the four overshoot cells"
    value: 1.0e-4
    compare: le
    tolerance_reason: "a tenth of the last printed digit (0.01)"
    source:
      where: project cross-check of the fast grid solver against the reference solver
    kind: derived
  - id: text.s53_g_grows_with_cl
    target: hydraulic_text_values
    quantity: "neighbouring C_L pairs of the whole 表1 grid (every τ, R_f) where G falls by more than 1e-4 relative as C_L grows"
    at: {check: monotone, quantity: G, along: C_L, direction: increasing}
    value: 0
    compare: eq
    source:
      where: §5.3
      line: 481
      quote: 一般に C_L が大きい程 G と ΔY は大きくなるから
    kind: claim
    expect: discrepancy
    explanation: >-
      46 of 2145 pairs, all at τ = 0.1 and 0.15 (G falls with C_L by up to 1.7 %); holds at
      τ >= 0.2, so on the Fig. 8 range (fig8.g_increases_with_cl passes). The report says
      一般に (in general) after its whole 表1 grid; the threshold 1e-4 relative is the
      sweep's accuracy, so every counted fall is real.
  - id: text.s53_dy_grows_with_cl
    target: hydraulic_text_values
    quantity: "neighbouring C_L pairs of the whole 表1 grid with an overshoot where ΔY falls by more than 1e-4 as C_L grows"
    at: {check: monotone, quantity: delta_Y, along: C_L, direction: increasing}
    value: 0
    compare: eq
    source:
      where: §5.3
      line: 481
      quote: 一般に C_L が大きい程 G と ΔY は大きくなるから
    kind: claim
    expect: discrepancy
    explanation: >-
      68 of 2145 pairs: ΔY falls with C_L at τ 1.5-4 with R_f 1.2-2.0 (drops up to 0.0034,
      far above the 1e-4 accuracy of the sweep); it rises with C_L everywhere on the
      Table 2 range (τ <= 0.8).
  - id: text.s53_g_falls_with_tau
    target: hydraulic_text_values
    quantity: "neighbouring τ pairs of the whole 表1 grid (every C_L, R_f) where G rises by more than 1e-4 relative as τ grows"
    at: {check: monotone, quantity: G, along: tau, direction: decreasing}
    value: 0
    compare: eq
    source:
      where: §5.3
      line: 481
      quote: 又 γ は大きい方が G は減少するが、ΔY は逆に大きくなる
      reading: "γ is τ (OCR, as in the figure captions)"
    kind: claim
    expect: discrepancy
    explanation: >-
      698 of 2184 pairs: G rises with τ at every C_L >= 0.5 for small τ, and at large C_L
      up to τ = 2 (by up to 17 %). 570 of them involve a cavitating run (|P| > 1, outside
      assumption iv), but 128 lie wholly in the valid range (τ <= 0.4, C_L 0.5-2.5). On
      the Fig. 8(b) range it fails only at one point (fig8.g_decreases_with_tau).
  - id: text.s53_dy_grows_with_tau
    target: hydraulic_text_values
    quantity: "neighbouring τ pairs of the whole 表1 grid with an overshoot where ΔY falls by more than 1e-4 as τ grows"
    at: {check: monotone, quantity: delta_Y, along: tau, direction: increasing}
    value: 0
    compare: eq
    source:
      where: §5.3
      line: 481
      quote: 又 γ は大きい方が G は減少するが、ΔY は逆に大きくなる
      reading: "γ is τ (OCR)"
    kind: claim
  - id: text.s53_dy_falls_with_rf
    target: hydraulic_text_values
    quantity: "neighbouring R_f pairs of the whole 表1 grid with an overshoot where ΔY rises by more than 1e-4 as R_f grows"
    at: {check: monotone, quantity: delta_Y, along: R_f, direction: decreasing}
    value: 0
    compare: eq
    source:
      where: §5.3
      line: 481
      quote: ここで R_f は大きければ大きい程 ΔY を生ずる可能性が減少し、かつ G も小さくなることから
    kind: claim
  - id: text.s53_g_falls_with_rf
    target: hydraulic_text_values
    quantity: "neighbouring R_f pairs of the whole 表1 grid where G rises by more than 1e-4 relative as R_f grows"
    at: {check: monotone, quantity: G, along: R_f, direction: decreasing}
    value: 0
    compare: eq
    source:
      where: §5.3
      line: 481
      quote: ここで R_f は大きければ大きい程 ΔY を生ずる可能性が減少し、かつ G も小さくなることから
    kind: claim
  # ---------------------------------------------------------------- 表2
  - id: table2.tau03_cl025
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.3, C_L = 0.25"
    at: {tau: 0.3, C_L: 0.25}
    value: 0.0
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.3, column C_L = 0.25
      line: 474
      quote: "0.3 0.0 0.0 0.0 0.0"
    kind: table
  - id: table2.tau03_cl05
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.3, C_L = 0.5"
    at: {tau: 0.3, C_L: 0.5}
    value: 0.0
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.3, column C_L = 0.5
      line: 474
      quote: "0.3 0.0 0.0 0.0 0.0"
    kind: table
  - id: table2.tau03_cl075
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.3, C_L = 0.75"
    at: {tau: 0.3, C_L: 0.75}
    value: 0.0
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.3, column C_L = 0.75
      line: 474
      quote: "0.3 0.0 0.0 0.0 0.0"
    kind: table
  - id: table2.tau03_cl1
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.3, C_L = 1"
    at: {tau: 0.3, C_L: 1}
    value: 0.0
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.3, column C_L = 1
      line: 474
      quote: "0.3 0.0 0.0 0.0 0.0"
    kind: table
  - id: table2.tau04_cl025
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.4, C_L = 0.25"
    at: {tau: 0.4, C_L: 0.25}
    value: 0.2
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.4, column C_L = 0.25
      line: 475
      quote: "0.4 0.2 0.2 0.2 0.2"
    kind: table
    expect: discrepancy
    explanation: >-
      On the 表1 grid R_f = 0.1 already gives ΔY = 0.0092 <= 0.03 (ΔY = 0.0355 at R_f 0), so the minimum is 0.1, not the printed 0.2; 0.2 is what an R_f grid of step 0.2 would give, which 表1 (lines 442–447; its R_f row, line 447 「位置、速度フィードバック比」) does not print. No single threshold reproduces all 16 cells on the 表1 grid (best 12, table2.best_threshold_cells); 'any overshoot' gives R_f >= 2 sqrt(τ) - 1, independent of C_L (0 cells). The threshold was not re-chosen.
  - id: table2.tau04_cl05
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.4, C_L = 0.5"
    at: {tau: 0.4, C_L: 0.5}
    value: 0.2
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.4, column C_L = 0.5
      line: 475
      quote: "0.4 0.2 0.2 0.2 0.2"
    kind: table
    expect: discrepancy
    explanation: >-
      On the 表1 grid R_f = 0.1 already gives ΔY = 0.0140 <= 0.03 (0.0480 at R_f 0): minimum 0.1, printed 0.2 (the answer of a 0.2-step grid, not the grid 表1 prints). No single threshold reproduces all 16 cells on the 表1 grid (best 12, table2.best_threshold_cells); 'any overshoot' gives R_f >= 2 sqrt(τ) - 1, independent of C_L (0 cells). The threshold was not re-chosen.
  - id: table2.tau04_cl075
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.4, C_L = 0.75"
    at: {tau: 0.4, C_L: 0.75}
    value: 0.2
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.4, column C_L = 0.75
      line: 475
      quote: "0.4 0.2 0.2 0.2 0.2"
    kind: table
    expect: discrepancy
    explanation: >-
      On the 表1 grid R_f = 0.1 already gives ΔY = 0.0204 <= 0.03 (0.0620 at R_f 0): minimum 0.1, printed 0.2 (the answer of a 0.2-step grid). No single threshold reproduces all 16 cells on the 表1 grid (best 12, table2.best_threshold_cells); 'any overshoot' gives R_f >= 2 sqrt(τ) - 1, independent of C_L (0 cells). The threshold was not re-chosen.
  - id: table2.tau04_cl1
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.4, C_L = 1"
    at: {tau: 0.4, C_L: 1}
    value: 0.2
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.4, column C_L = 1
      line: 475
      quote: "0.4 0.2 0.2 0.2 0.2"
    kind: table
    expect: discrepancy
    explanation: >-
      On the 表1 grid R_f = 0.1 gives ΔY = 0.0282 <= 0.03 (0.0761 at R_f 0): minimum 0.1, printed 0.2 (the answer of a 0.2-step grid). No single threshold reproduces all 16 cells on the 表1 grid (best 12, table2.best_threshold_cells); 'any overshoot' gives R_f >= 2 sqrt(τ) - 1, independent of C_L (0 cells). The threshold was not re-chosen.
  - id: table2.tau06_cl025
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.6, C_L = 0.25"
    at: {tau: 0.6, C_L: 0.25}
    value: 0.2
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.6, column C_L = 0.25
      line: 476
      quote: "0.6 0.2 0.4 0.4 0.4"
    kind: table
    expect: discrepancy
    explanation: >-
      Minimum 0.3 (ΔY = 0.0176); at the printed R_f = 0.2 the overshoot is ΔY = 0.0454, above the criterion, and cell (τ 0.4, C_L 0.25) needs a threshold below 0.0092 on this grid, so no threshold gives both. No single threshold reproduces all 16 cells on the 表1 grid (best 12, table2.best_threshold_cells); 'any overshoot' gives R_f >= 2 sqrt(τ) - 1, independent of C_L (0 cells). The threshold was not re-chosen.
  - id: table2.tau06_cl05
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.6, C_L = 0.5"
    at: {tau: 0.6, C_L: 0.5}
    value: 0.4
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.6, column C_L = 0.5
      line: 476
      quote: "0.6 0.2 0.4 0.4 0.4"
    kind: table
    expect: discrepancy
    explanation: >-
      Minimum 0.3 (ΔY = 0.0212 <= 0.03); the printed 0.4 is what a 0.2-step grid gives (ΔY 0.0540 at 0.2). No single threshold reproduces all 16 cells on the 表1 grid (best 12, table2.best_threshold_cells); 'any overshoot' gives R_f >= 2 sqrt(τ) - 1, independent of C_L (0 cells). The threshold was not re-chosen.
  - id: table2.tau06_cl075
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.6, C_L = 0.75"
    at: {tau: 0.6, C_L: 0.75}
    value: 0.4
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.6, column C_L = 0.75
      line: 476
      quote: "0.6 0.2 0.4 0.4 0.4"
    kind: table
    expect: discrepancy
    explanation: >-
      Minimum 0.3 (ΔY = 0.0257 <= 0.03); the printed 0.4 is what a 0.2-step grid gives (ΔY 0.0637 at 0.2). No single threshold reproduces all 16 cells on the 表1 grid (best 12, table2.best_threshold_cells); 'any overshoot' gives R_f >= 2 sqrt(τ) - 1, independent of C_L (0 cells). The threshold was not re-chosen.
  - id: table2.tau06_cl1
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.6, C_L = 1"
    at: {tau: 0.6, C_L: 1}
    value: 0.4
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.6, column C_L = 1
      line: 476
      quote: "0.6 0.2 0.4 0.4 0.4"
    kind: table
  - id: table2.tau08_cl025
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.8, C_L = 0.25"
    at: {tau: 0.8, C_L: 0.25}
    value: 0.4
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.8, column C_L = 0.25
      line: 477
      quote: "0.8 0.4 0.6 0.6 0.6"
    kind: table
    expect: discrepancy
    explanation: >-
      Minimum 0.6 (ΔY = 0.0044 at 0.6, 0.0444 at the printed 0.4); the printed 0.4 would need a threshold >= 0.0444, while cell (τ 0.4, C_L 0.25) needs one below 0.0092. No single threshold reproduces all 16 cells on the 表1 grid (best 12, table2.best_threshold_cells); 'any overshoot' gives R_f >= 2 sqrt(τ) - 1, independent of C_L (0 cells). The threshold was not re-chosen.
  - id: table2.tau08_cl05
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.8, C_L = 0.5"
    at: {tau: 0.8, C_L: 0.5}
    value: 0.6
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.8, column C_L = 0.5
      line: 477
      quote: "0.8 0.4 0.6 0.6 0.6"
    kind: table
  - id: table2.tau08_cl075
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.8, C_L = 0.75"
    at: {tau: 0.8, C_L: 0.75}
    value: 0.6
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.8, column C_L = 0.75
      line: 477
      quote: "0.8 0.4 0.6 0.6 0.6"
    kind: table
  - id: table2.tau08_cl1
    target: hydraulic_table2
    quantity: "minimum R_f of the 表1 R_f grid with Delta Y <= 0.03 (assumption table2_criterion), τ = 0.8, C_L = 1"
    at: {tau: 0.8, C_L: 1}
    value: 0.6
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the printed 0.1 digit; grid points are 0.1 or 0.2 apart, so only the printed R_f passes"
    source:
      where: 表2, row τ = 0.8, column C_L = 1
      line: 477
      quote: "0.8 0.4 0.6 0.6 0.6"
    kind: table
  - id: table2.cells_matching
    target: hydraulic_table2
    quantity: "cells of 表2 reproduced under the stated criterion (ΔY <= 0.03) on the 表1 R_f grid"
    value: 8
    compare: eq
    source:
      where: 'count of the sixteen table2.* cells above (evaluated on the R_f grid 表1 prints)'
    kind: derived
    note: "the count of the cell entries; it guards the table's outcome, it is not agreement"
  - id: table2.best_threshold_cells
    target: hydraulic_table2
    quantity: "largest number of 表2 cells any single criterion ΔY <= t reproduces on the 表1 R_f grid (best single criterion, a project scan; t in the note)"
    value: 12
    compare: eq
    source:
      where: 'project scan over every threshold t: the best single criterion, reported and labelled as such'
    kind: derived
    note: "best single criterion, labelled as such: chosen after the results, so never used for the cell entries"
  - id: table2.any_overshoot_cells
    target: hydraulic_table2
    quantity: "表2 cells reproduced by the literal criterion ΔY = 0 (no overshoot at all) on the 表1 R_f grid"
    value: 0
    compare: eq
    source:
      where: 'literal reading of ΔY を生じない (line 471 「オーバシュート (ΔY) を生じない」); exact bound R_f >= 2 sqrt(τ) - 1, independent of C_L (where the linear tail τ s² + (1 + R_f) s + 1 stops oscillating)'
    kind: derived
  - id: table2.hard_servo_tau_threshold
    target: hydraulic_table2
    quantity: "at R_f = 0, for each C_L of the 表1 grid, ΔY exceeds the criterion on every grid τ above a τ*(C_L), and τ* depends on C_L (spread > 1e-3)"
    at: {R_f: 0.0, C_L: [0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 7.0, 10.0], min_spread: 1.0e-3}
    value: true
    source:
      where: §5.2, after 表2
      line: 469
      quote: 同表から、慣性負荷を有する通常のハードサーボ機構においては、C_L の値とも関連して γ がある値よりも大きければ必ず ΔY を生ずること
      reading: "γ is τ (OCR)"
    kind: claim
    note: >-
      Under the criterion ΔY <= 0.03 (assumption table2_criterion); with the literal
      reading (any overshoot) τ* = 0.25 for every C_L and the C_L dependence fails. min_spread
      1e-3 is ten times the bisection resolution in τ.

not_carried:
  - {line: 28, quote: "Then, three parameters, determining the characteristics of the hydraulic system, are defined", category: qualitative, reason: "abstract: outline of the report; its results are carried from §5"}
  - {line: 57, quote: "負荷は急駆動されて非常に大きい加速度を受けることになる", category: qualitative, reason: "about the schematic Fig. 2 (hard servo); no parameters given"}
  - {line: 59, quote: "ステップ入力を与えても急激な動きを生ずることは有り得ない", category: qualitative, reason: "footnote on electro-hydraulic pulse motors, outside the model"}
  - {line: 216, quote: "任意に定めた値以下の小さい衝撃加速度でオーバシュートすることなく追従する系である", category: definition, reason: "definition of a soft servomechanism"}
  - {line: 224, quote: "減衰係数 ζ ≈ 0.7 に相当するものである", category: definition, reason: "trajectory I of the schematic Fig. 3 (conventional ideal damping); not a result"}
  - {line: 226, quote: "前述の第一の方法によってはステップ入力に対する応答時間が長く、しかもなお相当の衝撃加速度とオーバシュートを生ずる恐れがある", category: qualitative, reason: "about the two conventional softening methods, for which no parameters are given"}
  - {line: 229, quote: "高いループゲインで安定に動作させることが可能である", category: qualitative, reason: "design argument; the model has no stability limit in the loop gain (resonances ignored, line 485 「共振現象は総て無視している」)"}
  - {line: 231, quote: "系の全挙動間に現われるものの絶対値の最大値を指すものとする", category: definition, reason: "definition of G, used as assumption shock_acceleration"}
  - {line: 233, quote: "いわゆる制御理論的な観点に立つ位置誤差は零になる", category: duplicate, reason: "settling at Y = 0 is carried by table1.all_settled"}
  - {line: 265, quote: "又動作中にキャビテーションを生ずることもない", category: definition, reason: "assumption iv of the model; the model as written violates it in 1294 of 2340 runs (derived entry table1.n_cavitating, max|P| flagged per run in 表1)"}
  - {line: 271, quote: "供給圧力 P_S が 100 kgf/cm^2 以下の範囲で", category: not-checkable, reason: "dimensional validity range of the assumptions; the non-dimensional model does not contain p_S"}
  - {line: 314, quote: "ここでは始めから一次系として扱う", category: definition, reason: "modelling choice (first-order valve), eq (15)"}
  - {line: 356, quote: "は速度フィードバックループを外した時のサーボ弁の制御域", category: definition, reason: "meaning of the reference quantities of eq (12); the scaling is unit-tested (tests/test_hydraulic.py conversion tests)"}
  - {line: 409, quote: "スプール変位 X=1, 同速度 Ẋ=0, シリンダ速度 Ẏ=1 でもって、同加速度 Ÿ=0 になるような定常域を生ずる", category: definition, reason: "the saturated state used as initial condition (19); read back by the derived entries fig7.z0_is_one, fig7.acc0_is_zero"}
  - {line: 409, quote: "I が充分大きければその大きさに関係なく、シリンダの飽和状態が終了して以後の系の挙動を考察するだけで求められることになる", category: not-checkable, reason: "the model of §3 has no valve-saturation element (X is not limited), so a run from rest with a finite step I is not defined in it; the statement is the report's justification of (19)"}
  - {line: 430, quote: "この値は速度フィードバックが加えられた時の B に等しい", category: not-checkable, reason: "B is an OCR error (probably H, the control range 1 + R_f); the reading is uncertain"}
  - {line: 436, quote: "ΔY を生じないこと、ii) G を任意規定値に抑えられること、の二点にあり", category: definition, reason: "the design goals; their quantities are the entries of 表2 and 図8"}
  - {line: 445, quote: "0.1 ~ 10 [0.1, 0.15, 0.2, 0.3, 0.4, 0.7, 1, 1.5, 2, 3, 4, 7, 10]", target: hydraulic_table1, category: definition, reason: "the τ grid of 表1 (an input; config hydraulic.grid, plus 0.6 and 0.8 of 表2 and the captions)"}
  - {line: 446, quote: "0.25 ~ 10 [0.25 ~ 1 : 0.25 刻み, 1 ~ 3 : 0.5 刻み, 3 < : 4, 5, 7, 10]", target: hydraulic_table1, category: definition, reason: "the C_L grid of 表1 (an input; 12 values)"}
  - {line: 447, quote: "0.0 ~ 2.0 [0.0 ~ 0.4 : 0.1 刻み, 0.6 ≤ : 0.2 刻み]", target: hydraulic_table1, category: definition, reason: "the R_f grid of 表1 (an input); 表2 is read on it (assumption table2_criterion)"}
  - {line: 449, quote: "それぞれの C_L に対して τ を、そのそれぞれに対して R_f を定めて計算", target: hydraulic_table1, category: definition, reason: "the grid is the full product (table1.n_runs)"}
  - {line: 463, quote: "R_f が小さい場合には Ẏ の変化が大きく、C_L, R_f が系に及ぼす効果が良く認められる", category: duplicate, reason: "G = max|Ÿ| rising with C_L and falling with R_f: fig8.g_increases_with_cl, fig8.g_decreases_with_rf"}
  - {line: 463, quote: "各軌道は殆んど直線になっており", target: hydraulic_fig9, category: lost-figure, reason: "the drawn shape of the lost Fig. 9 trajectories; 'nearly straight' has no measure in the text"}
  - {line: 463, quote: "このように系の特性のソフト化に及ぼす R_f の効果が極めて顕著であることが示される", category: qualitative, reason: "summary; the R_f effects are carried by fig9.overshoot_decreases_with_rf and text.s53_*_rf"}
  - {line: 465, quote: "ここで R_f = 0.0 とは速度フィードバックを欠く場合であるから、これは通常のハードサーボ機構の特性に相当する", category: definition, reason: "meaning of R_f = 0"}
  - {line: 469, quote: "これに多少の R_f を掛けた程度では動作条件如何によりなお相当の ΔY を生ずることが判る", category: qualitative, reason: "'多少の' and '相当の' are not quantified; the cells of 表2 (τ 0.6, 0.8) carry the numbers"}
  - {line: 481, quote: "しかし C_L は一般に要求仕様から最初に定まる性質のものであり", category: qualitative, reason: "design remark"}
  - {line: 481, quote: "従って、γ の適当値を一般的に定めることは困難である", category: qualitative, reason: "design conclusion (γ is τ, OCR)"}
  - {line: 481, quote: "特に γ の大きい系に適用することがより有効であろうと推論することができる", category: qualitative, reason: "design inference without a measure of 'more effective'"}
  - {line: 481, quote: "しかし R_f を大きくすることは他面でサーボ弁の制御域 H を広げる結果になり", category: not-checkable, reason: "the longer total response time needs a step height I and a settling band, which the report does not give; the model starts at the end of saturation (19)"}
  - {line: 481, quote: "R_f は要求仕様に応じた動作条件のもとで満足できる限りはなるべく低い値に抑えることが望ましいと云える", category: qualitative, reason: "design recommendation"}
  - {line: 483, quote: "ある値以上では系が発振してリミットサイクルに陥ることが多い", category: experimental, reason: "behaviour of real rigs; the model ignores the resonances that cause it (line 485 「共振現象は総て無視している」)"}
  - {line: 485, quote: "従って基礎方程式によってこれらの共振現象を説明することができず", category: qualitative, reason: "limitation of the model, stated by the report"}
  - {line: 494, quote: "速度フィードバックを適量加えることにより、原系の特長を損なうことなくソフトな特性を得ることができた", category: qualitative, reason: "conclusion i), summary of §5 (carried there)"}
  - {line: 499, quote: "最大衝撃加速度とオーバシュートを位置、速度フィードバック比、サーボ弁時定数、負荷係数の三個のパラメータによって定量的に求めた", category: qualitative, reason: "conclusion iii), summary"}
  - {line: 505, quote: "(a) C_L = 0.25 , r = 0.3 の場合", target: hydraulic_fig7, category: definition, reason: "panel parameters of the lost Fig. 7 (r is τ, OCR); config hydraulic.fig7"}
  - {line: 513, quote: "(b) C_L = 0.25 , r = 0.8 の場合", target: hydraulic_fig7, category: definition, reason: "panel parameters of the lost Fig. 7; config hydraulic.fig7"}
  - {line: 534, quote: "(a) γ を定めて C_L を変えた場合", target: hydraulic_fig8, category: definition, reason: "panel layout of the lost Fig. 8 (τ = 0.3, 0.4, 0.8 at lines 522-532 「γ = 0.3」); assumption fig8_families"}
  - {line: 552, quote: "(b) C_L を定めて γ を変えた場合", target: hydraulic_fig8, category: definition, reason: "panel layout of the lost Fig. 8 (C_L = 0.25, 0.5, 1.0 at lines 541-550 「C_L = 0.25」); assumption fig8_families"}
  - {line: 573, quote: "(a) C_L = 0.25 一定に定めて r を変えた場合", target: hydraulic_fig9, category: definition, reason: "panel layout of the lost Fig. 9 (with (b) C_L 0.5 at line 598 「C_L = 0.5 一定に定めて」 and (c) C_L 1.0 at line 610 「C_L = 1.0 一定に定めて」); config hydraulic.fig9"}
  - {line: 614, quote: "実験データとの対応による裏付け、評価が望ましいと云える", category: qualitative, reason: "no experimental data in the report"}
