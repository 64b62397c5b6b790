# Digitized reference data of 000 池谷・梶井「油圧式ソフトサーボ機構非線形モデルの数値解析」
# NAL TR-462 (1976). Spec: shared/spec/000_hydraulic.md. Figs 7-9 are lost; what is checked
# are the numbers of §5.1/§5.2, the 16 cells of Table 2, the qualitative statements of
# §5 as predicates, and derived cross-checks (solvers against each other, the spec's
# independent counts).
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
      pressure drop). Identical to (17) wherever (17) has a real solution.
  - id: shock_acceleration
    targets: [hydraulic_table1, hydraulic_fig8, hydraulic_text_values]
    parameter: "G"
    value: "max |d²Y/dT²| over the whole braking transient from eq (19) to settling, including both one-sided limits at every lock crossing"
    reason: "symbol table 「G = |Ÿ|max」 and footnote to ch. 2 (「系の全挙動間に現われるものの絶対値の最大値」)"
  - id: ratio_fixed_values
    targets: [hydraulic_text_values]
    parameter: "fixed parameters of the §5.1 ratios"
    value: "τ = 0.3, C_L = 0.25, R_f = 0 for the parameter not varied (config text_values)"
    reason: >-
      Not printed. Chosen before computing: the first panel of Fig. 8 (τ = 0.3, the
      smallest C_L of the figure) and R_f = 0 (no velocity feedback). The spread over the
      other grid values is reported in each entry's note.
  - id: overshoot_tau
    targets: [hydraulic_text_values]
    parameter: "τ of the §5.2 overshoots"
    value: "0.6 (and 0.8 reported as well)"
    reason: >-
      The text gives no τ. The nearby Fig. 9 panels are τ = 0.3, 0.4, 0.8, where R_f = 0
      gives 0.232/0.300 (recorded as discrepancies); τ = 0.6 (a Table 2 row) reproduces
      0.13, so the 0.13 entry is a calibration (it fixes τ) and 0.19 at the same τ is the
      prediction.
  - id: table2_criterion
    targets: [hydraulic_table2, hydraulic_fig9]
    parameter: "overshoot criterion of Table 2 (and of 'no ΔY' in §5.2)"
    value: "Delta Y <= 0.03 (a visibility threshold), R_f grid of step 0.2"
    reason: >-
      The report says only 「ΔY を生じない」. Exactly no overshoot is reached only at
      R_f >= 2 sqrt(τ) - 1 (the linear tail oscillates otherwise), independent of C_L, which
      the printed table is not. The printed values are multiples of 0.2, hence the grid.
      Threshold taken from the spec before computing; not tuned.

entries:
  # ---------------------------------------------------------------- 表1 (sweep)
  - id: table1.n_runs
    target: hydraulic_table1
    quantity: "number of runs of the grid (13 τ of 表1 + 0.6, 0.8) x 12 C_L x 13 R_f"
    value: 2340
    compare: eq
    source: "表1 (seed lines ~442-449): τ 0.1~10 [13 values], C_L 0.25~10 [12 values], R_f 0.0~2.0 [0.1 steps to 0.4, then 0.2]; τ 0.6, 0.8 from 表2 and the captions"
    kind: derived
  - id: table1.all_settled
    target: hydraulic_table1
    quantity: "every run settles (amplitude below the stop level) within the time limit"
    value: true
    source: "§4.1: 「Y = 0, Ẏ = 0 に整定する」"
    kind: claim
  - id: table1.n_cavitating
    target: hydraulic_table1
    quantity: "runs with max |P| > 1 (a chamber below zero pressure), model as written"
    value: 1294
    compare: eq
    source: "spec 000 trap 5 (independent reproduction): 「|P| > 1 in 1294 of the 2340 runs」; contradicts assumption iv of §3.1"
    kind: derived
  - id: table1.n_resaturating
    target: hydraulic_table1
    quantity: "runs in which the valve input leaves [-1, 1] again (max |Z| > 1), model as written"
    value: 444
    compare: eq
    source: "spec 000 trap 5: 「Valve re-saturation (Z outside [-1, 1]) happens in 444 runs」"
    kind: derived
  # ---------------------------------------------------------------- 図7
  - id: fig7.z0_is_one
    target: hydraulic_fig7
    quantity: "max |Z(0) - 1| over the plotted runs"
    value: 1.0e-12
    compare: le
    tolerance_reason: "eq (19) gives Z = 1 exactly; float rounding only"
    source: "eq (19): 「Z = 1, X = 1, Ẋ = 0, Y = -1 - R_f, Ẏ = 1, Ÿ = 0」"
    kind: derived
  - id: fig7.acc0_is_zero
    target: hydraulic_fig7
    quantity: "max |d²Y/dT²(0)| over the plotted runs"
    value: 1.0e-9
    compare: le
    tolerance_reason: "eq (19) gives Ÿ = 0 exactly at X = V = 1; float rounding only"
    source: "eq (19): 「Ÿ = 0」"
    kind: derived
  - id: fig7.settled
    target: hydraulic_fig7
    quantity: "every plotted run settles"
    value: true
    source: "§4.1: 「Y = 0, Ẏ = 0 に整定する」"
    kind: claim
  - id: fig7.fast_vs_reference_g
    target: hydraulic_fig7
    quantity: "max relative difference of G, fast grid solver (sweep) vs reference solver"
    value: 1.0e-4
    compare: le
    tolerance_reason: "the issue's accuracy goal for the fast solver (worst case 1e-4 relative)"
    source: "project cross-check (issue 3)"
    kind: derived
  # ---------------------------------------------------------------- 図8
  - id: fig8.g_decreases_with_rf
    target: hydraulic_fig8
    quantity: "G strictly decreasing in R_f on every curve of Fig. 8(a)"
    value: true
    source: "§5.1: 「位置、速度フィードバック比 R_f を増加すると G が次第に小さくなり」"
    kind: claim
  - id: fig8.g_decreases_with_tau
    target: hydraulic_fig8
    quantity: "G strictly decreasing in τ at every R_f and C_L of Fig. 8(b)"
    value: true
    source: "§5.1: 「又サーボ弁時定数 τ を大きくしても G は小さくなる」"
    kind: claim
    expect: discrepancy
    explanation: >-
      Holds on every Fig. 8(b) curve except one point: at C_L = 1.0, R_f = 2.0,
      G(τ 0.3) = 0.38582 < G(τ 0.4) = 0.38602 (reference solver 0.385823 / 0.386023, so a
      real 5e-4 rise, 50x the solver error), then decreasing. The predicate (strict
      monotonicity at every plotted point) was fixed before computing.
  - id: fig8.g_increases_with_cl
    target: hydraulic_fig8
    quantity: "G strictly increasing in C_L at every R_f and τ of Fig. 8(a)"
    value: true
    source: "§5.1: 「逆に負荷係数 C_L を増加すると当然予想されるように G が大きくなり」"
    kind: claim
  # ---------------------------------------------------------------- 図9
  - id: fig9.small_cl_tau_no_visible_overshoot
    target: hydraulic_fig9
    quantity: "largest Delta Y over the R_f family at C_L = 0.25, τ = 0.3"
    value: 0.03
    compare: le
    tolerance_reason: "the visibility criterion of Table 2 (assumption table2_criterion); the exact overshoot is not zero (0.0028 at R_f = 0)"
    source: "§5.2: 「C_L, τ が共に小さければ、各軌道は殆んど直線になっており、ΔY を生ずることなく」"
    kind: claim
  - id: fig9.large_tau_overshoots
    target: hydraulic_fig9
    quantity: "Delta Y at C_L = 0.25, τ = 0.8, R_f = 0"
    value: 0.03
    compare: ge
    tolerance_reason: "the visibility criterion of Table 2 (assumption table2_criterion)"
    source: "§5.2: 「又 τ を大きくすれば、C_L が小さくても R_f が小さい場合には ΔY を生ずる」"
    kind: claim
  - id: fig9.overshoot_decreases_with_rf
    target: hydraulic_fig9
    quantity: "Delta Y strictly decreasing in R_f (while positive) in every panel"
    value: true
    source: "§5.2: 「しかし R_f を大きくすればダンピングが利いて軌道の変化は次第におだやかになる」"
    kind: claim
  - id: fig9.fast_vs_reference_dy
    target: hydraulic_fig9
    quantity: "max |Delta Y(fast sweep) - Delta Y(reference)| over the plotted runs"
    value: 1.0e-4
    compare: le
    tolerance_reason: "a tenth of the last printed digit of the §5.2 overshoots (0.01)"
    source: "project cross-check (issue 3)"
    kind: derived
  # ---------------------------------------------------------------- §5.1 / §5.2
  - id: text.ratio_rf
    target: hydraulic_text_values
    quantity: "G(R_f = 1.0) / G(R_f = 0.0) at τ = 0.3, C_L = 0.25"
    value: 0.6
    tolerance: {abs: 0.05}
    tolerance_reason: "「約0.6」: one printed digit, half a unit of it"
    source: "§5.1: 「比 G_{R_f=1.0}/G_{R_f=0.0} は約0.6に低下する」"
    kind: text
  - id: text.ratio_tau
    target: hydraulic_text_values
    quantity: "G(τ = 0.8) / G(τ = 0.3) at C_L = 0.25, R_f = 0"
    value: 0.83
    tolerance: {abs: 0.005}
    tolerance_reason: "「約0.83」: two printed digits, half a unit of the last"
    source: "§5.1: 「この場合に G_{τ=0.8}/G_{τ=0.3} は約0.83とその変化は比較的小さく」"
    kind: text
    expect: discrepancy
    explanation: >-
      0.798 at the fixed values chosen before computing (C_L 0.25, R_f 0). The ratio
      rises with R_f (0.826 at R_f 0.3, 0.833 at 0.4, 0.88 at 2.0), so 0.83 matches an
      R_f of about 0.3-0.4 that the report does not state; picking it afterwards would be
      tuning. Solver accuracy is ~1e-5 (reference vs fast), far below the gap.
  - id: text.ratio_cl
    target: hydraulic_text_values
    quantity: "G(C_L = 1.0) / G(C_L = 0.25) at τ = 0.3, R_f = 0"
    value: 1.25
    tolerance: {abs: 0.005}
    tolerance_reason: "「1.25」: two printed decimals, half a unit of the last"
    source: "§5.1: 「G_{C_L=1.0}/G_{C_L=0.25} は1.25とかなり大きくなる」"
    kind: text
    expect: discrepancy
    explanation: >-
      1.233 at the fixed values chosen before computing (τ 0.3, R_f 0); 1.263 at τ 0.4,
      up to 1.30 at τ 1.5, 1.09 at τ 0.1 (see the note), so 1.25 lies within the spread
      but not at the stated-before choice. The report gives no fixed values.
  - id: text.overshoot_cl025_tau06
    target: hydraulic_text_values
    quantity: "Delta Y at R_f = 0, C_L = 0.25, τ = 0.6"
    value: 0.13
    tolerance: {abs: 0.005}
    tolerance_reason: "two printed decimals, half a unit of the last"
    source: "§5.2: 「又 τ を大きくすれば、C_L が小さくても R_f が小さい場合には ΔY を生ずる (R_f = 0.0 においては ΔY = 0.13)」"
    kind: calibration
    note: "fixes τ = 0.6 (assumption overshoot_tau); not counted as agreement"
  - id: text.overshoot_cl1_tau06
    target: hydraulic_text_values
    quantity: "Delta Y at R_f = 0, C_L = 1.0, τ = 0.6"
    value: 0.19
    tolerance: {abs: 0.005}
    tolerance_reason: "two printed decimals, half a unit of the last"
    source: "§5.2: 「更に C_L, τ を共に大きくすれば ... ΔY も著るしくなる (R_f = 0.0 においては ΔY = 0.19)」"
    kind: text
    note: "prediction at the τ fixed by text.overshoot_cl025_tau06; C_L = 1.0 is the largest of Fig. 9"
  - id: text.overshoot_cl025_tau08
    target: hydraulic_text_values
    quantity: "Delta Y at R_f = 0, C_L = 0.25, τ = 0.8 (the τ of the nearby Fig. 9 panel)"
    value: 0.13
    tolerance: {abs: 0.005}
    tolerance_reason: "two printed decimals, half a unit of the last"
    source: "§5.2 as text.overshoot_cl025_tau06, read with the Fig. 9(a) panel τ = 0.8"
    kind: text
    expect: discrepancy
    explanation: >-
      Delta Y = 0.232 at τ = 0.8 (0.133 at τ = 0.6). The figure captions list τ = 0.3,
      0.4, 0.8 only; the quoted 0.13 matches τ = 0.6, a row of Table 2.
  - id: text.overshoot_cl1_tau08
    target: hydraulic_text_values
    quantity: "Delta Y at R_f = 0, C_L = 1.0, τ = 0.8 (the τ of Fig. 9(c, iii))"
    value: 0.19
    tolerance: {abs: 0.005}
    tolerance_reason: "two printed decimals, half a unit of the last"
    source: "§5.2 as text.overshoot_cl1_tau06, read with the Fig. 9(c, iii) panel τ = 0.8"
    kind: text
    expect: discrepancy
    explanation: "Delta Y = 0.300 at τ = 0.8 (0.192 at τ = 0.6)."
  - id: text.fast_vs_reference_dy
    target: hydraulic_text_values
    quantity: "max |Delta Y(fast sweep) - Delta Y(reference solver)| over the four overshoot cells"
    value: 1.0e-4
    compare: le
    tolerance_reason: "a tenth of the last printed digit (0.01)"
    source: "project cross-check (issue 3)"
    kind: derived
  # ---------------------------------------------------------------- 表2
  - id: table2.tau03_cl025
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.3, C_L = 0.25"
    parameters: {tau: 0.3, C_L: 0.25}
    value: 0.0
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.3, column C_L = 0.25: 「0.0」"
    kind: table
  - id: table2.tau03_cl05
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.3, C_L = 0.5"
    parameters: {tau: 0.3, C_L: 0.5}
    value: 0.0
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.3, column C_L = 0.5: 「0.0」"
    kind: table
  - id: table2.tau03_cl075
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.3, C_L = 0.75"
    parameters: {tau: 0.3, C_L: 0.75}
    value: 0.0
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.3, column C_L = 0.75: 「0.0」"
    kind: table
  - id: table2.tau03_cl1
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.3, C_L = 1"
    parameters: {tau: 0.3, C_L: 1}
    value: 0.0
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.3, column C_L = 1: 「0.0」"
    kind: table
  - id: table2.tau04_cl025
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.4, C_L = 0.25"
    parameters: {tau: 0.4, C_L: 0.25}
    value: 0.2
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.4, column C_L = 0.25: 「0.2」"
    kind: table
  - id: table2.tau04_cl05
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.4, C_L = 0.5"
    parameters: {tau: 0.4, C_L: 0.5}
    value: 0.2
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.4, column C_L = 0.5: 「0.2」"
    kind: table
  - id: table2.tau04_cl075
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.4, C_L = 0.75"
    parameters: {tau: 0.4, C_L: 0.75}
    value: 0.2
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.4, column C_L = 0.75: 「0.2」"
    kind: table
  - id: table2.tau04_cl1
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.4, C_L = 1"
    parameters: {tau: 0.4, C_L: 1}
    value: 0.2
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.4, column C_L = 1: 「0.2」"
    kind: table
  - id: table2.tau06_cl025
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.6, C_L = 0.25"
    parameters: {tau: 0.6, C_L: 0.25}
    value: 0.2
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.6, column C_L = 0.25: 「0.2」"
    kind: table
    expect: discrepancy
    explanation: >-
      Under the stated criterion (Delta Y <= 0.03 on the 0.2 grid) the minimum is
      0.4: at the printed R_f = 0.2 the overshoot is Delta Y = 0.0454 (exact
      critical R_f for Delta Y = 0.03: 0.2496; Delta Y = 0.0031 at R_f = 0.4). No
      single criterion reproduces all 16 cells (spec 000 §Reference numbers): cell
      (τ 0.4, C_L 0.25) needs a threshold below Delta Y(0) = 0.0355 while this cell needs
      one at or above 0.0454; "any overshoot" gives R_f >= 2 sqrt(τ) - 1, independent of
      C_L (0 cells). Threshold 0.03 was taken from the spec before these results were
      computed and not tuned.
  - id: table2.tau06_cl05
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.6, C_L = 0.5"
    parameters: {tau: 0.6, C_L: 0.5}
    value: 0.4
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.6, column C_L = 0.5: 「0.4」"
    kind: table
  - id: table2.tau06_cl075
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.6, C_L = 0.75"
    parameters: {tau: 0.6, C_L: 0.75}
    value: 0.4
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.6, column C_L = 0.75: 「0.4」"
    kind: table
  - id: table2.tau06_cl1
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.6, C_L = 1"
    parameters: {tau: 0.6, C_L: 1}
    value: 0.4
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.6, column C_L = 1: 「0.4」"
    kind: table
  - id: table2.tau08_cl025
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.8, C_L = 0.25"
    parameters: {tau: 0.8, C_L: 0.25}
    value: 0.4
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.8, column C_L = 0.25: 「0.4」"
    kind: table
    expect: discrepancy
    explanation: >-
      Under the stated criterion (Delta Y <= 0.03 on the 0.2 grid) the minimum is
      0.6: at the printed R_f = 0.4 the overshoot is Delta Y = 0.0444 (exact
      critical R_f for Delta Y = 0.03: 0.4509; Delta Y = 0.0044 at R_f = 0.6). No
      single criterion reproduces all 16 cells (spec 000 §Reference numbers): cell
      (τ 0.4, C_L 0.25) needs a threshold below Delta Y(0) = 0.0355 while this cell needs
      one at or above 0.0444; "any overshoot" gives R_f >= 2 sqrt(τ) - 1, independent of
      C_L (0 cells). Threshold 0.03 was taken from the spec before these results were
      computed and not tuned.
  - id: table2.tau08_cl05
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.8, C_L = 0.5"
    parameters: {tau: 0.8, C_L: 0.5}
    value: 0.6
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.8, column C_L = 0.5: 「0.6」"
    kind: table
  - id: table2.tau08_cl075
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.8, C_L = 0.75"
    parameters: {tau: 0.8, C_L: 0.75}
    value: 0.6
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.8, column C_L = 0.75: 「0.6」"
    kind: table
  - id: table2.tau08_cl1
    target: hydraulic_table2
    quantity: "minimum R_f on the 0.2 grid with Delta Y <= 0.03 (config table2), tau = 0.8, C_L = 1"
    parameters: {tau: 0.8, C_L: 1}
    value: 0.6
    tolerance: {abs: 0.01}
    tolerance_reason: "printed and obtained values both lie on the R_f grid of step 0.2; 0.01 only absorbs float rounding (any other grid point differs by 0.2)"
    source: "表2 (seed lines ~471-478), row τ = 0.8, column C_L = 1: 「0.6」"
    kind: table
