# Digitized reference data of 002 檜崎哲二「安定制御のための一計算法」 NAL TM-80 (1966).
# The figures 図1-図3 are lost; every number and claim below is quoted from the text of §3.
doc: rootshift
seed: 002_5351b88547f337a4.txt

corrections:
  - id: ex2_eq_reference
    targets: [rootshift_fig3]
    where: "§3.2, sentence after the definition of jδ_1"
    printed: "(4.5) 式に代入し"
    corrected: "(3.5) 式に代入し"
    reason: "There is no eq. (4.5); the residuals are those of example 2's polynomial (3.5)."
    effect: "None on the numbers: the residual g is evaluated on (3.5)."
  - id: ex2_x2_term
    targets: [rootshift_fig3]
    where: "eq. (3.5)"
    printed: "{2 + K1/2 + K2/2} x_2"
    corrected: "{2 + K1/2 + K2/2} x^2"
    reason: "OCR subscript for the square; the polynomial is a cubic in x."
    effect: "None (typesetting)."

assumptions:
  - id: sign_selection_reading
    targets: [rootshift_fig2]
    parameter: "± sign selection (cases d-f)"
    value: "try +δ3 and -δ3, then compare the max |correction term of eq. 2.8| of the free roots at the next step; keep the smaller"
    reason: >-
      §3.1(d) says both signs are computed and the second term of (2.8) compared (A_max vs
      B_max). That term depends only on the residual ε, not on δ_T, so it can only differ
      between the signs when evaluated after the trial step; this is the reading used.
    decides: [ex1d_converged, ex1e_converged, ex1f_converged, ex1e_alpha3_change_larger,
              ex1f_alpha3_change_larger, ex1def_g_decreasing]
  - id: g_trend_reading
    targets: [rootshift_fig2]
    parameter: "reading of 「g_i が常に減少の傾向になる」 (cases d-f)"
    value: >-
      every rise of a residual |g_i| is undone by the next step: after a step that raises
      |g_i|, the following step takes it below its level before the rise; each g_i
      followed separately; rises ending at or below the rounding bound of evaluating f
      (RootShiftHistory.residual_floor) are not counted
    reason: >-
      Fixed from the wording, without a threshold. 常に (always) makes the statement hold at
      every step, so no rise may be left standing; 減少の傾向 (a tendency to decrease), not
      減少する (decreases), allows a single step up inside a falling course, and the shortest
      span over which a tendency is visible is the rise and the step after it. The subject
      is g_i, each residual, as 図2 plots |g_1|, |g_2|, |g_3|; the sentence names (d), (e)
      and (f). A residual at the rounding bound of f is no longer a residual of the
      iteration, so rises ending there are noise.
    readings: >-
      strict (a fall of every |g_i| at every step): not used, 傾向 is printed. A bound on the
      rise factor (e.g. half a decade): not used, the seed gives no number and any bound
      would be set from the computed rises. The reading used counts the rises left
      standing; the note lists every rise with its factor.
    decides: [ex1def_g_decreasing]
  - id: g_index_reading
    targets: [rootshift_fig1]
    parameter: "which residual the printed 0g_i of cases (b), (c) is"
    value: "the paper's own index rule of §3.1(a): jg_i = f(-_{j+1}α_i; _{j+1}K), so 0g_i is the residual after the first step"
    reason: >-
      §3.1(a) defines jg_i with the iterate j+1 (line 353 「_jg_i は -_j+1α_i」); (b) and (c) then speak of 0g_i.
      The other reading, the residual f(-_0α_i; _0K) at the initial guess itself, is also
      consistent with the wording of (b)/(c) ("giving α0 ... makes 0g_i larger").
    readings: >-
      after the first step (used, ex1b_g0_larger, ex1c_g0_larger): max |0g_i| (a) 6.95e-5,
      (b) 1.07e2, (c) 2.22e3 - both larger, as printed. At the initial guess
      (ex1c_g0_larger_at_guess): (a) 3.32e-4, (b) 3.08e-3, (c) 2.50e-5 - (c) is 13x SMALLER.
      The reading decides case (c): underdetermined.
    decides: [ex1b_g0_larger, ex1c_g0_larger, ex1c_g0_larger_at_guess]
  - id: ex2_shift_component
    targets: [rootshift_fig3]
    parameter: "component pushed by jδ_1"
    value: "Re α_A (the α_1 of eq. 3.6); Im α_C held at 0; K1, K2, Re α_B, Re α_C, Im α_A, Im α_B solved"
    reason: >-
      The appendix numbers δ_1 as δK_1, but §3.2 numbers the roots α_1..α_5 (eq. 3.6) and
      pushes "jδ_1"; with α_C real, prescribing Re α_A leaves exactly 2n = 6 unknowns.
    decides: [ex2_g_to_zero, ex2_k_varies, ex2_conjugate_limit, ex2_singular_limit]
  - id: ex2_steps
    targets: [rootshift_fig3]
    parameter: "number of iterations of example 2"
    value: 10
    reason: "Not printed (図3 is lost); 10 steps take jδ_1 down to 1e-11."
    readings: "max |g| falls below 1e-10 from step 6 on (8.6e-8 at step 5), so any count >= 6 gives the same outcomes"
    decides: [ex2_g_to_zero]
  - id: ex2_min_norm_step
    targets: [rootshift_fig3]
    parameter: "linear solver of a step"
    value: "minimum-norm least squares (numpy.linalg.lstsq)"
    reason: >-
      The printed setup (two non-conjugate complex roots of a real cubic) is driven to a
      conjugate pair, where the step matrix becomes singular (Im α_C fixed removes one of
      the three antisymmetric directions); Cramer's rule (2.8) divides by a vanishing
      determinant there. Identical to the exact solve wherever that is regular.
    decides: [ex2_g_to_zero, ex2_k_varies, ex2_conjugate_limit, ex2_singular_limit]

entries:
  # ---------------------------------------------------------------- 図1 (cases a-c)
  - id: ex1_k0_approx_roots
    target: rootshift_fig1
    quantity: >-
      max distance between the printed approximate roots (-0.10, -0.11, -0.12) and the roots
      of (3.3) at K = 0.6, matched one to one (optimal assignment)
    at: {K: 0.6, printed_roots: [-0.10, -0.11, -0.12]}
    value: 0.0
    tolerance: {abs: 0.005}
    tolerance_reason: "half a unit of the last printed digit (-0.10, -0.11, -0.12)"
    source:
      where: §3.1, after eq. (3.3)
      line: 341
      quote: ここで 0K=0.6 とすると, この近似根は 0α'1=-0.10, 0α'2=-0.11, 0α'3=-0.12 である
      paraphrase: "with K0 = 0.6 the approximate roots are -0.10, -0.11, -0.12"
    kind: text
    expect: discrepancy
    explanation: >-
      The roots of (3.3) at K = 0.6 are -0.1440 ± 0.0656j and -0.0519 (numpy.roots): one
      real root and a complex pair, up to 0.074 away from the printed real triple. The
      printed values are only a rough initial guess: they make the coefficients nearly
      match (residual f(-α) ~ 3e-4), and the cubic has a near-triple root, so a small
      coefficient error moves its roots by several hundredths. The nearest polynomial with
      real roots of that kind is the converged K = 0.5927 (roots -0.085, -0.116, -0.131).
  - id: ex1a_alpha1_j8
    target: rootshift_fig1
    quantity: "α_1 after j = 8 iterations, case (a)"
    at: {case: a, j: 8, root: 1}
    value: 8.5227496e-2
    tolerance: {abs: 5.0e-10}
    tolerance_reason: "half a unit of the last printed digit (8.5227496e-2: unit 1e-9)"
    source:
      where: §3.1(a)
      line: 353
      quote: j=8 では 8α1=8.5227496×10^-2
    kind: text
    expect: discrepancy
    explanation: >-
      The same iteration in float64 gives 0.0852274929 at j = 8 (= the exact converged root),
      3.1e-9 below the printed value, six times the half-unit bound (the same approximate method
      as the paper, deviation beyond half a unit of the last printed digit). Likely cause: the
      paper's machine precision - its own corrections δ were still ~1e-8 at j = 8 (printed,
      ex1a_corrections_j8), so its ninth digit is not significant. α_2 agrees to its printed
      digits (ex1a_alpha2_j8).
  - id: ex1a_alpha2_j8
    target: rootshift_fig1
    quantity: "α_2 after j = 8 iterations, case (a)"
    at: {case: a, j: 8, root: 2}
    value: 1.1625986e-1
    tolerance: {abs: 5.0e-9}
    tolerance_reason: "half a unit of the last printed digit (1.1625986e-1: unit 1e-8)"
    source:
      where: §3.1(a)
      line: 353
      quote: 8α2=1.1625986×10^-1
    kind: text
  - id: ex1a_alpha3_j8
    target: rootshift_fig1
    quantity: "α_3 after j = 8 iterations, case (a)"
    at: {case: a, j: 8, root: 3}
    value: 1.3120000e-1
    tolerance: {abs: 5.0e-9}
    tolerance_reason: "half a unit of the last printed digit (1.3120000e-1: unit 1e-8)"
    source:
      where: §3.1(a), line 353 「8α3=1.3120000」 (8α3 = 1.3120000e-1)
    kind: derived
    note: >-
      by construction: α_3 is the pushed root, 0.12 plus the prescribed δ_3 = 1e-2 + 1e-3
      + 2e-4 = 0.1312 exactly; the printed value is the input read back
  - id: ex1a_constant_from_j
    target: rootshift_fig1
    quantity: "first iteration from which all α_i stay within 5e-10 of their final value, case (a)"
    at: {case: a, constancy_tol: 5.0e-10}
    value: 6
    compare: eq
    source:
      where: §3.1(a)
      line: 353
      quote: 計算回数 j=6 以後では α_i は一定値に収束し
    kind: claim
    note: >-
      'constant' read as unchanged in the printed digits: 5e-10 is half a unit of the finest
      printed digit (α_1). The result is the same for 1e-8 ... 1e-10 (j = 6 each time).
  - id: ex1a_corrections_j8
    target: rootshift_fig1
    quantity: "log10 max(|δ_1|, |δ_2|, |δK|) at j = 8 (the last plotted step), case (a)"
    at: {case: a, j: 8}
    value: -8.0
    tolerance: {abs: 0.5}
    tolerance_reason: >-
      the printed '10^-8 ぐらい' is an order of magnitude: half a unit of the printed
      exponent, i.e. within a factor √10 either side of 1e-8 (two-sided)
    source:
      where: §3.1(a)
      line: 353
      quote: δ1, δ2 および δK は計算回数の増加に従って小さくなり, 10^-8 ぐらいになっている
      paraphrase: "δ_1, δ_2 and δK decrease with the iteration count to about 1e-8"
    kind: text
    expect: discrepancy
    explanation: >-
      In float64 the corrections keep falling quadratically (1.9e-8 at j = 6, 1.1e-14 at
      j = 7, 7e-17 at j = 8): log10 = -16.2, eight decades below the printed level. The
      printed floor ~1e-8 (and line 355 「0 に収束しない」: jδ_1 does not converge to 0) is the working
      precision of the paper's machine, not a property of the method; the printed α_1
      differs from the exact root by 3e-9 for the same reason (ex1a_alpha1_j8).
  - id: ex1a_residual_j8
    target: rootshift_fig1
    quantity: "log10 max |g_i| at j = 8, case (a)"
    at: {case: a, j: 8}
    value: -10.5
    tolerance: {abs: 1.0}
    tolerance_reason: >-
      printed range 10^-10 ~ 10^-11 (exponents -11 .. -10) widened by half a unit of the
      exponent on each side: -11.5 <= log10 max|g| <= -9.5 (two-sided)
    source:
      where: §3.1(a)
      line: 353
      quote: jg1, jg2, jg3 も小さくなり 10^-10 ~ 10^-11 になっている
    kind: text
    expect: discrepancy
    explanation: >-
      float64 gives max |g_i| = 2.0e-18 at j = 8 (log10 -17.7; 2.7e-11 at j = 5 on the way
      down). Same cause as ex1a_corrections_j8: the paper's residual floor is its machine
      precision (terms of f are ~1e-3, so an 8-digit machine stops near 1e-11).
  - id: ex1a_alpha3_in_region
    target: rootshift_fig1
    quantity: "final α_3 inside the desired region 0.12 < α_3 < 0.133, case (a)"
    at: {case: a, region: [0.12, 0.133]}
    value: true
    source:
      where: §3.1(a), line 345 「0.12 < _jα_3 < 0.133」 (0.12 < jα3 < 0.133)
    kind: derived
    note: "by construction: the final α_3 = 0.12 + sum of the prescribed δ_3 = 0.1312 (input)"
  - id: ex1a_k_exact
    target: rootshift_fig1
    quantity: "converged K of case (a)"
    at: {case: a}
    value: 0.5926873552
    tolerance: {abs: 1.0e-9}
    tolerance_reason: "exact converged value of case (a), computed to 10 digits (not printed in the paper)"
    source:
      where: project cross-check (exact converged solution of case (a)); not printed
    kind: derived
  - id: ex1a_roots_numpy
    target: rootshift_fig1
    quantity: "max |(-α_i) - numpy.roots(f(x; K))| at the final iterate, case (a)"
    at: {case: a}
    value: 1.0e-10
    compare: le
    tolerance_reason: >-
      independent cross-check; a residual |g| ~ 1e-18 with |f'| ~ 1e-3 at the roots bounds
      the root error near 1e-15, so 1e-10 leaves room for any BLAS
    source:
      where: project cross-check with numpy.roots of the final polynomial
    kind: derived
  - id: ex1b_g0_larger
    target: rootshift_fig1
    quantity: "max |0g_i| of case (b) exceeds that of case (a) (0g_i = f at the iterate j = 1, the paper's index rule)"
    at: {case: b, compare_to: a, g_index: 0}
    value: true
    source:
      where: §3.1(b)
      line: 357
      quote: すなわち 0g_i の値を (a) におけるよりも大きな値とした場合
    kind: claim
  - id: ex1b_residual_not_small
    target: rootshift_fig1
    quantity: "max |g_i| after the last step of case (b) exceeds 1e-10"
    at: {case: b, residual_floor: 1.0e-10}
    value: true
    source:
      where: §3.1(b)
      line: 365
      quote: j とともに jg_i は十分小さな値にならず
    kind: claim
    note: >-
      "not sufficiently small" as the complement of the level the paper reports for the
      converged case (a), 10^-10 ~ 10^-11 (line 353 「10-10 ~ 10-11」; its upper end, as in ex1d_converged)
  - id: ex1b_alpha_not_converged
    target: rootshift_fig1
    quantity: "α_i still change by more than 5e-10 in the last step of case (b)"
    at: {case: b, step_floor: 5.0e-10}
    value: true
    source:
      where: §3.1(b)
      line: 365
      quote: jα_i は一定値に収束しない
    kind: claim
    note: >-
      "does not converge to a constant" as the complement of the constancy of case (a)
      (ex1a_constant_from_j: unchanged within half a unit of the finest printed digit, 5e-10)
  - id: ex1c_g0_larger
    target: rootshift_fig1
    quantity: "max |0g_i| of case (c) exceeds that of case (a) (0g_i = f at the iterate j = 1, the paper's index rule)"
    at: {case: c, compare_to: a, g_index: 0}
    value: true
    source:
      where: §3.1(c)
      line: 367
      quote: (a) の値よりも小さな値を与える 0g_i の値を大きくした
    kind: claim
  - id: ex1c_g0_larger_at_guess
    target: rootshift_fig1
    quantity: "max |f(-0α_i; 0K)| at the initial guess of case (c) exceeds that of case (a)"
    at: {case: c, compare_to: a, g_index: initial_guess}
    value: true
    source:
      where: §3.1(c)
      line: 367
      quote: (a) の値よりも小さな値を与える 0g_i の値を大きくした
    kind: claim
    expect: discrepancy
    explanation: >-
      Underdetermined (assumption g_index_reading). Read as the residual at the initial
      guess itself, case (c)'s is max |f| = 2.5e-5, 13 times SMALLER than case (a)'s 3.3e-4
      (α0 = 0.05 sits where the cubic is flat). With the paper's own index rule (0g_i
      after the first step, ex1c_g0_larger) it is larger, as printed.
  - id: ex1c_g12_not_small
    target: rootshift_fig1
    quantity: "max(|g_1|, |g_2|) after the last step of case (c) exceeds 1e-10"
    at: {case: c, residual_floor: 1.0e-10}
    value: true
    source:
      where: §3.1(c)
      line: 375
      quote: g1, g2 が十分小さな値とならず
    kind: claim
    note: "threshold as ex1b_residual_not_small"
  - id: ex1c_alpha_not_converged
    target: rootshift_fig1
    quantity: "α_i still change by more than 5e-10 in the last step of case (c)"
    at: {case: c, step_floor: 5.0e-10}
    value: true
    source:
      where: §3.1(c)
      line: 375
      quote: α_i は一定値に収束しない
    kind: claim
  # ---------------------------------------------------------------- 図2 (cases d-f)
  - id: ex1d_converged
    target: rootshift_fig2
    quantity: "case (d) converges: max |g_i| <= 1e-10 and roots agree with numpy.roots to 1e-8"
    at: {case: d, residual_tol: 1.0e-10, root_match: 1.0e-8}
    value: true
    source:
      where: §3.1 summary
      line: 399
      quote: (a), (d), (e), および(f)のおのおのでは … g_i の値は小さくなり α_i は j の増大に伴って一定値に収束している
    kind: claim
    note: "1e-10 is the upper end of the printed residual level of case (a) (10^-10 ~ 10^-11)"
  - id: ex1e_converged
    target: rootshift_fig2
    quantity: "case (e) converges (criterion as ex1d_converged)"
    at: {case: e, residual_tol: 1.0e-10, root_match: 1.0e-8}
    value: true
    source:
      where: §3.1 summary (one sentence for (a), (d), (e), (f))
      line: 399
      quote: (a), (d), (e), および(f)のおのおのでは … g_i の値は小さくなり α_i は j の増大に伴って一定値に収束している
    kind: claim
  - id: ex1f_converged
    target: rootshift_fig2
    quantity: "case (f) converges (criterion as ex1d_converged)"
    at: {case: f, residual_tol: 1.0e-10, root_match: 1.0e-8}
    value: true
    source:
      where: §3.1 summary (one sentence for (a), (d), (e), (f))
      line: 399
      quote: (a), (d), (e), および(f)のおのおのでは … g_i の値は小さくなり α_i は j の増大に伴って一定値に収束している
    kind: claim
    note: "max |g_i| at the last step is 2.5e-12: the schedule ends with ±1e-5 steps"
  - id: ex1e_alpha3_change_larger
    target: rootshift_fig2
    quantity: "|final α_3 - 0.12| of case (e) exceeds that of case (d)"
    at: {case: e, compare_to: d}
    value: true
    source:
      where: §3.1(e)
      line: 391
      quote: α3 の最終値 α3 を変えて(d)に比べ変化分を大きくし
      paraphrase: "(e) changes the final value of α_3, with a larger change than (d)"
    kind: claim
    expect: discrepancy
    explanation: >-
      With the sign selection (assumption sign_selection_reading) the chosen signs are
      + - - (+) - - for (d) and + - (+) - - - - - for (e) (brackets: fixed sign); the final α_3 are 0.1189 (d, change -0.0011) and
      0.11978 (e, change -0.00022): (e) moves α_3 five times LESS than (d). Only the
      schedule's total magnitude is larger in (e) (0.02222 vs 0.0213) - that is an input.
      The outcome rests on the sign reading; the paper's own signs are lost with 図2.
  - id: ex1f_alpha3_change_larger
    target: rootshift_fig2
    quantity: "|final α_3 - 0.12| of case (f) exceeds that of case (e)"
    at: {case: f, compare_to: e}
    value: true
    source:
      where: §3.1(f)
      line: 395
      quote: α3 の最終値 α3 をさらに変えて、変化分を大きくし
    kind: claim
    note: "final α_3 = 0.113 (change -0.007) against 0.11978 for (e); decided by the sign reading"
  - id: ex1def_g_decreasing
    target: rootshift_fig2
    quantity: >-
      number of rises of a residual |g_i| (each i separately, cases (d), (e), (f)) that the
      next step does not undo, i.e. does not take below the level before the rise (reading
      g_trend_reading); rises ending at or below the rounding bound of evaluating f are not
      counted
    at: {cases: [d, e, f]}
    value: 0
    compare: eq
    source:
      where: §3.1 conclusions
      line: 401
      quote: 土の両符号について計算し、g_i が常に減少の傾向になる計算をすることができる
      reading: "土 is the OCR of ±"
    kind: claim
    expect: discrepancy
    explanation: >-
      Not reproduced as printed for case (f): three rises are left standing. g_1 rises at
      step 5 (×4.23) and again at step 6 (×1.00), so the step after the rise does not undo
      it; g_2 and g_3 rise at the last step 10 (×1.03, ×1.08), which nothing follows,
      because (f)'s schedule ends with two ±1e-5 steps instead of zeros. In (d) and (e)
      every rise (up to ×4.23, g_3 at step 2) is undone by the next step. Overall every
      |g_i| falls by 8-14 decades; the outcome rests on the sign reading
      (sign_selection_reading), since the paper's own signs are lost with 図2.
  - id: ex1d_stable
    target: rootshift_fig2
    quantity: "all final roots -α_i of case (d) in the left half plane"
    at: {case: d}
    value: true
    source:
      where: "project check; the aim of the method (まえがき, line 74 「すべての根がある一定領域内に存在しなければならない」: every root in a region)"
    kind: derived
  - id: ex1e_stable
    target: rootshift_fig2
    quantity: "all final roots -α_i of case (e) in the left half plane"
    at: {case: e}
    value: true
    source:
      where: project check (as ex1d_stable)
    kind: derived
  - id: ex1f_stable
    target: rootshift_fig2
    quantity: "all final roots -α_i of case (f) in the left half plane"
    at: {case: f}
    value: true
    source:
      where: project check (as ex1d_stable)
    kind: derived
  # ---------------------------------------------------------------- 図3 (example 2)
  - id: ex2_g_to_zero
    target: rootshift_fig3
    quantity: "max |g| (real and imaginary parts of f(-α_A), f(-α_B), f(-α_C)) at the last step"
    at: {steps: 10}
    value: 1.0e-10
    compare: le
    tolerance_reason: "'g → 0' read at case (a)'s printed residual level (upper end of 10^-10 ~ 10^-11)"
    source:
      where: §3.3
      line: 463
      quote: lim_{j→∞} jg → 0 となったが
    kind: claim
    note: "a limit claim: one-sided by nature; it fails if the iteration stalls or diverges (step 5: 8.6e-8)"
  - id: ex2_k_varies
    target: rootshift_fig3
    quantity: "max |K_final - K_0| divided by the total prescribed shift of Re α_A"
    at: {steps: 10}
    value: 10.0
    compare: ge
    tolerance_reason: "'comparatively large' read as an order of magnitude above the prescribed root shift"
    source:
      where: §3.3
      line: 463
      quote: jK_i の変動が比較的大きな値を示し
    kind: claim
  - id: ex2_conjugate_limit
    target: rootshift_fig3
    quantity: "the iteration drives α_A and α_B to a complex-conjugate pair (|α_A - conj α_B| < 1e-8)"
    at: {steps: 10, conjugate_tol: 1.0e-8}
    value: true
    source:
      where: project finding (the printed initial roots are not conjugate; a real cubic's are)
    kind: derived
  - id: ex2_singular_limit
    target: rootshift_fig3
    quantity: "condition number of the step matrix at the last iterate"
    at: {steps: 10}
    value: 1.0e+10
    compare: ge
    tolerance_reason: "a condition number above 1e10 marks the step system as numerically singular"
    source:
      where: project finding explaining the large K changes of §3.3
    kind: derived
  # ---------------------------------------------------------------- beyond the paper
  - id: basin_case_a_converges
    target: rootshift_basin
    quantity: "the grid point nearest case (a)'s initial guess converges"
    at: {alpha1_0: 0.10, alpha2_0: 0.11}
    value: true
    source:
      where: §3.1(a) (case (a) converges); consistency of the basin map
    kind: derived
  - id: basin_lsq_at_least_as_large
    target: rootshift_basin
    quantity: "least squares on the full system converges from at least as many initial guesses"
    value: true
    source:
      where: project comparison with a modern method (cases (b), (c) show the method's basin is small)
    kind: derived

not_carried:
  - {line: 74, quote: '制御系が安定であるためには', category: qualitative,
     reason: "motivation: a stable system needs every root of the characteristic equation in a region"}
  - {line: 118, quote: 'P=n の場合には', category: not-checkable,
     reason: "general remark on the count of parameters (P = n determines K uniquely); no example"}
  - {line: 150, quote: '(1.5) 式の Q_i を省略項として計算した場合', category: not-checkable,
     reason: "algebraic identity (1.8)-(1.10): the residual of step j is that step's omitted quadratic term; holds for every step by construction, so a check could not fail"}
  - {line: 305, quote: '固定点 ω_i に収束するための条件は次のようになる', category: not-checkable,
     reason: "sufficient convergence condition (2.9), a theorem; no number of the examples is printed for it"}
  - {line: 311, quote: 'この計算例としては、ロケット飛しょう体のピッキングのみを考えて', category: qualitative,
     reason: "scope of the examples (pitching motion only)"}
  - {line: 337, quote: 'W_PQ=1/2, C_1=C_2=-0.26, C_3=0.0013 とすると', target: rootshift_fig1, category: definition,
     reason: "the coefficients of example 1 (3.3): inputs (config rootshift.example1.D)"}
  - {line: 343, quote: 'この近似根はアナログ計算機で簡単に求めることができる', target: rootshift_fig1, category: not-checkable,
     reason: "the analog computation is not reported; the printed roots themselves are carried (ex1_k0_approx_roots)"}
  - {line: 349, quote: '10^-2, 10^-3, 10^-4, 10^-4, 0, 0, 0', target: rootshift_fig1, category: definition,
     reason: "δ_3 schedule of case (a): input"}
  - {line: 355, quote: 'jδ_1 は十分に小さな値であるが, 0 に収束しないのは', target: rootshift_fig1, category: duplicate,
     reason: "the correction floor is carried by ex1a_corrections_j8 (printed ~1e-8; float64 goes to 7e-17); the attribution to the second term of (2.8) is an explanation, not a number"}
  - {line: 359, quote: '0α1=0.25, 0α2=0.24, 0α3=0.23, 0K=0.6', target: rootshift_fig1, category: definition,
     reason: "initial guess of case (b): input"}
  - {line: 371, quote: 'α_1 = 0.050, α_2 = 0.051, α_3 = 0.052, K = 0.6', target: rootshift_fig1, category: definition,
     reason: "initial guess of case (c): input"}
  - {line: 385, quote: 'ここで土の符号のいずれを選ぶかは、まず両方の符号について計算し', target: rootshift_fig2, category: definition,
     reason: "the sign rule of cases (d)-(f); implemented (assumption sign_selection_reading)"}
  - {line: 383, quote: '±10^-2, ±10^-2, ±10^-3, 10^-4, ±10^-4, ±10^-4, 0, 0, 0', target: rootshift_fig2, category: definition,
     reason: "δ_3 schedules of (d), (e) (line 393 「10-3, ±10-3, ±10-4, ±10-4」) and (f) (line 397 「±10-2, ±10-2, ±10-2, ±10-3」): inputs"}
  - {line: 399, quote: 'このことは最初に与える α_i(i=1, 2, 3) および K は f(x)=0 を満足する値の近似値であること', category: qualitative,
     reason: "a requirement drawn from the examples; the basin map (rootshift_basin, derived) illustrates it"}
  - {line: 429, quote: '0α1 = 0.100', target: rootshift_fig3, category: definition,
     reason: "initial values of example 2 (lines 429-437 「_0α_1 = 0.100」) and the schedule jδ_i = 10^-(j+1) (line 447 「jδ_i = 10-(j+1)」): inputs"}
  - {line: 459, quote: '計算回数を横軸に取り、縦軸に誤差 g の絶対値を取り', target: rootshift_fig3, category: lost-figure,
     reason: "describes the plot of 図3, which is lost; the recomputed |g| history is drawn"}
  - {line: 463, quote: '誤差は jδ_i の大きさに影響されている', target: rootshift_fig3, category: qualitative,
     reason: "causal attribution; in the model |g| falls together with jδ_1 (7.8e-1 at δ 1e-2 to 3.4e-14 at δ 1e-7, then the float floor), no predicate separates 'affected by δ' from convergence itself"}
  - {line: 463, quote: '最初に与える 0α_i をさらに小さなものとして与えなければならない', target: rootshift_fig3, category: qualitative,
     reason: "a recommendation, no result"}
  - {line: 472, quote: '本論文の近似法により解くほうがよりすぐれた方法である', category: qualitative,
     reason: "comparison with repeated root solving; no measure printed (the basin map compares with least squares instead)"}
  - {line: 512, quote: '制御系が望ましい安定状態であるためには', category: duplicate,
     reason: "abstract card (repeated on lines 512-529 「制御系が望ましい安定状態であるためには」): restates the method, no numbers"}
