# Digitized reference data of 001 平井一正「非線形要素を持つサーボ機構の振動現象に関する研究」
# (Kyoto Univ. dissertation, 1962). Specs: shared/spec/001_ch1_2.md (chapters 1-2, appendices),
# 001_ch3.md, 001_ch4_5.md (later chapters append their own sections below).
#
# The OCR seed has no figures: the chapters print parameters, the paper's qualitative
# statements and one stability verdict, but no curve values. Hence:
#   kind: claim   - a statement of the paper turned into a predicate (counts as agreement);
#   kind: text    - a number printed in the text;
#   kind: derived - a value the project computed (closed form, cross-checked by the
#                   event-driven simulation, or a value tabulated in the spec as [DER]);
#                   regression targets, never counted as agreement with the paper.
# Tolerances of spec [DER] values are half a unit of the last digit the spec tabulates;
# simulation-vs-closed-form bounds follow from the integration accuracy (rtol 1e-10,
# atol 1e-12: observed errors 1e-14..1e-7; bound 1e-6 as in spec 8).
doc: hirai
seed: 001_3fcc3fa02757ccf6.txt

corrections:
  # ---------------------------------------------------------------- chapters 1-2, appendix 1
  - id: c2_eq1_4_position_term
    targets: [hirai_fig1_6, hirai_fig1_7, hirai_fig1_8, hirai_fig1_9, hirai_fig1_10, hirai_fig1_11]
    where: "ch. 1 eq. (1.4), L198"
    printed: "θ̈ + 2ζθ̇ + (F/K) sgn θ̇ = A sin(ωτ+ξ)"
    corrected: "θ̈ + 2ζθ̇ + θ + (F/K) sgn θ̇ = A sin(ωτ+ξ)"
    reason: "dividing (1.2) by KK1 with (1.3) turns the position term KK1θ into θ; without it the loop has no restoring term (spec C2)"
    effect: "defines the model; the simulator integrates the corrected form"
  - id: c3_eq1_5_atan2
    targets: [hirai_fig1_6, hirai_fig1_7, hirai_fig1_8, hirai_fig1_9, hirai_fig1_10, hirai_fig1_11]
    where: "eq. (1.5), L224"
    printed: "ψ = π/2 − tan⁻¹(2ζω/(1−ω²))"
    corrected: "ψ = π/2 − atan2(2ζω, 1−ω²)"
    reason: "for ω > 1 the phase of s/(s²+2ζs+1) lies in (π/2, π); the principal arctan jumps by π at ω = 1 (spec C3)"
    effect: "without it every phase curve of Fig 1.9 jumps by 180° at ω = 1"
  - id: c5_eq1_11_exponent
    targets: [hirai_fig1_7, hirai_fig1_8, hirai_fig1_9]
    where: "eq. (1.11), L277"
    printed: "B2 exp(−ζT) cos(βτ−φ1+φ2)"
    corrected: "B2 exp(−ζτ) cos(βτ−φ1+φ2)"
    reason: "θ̈ is the τ-derivative of (1.9), whose friction term decays as exp(−ζτ); (1.16), (1.19) use exp(−ζτ) (spec C5)"
    effect: "enters the τ_max equation (1.19) of Fig 1.8"
  - id: c7_eq1_18_zeta_factor
    targets: [hirai_fig1_7, hirai_fig1_8, hirai_fig1_9]
    where: "eq. (1.18), L312"
    printed: "cos(φ1−φ2) = [β{1+e^{−ζT}cos βT} + e^{−ζT} sin βT]/R"
    corrected: "cos(φ1−φ2) = [β{1+e^{−ζT}cos βT} + ζ e^{−ζT} sin βT]/R"
    reason: "cos φ2 = β, sin φ2 = ζ, so the second term carries ζ; the corrected form is confirmed by the simulated sticking onset (0.97×/1.03× limit)"
    effect: "the printed form lowers the limit by up to ≈9 % (ζ = 0.6, ω = 2: 0.3951 instead of 0.4322); drawn dotted in Fig 1.7"
  - id: c8_eq1_20_gain_factor
    targets: [hirai_fig1_9, hirai_fig1_11]
    where: "eq. (1.20), L354"
    printed: "(F/KA)(2/β) ω/√((1−ω²)²+4ζ²ω²) × …"
    corrected: "(F/KA)(2/β) √((1−ω²)²+4ζ²ω²)/ω × …"
    reason: "(1.20) is (1.10) with B2/B1 substituted, so the factor is 1/B1, not B1 (spec C8); the simulated phase agrees with the corrected form to 1e-13"
    effect: "the printed form would make the friction effect on ξ vanish at resonance instead of growing"
  - id: c10_eq1_21_friction_term
    targets: [hirai_fig1_14]
    where: "eq. (1.21), L393"
    printed: "K1 F sgn(dθ/dt) (and ω_d)"
    corrected: "K1 F (1 + T2 d/dt) sgn(dθ/dt), i.e. the state-space model of spec 3.1 (ω_a)"
    reason: "only this form gives the paper's own (1.23) with numerator s(s+2ζ2) (spec C10)"
    effect: "defines the simulated third-order model"
  - id: c11_h_prime
    targets: [hirai_fig1_14]
    where: "eq. (1.25), L435"
    printed: "h′ = h/√c; r = √(c−(b/2)²)"
    corrected: "h′ = h/c; γ = √(c−(b/2)²)"
    reason: "the step response of h/(s²+bs+c) has DC level h/c, and h/c = d/a makes the velocity DC gain zero (spec C11)"
    effect: "≤ 2 % on the limit curves (ω = 1, (0.4, 0.5): 0.3866 printed vs 0.3806); drawn dotted in Fig 1.14"
  - id: c12_c13_eq1_27_1_29
    targets: [hirai_fig1_14]
    where: "eqs. (1.27), (1.29), L449–L470"
    printed: "γD, γE in the g-term of (1.27); P = −h′γD+(γ−bh′/2)E, Q = C(γ−bh′/2)D+h′γE; n′; ε+φ"
    corrected: "gD, gE; P = −h′γD+(g−bh′/2)E; Q = (g−bh′/2)D+h′γE; h′; ξ+φ"
    reason: "re-derived from (1.25); OCR confused g and γ (spec C12, C13); the corrected waveform agrees with the simulation to 2e-10"
    effect: "defines the third-order limit curves"
  - id: c14_c16_relay_symbols
    targets: [hirai_fig2_5, hirai_fig2_6, hirai_fig2_9, hirai_fig2_11]
    where: "(2.1) L536; L697, L723, L731"
    printed: "x(0) = k/2; 「k=0」; 「ω≠0 なるリレーにヒステリシスのある場合」"
    corrected: "x(0) = h/2; h = 0; h ≠ 0"
    reason: "h is the hysteresis width of the relay (spec C14, C16)"
  - id: c20_c21_stability_constants
    targets: [hirai_text_ch2_stability]
    where: "(2.51) L889, (2.53) L907"
    printed: "d = exp(−T1/T1); θ0″ factor (KM/T1)·1/(1+d)…"
    corrected: "d = exp(−T/T1) = exp(−π/(ωT1)); the printed (2.53) equals (KM/4T1)(1−α²), while (2.28) with the exact θ″(t2±0) = (KM/T1)(1∓α) gives (KM/2T1)(1−α²)"
    reason: "pole −1/T1 sampled with period T = π/ω (C20); factor 2 inconsistency between (2.28) and (2.53) (C21). All three readings are computed (FRICTION_GAIN_RULES)"
    effect: "the printed factor yields the paper's verdict 「stable」; the consistent harmonic-mean factor would flag the self-oscillation unstable; the exact linearisation gives the neutral root Z = −1"
  - id: c22_jury_third_condition
    targets: [hirai_text_ch2_stability]
    where: "(2.56) L923"
    printed: "a0(a2−a0) + (a3−a0)a3 > 0"
    corrected: "a0(a0−a2) + a3(a1−a3) > 0 (with a0 > 0; |a3| < a0 also needed)"
    reason: "bilinear map plus Hurwitz gives c1c2−c0c3 = 8(a0²−a3²−a0a2+a1a3) (spec C22); the printed form is negative for a stable cubic (entry ch2_stability_jury_printed_wrong). Stability is decided here by the roots (numpy.roots), not by (2.56)"
  - id: c23_c24_graphical
    targets: [hirai_fig2_13, hirai_fig2_14]
    where: "(2.64) L965, (2.65) L969"
    printed: "f(t) = (4M/π)Σ…; A(ω0) exp[jφ(ω0)] with α_n = tan⁻¹(V/U)"
    corrected: "f(t) = (4F/π)Σ sin nω0(t−φ2/ω0)/n; α_n = atan2(V, U) ∈ (−π, −π/2)"
    reason: "friction amplitude is F ((2.67) already uses 4FK/π); the arg of 1/(s(1+T1s)) is in the third quadrant (spec C23, C24)"
  - id: c_notation_ch1_2
    targets: [hirai_fig1_6, hirai_fig1_7, hirai_fig1_8, hirai_fig1_9, hirai_fig2_6, hirai_fig2_10, hirai_text_ch2_stability, hirai_fig2_14]
    where: "L178 (C1), (1.7) L240 (C4), (1.13) L291 (C6), L265–L343 (C9), L623/L999 (C15), (2.28)/(2.35) (C17), (2.30)/(2.33) (C18), (2.49) L873 (C19), L1011 (C25), L1018 (C26)"
    printed: "T_t, K_t; s/k; τa(+0) = θ̈+2ζθ̇+F; x(τ), F/K_A, 「どの値」; T_f, T_I; df′(θ)/dθ′, |θ″(φ2/ω)|; ⊕; d_v^{(1−φ2)/π}; struck-through 図2.4.4 / 図2.5.4; Tyarkin"
    corrected: "T1, K1; s/K; τa(+0) = K{θ̈+2ζθ̇}+F; r(τ), F/KA, 「ζ の値」; T1; df(θ′)/dθ′, |θ0″(φ2/ω)|; Θ′_d; d_v^{1−φ2/π}; 第2.14図 / 第2.5図; Tsypkin"
    reason: "OCR and typesetting slips in symbols and references (spec C1, C4, C6, C9, C15, C17–C19, C25, C26); each is fixed by dimensional consistency or by the surrounding text"
    effect: "notation only: none changes a computed curve (C6 leaves (1.15) unchanged; C19 is already the form used in the pulse transfer functions (2.51))"
  - id: c27_appendix_T1
    targets: [hirai_table_appendix]
    where: "App. 1, L2570ff"
    printed: "T_i"
    corrected: "T1"
    reason: "OCR; the table rows use the time constant T1 (spec C27)"

assumptions:
  # ---------------------------------------------------------------- chapters 1-2
  - id: a1_fig1_7_zeta
    targets: [hirai_fig1_7]
    parameter: "ζ family of Fig 1.7"
    value: "0.2, 0.4, 0.6, 0.8, 1.0"
    reason: "not printed (spec A1); the claims checked hold for any family"
  - id: a1_fig1_8_9_family
    targets: [hirai_fig1_8, hirai_fig1_9]
    parameter: "ζ and F/KA family of Figs 1.8, 1.9"
    value: "ζ = 0.6; F/KA = 0, 0.1, 0.2, 0.3, 0.4"
    reason: "not printed; ζ = 0.6 is the only ζ printed in ch. 1 (Fig 1.6) (spec A1)"
  - id: a4_xi_sign
    targets: [hirai_fig1_9]
    parameter: "sign of the plotted phase"
    value: "ξ as defined by (1.10) (input phase at the upward velocity zero crossing)"
    reason: "the figure is lost; the text fixes only 「線形系よりも位相が進む」 (spec A4)"
  - id: a12_fig1_10_11_overlay
    targets: [hirai_fig1_10, hirai_fig1_11]
    parameter: "ζ and F/KA of the theory overlay"
    value: "ζ = 0.6; F/KA = 0, 0.1, 0.2, 0.3, 0.4; ω = ω_a/18.8"
    reason: "the rig's ζ and amplifier gain K′ (F/KA = F_v/(K′A_v)) are not given; the measurements are lost (spec A12)"
  - id: a2_fig2_8_9_parameters
    targets: [hirai_fig2_8, hirai_fig2_9]
    parameter: "KM, T1 and F/M family of Figs 2.8, 2.9"
    value: "KM = 50, T1 = 0.1; F/M = 0, 0.2, 0.4, 0.6, 0.8"
    reason: "only h is stated; KM = 50, T1 = 0.1 are the only values used anywhere in ch. 2 (spec A2)"
  - id: a5_fig2_10_h
    targets: [hirai_fig2_10]
    parameter: "h of Fig 2.10"
    value: "0 (sets only the phase of the overlaid input)"
    reason: "not stated; the velocity waveform does not depend on h or A (spec A5); h = 10 would give φ1 = 25.42°"
  - id: a2_a6_fig2_11
    targets: [hirai_fig2_11]
    parameter: "A, KM, T1, F/M family and sign of φ in Fig 2.11"
    value: "A = 10, KM = 50, T1 = 0.1, F/M = 0, 0.2, 0.4, 0.6, 0.8; φ plotted = −(φ1+φ2)"
    reason: "A not stated (Fig 2.10 value used); the sign is the only reading consistent with L729 (asymptote > −90°, increasing with F/M) (spec A2, A6)"
  - id: a3_fig2_13_14_h
    targets: [hirai_fig2_13, hirai_fig2_14]
    parameter: "h and F/M family of Figs 2.13, 2.14"
    value: "h = 10; F/M = 0, 0.2, 0.4, 0.6, 0.8 (Fig 2.13)"
    reason: "h is not restated; the solid curves of Fig 2.14 are 「正確な計算」 of Fig 2.5, which has h = 10 (spec A3)"
  - id: a7_stability_cases
    targets: [hirai_text_ch2_stability]
    parameter: "operating points of the stability verdict"
    value: "self-oscillation h = 10, F/M = 0.1, 0.2, 0.5, 0.9; forced [A, ω, F/M, h] = [10, 20, 0.1, 0], [10, 20, 0.1, 10], [10, 8, 0.4, 0], [10, 5, 0.2, 10]"
    reason: "the paper gives the verdict without numbers (L927); the cases of spec 4.4 are used"
  - id: a_claim_thresholds
    targets: [hirai_fig1_7, hirai_fig1_8]
    parameter: "thresholds of the qualitative predicates"
    value: "Fig 1.7 「ほとんど変化しない」: relative spread over ζ at ω = 10 ≤ 0.10; Fig 1.8 「固有角周波数の近傍」: |ln ω_peak| ≤ ln 1.25 for F/KA ≤ 0.2"
    reason: "qualitative wording; the thresholds were fixed after reading the spec's tabulated values (spread 0.075 at ω = 10 vs 0.70 at ω = 0.5), before running the builders; the threshold-free companion entries (monotone in ζ / in F/KA) do not depend on them"

entries:
  # ================================================================ chapter 1
  - id: ch1_fig1_6_xi_deg
    target: hirai_fig1_6
    quantity: input phase ξ at the upward velocity zero crossing [deg]
    parameters: {omega: 2, zeta: 0.6, F_over_KA: 0.2}
    value: 36.532
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of 36.532 (spec 8 regression value)
    source: spec 2.4 Fig 1.6 [DER] 「ξ=0.637605 rad = 36.53°」 from (1.10) at the printed ω=2, ζ=0.6, F/KA=0.2
      (L265)
    kind: derived
  - id: ch1_fig1_6_vmax
    target: hirai_fig1_6
    quantity: θ̇max/A
    value: 0.42648
    tolerance: {abs: 5.0e-06}
    tolerance_reason: half a unit of the 5th decimal the spec tabulates
    source: spec 2.4 Fig 1.6 [DER] 「θ̇max/A=0.42648 at τ≈0.848」
    kind: derived
  - {id: ch1_fig1_6_not_sticking, target: hirai_fig1_6, quantity: the printed case lies below the sticking
      limit (0.4322), value: true, source: 'L265–L271: the figure shows a waveform computed from (1.9),
      which holds only without sticking (implicit in the paper, hence derived)', kind: derived}
  - {id: ch1_fig1_6_sim_waveform, target: hirai_fig1_6, quantity: 'max |θ̇_sim − θ̇_closed|/A over one period
      (simulation from rest, 40 periods)', value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853,
      rtol 1e-10, atol 1e-12, events located on the dense output) vs closed form: errors are ~1e-10 or below,
      bound 1e-6 (spec 8)', source: 'spec 2.4 Fig 1.6: simulation of (1.4) reproduces the waveform to 2e-12',
    kind: derived}
  - {id: ch1_fig1_6_sim_xi, target: hirai_fig1_6, quantity: '|ξ_sim − ξ_closed| [rad]', value: 1.0e-06,
    compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located on the dense
      output) vs closed form: errors are ~1e-10 or below, bound 1e-6 (spec 8)', source: spec 2.4 Fig 1.6
      (ξ to 4e-12), kind: derived}
  - id: ch1_fig1_7_lim_z06_w05
    target: hirai_fig1_7
    quantity: (F/KA) at the sticking limit, (1.17) with corrected (1.18)
    parameters: {omega: 0.5, zeta: 0.6}
    value: 0.1333
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 2.4 Fig 1.7 check table [DER] (ζ=0.6, ω=0.5)
    kind: derived
  - id: ch1_fig1_7_lim_z06_w1
    target: hirai_fig1_7
    quantity: (F/KA) at the sticking limit, (1.17) with corrected (1.18)
    parameters: {omega: 1.0, zeta: 0.6}
    value: 0.3407
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 2.4 Fig 1.7 check table [DER] (ζ=0.6, ω=1.0)
    kind: derived
  - id: ch1_fig1_7_lim_z06_w2
    target: hirai_fig1_7
    quantity: (F/KA) at the sticking limit, (1.17) with corrected (1.18)
    parameters: {omega: 2.0, zeta: 0.6}
    value: 0.4322
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 2.4 Fig 1.7 check table [DER] (ζ=0.6, ω=2.0)
    kind: derived
  - id: ch1_fig1_7_lim_z02_w1
    target: hirai_fig1_7
    quantity: (F/KA) at the sticking limit, (1.17) with corrected (1.18)
    parameters: {omega: 1.0, zeta: 0.2}
    value: 0.5775
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 2.4 Fig 1.7 check table [DER] (ζ=0.2, ω=1.0)
    kind: derived
  - id: ch1_fig1_7_lim_z10_w5
    target: hirai_fig1_7
    quantity: (F/KA) at the sticking limit, (1.17) with corrected (1.18)
    parameters: {omega: 5.0, zeta: 1.0}
    value: 0.4504
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 2.4 Fig 1.7 check table [DER] (ζ=1.0, ω=5.0)
    kind: derived
  - id: ch1_fig1_7_high_freq_asymptote
    target: hirai_fig1_7
    quantity: (F/KA)_lim at ω = 1e4, ζ = 0.6
    value: 0.537029
    tolerance: {abs: 0.0001}
    tolerance_reason: 'the limit converges as O(1/ω): at ω = 1e4 the remaining gap is ~3e-5 (spec 8)'
    source: 'spec 2.3 [DER] 「ω→∞: (F/KA)_lim → 2/√(4+π²) = 0.537029 for any ζ」'
    kind: derived
  - id: ch1_fig1_7_low_freq_asymptote
    target: hirai_fig1_7
    quantity: (F/KA)_lim / (ω²/2) at ω = 0.01, ζ = 0.6
    value: 1.0
    tolerance: {abs: 0.001}
    tolerance_reason: O(ω²) correction; 1e-3 covers it at ω = 0.01 for ζ ≤ 1
    source: 'spec 2.3 [DER] 「ω→0: (F/KA)_lim → ω²/2 for any ζ」'
    kind: derived
  - {id: ch1_fig1_7_claim_high_freq_zeta_independent, target: hirai_fig1_7, quantity: relative spread (max−min)/mean
      of the limit over the ζ family at ω = 10, value: 0.1, compare: le, source: 'L320 「高周波域では出力に停滞現象を生じない領域は
      ζ の値によってほとんど変化しない」 (OCR 「どの値」, C9)', kind: claim, note: 'threshold chosen before running the builder,
      see assumption a_claim_thresholds'}
  - {id: ch1_fig1_7_claim_low_freq_smaller_zeta_wider, target: hirai_fig1_7, quantity: at ω = 0.5 the limit
      decreases strictly with ζ, value: true, source: L320 「低周波域では ζ の値が小さいほど出力に停滞現象を生じない領域がひろがる」, kind: claim}
  - id: ch1_fig1_7_printed_c7_w2
    target: hirai_fig1_7
    quantity: limit with (1.18) as printed (no ζ factor), ζ = 0.6, ω = 2
    value: 0.395
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal the spec quotes
    source: spec C7 「the printed form changes the limit … 0.395 instead of 0.432」
    kind: derived
  - {id: ch1_fig1_7_valid_nonsticking, target: hirai_fig1_7, quantity: 'on every limit curve θ̇ > 0 on (0,
      T) (one sign change per half-period), ζ ≥ 0.2', value: true, source: 'spec A8 [DER] 「ζ ∈ {0.2,…,1.0}
      had no failure on 0.05–20」', kind: derived}
  - {id: ch1_fig1_7_sim_below_no_stick, target: hirai_fig1_7, quantity: 'stuck-time fraction of the simulation
      at 0.97 × limit (ω = 2, ζ = 0.6)', value: 0.0, compare: le, tolerance_reason: 'spec 2.4 Fig 1.7 cross-check:
      at 0.97× the limit no sticking (stuck fraction exactly 0), at 1.03× sticking appears (0.6–2 % of the
      period); > 0 is the predicate', source: spec 2.4 Fig 1.7 independent cross-check, kind: derived}
  - {id: ch1_fig1_7_sim_above_sticks, target: hirai_fig1_7, quantity: 'stuck-time fraction at 1.03 × limit
      (ω = 2, ζ = 0.6)', value: 0.001, compare: ge, tolerance_reason: 'spec 2.4 Fig 1.7 cross-check: at
      0.97× the limit no sticking (stuck fraction exactly 0), at 1.03× sticking appears (0.6–2 % of the
      period); > 0 is the predicate', source: spec 2.4 Fig 1.7 independent cross-check, kind: derived}
  - id: ch1_fig1_8_linear_peak
    target: hirai_fig1_8
    quantity: '|θ̇max/A| (ζ = 0.6)'
    parameters: {omega: 1.0, F_over_KA: 0.0, zeta: 0.6}
    value: 0.8333
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 2.4 Fig 1.8 check table [DER] (F/KA=0.0, ω=1.0); F/KA = 0, ω = 1 is the linear peak 1/(2ζ)
    kind: derived
  - id: ch1_fig1_8_f01_w1
    target: hirai_fig1_8
    quantity: '|θ̇max/A| (ζ = 0.6)'
    parameters: {omega: 1.0, F_over_KA: 0.1, zeta: 0.6}
    value: 0.7336
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 2.4 Fig 1.8 check table [DER] (F/KA=0.1, ω=1.0); F/KA = 0, ω = 1 is the linear peak 1/(2ζ)
    kind: derived
  - id: ch1_fig1_8_f02_w08
    target: hirai_fig1_8
    quantity: '|θ̇max/A| (ζ = 0.6)'
    parameters: {omega: 0.8, F_over_KA: 0.2, zeta: 0.6}
    value: 0.6215
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 2.4 Fig 1.8 check table [DER] (F/KA=0.2, ω=0.8); F/KA = 0, ω = 1 is the linear peak 1/(2ζ)
    kind: derived
  - id: ch1_fig1_8_f04_w2
    target: hirai_fig1_8
    quantity: '|θ̇max/A| (ζ = 0.6)'
    parameters: {omega: 2.0, F_over_KA: 0.4, zeta: 0.6}
    value: 0.3051
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 2.4 Fig 1.8 check table [DER] (F/KA=0.4, ω=2.0); F/KA = 0, ω = 1 is the linear peak 1/(2ζ)
    kind: derived
  - id: ch1_fig1_8_onset_f03
    target: hirai_fig1_8
    quantity: sticking-onset frequency ω_c for F/KA = 0.3
    value: 0.8494
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 2.4 Fig 1.8 table [DER] (ω_c column)
    kind: derived
  - id: ch1_fig1_8_boundary_w1
    target: hirai_fig1_8
    quantity: '|θ̇max/A| on the hatched-region boundary at ω = 1'
    value: 0.51
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 2.4 Fig 1.8 「Hatched boundary (ζ=0.6) … (1, 0.3407, 0.5100)」
    kind: derived
  - {id: ch1_fig1_8_claim_peak_near_natural, target: hirai_fig1_8, quantity: max |ln ω_peak| of the gain
      curves with F/KA ≤ 0.2, value: 0.2231, compare: le, source: L347 「このサーボ機構の固有角周波数の近傍で利得が最大になる」, kind: claim,
    note: '0.2231 = ln 1.25; threshold: assumption a_claim_thresholds'}
  - {id: ch1_fig1_8_claim_gain_drops_with_friction, target: hirai_fig1_8, quantity: at every ω the gain
      decreases strictly with F/KA (where the curves exist), value: true, source: L347 「F/KA の値が大きくなると利得が低下し、ついには出力に停滞現象を生ずる」,
    kind: claim}
  - {id: ch1_fig1_8_sim_vmax, target: hirai_fig1_8, quantity: '|θ̇max_sim − θ̇max_closed| at ω = 1, F/KA
      = 0.2', value: 1.0e-06, compare: le, tolerance_reason: 'simulated max read on a 2001-point grid of
      the dense output: grid error ≤ θ̈''s curvature × (π/2000)² / 8 ≈ 1e-7; bound 1e-6', source: spec 2.4
      Fig 1.8 cross-check (0.426477 vs 0.426477 at the Fig 1.6 point), kind: derived}
  - id: ch1_fig1_9_f02_w2
    target: hirai_fig1_9
    quantity: ξ [deg], F/KA = 0.2, ω = 2
    value: 36.53
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal the spec tabulates
    source: spec 2.4 Fig 1.9 check table [DER]
    kind: derived
  - id: ch1_fig1_9_f04_w5
    target: hirai_fig1_9
    quantity: ξ [deg], F/KA = 0.4, ω = 5
    value: 38.25
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source: spec 2.4 Fig 1.9 check table [DER]
    kind: derived
  - id: ch1_fig1_9_circle_f02_omega
    target: hirai_fig1_9
    quantity: circle (sticking onset) ω_c for F/KA = 0.2
    value: 0.6214
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 2.4 Fig 1.9 「−37.67 (0.6214)」
    kind: derived
  - id: ch1_fig1_9_circle_f02_xi
    target: hirai_fig1_9
    quantity: ξ at the circle for F/KA = 0.2 [deg]
    value: -37.67
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source: spec 2.4 Fig 1.9 check table [DER]
    kind: derived
  - id: ch1_fig1_9_dashed_w20
    target: hirai_fig1_9
    quantity: sticking-limit locus ξ_lim at ω = 20 [deg]
    value: 31.45
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source: spec 2.4 Fig 1.9 「Dashed locus ξ_lim … 31.45° (20)」
    kind: derived
  - id: ch1_fig1_9_dashed_asymptote
    target: hirai_fig1_9
    quantity: ξ_lim at ω = 1e5 [deg]
    value: 32.48
    tolerance: {abs: 0.01}
    tolerance_reason: 2nd decimal of the spec plus the O(1/ω) convergence (≈1e-3 deg at ω = 1e5)
    source: spec 2.3 「At the limit, ξ → 90° − arcsin(π/√(4+π²)) = 32.48°」
    kind: derived
  - {id: ch1_fig1_9_curves_cross_at_beta, target: hirai_fig1_9, quantity: 'spread of ξ over the F/KA family
      at ω = β = √(1−ζ²) [deg]', value: 1.0e-09, compare: le, tolerance_reason: exact identity; 1e-9 deg
      covers rounding, source: 'spec 2.3 [DER] 「At ω = β … sin βT = 0, so every F/KA curve of Fig 1.9 crosses
      the linear (F=0) curve」', kind: derived}
  - {id: ch1_fig1_9_claim_friction_leads_high_freq, target: hirai_fig1_9, quantity: 'at ω = 5, ξ decreases
      strictly with F/KA (phase lead over the linear curve grows)', value: true, source: L356 「F/KA の値が大きくなるほど高周波域では線形系よりも位相が進むようになり」,
    kind: claim}
  - id: ch1_fig1_9_printed_c8_w2
    target: hirai_fig1_9
    quantity: ξ [deg] from (1.20) as printed (factor B1 instead of 1/B1), F/KA = 0.2, ω = 2
    value: 47.3685
    tolerance: {abs: 5.0e-05}
    tolerance_reason: regression of a closed form; 4th decimal in degrees
    source: correction c8_eq1_20_gain_factor; regression value computed by this project (the corrected value
      is 36.532°), drawn dotted in Fig 1.9
    kind: derived
  - {id: ch1_fig1_9_sim_xi, target: hirai_fig1_9, quantity: '|ξ_sim − ξ_closed| [rad] at ω = 3, F/KA = 0.3',
    value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located
      on the dense output) vs closed form: errors are ~1e-10 or below, bound 1e-6 (spec 8)', source: spec
      2.5 cross-check recipe, kind: derived}
  - id: ch1_fig1_10_overlay_omega0
    target: hirai_fig1_10
    quantity: ω_a of the linear overlay's gain peak [rad/s]
    value: 18.8
    tolerance: {abs: 0.4}
    tolerance_reason: the overlay's log grid step at 18.8 rad/s is 2 % (0.37 rad/s); the peak is read on
      the grid
    source: 'L367 第1.10図 「振幅特性 (実験値: ω0 = 18.8)」; checks the scaling of the theory overlay only (no measured
      data: not an agreement)'
    kind: derived
  - id: ch1_fig1_11_overlay_omega0
    target: hirai_fig1_11
    quantity: ω_a where the linear overlay's phase crosses 0 [rad/s]
    value: 18.8
    tolerance: {abs: 0.05}
    tolerance_reason: linear interpolation between grid points of a smooth curve; 0.05 rad/s ≪ the 2 % grid
      step
    source: 'L371 第1.11図 「位相特性 (実験値: ω0 = 18.8)」; checks the scaling of the theory overlay only'
    kind: derived
  - id: ch1_fig1_14_a_case1
    target: hirai_fig1_14
    quantity: real root −a of s³+1.8s²+0.8s+1 (ζ1 = 0.4, ζ2 = 0.5)
    value: 1.678347
    tolerance: {abs: 5.0e-07}
    tolerance_reason: half a unit of the 6th decimal
    source: spec 3.4 factorization [DER] 「Roots −1.678347, −0.060826 ± 0.769496j」
    kind: derived
  - {id: ch1_fig1_14_h1_equals_d_over_a, target: hirai_fig1_14, quantity: '|h′ − d/a| with h′ = h/c', value: 1.0e-12,
    compare: le, tolerance_reason: 'exact identity, rounding only', source: 'spec 3.2 「h′=h/c=d/a, so the
      constant (d/a−h′) is identically 0」', kind: derived}
  - id: ch1_fig1_14_case1_w07
    target: hirai_fig1_14
    quantity: F/(K2A) at the sticking limit, corrected (1.29)
    parameters: {omega: 0.7, zeta1: 0.4, zeta2: 0.5}
    value: 0.5457
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 3.4 check table [DER] ((ζ1,ζ2)=(0.4, 0.5), ω=0.7); the cases are printed at L470
    kind: derived
  - id: ch1_fig1_14_case1_w1
    target: hirai_fig1_14
    quantity: F/(K2A) at the sticking limit, corrected (1.29)
    parameters: {omega: 1.0, zeta1: 0.4, zeta2: 0.5}
    value: 0.3806
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 3.4 check table [DER] ((ζ1,ζ2)=(0.4, 0.5), ω=1.0); the cases are printed at L470
    kind: derived
  - id: ch1_fig1_14_case2_w1
    target: hirai_fig1_14
    quantity: F/(K2A) at the sticking limit, corrected (1.29)
    parameters: {omega: 1.0, zeta1: 0.4, zeta2: 1.5}
    value: 0.4967
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 3.4 check table [DER] ((ζ1,ζ2)=(0.4, 1.5), ω=1.0); the cases are printed at L470
    kind: derived
  - id: ch1_fig1_14_case2_w2
    target: hirai_fig1_14
    quantity: F/(K2A) at the sticking limit, corrected (1.29)
    parameters: {omega: 2.0, zeta1: 0.4, zeta2: 1.5}
    value: 0.4127
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 3.4 check table [DER] ((ζ1,ζ2)=(0.4, 1.5), ω=2.0); the cases are printed at L470
    kind: derived
  - id: ch1_fig1_14_low_freq_asymptote
    target: hirai_fig1_14
    quantity: (F/K2A)_lim / (ω²/2) at ω = 0.02, (0.4, 0.5)
    value: 1.0006
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 3.4 「ω→0 gives (F/K2A)_lim/(ω²/2)→1 (1.0006 at ω=0.02)」
    kind: derived
  - id: ch1_fig1_14_large_zeta2_recovers_2nd_order
    target: hirai_fig1_14
    quantity: limit at ω = 1 for (ζ1, ζ2) = (0.4, 200)
    value: 0.4367
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 3.4 「with ζ2=200, 0.4367 vs 0.4360 at ω=1」 (ζ2→∞ recovers the second-order curve)
    kind: derived
  - id: ch1_fig1_14_printed_h1_w1
    target: hirai_fig1_14
    quantity: limit at ω = 1, (0.4, 0.5) with the printed h′ = h/√c
    value: 0.3866
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: 'spec 3.4 「With the printed h′=h/√c … ω=1: 0.3866 vs 0.3806」'
    kind: derived
  - {id: ch1_fig1_14_sim_below_no_stick, target: hirai_fig1_14, quantity: 'stuck fraction at 0.97 × limit
      ((0.4, 1.5), ω = 1)', value: 0.0, compare: le, tolerance_reason: 'spec 2.4 Fig 1.7 cross-check: at
      0.97× the limit no sticking (stuck fraction exactly 0), at 1.03× sticking appears (0.6–2 % of the
      period); > 0 is the predicate', source: 'spec 3.4 cross-check 「At 0.97× the limit: no sticking」',
    kind: derived}
  - {id: ch1_fig1_14_sim_above_sticks, target: hirai_fig1_14, quantity: 'stuck fraction at 1.03 × limit
      ((0.4, 1.5), ω = 1)', value: 0.001, compare: ge, tolerance_reason: 'spec 2.4 Fig 1.7 cross-check:
      at 0.97× the limit no sticking (stuck fraction exactly 0), at 1.03× sticking appears (0.6–2 % of the
      period); > 0 is the predicate', source: 'spec 3.4 cross-check 「At 1.03×: sticking」', kind: derived}
  # ================================================================ chapter 2
  - id: ch2_fig2_5_omega0_a0
    target: hirai_fig2_5
    quantity: self-oscillation ω0 [rad/s]
    parameters: {F_over_M: 0.0}
    value: 8.0094
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 4.2 Fig 2.5 check table [DER] (F/M=0.0; KM=50, h=10, T1=0.1 printed at L610)
    kind: derived
  - id: ch2_fig2_5_omega0_a02
    target: hirai_fig2_5
    quantity: self-oscillation ω0 [rad/s]
    parameters: {F_over_M: 0.2}
    value: 7.4799
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 4.2 Fig 2.5 check table [DER] (F/M=0.2; KM=50, h=10, T1=0.1 printed at L610)
    kind: derived
  - id: ch2_fig2_5_omega0_a05
    target: hirai_fig2_5
    quantity: self-oscillation ω0 [rad/s]
    parameters: {F_over_M: 0.5}
    value: 5.8008
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 4.2 Fig 2.5 check table [DER] (F/M=0.5; KM=50, h=10, T1=0.1 printed at L610)
    kind: derived
  - id: ch2_fig2_5_omega0_a09
    target: hirai_fig2_5
    quantity: self-oscillation ω0 [rad/s]
    parameters: {F_over_M: 0.9}
    value: 1.4906
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 4.2 Fig 2.5 check table [DER] (F/M=0.9; KM=50, h=10, T1=0.1 printed at L610)
    kind: derived
  - id: ch2_fig2_5_phi2_deg_a0
    target: hirai_fig2_5
    quantity: φ2 [deg], F/M = 0
    value: 30.91
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source: spec 4.2 Fig 2.5 check table [DER]
    kind: derived
  - id: ch2_fig2_5_phi2_deg_a02
    target: hirai_fig2_5
    quantity: φ2 [deg], F/M = 0.2
    value: 21.47
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source: spec 4.2 Fig 2.5 check table [DER]
    kind: derived
  - {id: ch2_fig2_5_claim_omega0_decreasing_accelerating, target: hirai_fig2_5, quantity: 'ω0 decreases
      with F/M, with a slope whose magnitude grows', value: true, source: L610 「自励振動の角周波 ω0 は減少し、その変化の割合はクーロン摩擦トルクが小さいところでは比較的小さく、…大きくなるほど大きくなる」,
    kind: claim}
  - {id: ch2_fig2_5_claim_phi2_decreasing_fastest_at_small, target: hirai_fig2_5, quantity: 'φ2 decreases
      with F/M, faster at the small-F/M end than at the large end', value: true, source: L610 「位相差 φ2 もクーロン摩擦トルクの増加と共に減少し、その変化の割合はクーロン摩擦トルクが小さいほど大きい」,
    kind: claim}
  - {id: ch2_fig2_5_generic_relay_solver_a0, target: hirai_fig2_5, quantity: '|ω0 of relay_limit_cycle(50/(s(0.1s+1)),
      h=10) − ω0 of Φ(T) = h/2KM| (F/M = 0)', value: 1.0e-09, compare: le, tolerance_reason: both are exact;
      brentq tolerance 1e-14 in T, source: 'independent: the general Tsypkin/periodic-solution solver vs
      the paper''s frequency equation (2.8), (2.12)', kind: derived}
  - {id: ch2_fig2_5_sim_omega0_a02, target: hirai_fig2_5, quantity: '|ω0_sim − ω0| [rad/s], F/M = 0.2',
    value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located
      on the dense output) vs closed form: errors are ~1e-10 or below, bound 1e-6 (spec 8)', source: 'spec
      4.6 「done: 7.4799/0.3747 at F/M=0.2, to 1e-4」', kind: derived}
  - {id: ch2_fig2_5_sim_phi2_a02, target: hirai_fig2_5, quantity: '|φ2_sim − φ2| [rad], F/M = 0.2', value: 1.0e-06,
    compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located on the dense
      output) vs closed form: errors are ~1e-10 or below, bound 1e-6 (spec 8)', source: spec 4.6, kind: derived}
  - id: ch2_fig2_6_omega0
    target: hirai_fig2_6
    quantity: ω0 [rad/s]
    value: 7.47985
    tolerance: {abs: 5.0e-06}
    tolerance_reason: half a unit of the 5th decimal the spec tabulates
    source: spec 4.2 Fig 2.6 [DER] (parameters printed in the caption, L621)
    kind: derived
  - id: ch2_fig2_6_half_period
    target: hirai_fig2_6
    quantity: half-period T [s]
    value: 0.420007
    tolerance: {abs: 5.0e-07}
    tolerance_reason: half a unit of the 6th decimal
    source: spec 4.2 Fig 2.6 [DER]
    kind: derived
  - id: ch2_fig2_6_t2
    target: hirai_fig2_6
    quantity: t2 (velocity reversal after the relay switch) [s]
    value: 0.0500879
    tolerance: {abs: 5.0e-08}
    tolerance_reason: half a unit of the 7th decimal
    source: spec 4.2 Fig 2.6 [DER]
    kind: derived
  - id: ch2_fig2_6_theta0
    target: hirai_fig2_6
    quantity: θ(0) = −h/2
    value: -5.0
    tolerance: {abs: 1.0e-09}
    tolerance_reason: exact by construction of the root; brentq tolerance
    source: '(2.12) with antiperiodicity: θ(0) = −θ(T) = −h/2; spec 「θ(0)=−5.000」'
    kind: derived
  - id: ch2_fig2_6_theta_min
    target: hirai_fig2_6
    quantity: minimum θ(t2)
    value: -5.8958
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 4.2 Fig 2.6 [DER]
    kind: derived
  - id: ch2_fig2_6_velocity_end
    target: hirai_fig2_6
    quantity: θ′(T−0) [rad/s]
    value: 39.01
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source: spec 4.2 Fig 2.6 [DER] 「θ′(0)=−39.010, θ′(T)=+39.010」
    kind: derived
  - id: ch2_fig2_6_accel_before_t2
    target: hirai_fig2_6
    quantity: θ″(t2−0) = (KM/T1)(1+α)
    value: 600.0
    tolerance: {abs: 0.01}
    tolerance_reason: 'one-sided difference with step 1e-7 s: truncation ≤ θ‴·1e-7/2 ≈ 3e-4'
    source: spec 4.2 「θ″ jumps at t2 from (KM/T1)(1+α)=600 to (KM/T1)(1−α)=400」
    kind: derived
  - id: ch2_fig2_6_accel_after_t2
    target: hirai_fig2_6
    quantity: θ″(t2+0) = (KM/T1)(1−α)
    value: 400.0
    tolerance: {abs: 0.01}
    tolerance_reason: as ch2_fig2_6_accel_before_t2
    source: spec 4.2 Fig 2.6 [DER]
    kind: derived
  - {id: ch2_fig2_6_sim_waveform, target: hirai_fig2_6, quantity: 'max |θ_sim − θ_closed| over one period
      [rad]', value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12,
      events located on the dense output) vs closed form: errors are ~1e-10 or below, bound 1e-6 (spec 8)',
    source: spec 4.6 cross-check recipe, kind: derived}
  - id: ch2_fig2_8_a0_w2
    target: hirai_fig2_8
    quantity: A_min = |KM Φ(π/ω) − h/2|, h = 10
    parameters: {F_over_M: 0.0, omega: 2}
    value: 29.27
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source: spec 4.3 Fig 2.8 check table [DER] (F/M=0.0, ω=2)
    kind: derived
  - id: ch2_fig2_8_a02_w10
    target: hirai_fig2_8
    quantity: A_min = |KM Φ(π/ω) − h/2|, h = 10
    parameters: {F_over_M: 0.2, omega: 10}
    value: 1.954
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source: spec 4.3 Fig 2.8 check table [DER] (F/M=0.2, ω=10)
    kind: derived
  - id: ch2_fig2_8_a06_w20
    target: hirai_fig2_8
    quantity: A_min = |KM Φ(π/ω) − h/2|, h = 10
    parameters: {F_over_M: 0.6, omega: 20}
    value: 4.418
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source: spec 4.3 Fig 2.8 check table [DER] (F/M=0.6, ω=20)
    kind: derived
  - id: ch2_fig2_8_a08_w4
    target: hirai_fig2_8
    quantity: A_min = |KM Φ(π/ω) − h/2|, h = 10
    parameters: {F_over_M: 0.8, omega: 4}
    value: 1.651
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source: spec 4.3 Fig 2.8 check table [DER] (F/M=0.8, ω=4)
    kind: derived
  - {id: ch2_fig2_8_claim_notch_at_omega0, target: hirai_fig2_8, quantity: 'distance of each curve''s grid
      minimum from the Fig 2.5 ω0, in grid steps', value: 1.0, compare: le, source: L690–L697 「この基本調波振動の発生領域内で
      A=0 となる角周波数は、前節に求めた … 自励振動の角周波数 ω0 を与える」, kind: claim, note: ≤ 1 grid step of the 1200-point log grid}
  - {id: ch2_fig2_8_claim_finite_band_with_hysteresis, target: hirai_fig2_8, quantity: 'with h = 10 and
      A = 0.8·h/2 = 4 (F/M = 0.2) the set {ω : A_min(ω) ≤ A} is one bounded interval inside the ω grid',
    value: true, source: 'L731 「ヒステリシスのある場合にも … 入力信号の振幅によつては、ある角周波数の範囲でのみ φ の曲線が得られ、その両側では基本調波振動を発生しない場合がある」
      (OCR 「ω≠0」 = h≠0, C16)', kind: claim, note: 'A = 0.8·h/2 chosen before computing: any A < h/2 qualifies
      since A_min → h/2 as ω → ∞'}
  - {id: ch2_fig2_8_notch_zero, target: hirai_fig2_8, quantity: max over F/M of A_min(ω0(F/M)), value: 1.0e-09,
    compare: le, tolerance_reason: exact identity (same Φ(T) root); rounding only, source: 'same claim,
      evaluated exactly at ω0', kind: derived}
  - id: ch2_fig2_8_high_freq_h_over_2
    target: hirai_fig2_8
    quantity: A_min at ω = 1e4, F/M = 0.2
    value: 5.0
    tolerance: {abs: 1.0e-05}
    tolerance_reason: 'Φ(T) = O(T²) as T → 0: 1e-6 at ω = 1e4'
    source: spec 4.3 Fig 2.8 [DER] 「A_min → h/2 = 5 as ω→∞」
    kind: derived
  - {id: ch2_fig2_8_sim_fundamental, target: hirai_fig2_8, quantity: 'max deviation (rad) of the simulated
      relay-switch phase and period from the fundamental solution (A = 1.5 A_min, ω = 20, F/M = 0.2; start
      perturbed 2 %)', value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol
      1e-12, events located on the dense output) vs closed form: errors are ~1e-10 or below, bound 1e-6
      (spec 8)', source: L690 「A の値がこれらの曲線の与える値より大きいとき、入力信号と同一角周波数の基本調波振動を発生する」, kind: derived}
  - id: ch2_fig2_9_a0_w10
    target: hirai_fig2_9
    quantity: A_min, h = 0
    parameters: {F_over_M: 0.0, omega: 10}
    value: 3.268
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source: spec 4.3 Fig 2.9 check table [DER] (F/M=0.0, ω=10)
    kind: derived
  - id: ch2_fig2_9_a02_w20
    target: hirai_fig2_9
    quantity: A_min, h = 0
    parameters: {F_over_M: 0.2, omega: 20}
    value: 0.74
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source: spec 4.3 Fig 2.9 check table [DER] (F/M=0.2, ω=20)
    kind: derived
  - id: ch2_fig2_9_a08_w2
    target: hirai_fig2_9
    quantity: A_min, h = 0
    parameters: {F_over_M: 0.8, omega: 2}
    value: 7.275
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source: spec 4.3 Fig 2.9 check table [DER] (F/M=0.8, ω=2)
    kind: derived
  - {id: ch2_fig2_9_no_notch_monotone, target: hirai_fig2_9, quantity: every A_min curve decreases strictly
      with ω (no notch with h = 0), value: true, source: 'L697 (ideal relay: no self-oscillation); spec
      4.3 Fig 2.9 「No notch; A_min → 0 as ω→∞」', kind: claim}
  - {id: ch2_fig2_9_high_freq_to_zero, target: hirai_fig2_9, quantity: 'A_min at ω = 1e4, F/M = 0', value: 1.0e-06,
    compare: le, tolerance_reason: 'Φ(T) = O(T²): 6e-9 at ω = 1e4', source: 'spec 4.3 Fig 2.9 [DER]', kind: derived}
  - id: ch2_fig2_9_low_freq_asymptote
    target: hirai_fig2_9
    quantity: A_min / low-ω asymptote at ω = 0.3, F/M = 0.4
    value: 1.0
    tolerance: {abs: 1.0e-06}
    tolerance_reason: the neglected terms are O(e^{−T/T1}) = e^{−105}
    source: spec 4.3 Fig 2.9 「A_min ≈ KM[(1−α)(π/2ω−T1)+αT1 ln(2/(1+α))]」
    kind: derived
  - {id: ch2_fig2_9_sim_fundamental, target: hirai_fig2_9, quantity: 'max deviation (rad) of the simulated
      switching phase/period from the fundamental (A = 1.5 A_min, ω = 8, F/M = 0.4, h = 0)', value: 1.0e-06,
    compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located on the dense
      output) vs closed form: errors are ~1e-10 or below, bound 1e-6 (spec 8)', source: L697 「これらの曲線より上の領域で基本調波振動を発生する」,
    kind: derived}
  - id: ch2_fig2_10_t2
    target: hirai_fig2_10
    quantity: t2 [s]
    value: 0.0440762
    tolerance: {abs: 5.0e-08}
    tolerance_reason: half a unit of the 7th decimal
    source: spec 4.3 Fig 2.10 [DER] (KM=50, T1=0.1, F/M=0.1, A=10, ω=20 printed, L708)
    kind: derived
  - id: ch2_fig2_10_phi2_deg
    target: hirai_fig2_10
    quantity: φ2 [deg]
    value: 50.508
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source: 'spec 4.3 Fig 2.10 [DER]; spec 8 regression 「Fig 2.10: φ2=50.508°」'
    kind: derived
  - id: ch2_fig2_10_velocity_end
    target: hirai_fig2_10
    quantity: θ′(T−0) [rad/s]
    value: 30.464
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source: spec 4.3 Fig 2.10 [DER]
    kind: derived
  - id: ch2_fig2_10_phi1_deg
    target: hirai_fig2_10
    quantity: φ1 [deg] with h = 0 (assumed)
    value: -4.06
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source: 'spec 4.3 「h=0: sinφ1=−0.0708 (φ1=−4.06°)」'
    kind: derived
  - {id: ch2_fig2_10_sim_waveform, target: hirai_fig2_10, quantity: 'max |θ′_sim − θ′_closed| [rad/s] (simulation
      from rest, 20 periods)', value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol
      1e-10, atol 1e-12, events located on the dense output) vs closed form: errors are ~1e-10 or below,
      bound 1e-6 (spec 8)', source: spec 4.6 cross-check, kind: derived}
  - {id: ch2_fig2_10_sim_phase, target: hirai_fig2_10, quantity: '|ω t_switch mod 2π| of the simulated relay
      switch (input phase φ1 at t = 0)', value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853,
      rtol 1e-10, atol 1e-12, events located on the dense output) vs closed form: errors are ~1e-10 or below,
      bound 1e-6 (spec 8)', source: spec 4.3 「Direct simulation converges to this branch」, kind: derived}
  - id: ch2_fig2_11_circle_a0_omega
    target: hirai_fig2_11
    quantity: circle ω_c (A_min(ω_c) = A = 10), F/M = 0
    value: 5.2447
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 4.3 Fig 2.11 check table [DER]
    kind: derived
  - id: ch2_fig2_11_circle_a0_phi
    target: hirai_fig2_11
    quantity: φ at the circle [deg], F/M = 0
    value: 69.25
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source: spec 4.3 Fig 2.11 [DER]
    kind: derived
  - id: ch2_fig2_11_a0_w20
    target: hirai_fig2_11
    quantity: φ [deg], F/M = 0, ω = 20
    value: -54.07
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source: spec 4.3 Fig 2.11 [DER]
    kind: derived
  - id: ch2_fig2_11_a02_w20
    target: hirai_fig2_11
    quantity: φ [deg], F/M = 0.2, ω = 20
    value: -39.42
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source: spec 4.3 Fig 2.11 [DER]
    kind: derived
  - id: ch2_fig2_11_a06_w100
    target: hirai_fig2_11
    quantity: φ [deg], F/M = 0.6, ω = 100
    value: -31.62
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source: spec 4.3 Fig 2.11 [DER]
    kind: derived
  - {id: ch2_fig2_11_claim_asymptote_above_minus90_increasing, target: hirai_fig2_11, quantity: φ(ω = 1e5)
      > −90° for F/M > 0 and increasing with F/M, value: true, source: L729 「角周波数が大きくなるにつれて φ の値は … F/M
      によつて定まる −90° よりも大きい一定値に收れんし、その値は F/M の値が大きくなるほど大きくなる」, kind: claim}
  - {id: ch2_fig2_11_claim_circles_on_fig2_9_boundary, target: hirai_fig2_11, quantity: max |A_min(ω_circle)
      − A| over the family, value: 1.0e-09, compare: le, tolerance_reason: brentq tolerance 1e-13 in ω,
    source: L729 「これらの点は第2.9図に示した基本調波振動の発生領域の境界上にある」, kind: claim}
  - {id: ch2_stability_printed_verdict_stable, target: hirai_text_ch2_stability, quantity: all physical
      roots of (2.55) with (2.53) as printed inside |Z| < 1 (all cases), value: true, source: L927 「数値計算によって
      (2.56) 式を検討した結果、さきに求めた自励振動ならびに強制振動は安定であることがわかる」, kind: claim}
  - {id: ch2_stability_exact_forced_stable, target: hirai_text_ch2_stability, quantity: 'forced oscillations:
      max |Z| < 1 with the exact switching linearisation', value: true, source: L927 (forced part of the
      verdict); spec 4.4 conclusion (ii), kind: claim}
  - id: ch2_stability_exact_self_neutral_root
    target: hirai_text_ch2_stability
    quantity: 'exact linearisation, self-oscillation F/M = 0.2: the neutral root'
    value: -1.0
    tolerance: {abs: 1.0e-09}
    tolerance_reason: spec 8 regression tolerance
    source: spec 4.4 「every autonomous self-oscillation has the neutral time-shift root Z=−1」; spec 8 「exact
      autonomous root −1 to 1e-9」
    kind: derived
  - {id: ch2_stability_exact_self_other_inside, target: hirai_text_ch2_stability, quantity: 'exact linearisation:
      the non-neutral root of every self-oscillation case inside |Z| < 1 (orbitally stable)', value: true,
    source: spec 4.4 conclusion (i), kind: derived}
  - {id: ch2_stability_harmonic_mean_flags_self_unstable, target: hirai_text_ch2_stability, quantity: 'with
      the harmonic-mean rule of (2.28) and the consistent factor, every self-oscillation case has |Z| >
      1', value: true, source: spec 4.4 conclusion (iii), kind: derived}
  - {id: ch2_stability_floquet_matches_exact, target: hirai_text_ch2_stability, quantity: 'max |(|Z|) simulated
      − (|Z|) exact| for the forced case A=10, ω=20, F/M=0.1, h=0', value: 1.0e-05, compare: le, tolerance_reason: 'central
      finite differences of the simulated half-period map (step 1e-6 relative): truncation O(step²), rounding
      ~1e-10/1e-6', source: spec 4.4 「Forced cases agree to 1e-5 (0.551886 and 0.308186)」, kind: derived}
  - id: ch2_stability_forced1_largest_root
    target: hirai_text_ch2_stability
    quantity: largest exact root, forced A=10, ω=20, F/M=0.1, h=0
    value: 0.551886
    tolerance: {abs: 5.0e-07}
    tolerance_reason: half a unit of the 6th decimal
    source: spec 4.4 table (exact column) [DER]
    kind: derived
  - id: ch2_stability_jury_printed_wrong
    target: hirai_text_ch2_stability
    quantity: printed third condition of (2.56) on the exact cubic of that case
    value: -0.91798
    tolerance: {abs: 5.0e-06}
    tolerance_reason: half a unit of the 5th decimal the spec tabulates
    source: spec 4.4 「printed third condition −0.91798 (so the printed form is wrong)」; correction c22
    kind: derived
  - id: ch2_stability_jury_corrected
    target: hirai_text_ch2_stability
    quantity: corrected third condition (C22) on the same cubic
    value: 1.02721
    tolerance: {abs: 5.0e-06}
    tolerance_reason: half a unit of the 5th decimal the spec tabulates
    source: spec 4.4 「corrected third condition 1.02721>0」
    kind: derived
  - id: ch2_fig2_13_j2_a02_w2
    target: hirai_fig2_13
    quantity: φ2 [rad] on the J₂ locus
    parameters: {F_over_M: 0.2, omega0: 2}
    value: 0.1582
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 4.5 Fig 2.13 check values [DER] (F/M=0.2, ω0=2; T1=0.1, KM=50, n=1 printed L999)
    kind: derived
  - id: ch2_fig2_13_j2_a02_w10
    target: hirai_fig2_13
    quantity: φ2 [rad] on the J₂ locus
    parameters: {F_over_M: 0.2, omega0: 10}
    value: 0.6435
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 4.5 Fig 2.13 check values [DER] (F/M=0.2, ω0=10; T1=0.1, KM=50, n=1 printed L999)
    kind: derived
  - id: ch2_fig2_13_j1_a02_w75
    target: hirai_fig2_13
    quantity: φ2 [rad] on the J₁ locus
    parameters: {F_over_M: 0.2, omega0: 7.5}
    value: 0.6032
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 4.5 Fig 2.13 check values [DER] (F/M=0.2, ω0=7.5; T1=0.1, KM=50, n=1 printed L999)
    kind: derived
  - id: ch2_fig2_13_j1_a05_w6
    target: hirai_fig2_13
    quantity: φ2 [rad] on the J₁ locus
    parameters: {F_over_M: 0.5, omega0: 6}
    value: 0.3669
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 4.5 Fig 2.13 check values [DER] (F/M=0.5, ω0=6; T1=0.1, KM=50, n=1 printed L999)
    kind: derived
  - {id: ch2_fig2_13_j1_a02_none_below_6, target: hirai_fig2_13, quantity: no J₁ locus point at ω0 = 6 for
      F/M = 0.2, value: true, source: spec 4.5 「J₁ at F/M=0.2 … (no real solution for ω₀ ≤ 6)」, kind: derived}
  - {id: ch2_fig2_13_loci_satisfy_2_69, target: hirai_fig2_13, quantity: residual of Im J1 = −h/2 and Im
      J2 = 0 of the generic (2.69) on the explicit loci, value: 1.0e-09, compare: le, tolerance_reason: 'exact
      identities, rounding only', source: '(2.61), (2.62), (2.69); independent evaluation of the complex
      first-harmonic J functions', kind: derived}
  - id: ch2_fig2_14_graphical_omega0_a0
    target: hirai_fig2_14
    quantity: graphical (n = 1) ω0 at F/M = 0
    value: 7.8658
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: 'spec 4.5 Fig 2.14 table [DER]; spec 8 「Fig 2.14 graphical: ω₀(F/M=0)=7.8658」'
    kind: derived
  - id: ch2_fig2_14_graphical_omega0_a04
    target: hirai_fig2_14
    quantity: graphical ω0 at F/M = 0.4
    value: 6.4294
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 4.5 Fig 2.14 table [DER]
    kind: derived
  - id: ch2_fig2_14_graphical_phi2_a0
    target: hirai_fig2_14
    quantity: graphical φ2 [rad] at F/M = 0
    value: 0.6665
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 4.5 Fig 2.14 table [DER]
    kind: derived
  - id: ch2_fig2_14_graphical_phi2_a08
    target: hirai_fig2_14
    quantity: graphical φ2 [rad] at F/M = 0.8
    value: 0.0502
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal the spec tabulates
    source: spec 4.5 Fig 2.14 table [DER]
    kind: derived
  - {id: ch2_fig2_14_graphical_underestimates_omega0, target: hirai_fig2_14, quantity: graphical ω0 < exact
      ω0 for every F/M of the grid, value: true, source: 'spec 4.5 「The graphical method underestimates
      ω₀ by 2–15 %」 (the paper only compares the curves, L1011)', kind: derived}
  - {id: ch2_fig2_14_graphical_overestimates_phi2, target: hirai_fig2_14, quantity: graphical φ2 > exact
      φ2 for every F/M of the grid, value: true, source: spec 4.5 「… and overestimates φ₂」, kind: derived}
  # ================================================================ appendix 1
  - {id: app_table1_max_error, target: hirai_table_appendix, quantity: max |z_table − z_exact| over the
      six rows and 201 points of 0 ≤ τ ≤ T, value: 1.0e-10, compare: le, tolerance_reason: both exact; rounding
      of the matrix exponential ~1e-14, source: '付第1表 (L2632–L2642) vs the exact antiperiodic solution of
      each G(s) (state space, matrix exponential)', kind: derived}
  - id: app_table1_row1_tau0
    target: hirai_table_appendix
    quantity: row 1/(1+T1 s), z(0)
    value: -0.925346
    tolerance: {abs: 5.0e-07}
    tolerance_reason: half a unit of the 6th decimal
    source: spec 5.1 [DER] 「row 1 gives −0.925346」 (test point ω0=1.7, ζ=0.3, T=1.3, T1=0.4)
    kind: derived
  - id: app_table1_row5_tau0
    target: hirai_table_appendix
    quantity: row s/(s²+2ζω0 s+ω0²), z(0)
    value: -0.7397826
    tolerance: {abs: 5.0e-08}
    tolerance_reason: half a unit of the 7th decimal
    source: spec 5.1 [DER]
    kind: derived
  - id: app_table1_row6_tau0
    target: hirai_table_appendix
    quantity: row 1/(s²+2ζω0 s+ω0²), z(0)
    value: -0.2138323
    tolerance: {abs: 5.0e-08}
    tolerance_reason: half a unit of the 7th decimal
    source: spec 5.1 [DER]
    kind: derived
  - {id: app_table1_antiperiodic, target: hirai_table_appendix, quantity: max |z(T) + z(0)| over the rows
      (antiperiodicity), value: 1.0e-12, compare: le, tolerance_reason: 'exact identity, rounding only',
    source: spec 5.1 「antiperiodicity z(T)=−z(0)」, kind: derived}
  # ================================================================ chapter 3 (issue to follow)
  # ================================================================ chapters 4-5 (issue to follow)
