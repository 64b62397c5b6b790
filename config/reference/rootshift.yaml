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
  - id: ex2_shift_component
    targets: [rootshift_fig3]
    parameter: "component pushed by jδ_1"
    value: "Re α_A (the α_1 of eq. 3.6); Im α_C held at 0; K1, K2, Re α_B, Re α_C, Im α_A, Im α_B solved"
    reason: >-
      The appendix numbers δ_1 as δK_1, but §3.2 numbers the roots α_1..α_5 (eq. 3.6) and
      pushes "jδ_1"; with α_C real, prescribing Re α_A leaves exactly 2n = 6 unknowns.
  - id: ex2_steps
    targets: [rootshift_fig3]
    parameter: "number of iterations of example 2"
    value: 10
    reason: "Not printed (図3 is lost); 10 steps take jδ_1 down to 1e-11."
  - id: ex2_min_norm_step
    targets: [rootshift_fig3]
    parameter: "linear solver of a step"
    value: "minimum-norm least squares (numpy.linalg.lstsq)"
    reason: >-
      The printed setup (two non-conjugate complex roots of a real cubic) is driven to a
      conjugate pair, where the step matrix becomes singular (Im α_C fixed removes one of
      the three antisymmetric directions); Cramer's rule (2.8) divides by a vanishing
      determinant there. Identical to the exact solve wherever that is regular.

entries:
  # ---------------------------------------------------------------- 図1 (cases a-c)
  - id: ex1a_alpha1_j8
    target: rootshift_fig1
    quantity: "α_1 after j = 8 iterations, case (a)"
    parameters: {case: a, j: 8}
    value: 8.5227496e-2
    tolerance: {abs: 1.0e-8}
    tolerance_reason: >-
      the paper's own corrections δ_1, δ_2, δK were still ~1e-8 at j = 8 (printed), so its
      8-digit values are uncertain at that level (exact converged value 0.0852274929)
    source: "§3.1(a): 「j=8 では 8α1=8.5227496×10^-2」"
    kind: text
  - id: ex1a_alpha2_j8
    target: rootshift_fig1
    quantity: "α_2 after j = 8 iterations, case (a)"
    parameters: {case: a, j: 8}
    value: 1.1625986e-1
    tolerance: {abs: 1.0e-8}
    tolerance_reason: "as ex1a_alpha1_j8: printed corrections ~1e-8 at j = 8"
    source: "§3.1(a): 「8α2=1.1625986×10^-1」"
    kind: text
  - id: ex1a_alpha3_j8
    target: rootshift_fig1
    quantity: "α_3 after j = 8 iterations, case (a)"
    parameters: {case: a, j: 8}
    value: 1.3120000e-1
    tolerance: {abs: 1.0e-8}
    tolerance_reason: "as ex1a_alpha1_j8 (α_3 = 0.12 + sum of the prescribed δ_3 exactly)"
    source: "§3.1(a): 「8α3=1.3120000×10^-1」"
    kind: text
  - id: ex1a_constant_from_j
    target: rootshift_fig1
    quantity: "first iteration from which all α_i stay within 1e-8 of their final value, case (a)"
    value: 6
    compare: eq
    source: "§3.1(a): 「計算回数 j=6 以後では α_i は一定値に収束し」"
    kind: claim
    note: "1e-8 is the precision of the printed 8-digit roots (see ex1a_alpha1_j8)"
  - id: ex1a_corrections_j8
    target: rootshift_fig1
    quantity: "max(|δ_1|, |δ_2|, |δK|) at j = 8, case (a)"
    value: 1.0e-8
    compare: le
    tolerance_reason: "the printed order of magnitude ~1e-8 is an upper bound of the corrections"
    source: "§3.1(a): 「δ1, δ2 および δK は計算回数の増加に従って小さくなり, 10^-8 ぐらいになっている」"
    kind: claim
  - id: ex1a_residual_j8
    target: rootshift_fig1
    quantity: "max |g_i| at j = 8, case (a)"
    value: 1.0e-10
    compare: le
    tolerance_reason: "printed range 1e-10..1e-11 taken as an upper bound"
    source: "§3.1(a): 「jg1, jg2, jg3 も小さくなり 10^-10 ~ 10^-11 になっている」"
    kind: claim
  - id: ex1a_alpha3_in_region
    target: rootshift_fig1
    quantity: "final α_3 inside the desired region 0.12 < α_3 < 0.133, case (a)"
    value: true
    source: "§3.1(a): 「0.12 < jα3 < 0.133 とすることであり」"
    kind: claim
  - id: ex1a_k_exact
    target: rootshift_fig1
    quantity: "converged K of case (a)"
    value: 0.5926873552
    tolerance: {abs: 1.0e-9}
    tolerance_reason: "value computed for the spec to 10 digits (not printed in the paper)"
    source: "spec 002_rootshift.md (exact converged roots of case (a)); not printed"
    kind: derived
  - id: ex1a_roots_numpy
    target: rootshift_fig1
    quantity: "max |(-α_i) - numpy.roots(f(x; K))| at the final iterate, case (a)"
    value: 1.0e-10
    compare: le
    tolerance_reason: >-
      independent cross-check; a residual |g| ~ 1e-18 with |f'| ~ 1e-3 at the roots bounds
      the root error near 1e-15, so 1e-10 leaves room for any BLAS
    source: "spec 002_rootshift.md §Beyond the paper (cross-check with numpy.roots)"
    kind: derived
  - id: ex1b_residual_not_small
    target: rootshift_fig1
    quantity: "max |g_i| after the last step of case (b) exceeds 1e-6"
    value: true
    source: "§3.1(b): 「j とともに jg_i は十分小さな値にならず」"
    kind: claim
    note: "1e-6 is four orders above case (a)'s printed residual level"
  - id: ex1b_alpha_not_converged
    target: rootshift_fig1
    quantity: "α_i still change by more than 1e-3 in the last step of case (b)"
    value: true
    source: "§3.1(b): 「jα_i は一定値に収束しない」"
    kind: claim
  - id: ex1c_g12_not_small
    target: rootshift_fig1
    quantity: "max(|g_1|, |g_2|) after the last step of case (c) exceeds 1e-6"
    value: true
    source: "§3.1(c): 「g1, g2 が十分小さな値とならず」"
    kind: claim
  - id: ex1c_alpha_not_converged
    target: rootshift_fig1
    quantity: "α_i still change by more than 1e-3 in the last step of case (c)"
    value: true
    source: "§3.1(c): 「α_i は一定値に収束しない」"
    kind: claim
  # ---------------------------------------------------------------- 図2 (cases d-f)
  - id: ex1d_converged
    target: rootshift_fig2
    quantity: "case (d) converges: max |g_i| <= 1e-10 and roots agree with numpy.roots to 1e-8"
    value: true
    source: "§3.1 summary: 「(a), (d), (e), および(f)のおのおのでは … g_i の値は小さくなり α_i は j の増大に伴って一定値に収束している」"
    kind: claim
  - id: ex1e_converged
    target: rootshift_fig2
    quantity: "case (e) converges (criterion as ex1d_converged)"
    value: true
    source: "§3.1 summary (as ex1d_converged); 図2(b)"
    kind: claim
  - id: ex1f_converged
    target: rootshift_fig2
    quantity: "case (f) converges (criterion as ex1d_converged)"
    value: true
    source: "§3.1 summary (as ex1d_converged); 図2(c)"
    kind: claim
  - id: ex1d_stable
    target: rootshift_fig2
    quantity: "all final roots -α_i of case (d) in the left half plane"
    value: true
    source: "まえがき: the purpose of the method is a stable characteristic equation"
    kind: claim
  - id: ex1e_stable
    target: rootshift_fig2
    quantity: "all final roots -α_i of case (e) in the left half plane"
    value: true
    source: "まえがき (as ex1d_stable)"
    kind: claim
  - id: ex1f_stable
    target: rootshift_fig2
    quantity: "all final roots -α_i of case (f) in the left half plane"
    value: true
    source: "まえがき (as ex1d_stable)"
    kind: claim
  # ---------------------------------------------------------------- 図3 (example 2)
  - id: ex2_g_to_zero
    target: rootshift_fig3
    quantity: "max |g| (real and imaginary parts of f(-α_A), f(-α_B), f(-α_C)) at the last step"
    value: 1.0e-10
    compare: le
    tolerance_reason: "'g → 0' read at case (a)'s printed residual level"
    source: "§3.3: 「lim_{j→∞} jg → 0 となったが」"
    kind: claim
  - id: ex2_k_varies
    target: rootshift_fig3
    quantity: "max |K_final - K_0| divided by the total prescribed shift of Re α_A"
    value: 10.0
    compare: ge
    tolerance_reason: "'comparatively large' read as an order of magnitude above the prescribed root shift"
    source: "§3.3: 「jK_i の変動が比較的大きな値を示し」"
    kind: claim
  - id: ex2_conjugate_limit
    target: rootshift_fig3
    quantity: "the iteration drives α_A and α_B to a complex-conjugate pair (|α_A - conj α_B| < 1e-8)"
    value: true
    source: "project finding (the printed initial roots are not conjugate; a real cubic's are)"
    kind: derived
  - id: ex2_singular_limit
    target: rootshift_fig3
    quantity: "condition number of the step matrix at the last iterate"
    value: 1.0e+10
    compare: ge
    tolerance_reason: "a condition number above 1e10 marks the step system as numerically singular"
    source: "project finding explaining the large K changes of §3.3"
    kind: derived
  # ---------------------------------------------------------------- beyond the paper
  - id: basin_case_a_converges
    target: rootshift_basin
    quantity: "the grid point nearest case (a)'s initial guess converges"
    value: true
    source: "§3.1(a) (case (a) converges); consistency of the basin map"
    kind: derived
  - id: basin_lsq_at_least_as_large
    target: rootshift_basin
    quantity: "least squares on the full system converges from at least as many initial guesses"
    value: true
    source: "spec 002_rootshift.md §Beyond the paper (the method's basin is small)"
    kind: derived
