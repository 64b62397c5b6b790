# Digitized reference data of 001 平井一正「非線形要素を持つサーボ機構の振動現象に関する研究」
# (Kyoto Univ. dissertation, 1962): chapters 1-2 and the appendices first, then chapter 3 and
# chapters 4-5, each with its own sections below.
#
# The OCR seed has no figures: the chapters print parameters, the paper's qualitative
# statements and one stability verdict, but no curve values. Hence:
#   kind: claim   - a statement of the paper turned into a predicate (counts as agreement);
#   kind: text    - a number printed in the text;
#   kind: derived - a value the project computed (closed form, cross-checked by the
#                   event-driven simulation) or a value of the independent precomputation;
#                   regression targets, never counted as agreement with the paper.
# "Independent precomputation": values computed by us before this pipeline, with separate
# code, from the corrected equations (closed forms, bisection, fixed-step RK4 or event-driven
# simulation; the method is stated in the entry where it matters). They are not printed in
# the paper. Their tolerances are half a unit of the last digit recorded;
# simulation-vs-closed-form bounds follow from the integration accuracy (rtol 1e-10,
# atol 1e-12: observed errors 1e-14..1e-7; bound 1e-6 for every simulation entry).
doc: hirai
seed: 001_3fcc3fa02757ccf6.txt

corrections:
  # ---------------------------------------------------------------- chapters 1-2, appendix 1
  - id: c2_eq1_4_position_term
    targets: [hirai_fig1_6, hirai_fig1_7, hirai_fig1_8, hirai_fig1_9, hirai_fig1_10, hirai_fig1_11]
    where: "ch. 1 eq. (1.4), L198"
    printed: "θ̈ + 2ζθ̇ + (F/K) sgn θ̇ = A sin(ωτ+ξ)"
    corrected: "θ̈ + 2ζθ̇ + θ + (F/K) sgn θ̇ = A sin(ωτ+ξ)"
    reason: "dividing (1.2) by KK1 with (1.3) turns the position term KK1θ into θ; without it the loop has no restoring term"
    effect: "defines the model; the simulator integrates the corrected form"
  - id: c3_eq1_5_atan2
    targets: [hirai_fig1_6, hirai_fig1_7, hirai_fig1_8, hirai_fig1_9, hirai_fig1_10, hirai_fig1_11]
    where: "eq. (1.5), L224"
    printed: "ψ = π/2 − tan⁻¹(2ζω/(1−ω²))"
    corrected: "ψ = π/2 − atan2(2ζω, 1−ω²)"
    reason: "for ω > 1 the phase of s/(s²+2ζs+1) lies in (π/2, π); the principal arctan jumps by π at ω = 1"
    effect: "without it every phase curve of Fig 1.9 jumps by 180° at ω = 1"
  - id: c5_eq1_11_exponent
    targets: [hirai_fig1_7, hirai_fig1_8, hirai_fig1_9]
    where: "eq. (1.11), L277"
    printed: "B2 exp(−ζT) cos(βτ−φ1+φ2)"
    corrected: "B2 exp(−ζτ) cos(βτ−φ1+φ2)"
    reason: "θ̈ is the τ-derivative of (1.9), whose friction term decays as exp(−ζτ); (1.16), (1.19) use exp(−ζτ)"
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
    reason: "(1.20) is (1.10) with B2/B1 substituted, so the factor is 1/B1, not B1; the simulated phase agrees with the corrected form to 1e-13"
    effect: "the printed form would make the friction effect on ξ vanish at resonance instead of growing"
  - id: c10_eq1_21_friction_term
    targets: [hirai_fig1_14]
    where: "eq. (1.21), L393"
    printed: "K1 F sgn(dθ/dt) (and ω_d)"
    corrected: "K1 F (1 + T2 d/dt) sgn(dθ/dt), i.e. the state-space model of the third-order loop (ω_a)"
    reason: "only this form gives the paper's own (1.23) with numerator s(s+2ζ2)"
    effect: "defines the simulated third-order model"
  - id: c11_h_prime
    targets: [hirai_fig1_14]
    where: "eq. (1.25), L435"
    printed: "h′ = h/√c; r = √(c−(b/2)²)"
    corrected: "h′ = h/c; γ = √(c−(b/2)²)"
    reason: "the step response of h/(s²+bs+c) has DC level h/c, and h/c = d/a makes the velocity DC gain zero"
    effect: "≤ 2 % on the limit curves (ω = 1, (0.4, 0.5): 0.3866 printed vs 0.3806); drawn dotted in Fig 1.14"
  - id: c12_c13_eq1_27_1_29
    targets: [hirai_fig1_14]
    where: "eqs. (1.27), (1.29), L449–L470"
    printed: "γD, γE in the g-term of (1.27); P = −h′γD+(γ−bh′/2)E, Q = C(γ−bh′/2)D+h′γE; n′; ε+φ"
    corrected: "gD, gE; P = −h′γD+(g−bh′/2)E; Q = (g−bh′/2)D+h′γE; h′; ξ+φ"
    reason: "re-derived from (1.25); OCR confused g and γ; the corrected waveform agrees with the simulation to 2e-10"
    effect: "defines the third-order limit curves"
  - id: c14_c16_relay_symbols
    targets: [hirai_fig2_5, hirai_fig2_6, hirai_fig2_9, hirai_fig2_11]
    where: "(2.1) L536; L697 「k=0 なるヒステリシスのない」, L723 「k=0 なるリレーにヒステリシスのない場合」, L731 「ω ≠ 0 なるリレーにヒステリシスのある場合」"
    printed: "x(0) = k/2; 「k=0」; 「ω≠0 なるリレーにヒステリシスのある場合」"
    corrected: "x(0) = h/2; h = 0; h ≠ 0"
    reason: "h is the hysteresis width of the relay"
  - id: c20_c21_stability_constants
    targets: [hirai_text_ch2_stability]
    where: "(2.51) L889, (2.53) L907"
    printed: "d = exp(−T1/T1); θ0″ factor (KM/T1)·1/(1+d)…"
    corrected: "d = exp(−T/T1) = exp(−π/(ωT1)); the printed (2.53) equals (KM/4T1)(1−α²), while (2.28) with the exact θ″(t2±0) = (KM/T1)(1∓α) gives (KM/2T1)(1−α²)"
    reason: "pole −1/T1 sampled with period T = π/ω; factor 2 inconsistency between (2.28) and (2.53). All three readings are computed (FRICTION_GAIN_RULES)"
    effect: "the printed factor yields the paper's verdict 「stable」; the consistent harmonic-mean factor would flag the self-oscillation unstable; the exact linearisation gives the neutral root Z = −1"
  - id: c22_jury_third_condition
    targets: [hirai_text_ch2_stability]
    where: "(2.56) L923"
    printed: "a0(a2−a0) + (a3−a0)a3 > 0"
    corrected: "a0(a0−a2) + a3(a1−a3) > 0 (with a0 > 0; |a3| < a0 also needed)"
    reason: "bilinear map plus Hurwitz gives c1c2−c0c3 = 8(a0²−a3²−a0a2+a1a3); the printed form is negative for a stable cubic (entry ch2_stability_jury_printed_wrong). Stability is decided here by the roots (numpy.roots), not by (2.56)"
  - id: c23_c24_graphical
    targets: [hirai_fig2_13, hirai_fig2_14]
    where: "(2.64) L965, (2.65) L969"
    printed: "f(t) = (4M/π)Σ…; A(ω0) exp[jφ(ω0)] with α_n = tan⁻¹(V/U)"
    corrected: "f(t) = (4F/π)Σ sin nω0(t−φ2/ω0)/n; α_n = atan2(V, U) ∈ (−π, −π/2)"
    reason: "friction amplitude is F ((2.67) already uses 4FK/π); the arg of 1/(s(1+T1s)) is in the third quadrant"
  - id: c_notation_ch1_2
    targets: [hirai_fig1_6, hirai_fig1_7, hirai_fig1_8, hirai_fig1_9, hirai_fig2_6, hirai_fig2_10, hirai_text_ch2_stability, hirai_fig2_14]
    where: "L178 「T_t はサーボモータの線形部分の特定数」, (1.7) L240, (1.13) L291, L265–L343 「どの値が小さいほど」, L623 「T_f = 0.1」, L999 「T_I = 0.1」, (2.28)/(2.35), (2.30)/(2.33); (2.49) L873, L1012 「図2.4.4」, L1016 「Ya. Z. Tyarkin 氏」"
    printed: "T_t, K_t; s/k; τa(+0) = θ̈+2ζθ̇+F; x(τ), F/K_A, 「どの値」; T_f, T_I; df′(θ)/dθ′, |θ″(φ2/ω)|; ⊕; d_v^{(1−φ2)/π}; struck-through 図2.4.4 / 図2.5.4; Tyarkin"
    corrected: "T1, K1; s/K; τa(+0) = K{θ̈+2ζθ̇}+F; r(τ), F/KA, 「ζ の値」; T1; df(θ′)/dθ′, |θ0″(φ2/ω)|; Θ′_d; d_v^{1−φ2/π}; 第2.14図 / 第2.5図; Tsypkin"
    reason: "OCR and typesetting slips in symbols and references; each is fixed by dimensional consistency or by the surrounding text"
    effect: "notation only: none changes a computed curve (the fix of (1.13) leaves (1.15) unchanged; the fix of (2.49) is already the form used in the pulse transfer functions (2.51))"
  - id: c27_appendix_T1
    targets: [hirai_table_appendix]
    where: "App. 1, L2568–L2643 「exp(-τ/T_i)」"
    printed: "T_i; (iv) L2618 「z(τ) = 2/β」 without the factor exp(−ατ)"
    corrected: "T1; the factor exp(−ατ) as in the table row L2641 「exp(-ατ)」"
    reason: "OCR; the table rows use the time constant T1; the running text of (iv) drops the factor that the table prints"
    effect: "none on the table; the printed (iv) error is recorded by app_text_iv_printed_error"

  # ---- chapter 3
  - id: ch3_c_sqrt_omega4
    targets:
      - hirai_fig3_2
      - hirai_fig3_3
      - hirai_fig3_4
      - hirai_fig3_5
      - hirai_fig3_6
    where: eqs. (3.8), (3.9), L1076-L1078
    printed: √(1−ω²)
    corrected: √(1−ω⁴)
    reason: 'cos ωL = ω² (3.7) gives sin ωL = √(1−ω⁴); the stick-slip DDE thresholds agree with the ω⁴ form within 2-11 %, the printed form is off by 40-170 %'
    effect: defines every DF curve; Fig 3.4 also draws the literal form for ζ = 0.4 (L_c 1.021 instead of 0.881)
  - id: ch3_c_eq3_7_g_over_k
    targets:
      - hirai_fig3_2
      - hirai_fig3_3
      - hirai_fig3_4
      - hirai_fig3_5
      - hirai_fig3_6
    where: eq. (3.7), L1071; (3.11) L1122; L1127 「sin ωL = 2ζ + 4/π · F/Ka」
    printed: sin ωL = (2ζ + g(a))ω; (4/π)(F/Ka)(ω/a²); sin ωL = 2ζ + (4/π)F/Ka
    corrected: sin ωL = (2ζ + g(a)/K)ω; (4/π)(F/K)(ω/a²); sin ωL = (2ζ + (4/π)F/(Ka))ω
    reason: imaginary part of (3.6), which carries g(a)/K; differentiating Y by a
    effect: the sign of the criterion (unstable limit cycle) is unchanged
  - id: ch3_c_amplitude_a_over_omega
    targets:
      - hirai_fig3_5
      - hirai_fig3_6
    where: L1135 「ε0 = aω とおき」
    printed: ε0 = aω
    corrected: ε0 = a/ω (a = ε0ω)
    reason: the amplitude of ∫ a sin ωτ dτ is a/ω; the simulated thresholds agree with a = ε0ω (0.120 vs 0.117) and not with a = ε0/ω (0.173)
    effect: F/K = (π/4)ε0(√(1−ω⁴) − 2ζω)
  - id: ch3_c_delta_method_zeta
    targets:
      - hirai_fig3_10
      - hirai_fig3_11
      - hirai_fig3_12
      - hirai_fig3_13
    where: eqs. (3.12), (3.14), (3.16), L1159-L1200; L1188 「δ_1 = 2ζẋ の直線」
    printed: ẍ + 2ẋ + x(τ−L) = 0; δ = 2ẋ + …; 2ξε̇; 「ζ = 0.4, 1.0」
    corrected: ẍ + 2ζẋ + x(τ−L) = 0; δ = 2ζẋ + x(τ−L) − x; 2ζε̇; ζ = 0.4 with L = 0.4 and 1.0
    reason: 'L1188 「ζ = 0.4, 1.0」 uses ζ = 0.4 and the δ1 = 2ζẋ line; the next sentence says L = 0.4 stable, L = 1.0 unstable'
    effect: defines the simulated and δ-method trajectories
  - id: ch3_c_notation_t1_k1
    targets:
      - hirai_fig3_2
      - hirai_fig3_3
      - hirai_fig3_4
      - hirai_fig3_5
      - hirai_fig3_6
      - hirai_fig3_16
      - hirai_fig3_17
      - hirai_fig3_19
      - hirai_fig3_20
      - hirai_fig3_21
      - hirai_fig3_22
      - hirai_fig3_23
      - hirai_fig3_24
    where: (3.1)–(3.3), L1043-L1051, L1503 「T_f = 0.1」, L1507 「自励振動波形 ( KM = 50 」
    printed: T_i, K_i, T_f
    corrected: T1, K1
    reason: notation of (3.2); (3.3) follows only with T1, K1
    effect: notation only
  - id: ch3_c_stagnation_t1
    targets:
      - hirai_fig3_16
      - hirai_fig3_19
    where: eqs. (3.33)-(3.35), L1383-L1391
    printed: T′ inside exp and as coefficient; 「T′ = T′ log…」
    corrected: T1 there; T′ = T1 ln(C1/α)
    reason: re-derived from (3.32) with the (3.31) initial values; the simulated waveform then agrees to 3e-8
    effect: defines the stagnation waveform of Fig 3.19 and the stagnation branch of Fig 3.16
  - id: ch3_c_stagnation_bound_theta_s
    targets:
      - hirai_fig3_16
    where: eqs. (3.37), (3.38), L1410
    printed: A sin φ1 = θ0, A ≥ |θ0|
    corrected: A ≥ |θ_s|, θ_s = θ0 + KM(1−α)(T−L−T1+T1e^{−(T−L)/T1}) (output at the switching instant)
    reason: in frame B the error crosses zero at t = T−L while the output still moves; the simulation switches at θ_s to 1e-8 (Fig 3.19 entry) and locks at A far below the published bound
    effect: 'Fig 3.16 draws both: published branch solid (jumps ×1.4-×6.7 at the ○), corrected dashed (continuous)'
  - id: ch3_c_s1_sigma_sign
    targets:
      - hirai_text_ch3_s1
    where: §3.3 L1620–L1630 「G*(s) = Z(1-d)/(Z-1)(Z-d)」
    printed: '[sG]* = −(1/T1) z/(z−d) (and the two shifted forms)'
    corrected: +(1/T1) z/(z−d)
    reason: 'the derivative of g(t) = 1 − e^{−t/T1} is positive; Ch. 2 (2.51) prints +; the literal − makes case (b) ''unstable'', against the source'
    effect: the §3.3 sampled-data stability verdicts; both signs are evaluated and reported
  - id: ch3_c_s1_gains_K
    targets:
      - hirai_text_ch3_s1
    where: §3.3 (3.45)–(3.63); L1619 「(2.53)~(2.55) 式のパルス伝達関数」 cross-references
    printed: pulse transfer functions with G = 1/(s(1+T1s)); 「(2.53)~(2.55)」, 「(3.46)式の Ψ*」
    corrected: loop gains KM/|x'|, KF/|θ0''| (K restored); (2.48)–(2.50), (3.64)
    reason: 'the printed pulse transfer functions are normalised (K = 1), so the gains carry K; cross-reference typos'
    effect: 'k_x, k_L, k_F of the §3.3 sampled-data stability verdicts'
  - id: ch3_c_s1_second_jump
    targets:
      - hirai_text_ch3_s1
    where: eq. (3.46)
    printed: second relay jump at t_k + L weighted by M x_d(t_k+L)/|x'(t_k+L)|
    corrected: 'weight M x_d(t_k)/|x''(t_k)| (same zero crossing): the corrected 2x2 determinant'
    reason: in a transport-delay relay the jump at t_k + L is caused by the crossing at t_k; its roots equal the eigenvalues of the simulated half-period map to 1e-8
    effect: the author's 3x3 is reproduced as published alongside; both verdicts reported
  # ---- chapters 4-5 (ids ch4_/ch5_)
  - id: ch4_c4_tsypkin_F_sign
    targets:
      - hirai_fig4_6
      - hirai_fig4_7
      - hirai_fig4_11
      - hirai_fig4_12
      - hirai_fig4_13
      - hirai_fig4_14
      - hirai_fig4_15
      - hirai_fig4_16
    where: L1772–1779 「F(φ) = Ae-jφ であり」
    printed: F(Φ) = A e^{−jΦ}
    corrected: F(Φ) = −A e^{−jΦ}
    reason: follows from (4.7) with r = A sin(ωt − Φ)
    effect: none on the regions (the locus of F is a circle of radius A about J either way); only the input phase read off the construction changes
  - id: ch4_c5_phiL_closed_form
    targets:
      - hirai_fig4_11
      - hirai_fig4_12
      - hirai_fig4_13
      - hirai_fig4_14
      - hirai_fig4_15
      - hirai_fig4_16
      - hirai_fig4_17
      - hirai_fig4_18
      - hirai_fig4_21
    where: φ_L of (4.14), L1891
    printed: φ_L = −π/2 − tan⁻¹[(ωT1(1+cos ωL)+sin ωL)/((1+cos ωL)−ωT1 sin ωL)]
    corrected: φ_L = −π/2 − tan⁻¹ωT1 − ωL/2
    reason: identical value; the principal arctan jumps by π exactly at the b = 0 self-oscillation frequency
    effect: no branch jump in J_L
  - id: ch4_c6_g1L_parenthesis
    targets:
      - hirai_fig4_11
      - hirai_fig4_12
      - hirai_fig4_13
      - hirai_fig4_14
      - hirai_fig4_15
      - hirai_fig4_16
      - hirai_fig4_17
      - hirai_fig4_18
      - hirai_fig4_21
    where: g_1L of (4.15), L1897
    printed: parenthesis closed after the sin⁻¹ term
    corrected: parenthesis encloses all three terms (= (4.5) with a → a_L)
    reason: must equal (4.5) and (5.28)
    effect: defines the backlash DF with dead time
  - id: ch4_c7_re_sign
    targets:
      - hirai_fig4_11
      - hirai_fig4_12
      - hirai_fig4_13
      - hirai_fig4_14
      - hirai_fig4_15
      - hirai_fig4_16
    where: 2nd line of (4.16), L1912
    printed: Re{F + J_L} > 0
    corrected: Re{F + J_L} < 0
    reason: the relay input crosses zero downward at t = π/ω as in (4.8); (4.18) has < 0
    effect: selects the left half-line in the A_c construction
  - id: ch4_c9_MK_to_M
    targets:
      - hirai_fig4_21
    where: (4.24), (4.25), L2088–2096
    printed: 2√2 MK √(1+cos ωL)/(π a ρ_L)
    corrected: 2√2 M √(1+cos ωL)/(π a ρ_L)
    reason: 'K is divided out again in (4.26''); with it the gain is counted twice, cf. (4.20)'
    effect: with K kept the printed ω = 9.6 cannot be reproduced
  - id: ch4_c11_h_for_b
    targets:
      - hirai_fig4_18
    where: L2006 「リレーのヒステリシスの幅 b が一定値をとるとき」
    printed: ヒステリシスの幅 b
    corrected: ヒステリシスの幅 h
    reason: context and the Fig 4.18 caption
    effect: the claim checked is ω0 decreasing with L at fixed h
  - id: ch5_c13_eq5_14_sign
    targets:
      - hirai_fig5_4
      - hirai_fig5_5
    where: (5.14), L2260
    printed: ∓(θ_B/2 − F/K) = f
    corrected: f = ±(θ_B/2 − F/K), θ̇_M ≷ 0
    reason: 'consistency with (5.13), (5.15), (5.22a) and with L2348 「(5.22) 式より得られる特異点は」'
    effect: places the foci ⊕/⊖ at ±(θ_B/2 − F/K)
  - id: ch5_c14_eq5_21_sign
    targets:
      - hirai_fig5_4
      - hirai_fig5_5
    where: (5.21), L2310
    printed: θ_M0 ∓ θ_B = θ_L0 ± θ_B/2
    corrected: θ_M0 ∓ θ_B = θ_L0 ∓ θ_B/2
    reason: (5.7)
    effect: the re-engagement point of the separated motor
  - id: ch5_c17_separation_threshold
    targets:
      - hirai_fig5_4
      - hirai_fig5_5
    where: L2336 「モータ軸のクーロン摩擦トルクに相当する F/K より大きいとき」
    printed: '|θ_L(Q)| > F/K'
    corrected: '|θ_L(Q)| > F_M/K'
    reason: by (5.2) only the motor friction resists the separation (an uncertain reading)
    effect: matters only near the final stop (F_M/K = 0.1 vs F/K = 0.2)
  - id: ch5_c19_c22_gdf_phase
    targets:
      - hirai_fig5_7
      - hirai_fig5_8
      - hirai_fig5_9
    where: (5.26) L2399, (5.29) L2425
    printed: ξ with principal tan⁻¹; G_DF = Z_p/F ∠ φ + ξ
    corrected: phasor form G_DF = k/(ju(1+ju)) (1 − (4/π)(F/KA) e^{−jφ}) = (Z_p/A) ∠ −(φ + ξ)
    reason: the principal arctan is off by π at typical points; the printed '+' would put G_DF in the upper half-plane
    effect: defines the frequency locus
  - id: ch5_c20_eq5_27_arcsin
    targets: [hirai_fig5_7, hirai_fig5_8, hirai_fig5_9]
    where: (5.27), L2407
    printed: φ = tan⁻¹ωT1 − sin(…)
    corrected: φ = tan⁻¹ωT1 − sin⁻¹((F/KA)√(1+(ωT1)²) tanh(T/2T1))
    reason: dimensionally an angle; the condition is z'(0) = 0 on the exact (5.25)
    effect: the phase of the error at the velocity reversal
  - id: ch5_c23_amplitude_reading
    targets: [hirai_fig5_7, hirai_fig5_8, hirai_fig5_9]
    where: L2433–2446 「振幅 F を与える」
    printed: 振幅 F; F/KF; Z_p/F; F/b = (b/Z_p)×(Z_p/F); R/b; KK, T_i
    corrected: amplitude A; F/KA; Z_p/A; A/b = (Z_p/b)/(Z_p/A); A/b; KK1T1
    reason: the printed arithmetic gives 0.427 = 1/(0.745 × 3.14) only as A/b; checked by ch5_fig5_7_printed_arithmetic_*
    effect: the quantities compared for P1, P2
  - id: ch5_c25_gain_symbol
    targets:
      - hirai_fig5_8
    where: L2516 「KT_i の値を 3.5 以下にえらぶ必要がある」
    printed: KT_i ≤ 3.5
    corrected: KK1T1 ≤ 3.5
    reason: OCR
    effect: the threshold entry ch5_fig5_8_threshold_f0

assumptions:
  # ---------------------------------------------------------------- chapters 1-2
  - id: a1_fig1_7_zeta
    targets: [hirai_fig1_7]
    parameter: "ζ family of Fig 1.7"
    value: "0.2, 0.4, 0.6, 0.8, 1.0"
    reason: "not printed; the claims checked hold for any family"
    decides: [ch1_fig1_7_claim_high_freq_zeta_independent, ch1_fig1_7_claim_low_freq_smaller_zeta_wider, ch1_fig1_7_valid_nonsticking]
  - id: a1_fig1_8_9_family
    targets: [hirai_fig1_8, hirai_fig1_9]
    parameter: "ζ and F/KA family of Figs 1.8, 1.9"
    value: "ζ = 0.6; F/KA = 0, 0.1, 0.2, 0.3, 0.4"
    reason: "not printed; ζ = 0.6 is the only ζ printed in ch. 1 (Fig 1.6)"
    decides: [ch1_fig1_8_linear_peak, ch1_fig1_8_f01_w1, ch1_fig1_8_f02_w08, ch1_fig1_8_f04_w2, ch1_fig1_8_onset_f03, ch1_fig1_8_boundary_w1, ch1_fig1_8_claim_peak_near_natural, ch1_fig1_8_peak_near_natural_narrowed, ch1_fig1_8_claim_gain_drops_with_friction, ch1_fig1_8_sim_vmax, ch1_fig1_9_f02_w2, ch1_fig1_9_f04_w5, ch1_fig1_9_circle_f02_omega, ch1_fig1_9_circle_f02_xi, ch1_fig1_9_dashed_w20, ch1_fig1_9_dashed_asymptote, ch1_fig1_9_curves_cross_at_beta, ch1_fig1_9_claim_friction_leads_high_freq, ch1_fig1_9_claim_sticks_below_circle, ch1_fig1_9_no_stick_above_circle, ch1_fig1_9_printed_c8_w2, ch1_fig1_9_sim_xi]
    readings: "ch1_fig1_8_claim_peak_near_natural depends on the largest F/KA of the family: with F/KA up to 0.3 every curve peaks within a factor 1.25 of ω = 1 (largest |ln ω_peak| 0.14, F/KA = 0.3), with F/KA = 0.4 the curve exists only above ω_c = 1.44 and peaks there (0.37): underdetermined; the family up to 0.4, fixed before any result, is kept"
  - id: a4_xi_sign
    targets: [hirai_fig1_9]
    parameter: "sign of the plotted phase"
    value: "ξ as defined by (1.10) (input phase at the upward velocity zero crossing)"
    reason: "the figure is lost; the text fixes only 「線形系よりも位相が進む」"
    decides: [ch1_fig1_9_claim_friction_leads_high_freq]
  - id: a12_fig1_10_11_overlay
    targets: [hirai_fig1_10, hirai_fig1_11]
    parameter: "ζ and F/KA of the theory overlay"
    value: "ζ = 0.6; F/KA = 0, 0.1, 0.2, 0.3, 0.4; ω = ω_a/18.8"
    reason: "the rig's ζ and amplifier gain K′ (F/KA = F_v/(K′A_v)) are not given; the measurements are lost"
    decides: []
  - id: a2_fig2_8_9_parameters
    targets: [hirai_fig2_8, hirai_fig2_9]
    parameter: "KM, T1 and F/M family of Figs 2.8, 2.9"
    value: "KM = 50, T1 = 0.1; F/M = 0, 0.2, 0.4, 0.6, 0.8"
    reason: "only h is stated; KM = 50, T1 = 0.1 are the only values used anywhere in ch. 2"
    decides: [ch2_fig2_8_a0_w2, ch2_fig2_8_a02_w10, ch2_fig2_8_a06_w20, ch2_fig2_8_a08_w4, ch2_fig2_8_claim_notch_at_omega0, ch2_fig2_8_claim_finite_band_with_hysteresis, ch2_fig2_8_notch_zero, ch2_fig2_8_high_freq_h_over_2, ch2_fig2_8_sim_fundamental, ch2_fig2_8_claim_no_fundamental_below, ch2_fig2_8_claim_conditions_2_3_automatic, ch2_fig2_8_conditions_2_3_away_from_boundary, ch2_fig2_9_a0_w10, ch2_fig2_9_a02_w20, ch2_fig2_9_a08_w2, ch2_fig2_9_no_notch_monotone, ch2_fig2_9_high_freq_to_zero, ch2_fig2_9_low_freq_asymptote, ch2_fig2_9_sim_fundamental]
  - id: a5_fig2_10_h
    targets: [hirai_fig2_10]
    parameter: "h of Fig 2.10"
    value: "0 (sets only the phase of the overlaid input)"
    reason: "not stated; the velocity waveform does not depend on h or A; h = 10 would give φ1 = 25.42°"
    decides: [ch2_fig2_10_phi1_deg, ch2_fig2_10_sim_phase]
  - id: a2_a6_fig2_11
    targets: [hirai_fig2_11]
    parameter: "A, KM, T1, F/M family and sign of φ in Fig 2.11"
    value: "A = 10, KM = 50, T1 = 0.1, F/M = 0, 0.2, 0.4, 0.6, 0.8; φ plotted = −(φ1+φ2)"
    reason: "A not stated (Fig 2.10 value used). The sign is fixed by the linear-servo sentence of L729 「φ の値は角周波数の変化に伴つて 90° から -90° の間で変化する」 (φ of the linear second-order servo runs from 90° to −90°: that is the velocity's phase lead over the input, entry ch2_fig2_11_claim_linear_servo_90_to_minus90), not chosen to make the F/M claim pass"
    decides: [ch2_fig2_11_circle_a0_omega, ch2_fig2_11_circle_a0_phi, ch2_fig2_11_a0_w20, ch2_fig2_11_a02_w20, ch2_fig2_11_a06_w100, ch2_fig2_11_claim_asymptote_above_minus90_increasing, ch2_fig2_11_circles_on_fig2_9_boundary, ch2_fig2_11_claim_linear_servo_90_to_minus90]
    readings: "φ = φ1 + φ2 taken literally from (2.22): the asymptote is +90°(1−F/M), decreasing with F/M, and the linear servo would run from −90° to +90°, against both statements of L729 「その値は F/M の値が大きくなるほど大きくなる」 「2階の線形サーボ機構においては」"
  - id: a3_fig2_13_14_h
    targets: [hirai_fig2_13, hirai_fig2_14]
    parameter: "h and F/M family of Figs 2.13, 2.14"
    value: "h = 10; F/M = 0, 0.2, 0.4, 0.6, 0.8 (Fig 2.13)"
    reason: "h is not restated; the solid curves of Fig 2.14 are 「正確な計算」 of Fig 2.5, which has h = 10"
    decides: [ch2_fig2_13_j1_a02_w75, ch2_fig2_13_j1_a05_w6, ch2_fig2_13_j1_a02_none_below_6, ch2_fig2_13_loci_satisfy_2_69, ch2_fig2_14_graphical_omega0_a0, ch2_fig2_14_graphical_omega0_a04, ch2_fig2_14_graphical_phi2_a0, ch2_fig2_14_graphical_phi2_a08, ch2_fig2_14_graphical_underestimates_omega0, ch2_fig2_14_graphical_overestimates_phi2]
  - id: a7_stability_cases
    targets: [hirai_text_ch2_stability]
    parameter: "operating points of the stability verdict"
    value: "self-oscillation h = 10, F/M = 0.1, 0.2, 0.5, 0.9; forced [A, ω, F/M, h] = [10, 20, 0.1, 0], [10, 20, 0.1, 10], [10, 8, 0.4, 0], [10, 5, 0.2, 10]"
    reason: "the paper gives the verdict without numbers (L927 「さきに求めた自励振動ならびに強制振動は安定である」); the self-oscillation cases F/M = 0.1, 0.2, 0.5, 0.9 (KM = 50, T1 = 0.1, h = 10) and four forced cases of the independent precomputation are used"
    decides: [ch2_stability_printed_verdict_stable, ch2_stability_exact_forced_stable, ch2_stability_exact_self_other_inside, ch2_stability_harmonic_mean_flags_self_unstable, ch2_stability_floquet_matches_exact, ch2_stability_forced1_largest_root, ch2_stability_jury_printed_wrong, ch2_stability_jury_corrected]
  - id: a_claim_thresholds
    targets: [hirai_fig1_7, hirai_fig1_8]
    parameter: "thresholds of the qualitative predicates"
    value: "Fig 1.7 「ほとんど変化しない」: relative spread over ζ at ω = 10 ≤ 0.10; Fig 1.8 「固有角周波数の近傍」: |ln ω_peak| ≤ ln 1.25 over every curve of the family"
    reason: "qualitative wording; the thresholds were fixed after reading the values of the independent precomputation (spread 0.075 at ω = 10 vs 0.70 at ω = 0.5), before running the builders; the threshold-free companion entries (monotone in ζ / in F/KA) do not depend on them. The earlier restriction of the Fig 1.8 test to F/KA ≤ 0.2 was a narrowing of the printed claim and is withdrawn"
    decides: [ch1_fig1_7_claim_high_freq_zeta_independent, ch1_fig1_8_claim_peak_near_natural, ch1_fig1_8_peak_near_natural_narrowed]

  # ---- chapter 3
  - id: ch3_a4_parta_families
    targets:
      - hirai_fig3_2
      - hirai_fig3_3
      - hirai_fig3_4
      - hirai_fig3_5
      - hirai_fig3_6
    parameter: ζ family; ε0 (Fig 3.5); ζ and ε0 family (Fig 3.6)
    value: ζ ∈ {0.2, 0.4, 0.6, 0.8, 1.0}; ε0 = 2; ζ = 0.4, ε0 ∈ {1, 2, 3}
    reason: not printed; must include ζ = 0.4 (text) and ε0 = 2 (the step of every example)
    decides: [ch3_fig3_5_df_z04_l1, ch3_fig3_5_df_z04_l15, ch3_fig3_5_df_z04_l2, ch3_fig3_5_df_z02_l1, ch3_fig3_6_df_e1_l1, ch3_fig3_6_df_e1_l15, ch3_fig3_6_df_e1_l2, ch3_fig3_6_df_e1_l3, ch3_s0_criterion_negative]
    readings: 'the relative ○ deviations and the sign of the limit-cycle stability criterion (3.11) do not depend on ε0 ((3.3) is homogeneous in ε and F/K); the DF values scale with ε0'
  - id: ch3_a_sim_points
    targets:
      - hirai_fig3_5
      - hirai_fig3_6
    parameter: ○ points (simulation replaces the analog computer)
    value: 'Fig 3.5: (ζ, L) = (0.4, 1), (0.4, 1.5), (0.4, 2), (0.2, 1); Fig 3.6: ε0 = 1 at L = 1, 1.5'
    reason: 'positions of the analog ○ are not printed; points chosen before simulating, in the range the figures cover'
    decides: [ch3_fig3_5_sim_z04_l1, ch3_fig3_5_sim_z04_l15, ch3_fig3_5_sim_z04_l2, ch3_fig3_5_sim_z02_l1, ch3_fig3_6_sim_e1_l1, ch3_fig3_6_sim_scaling, ch3_fig3_5_stable_region_grows]
    readings: 'only these points were simulated; the DF-vs-exact deviation grows with L (2.6 % at L = 1, 11 % at L = 2 in the independent precomputation), so ○ at smaller L would agree better and ○ at larger L worse'
  - id: ch3_b2_fig3_16_parameters
    targets:
      - hirai_fig3_16
    parameter: KM, T1, L, F/M family of Fig 3.16
    value: KM = 50, T1 = 0.1, L = 0.05, F/M ∈ {0, 0.1, 0.2, 0.3, 0.4}
    reason: 'not printed; the values of every other example (L1343 「T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05」), F/M = 0.4 named in L1443 「F/M=0.4 となると自励振動を発生しない」'
    decides: [ch3_fig3_16_a04_no_touch, ch3_fig3_16_a04_no_touch_no_stagnation, ch3_fig3_16_a03_touch, ch3_fig3_16_jump_published_a01, ch3_fig3_16_jump_corrected_a01, ch3_fig3_16_jump_published_a02, ch3_fig3_16_jump_corrected_a02, ch3_fig3_16_jump_published_a04, ch3_fig3_16_jump_corrected_a04, ch3_fig3_16_low_a01_w10, ch3_fig3_16_low_a0_w5, ch3_fig3_16_sim_low_locked, ch3_fig3_16_sim_low_unlocked, ch3_fig3_16_sim_high_locks_below_published, ch3_fig3_16_high_branch_as_printed, ch3_fig3_16_region_reduced_by_l, ch3_fig3_16_corrected_zero_a04, ch3_fig3_16_sim_stagnating_selfosc_a04]
    readings: 'only L = 0.05 was evaluated; the printed L1443 「F/M=0.4 となると自励振動を発生しない」 fails for any L: where α*(L) > 0.4 (L below about 0.03 s) a no-stagnation self-oscillation exists at F/M = 0.4, above it the stagnating one'
  - id: ch3_b3_l_family
    targets:
      - hirai_fig3_20
      - hirai_fig3_22
      - hirai_fig3_23
    parameter: L family; φ2 unit; dashed curve reading
    value: L ∈ {0.01, 0.02, 0.05, 0.1} s; φ2 in degrees; dashed = locus (α*(L), ω_s(L))
    reason: not printed; must include L = 0.05
    decides: [ch3_fig3_20_l001_a05, ch3_fig3_20_l01_a03, ch3_fig3_22_l001_a04, ch3_fig3_22_l01_a02, ch3_fig3_22_increasing, ch3_fig3_23_l005_a01, ch3_fig3_23_l001_a03, ch3_fig3_23_l01_a02, ch3_fig3_23_limit_l005]
    readings: 'dashed curve: the per-L curve (3.43) (identical to Fig 3.20) is the alternative; φ2 in radians would only rescale Fig 3.23'
  - id: ch3_a_t1_fig3_21
    targets:
      - hirai_fig3_21
    parameter: T1 of Fig 3.21
    value: T1 = 0.1 s
    reason: not printed for Fig 3.21; the value of all examples (α* depends on L/T1 only)
    decides: [ch3_fig3_21_astar_l001, ch3_fig3_21_astar_l005, ch3_fig3_21_astar_l01, ch3_fig3_21_astar_l02, ch3_fig3_21_monotone, ch3_fig3_21_grows_then_shrinks, ch3_fig3_21_sim_a03_omega, ch3_fig3_21_below_selfosc, ch3_fig3_21_above_no_selfosc, ch3_fig3_21_above_no_selfosc_no_stagnation, ch3_fig3_21_f0_always_selfosc]
    readings: 'α* depends on L/T1 only, so another T1 rescales the L axis; the monotone decrease (ch3_fig3_21_grows_then_shrinks) and the stagnating oscillation above the curve hold for any T1'
  # ---- chapters 4-5 (ids ch4_/ch5_)
  - id: ch4_a2_KM_T1
    targets:
    - hirai_fig4_6
    - hirai_fig4_7
    - hirai_fig4_8
    - hirai_fig4_13
    - hirai_fig4_14
    - hirai_fig4_15
    - hirai_fig4_16
    - hirai_fig4_17
    - hirai_fig4_18
    parameter: KM, T1 of Figs 4.6–4.8, 4.13–4.18
    value: KM = 50, T1 = 0.1 s
    reason: 'printed only for Figs 4.4, 4.11, 4.12, 4.20, 4.21; the same values as chapters 2–3'
    decides:
    - ch4_fig4_6_dash_shrinks
    - ch4_fig4_6_area_shrinks
    - ch4_fig4_13_dash_shrinks
    - ch4_fig4_8_decreasing_b
    - ch4_fig4_8_h0_needs_b
    - ch4_fig4_8_backlash_widens_hysteresis
    - ch4_fig4_17_decreasing_b
    - ch4_fig4_17_decreasing_h
    - ch4_fig4_17_deadtime_alone
    - ch4_fig4_18_decreasing_b
    - ch4_fig4_18_decreasing_l
  - id: ch4_a2_b_family
    targets:
    - hirai_fig4_6
    - hirai_fig4_7
    - hirai_fig4_11
    - hirai_fig4_12
    - hirai_fig4_14
    - hirai_fig4_15
    parameter: backlash half-widths b of the region figures
    value: b = 0, 0.5, 1, 2
    reason: not printed; the checked claims hold for any family
    decides:
    - ch4_fig4_6_dash_shrinks
    - ch4_fig4_6_area_shrinks
  - id: ch4_a2_L_family
    targets:
    - hirai_fig4_13
    - hirai_fig4_16
    - hirai_fig4_18
    parameter: dead-time family L (and b = 1 of Figs 4.13, 4.16)
    value: L = 0, 0.05, 0.1, 0.2 s; b = 1
    reason: 'not printed (L = 0.05 is chapter 3''s value, b = 1 that of the worked examples)'
    decides:
    - ch4_fig4_13_dash_shrinks
    - ch4_fig4_18_decreasing_b
    - ch4_fig4_18_decreasing_l
  - id: ch4_a2_h_values
    targets:
    - hirai_fig4_8
    - hirai_fig4_14
    - hirai_fig4_15
    - hirai_fig4_16
    - hirai_fig4_17
    - hirai_fig4_18
    parameter: relay hysteresis h
    value: h = 2 where fixed (Figs 4.14–4.16, 4.18); family h = 0, 1, 2, 5 (Figs 4.8, 4.17)
    reason: h = 2 printed only for Fig 4.7 (L1830)
    decides:
    - ch4_fig4_8_decreasing_b
    - ch4_fig4_17_decreasing_b
    - ch4_fig4_17_decreasing_h
    - ch4_fig4_18_decreasing_b
    - ch4_fig4_18_decreasing_l
  - id: ch4_a2_L_fig4_17
    targets:
    - hirai_fig4_17
    parameter: dead time of Fig 4.17
    value: L = 0.1 s
    reason: not printed; the value of the worked example L2113 「L=0.1 とし」
    decides:
    - ch4_fig4_17_decreasing_b
    - ch4_fig4_17_decreasing_h
    - ch4_fig4_17_deadtime_alone
  - id: ch5_a9_inertial_parameters
    targets:
    - hirai_fig5_4
    - hirai_fig5_5
    parameter: ζ, m, n, F/K, F_M/K and the start of Figs 5.4, 5.5
    value: ζ = 0.1, m = n = 1, F/K = 0.2, F_M/K = 0.1, at rest with θ_L0 = 2, θ_M0 = θ_L0 + θ_B/2
    reason: 'only θ_B printed (L2340 「θ_B : 0.5」, L2344 「θ_B: 2.5」); a set searched for, picked because it gives the described behaviour (rest for 0.5, limit cycle for 2.5): the two behaviour entries are therefore calibrations; underdetermined'
    decides:
    - ch5_fig5_4_comes_to_rest
    - ch5_fig5_5_sustained
    - ch5_fig5_5_attracting
    - ch5_fig5_4_rest_theta_m
    - ch5_fig5_4_rest_theta_l
    - ch5_fig5_4_first_impact_speed
    - ch5_fig5_5_load_rest
    - ch5_fig5_5_half_period
    readings: 'searched with n = m, F_M = F/2, θ_L0 = 2, ζ = 0.1: m = 0.5 with F/K = 0.1 or 0.2, m = 1 with F/K = 0.1, m = 2 with F/K = 0.1 also give rest for θ_B = 0.5 and sustained oscillation to τ = 300 for θ_B = 2.5; F/K = 0.3 (ζ = 0.1) and ζ = 0.2–0.3 (m ∈ {0.5, 1, 2}, F/K ∈ {0.1, 0.2, 0.3}) give no sustained oscillation for θ_B = 2.5; attraction checked only for the set used'
  - id: ch5_a16_friction_family
    targets:
    - hirai_fig5_8
    parameter: F/KA family of Fig 5.8
    value: 0, 0.1, 0.2, 0.3
    reason: 'only F/KA = 0 (arrow, L2444 「F/KA=0 の実線上矢印で示した」) and 0.2 (Fig 5.7) implied'
    decides:
    - ch5_fig5_8_friction_raises_gain
  - id: ch4_a18_stability_family
    targets:
    - hirai_fig4_20
    - hirai_fig4_21
    parameter: cases of the stability statements 'for every b' and 'with hysteresis' (L2070 「第2節で論じたりレーのきりかえにむだ時間のない場合の自励振動は安定」, L2115 「第3節で論じたりレーのきりかえにむだ時間のある場合の自励振動は安定」, L2123 「ヒステリシスのある場合も同様な考察をすればこの自励振動も安定」)
    value: b = 0.25, 0.5, 1, 2, 4 (h = 0) and the grid b × h, h = 0.5, 1, 2 (config hirai.ch4_5.fig4_20/fig4_21.family)
    reason: no case is printed besides b = 1; fixed before any result was computed
    decides:
    - ch4_fig4_20_stable_all_b
    - ch4_fig4_20_stable_hysteresis
    - ch4_fig4_21_stable_all_b
    - ch4_fig4_21_stable_hysteresis
    - ch4_fig4_20_sim_attracting_all_b
    - ch4_fig4_20_sim_attracting_hysteresis
    - ch4_fig4_21_sim_attracting_all_b
    - ch4_fig4_21_sim_attracting_hysteresis
not_carried:
  # ---- chapter 3
  - line: 1024
    quote: たとえこの系が2次おくれの系でリレーが理想的な特性を有する場合でも、このサーボ系には自励振動が発生する
    target: hirai_fig3_21
    category: duplicate
    reason: carried by ch3_fig3_21_f0_always_selfosc (and ch3_fig3_21_below_selfosc)
  - line: 1027
    quote: クーロン摩擦が或る程度存在するとこの摩擦トルクのために、自励振動の発生をおさえ、系を安定化ならしめる
    category: duplicate
    reason: carried by ch3_fig3_11_settles, ch3_fig3_5_stable_region_grows (dead time in the electrical part, ch. 3 sec. 2) and ch3_fig3_21_above_no_selfosc (relay switching dead time, ch. 3 sec. 3)
  - line: 1083
    quote: (3.8) 式は超越方程式であるが、左辺と右辺を別々にグラフに画きその交点を求めることにより図式的にとくことができる
    target: hirai_fig3_2
    category: definition
    reason: the author's graphical method; the curves of Figs 3.2-3.4 are drawn from the closed form L = arccos(ω²)/ω (derived entries); the graphical reading matters only for the printed 0.75 (ch3_fig3_4_lc_z04_printed)
  - line: 1102
    quote: この曲線上において自励振動を発生する。つぎに述べる安定判別によりこの自励振動は不安定であることがわかる
    target: hirai_text_ch3_s0
    category: duplicate
    reason: carried by ch3_s0_sim_unstable
  - line: 1102
    quote: 自励振動の振幅 a は系への階段状入力 a の大きさ
    category: definition
    reason: the DF amplitude is set by the initial step; used as ε0 in Figs 3.5, 3.6 (correction ch3_c_amplitude_a_over_omega)
  - line: 1104
    quote: L が 0.75 以上の値をとつても不安定とならず
    target: hirai_fig3_4
    category: duplicate
    reason: the same 0.75 as ch3_fig3_4_lc_z04_printed; the stabilisation by friction is ch3_fig3_11_settles
  - line: 1135
    quote: 誤差信号 ε のある初期値 ε0 から出発して1サイクルたつた後、また ε0 にもどるリミットサイクル
    target: hirai_fig3_5
    category: qualitative
    reason: interpretation of the unstable DF cycle in the phase plane; its instability is ch3_s0_sim_unstable
  - line: 1147
    quote: 第3.7図 計算機ブロック線図 ( x = τ/2 , y = 100/8 ε )
    category: not-checkable
    reason: scale factors of the analog computer (schematic; the meaning of the printed x = τ/2 is unclear); the analog results are replaced by the DDE simulation
  - line: 1149
    quote: むだ時間要素としては円形に配列したコンデンサ上を定速度で回転するモータに直結したブラシを移動させることによつてコンデンサを次々に充電し
    category: experimental
    reason: description of the analog delay unit; no number
  - line: 1155
    quote: むだ時間を含む系を位相面で解析した例は少なく
    category: qualitative
    reason: literature remark
  - line: 1188
    quote: 1 点をとるのに平均して 2, 3 回の試行で求める点を得る
    target: hirai_fig3_10
    category: not-checkable
    reason: trials of the hand construction with a transparent template; the emulation iterates the midpoint 3 times (delta_method n_iter), which says nothing about the author's trials
  - line: 1188
    quote: ただし初期条件として -L ≤ τ ≤ 0 で x = 2 , ẋ = 0 とし、 ζ = 0.4, 1.0 , Δτ = 0.2 とした
    target: hirai_fig3_10
    category: definition
    reason: 'inputs of Figs 3.10/3.12 (config fig3_10; reading ζ = 0.4 with L = 0.4, 1.0: correction ch3_c_delta_method_zeta)'
  - line: 1207
    quote: ζ=0.4 , F/K=0.5
    target: hirai_fig3_11
    category: definition
    reason: inputs of Figs 3.11/3.13 with L = 1.0, step 2, Δτ = 0.2 (L1208-L1212 「階段状入力」; config fig3_11)
  - line: 1219
    quote: そのときの ε
    target: hirai_fig3_11
    category: not-checkable
    reason: the steady-state error is defined but its value is not printed (our 0.299 is the derived ch3_fig3_11_eps_final)
  - line: 1242
    quote: 強制振動入力に対する基本調波振動の発生限界もこのむだ時間の
    target: hirai_fig3_16
    category: duplicate
    reason: the influence of the dead time on the fundamental-harmonic limit is carried by ch3_fig3_16_region_reduced_by_l (L1328 「むだ時間 L の存在のために基本調波振動の発生領域が」)
  - line: 1250
    quote: またリレーにヒステリシスがある場合も全く同様にして論ずることができるのでここでは省略する
    category: not-checkable
    reason: the hysteresis case is not worked out
  - line: 1343
    quote: 1例として T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05 の場合の出力速度波形を
    target: hirai_fig3_17
    category: definition
    reason: inputs of Figs 3.17(a), (b) with F/M = 0.1, 0.4 (L1346 「F/M = 0.1 および 0.4 の場合について計算した」; config fig3_17)
  - line: 1355
    quote: φ2/ω < L となり，リレーの出力トルクがクーロン摩擦トルクにうちかつことができず
    target: hirai_fig3_20
    category: duplicate
    reason: the stagnation condition; carried by ch3_fig3_20_sim_below_no_dwell, ch3_fig3_20_sim_above_dwell and ch3_fig3_19_stagnates
  - line: 1363
    quote: 出力速度 θ'(t) はリレーの出力トルクが零から ±M に変化する時点に於いて零から変化しはじめ、リレーの出力トルクが再び零になつた後に零となり
    target: hirai_fig3_19
    category: duplicate
    reason: the stagnation waveform; carried by ch3_fig3_19_stagnates and ch3_fig3_19_sim_waveform
  - line: 1414
    quote: 1例として T_1=0.1 , KM=50 , ω=20 , A=10 , L=0.05 の場合の出力速度波形を F/M=0.6 の場合について
    target: hirai_fig3_19
    category: definition
    reason: inputs of Fig 3.19 (config fig3_19)
  - line: 1425
    quote: L ≤ φ2/ω であれば出力速度 θ'(t) が零になったときにリレーは |M| なる出力トルクを示し, しかも F < M であるから出力に停滞現象を生ずることはない
    target: hirai_fig3_20
    category: duplicate
    reason: carried by ch3_fig3_20_sim_below_no_dwell
  - line: 1437
    quote: 第3.20図 出力に停滞現象を生ずる限界 ( T_1 = 0.1 )
    target: hirai_fig3_20
    category: definition
    reason: input of Fig 3.20 (the L family is assumed, ch3_b3_l_family)
  - line: 1443
    quote: すなわち、クーロン摩擦の大きさがある程度以上の値であると、このクーロン摩擦トルクによって振動がおさえられ自励振動が発生しなくなる
    target: hirai_fig3_16
    category: qualitative
    reason: 'no level printed; in the model it holds from F/M = 1/2 on (the simulated oscillation at F/M = 0.55 decays), while the printed level F/M = 0.4 is the discrepancy ch3_fig3_16_a04_no_touch'
  - line: 1449
    quote: L ≥ φ2/ω においてはリレー出力がクーロン摩擦トルクより小となる所があり、そこではクーロン摩擦トルクのため系の出力が停滞し、自励振動を持続することはできない
    target: hirai_fig3_21
    category: duplicate
    reason: the reason given for the boundary of Fig 3.21; carried as printed by ch3_fig3_21_above_no_selfosc (discrepancy) and ch3_fig3_16_a04_no_touch (discrepancy)
  - line: 1484
    quote: クーロン摩擦がある程度存在すると、たとえ L が大でも自励振動を発生しなくなることがわかる
    target: hirai_fig3_21
    category: qualitative
    reason: no level printed; in the model true from F/M = 1/2 on; the curve of Fig 3.21 itself is ch3_fig3_21_above_no_selfosc
  - line: 1488
    quote: (3.25)式を(3.41)式の左辺に代入し、右辺が零となる ω を求めれば、それが自励振動角周波数 ω を与える
    target: hirai_fig3_22
    category: definition
    reason: the procedure of Figs 3.22, 3.23 (no printed value; curves are derived entries)
  - line: 1499
    quote: この曲線の下領域で自励振動が発生する
    target: hirai_fig3_22
    category: duplicate
    reason: 'the dashed limit of Figs 3.22/3.23 is the boundary of Fig 3.21: ch3_fig3_21_below_selfosc, ch3_fig3_21_above_no_selfosc'
  - line: 1503
    quote: 一例として T_f = 0.1 , KM = 50 , L = 0.05 , F/M = 0.1 の場合の出力速度波形を第3.24図に示す
    target: hirai_fig3_24
    category: definition
    reason: inputs of Fig 3.24 (config fig3_24; T_f read T1, correction ch3_c_notation_t1_k1)
  - line: 1560
    quote: L ≥ φ2/ω の場合にはさきに3.1および3.2節に述べたように系の出力に停滞現象が起り、したがってこの場合は系の動作は安定であると考えられ
    target: hirai_text_ch3_s1
    category: duplicate
    reason: a conjecture on the stagnating oscillations; the forced stagnating orbit of Fig 3.19 attracts the simulation from rest (ch3_fig3_19_sim_waveform), the stagnating self-oscillation too (ch3_fig3_16_sim_stagnating_selfosc_a04)
  - line: 1621
    quote: G^*(s) = Z(1-d)/(Z-1)(Z-d)
    target: hirai_text_ch3_s1
    category: definition
    reason: 'the eight pulse transfer functions L1621-L1637 「G*(s) = Z(1-d)/(Z-1)(Z-d)」 are re-derived in the independent precomputation (correct up to the sign of the last three, correction ch3_c_s1_sigma_sign) and evaluated by servorepro.nonlinear.sampled'
  - line: 1651
    quote: B_0 = A_0 + A_1 + A_2 + A_3 + A_4 + A_5
    target: hirai_text_ch3_s1
    category: definition
    reason: the bilinear-transform coefficients B0-B5 (L1651-L1661 「B_0 = A_0 + A_1 + A_2 + A_3 + A_4 + A_5」) are an algebraic identity (checked by expansion in this audit, all six correct); the verdicts use the roots of (3.66) directly
  - line: 1669
    quote: クーロン摩擦の存在のために安定領域をますこと明らかにした
    category: duplicate
    reason: conclusions; carried by ch3_fig3_5_stable_region_grows
  - line: 1669
    quote: 安定な自励振動は存在しないことをたしかめた
    category: duplicate
    reason: conclusions; carried by ch3_s0_sim_unstable
  - line: 1671
    quote: 初期値の大きさにより系の動作が安定になったり、不安定になったりすることを位相面軌道を描いて検討した。また、上記の結果をアナログ計算機でたしかめた
    category: duplicate
    reason: conclusions; carried by ch3_s0_sim_unstable (step size decides) and the ○ claims ch3_fig3_5_sim_*
  - line: 1675
    quote: むだ時間のある場合はクーロン摩擦の大きさがある程度以下であるとリレーが理想的なものであつても自励振動を発生することを検討し
    category: duplicate
    reason: conclusions; carried by ch3_fig3_21_below_selfosc and ch3_fig3_21_f0_always_selfosc
  # ---- chapters 4-5
  - line: 1684
    quote: バックラッシュがあると、もともと安定な系でも不安定になり易く
    category: qualitative
    reason: introductory general statement; no case or parameter is given
  - line: 1730
    quote: KM=50 , T_1=0.1 , ω=5 の場合について
    target: hirai_fig4_4
    category: definition
    reason: printed parameters of Fig 4.4 (inputs)
  - line: 1730
    quote: 第4.4図からわかるようにバックラッシュ要素の入力として ω の小さいはんい … では z(t) の代りに z_1(t) をとつて考えても差支えない
    target: hirai_fig4_4
    category: qualitative
    reason: '差支えない has no measure (a threshold would be ours). The model''s distortion max|z − z1|/max|z| is 0.084 at the printed ω = 5, but it decreases with ω (0.130 at ω = 2, 0.048 at ω = 20; derived ch4_fig4_4_distortion_w5/_w20): the restriction to small ω is not what the model shows'
  - line: 1781
    quote: 振幅 A = A_1 の場合は唯一つの周期解、A_2 の場合は 2 つの周期解、A_3 の場合は周期解は存在しない
    category: not-checkable
    reason: 'illustration of the Fig 4.5 construction; A1, A2, A3 are not given'
  - line: 1805
    quote: 計算の結果、第4.6図の曲線の上の領域ではこの(4.6)式の第3式の条件も満足していることがわかる
    target: hirai_fig4_6
    category: not-checkable
    reason: 'within the fundamental-harmonic approximation x(t) is a sinusoid with x(T) = 0 and ẋ(T) < 0, so the condition holds identically: a check could not fail'
  - line: 1807
    quote: バックラッシュ要素から出力があるための条件は a > b であり
    target: hirai_fig4_6
    category: definition
    reason: definition of the dashed no-output line (derived entries ch4_fig4_*_wdash_*)
  - line: 1830
    quote: リレーのヒステリシスの幅 h=2 の場合、第4.7図を得る
    target: hirai_fig4_7
    category: definition
    reason: printed parameter of Fig 4.7
  - line: 1836
    quote: すなわち曲線の上側、破線の左側で基本調波振動が発生し、曲線の下側では分数調波振動のような基本調波振動以外の振動が発生する
    target: hirai_fig4_7
    category: definition
    reason: definition of the DF region of Fig 4.7; the simulated comparisons near and far from the curve are derived method comparisons (ch4_fig4_7_sim_*)
  - line: 1928
    quote: むだ時間 L=0.2 秒の場合を才4.11図に、 L=0.1 秒を才4.12図に示した。ただし KM=50 、 T_f=0.1 とした
    category: definition
    reason: printed parameters of Figs 4.11, 4.12
  - line: 1941
    quote: いづれにしても基本調波振動の発生領域は曲線の上，破線の左側の領域となる
    category: definition
    reason: 'definition of the DF region of Figs 4.11, 4.12 (simulated comparisons: ch4_fig4_11_sim_*, ch4_fig4_12_sim_*)'
  - line: 1943
    quote: リレーのきりかえにむだ時間がある場合は，ない場合に比していちじるしく異なったものとなることがわかる
    category: qualitative
    reason: いちじるしく異なった gives no direction or measure
  - line: 1963
    quote: L=0.1 , L=0.2 の場合について第4.14図および第4.15図に示すようになる
    category: definition
    reason: 'printed dead times of Figs 4.14, 4.15 (h not printed: assumption ch4_a2_h_values)'
  - line: 1981
    quote: バックラッシュの幅を一定とし、基本調波振動発生領域に対するむだ時間の影響をみれば第4.16図を得る
    target: hirai_fig4_16
    category: qualitative
    reason: no trend is stated for Fig 4.16 (the project's check is derived ch4_fig4_16_dash_shrinks)
  - line: 2017
    quote: リレー特性にヒステリシスのある場合も全く同様にして安定問題を論ずることができる
    category: duplicate
    reason: carried by ch4_fig4_20_stable_hysteresis, ch4_fig4_21_stable_hysteresis (L2117–2123 「ヒステリシスのある場合も同様な考察をすれば」)
  - line: 2060
    quote: b=1, KM=50, T_f=0.1 として(4.22')式を複素平面上に描けば第4.20図を得る
    target: hirai_fig4_20
    category: definition
    reason: printed parameters of Fig 4.20
  - line: 2068
    quote: 交点 P より大きい ω では G(jω) の軌跡は -1/N_0(a) の軌跡を囲んでいるから
    target: hirai_fig4_20
    category: duplicate
    reason: the Loeb argument behind ch4_fig4_20_stable (tested there with probes below and above a_P)
  - line: 2113
    quote: b=1 、 KM=50 、 T_1=0.1 、 L=0.1 とし
    target: hirai_fig4_21
    category: definition
    reason: printed parameters of Fig 4.21
  - line: 2131
    quote: このような系に発生する自励振動は安定であることをたしかめた
    category: duplicate
    reason: conclusion restating L2070 「第2節で論じたりレーのきりかえにむだ時間のない場合の自励振動は安定」, L2115 「第3節で論じたりレーのきりかえにむだ時間のある場合の自励振動は安定」, L2123 「ヒステリシスのある場合も同様な考察をすればこの自励振動も安定」 (ch4_fig4_20_stable_all_b, ch4_fig4_21_stable_all_b, *_stable_hysteresis)
  - line: 2167
    quote: なお簡単のために歯車比は 1:1 であるとする
    category: definition
    reason: model assumption of §2 (inputs of Figs 5.4, 5.5)
  - line: 2292
    quote: 解析を簡単にするために e=0 として
    category: definition
    reason: model assumption (plastic impact) used by the Fig 5.4/5.5 model
  - line: 2296
    quote: すなわち結合直後のモータ速度は、結合直前のモータ速度の 1/(1+m) 倍になる
    category: definition
    reason: arithmetic of the printed (5.20), built into the model
  - line: 2320
    quote: この状態ではモータの回転角の平衡状態を与える位相面上の特異点は存在せず
    category: definition
    reason: property of the printed (5.5) (constant forcing while separated)
  - line: 2332
    quote: この場合は線形系の場合よりも安定であることがわかる
    category: qualitative
    reason: 'friction alone against the linear system: no case and no measure of ''more stable'' is given; the singular-point shift itself is the arithmetic of (5.22)'
  - line: 2332
    quote: この場合には線形系の場合より不安定になり、サーボ機構の条件如何によっては自励振動を発生することになる
    category: qualitative
    reason: 'backlash alone: no case is given (the friction + backlash case of Fig 5.5 is carried by ch5_fig5_5_*)'
  - line: 2336
    quote: 点 Q_L における負荷の回転角の絶対値がモータ軸のクーロン摩擦トルクに相当する F/K より大きいときにはモータは再び誤差信号によって図のように正方向に回転する
    category: definition
    reason: the model's separation rule (with correction ch5_c17_separation_threshold)
  - line: 2340
    quote: '位相面軌道 (1) ( θ_B : 0.5 )'
    target: hirai_fig5_4
    category: definition
    reason: printed parameter of Fig 5.4
  - line: 2344
    quote: '位相面軌道 (2) ( θ_B: 2.5 )'
    target: hirai_fig5_5
    category: definition
    reason: printed parameter of Fig 5.5
  - line: 2351
    quote: 第5.4図を描いたときの定数のうち、バックラッシュの角度 θ_B のみを変化させることによって得られたものである
    target: hirai_fig5_5
    category: definition
    reason: the shared constants (assumption ch5_a9_inertial_parameters)
  - line: 2359
    quote: 出力部の連結歯車に幅 2b のバックラッシュが存在するものとする
    category: definition
    reason: model definition (half-width b)
  - line: 2433
    quote: F/KF=0.2 、 KK, T_i=7 のときの
    target: hirai_fig5_7
    category: definition
    reason: 'printed parameters of Fig 5.7 (reading: F/KA = 0.2, KK1T1 = 7, correction ch5_c23_amplitude_reading)'
  - line: 2444
    quote: ωT_i 値が増大する方向を F/KA=0 の実線上矢印で示した
    target: hirai_fig5_8
    category: lost-figure
    reason: the arrow of the lost figure
  - line: 2467
    quote: 第 5.8 図の実線上黒丸印より大きい ωT_i で安定な自励振動をするが、小さい ωT_i では自励振動は不安定とな
    target: hirai_fig5_8
    category: duplicate
    reason: the ● are drawn in the lost figure; the Loeb verdicts on both sides (P1 at ωT1 = 1.04 stable, P2 at 0.56 unstable, ● at 0.78) are carried by ch5_fig5_9_p1_stable and ch5_fig5_9_p2_unstable
  - line: 2473
    quote: また曲線より右の領域では不安定、左の領域では安定であることがわかる
    target: hirai_fig5_8
    category: lost-figure
    reason: regions of the lost Fig 5.8 relative to its solid curves
  - line: 2479
    quote: モータの停止限界は出力速度が零の時点で入力トルクの大きさが F のときである
    target: hirai_fig5_10
    category: definition
    reason: the stop condition from which (5.37) follows
  - line: 2514
    quote: したがってこの場合のこのサーボ機構の不安定領域は第 5.8 図に示すように実線と破線で囲まれた部分となる
    target: hirai_fig5_8
    category: lost-figure
    reason: 'region of the lost Fig 5.8 (its stop marks: the independent precomputation of Fig 5.8)'
  - line: 2522
    quote: その結果バックラッシュとクーロン摩擦の大きさの如何によって自励振動が発生することをたしかめ
    category: duplicate
    reason: conclusion restating Figs 5.4, 5.5 (ch5_fig5_4_comes_to_rest, ch5_fig5_5_*)
  - line: 2524
    quote: クーロン摩擦が大きくなるとこの摩擦トルクのため、自励振動は発生しなくなり、サーボ機構の安定領域が増加することをたしかめた
    category: duplicate
    reason: conclusion restating L2516 「KT_i の値を 3.5 以下にえらぶ必要がある」 (ch5_fig5_8_friction_raises_gain)
  # ---- chapters 1-2, appendix 1
  - {line: 170, quote: その出力速度が0になるところでもこのような停滯現象を生ぜず，入力信号に対して出力は連続的な応答を示すことになる, category: duplicate, reason: the existence of non-sticking periodic motion is carried by ch1_fig1_7_sim_below_no_stick (no sticking below the limit curves)}
  - {line: 226, quote: このような周期的定常状態における速度波形は第1.5図に示すように T = π/ω を半周期として周期的に変化し、その符号は各半周期の初めは変化しない, target: hirai_fig1_6, category: definition, reason: the assumed form of the periodic solution (the basis of (1.6)-(1.10)); its validity on the limit curves is the derived entry ch1_fig1_7_valid_nonsticking}
  - {line: 265, quote: '第1.6図は ω=2, ζ=0.6, F/KA=0.2 と', target: hirai_fig1_6, category: definition, reason: 'parameters of Fig 1.6 (the at: of ch1_fig1_6_xi_deg); the figure prints no value to compare with, so Fig 1.6 is computed'}
  - {line: 343, quote: 図中斜線を施した部分で出力に停滞現象を生ずるようになる, target: hirai_fig1_8, category: lost-figure, reason: 'the drawing of the hatched region; the boundary is the sticking limit, tested as a claim by ch1_fig1_7_sim_below_no_stick / ch1_fig1_7_sim_above_sticks'}
  - {line: 343, quote: F/KA=0 なる曲線はクーロン摩擦のない線形系に対するものである, target: hirai_fig1_8, category: definition, reason: labels the F/KA = 0 curve (the model's F = 0 case)}
  - {line: 356, quote: 図中 F/KA=0 の曲線は前節の場合と同様にクーロン摩擦のない線形系に対するものである, target: hirai_fig1_9, category: definition, reason: labels the F/KA = 0 curve}
  - {line: 356, quote: 図中の破線は出力に停滞現象を生ずる限界を示している, target: hirai_fig1_9, category: definition, reason: 'labels the dashed sticking-limit locus (regression entries ch1_fig1_9_dashed_w20, ch1_fig1_9_dashed_asymptote, derived)'}
  - {line: 363, quote: 静止摩擦トルクがクーロン摩擦トルクに等しい場合には, target: hirai_fig1_10, category: experimental, reason: a property of the experimental rig}
  - {line: 363, quote: 前章までに用いた F/KA の値は F_v/K'A_v で与えられることになる, target: hirai_fig1_10, category: experimental, reason: conversion for the measurements; the amplifier gain K′ is not given and the measured points are lost}
  - {line: 363, quote: F_v の値が一定(10V)となるように調整し, target: hirai_fig1_10, category: experimental, reason: 'setting of the lost measurements (Figs 1.10, 1.11)'}
  - {line: 367, quote: '振幅特性 (实验值: ω_0 = 18.8)', target: hirai_fig1_10, category: experimental, reason: 'natural frequency of the rig; the measured points are lost. In the model it only scales the ω_a axis of the theory overlay (ch1_fig1_10_overlay_omega0 reads it back, derived)'}
  - {line: 371, quote: '位相特性 (实验值: ω_0 = 18.8)', target: hirai_fig1_11, category: experimental, reason: 'as for Fig 1.10 (ch1_fig1_11_overlay_omega0, derived)'}
  - {line: 378, quote: これを第1・8図および第1・9図の計算結果と比較すると、傾向として相当よい一致を示している, target: hirai_fig1_10, category: experimental, reason: comparison of the lost measurements with the theory}
  - {line: 378, quote: 実際の測定においては高周波域においては搬送波の影響と相まってサーボ機構の電気部分の位相おくれが無視できない程度に大きくなる, target: hirai_fig1_11, category: experimental, reason: a property of the measuring rig}
  - {line: 378, quote: 出力に停滞現象を生ずる限界を適確に見出すことは非常に困難である, target: hirai_fig1_10, category: experimental, reason: a remark on the measurement}
  - {line: 470, quote: ζ_1 = 0.4 、 ζ_2 = 0.5 および ζ_1 = 0.4 、 ζ_2 = 1.5 としたものであつて, target: hirai_fig1_14, category: definition, reason: 'parameters of Fig 1.14 (the at: of ch1_fig1_14_case*)'}
  - {line: 476, quote: 出力に停滯現象を生ずる場合でも、この出力が入力信号と同一角周波数の振動をする場合がある, category: qualitative, reason: an existence remark without parameters about a case the paper does not analyse (この場合の理論的解析は非常に困難であるのでここでは省略した); no predicate with a stated point}
  - {line: 492, quote: リレー特性にヒステリシスのある場合には自励振動を発生することがある, target: hirai_fig2_5, category: duplicate, reason: the simulated self-oscillation of the loop with h = 10 is compared in ch2_fig2_8_claim_notch_at_omega0 (its existence is part of that claim)}
  - {line: 510, quote: 以下では F < M であるものとする, category: definition, reason: assumption of the chapter (every α = F/M used is < 1)}
  - {line: 512, quote: リレー特性に不感帯のない場合には制御対象への入力トルクが零になることはないで、このサーボ機構の出力に停滯現象を生ずることはない, category: not-checkable, reason: follows from F < M by construction of the model (the relay torque ±M always exceeds F); a check would read the input back}
  - {line: 516, quote: リレー特性が第2.2図(b)に示すような一般的な特性の場合には、リレー特性に不感帯があるためにサーボ機構の出力に停滯現象を生じ、出力波形を正確に求めることは非常に困難である, category: not-checkable, reason: the relay with a dead zone is not analysed by the paper and not modelled}
  - {line: 610, quote: '第2.5図は1例として KM=50 , h=10 , T_1=0.1 として', target: hirai_fig2_5, category: definition, reason: parameters of Fig 2.5 (config relay and fig2_5)}
  - {line: 620, quote: '第2.6図 自励振動の出力波形 ( KM=50 , h=10 , T_1=0.1 , F/M=0.2 )', target: hirai_fig2_6, category: definition, reason: 'parameters of Fig 2.6; the figure prints no value to compare with, so Fig 2.6 is computed'}
  - {line: 623, quote: '第 2.6 図は KM = 50 , h = 10 , T_f = 0.1 , F/M = 0.2 として自励振動の出力波形の 1 例を示したものである', target: hirai_fig2_6, category: definition, reason: 'the same parameters in the text (T_f = T1, OCR)'}
  - {line: 634, quote: 入力角周波数 ω とサーボ機構のパラメータの如何によつてはこの種の基本調波振動を発生せず、高調波振動、分数調波振動, target: hirai_fig2_8, category: duplicate, reason: carried (h = 10) by ch2_fig2_8_claim_no_fundamental_below (no fundamental below the boundary)}
  - {line: 690, quote: (2.20)式の関係をも h=10 とし、F/M をパラメータとして示した一例が第2.8図であつて, target: hirai_fig2_8, category: definition, reason: parameter of Fig 2.8}
  - {line: 697, quote: k=0 なるヒステリシスのない理想的なリレー特性の場合についても同様に論ずることができ, target: hirai_fig2_9, category: definition, reason: 'parameter of Fig 2.9 (k = h, OCR)'}
  - {line: 697, quote: すなわち、この領域ではこのリレーサーボ機構は入力信号に追従しないことになる, target: hirai_fig2_8, category: duplicate, reason: restates the sentence carried by ch2_fig2_8_claim_no_fundamental_below}
  - {line: 707, quote: '第2.10図 強制入力に対する出力速度波形 ( KM=50 , T_1=0.1 , F/M=0.1 , A=10 , ω=20 )', target: hirai_fig2_10, category: definition, reason: 'parameters of Fig 2.10; the figure prints no value to compare with, so Fig 2.10 is computed'}
  - {line: 715, quote: '一例として KM=50 , T_1=0.1 , ω=20 , A=10 とし, F/M=0.1 として計算した結果を示せば第2.10図を得る', target: hirai_fig2_10, category: definition, reason: the same parameters in the text}
  - {line: 723, quote: k=0 なるリレーにヒステリシスのない場合の φ の値の一例を示せば第2.11図に示すようになる, target: hirai_fig2_11, category: definition, reason: 'parameter of Fig 2.11 (k = h, OCR)'}
  - {line: 729, quote: これらの点は第2.9図に示した基本調波振動の発生領域の境界上にある, target: hirai_fig2_11, category: definition, reason: 'in the model the circle is computed as the root of A_min(ω) = A, i.e. on the boundary by construction (derived ch2_fig2_11_circles_on_fig2_9_boundary); that no fundamental exists below it: see the not_carried item of the same line (L729, first sentence)'}
  - {line: 729, quote: 第2.11図よりリレー要素およびクーロン摩擦の存在のために位相特性がいちぢるしく異なることがわかる, target: hirai_fig2_11, category: qualitative, reason: a comparison without a measure; its two checkable parts are ch2_fig2_11_claim_asymptote_above_minus90_increasing and ch2_fig2_11_claim_linear_servo_90_to_minus90}
  - {line: 731, quote: ω≠0 なるリレーにヒステリシスのある場合にも第2.11図と同様の曲線が得られるが, target: hirai_fig2_11, category: qualitative, reason: 'similar curves with h ≠ 0 (ω = h, OCR), no figure or value; the finite band is carried by ch2_fig2_8_claim_finite_band_with_hysteresis'}
  - {line: 999, quote: 'T_I = 0.1 , KM = 50 としてこの系に発生する自励振動角周波数 ω_0 およびリレーの出力トルクに対する出力速度の位相差 φ_2 を図式的に求めた結果を第', target: hirai_fig2_13, category: definition, reason: 'parameters of Figs 2.13, 2.14 (T_I = T1, OCR)'}
  - {line: 1001, quote: ただし計算を簡単にするため n=1 とした, target: hirai_fig2_13, category: definition, reason: the approximation order of the graphical method}
  - {line: 1012, quote: 同じ F/M の値をパラメータにもつ二曲線の交点によって与えられる ω_0 と φ_2 が求むる自励振動角周波数および位相差である, target: hirai_fig2_13, category: definition, reason: 'describes the (approximate, n = 1) graphical method; the paper prints no value read from Figs 2.13, 2.14; the method comparison with the exact solution is derived (ch2_fig2_14_graphical_*)'}
  - {line: 1012, quote: この図で点線が図式的に求めたものであり、実線は, target: hirai_fig2_14, category: lost-figure, reason: the line styles of the lost Fig 2.14}
  - {line: 1016, quote: さきに求めた正確な計算による結果と比較した, target: hirai_fig2_14, category: qualitative, reason: the conclusion states a comparison but no result of it}
  - {line: 729, quote: 入力信号の角周波数が丸印で示した点の角周波数よりも小さい場合には基本調波振動を発生しない, target: hirai_fig2_11, category: not-checkable, reason: 'not decided. At h = 0, A = 10, ω = 0.95 ω_circle the event-driven simulation from rest shows no fundamental at F/M = 0.4 (switching intervals off the input period by 5.9 rad), no periodic switching at F/M = 0, 0.2, 0.6, and at F/M = 0.8 a sliding mode of the ideal relay (over 1e5 switchings by t = 1.18 s) that the simulator cannot carry through; in a sliding mode the output may follow the input, so the printed statement is open for the ideal relay. The h = 10 counterpart (L697 「各曲線より下の領域に対する入力信号に対しては入力と同一周波数の出力を発生せず」) is the claim ch2_fig2_8_claim_no_fundamental_below'}
  - {line: 2576, quote: Z(τ) = 1 - ( 1 + tanh T/2T_i ) exp(-τ/T_i) 0 ≤ τ ≤ T, target: hirai_table_appendix, category: duplicate, reason: 'result (i), the same as row 1 of 付第1表 (app_table1_row1_formula; T_i = T1, OCR)'}
  - {line: 2588, quote: Z(τ) = k ( τ - T/2 ) 0 ≤ τ ≤ T, target: hirai_table_appendix, category: duplicate, reason: 'result (ii), row 2 of 付第1表 times k (app_table1_row2_formula)'}
  - {line: 2598, quote: Z(τ) = τ - T/2 - T_i, target: hirai_table_appendix, category: duplicate, reason: 'result (iii), row 4 of 付第1表 (app_table1_row4_formula)'}
  - {line: 2618, quote: z(τ) = 2/β sin β τ - sin β(T - τ) exp(-α T)/1 + 2 exp(-α T) cos β T + exp(-2α T), target: hirai_table_appendix, category: duplicate, reason: result (iv) printed without the factor exp(−ατ) (correction c27_appendix_T1); the table row 5 prints it and is carried by app_table1_row5_formula; the printed form's error is the derived app_text_iv_printed_error}

entries:
  # ================================================================ chapter 1
  - id: ch1_fig1_6_xi_deg
    target: hirai_fig1_6
    quantity: input phase ξ at the upward velocity zero crossing [deg]
    at: {omega: 2, zeta: 0.6, F_over_KA: 0.2}
    value: 36.532
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of 36.532 (independent precomputation)
    source:
      where: 'independent precomputation, Fig 1.6: ξ=0.637605 rad = 36.53° from (1.10) at the printed ω=2, ζ=0.6, F/KA=0.2 (L265 「ω=2, ζ=0.6, F/KA=0.2」)'
    kind: derived
  - id: ch1_fig1_6_vmax
    target: hirai_fig1_6
    quantity: θ̇max/A
    value: 0.42648
    tolerance: {abs: 5.0e-06}
    tolerance_reason: half a unit of the 5th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.6: θ̇max/A=0.42648 at τ≈0.848'
    kind: derived
  - {id: ch1_fig1_6_not_sticking, target: hirai_fig1_6, quantity: the printed case lies below the sticking limit (0.4322), value: true, source: {where: 'L265–L271 「(1.9), (1.10)両式から」: the figure shows a waveform computed from (1.9), which holds only without sticking (implicit in the paper, hence derived)'}, kind: derived}
  - {id: ch1_fig1_6_sim_waveform, target: hirai_fig1_6, quantity: 'max |θ̇_sim − θ̇_closed|/A over one period (simulation from rest, 40 periods)', value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located on the dense output) vs closed form: errors are ~1e-10 or below, bound 1e-6', source: {where: 'independent precomputation, Fig 1.6: simulation of (1.4) reproduces the waveform to 2e-12'}, kind: derived}
  - {id: ch1_fig1_6_sim_xi, target: hirai_fig1_6, quantity: '|ξ_sim − ξ_closed| [rad]', value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located on the dense output) vs closed form: errors are ~1e-10 or below, bound 1e-6', source: {where: 'independent precomputation, Fig 1.6 (ξ to 4e-12)'}, kind: derived}
  - id: ch1_fig1_7_lim_z06_w05
    target: hirai_fig1_7
    quantity: (F/KA) at the sticking limit, (1.17) with corrected (1.18)
    at: {omega: 0.5, zeta: 0.6}
    value: 0.1333
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.7 (ζ=0.6, ω=0.5)'
    kind: derived
  - id: ch1_fig1_7_lim_z06_w1
    target: hirai_fig1_7
    quantity: (F/KA) at the sticking limit, (1.17) with corrected (1.18)
    at: {omega: 1.0, zeta: 0.6}
    value: 0.3407
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.7 (ζ=0.6, ω=1.0)'
    kind: derived
  - id: ch1_fig1_7_lim_z06_w2
    target: hirai_fig1_7
    quantity: (F/KA) at the sticking limit, (1.17) with corrected (1.18)
    at: {omega: 2.0, zeta: 0.6}
    value: 0.4322
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.7 (ζ=0.6, ω=2.0)'
    kind: derived
  - id: ch1_fig1_7_lim_z02_w1
    target: hirai_fig1_7
    quantity: (F/KA) at the sticking limit, (1.17) with corrected (1.18)
    at: {omega: 1.0, zeta: 0.2}
    value: 0.5775
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.7 (ζ=0.2, ω=1.0)'
    kind: derived
  - id: ch1_fig1_7_lim_z10_w5
    target: hirai_fig1_7
    quantity: (F/KA) at the sticking limit, (1.17) with corrected (1.18)
    at: {omega: 5.0, zeta: 1.0}
    value: 0.4504
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.7 (ζ=1.0, ω=5.0)'
    kind: derived
  - id: ch1_fig1_7_high_freq_asymptote
    target: hirai_fig1_7
    quantity: (F/KA)_lim at ω = 1e4, ζ = 0.6
    value: 0.537029
    tolerance: {abs: 0.0001}
    tolerance_reason: 'the limit converges as O(1/ω): at ω = 1e4 the remaining gap is ~3e-5'
    source:
      where: 'independent precomputation: ω→∞: (F/KA)_lim → 2/√(4+π²) = 0.537029 for any ζ'
    kind: derived
  - id: ch1_fig1_7_low_freq_asymptote
    target: hirai_fig1_7
    quantity: (F/KA)_lim / (ω²/2) at ω = 0.01, ζ = 0.6
    value: 1.0
    tolerance: {abs: 0.001}
    tolerance_reason: O(ω²) correction; 1e-3 covers it at ω = 0.01 for ζ ≤ 1
    source:
      where: 'independent precomputation: ω→0: (F/KA)_lim → ω²/2 for any ζ'
    kind: derived
  - {id: ch1_fig1_7_claim_high_freq_zeta_independent, target: hirai_fig1_7, quantity: relative spread (max−min)/mean of the limit over the ζ family at ω = 10, at: {omega: 10.0}, value: 0.1, compare: le, tolerance_reason: 'a relative spread of 10 % is taken as hardly changing (fixed before the builder ran, assumption a_claim_thresholds); the obtained spread is 0.075, against 0.70 at ω = 0.5', source: {where: 'L320, after Fig 1.7', line: 320, quote: この図から高周波域では出力に停滯現象を生じない領域はどの値によってほとんど変化しない, reading: 'どの値 = ζ の値 (OCR; correction c_notation_ch1_2)', paraphrase: 'at high frequency the non-sticking region hardly depends on ζ'}, kind: claim, note: 'threshold chosen before running the builder, see assumption a_claim_thresholds'}
  - {id: ch1_fig1_7_claim_low_freq_smaller_zeta_wider, target: hirai_fig1_7, quantity: at ω = 0.5 the limit decreases strictly with ζ, at: {omega: 0.5}, value: true, source: {where: 'L320, after Fig 1.7', line: 320, quote: 低周波域ではどの値が小さいほど出力に停滯現象を生じない領域がひろがる, reading: どの値 = ζ の値 (OCR), paraphrase: 'at low frequency the smaller ζ, the wider the non-sticking region'}, kind: claim}
  - id: ch1_fig1_7_printed_c7_w2
    target: hirai_fig1_7
    quantity: limit with (1.18) as printed (no ζ factor), ζ = 0.6, ω = 2
    value: 0.395
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation: the printed form of (1.18) (correction c7_eq1_18_zeta_factor) changes the limit to 0.395 instead of 0.432'
    kind: derived
  - {id: ch1_fig1_7_valid_nonsticking, target: hirai_fig1_7, quantity: 'on every limit curve θ̇ > 0 on (0, T) (one sign change per half-period), ζ ≥ 0.2', value: true, source: {where: 'independent precomputation: the validity mask (θ̇ > 0 on (0, T) at the limit) had no failure on ω = 0.05–20 for ζ ∈ {0.2,…,1.0}'}, kind: derived}
  - {id: ch1_fig1_7_sim_below_no_stick, target: hirai_fig1_7, quantity: 'largest stuck-time fraction of the event-driven simulation of (1.4) at 0.97 × the limit curve, over the test points (ω, ζ)', at: {factor: 0.97, points: [[0.5, 0.4], [1.0, 0.2], [2.0, 0.6]]}, value: 0.0, compare: le, tolerance_reason: 'simulated stuck-time fraction: exactly 0 without sticking; sticking, where it appears, takes 0.6–2 % of the period (cross-check of Fig 1.7 in the independent precomputation); 0.001 separates the two far from both', source: {where: 'L314–L320, Fig 1.7', line: 314, quote: これらの曲線より上の領域では出力に停滞現象を生じ、下の領…域では停滯現象を生じない, paraphrase: 'above the curves the output sticks, below it does not'}, kind: claim, note: 'the simulation (stick-slip rule) is independent of the closed-form limit (1.17) with the corrected (1.18); test points within 3 % of the printed boundary'}
  - {id: ch1_fig1_7_sim_above_sticks, target: hirai_fig1_7, quantity: 'smallest stuck-time fraction at 1.03 × the limit curve over the same test points', at: {factor: 1.03, points: [[0.5, 0.4], [1.0, 0.2], [2.0, 0.6]]}, value: 0.001, compare: ge, tolerance_reason: 'simulated stuck-time fraction: exactly 0 without sticking; sticking, where it appears, takes 0.6–2 % of the period (cross-check of Fig 1.7 in the independent precomputation); 0.001 separates the two far from both', source: {where: 'L314–L320, Fig 1.7', line: 314, quote: これらの曲線より上の領域では出力に停滞現象を生じ、下の領…域では停滯現象を生じない}, kind: claim}
  - id: ch1_fig1_8_linear_peak
    target: hirai_fig1_8
    quantity: '|θ̇max/A| (ζ = 0.6)'
    at: {omega: 1.0, F_over_KA: 0.0, zeta: 0.6}
    value: 0.8333
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.8 (F/KA=0.0, ω=1.0); F/KA = 0, ω = 1 is the linear peak 1/(2ζ)'
    kind: derived
  - id: ch1_fig1_8_f01_w1
    target: hirai_fig1_8
    quantity: '|θ̇max/A| (ζ = 0.6)'
    at: {omega: 1.0, F_over_KA: 0.1, zeta: 0.6}
    value: 0.7336
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.8 (F/KA=0.1, ω=1.0); F/KA = 0, ω = 1 is the linear peak 1/(2ζ)'
    kind: derived
  - id: ch1_fig1_8_f02_w08
    target: hirai_fig1_8
    quantity: '|θ̇max/A| (ζ = 0.6)'
    at: {omega: 0.8, F_over_KA: 0.2, zeta: 0.6}
    value: 0.6215
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.8 (F/KA=0.2, ω=0.8); F/KA = 0, ω = 1 is the linear peak 1/(2ζ)'
    kind: derived
  - id: ch1_fig1_8_f04_w2
    target: hirai_fig1_8
    quantity: '|θ̇max/A| (ζ = 0.6)'
    at: {omega: 2.0, F_over_KA: 0.4, zeta: 0.6}
    value: 0.3051
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.8 (F/KA=0.4, ω=2.0); F/KA = 0, ω = 1 is the linear peak 1/(2ζ)'
    kind: derived
  - id: ch1_fig1_8_onset_f03
    target: hirai_fig1_8
    quantity: sticking-onset frequency ω_c for F/KA = 0.3
    value: 0.8494
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.8 (ω_c column)'
    kind: derived
  - id: ch1_fig1_8_boundary_w1
    target: hirai_fig1_8
    quantity: '|θ̇max/A| on the hatched-region boundary at ω = 1'
    value: 0.51
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.8: Hatched boundary (ζ=0.6) … (1, 0.3407, 0.5100)'
    kind: derived
  - {id: ch1_fig1_8_claim_peak_near_natural, target: hirai_fig1_8, quantity: 'max |ln ω_peak| over every gain curve of the family (ω_peak = where the curve is largest on its existence range)', value: 0.2231, compare: le, tolerance_reason: 'near the natural frequency = within a factor 1.25 of ω = 1 (fixed before the builder ran, assumption a_claim_thresholds)', source: {where: 'L343, Fig 1.8', line: 343, quote: このサーボ機構の固有角周波数の近傍で利得が最大になることがわかる, paraphrase: 'the gain is largest near the natural frequency of the servo'}, kind: claim, expect: discrepancy, explanation: 'on the assumed family F/KA = 0…0.4 (ζ = 0.6) the curves F/KA ≤ 0.3 peak at ω = 0.87–1.0, but F/KA = 0.4 exists only above its sticking onset ω_c = 1.44 and is largest there (|ln 1.44| = 0.37 > ln 1.25). Underdetermined: the printed family is lost; with F/KA ≤ 0.3 the printed statement holds (entry ch1_fig1_8_peak_near_natural_narrowed)', note: '0.2231 = ln 1.25; threshold: assumption a_claim_thresholds; family: assumption a1_fig1_8_9_family'}
  - {id: ch1_fig1_8_peak_near_natural_narrowed, target: hirai_fig1_8, quantity: 'max |ln ω_peak| over the curves with F/KA ≤ at.F_over_KA_max (narrowed version of ch1_fig1_8_claim_peak_near_natural)', at: {F_over_KA_max: 0.3}, value: 0.2231, compare: le, tolerance_reason: same threshold as the printed claim (ln 1.25), source: {where: 'narrowed reading of L343 「固有角周波数の近傍で利得が最大になる」: only the curves whose maximum lies where they exist below the F/KA = 0.4 onset'}, kind: derived}
  - {id: ch1_fig1_8_claim_gain_drops_with_friction, target: hirai_fig1_8, quantity: at every ω the gain decreases strictly with F/KA (where the curves exist), value: true, source: {where: 'L343, Fig 1.8', line: 343, quote: F/KA の値が大きくなると利得が低下し、ついには出力に停滞現象を生ずるようになる, paraphrase: 'as F/KA grows the gain drops until the output sticks'}, kind: claim}
  - {id: ch1_fig1_8_sim_vmax, target: hirai_fig1_8, quantity: '|θ̇max_sim − θ̇max_closed| at ω = 1, F/KA = 0.2', value: 1.0e-06, compare: le, tolerance_reason: 'simulated max read on a 2001-point grid of the dense output: grid error ≤ θ̈''s curvature × (π/2000)² / 8 ≈ 1e-7; bound 1e-6', source: {where: 'independent precomputation, Fig 1.8: cross-check (0.426477 vs 0.426477 at the Fig 1.6 point)'}, kind: derived}
  - id: ch1_fig1_9_f02_w2
    target: hirai_fig1_9
    quantity: ξ [deg], F/KA = 0.2, ω = 2
    value: 36.53
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.9'
    kind: derived
  - id: ch1_fig1_9_f04_w5
    target: hirai_fig1_9
    quantity: ξ [deg], F/KA = 0.4, ω = 5
    value: 38.25
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source:
      where: 'independent precomputation, Fig 1.9'
    kind: derived
  - id: ch1_fig1_9_circle_f02_omega
    target: hirai_fig1_9
    quantity: circle (sticking onset) ω_c for F/KA = 0.2
    value: 0.6214
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.9: −37.67 (0.6214)'
    kind: derived
  - id: ch1_fig1_9_circle_f02_xi
    target: hirai_fig1_9
    quantity: ξ at the circle for F/KA = 0.2 [deg]
    value: -37.67
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source:
      where: 'independent precomputation, Fig 1.9'
    kind: derived
  - id: ch1_fig1_9_dashed_w20
    target: hirai_fig1_9
    quantity: sticking-limit locus ξ_lim at ω = 20 [deg]
    value: 31.45
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source:
      where: 'independent precomputation, Fig 1.9: Dashed locus ξ_lim … 31.45° (20)'
    kind: derived
  - id: ch1_fig1_9_dashed_asymptote
    target: hirai_fig1_9
    quantity: ξ_lim at ω = 1e5 [deg]
    value: 32.48
    tolerance: {abs: 0.01}
    tolerance_reason: 2nd decimal of the independent precomputation plus the O(1/ω) convergence (≈1e-3 deg at ω = 1e5)
    source:
      where: 'independent precomputation: At the limit, ξ → 90° − arcsin(π/√(4+π²)) = 32.48°'
    kind: derived
  - {id: ch1_fig1_9_curves_cross_at_beta, target: hirai_fig1_9, quantity: 'spread of ξ over the F/KA family at ω = β = √(1−ζ²) [deg]', value: 1.0e-09, compare: le, tolerance_reason: exact identity; 1e-9 deg covers rounding, source: {where: 'independent precomputation: At ω = β … sin βT = 0, so every F/KA curve of Fig 1.9 crosses the linear (F=0) curve'}, kind: derived}
  - {id: ch1_fig1_9_claim_friction_leads_high_freq, target: hirai_fig1_9, quantity: 'at every ω of at.omega (above the crossing at ω = β = 0.8), ξ decreases strictly with F/KA (the phase lead over the linear curve grows)', at: {omega: [2.0, 5.0, 10.0]}, value: true, source: {where: 'L356, Fig 1.9', line: 356, quote: F/KA の値が大きくなるほど高周波域では線形系よりも位相が進むようになり, paraphrase: 'the larger F/KA, the more the phase leads the linear system at high frequency'}, kind: claim}
  - {id: ch1_fig1_9_claim_sticks_below_circle, target: hirai_fig1_9, quantity: 'smallest stuck-time fraction of the simulation of (1.4) at 0.95 × the circle frequency ω_c(F/KA), over at.F_over_KA (ζ = 0.6)', at: {factor: 0.95, F_over_KA: [0.1, 0.2, 0.3, 0.4]}, value: 0.001, compare: ge, tolerance_reason: 'simulated stuck-time fraction: exactly 0 without sticking; sticking, where it appears, takes 0.6–2 % of the period (cross-check of Fig 1.7 in the independent precomputation); 0.001 separates the two far from both', source: {where: 'L356, Fig 1.9', line: 356, quote: 低周波域では各曲線に対して丸印で示した点よりも低い角周波数に対して出力に停滞現象を生ずるようになる, paraphrase: 'at low frequency the output sticks below the frequency of the circle on each curve'}, kind: claim, note: 'test point within 5 % of the printed boundary; the simulation is independent of the closed-form onset'}
  - {id: ch1_fig1_9_no_stick_above_circle, target: hirai_fig1_9, quantity: 'largest stuck-time fraction at 1.05 × ω_c over the same F/KA', at: {factor: 1.05, F_over_KA: [0.1, 0.2, 0.3, 0.4]}, value: 0.0, compare: le, tolerance_reason: 'simulated stuck-time fraction: exactly 0 without sticking; sticking, where it appears, takes 0.6–2 % of the period (cross-check of Fig 1.7 in the independent precomputation); 0.001 separates the two far from both', source: {where: 'L356 「丸印で示した点よりも低い角周波数」: the other side of the circle (implied, not printed)'}, kind: derived}
  - id: ch1_fig1_9_printed_c8_w2
    target: hirai_fig1_9
    quantity: ξ [deg] from (1.20) as printed (factor B1 instead of 1/B1), F/KA = 0.2, ω = 2
    value: 47.3685
    tolerance: {abs: 5.0e-05}
    tolerance_reason: regression of a closed form; 4th decimal in degrees
    source:
      where: correction c8_eq1_20_gain_factor; regression value computed by this project (the corrected value is 36.532°), drawn dotted in Fig 1.9
    kind: derived
  - {id: ch1_fig1_9_sim_xi, target: hirai_fig1_9, quantity: '|ξ_sim − ξ_closed| [rad] at ω = 3, F/KA = 0.3', value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located on the dense output) vs closed form: errors are ~1e-10 or below, bound 1e-6', source: {where: 'cross-check: event-driven simulation of (1.4) against the closed forms'}, kind: derived}
  - id: ch1_fig1_10_overlay_omega0
    target: hirai_fig1_10
    quantity: 'ω_a of the linear overlay''s gain peak [rad/s] (the input ω0 = 18.8 read back: a scaling check of the overlay, not a result)'
    value: 18.8
    tolerance: {abs: 0.4}
    tolerance_reason: the overlay's log grid step at 18.8 rad/s is 2 % (0.37 rad/s); the peak is read on the grid
    source:
      where: 'L367 第1.10図 “振幅特性 (実験値: ω0 = 18.8)”; checks the scaling of the theory overlay only (no measured data: not an agreement)'
    kind: derived
  - id: ch1_fig1_11_overlay_omega0
    target: hirai_fig1_11
    quantity: 'ω_a where the linear overlay''s phase crosses 0 [rad/s] (the input ω0 = 18.8 read back, not a result)'
    value: 18.8
    tolerance: {abs: 0.05}
    tolerance_reason: linear interpolation between grid points of a smooth curve; 0.05 rad/s ≪ the 2 % grid step
    source:
      where: 'L371 第1.11図 “位相特性 (実験値: ω0 = 18.8)”; checks the scaling of the theory overlay only'
    kind: derived
  - id: ch1_fig1_14_a_case1
    target: hirai_fig1_14
    quantity: real root −a of s³+1.8s²+0.8s+1 (ζ1 = 0.4, ζ2 = 0.5)
    value: 1.678347
    tolerance: {abs: 5.0e-07}
    tolerance_reason: half a unit of the 6th decimal
    source:
      where: 'independent precomputation, Fig 1.14: factorization of the cubic, roots −1.678347, −0.060826 ± 0.769496j'
    kind: derived
  - {id: ch1_fig1_14_h1_equals_d_over_a, target: hirai_fig1_14, quantity: '|h′ − d/a| with h′ = h/c', value: 1.0e-12, compare: le, tolerance_reason: 'exact identity, rounding only', source: {where: 'independent precomputation: h′=h/c=d/a, so the constant (d/a−h′) is identically 0'}, kind: derived}
  - id: ch1_fig1_14_case1_w07
    target: hirai_fig1_14
    quantity: F/(K2A) at the sticking limit, corrected (1.29)
    at: {omega: 0.7, zeta1: 0.4, zeta2: 0.5}
    value: 0.5457
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.14 ((ζ1,ζ2)=(0.4, 0.5), ω=0.7); the cases are printed at L470 「ζ1 = 0.4、ζ2 = 0.5 および ζ1 = 0.4、ζ2 = 1.5」'
    kind: derived
  - id: ch1_fig1_14_case1_w1
    target: hirai_fig1_14
    quantity: F/(K2A) at the sticking limit, corrected (1.29)
    at: {omega: 1.0, zeta1: 0.4, zeta2: 0.5}
    value: 0.3806
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.14 ((ζ1,ζ2)=(0.4, 0.5), ω=1.0); the cases are printed at L470 「ζ1 = 0.4、ζ2 = 0.5 および ζ1 = 0.4、ζ2 = 1.5」'
    kind: derived
  - id: ch1_fig1_14_case2_w1
    target: hirai_fig1_14
    quantity: F/(K2A) at the sticking limit, corrected (1.29)
    at: {omega: 1.0, zeta1: 0.4, zeta2: 1.5}
    value: 0.4967
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.14 ((ζ1,ζ2)=(0.4, 1.5), ω=1.0); the cases are printed at L470 「ζ1 = 0.4、ζ2 = 0.5 および ζ1 = 0.4、ζ2 = 1.5」'
    kind: derived
  - id: ch1_fig1_14_case2_w2
    target: hirai_fig1_14
    quantity: F/(K2A) at the sticking limit, corrected (1.29)
    at: {omega: 2.0, zeta1: 0.4, zeta2: 1.5}
    value: 0.4127
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 1.14 ((ζ1,ζ2)=(0.4, 1.5), ω=2.0); the cases are printed at L470 「ζ1 = 0.4、ζ2 = 0.5 および ζ1 = 0.4、ζ2 = 1.5」'
    kind: derived
  - id: ch1_fig1_14_low_freq_asymptote
    target: hirai_fig1_14
    quantity: (F/K2A)_lim / (ω²/2) at ω = 0.02, (0.4, 0.5)
    value: 1.0006
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation: ω→0 gives (F/K2A)_lim/(ω²/2)→1 (1.0006 at ω=0.02)'
    kind: derived
  - id: ch1_fig1_14_large_zeta2_recovers_2nd_order
    target: hirai_fig1_14
    quantity: limit at ω = 1 for (ζ1, ζ2) = (0.4, 200)
    value: 0.4367
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation: with ζ2=200, 0.4367 vs 0.4360 at ω=1 (ζ2→∞ recovers the second-order curve)'
    kind: derived
  - id: ch1_fig1_14_printed_h1_w1
    target: hirai_fig1_14
    quantity: limit at ω = 1, (0.4, 0.5) with the printed h′ = h/√c
    value: 0.3866
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation: With the printed h′=h/√c … ω=1: 0.3866 vs 0.3806'
    kind: derived
  - {id: ch1_fig1_14_sim_below_no_stick, target: hirai_fig1_14, quantity: 'largest stuck fraction of the simulated third-order loop (state-space model, correction c10_eq1_21_friction_term) at 0.97 × the limit, both printed cases [ζ1, ζ2, ω]', at: {factor: 0.97, points: [[0.4, 0.5, 1.0], [0.4, 1.5, 1.0]]}, value: 0.0, compare: le, tolerance_reason: 'simulated stuck-time fraction: exactly 0 without sticking; sticking, where it appears, takes 0.6–2 % of the period (cross-check of Fig 1.7 in the independent precomputation); 0.001 separates the two far from both', source: {where: 'L470, Fig 1.14', line: 470, quote: この曲線より上の領域では出力に停滯現象を生じ、下の領域では停滯現象を生じない, paraphrase: 'above the curve the output sticks, below it does not'}, kind: claim, note: 'the simulation is independent of the closed-form limit (corrected (1.29)); test points within 3 % of the boundary'}
  - {id: ch1_fig1_14_sim_above_sticks, target: hirai_fig1_14, quantity: 'smallest stuck fraction at 1.03 × the limit, both printed cases', at: {factor: 1.03, points: [[0.4, 0.5, 1.0], [0.4, 1.5, 1.0]]}, value: 0.001, compare: ge, tolerance_reason: 'simulated stuck-time fraction: exactly 0 without sticking; sticking, where it appears, takes 0.6–2 % of the period (cross-check of Fig 1.7 in the independent precomputation); 0.001 separates the two far from both', source: {where: 'L470, Fig 1.14', line: 470, quote: この曲線より上の領域では出力に停滯現象を生じ、下の領域では停滯現象を生じない}, kind: claim}
  # ================================================================ chapter 2
  - id: ch2_fig2_5_omega0_a0
    target: hirai_fig2_5
    quantity: self-oscillation ω0 [rad/s]
    at: {F_over_M: 0.0}
    value: 8.0094
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 2.5 (F/M=0.0; KM=50, h=10, T1=0.1 printed at L610 「KM=50, h=10, T_1=0.1」)'
    kind: derived
  - id: ch2_fig2_5_omega0_a02
    target: hirai_fig2_5
    quantity: self-oscillation ω0 [rad/s]
    at: {F_over_M: 0.2}
    value: 7.4799
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 2.5 (F/M=0.2; KM=50, h=10, T1=0.1 printed at L610 「KM=50, h=10, T_1=0.1」)'
    kind: derived
  - id: ch2_fig2_5_omega0_a05
    target: hirai_fig2_5
    quantity: self-oscillation ω0 [rad/s]
    at: {F_over_M: 0.5}
    value: 5.8008
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 2.5 (F/M=0.5; KM=50, h=10, T1=0.1 printed at L610 「KM=50, h=10, T_1=0.1」)'
    kind: derived
  - id: ch2_fig2_5_omega0_a09
    target: hirai_fig2_5
    quantity: self-oscillation ω0 [rad/s]
    at: {F_over_M: 0.9}
    value: 1.4906
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 2.5 (F/M=0.9; KM=50, h=10, T1=0.1 printed at L610 「KM=50, h=10, T_1=0.1」)'
    kind: derived
  - id: ch2_fig2_5_phi2_deg_a0
    target: hirai_fig2_5
    quantity: φ2 [deg], F/M = 0
    at: {F_over_M: 0.0}
    value: 30.91
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source:
      where: 'independent precomputation, Fig 2.5'
    kind: derived
  - id: ch2_fig2_5_phi2_deg_a02
    target: hirai_fig2_5
    quantity: φ2 [deg], F/M = 0.2
    at: {F_over_M: 0.2}
    value: 21.47
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source:
      where: 'independent precomputation, Fig 2.5'
    kind: derived
  - {id: ch2_fig2_5_claim_omega0_decreasing_accelerating, target: hirai_fig2_5, quantity: 'ω0 decreases with F/M, with a slope whose magnitude grows', value: true, source: {where: L610, line: 610, quote: 自励振動の角周波 ω0 は減少し、その変化の割合はクーロン摩擦トルクが小さいところでは比較的小さく、…大きくなるほど大きくなる}, kind: claim}
  - {id: ch2_fig2_5_claim_phi2_decreasing_fastest_at_small, target: hirai_fig2_5, quantity: 'φ2 decreases with F/M and |Δφ2| between neighbouring grid points decreases strictly along the whole grid F/M = 0…0.95 (the rate is larger the smaller F/M)', value: true, source: {where: L610, line: 610, quote: 位相差 φ2 もクーロン摩擦トルクの増加と共に減少し、その変化の割合はクーロン摩擦トルクが小さいほど大きい}, kind: claim}
  - {id: ch2_fig2_5_generic_relay_solver_a0, target: hirai_fig2_5, quantity: '|ω0 of relay_limit_cycle(50/(s(0.1s+1)), h=10) − ω0 of Φ(T) = h/2KM| (F/M = 0)', at: {F_over_M: 0.0}, value: 1.0e-09, compare: le, tolerance_reason: both are exact; brentq tolerance 1e-14 in T, source: {where: "independent: the general Tsypkin/periodic-solution solver vs the paper's frequency equation (2.8), (2.12)"}, kind: derived}
  - {id: ch2_fig2_5_sim_omega0_a02, target: hirai_fig2_5, quantity: '|ω0_sim − ω0| [rad/s], F/M = 0.2', at: {F_over_M: 0.2}, value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located on the dense output) vs closed form: errors are ~1e-10 or below, bound 1e-6', source: {where: 'independent precomputation: done: 7.4799/0.3747 at F/M=0.2, to 1e-4'}, kind: derived}
  - {id: ch2_fig2_5_sim_phi2_a02, target: hirai_fig2_5, quantity: '|φ2_sim − φ2| [rad], F/M = 0.2', at: {F_over_M: 0.2}, value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located on the dense output) vs closed form: errors are ~1e-10 or below, bound 1e-6', source: {where: 'cross-check: event-driven simulation of the relay servo against the closed forms'}, kind: derived}
  - id: ch2_fig2_6_omega0
    target: hirai_fig2_6
    quantity: ω0 [rad/s]
    value: 7.47985
    tolerance: {abs: 5.0e-06}
    tolerance_reason: half a unit of the 5th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 2.6 (parameters printed in the caption, L621 「KM=50, h=10, T_1=0.1, F/M=0.2」)'
    kind: derived
  - id: ch2_fig2_6_half_period
    target: hirai_fig2_6
    quantity: half-period T [s]
    value: 0.420007
    tolerance: {abs: 5.0e-07}
    tolerance_reason: half a unit of the 6th decimal
    source:
      where: 'independent precomputation, Fig 2.6'
    kind: derived
  - id: ch2_fig2_6_t2
    target: hirai_fig2_6
    quantity: t2 (velocity reversal after the relay switch) [s]
    value: 0.0500879
    tolerance: {abs: 5.0e-08}
    tolerance_reason: half a unit of the 7th decimal
    source:
      where: 'independent precomputation, Fig 2.6'
    kind: derived
  - id: ch2_fig2_6_theta0
    target: hirai_fig2_6
    quantity: θ(0) = −h/2
    value: -5.0
    tolerance: {abs: 1.0e-09}
    tolerance_reason: exact by construction of the root; brentq tolerance
    source:
      where: '(2.12) with antiperiodicity: θ(0) = −θ(T) = −h/2; independent precomputation: θ(0) = −5.000'
    kind: derived
  - id: ch2_fig2_6_theta_min
    target: hirai_fig2_6
    quantity: minimum θ(t2)
    value: -5.8958
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 2.6'
    kind: derived
  - id: ch2_fig2_6_velocity_end
    target: hirai_fig2_6
    quantity: θ′(T−0) [rad/s]
    value: 39.01
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source:
      where: 'independent precomputation, Fig 2.6: θ′(0)=−39.010, θ′(T)=+39.010'
    kind: derived
  - id: ch2_fig2_6_accel_before_t2
    target: hirai_fig2_6
    quantity: θ″(t2−0) = (KM/T1)(1+α)
    value: 600.0
    tolerance: {abs: 0.01}
    tolerance_reason: 'one-sided difference with step 1e-7 s: truncation ≤ θ‴·1e-7/2 ≈ 3e-4'
    source:
      where: 'independent precomputation: θ″ jumps at t2 from (KM/T1)(1+α)=600 to (KM/T1)(1−α)=400'
    kind: derived
  - id: ch2_fig2_6_accel_after_t2
    target: hirai_fig2_6
    quantity: θ″(t2+0) = (KM/T1)(1−α)
    value: 400.0
    tolerance: {abs: 0.01}
    tolerance_reason: as ch2_fig2_6_accel_before_t2
    source:
      where: 'independent precomputation, Fig 2.6'
    kind: derived
  - {id: ch2_fig2_6_sim_waveform, target: hirai_fig2_6, quantity: 'max |θ_sim − θ_closed| over one period [rad]', value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located on the dense output) vs closed form: errors are ~1e-10 or below, bound 1e-6', source: {where: 'cross-check: event-driven simulation of the relay servo against the closed forms'}, kind: derived}
  - id: ch2_fig2_8_a0_w2
    target: hirai_fig2_8
    quantity: A_min = |KM Φ(π/ω) − h/2|, h = 10
    at: {F_over_M: 0.0, omega: 2}
    value: 29.27
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source:
      where: 'independent precomputation, Fig 2.8 (F/M=0.0, ω=2)'
    kind: derived
  - id: ch2_fig2_8_a02_w10
    target: hirai_fig2_8
    quantity: A_min = |KM Φ(π/ω) − h/2|, h = 10
    at: {F_over_M: 0.2, omega: 10}
    value: 1.954
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source:
      where: 'independent precomputation, Fig 2.8 (F/M=0.2, ω=10)'
    kind: derived
  - id: ch2_fig2_8_a06_w20
    target: hirai_fig2_8
    quantity: A_min = |KM Φ(π/ω) − h/2|, h = 10
    at: {F_over_M: 0.6, omega: 20}
    value: 4.418
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source:
      where: 'independent precomputation, Fig 2.8 (F/M=0.6, ω=20)'
    kind: derived
  - id: ch2_fig2_8_a08_w4
    target: hirai_fig2_8
    quantity: A_min = |KM Φ(π/ω) − h/2|, h = 10
    at: {F_over_M: 0.8, omega: 4}
    value: 1.651
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source:
      where: 'independent precomputation, Fig 2.8 (F/M=0.8, ω=4)'
    kind: derived
  - {id: ch2_fig2_8_claim_notch_at_omega0, target: hirai_fig2_8, quantity: 'max over at.F_over_M of |ω(A_min = 0) − ω0_sim| [rad/s]: the frequency where the (2.20) boundary vanishes against the self-oscillation frequency of an event-driven simulation of the autonomous loop (h = 10)', at: {F_over_M: [0.0, 0.2, 0.5]}, value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located on the dense output) vs closed form: errors are ~1e-10 or below, bound 1e-6', source: {where: 'L690–L697, Fig 2.8', line: 690, quote: この基本調波振動の発生領域内で A=0 となる角周波数は、…前節に求めたこのリレーサーボ機構の自励振動の角周波数 ω_0 を与える, paraphrase: 'within the region the frequency where A = 0 is the self-oscillation frequency ω0 found before'}, kind: claim, note: 'the grid-free identity A_min(ω0) = 0 of the two closed forms is ch2_fig2_8_notch_zero (derived: same Φ(T))'}
  - {id: ch2_fig2_8_claim_finite_band_with_hysteresis, target: hirai_fig2_8, quantity: 'with h = 10 and A = 0.8·h/2 = 4 (F/M = 0.2) the set {ω : A_min(ω) ≤ A} is one bounded interval inside the ω grid', value: true, source: {where: 'L731 (OCR = h≠0, correction c14_c16_relay_symbols)', line: 731, quote: ヒステリシスのある場合にも … 入力信号の振幅によつては、ある角周波数の範囲でのみ φ の曲線が得られ、その両側では基本調波振動を発生しない場合がある, more: [{line: 731, quote: ω≠0}]}, kind: claim, note: 'A = 0.8·h/2 chosen before computing: any A < h/2 qualifies since A_min → h/2 as ω → ∞'}
  - {id: ch2_fig2_8_notch_zero, target: hirai_fig2_8, quantity: max over F/M of A_min(ω0(F/M)), value: 1.0e-09, compare: le, tolerance_reason: exact identity (same Φ(T) root); rounding only, source: {where: 'same claim, evaluated exactly at ω0'}, kind: derived}
  - id: ch2_fig2_8_high_freq_h_over_2
    target: hirai_fig2_8
    quantity: A_min at ω = 1e4, F/M = 0.2
    value: 5.0
    tolerance: {abs: 1.0e-05}
    tolerance_reason: 'Φ(T) = O(T²) as T → 0: 1e-6 at ω = 1e4'
    source:
      where: 'independent precomputation, Fig 2.8: A_min → h/2 = 5 as ω→∞'
    kind: derived
  - {id: ch2_fig2_8_sim_fundamental, target: hirai_fig2_8, quantity: 'max deviation (rad) of the simulated relay-switch phase and period from the fundamental solution at A = at.A_over_Amin × A_min (start perturbed 2 %)', at: {F_over_M: 0.2, omega: 20.0, A_over_Amin: [1.05, 1.5]}, value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located on the dense output) vs closed form: errors are ~1e-10 or below, bound 1e-6', source: {where: 'L690, Fig 2.8', line: 690, quote: 入力信号の振幅 A の値がこれらの曲線の与える値より大きいとき、入力信号と同一角周波数の基本調波振動を発生することになる, paraphrase: 'above the curves a fundamental-harmonic oscillation occurs'}, kind: claim, note: 'test points 5 % and 50 % above the boundary'}
  - {id: ch2_fig2_8_claim_no_fundamental_below, target: hirai_fig2_8, quantity: 'largest |ω Δt − 2π| of the relay''s +switching intervals (second half of a 60-period simulation from rest) at A = 0.95 A_min', at: {F_over_M: 0.2, omega: 20.0, A_over_Amin: 0.95}, value: 0.01, compare: ge, tolerance_reason: 'a fundamental-harmonic oscillation gives |ω Δt − 2π| ≤ 1e-6 (simulation accuracy), anything else O(1); 0.01 rad (0.16 % of the period) separates the two far from both', source: {where: 'L697, Figs 2.8, 2.9', line: 697, quote: なお第2.8図、2.9図において各曲線より下の領域に対する入力信号に対しては入力と同一周波数の出力を発生せず、概周期振動あるいは分数調波振動を発生する, paraphrase: 'below the curves the output is not at the input frequency: almost-periodic or subharmonic oscillation'}, kind: claim, note: 'h = 10 (Fig 2.8) only; at h = 0 the ideal relay slides (see the not_carried item of L729 「入力信号の角周波数が丸印で示した点の角周波数よりも小さい場合には基本調波振動を発生しない」)'}
  - {id: ch2_fig2_8_claim_conditions_2_3_automatic, target: hirai_fig2_8, quantity: 'on the grid of at: every fundamental solution allowed by (2.20) satisfies x′(π/ω) < 0 and x(t) > −h/2 on (0, π/ω) (2nd and 3rd conditions of (2.15))', at: {h: [0.0, 10.0], F_over_M: [0.0, 0.2, 0.6], omega: [2.0, 4.0, 6.0, 10.0, 20.0, 50.0], A_over_Amin: [1.001, 1.5, 3.0]}, value: true, source: {where: 'L688, §3.2', line: 688, quote: 入力信号がこの条件を満足する場合の基本調波振動は(2.15)式の第2、第3式の条件を満足している, paraphrase: 'a fundamental allowed by (2.20) satisfies the 2nd and 3rd conditions of (2.15) automatically'}, kind: claim, expect: discrepancy, explanation: 'fails in a thin band above the (2.20) boundary: at h = 0, F/M = 0.6, ω = 2, A = 1.001 A_min the solution of (2.19) (either arcsin branch) has x(t) < −h/2 inside (0, π/ω) (min x = −0.62 at t = 0.34 s on the principal branch φ1 = −87.4°), so the relay would switch early and this fundamental does not exist; from A = 1.05 A_min on the conditions hold at every grid point (ch2_fig2_8_conditions_2_3_away_from_boundary). The existence boundary is there slightly above the (2.20) curve', note: 'x(t) checked on 2000 points of (0, π/ω); the grid of the independent precomputation (which found no violation)'}
  - {id: ch2_fig2_8_conditions_2_3_away_from_boundary, target: hirai_fig2_8, quantity: 'narrowed ch2_fig2_8_claim_conditions_2_3_automatic: the same test with A ≥ 1.05 A_min', at: {h: [0.0, 10.0], F_over_M: [0.0, 0.2, 0.6], omega: [2.0, 4.0, 6.0, 10.0, 20.0, 50.0], A_over_Amin: [1.05, 1.5, 3.0]}, value: true, source: {where: 'narrowed reading of L688 「(2.15)式の第2、第3式の条件を満足している」 (not printed)'}, kind: derived}
  - id: ch2_fig2_9_a0_w10
    target: hirai_fig2_9
    quantity: A_min, h = 0
    at: {F_over_M: 0.0, omega: 10}
    value: 3.268
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source:
      where: 'independent precomputation, Fig 2.9 (F/M=0.0, ω=10)'
    kind: derived
  - id: ch2_fig2_9_a02_w20
    target: hirai_fig2_9
    quantity: A_min, h = 0
    at: {F_over_M: 0.2, omega: 20}
    value: 0.74
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source:
      where: 'independent precomputation, Fig 2.9 (F/M=0.2, ω=20)'
    kind: derived
  - id: ch2_fig2_9_a08_w2
    target: hirai_fig2_9
    quantity: A_min, h = 0
    at: {F_over_M: 0.8, omega: 2}
    value: 7.275
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source:
      where: 'independent precomputation, Fig 2.9 (F/M=0.8, ω=2)'
    kind: derived
  - {id: ch2_fig2_9_no_notch_monotone, target: hirai_fig2_9, quantity: every A_min curve decreases strictly with ω (no notch with h = 0), value: true, source: {where: 'independent precomputation, Fig 2.9: No notch; A_min → 0 as ω→∞ (the paper says nothing about the shape of the h = 0 curves)'}, kind: derived}
  - {id: ch2_fig2_9_high_freq_to_zero, target: hirai_fig2_9, quantity: 'A_min at ω = 1e4, F/M = 0', value: 1.0e-06, compare: le, tolerance_reason: 'Φ(T) = O(T²): 6e-9 at ω = 1e4', source: {where: 'independent precomputation, Fig 2.9'}, kind: derived}
  - id: ch2_fig2_9_low_freq_asymptote
    target: hirai_fig2_9
    quantity: A_min / low-ω asymptote at ω = 0.3, F/M = 0.4
    value: 1.0
    tolerance: {abs: 1.0e-06}
    tolerance_reason: the neglected terms are O(e^{−T/T1}) = e^{−105}
    source:
      where: 'independent precomputation, Fig 2.9: A_min ≈ KM[(1−α)(π/2ω−T1)+αT1 ln(2/(1+α))]'
    kind: derived
  - {id: ch2_fig2_9_sim_fundamental, target: hirai_fig2_9, quantity: 'max deviation (rad) of the simulated switching phase/period from the fundamental at A = at.A_over_Amin × A_min (h = 0, start perturbed 2 %)', at: {F_over_M: 0.4, omega: 8.0, A_over_Amin: [1.05, 1.5]}, value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located on the dense output) vs closed form: errors are ~1e-10 or below, bound 1e-6', source: {where: 'L697, Fig 2.9', line: 697, quote: これらの曲線より上の領域で基本調波振動を発生する, paraphrase: 'above these curves the fundamental occurs'}, kind: claim, note: 'test points 5 % and 50 % above the boundary'}
  - id: ch2_fig2_10_t2
    target: hirai_fig2_10
    quantity: t2 [s]
    value: 0.0440762
    tolerance: {abs: 5.0e-08}
    tolerance_reason: half a unit of the 7th decimal
    source:
      where: 'independent precomputation, Fig 2.10 (KM=50, T1=0.1, F/M=0.1, A=10, ω=20 printed, L708 「KM=50, T_1=0.1, F/M=0.1, A=10, ω=20」)'
    kind: derived
  - id: ch2_fig2_10_phi2_deg
    target: hirai_fig2_10
    quantity: φ2 [deg]
    value: 50.508
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source:
      where: 'independent precomputation, Fig 2.10: φ2 = 50.508°'
    kind: derived
  - id: ch2_fig2_10_velocity_end
    target: hirai_fig2_10
    quantity: θ′(T−0) [rad/s]
    value: 30.464
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal
    source:
      where: 'independent precomputation, Fig 2.10'
    kind: derived
  - id: ch2_fig2_10_phi1_deg
    target: hirai_fig2_10
    quantity: φ1 [deg] with h = 0 (assumed)
    value: -4.06
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source:
      where: 'independent precomputation: h=0: sinφ1=−0.0708 (φ1=−4.06°)'
    kind: derived
  - {id: ch2_fig2_10_sim_waveform, target: hirai_fig2_10, quantity: 'max |θ′_sim − θ′_closed| [rad/s] (simulation from rest, 20 periods)', value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located on the dense output) vs closed form: errors are ~1e-10 or below, bound 1e-6', source: {where: 'cross-check: event-driven simulation of the relay servo against the closed forms'}, kind: derived}
  - {id: ch2_fig2_10_sim_phase, target: hirai_fig2_10, quantity: '|ω t_switch mod 2π| of the simulated relay switch (input phase φ1 at t = 0)', value: 1.0e-06, compare: le, tolerance_reason: 'simulation (DOP853, rtol 1e-10, atol 1e-12, events located on the dense output) vs closed form: errors are ~1e-10 or below, bound 1e-6', source: {where: 'independent precomputation: Direct simulation converges to this branch'}, kind: derived}
  - id: ch2_fig2_11_circle_a0_omega
    target: hirai_fig2_11
    quantity: circle ω_c (A_min(ω_c) = A = 10), F/M = 0
    at: {F_over_M: 0.0}
    value: 5.2447
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 2.11'
    kind: derived
  - id: ch2_fig2_11_circle_a0_phi
    target: hirai_fig2_11
    quantity: φ at the circle [deg], F/M = 0
    at: {F_over_M: 0.0}
    value: 69.25
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source:
      where: 'independent precomputation, Fig 2.11'
    kind: derived
  - id: ch2_fig2_11_a0_w20
    target: hirai_fig2_11
    quantity: φ [deg], F/M = 0, ω = 20
    at: {F_over_M: 0.0, omega: 20.0}
    value: -54.07
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source:
      where: 'independent precomputation, Fig 2.11'
    kind: derived
  - id: ch2_fig2_11_a02_w20
    target: hirai_fig2_11
    quantity: φ [deg], F/M = 0.2, ω = 20
    at: {F_over_M: 0.2, omega: 20.0}
    value: -39.42
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source:
      where: 'independent precomputation, Fig 2.11'
    kind: derived
  - id: ch2_fig2_11_a06_w100
    target: hirai_fig2_11
    quantity: φ [deg], F/M = 0.6, ω = 100
    at: {F_over_M: 0.6, omega: 100.0}
    value: -31.62
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal
    source:
      where: 'independent precomputation, Fig 2.11'
    kind: derived
  - {id: ch2_fig2_11_claim_asymptote_above_minus90_increasing, target: hirai_fig2_11, quantity: φ(ω = 1e5) > −90° for F/M > 0 and increasing with F/M, value: true, source: {where: 'L729, Fig 2.11', line: 729, quote: 角周波数が大きくなるにつれて φ の値はクーロン摩擦トルクとリレーの出力トルクとの比 F/M によつて定まる -90° よりも大きい一定値に收れんし、その値は F/M の値が大きくなるほど大きくなる, paraphrase: 'at high frequency φ converges to a constant above −90° set by F/M, larger for larger F/M'}, kind: claim, note: 'sign of φ: assumption a2_a6_fig2_11 (fixed by the linear-servo sentence of L729, entry ch2_fig2_11_claim_linear_servo_90_to_minus90)'}
  - {id: ch2_fig2_11_circles_on_fig2_9_boundary, target: hirai_fig2_11, quantity: max |A_min(ω_circle) − A| over the family, value: 1.0e-09, compare: le, tolerance_reason: brentq tolerance 1e-13 in ω, source: {where: 'L729 「これらの点は第2.9図に示した基本調波振動の発生領域の境界上にある」: the circle is computed as the root of A_min(ω) = A, so this is the solver''s stop rule (derived)'}, kind: derived}
  - {id: ch2_fig2_11_claim_linear_servo_90_to_minus90, target: hirai_fig2_11, quantity: 'phase lead of the velocity over the input of the linear servo KM/(s(1+T1 s)) in unity feedback: within 1° of +90° at ω = 1e-3 and of −90° at ω = 1e4 rad/s, strictly decreasing in between', value: true, source: {where: 'L729', line: 729, quote: リレー要素およびクーロン摩擦を含まない2階の線形サーボ機構においては、φ の値は角周波数の変化に伴つて 90° から -90° の間で変化する, paraphrase: 'for the linear second-order servo φ runs from 90° to −90°'}, kind: claim, note: '±90° are the asymptotes; 1° at the ends of seven decades'}
  - {id: ch2_stability_printed_verdict_stable, target: hirai_text_ch2_stability, quantity: all physical roots of (2.55) with (2.53) as printed inside |Z| < 1 (all cases), value: true, source: {where: 'L927, §4', line: 927, quote: 数値計算によって (2.56) 式を検討した結果、さきに求めた自励振動ならびに強制振動は安定であることがわかる, paraphrase: 'the numerical study of (2.56) shows the self-oscillation and the forced oscillations to be stable'}, kind: claim, note: 'the document''s method taken as printed: (2.51)-(2.55) with (2.53) as printed, roots instead of the mis-printed (2.56) (correction c22_jury_third_condition). Underdetermined: (2.53) contradicts (2.28) by a factor 2 (correction c20_c21_stability_constants); with (2.28) and the consistent factor every self-oscillation case has |Z| > 1 (ch2_stability_harmonic_mean_flags_self_unstable). Operating points: assumption a7_stability_cases'}
  - {id: ch2_stability_exact_forced_stable, target: hirai_text_ch2_stability, quantity: 'forced oscillations: max |Z| < 1 with the exact switching linearisation (method comparison)', value: true, source: {where: 'L927 「さきに求めた自励振動ならびに強制振動は安定である」 (forced part of the verdict), evaluated with the exact linearisation instead of the paper''s (2.28); independent precomputation: the forced oscillations are asymptotically stable in every case tested, under every version of the friction gain'}, kind: derived}
  - id: ch2_stability_exact_self_neutral_root
    target: hirai_text_ch2_stability
    quantity: 'exact linearisation, self-oscillation F/M = 0.2: the neutral root'
    value: -1.0
    tolerance: {abs: 1.0e-09}
    tolerance_reason: the accuracy to which the independent precomputation found the neutral root (1e-9)
    source:
      where: 'independent precomputation: every autonomous self-oscillation has the neutral time-shift root Z = −1 (exact linearisation, to 1e-9)'
    kind: derived
  - {id: ch2_stability_exact_self_other_inside, target: hirai_text_ch2_stability, quantity: 'exact linearisation: the non-neutral root of every self-oscillation case inside |Z| < 1 (orbitally stable)', value: true, source: {where: 'independent precomputation: apart from the neutral root Z = −1 the roots of an autonomous self-oscillation lie inside the unit circle (orbital stability)'}, kind: derived}
  - {id: ch2_stability_harmonic_mean_flags_self_unstable, target: hirai_text_ch2_stability, quantity: 'with the harmonic-mean rule of (2.28) and the consistent factor, every self-oscillation case has |Z| > 1', value: true, source: {where: 'independent precomputation: the harmonic-mean rule (2.28) with the consistent factor flags the self-oscillation as unstable (|Z| > 1)'}, kind: derived}
  - {id: ch2_stability_floquet_matches_exact, target: hirai_text_ch2_stability, quantity: 'max |(|Z|) simulated − (|Z|) exact| for the forced case A=10, ω=20, F/M=0.1, h=0', value: 1.0e-05, compare: le, tolerance_reason: 'central finite differences of the simulated half-period map (step 1e-6 relative): truncation O(step²), rounding ~1e-10/1e-6', source: {where: 'independent precomputation: Forced cases agree to 1e-5 (0.551886 and 0.308186)'}, kind: derived}
  - id: ch2_stability_forced1_largest_root
    target: hirai_text_ch2_stability
    quantity: largest exact root, forced A=10, ω=20, F/M=0.1, h=0
    value: 0.551886
    tolerance: {abs: 5.0e-07}
    tolerance_reason: half a unit of the 6th decimal
    source:
      where: 'independent precomputation: roots of the exact linearisation (equal to the numerical Floquet multipliers)'
    kind: derived
  - id: ch2_stability_jury_printed_wrong
    target: hirai_text_ch2_stability
    quantity: printed third condition of (2.56) on the exact cubic of that case
    value: -0.91798
    tolerance: {abs: 5.0e-06}
    tolerance_reason: half a unit of the 5th decimal of the independent precomputation
    source:
      where: 'independent precomputation: printed third condition −0.91798 (so the printed form is wrong); correction c22_jury_third_condition'
    kind: derived
  - id: ch2_stability_jury_corrected
    target: hirai_text_ch2_stability
    quantity: corrected third condition (correction c22_jury_third_condition) on the same cubic
    value: 1.02721
    tolerance: {abs: 5.0e-06}
    tolerance_reason: half a unit of the 5th decimal of the independent precomputation
    source:
      where: 'independent precomputation: corrected third condition 1.02721>0'
    kind: derived
  - id: ch2_fig2_13_j2_a02_w2
    target: hirai_fig2_13
    quantity: φ2 [rad] on the J₂ locus
    at: {F_over_M: 0.2, omega0: 2}
    value: 0.1582
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 2.13 (F/M=0.2, ω0=2; T1=0.1, KM=50 printed L999 「T_I = 0.1, KM = 50」, n=1 L1001 「計算を簡単にするため n=1」)'
    kind: derived
  - id: ch2_fig2_13_j2_a02_w10
    target: hirai_fig2_13
    quantity: φ2 [rad] on the J₂ locus
    at: {F_over_M: 0.2, omega0: 10}
    value: 0.6435
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 2.13 (F/M=0.2, ω0=10; T1=0.1, KM=50 printed L999 「T_I = 0.1, KM = 50」, n=1 L1001 「計算を簡単にするため n=1」)'
    kind: derived
  - id: ch2_fig2_13_j1_a02_w75
    target: hirai_fig2_13
    quantity: φ2 [rad] on the J₁ locus
    at: {F_over_M: 0.2, omega0: 7.5}
    value: 0.6032
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 2.13 (F/M=0.2, ω0=7.5; T1=0.1, KM=50 printed L999 「T_I = 0.1, KM = 50」, n=1 L1001 「計算を簡単にするため n=1」)'
    kind: derived
  - id: ch2_fig2_13_j1_a05_w6
    target: hirai_fig2_13
    quantity: φ2 [rad] on the J₁ locus
    at: {F_over_M: 0.5, omega0: 6}
    value: 0.3669
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 2.13 (F/M=0.5, ω0=6; T1=0.1, KM=50 printed L999 「T_I = 0.1, KM = 50」, n=1 L1001 「計算を簡単にするため n=1」)'
    kind: derived
  - {id: ch2_fig2_13_j1_a02_none_below_6, target: hirai_fig2_13, quantity: no J₁ locus point at ω0 = 6 for F/M = 0.2, at: {F_over_M: 0.2, omega0: 6.0}, value: true, source: {where: 'independent precomputation: J₁ at F/M=0.2 … (no real solution for ω₀ ≤ 6)'}, kind: derived}
  - {id: ch2_fig2_13_loci_satisfy_2_69, target: hirai_fig2_13, quantity: residual of Im J1 = −h/2 and Im J2 = 0 of the generic (2.69) on the explicit loci, at: {F_over_M: 0.2, omega0_J1: 7.5, omega0_J2: 4.0}, value: 1.0e-09, compare: le, tolerance_reason: 'exact identities, rounding only', source: {where: '(2.61), (2.62), (2.69); independent evaluation of the complex first-harmonic J functions'}, kind: derived}
  - id: ch2_fig2_14_graphical_omega0_a0
    target: hirai_fig2_14
    quantity: graphical (n = 1) ω0 at F/M = 0
    at: {F_over_M: 0.0}
    value: 7.8658
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 2.14: graphical ω₀(F/M = 0) = 7.8658'
    kind: derived
  - id: ch2_fig2_14_graphical_omega0_a04
    target: hirai_fig2_14
    quantity: graphical ω0 at F/M = 0.4
    at: {F_over_M: 0.4}
    value: 6.4294
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 2.14'
    kind: derived
  - id: ch2_fig2_14_graphical_phi2_a0
    target: hirai_fig2_14
    quantity: graphical φ2 [rad] at F/M = 0
    at: {F_over_M: 0.0}
    value: 0.6665
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 2.14'
    kind: derived
  - id: ch2_fig2_14_graphical_phi2_a08
    target: hirai_fig2_14
    quantity: graphical φ2 [rad] at F/M = 0.8
    at: {F_over_M: 0.8}
    value: 0.0502
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 2.14'
    kind: derived
  - {id: ch2_fig2_14_graphical_underestimates_omega0, target: hirai_fig2_14, quantity: graphical ω0 < exact ω0 for every F/M of the grid, value: true, source: {where: 'independent precomputation: The graphical method underestimates ω₀ by 2–15 % (the paper only compares the curves, L1012 「点線が図式的に求めたものであり」)'}, kind: derived}
  - {id: ch2_fig2_14_graphical_overestimates_phi2, target: hirai_fig2_14, quantity: graphical φ2 > exact φ2 for every F/M of the grid, value: true, source: {where: 'independent precomputation: … and overestimates φ₂'}, kind: derived}
  # ================================================================ appendix 1
  - {id: app_table1_row1_formula, target: hirai_table_appendix, quantity: 'max |z_table − z_exact| over 201 points of 0 ≤ τ ≤ T, G = 1/(1+T1 s)', at: {omega0: 1.7, zeta: 0.3, T: 1.3, T1: 0.4}, value: 1.0e-10, compare: le, tolerance_reason: 'both exact: the printed closed form against the exact antiperiodic solution of the state-space model (matrix exponential); rounding ~1e-14, bound 1e-10', source: {where: '付第1表 (L2634–L2642), row G = 1/(1+T1 s)', line: 2637, quote: '1/1+T_1 s 1 - (1 + tanh T/2T_1) exp(-τ/T_1)'}, kind: table}
  - {id: app_table1_row2_formula, target: hirai_table_appendix, quantity: 'max |z_table − z_exact| over 201 points of 0 ≤ τ ≤ T, G = 1/s', at: {omega0: 1.7, zeta: 0.3, T: 1.3, T1: 0.4}, value: 1.0e-10, compare: le, tolerance_reason: 'both exact: the printed closed form against the exact antiperiodic solution of the state-space model (matrix exponential); rounding ~1e-14, bound 1e-10', source: {where: '付第1表 (L2634–L2642), row G = 1/s', line: 2638, quote: '1/s τ - T/2'}, kind: table}
  - {id: app_table1_row3_formula, target: hirai_table_appendix, quantity: 'max |z_table − z_exact| over 201 points of 0 ≤ τ ≤ T, G = 1/s²', at: {omega0: 1.7, zeta: 0.3, T: 1.3, T1: 0.4}, value: 1.0e-10, compare: le, tolerance_reason: 'both exact: the printed closed form against the exact antiperiodic solution of the state-space model (matrix exponential); rounding ~1e-14, bound 1e-10', source: {where: '付第1表 (L2634–L2642), row G = 1/s²', line: 2639, quote: '1/s^2 τ^2/2 - τ/2 T'}, kind: table}
  - {id: app_table1_row4_formula, target: hirai_table_appendix, quantity: 'max |z_table − z_exact| over 201 points of 0 ≤ τ ≤ T, G = 1/(s(1+T1 s))', at: {omega0: 1.7, zeta: 0.3, T: 1.3, T1: 0.4}, value: 1.0e-10, compare: le, tolerance_reason: 'both exact: the printed closed form against the exact antiperiodic solution of the state-space model (matrix exponential); rounding ~1e-14, bound 1e-10', source: {where: '付第1表 (L2634–L2642), row G = 1/(s(1+T1 s))', line: 2640, quote: '1/s(1+T_1 s) τ - T/2 - T_1 … 1 - (1 + tanh T/2T_1) exp(-τ/T_1)'}, kind: table}
  - {id: app_table1_row5_formula, target: hirai_table_appendix, quantity: 'max |z_table − z_exact| over 201 points of 0 ≤ τ ≤ T, G = s/(s²+2ζω0 s+ω0²)', at: {omega0: 1.7, zeta: 0.3, T: 1.3, T1: 0.4}, value: 1.0e-10, compare: le, tolerance_reason: 'both exact: the printed closed form against the exact antiperiodic solution of the state-space model (matrix exponential); rounding ~1e-14, bound 1e-10', source: {where: '付第1表 (L2634–L2642), row G = s/(s²+2ζω0 s+ω0²)', line: 2641, quote: 's/s^2 + 2ζω_0 s + ω_0^2 2/β sinβτ - sinβ(T-τ)exp(-αT)/1 + 2exp(-αT)cosβT + exp(-2αT) exp(-ατ)'}, kind: table}
  - {id: app_table1_row6_formula, target: hirai_table_appendix, quantity: 'max |z_table − z_exact| over 201 points of 0 ≤ τ ≤ T, G = 1/(s²+2ζω0 s+ω0²)', at: {omega0: 1.7, zeta: 0.3, T: 1.3, T1: 0.4}, value: 1.0e-10, compare: le, tolerance_reason: 'both exact: the printed closed form against the exact antiperiodic solution of the state-space model (matrix exponential); rounding ~1e-14, bound 1e-10', source: {where: '付第1表 (L2634–L2642), row G = 1/(s²+2ζω0 s+ω0²)', line: 2642, quote: '1/ω_0^2 [ 1 - 2/β exp(-ατ)/1 + 2exp(-αT)cosβT + exp(-2αT) … α + exp(-αT)αcosβT … + exp(-αT)βsinβT … sinβτ … β + exp(-αT)βcosβT … - exp(-αT)αsinβT … cosβτ', paraphrase: 'the table''s 1/ω0² [1 − (2/β) e^{−ατ}/(1+2e^{−αT}cos βT+e^{−2αT}) {(α + e^{−αT}α cos βT + e^{−αT}β sin βT) sin βτ + (β + e^{−αT}β cos βT − e^{−αT}α sin βT) cos βτ}]'}, kind: table}
  - {id: app_text_iv_printed_error, target: hirai_table_appendix, quantity: 'max |z − z_exact| of the running-text result (iv) as printed (without the factor exp(−ατ)), G = s/(s²+2ζω0 s+ω0²)', value: 0.01, compare: ge, tolerance_reason: 'records that the printed form is wrong: an error of 0.01 is far above rounding (1e-14) of the correct form', source: {where: 'App. 1 (iv), L2618 「z(τ) = 2/β」; correction c27_appendix_T1: the table row L2641 「exp(-ατ)」 has the factor'}, kind: derived}
  - id: app_table1_row1_tau0
    target: hirai_table_appendix
    quantity: row 1/(1+T1 s), z(0)
    value: -0.925346
    tolerance: {abs: 5.0e-07}
    tolerance_reason: half a unit of the 6th decimal
    source:
      where: 'independent precomputation: row 1 gives −0.925346 (test point ω0=1.7, ζ=0.3, T=1.3, T1=0.4)'
    kind: derived
  - id: app_table1_row5_tau0
    target: hirai_table_appendix
    quantity: row s/(s²+2ζω0 s+ω0²), z(0)
    value: -0.7397826
    tolerance: {abs: 5.0e-08}
    tolerance_reason: half a unit of the 7th decimal
    source:
      where: 'independent precomputation, appendix table 1'
    kind: derived
  - id: app_table1_row6_tau0
    target: hirai_table_appendix
    quantity: row 1/(s²+2ζω0 s+ω0²), z(0)
    value: -0.2138323
    tolerance: {abs: 5.0e-08}
    tolerance_reason: half a unit of the 7th decimal
    source:
      where: 'independent precomputation, appendix table 1'
    kind: derived
  - {id: app_table1_antiperiodic, target: hirai_table_appendix, quantity: max |z(T) + z(0)| over the rows (antiperiodicity), value: 1.0e-12, compare: le, tolerance_reason: 'exact identity, rounding only', source: {where: 'independent precomputation: antiperiodicity z(T)=−z(0)'}, kind: derived}
  # ================================================================ chapter 3
  # ---- chapter 3 (ids ch3_)
  - id: ch3_fig3_2_l_w04
    target: hirai_fig3_2
    quantity: L on the DF curve at ω = 0.4
    at: {omega: 0.4}
    value: 3.525
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.2: from L = arccos(ω²)/ω, (3.8) corrected'
    kind: derived
  - id: ch3_fig3_2_l_w07
    target: hirai_fig3_2
    quantity: L on the DF curve at ω = 0.7
    at: {omega: 0.7}
    value: 1.512
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.2: from L = arccos(ω²)/ω, (3.8) corrected'
    kind: derived
  - id: ch3_fig3_2_l_w09
    target: hirai_fig3_2
    quantity: L on the DF curve at ω = 0.9
    at: {omega: 0.9}
    value: 0.696
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.2: from L = arccos(ω²)/ω, (3.8) corrected'
    kind: derived
  - id: ch3_fig3_2_l1_omega
    target: hirai_fig3_2
    quantity: ω at L = 1 (interpolated on the 1500-point grid)
    at: {L: 1.0}
    value: 0.8241
    tolerance:
      abs: 0.0005
    tolerance_reason: '4th decimal of the independent precomputation plus linear interpolation on the ω grid (step 6.5e-4, error < 1e-4)'
    source:
      where: 'independent precomputation, Fig 3.2: 0.8241 → 1.000'
    kind: derived
  - id: ch3_fig3_3_z02_w03
    target: hirai_fig3_3
    quantity: F/(Ka) at ζ = 0.2, ω = 0.3
    at: {zeta: 0.2, omega: 0.3}
    value: 2.293
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.3, (3.9) corrected'
    kind: derived
  - id: ch3_fig3_3_z02_w05
    target: hirai_fig3_3
    quantity: F/(Ka) at ζ = 0.2, ω = 0.5
    at: {zeta: 0.2, omega: 0.5}
    value: 1.207
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.3, (3.9) corrected'
    kind: derived
  - id: ch3_fig3_3_z02_w07
    target: hirai_fig3_3
    quantity: F/(Ka) at ζ = 0.2, ω = 0.7
    at: {zeta: 0.2, omega: 0.7}
    value: 0.664
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.3, (3.9) corrected'
    kind: derived
  - id: ch3_fig3_3_z02_w08
    target: hirai_fig3_3
    quantity: F/(Ka) at ζ = 0.2, ω = 0.8
    at: {zeta: 0.2, omega: 0.8}
    value: 0.44
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.3, (3.9) corrected'
    kind: derived
  - id: ch3_fig3_3_z04_w03
    target: hirai_fig3_3
    quantity: F/(Ka) at ζ = 0.4, ω = 0.3
    at: {zeta: 0.4, omega: 0.3}
    value: 1.979
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.3, (3.9) corrected'
    kind: derived
  - id: ch3_fig3_3_z04_w05
    target: hirai_fig3_3
    quantity: F/(Ka) at ζ = 0.4, ω = 0.5
    at: {zeta: 0.4, omega: 0.5}
    value: 0.893
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.3, (3.9) corrected'
    kind: derived
  - id: ch3_fig3_3_z04_w07
    target: hirai_fig3_3
    quantity: F/(Ka) at ζ = 0.4, ω = 0.7
    at: {zeta: 0.4, omega: 0.7}
    value: 0.35
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.3, (3.9) corrected'
    kind: derived
  - id: ch3_fig3_3_z04_w08
    target: hirai_fig3_3
    quantity: F/(Ka) at ζ = 0.4, ω = 0.8
    at: {zeta: 0.4, omega: 0.8}
    value: 0.126
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.3, (3.9) corrected'
    kind: derived
  - id: ch3_fig3_3_omega_c_z04
    target: hirai_fig3_3
    quantity: zero crossing ω_c of F/(Ka) at ζ = 0.4
    at: {zeta: 0.4}
    value: 0.8544
    tolerance:
      abs: 5.0e-05
    tolerance_reason: 'half a unit in decimal place 4, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.3: ω_c(0.4) = 0.8544'
    kind: derived
  - id: ch3_fig3_4_lc_z04_printed
    target: hirai_fig3_4
    quantity: dead time L above which the friction-free ζ = 0.4 system is unstable
    at: {zeta: 0.4}
    value: 0.75
    tolerance:
      abs: 0.005
    tolerance_reason: printed to two decimals (0.75 ± 0.005)
    source:
      where: §3.2.2, L1104
      line: 1104
      quote: ζ = 0.4 の系においてクーロン摩擦のないときは、L > 0.75 で不安定
    kind: text
    expect: discrepancy
    explanation: 'A graphical value (the author solved (3.8) graphically, L1083 「図式的にとくことができる」): deviation −0.131 (−15 %) from the exact limit, beyond ±0.005. The exact stability limit of x'''' + 0.8x'' + x(τ−L) = 0 is L_c = arccos(ω_c²)/ω_c = 0.8808 (ω_c = 0.8544), confirmed by the DDE simulation (L = 0.8 decays, L = 0.95 grows, tests) and by the characteristic-root crossing; the OCR-literal √(1−ω²) formulas give 1.021. 0.75 equals the critical phase ω_c L_c = 0.7525 rad, or L_c for ζ ≈ 0.35: probably a reading error of the graphical solution. No correction of the model makes 0.75 reproduce.'
  - id: ch3_fig3_4_lc_z04
    target: hirai_fig3_4
    quantity: exact L_c(ζ = 0.4)
    at: {zeta: 0.4}
    value: 0.8808
    tolerance:
      abs: 5.0e-05
    tolerance_reason: 'half a unit in decimal place 4, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.4: the exact value of the printed L > 0.75 for ζ = 0.4 (L1104 「L > 0.75 で不安定となった」) is 0.8808'
    kind: derived
  - id: ch3_fig3_4_lc_z04_ocr_formula
    target: hirai_fig3_4
    quantity: L_c(0.4) from the OCR-literal (3.8)/(3.9) (√(1−ω²))
    at: {zeta: 0.4}
    value: 1.021
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.4: the OCR-literal formula gives 1.021 for the printed L > 0.75 (L1104 「L > 0.75 で不安定となった」)'
    kind: derived
  - id: ch3_fig3_4_lc_z02
    target: hirai_fig3_4
    quantity: L_c(ζ = 0.2)
    at: {zeta: 0.2}
    value: 0.4106
    tolerance:
      abs: 5.0e-05
    tolerance_reason: 'half a unit in decimal place 4, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.4: L_c table'
    kind: derived
  - id: ch3_fig3_4_lc_z10
    target: hirai_fig3_4
    quantity: L_c(ζ = 1.0)
    at: {zeta: 1.0}
    value: 2.7425
    tolerance:
      abs: 5.0e-05
    tolerance_reason: 'half a unit in decimal place 4, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.4: L_c table'
    kind: derived
  - id: ch3_fig3_4_phase_at_lc_z04
    target: hirai_fig3_4
    quantity: critical phase ω_c L_c at ζ = 0.4 [rad] (the likely origin of the printed 0.75)
    at: {zeta: 0.4}
    value: 0.7527
    tolerance:
      abs: 0.0005
    tolerance_reason: '4th decimal of the independent precomputation (0.7527 vs exact 0.75254: it rounds arccos of a rounded argument)'
    source:
      where: 'independent precomputation, Fig 3.4: ωL = arccos(0.72995) = 0.7527 rad'
    kind: derived
  - id: ch3_fig3_4_right_unstable
    target: hirai_fig3_4
    quantity: 'F = 0, ζ = 0.4: the step response (3.3) decays at L = 0.9 L_c and grows at L = 1.1 L_c (stick-slip DDE simulation; grows = max |ε| over the last third of the run above that over the first third)'
    at: {zeta: 0.4, eps0: 2.0, L_over_Lc: [0.9, 1.1], tau_end: 150.0}
    value: true
    compare: eq
    source:
      where: §3.2.1 L1102 (Fig 3.4)
      line: 1102
      quote: この曲線より右側すなわち、むだ時間 L の増加する領域では系は不安定であり、右側の領域では安定となる
      reading: the second 右側 (right) is an OCR/typesetting slip for 左側 (left)
      paraphrase: right of the curve (larger L) the system is unstable, left of it stable; tested at the F = 0 intercept L_c(0.4) = 0.881 at ±10 %
    kind: claim
  - id: ch3_s0_criterion_negative
    target: hirai_text_ch3_s0
    quantity: the corrected criterion (3.11) is negative along every curve (DF limit cycle unstable)
    value: true
    compare: eq
    source:
      where: '§3.2.2 (3.11), L1122–L1130 (limit-cycle stability criterion): the sign of the printed closed form −(2ω + L sin ωL)(4/π)(F/K)ω/a², negative by its arithmetic'
    kind: derived
  - id: ch3_s0_sim_unstable
    target: hirai_text_ch3_s0
    quantity: 'on the DF curve (ζ = 0.4, L = 1.0, F/K of the DF amplitude ε0 = 2) a step of 1.1 ε0 grows (|ε| > 10 ε) and a step of 0.9 ε0 comes to rest (stick-slip DDE simulation, τ ≤ 300)'
    at: {zeta: 0.4, L: 1.0, eps0: 2.0, eps0_factor: [0.9, 1.1], tau_end: 300.0}
    value: true
    compare: eq
    source:
      where: §3.2.2 L1130–L1132
      line: 1130
      quote: であるから、(3.11) 式の右辺は負となり、自励振動は不安定であることがわかる。すなわちこの場合、安定な自励振動は存在せず
      more:
        - line: 1132
          quote: P 点は下方に移動し不安定領域に入る。そこで振幅はますます増加し遂に発散してしまう
      paraphrase: the DF self-oscillation is unstable; a larger amplitude grows, a smaller one decays
    kind: claim
  - id: ch3_fig3_5_df_z04_l1
    target: hirai_fig3_5
    quantity: DF stability limit F/K at ζ = 0.4, L = 1.0, ε0 = 2
    at: {zeta: 0.4, L: 1.0, eps0: 2.0}
    value: 0.1173
    tolerance:
      abs: 0.0006
    tolerance_reason: 4th decimal of the independent precomputation plus interpolation of the parametric curve in L (grid error < 1e-4)
    source:
      where: 'independent precomputation, Fig 3.5'
    kind: derived
  - id: ch3_fig3_5_df_z04_l15
    target: hirai_fig3_5
    quantity: DF stability limit F/K at ζ = 0.4, L = 1.5, ε0 = 2
    at: {zeta: 0.4, L: 1.5, eps0: 2.0}
    value: 0.4827
    tolerance:
      abs: 0.0006
    tolerance_reason: 4th decimal of the independent precomputation plus interpolation of the parametric curve in L (grid error < 1e-4)
    source:
      where: 'independent precomputation, Fig 3.5'
    kind: derived
  - id: ch3_fig3_5_df_z04_l2
    target: hirai_fig3_5
    quantity: DF stability limit F/K at ζ = 0.4, L = 2.0, ε0 = 2
    at: {zeta: 0.4, L: 2.0, eps0: 2.0}
    value: 0.71
    tolerance:
      abs: 0.0006
    tolerance_reason: 4th decimal of the independent precomputation plus interpolation of the parametric curve in L (grid error < 1e-4)
    source:
      where: 'independent precomputation, Fig 3.5'
    kind: derived
  - id: ch3_fig3_5_df_z02_l1
    target: hirai_fig3_5
    quantity: DF stability limit F/K at ζ = 0.2, L = 1.0, ε0 = 2
    at: {zeta: 0.2, L: 1.0, eps0: 2.0}
    value: 0.6351
    tolerance:
      abs: 0.0006
    tolerance_reason: 4th decimal of the independent precomputation plus interpolation of the parametric curve in L (grid error < 1e-4)
    source:
      where: 'independent precomputation, Fig 3.5'
    kind: derived
  - id: ch3_fig3_5_sim_z04_l1
    target: hirai_fig3_5
    quantity: '|simulated threshold − DF| / DF at ζ = 0.4, L = 1.0, ε0 = 2 (the ○ points)'
    at: {zeta: 0.4, L: 1.0, eps0: 2.0}
    value: 0.1
    compare: le
    source:
      where: 'L1149: the analog-computer points (○) with the DF curves; here the stick-slip DDE simulation replaces the analog computer'
      line: 1149
      quote: よく一致
    kind: claim
    tolerance_reason: 'よく一致 (agree well) read as ≤ 10 %: one bound for every ○ point of Figs 3.5 and 3.6, the usual accuracy credited to a describing-function prediction (the earlier 0.15 at L = 2 was set knowing the 11 % of the independent precomputation and is withdrawn); the simulated threshold resolves 0.3 %, so the deviation is that of the DF'
  - id: ch3_fig3_5_sim_z04_l15
    target: hirai_fig3_5
    quantity: '|simulated threshold − DF| / DF at ζ = 0.4, L = 1.5, ε0 = 2 (the ○ points)'
    at: {zeta: 0.4, L: 1.5, eps0: 2.0}
    value: 0.1
    compare: le
    source:
      where: 'L1149: the analog-computer points (○) with the DF curves; here the stick-slip DDE simulation replaces the analog computer'
      line: 1149
      quote: よく一致
    kind: claim
    tolerance_reason: 'よく一致 (agree well) read as ≤ 10 %: one bound for every ○ point of Figs 3.5 and 3.6, the usual accuracy credited to a describing-function prediction (the earlier 0.15 at L = 2 was set knowing the 11 % of the independent precomputation and is withdrawn); the simulated threshold resolves 0.3 %, so the deviation is that of the DF'
  - id: ch3_fig3_5_sim_z04_l2
    target: hirai_fig3_5
    quantity: '|simulated threshold − DF| / DF at ζ = 0.4, L = 2.0, ε0 = 2 (the ○ points)'
    at: {zeta: 0.4, L: 2.0, eps0: 2.0}
    value: 0.1
    compare: le
    source:
      where: 'L1149: the analog-computer points (○) with the DF curves; here the stick-slip DDE simulation replaces the analog computer'
      line: 1149
      quote: よく一致
    kind: claim
    expect: discrepancy
    explanation: 'the exact (simulated) stability limit F/K = 0.785 lies 10.6 % above the DF curve 0.710 at L = 2 (4.0 % at L = 1, 6.3 % at L = 1.5): the DF error grows with the dead time (the cycle is less sinusoidal), beyond the 10 % read for よく一致. The analog ○ positions are lost, so whether the author had a point this far out is unknown (assumption ch3_a_sim_points)'
    tolerance_reason: 'よく一致 (agree well) read as ≤ 10 %: one bound for every ○ point of Figs 3.5 and 3.6, the usual accuracy credited to a describing-function prediction (the earlier 0.15 at L = 2 was set knowing the 11 % of the independent precomputation and is withdrawn); the simulated threshold resolves 0.3 %, so the deviation is that of the DF'
  - id: ch3_fig3_5_sim_z02_l1
    target: hirai_fig3_5
    quantity: '|simulated threshold − DF| / DF at ζ = 0.2, L = 1.0, ε0 = 2 (the ○ points)'
    at: {zeta: 0.2, L: 1.0, eps0: 2.0}
    value: 0.1
    compare: le
    source:
      where: 'L1149: the analog-computer points (○) with the DF curves; here the stick-slip DDE simulation replaces the analog computer'
      line: 1149
      quote: よく一致
    kind: claim
    tolerance_reason: 'よく一致 (agree well) read as ≤ 10 %: one bound for every ○ point of Figs 3.5 and 3.6, the usual accuracy credited to a describing-function prediction (the earlier 0.15 at L = 2 was set knowing the 11 % of the independent precomputation and is withdrawn); the simulated threshold resolves 0.3 %, so the deviation is that of the DF'
  - id: ch3_fig3_5_stable_region_grows
    target: hirai_fig3_5
    quantity: 'the simulated stability limit F/K (ζ = 0.4, ε0 = 2) rises with L at L = 1, 1.5, 2: more friction keeps a longer dead time stable'
    value: true
    compare: eq
    source:
      where: §3.2.2 L1151 (Figs 3.5, 3.6)
      line: 1151
      quote: 第3・5図および第3・6図から摩擦が大きくなるにしたがつて安定領域が増してゆくことがわかる
      more:
        - line: 1104
          quote: いま系への入力の大きさを一定とすると、第3.4図よりクーロン摩擦の大きさ F の大きいほど系の安定領域がふえることがわかる
    kind: claim
  - id: ch3_fig3_6_df_e1_l1
    target: hirai_fig3_6
    quantity: DF stability limit F/K at ζ = 0.4, ε0 = 1, L = 1.0
    at: {zeta: 0.4, eps0: 1.0, L: 1.0}
    value: 0.0586
    tolerance:
      abs: 0.0006
    tolerance_reason: 4th decimal of the independent precomputation plus curve interpolation in L
    source:
      where: 'independent precomputation, Fig 3.6'
    kind: derived
  - id: ch3_fig3_6_df_e1_l15
    target: hirai_fig3_6
    quantity: DF stability limit F/K at ζ = 0.4, ε0 = 1, L = 1.5
    at: {zeta: 0.4, eps0: 1.0, L: 1.5}
    value: 0.2413
    tolerance:
      abs: 0.0006
    tolerance_reason: 4th decimal of the independent precomputation plus curve interpolation in L
    source:
      where: 'independent precomputation, Fig 3.6'
    kind: derived
  - id: ch3_fig3_6_df_e1_l2
    target: hirai_fig3_6
    quantity: DF stability limit F/K at ζ = 0.4, ε0 = 1, L = 2.0
    at: {zeta: 0.4, eps0: 1.0, L: 2.0}
    value: 0.355
    tolerance:
      abs: 0.0006
    tolerance_reason: 4th decimal of the independent precomputation plus curve interpolation in L
    source:
      where: 'independent precomputation, Fig 3.6'
    kind: derived
  - id: ch3_fig3_6_df_e1_l3
    target: hirai_fig3_6
    quantity: DF stability limit F/K at ζ = 0.4, ε0 = 1, L = 3.0
    at: {zeta: 0.4, eps0: 1.0, L: 3.0}
    value: 0.483
    tolerance:
      abs: 0.0006
    tolerance_reason: 4th decimal of the independent precomputation plus curve interpolation in L
    source:
      where: 'independent precomputation, Fig 3.6'
    kind: derived
  - id: ch3_fig3_6_sim_e1_l1
    target: hirai_fig3_6
    quantity: '|simulated threshold − DF| / DF at ζ = 0.4, ε0 = 1, L = 1'
    value: 0.1
    compare: le
    source:
      where: L1149 (analog ○ vs curves)
      line: 1149
      quote: よく一致
    kind: claim
    tolerance_reason: 'as ch3_fig3_5_sim_*: よく一致 read as ≤ 10 %, one bound for every ○ point'
  - id: ch3_fig3_6_sim_scaling
    target: hirai_fig3_6
    quantity: '|threshold(2ε0)/threshold(ε0) − 2| from the simulation (homogeneity of (3.3))'
    value: 0.05
    compare: le
    source:
      where: 'property test: the simulated thresholds scale linearly with ε0'
    kind: derived
    tolerance_reason: 'two threshold resolutions (grid 24², step 1.5ε0/529 ≈ 0.3 % of 1) relative to thresholds of 0.06-0.12: ≤ 5 %'
  - id: ch3_fig3_10_l04_x1
    target: hirai_fig3_10
    quantity: first extremum of x (exact DDE), L = 0.4
    at: {L: 0.4}
    value: -1.065
    tolerance:
      abs: 0.002
    tolerance_reason: half a unit of the 3rd decimal plus the O(dt²) trapezoidal error at dt = 5e-4 (observed change 1e-4 between dt = 1e-3 and 1e-4)
    source:
      where: 'independent precomputation, Fig 3.10 (dt = 1e-4)'
    kind: derived
  - id: ch3_fig3_10_l04_tau1
    target: hirai_fig3_10
    quantity: time of the first extremum, L = 0.4
    at: {L: 0.4}
    value: 3.325
    tolerance:
      abs: 0.003
    tolerance_reason: independent precomputation to 3 decimals; extremum located by linear interpolation of the velocity between recorded points (error ≪ 1e-3)
    source:
      where: 'independent precomputation, Fig 3.10'
    kind: derived
  - id: ch3_fig3_10_l04_x2
    target: hirai_fig3_10
    quantity: second extremum of x, L = 0.4
    at: {L: 0.4}
    value: 0.566
    tolerance:
      abs: 0.002
    tolerance_reason: as x1
    source:
      where: 'independent precomputation, Fig 3.10'
    kind: derived
  - id: ch3_fig3_10_l04_delta_x1
    target: hirai_fig3_10
    quantity: relative difference δ method (Δτ = 0.2) vs exact DDE at the first extremum, L = 0.4
    at: {L: 0.4}
    value: 0.03
    compare: le
    source:
      where: 'the δ-method emulation (midpoint rule, steps cut at ε'' = 0; the paper does not say how a sign change inside a step is handled) is expected to differ from the exact DDE solution by a few percent'
    kind: derived
    tolerance_reason: '''a few percent'' read as ≤ 3 %, fixed before running (the independent precomputation''s emulation: 0.6 % and 0.3 %)'
  - id: ch3_fig3_10_l04_grows
    target: hirai_fig3_10
    quantity: the oscillation grows (third extremum larger than the first), L = 0.4
    at: {L: 0.4}
    value: false
    compare: eq
    source:
      where: 'L1188: (ζ = 0.4)'
      line: 1188
      quote: L = 0.4 のときは安定、L = 1.0 のときは不安定
    kind: claim
  - id: ch3_fig3_10_l1_x1
    target: hirai_fig3_10
    quantity: first extremum of x (exact DDE), L = 1.0
    at: {L: 1.0}
    value: -2.286
    tolerance:
      abs: 0.002
    tolerance_reason: half a unit of the 3rd decimal plus the O(dt²) trapezoidal error at dt = 5e-4 (observed change 1e-4 between dt = 1e-3 and 1e-4)
    source:
      where: 'independent precomputation, Fig 3.10 (dt = 1e-4)'
    kind: derived
  - id: ch3_fig3_10_l1_tau1
    target: hirai_fig3_10
    quantity: time of the first extremum, L = 1.0
    at: {L: 1.0}
    value: 3.697
    tolerance:
      abs: 0.003
    tolerance_reason: independent precomputation to 3 decimals; extremum located by linear interpolation of the velocity between recorded points (error ≪ 1e-3)
    source:
      where: 'independent precomputation, Fig 3.10'
    kind: derived
  - id: ch3_fig3_10_l1_x2
    target: hirai_fig3_10
    quantity: second extremum of x, L = 1.0
    at: {L: 1.0}
    value: 2.575
    tolerance:
      abs: 0.002
    tolerance_reason: as x1
    source:
      where: 'independent precomputation, Fig 3.10'
    kind: derived
  - id: ch3_fig3_10_l1_delta_x1
    target: hirai_fig3_10
    quantity: relative difference δ method (Δτ = 0.2) vs exact DDE at the first extremum, L = 1.0
    at: {L: 1.0}
    value: 0.03
    compare: le
    source:
      where: 'the δ-method emulation (midpoint rule, steps cut at ε'' = 0; the paper does not say how a sign change inside a step is handled) is expected to differ from the exact DDE solution by a few percent'
    kind: derived
    tolerance_reason: '''a few percent'' read as ≤ 3 %, fixed before running (the independent precomputation''s emulation: 0.6 % and 0.3 %)'
  - id: ch3_fig3_10_l1_grows
    target: hirai_fig3_10
    quantity: the oscillation grows (third extremum larger than the first), L = 1.0
    at: {L: 1.0}
    value: true
    compare: eq
    source:
      where: 'L1188: (ζ = 0.4)'
      line: 1188
      quote: L = 0.4 のときは安定、L = 1.0 のときは不安定
    kind: claim
  - id: ch3_fig3_12_l04_x1
    target: hirai_fig3_12
    quantity: first extremum of x (exact DDE), L = 0.4
    at: {L: 0.4}
    value: -1.065
    tolerance:
      abs: 0.002
    tolerance_reason: half a unit of the 3rd decimal plus the O(dt²) trapezoidal error at dt = 5e-4 (observed change 1e-4 between dt = 1e-3 and 1e-4)
    source:
      where: 'independent precomputation, Fig 3.10 (dt = 1e-4)'
    kind: derived
  - id: ch3_fig3_12_l04_tau1
    target: hirai_fig3_12
    quantity: time of the first extremum, L = 0.4
    at: {L: 0.4}
    value: 3.325
    tolerance:
      abs: 0.003
    tolerance_reason: independent precomputation to 3 decimals; extremum located by linear interpolation of the velocity between recorded points (error ≪ 1e-3)
    source:
      where: 'independent precomputation, Fig 3.10'
    kind: derived
  - id: ch3_fig3_12_l04_x2
    target: hirai_fig3_12
    quantity: second extremum of x, L = 0.4
    at: {L: 0.4}
    value: 0.566
    tolerance:
      abs: 0.002
    tolerance_reason: as x1
    source:
      where: 'independent precomputation, Fig 3.10'
    kind: derived
  - id: ch3_fig3_12_l04_delta_x1
    target: hirai_fig3_12
    quantity: relative difference δ method (Δτ = 0.2) vs exact DDE at the first extremum, L = 0.4
    at: {L: 0.4}
    value: 0.03
    compare: le
    source:
      where: 'the δ-method emulation (midpoint rule, steps cut at ε'' = 0; the paper does not say how a sign change inside a step is handled) is expected to differ from the exact DDE solution by a few percent'
    kind: derived
    tolerance_reason: '''a few percent'' read as ≤ 3 %, fixed before running (the independent precomputation''s emulation: 0.6 % and 0.3 %)'
  - id: ch3_fig3_12_l04_grows
    target: hirai_fig3_12
    quantity: the oscillation grows (third extremum larger than the first), L = 0.4
    at: {L: 0.4}
    value: false
    compare: eq
    source:
      where: 'L1188 「第3.10図はこのような方法で描いた (3.12) 式の位相面軌道である」, the same trajectories as Fig 3.10 against time (L1221-L1238 「時間を横軸にとつてかきなおしたもの」): duplicate of ch3_fig3_10_l04_grows, which carries the claim'
    kind: derived
  - id: ch3_fig3_12_l1_x1
    target: hirai_fig3_12
    quantity: first extremum of x (exact DDE), L = 1.0
    at: {L: 1.0}
    value: -2.286
    tolerance:
      abs: 0.002
    tolerance_reason: half a unit of the 3rd decimal plus the O(dt²) trapezoidal error at dt = 5e-4 (observed change 1e-4 between dt = 1e-3 and 1e-4)
    source:
      where: 'independent precomputation, Fig 3.10 (dt = 1e-4)'
    kind: derived
  - id: ch3_fig3_12_l1_tau1
    target: hirai_fig3_12
    quantity: time of the first extremum, L = 1.0
    at: {L: 1.0}
    value: 3.697
    tolerance:
      abs: 0.003
    tolerance_reason: independent precomputation to 3 decimals; extremum located by linear interpolation of the velocity between recorded points (error ≪ 1e-3)
    source:
      where: 'independent precomputation, Fig 3.10'
    kind: derived
  - id: ch3_fig3_12_l1_x2
    target: hirai_fig3_12
    quantity: second extremum of x, L = 1.0
    at: {L: 1.0}
    value: 2.575
    tolerance:
      abs: 0.002
    tolerance_reason: as x1
    source:
      where: 'independent precomputation, Fig 3.10'
    kind: derived
  - id: ch3_fig3_12_l1_delta_x1
    target: hirai_fig3_12
    quantity: relative difference δ method (Δτ = 0.2) vs exact DDE at the first extremum, L = 1.0
    at: {L: 1.0}
    value: 0.03
    compare: le
    source:
      where: 'the δ-method emulation (midpoint rule, steps cut at ε'' = 0; the paper does not say how a sign change inside a step is handled) is expected to differ from the exact DDE solution by a few percent'
    kind: derived
    tolerance_reason: '''a few percent'' read as ≤ 3 %, fixed before running (the independent precomputation''s emulation: 0.6 % and 0.3 %)'
  - id: ch3_fig3_12_l1_grows
    target: hirai_fig3_12
    quantity: the oscillation grows (third extremum larger than the first), L = 1.0
    at: {L: 1.0}
    value: true
    compare: eq
    source:
      where: 'L1188 「第3.10図はこのような方法で描いた (3.12) 式の位相面軌道である」, the same trajectories as Fig 3.10 against time (L1221-L1238 「時間を横軸にとつてかきなおしたもの」): duplicate of ch3_fig3_10_l1_grows, which carries the claim'
    kind: derived
  - id: ch3_fig3_12_delta_agrees
    target: hirai_fig3_12
    quantity: 'max |x_δ − x_exact| / x0 over the δ-method points (Δτ = 0.2, τ ≤ 20), the worse of L = 0.4 and 1.0: the graphical solution (solid) against the exact DDE solution that replaces the analog computer (dashed)'
    value: 0.1
    compare: le
    tolerance_reason: 'かなりよく一致 (agree fairly well) on a plot scaled to the step x0 = 2: a deviation below a tenth of that scale, the same 10 % as for よく一致 of Figs 3.5/3.6; stated before the run'
    source:
      where: §2.3 L1238 (Figs 3.12, 3.13)
      line: 1238
      quote: 図で点線はアナログ計算機の演算結果であつて、かなりよく一致していることがわかる
    kind: claim
  - id: ch3_fig3_11_eps_final
    target: hirai_fig3_11
    quantity: steady-state error after sticking (exact stick-slip DDE)
    value: 0.299
    tolerance:
      abs: 0.0015
    tolerance_reason: 3rd decimal plus the O(dt²) integration error at dt = 5e-4 (dt = 1e-3 and 1e-4 agree to 1e-7)
    source:
      where: 'independent precomputation, Fig 3.11: ε_final ≈ 0.299 (dt = 1e-4)'
    kind: derived
  - id: ch3_fig3_11_tau_stop
    target: hirai_fig3_11
    quantity: time of the final stop
    value: 7.651
    tolerance:
      abs: 0.002
    tolerance_reason: 3rd decimal plus one integration step
    source:
      where: 'independent precomputation, Fig 3.11: Final stop at τ = 7.651'
    kind: derived
  - id: ch3_fig3_11_first_reversal
    target: hirai_fig3_11
    quantity: ε at the first velocity reversal
    value: -1.214
    tolerance:
      abs: 0.002
    tolerance_reason: 3rd decimal plus the recorded-grid location
    source:
      where: 'independent precomputation, Fig 3.11: first velocity reversal at τ = 3.697, ε = −1.214'
    kind: derived
  - id: ch3_fig3_11_delta_eps_final
    target: hirai_fig3_11
    quantity: final error of the δ-method emulation (Δτ = 0.2)
    value: 0.31
    tolerance:
      abs: 0.01
    tolerance_reason: the range 0.30–0.32 of the independent precomputation (the earlier ±0.05 around 0.3 was set after seeing 0.344 and is withdrawn)
    source:
      where: 'independent precomputation, Fig 3.11: The δ emulation with Δτ = 0.2 gives ε_final ≈ 0.30–0.32'
    kind: derived
    expect: discrepancy
    explanation: 'our emulation cuts the step at ε̇ = 0 and gives 0.344 (exact DDE 0.299); the 0.30–0.32 of the independent precomputation came from another in-step sign-change rule (the source does not say how the graph handles a sign change inside a step). A method variant of our cross-check, not a reproduction failure: the paper prints no final error; the δ solution against the exact one is the claim ch3_fig3_13_delta_agrees'
  - id: ch3_fig3_11_within_band
    target: hirai_fig3_11
    quantity: 'the motion stops with |ε| ≤ F/K (and stays: no restart)'
    value: true
    compare: eq
    source:
      where: 'L1215 「|ε(τ-L)| ≤ F/K」 sticking rule |ε(τ−L)| ≤ F/K at ε̇ = 0: the simulator''s own stop rule (a restart when |ε(τ−L)| > F/K), true by construction once the run stops'
    kind: derived
  - id: ch3_fig3_11_settles
    target: hirai_fig3_11
    quantity: 'the Fig 3.11 example (ζ = 0.4, F/K = 0.5, L = 1.0 > L_c(0.4) = 0.881, step 2) comes to rest (exact stick-slip DDE): friction stabilises a dead time that is unstable without it (Fig 3.10, L = 1.0)'
    value: true
    compare: eq
    source:
      where: §3.2.1 L1104; §2.3 L1215 「|ε(τ-L)| ≤ F/K」
      line: 1104
      quote: クーロン摩擦の存在のために L が 0.75 以上の値をとつても不安定とならず、安定化されることがわかる
      more:
        - line: 1219
          quote: こで停止する
      paraphrase: owing to the friction the system stays stable even for L above 0.75; the trajectory of Fig 3.11 stops (L1215-L1219)
    kind: claim
  - id: ch3_fig3_13_eps_final
    target: hirai_fig3_13
    quantity: steady-state error after sticking (exact stick-slip DDE)
    value: 0.299
    tolerance:
      abs: 0.0015
    tolerance_reason: 3rd decimal plus the O(dt²) integration error at dt = 5e-4 (dt = 1e-3 and 1e-4 agree to 1e-7)
    source:
      where: 'independent precomputation, Fig 3.11: ε_final ≈ 0.299 (dt = 1e-4)'
    kind: derived
  - id: ch3_fig3_13_tau_stop
    target: hirai_fig3_13
    quantity: time of the final stop
    value: 7.651
    tolerance:
      abs: 0.002
    tolerance_reason: 3rd decimal plus one integration step
    source:
      where: 'independent precomputation, Fig 3.11: Final stop at τ = 7.651'
    kind: derived
  - id: ch3_fig3_13_first_reversal
    target: hirai_fig3_13
    quantity: ε at the first velocity reversal
    value: -1.214
    tolerance:
      abs: 0.002
    tolerance_reason: 3rd decimal plus the recorded-grid location
    source:
      where: 'independent precomputation, Fig 3.11: first velocity reversal at τ = 3.697, ε = −1.214'
    kind: derived
  - id: ch3_fig3_13_delta_eps_final
    target: hirai_fig3_13
    quantity: final error of the δ-method emulation (Δτ = 0.2)
    value: 0.31
    tolerance:
      abs: 0.01
    tolerance_reason: the range 0.30–0.32 of the independent precomputation (the earlier ±0.05 around 0.3 was set after seeing 0.344 and is withdrawn)
    source:
      where: 'independent precomputation, Fig 3.11: The δ emulation with Δτ = 0.2 gives ε_final ≈ 0.30–0.32'
    kind: derived
    expect: discrepancy
    explanation: 'our emulation cuts the step at ε̇ = 0 and gives 0.344 (exact DDE 0.299); the 0.30–0.32 of the independent precomputation came from another in-step sign-change rule (the source does not say how the graph handles a sign change inside a step). A method variant of our cross-check, not a reproduction failure: the paper prints no final error; the δ solution against the exact one is the claim ch3_fig3_13_delta_agrees'
  - id: ch3_fig3_13_within_band
    target: hirai_fig3_13
    quantity: 'the motion stops with |ε| ≤ F/K (and stays: no restart)'
    value: true
    compare: eq
    source:
      where: 'L1215 「|ε(τ-L)| ≤ F/K」 sticking rule |ε(τ−L)| ≤ F/K at ε̇ = 0: the simulator''s own stop rule (a restart when |ε(τ−L)| > F/K), true by construction once the run stops'
    kind: derived
  - id: ch3_fig3_13_delta_agrees
    target: hirai_fig3_13
    quantity: 'max |ε_δ − ε_exact| / ε0 over the δ-method points (Δτ = 0.2, τ ≤ 12): the graphical solution (solid) against the exact stick-slip DDE solution that replaces the analog computer (dashed)'
    value: 0.1
    compare: le
    tolerance_reason: as ch3_fig3_12_delta_agrees (a tenth of the plot scale ε0 = 2, stated before the run)
    source:
      where: §2.3 L1238 (Figs 3.12, 3.13)
      line: 1238
      quote: 図で点線はアナログ計算機の演算結果であつて、かなりよく一致していることがわかる
    kind: claim
  - id: ch3_fig3_16_jump_published_a01
    target: hirai_fig3_16
    quantity: published (3.38) stagnation-branch A_min / low-branch A_min at ω_stag, F/M = 0.1
    at: {alpha: 0.1}
    value: 1.396
    tolerance:
      rel: 0.002
    tolerance_reason: ratio of two values of the independent precomputation given to 3 significant digits
    source:
      where: 'independent precomputation, Fig 3.16: 0.0310 / 0.0433 / 0.0310; 0.0448 / 0.1039; 0.0523 / 0.3497 (ratios)'
    kind: derived
  - id: ch3_fig3_16_jump_corrected_a01
    target: hirai_fig3_16
    quantity: '|corrected stagnation-branch A_min / low-branch A_min − 1| at ω_stag, F/M = 0.1'
    at: {alpha: 0.1}
    value: 1.0e-06
    compare: le
    source:
      where: 'independent precomputation, Fig 3.16: with correction ch3_c_stagnation_bound_theta_s the curve is exactly continuous at the ○ points'
    kind: derived
    tolerance_reason: 'evaluated at ω_stag(1 ± 1e-9): continuity up to 1e-8'
  - id: ch3_fig3_16_jump_published_a02
    target: hirai_fig3_16
    quantity: published (3.38) stagnation-branch A_min / low-branch A_min at ω_stag, F/M = 0.2
    at: {alpha: 0.2}
    value: 2.318
    tolerance:
      rel: 0.002
    tolerance_reason: ratio of two values of the independent precomputation given to 3 significant digits
    source:
      where: 'independent precomputation, Fig 3.16: 0.0310 / 0.0433 / 0.0310; 0.0448 / 0.1039; 0.0523 / 0.3497 (ratios)'
    kind: derived
  - id: ch3_fig3_16_jump_corrected_a02
    target: hirai_fig3_16
    quantity: '|corrected stagnation-branch A_min / low-branch A_min − 1| at ω_stag, F/M = 0.2'
    at: {alpha: 0.2}
    value: 1.0e-06
    compare: le
    source:
      where: 'independent precomputation, Fig 3.16: with correction ch3_c_stagnation_bound_theta_s the curve is exactly continuous at the ○ points'
    kind: derived
    tolerance_reason: 'evaluated at ω_stag(1 ± 1e-9): continuity up to 1e-8'
  - id: ch3_fig3_16_jump_published_a04
    target: hirai_fig3_16
    quantity: published (3.38) stagnation-branch A_min / low-branch A_min at ω_stag, F/M = 0.4
    at: {alpha: 0.4}
    value: 6.69
    tolerance:
      rel: 0.002
    tolerance_reason: ratio of two values of the independent precomputation given to 3 significant digits
    source:
      where: 'independent precomputation, Fig 3.16: 0.0310 / 0.0433 / 0.0310; 0.0448 / 0.1039; 0.0523 / 0.3497 (ratios)'
    kind: derived
  - id: ch3_fig3_16_jump_corrected_a04
    target: hirai_fig3_16
    quantity: '|corrected stagnation-branch A_min / low-branch A_min − 1| at ω_stag, F/M = 0.4'
    at: {alpha: 0.4}
    value: 1.0e-06
    compare: le
    source:
      where: 'independent precomputation, Fig 3.16: with correction ch3_c_stagnation_bound_theta_s the curve is exactly continuous at the ○ points'
    kind: derived
    tolerance_reason: 'evaluated at ω_stag(1 ± 1e-9): continuity up to 1e-8'
  - id: ch3_fig3_16_low_a01_w10
    target: hirai_fig3_16
    quantity: A_min (low branch) at ω = 10, F/M = 0.1 [rad]
    at: {alpha: 0.1, omega: 10.0}
    value: 2.193
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.16: KM·S'
    kind: derived
  - id: ch3_fig3_16_low_a0_w5
    target: hirai_fig3_16
    quantity: A_min at ω = 5, F/M = 0 [rad]
    at: {alpha: 0.0, omega: 5.0}
    value: 9.483
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.16: KM·S'
    kind: derived
  - id: ch3_fig3_16_a04_no_touch
    target: hirai_fig3_16
    quantity: 'F/M = 0.4 (KM = 50, T1 = 0.1, L = 0.05): the relay servo with A = 0, started at θ = 0.1, does not self-oscillate (max |θ′| over the last second of 6 s below 0.01 rad/s; a decaying motion sticks, θ′ → 0)'
    at: {alpha: 0.4, theta0: 0.1, t_end: 6.0, v_min: 0.01}
    value: true
    compare: eq
    source:
      where: §3.2 L1443
      line: 1443
      quote: F/M=0.4 となると自励振動を発生しないことがわかる
    kind: claim
    expect: discrepancy
    explanation: 'As printed the claim fails: the simulation settles into a sustained stagnating self-oscillation (ω = 39.867 rad/s, peak θ′ ≈ 7.5 rad/s, entries ch3_fig3_16_corrected_zero_a04 and ch3_fig3_16_sim_stagnating_selfosc_a04). With an ideal relay and F < M the servo cannot rest at θ ≠ 0, so for α*(0.05) = 0.349 < F/M < 1/2 an oscillation with dwells remains. Only the narrowed statement holds: no no-stagnation self-oscillation, (3.41) has no root (ch3_fig3_16_a04_no_touch_no_stagnation), which is what the published Fig 3.16 shows (its stagnation branch (3.38) does not reach A = 0 below π/L).'
  - id: ch3_fig3_16_a04_no_touch_no_stagnation
    target: hirai_fig3_16
    quantity: 'narrowed L1443 「F/M=0.4 となると自励振動を発生しない」: at F/M = 0.4 the no-stagnation self-oscillation condition (3.41) with (3.25) has no root on 0 < ω < min(ω_stag, π/L)'
    at: {alpha: 0.4}
    value: true
    compare: eq
    source:
      where: 'L1443 「F/M=0.4 となると自励振動を発生しない」 narrowed to the no-stagnation branch (a stagnating self-oscillation exists for α* < F/M < 1/2): the printed claim itself is ch3_fig3_16_a04_no_touch'
    kind: derived
  - id: ch3_fig3_16_a03_touch
    target: hirai_fig3_16
    quantity: ω where the F/M = 0.3 curve touches A = 0 [rad/s]
    at: {alpha: 0.3}
    value: 29.423
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.16: A = 0 touch points … 0.3 → 29.423'
    kind: derived
  - id: ch3_fig3_16_sim_low_locked
    target: hirai_fig3_16
    quantity: 'just above the curve: the simulation from rest locks to the input at 1.03·A_min (ω = 10, F/M = 0.1; the last five upward switching intervals equal 2π/ω to 1e-4 after 30 s)'
    at: {alpha: 0.1, omega: 10.0, A_over_Amin: 1.03, t_end: 30.0}
    value: true
    compare: eq
    source:
      where: '§3.1.1 L1328 (Fig 3.16), tested at ±3 % of the curve (the points of the independent precomputation)'
      line: 1328
      quote: これらの曲線より上の領域で基本調波振動を発生する
    kind: claim
    note: 'the point is the 1.03·A_min of the independent precomputation (an earlier 1.10 was chosen after a 12 s run had not yet locked and is withdrawn); near the existence boundary (saddle-node) the convergence is slow, so the run is 30 s (48 input periods): the deviation is 3e-8 there'
  - id: ch3_fig3_16_sim_low_unlocked
    target: hirai_fig3_16
    quantity: 'just below the curve: no locking at 0.97·A_min (ω = 10, F/M = 0.1, 30 s)'
    at: {alpha: 0.1, omega: 10.0, A_over_Amin: 0.97, t_end: 30.0}
    value: true
    compare: eq
    source:
      where: §3.1.1 L1328 (Fig 3.16)
      line: 1328
      quote: これらの曲線より上の領域で基本調波振動を発生する
    kind: claim
  - id: ch3_fig3_16_sim_high_locks_below_published
    target: hirai_fig3_16
    quantity: 'at ω = 35, F/M = 0.4 the response locks at A = √(A_pub A_cor) = 0.049, far below the published bound (3.38) 0.196: the simulation confirms the corrected branch'
    at: {alpha: 0.4, omega: 35.0}
    value: true
    compare: eq
    source:
      where: 'independent precomputation: the simulation locks at amplitudes far below the published bound; (3.37)/(3.38) L1410 (correction ch3_c_stagnation_bound_theta_s)'
    kind: derived
    note: the published stagnation branch (3.38) is drawn solid 'as published', the corrected one dashed; the simulation supports the corrected one
  - id: ch3_fig3_16_high_branch_as_printed
    target: hirai_fig3_16
    quantity: 'stagnation branch as printed (3.38): at 0.9 of the published bound (ω = 35, F/M = 0.4, A = 0.177) the simulation from rest does not lock to the input (10 s)'
    at: {alpha: 0.4, omega: 35.0, A_over_Apub: 0.9, t_end: 10.0}
    value: true
    compare: eq
    source:
      where: §3.1.2 L1408–L1410 (Fig 3.16, ω above the ○), tested at −10 % of the printed bound
      line: 1410
      quote: が成立するとき限り (3.37) 式から φ1 を決定することができる。したがって (3.38) 式を用いて基本調波振動の発生領域を決定することができる
    kind: claim
    expect: discrepancy
    explanation: 'the response locks at 0.9 A_pub (and down to √(A_pub A_cor) = 0.049, ch3_fig3_16_sim_high_locks_below_published): (3.37)/(3.38) take the dwell value θ0 as the output at the switching instant, but the error crosses zero at t = T − L while the output still moves; the bound is |θ_s| (0.0124 here), 16 times lower (correction ch3_c_stagnation_bound_theta_s)'
  - id: ch3_fig3_16_region_reduced_by_l
    target: hirai_fig3_16
    quantity: 'the dead time raises the minimum amplitude of the fundamental harmonic against the L = 0 curve of Fig 2.9 (ω = 10, F/M = 0.1; L = 0.05 against L = 1e-6, which reproduces the Fig 2.9 value 3.268 at F/M = 0 to 1e-5)'
    at: {alpha: 0.1, omega: 10.0, L_ref: 1.0e-6}
    value: true
    compare: eq
    source:
      where: §3.1.1 L1328
      line: 1328
      quote: 第3.16図を第2.9図と比較すれば、むだ時間 L の存在のために基本調波振動の発生領域が、むだ時間のない場合に比していちぢるしく減少していることがわかる
    kind: claim
    expect: discrepancy
    explanation: 'pointwise the region grows: A_min = 2.193 with L = 0.05 against 3.192 without dead time at ω = 10, F/M = 0.1 (and lower at every ω ≤ 15 for F/M = 0, 0.1, 0.4: 9.48 vs 10.73 at ω = 5, F/M = 0); the dead time lowers the curve below the self-oscillation frequency and lets it reach A = 0. Underdetermined reading: the region is smaller only in its extent in ω (no fundamental harmonic for ω ≥ π/L = 62.8 with dead time, and the published (3.38) branch jumps up at the ○); the printed comparison with Fig 2.9 gives no ω range, and L, KM, T1 of Fig 3.16 are assumed (ch3_b2_fig3_16_parameters)'
  - id: ch3_fig3_17a_t0
    target: hirai_fig3_17
    quantity: Fig 3.17(a) t0 [s] (3.25)
    value: 0.07217
    tolerance:
      abs: 5.0e-06
    tolerance_reason: 'half a unit in decimal place 5, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.17, KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20 (printed, L1343 「T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05」)'
    kind: derived
  - id: ch3_fig3_17a_phi2_deg
    target: hirai_fig3_17
    quantity: Fig 3.17(a) φ2 = ω t0 [deg]
    value: 82.7
    tolerance:
      abs: 0.005
    tolerance_reason: 'half a unit in decimal place 2, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.17, KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20 (printed, L1343 「T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05」)'
    kind: derived
  - id: ch3_fig3_17a_phi1_deg
    target: hirai_fig3_17
    quantity: Fig 3.17(a) φ1 [deg] (3.28)
    value: -0.402
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.17, KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20 (printed, L1343 「T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05」)'
    kind: derived
  - id: ch3_fig3_17a_v0
    target: hirai_fig3_17
    quantity: Fig 3.17(a) θ′(0) [rad/s]
    value: -25.749
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.17, KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20 (printed, L1343 「T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05」)'
    kind: derived
  - id: ch3_fig3_17a_vl
    target: hirai_fig3_17
    quantity: Fig 3.17(a) θ′(L) [rad/s]
    value: -13.65
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.17, KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20 (printed, L1343 「T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05」)'
    kind: derived
  - id: ch3_fig3_17a_vt2
    target: hirai_fig3_17
    quantity: Fig 3.17(a) θ′(T/2) [rad/s]
    value: 2.777
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.17, KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20 (printed, L1343 「T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05」)'
    kind: derived
  - id: ch3_fig3_17a_max_theta
    target: hirai_fig3_17
    quantity: Fig 3.17(a) max |θ| [rad]
    value: 1.1758
    tolerance:
      abs: 0.0002
    tolerance_reason: 4th decimal plus the 801-point sampling of the maximum
    source:
      where: 'independent precomputation, Fig 3.17, KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20 (printed, L1343 「T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05」)'
    kind: derived
  - id: ch3_fig3_17a_sim_waveform
    target: hirai_fig3_17
    quantity: max |θ′_sim − θ′_closed| over one period (relay simulation from rest, 8 s) [rad/s], case (a)
    value: 0.001
    compare: le
    source:
      where: '§3.1.1 L1343 (Fig 3.17); cross-check: simulation against the closed-form waveform'
      line: 1343
      quote: (3.22)～(3.24)式から出力速度波形θ'(t)を正確に求めることができる
      paraphrase: the closed forms (3.22)-(3.24) give the output-velocity waveform exactly; tested against the independent relay simulation
    kind: claim
    tolerance_reason: '正確に (exactly): 1e-3 rad/s is 4e-5 of the 25 rad/s amplitude, far above the integration error (~1e-9) and the residual transient of case (b) (decay ×0.75 per half-period: 2e-5 after 8 s); a wrong formula would deviate by O(1) rad/s'
  - id: ch3_fig3_17a_no_stagnation
    target: hirai_fig3_17
    quantity: t0 ≥ L and ω < ω_stag (the no-stagnation formulas apply)
    value: true
    compare: eq
    source:
      where: 'L1343-1351 「(3.22)~(3.24)式から出力速度波形」: the figure is computed from (3.22)-(3.24)'
    kind: derived
  - id: ch3_fig3_17b_t0
    target: hirai_fig3_17
    quantity: Fig 3.17(b) t0 [s] (3.25)
    value: 0.05523
    tolerance:
      abs: 5.0e-06
    tolerance_reason: 'half a unit in decimal place 5, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.17, KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20 (printed, L1343 「T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05」)'
    kind: derived
  - id: ch3_fig3_17b_phi2_deg
    target: hirai_fig3_17
    quantity: Fig 3.17(b) φ2 = ω t0 [deg]
    value: 63.28
    tolerance:
      abs: 0.005
    tolerance_reason: 'half a unit in decimal place 2, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.17, KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20 (printed, L1343 「T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05」)'
    kind: derived
  - id: ch3_fig3_17b_phi1_deg
    target: hirai_fig3_17
    quantity: Fig 3.17(b) φ1 [deg] (3.28)
    value: -1.685
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.17, KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20 (printed, L1343 「T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05」)'
    kind: derived
  - id: ch3_fig3_17b_v0
    target: hirai_fig3_17
    quantity: Fig 3.17(b) θ′(0) [rad/s]
    value: -19.166
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.17, KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20 (printed, L1343 「T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05」)'
    kind: derived
  - id: ch3_fig3_17b_vl
    target: hirai_fig3_17
    quantity: Fig 3.17(b) θ′(L) [rad/s]
    value: -3.756
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.17, KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20 (printed, L1343 「T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05」)'
    kind: derived
  - id: ch3_fig3_17b_vt2
    target: hirai_fig3_17
    quantity: Fig 3.17(b) θ′(T/2) [rad/s]
    value: 6.239
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.17, KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20 (printed, L1343 「T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05」)'
    kind: derived
  - id: ch3_fig3_17b_max_theta
    target: hirai_fig3_17
    quantity: Fig 3.17(b) max |θ| [rad]
    value: 0.8449
    tolerance:
      abs: 0.0002
    tolerance_reason: 4th decimal plus the 801-point sampling of the maximum
    source:
      where: 'independent precomputation, Fig 3.17, KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20 (printed, L1343 「T_i = 0.1 、 KM = 50 、 ω = 20 、 A = 10 、 L = 0.05」)'
    kind: derived
  - id: ch3_fig3_17b_sim_waveform
    target: hirai_fig3_17
    quantity: max |θ′_sim − θ′_closed| over one period (relay simulation from rest, 8 s) [rad/s], case (b)
    value: 0.001
    compare: le
    source:
      where: '§3.1.1 L1343 (Fig 3.17); cross-check: simulation against the closed-form waveform'
      line: 1343
      quote: (3.22)～(3.24)式から出力速度波形θ'(t)を正確に求めることができる
      paraphrase: the closed forms (3.22)-(3.24) give the output-velocity waveform exactly; tested against the independent relay simulation
    kind: claim
    tolerance_reason: '正確に (exactly): 1e-3 rad/s is 4e-5 of the 25 rad/s amplitude, far above the integration error (~1e-9) and the residual transient of case (b) (decay ×0.75 per half-period: 2e-5 after 8 s); a wrong formula would deviate by O(1) rad/s'
  - id: ch3_fig3_17b_no_stagnation
    target: hirai_fig3_17
    quantity: t0 ≥ L and ω < ω_stag (the no-stagnation formulas apply)
    value: true
    compare: eq
    source:
      where: 'L1343-1351 「(3.22)~(3.24)式から出力速度波形」: the figure is computed from (3.22)-(3.24)'
    kind: derived
  - id: ch3_fig3_19_peak
    target: hirai_fig3_19
    quantity: peak θ′ at t = T − L [rad/s]
    value: 13.145
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.19: peak θ′ = 13.145'
    kind: derived
  - id: ch3_fig3_19_t_stop
    target: hirai_fig3_19
    quantity: stop time T′ after the relay opens [s] (3.35) corrected
    value: 0.03634
    tolerance:
      abs: 5.0e-06
    tolerance_reason: 'half a unit in decimal place 5, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.19: T′ = 0.03634 s'
    kind: derived
  - id: ch3_fig3_19_theta0
    target: hirai_fig3_19
    quantity: dwell value θ0 [rad] (3.36)
    value: -0.5257
    tolerance:
      abs: 5.0e-05
    tolerance_reason: 'half a unit in decimal place 4, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.19: θ0 = −0.5257'
    kind: derived
  - id: ch3_fig3_19_theta_s
    target: hirai_fig3_19
    quantity: 'output at the switching instant θ_s [rad] (correction ch3_c_stagnation_bound_theta_s)'
    value: 0.3013
    tolerance:
      abs: 5.0e-05
    tolerance_reason: 'half a unit in decimal place 4, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.19: θ at switching θ_s = ±0.3013'
    kind: derived
  - id: ch3_fig3_19_v_013
    target: hirai_fig3_19
    quantity: θ′ at t = 0.13 s
    at: {t: 0.13}
    value: 4.308
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.19: samples (0.13, 4.308)'
    kind: derived
  - id: ch3_fig3_19_stagnates
    target: hirai_fig3_19
    quantity: 'the simulated steady response at F/M = 0.6 (A = 10, ω = 20) has dwells (θ′ ≡ 0 segments after 10 s)'
    value: true
    compare: eq
    source:
      where: §3.1.2 L1414, L1418 (Fig 3.19)
      line: 1414
      quote: F/M=0.6 の場合について計算した結果を第3.19図に示した
      more:
        - line: 1418
          quote: 出力速度波形(停滞のあるとき)
    kind: claim
  - id: ch3_fig3_19_stagnation_formulas_apply
    target: hirai_fig3_19
    quantity: ω = 20 > ω_stag(0.6) and T′ ≤ L (the stagnation formulas apply)
    value: true
    compare: eq
    source:
      where: (3.40) and (3.35) corrected evaluated at the printed point
    kind: derived
  - id: ch3_fig3_19_sim_waveform
    target: hirai_fig3_19
    quantity: max |θ′_sim − θ′_closed| over one period (20 s simulation) [rad/s]
    value: 0.0001
    compare: le
    source:
      where: '§3.1.2 L1414 (Fig 3.19), with (3.33)-(3.35) corrected (ch3_c_stagnation_t1); cross-check: simulation against the closed-form waveform'
      line: 1414
      quote: 入力信号に対するこの場合の出力および出力速度波形を正確に求めることができる
      paraphrase: (3.30), (3.33), (3.34) give the output and output-velocity waveforms exactly; tested against the relay simulation
    kind: claim
    tolerance_reason: '正確に (exactly): 1e-4 rad/s is 1e-5 of the 13 rad/s peak; DOP853 rtol 1e-10, the dwell value converges slowly (≈10 s), 3e-8 after 20 s'
  - id: ch3_fig3_19_sim_theta_s
    target: hirai_fig3_19
    quantity: '| |θ_sim at the switching instant| − |θ_s| | [rad]'
    value: 0.0001
    compare: le
    source:
      where: 'correction ch3_c_stagnation_bound_theta_s: the switching happens at θ_s, not at the dwell value θ0'
    kind: derived
    tolerance_reason: as ch3_fig3_19_sim_waveform
  - id: ch3_fig3_19_sim_not_theta0
    target: hirai_fig3_19
    quantity: '| |θ_sim at the switching instant| − |θ0| | [rad] (the published (3.37) assumes 0)'
    value: 0.1
    compare: ge
    source:
      where: correction ch3_c_stagnation_bound_theta_s
    kind: derived
    tolerance_reason: θ0 − θ_s = 0.224; any value ≥ 0.1 refutes the published reading
  - id: ch3_fig3_20_l005_a01
    target: hirai_fig3_20
    quantity: ω_stag at L = 0.05, F/M = 0.1 [rad/s] (3.40)
    at: {L: 0.05, alpha: 0.1}
    value: 54.65
    tolerance:
      abs: 0.005
    tolerance_reason: 'half a unit in decimal place 2, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.20'
    kind: derived
  - id: ch3_fig3_20_l005_a04
    target: hirai_fig3_20
    quantity: ω_stag at L = 0.05, F/M = 0.4 [rad/s] (3.40)
    at: {L: 0.05, alpha: 0.4}
    value: 29.46
    tolerance:
      abs: 0.005
    tolerance_reason: 'half a unit in decimal place 2, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.20'
    kind: derived
  - id: ch3_fig3_20_l001_a05
    target: hirai_fig3_20
    quantity: ω_stag at L = 0.01, F/M = 0.5 [rad/s] (3.40)
    at: {L: 0.01, alpha: 0.5}
    value: 148.8
    tolerance:
      abs: 0.005
    tolerance_reason: 'half a unit in decimal place 2, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.20'
    kind: derived
  - id: ch3_fig3_20_l01_a03
    target: hirai_fig3_20
    quantity: ω_stag at L = 0.1, F/M = 0.3 [rad/s] (3.40)
    at: {L: 0.1, alpha: 0.3}
    value: 13.46
    tolerance:
      abs: 0.005
    tolerance_reason: 'half a unit in decimal place 2, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.20'
    kind: derived
  - id: ch3_fig3_20_l005_a0
    target: hirai_fig3_20
    quantity: ω_stag(0)·L/π
    at: {L: 0.05, alpha: 0.0}
    value: 1.0
    tolerance:
      abs: 1.0e-12
    tolerance_reason: exact identity
    source:
      where: 'independent precomputation: (3.40) limits: ω_stag = π/L at α = 0'
    kind: derived
  - id: ch3_fig3_20_sim_below_no_dwell
    target: hirai_fig3_20
    quantity: no simulated dwell (θ′ ≡ 0 segment) at 0.95 ω_stag (F/M = 0.4, L = 0.05, A = 10)
    at: {L: 0.05, alpha: 0.4, A: 10.0, omega_over_stag: 0.95}
    value: true
    compare: eq
    source:
      where: §3.1.3 L1433 (Fig 3.20), tested at ±5 % of the curve
      line: 1433
      quote: これらの曲線より上の領域で停滞現象を生ずる
    kind: claim
  - id: ch3_fig3_20_sim_above_dwell
    target: hirai_fig3_20
    quantity: simulated dwell at 1.05 ω_stag (F/M = 0.4, L = 0.05, A = 10)
    at: {L: 0.05, alpha: 0.4, A: 10.0, omega_over_stag: 1.05}
    value: true
    compare: eq
    source:
      where: §3.1.3 L1433 (Fig 3.20), tested at ±5 % of the curve
      line: 1433
      quote: これらの曲線より上の領域で停滞現象を生ずる
    kind: claim
  - id: ch3_fig3_21_astar_l001
    target: hirai_fig3_21
    quantity: self-oscillation limit α*(L = 0.01)
    at: {L: 0.01}
    value: 0.4672
    tolerance:
      abs: 5.0e-05
    tolerance_reason: 'half a unit in decimal place 4, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.21'
    kind: derived
  - id: ch3_fig3_21_astar_l005
    target: hirai_fig3_21
    quantity: self-oscillation limit α*(L = 0.05)
    at: {L: 0.05}
    value: 0.3493
    tolerance:
      abs: 5.0e-05
    tolerance_reason: 'half a unit in decimal place 4, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.21'
    kind: derived
  - id: ch3_fig3_21_astar_l01
    target: hirai_fig3_21
    quantity: self-oscillation limit α*(L = 0.1)
    at: {L: 0.1}
    value: 0.234
    tolerance:
      abs: 5.0e-05
    tolerance_reason: 'half a unit in decimal place 4, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.21'
    kind: derived
  - id: ch3_fig3_21_astar_l02
    target: hirai_fig3_21
    quantity: self-oscillation limit α*(L = 0.2)
    at: {L: 0.2}
    value: 0.0969
    tolerance:
      abs: 5.0e-05
    tolerance_reason: 'half a unit in decimal place 4, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.21'
    kind: derived
  - id: ch3_fig3_21_monotone
    target: hirai_fig3_21
    quantity: α*(L) decreases monotonically on the L grid
    value: true
    compare: eq
    source:
      where: 'independent precomputation, Fig 3.21: monotonically decreasing α*(L)'
    kind: derived
  - id: ch3_fig3_21_grows_then_shrinks
    target: hirai_fig3_21
    quantity: the self-oscillation region first grows with L (maximum of α* not at the smallest L)
    value: true
    compare: eq
    source:
      where: '§3.2.1 L1484: (a conjecture)'
      line: 1484
      quote: むだ時間 L が大きくなると系のおくれが大きくなり、自励振動の発生領域は増加してゆくが…自励振動の発生領域が減じてゆくと考えられる
      paraphrase: as L grows the self-oscillation region first increases, then shrinks (conjectured)
    kind: claim
    expect: discrepancy
    explanation: (3.43)=(3.44) give α*(L) decreasing monotonically from 1/2 (L → 0) for every L > 0 (0.4835 at L = 0.005, 0.3493 at 0.05, 0.0053 at 0.5); the text itself words it as a conjecture (と考えられる). Reproduced the equations, flag the sentence.
  - id: ch3_fig3_21_sim_a03_omega
    target: hirai_fig3_21
    quantity: simulated self-oscillation frequency at F/M = 0.3 < α*(0.05) (A = 0, from θ = 0.3) [rad/s]
    at: {alpha: 0.3, theta0: 0.3, t_end: 4.0}
    value: 29.422
    tolerance:
      abs: 0.002
    tolerance_reason: 3rd decimal of the simulated value of the independent precomputation (the closed form gives 29.4233)
    source:
      where: 'independent precomputation, Fig 3.22: cross-check α = 0.3 → 29.422'
    kind: derived
  - id: ch3_fig3_21_below_selfosc
    target: hirai_fig3_21
    quantity: 'below the curve: at F/M = 0.9 α*(0.05) = 0.314 the relay servo with A = 0 (from θ = 0.1) still oscillates after 6 s (max |θ′| over the last second ≥ 0.01 rad/s)'
    at: {L: 0.05, alpha_over_astar: 0.9, theta0: 0.1, t_end: 6.0, v_min: 0.01}
    value: true
    compare: eq
    source:
      where: §3.2.1 L1476 (Fig 3.21), tested at −10 % of the boundary
      line: 1476
      quote: 曲線より上にあれば系は自励振動を発生せず、下であれば自励振動を発生する
    kind: claim
  - id: ch3_fig3_21_above_no_selfosc
    target: hirai_fig3_21
    quantity: 'above the curve: at F/M = 1.1 α*(0.05) = 0.384 the relay servo with A = 0 (from θ = 0.1) does not oscillate after 6 s (max |θ′| over the last second < 0.01 rad/s)'
    at: {L: 0.05, alpha_over_astar: 1.1, theta0: 0.1, t_end: 6.0, v_min: 0.01}
    value: true
    compare: eq
    source:
      where: §3.2.1 L1476 (Fig 3.21), tested at +10 % of the boundary
      line: 1476
      quote: 曲線より上にあれば系は自励振動を発生せず、下であれば自励振動を発生する
    kind: claim
    expect: discrepancy
    explanation: 'As printed the claim fails just above the boundary: the simulation keeps a stagnating self-oscillation (ω ≈ 37.8 rad/s, peak θ′ ≈ 8.7 rad/s) at F/M = 0.384. The curve (3.43) = (3.44) bounds only the no-stagnation oscillation (narrowed statement: ch3_fig3_21_above_no_selfosc_no_stagnation); with an ideal relay and F < M the servo cannot rest at θ ≠ 0, and the oscillation with dwells persists up to F/M = 1/2 (same finding as ch3_fig3_16_a04_no_touch).'
  - id: ch3_fig3_21_above_no_selfosc_no_stagnation
    target: hirai_fig3_21
    quantity: 'narrowed L1476 「曲線より上にあれば系は自励振動を発生せず」: at F/M = 1.1 α*(0.05) (3.41) with (3.25) has no no-stagnation root'
    at: {L: 0.05, alpha_over_astar: 1.1}
    value: true
    compare: eq
    source:
      where: 'L1476 「曲線より上にあれば系は自励振動を発生せず」 narrowed to the no-stagnation branch (a stagnating self-oscillation exists for α* < F/M < 1/2): the printed claim itself is ch3_fig3_21_above_no_selfosc'
    kind: derived
  - id: ch3_fig3_21_f0_always_selfosc
    target: hirai_fig3_21
    quantity: 'F = 0: (3.41) has a no-stagnation self-oscillation root at every L of the Fig 3.21 grid (0.005-0.5 s)'
    value: true
    compare: eq
    source:
      where: §3.2.1 L1484
      line: 1484
      quote: クーロン摩擦のない系では、むだ時間 L のために必ず自励振動を発生する
    kind: claim
  - id: ch3_fig3_22_l005_a01
    target: hirai_fig3_22
    quantity: self-oscillation ω at L = 0.05, F/M = 0.1 [rad/s]
    at: {L: 0.05, alpha: 0.1}
    value: 21.572
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.22'
    kind: derived
  - id: ch3_fig3_22_l005_a03
    target: hirai_fig3_22
    quantity: self-oscillation ω at L = 0.05, F/M = 0.3 [rad/s]
    at: {L: 0.05, alpha: 0.3}
    value: 29.423
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.22'
    kind: derived
  - id: ch3_fig3_22_l001_a04
    target: hirai_fig3_22
    quantity: self-oscillation ω at L = 0.01, F/M = 0.4 [rad/s]
    at: {L: 0.01, alpha: 0.4}
    value: 111.581
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.22'
    kind: derived
  - id: ch3_fig3_22_l01_a02
    target: hirai_fig3_22
    quantity: self-oscillation ω at L = 0.1, F/M = 0.2 [rad/s]
    at: {L: 0.1, alpha: 0.2}
    value: 16.894
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.22'
    kind: derived
  - id: ch3_fig3_22_sim_a03
    target: hirai_fig3_22
    quantity: '|ω_sim/ω_closed − 1| at L = 0.05, F/M = 0.3'
    at: {alpha: 0.3, theta0: 0.3, t_end: 4.0}
    value: 1.0e-06
    compare: le
    source:
      where: 'cross-check: simulation of the relay servo against the closed forms'
    kind: derived
    tolerance_reason: 'DOP853 rtol 1e-10 with exact events, 4 s from θ = 0.3: period error ~1e-9'
  - id: ch3_fig3_22_increasing
    target: hirai_fig3_22
    quantity: ω increases with F/M on every curve
    value: true
    compare: eq
    source:
      where: 'independent precomputation, Fig 3.22: ω increases with F/M'
    kind: derived
  - id: ch3_fig3_23_l005_a01
    target: hirai_fig3_23
    quantity: φ2 = ω t0 [deg] at L = 0.05, F/M = 0.1
    at: {L: 0.05, alpha: 0.1}
    value: 87.04
    tolerance:
      abs: 0.005
    tolerance_reason: 'half a unit in decimal place 2, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.23'
    kind: derived
  - id: ch3_fig3_23_l001_a03
    target: hirai_fig3_23
    quantity: φ2 = ω t0 [deg] at L = 0.01, F/M = 0.3
    at: {L: 0.01, alpha: 0.3}
    value: 80.44
    tolerance:
      abs: 0.005
    tolerance_reason: 'half a unit in decimal place 2, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.23'
    kind: derived
  - id: ch3_fig3_23_l01_a02
    target: hirai_fig3_23
    quantity: φ2 = ω t0 [deg] at L = 0.1, F/M = 0.2
    at: {L: 0.1, alpha: 0.2}
    value: 99.91
    tolerance:
      abs: 0.005
    tolerance_reason: 'half a unit in decimal place 2, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.23'
    kind: derived
  - id: ch3_fig3_23_limit_l005
    target: hirai_fig3_23
    quantity: φ2 at the limit (α*, ω_s L) for L = 0.05 [deg]
    at: {L: 0.05}
    value: 96.98
    tolerance:
      abs: 0.005
    tolerance_reason: 'half a unit in decimal place 2, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.23: 0.05 → 96.98°'
    kind: derived
  - id: ch3_fig3_24_omega
    target: hirai_fig3_24
    quantity: self-oscillation ω [rad/s] (3.41)
    value: 21.5723
    tolerance:
      abs: 5.0e-05
    tolerance_reason: 'half a unit in decimal place 4, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.24: ω = 21.5723 rad/s'
    kind: derived
  - id: ch3_fig3_24_phi2_deg
    target: hirai_fig3_24
    quantity: φ2 [deg]
    value: 87.04
    tolerance:
      abs: 0.005
    tolerance_reason: 'half a unit in decimal place 2, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.24: φ2 = 87.04°'
    kind: derived
  - id: ch3_fig3_24_v0
    target: hirai_fig3_24
    quantity: θ′(0) [rad/s]
    value: -23.788
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.24'
    kind: derived
  - id: ch3_fig3_24_vl
    target: hirai_fig3_24
    quantity: θ′(L) [rad/s]
    value: -12.461
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation, Fig 3.24'
    kind: derived
  - id: ch3_fig3_24_max_theta
    target: hirai_fig3_24
    quantity: max |θ| [rad]
    value: 1.0056
    tolerance:
      abs: 0.0002
    tolerance_reason: 4th decimal plus 801-point sampling
    source:
      where: 'independent precomputation, Fig 3.24'
    kind: derived
  - id: ch3_fig3_24_sim_period
    target: hirai_fig3_24
    quantity: '|T_sim/T_closed − 1| (A = 0, from θ = 0.3, 4 s)'
    value: 1.0e-06
    compare: le
    source:
      where: 'independent precomputation, Fig 3.24: cross-check converges to period 0.29128'
    kind: derived
    tolerance_reason: DOP853 rtol 1e-10 with exact events
  - id: ch3_fig3_24_sim_waveform
    target: hirai_fig3_24
    quantity: max |θ′_sim − θ′_closed| over one period (relay simulation, A = 0, from θ = 0.3, 4 s) [rad/s]
    value: 0.0001
    compare: le
    source:
      where: '§3.2.3 L1503 (Fig 3.24); cross-check: simulation against the closed-form waveform'
      line: 1503
      quote: (3.22), (3.23), (3.24) および (3.25) 式より自励振動波形を計算で求めることができる
      paraphrase: the self-oscillation waveform follows from (3.22)-(3.25); tested against the independent relay simulation
    kind: claim
    tolerance_reason: '4e-6 of the 24 rad/s amplitude: a wrong formula or frequency would deviate by O(1) rad/s; DOP853 rtol 1e-10, the transient from θ = 0.3 has decayed after 4 s'
  - id: ch3_fig3_16_corrected_zero_a04
    target: hirai_fig3_16
    quantity: ω where the corrected stagnation branch (F/M = 0.4) reaches A = 0 (θ_s = 0) [rad/s]
    at: {alpha: 0.4}
    value: 39.867
    tolerance:
      abs: 0.0005
    tolerance_reason: 'half a unit in decimal place 3, as the independent precomputation records it'
    source:
      where: 'independent precomputation: α = 0.40 → ω = 39.867 (stagnating self-oscillation, L = 0.05)'
    kind: derived
    note: 'the corrected branch touches A = 0: a small stagnating self-oscillation exists at F/M = 0.4, so L1443 「F/M=0.4 となると自励振動を発生しない」 (no self-oscillation at F/M = 0.4) holds only for the no-stagnation type (simulated in ch3_fig3_16_sim_stagnating_selfosc_a04)'
  - id: ch3_fig3_16_sim_stagnating_selfosc_a04
    target: hirai_fig3_16
    quantity: '|ω_sim/ω_B7 − 1|: relay simulation with A = 0 (from θ = 0.1, 6 s) oscillates at the corrected-branch zero'
    at: {alpha: 0.4, theta0: 0.1, t_end: 6.0}
    value: 1.0e-05
    compare: le
    tolerance_reason: 'DOP853 rtol 1e-10 with exact events: period error ~1e-8'
    source:
      where: 'independent precomputation: the simulated stagnating self-oscillation at α = 0.40 has ω = 39.856'
    kind: derived
  # ---- chapter 3, §3.3 sampled-data stability of the periodic oscillations
  - id: ch3_s1_a_k_x
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(a): relay gain k_x = KM/|x''(T)|'
    value: 0.22149
    tolerance:
      abs: 5.0e-06
    tolerance_reason: 'half a unit in decimal place 5, as the independent precomputation records it'
    source:
      where: independent precomputation of the inputs of the §3.3 sampled-data stability verdict
    kind: derived
  - id: ch3_s1_a_k_l
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(a): relay gain k_L = KM/|x''(T+L)|'
    value: 0.40687
    tolerance:
      abs: 5.0e-06
    tolerance_reason: half a unit in decimal place 5
    source:
      where: independent precomputation of the inputs of the §3.3 sampled-data stability verdict
    kind: derived
  - id: ch3_s1_a_author_max_modulus
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(a): largest |z| of the author''s quintic (3.66), σ = +1, z = 1 and z = d removed'
    value: 0.416
    tolerance:
      abs: 0.0005
    tolerance_reason: half a unit in decimal place 3
    source:
      where: independent precomputation of the §3.3 sampled-data stability verdict (the author's 3×3 determinant)
    kind: derived
  - id: ch3_s1_a_corrected_max_modulus
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(a): largest |z| of the corrected 2x2 determinant (z = −1 set apart for the self-oscillation)'
    value: 0.4411
    tolerance:
      abs: 0.0001
    tolerance_reason: decimal places of the independent precomputation (|0.4394 ± 0.0385j| = 0.4411)
    source:
      where: 'independent precomputation of the §3.3 verdict with correction ch3_c_s1_second_jump: (a) 0.4394 ± 0.0385j, (b) 0.7487, Fig 3.24: −1 (neutral), −0.451'
    kind: derived
  - id: ch3_s1_a_corrected_stable
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(a): stable by the corrected sampled-data model'
    value: true
    compare: eq
    source:
      where: §3.3 L1663
      line: 1663
      quote: 数値計算の結果、先に求めた振動は安定
    kind: claim
  - id: ch3_s1_a_author_stable
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(a): stable by the author''s 3x3 (3.64) with σ = +1 (after removing the spurious z = 1)'
    value: true
    compare: eq
    source:
      where: §3.3 L1663
      line: 1663
      quote: 数値計算の結果、先に求めた振動は安定
    kind: claim
  - id: ch3_s1_a_sim_floquet
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(a): | max |eig| of the simulated half-period map Jacobian − corrected 2x2 max |z| |'
    value: 1.0e-05
    compare: le
    source:
      where: 'independent precomputation: the case (b) root 0.749 of the §3.3 verdict matches the decay rate seen in simulation'
    kind: derived
    tolerance_reason: 'central differences (ε = 1e-6) on DOP853 rtol 1e-11 trajectories: Jacobian error ~1e-8'
  - id: ch3_s1_b_k_x
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(b): relay gain k_x = KM/|x''(T)|'
    value: 0.22823
    tolerance:
      abs: 5.0e-06
    tolerance_reason: 'half a unit in decimal place 5, as the independent precomputation records it'
    source:
      where: independent precomputation of the inputs of the §3.3 sampled-data stability verdict
    kind: derived
  - id: ch3_s1_b_k_l
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(b): relay gain k_L = KM/|x''(T+L)|'
    value: 0.42838
    tolerance:
      abs: 5.0e-06
    tolerance_reason: half a unit in decimal place 5
    source:
      where: independent precomputation of the inputs of the §3.3 sampled-data stability verdict
    kind: derived
  - id: ch3_s1_b_author_max_modulus
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(b): largest |z| of the author''s quintic (3.66), σ = +1, z = 1 and z = d removed'
    value: 0.626
    tolerance:
      abs: 0.0005
    tolerance_reason: half a unit in decimal place 3
    source:
      where: independent precomputation of the §3.3 sampled-data stability verdict (the author's 3×3 determinant)
    kind: derived
  - id: ch3_s1_b_corrected_max_modulus
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(b): largest |z| of the corrected 2x2 determinant (z = −1 set apart for the self-oscillation)'
    value: 0.7487
    tolerance:
      abs: 0.0005
    tolerance_reason: decimal places of the independent precomputation (|0.4394 ± 0.0385j| = 0.4411)
    source:
      where: 'independent precomputation of the §3.3 verdict with correction ch3_c_s1_second_jump: (a) 0.4394 ± 0.0385j, (b) 0.7487, Fig 3.24: −1 (neutral), −0.451'
    kind: derived
  - id: ch3_s1_b_corrected_stable
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(b): stable by the corrected sampled-data model'
    value: true
    compare: eq
    source:
      where: §3.3 L1663
      line: 1663
      quote: 数値計算の結果、先に求めた振動は安定
    kind: claim
  - id: ch3_s1_b_author_stable
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(b): stable by the author''s 3x3 (3.64) with σ = +1 (after removing the spurious z = 1)'
    value: true
    compare: eq
    source:
      where: §3.3 L1663
      line: 1663
      quote: 数値計算の結果、先に求めた振動は安定
    kind: claim
  - id: ch3_s1_b_sim_floquet
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(b): | max |eig| of the simulated half-period map Jacobian − corrected 2x2 max |z| |'
    value: 1.0e-05
    compare: le
    source:
      where: 'independent precomputation: the case (b) root 0.749 of the §3.3 verdict matches the decay rate seen in simulation'
    kind: derived
    tolerance_reason: 'central differences (ε = 1e-6) on DOP853 rtol 1e-11 trajectories: Jacobian error ~1e-8'
  - id: ch3_s1_24_k_x
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.24 self-oscillation: relay gain k_x = KM/|x''(T)|'
    value: 2.10191
    tolerance:
      abs: 5.0e-06
    tolerance_reason: 'half a unit in decimal place 5, as the independent precomputation records it'
    source:
      where: independent precomputation of the inputs of the §3.3 sampled-data stability verdict
    kind: derived
  - id: ch3_s1_24_k_l
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.24 self-oscillation: relay gain k_L = KM/|x''(T+L)|'
    value: 4.01259
    tolerance:
      abs: 5.0e-06
    tolerance_reason: half a unit in decimal place 5
    source:
      where: independent precomputation of the inputs of the §3.3 sampled-data stability verdict
    kind: derived
  - id: ch3_s1_24_author_max_modulus
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.24 self-oscillation: largest |z| of the author''s quintic (3.66), σ = +1, z = 1 and z = d removed'
    value: 1.017
    tolerance:
      abs: 0.0005
    tolerance_reason: half a unit in decimal place 3
    source:
      where: independent precomputation of the §3.3 sampled-data stability verdict (the author's 3×3 determinant)
    kind: derived
  - id: ch3_s1_24_corrected_max_modulus
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.24 self-oscillation: largest |z| of the corrected 2x2 determinant (z = −1 set apart for the self-oscillation)'
    value: 0.4508
    tolerance:
      abs: 0.0005
    tolerance_reason: decimal places of the independent precomputation (|0.4394 ± 0.0385j| = 0.4411)
    source:
      where: 'independent precomputation of the §3.3 verdict with correction ch3_c_s1_second_jump: (a) 0.4394 ± 0.0385j, (b) 0.7487, Fig 3.24: −1 (neutral), −0.451'
    kind: derived
  - id: ch3_s1_24_corrected_stable
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.24 self-oscillation: stable by the corrected sampled-data model'
    value: true
    compare: eq
    source:
      where: §3.3 L1663
      line: 1663
      quote: 数値計算の結果、先に求めた振動は安定
    kind: claim
  - id: ch3_s1_a_sigma_minus_stable
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(a): stable with the literal σ = −1 of Ch. 3'
    value: true
    compare: eq
    source:
      where: '§3.3 verdict with the literal sign of [sG]* (correction ch3_c_s1_sigma_sign)'
    kind: derived
  - id: ch3_s1_b_sigma_minus_stable
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.17(b): stable with the literal σ = −1 (L1620–1630 「G*(s) = Z(1-d)/(Z-1)(Z-d)」)'
    value: false
    compare: eq
    source:
      where: '§3.3 verdict with the literal sign of [sG]* (correction ch3_c_s1_sigma_sign): the literal − turns case (b) unstable, contradicting the source'
    kind: derived
    note: reason for correction ch3_c_s1_sigma_sign
  - id: ch3_s1_24_author_stable
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.24: stable by the author''s 3x3 as printed (author''s k_F (3.47), σ = +1, only z = 1 removed) — method comparison'
    value: false
    compare: eq
    source:
      where: 'independent precomputation of the §3.3 verdict for Fig 3.24: moduli {0.191, 0.233, 0.233, 1.0, 1.017}, formally unstable; the printed verdict (L1663 「先に求めた振動は安定であることがわかる」) is carried by ch3_s1_24_corrected_stable and ch3_s1_24_kf_after_stable'
    kind: derived
    note: 'The author''s quintic has roots {−1.0168, 1, −0.1907, 0.2331, 0.2331}: after removing the spurious z = 1 the root −1.017 lies outside the unit circle, so the printed test says ''unstable''. This root is the neutral time-shift mode z = −1 that every autonomous oscillation has under half-period sampling, displaced by the approximate friction gain k_F = 2αT1/(1−α²) of (3.47); with k_F from θ''''(t0+) it is exactly −1 (entry ch3_s1_24_kf_after_neutral) and the rest is stable, as is the corrected 2x2 and the simulation (the orbit converges from θ = 0.3). The source''s verdict ''stable'' is right; its test as printed does not show it.'
  - id: ch3_s1_24_kf_after_neutral
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.24: |z + 1| of the neutral root with k_F = 2αT1/(1−α)'
    value: 1.0e-08
    compare: le
    source:
      where: 'independent precomputation of the §3.3 verdict for Fig 3.24: with k_F = 2αT1/(1−α), ψ*(−1) = 0 exactly'
    kind: derived
    tolerance_reason: 'polynomial root of a 5th-degree interpolant: rounding ~1e-12'
  - id: ch3_s1_24_kf_after_stable
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.24: stable by the author''s 3x3 with k_F from θ''''(t0+), z = −1 set apart'
    value: true
    compare: eq
    source:
      where: §3.3 L1663
      line: 1663
      quote: 数値計算の結果、先に求めた振動は安定
    kind: claim
  - id: ch3_s1_24_sigma_minus_stable
    target: hirai_text_ch3_s1
    quantity: 'Fig 3.24: stable with the literal σ = −1'
    value: false
    compare: eq
    source:
      where: '§3.3 verdict with the literal sign of [sG]* (correction ch3_c_s1_sigma_sign; our evaluation: root −1.53)'
    kind: derived
  # ================================================================ chapters 4-5
  # ---- chapters 4-5 (ids ch4_/ch5_)
  - id: ch4_fig4_4_z0
    target: hirai_fig4_4
    at: {what: z, t: 0.0, omega: 5.0}
    quantity: z(0) from the exact waveform (4.3)
    value: -10.7266
    tolerance:
      abs: 5.0e-05
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.4: z(0) = −10.7266; (4.3) L1719 at the printed KM=50, T1=0.1, ω=5 (L1730 「KM=50, T_1=0.1, ω=5」)'
    kind: derived
  - id: ch4_fig4_4_a
    target: hirai_fig4_4
    at: {what: amplitude, omega: 5.0}
    quantity: fundamental amplitude a of (4.4)
    value: 11.3882
    tolerance:
      abs: 5.0e-05
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.4: a = 11.3882; (4.4) L1726'
    kind: derived
  - id: ch4_fig4_4_phi
    target: hirai_fig4_4
    at: {what: phase, omega: 5.0}
    quantity: fundamental phase φ of (4.4) [rad]
    value: -2.03444
    tolerance:
      abs: 5.0e-06
    tolerance_reason: half a unit of the 5th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.4: φ = −2.03444 rad; (4.4) φ = −π/2 − tan⁻¹ωT1'
    kind: derived
  - id: ch4_fig4_4_fourier
    target: hirai_fig4_4
    at: {what: fourier, omega: 5.0, n: 20000}
    quantity: '|numerical Fourier coefficient of the exact z(t) − a e^{jφ}| / a'
    value: 1.0e-06
    compare: le
    tolerance_reason: 'trapezoid rule on 20000 points of a periodic piecewise-smooth function: error ≪ 1e-6'
    source:
      where: '(4.4) is the fundamental of (4.3), verified by numerical Fourier analysis'
    kind: derived
  - id: ch4_fig4_4_sim
    target: hirai_fig4_4
    at: {what: sim, omega: 5.0}
    quantity: max |z_sim − z_(4.3)| over the last period (ODE from rest, 20 periods, zero-mean)
    value: 1.0e-06
    compare: le
    tolerance_reason: 'DOP853 rtol 1e-10, atol 1e-12 on |z| ≈ 12: errors ~1e-9; bound 1e-6'
    source:
      where: "independent precomputation, Fig 4.4: cross-check: integrate T1 z'' + z' = K·(±M) over 20 periods from rest and compare the last period with (4.3)"
    kind: derived
  - id: ch4_fig4_4_distortion_w5
    target: hirai_fig4_4
    quantity: max |z − z1| / max |z| over a period (distortion of the fundamental approximation (4.4) of (4.3)) at ω = 5
    at: {what: distortion, omega: 5.0}
    value: 0.0839
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the project's value
    source:
      where: L1730–1736 「KM=50, T_1=0.1, ω=5 の場合について」 (the printed case of Fig 4.4); project's measure of the approximation
    kind: derived
    note: the text (L1736 「z_1(t) をとつて考えても差支えない」) allows z1 for z in the small-ω range; the distortion is larger at small ω (0.130 at ω = 2) and smaller at large ω (entry ch4_fig4_4_distortion_w20), see not_carried L1730 「第4.4図からわかるように」
  - id: ch4_fig4_4_distortion_w20
    target: hirai_fig4_4
    quantity: max |z − z1| / max |z| over a period at ω = 20
    at: {what: distortion, omega: 20.0}
    value: 0.0481
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the project's value
    source:
      where: project's measure of the approximation (4.4) at a large ω of the Fig 4.6 range
    kind: derived
  - id: ch4_fig4_6_wdash_b0p5
    target: hirai_fig4_6
    quantity: no-output limit ω_dash (a_L(ω) = b), ideal relay, L = 0, b = 0.5
    at: {what: omega_dash, b: 0.5, L: 0.0}
    value: 34.99
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.6 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_6_wdash_b1
    target: hirai_fig4_6
    quantity: no-output limit ω_dash (a_L(ω) = b), ideal relay, L = 0, b = 1
    at: {what: omega_dash, b: 1.0, L: 0.0}
    value: 24.26
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.6 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_6_wdash_b2
    target: hirai_fig4_6
    quantity: no-output limit ω_dash (a_L(ω) = b), ideal relay, L = 0, b = 2
    at: {what: omega_dash, b: 2.0, L: 0.0}
    value: 16.5
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.6 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_6_zero_b0p5
    target: hirai_fig4_6
    quantity: ω where A_c = 0 (DF self-oscillation), ideal relay, L = 0, b = 0.5
    at: {what: ac_zero, b: 0.5, h: 0.0, L: 0.0}
    value: 21.16
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.6 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_6_zero_b1
    target: hirai_fig4_6
    quantity: ω where A_c = 0 (DF self-oscillation), ideal relay, L = 0, b = 1
    at: {what: ac_zero, b: 1.0, h: 0.0, L: 0.0}
    value: 16.25
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.6 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_6_zero_b2
    target: hirai_fig4_6
    quantity: ω where A_c = 0 (DF self-oscillation), ideal relay, L = 0, b = 2
    at: {what: ac_zero, b: 2.0, h: 0.0, L: 0.0}
    value: 12.17
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.6 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_6_ac_b0_w5
    target: hirai_fig4_6
    quantity: A_c(ω = 5), ideal relay, L = 0, b = 0
    at: {what: A_c, b: 0.0, h: 0.0, L: 0.0, omega: 5.0}
    value: 10.186
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.6 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_6_ac_b0_w10
    target: hirai_fig4_6
    quantity: A_c(ω = 10), ideal relay, L = 0, b = 0
    at: {what: A_c, b: 0.0, h: 0.0, L: 0.0, omega: 10.0}
    value: 3.183
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.6 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_6_ac_b0p5_w5
    target: hirai_fig4_6
    quantity: A_c(ω = 5), ideal relay, L = 0, b = 0.5
    at: {what: A_c, b: 0.5, h: 0.0, L: 0.0, omega: 5.0}
    value: 9.757
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.6 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_6_ac_b0p5_w10
    target: hirai_fig4_6
    quantity: A_c(ω = 10), ideal relay, L = 0, b = 0.5
    at: {what: A_c, b: 0.5, h: 0.0, L: 0.0, omega: 10.0}
    value: 2.59
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.6 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_6_ac_b1_w5
    target: hirai_fig4_6
    quantity: A_c(ω = 5), ideal relay, L = 0, b = 1
    at: {what: A_c, b: 1.0, h: 0.0, L: 0.0, omega: 5.0}
    value: 9.229
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.6 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_6_ac_b1_w10
    target: hirai_fig4_6
    quantity: A_c(ω = 10), ideal relay, L = 0, b = 1
    at: {what: A_c, b: 1.0, h: 0.0, L: 0.0, omega: 10.0}
    value: 1.956
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.6 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_6_ac_b2_w5
    target: hirai_fig4_6
    quantity: A_c(ω = 5), ideal relay, L = 0, b = 2
    at: {what: A_c, b: 2.0, h: 0.0, L: 0.0, omega: 5.0}
    value: 8.044
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.6 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_6_ac_b2_w10
    target: hirai_fig4_6
    quantity: A_c(ω = 10), ideal relay, L = 0, b = 2
    at: {what: A_c, b: 2.0, h: 0.0, L: 0.0, omega: 10.0}
    value: 0.816
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.6 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_6_dash_shrinks
    target: hirai_fig4_6
    quantity: 'the fundamental-harmonic region''s ω-extent (left of the dashed line) narrows and the no-output region widens as b grows: ω_dash decreases along b = 0, 0.5, 1, 2'
    at: {what: limit_decreasing, family: b, b: [0.0, 0.5, 1.0, 2.0], h: 0.0, L: 0.0}
    value: true
    source:
      where: §2.2.1, L1811
      line: 1811
      quote: 第4.6図よりわかるようにバックラッシュの幅が大きくなるに従って基本調波振動の発生領域は減少し、出力を生じない領域がふえることがわかる
    kind: claim
    note: 'reading: the region (above the curve, left of the dashed line) is unbounded upward in A, so its size is read as its ω-extent, the dashed line moving left; at fixed ω < ω_dash the lower boundary A_c also falls as the parameter grows (independent precomputation: A_c(ω = 5) 10.186, 9.757, 9.229, 8.044 for b = 0, 0.5, 1, 2), i.e. the region grows downward there, so an area reading depends on the unprinted plot range (underdetermined)'
  - id: ch4_fig4_6_area_shrinks
    target: hirai_fig4_6
    quantity: area below the A_c curve (subharmonic/almost-periodic region) on the ω grid decreases with b
    at: {what: area_decreasing, family: b, b: [0.0, 0.5, 1.0, 2.0], h: 0.0, L: 0.0, omega: {start: 1.0, stop: 40.0, num: 2000}}
    value: true
    source:
      where: §2.2.1, L1813
      line: 1813
      quote: 曲線の下領域では概周期振動あるいは分数調波振動のような基本調波振動以外の振動が発生するが、この領域はバックラッシュの幅が大きい程減少してゆくことがわかる
    kind: claim
    note: area = ∫ A_c dω from the grid start to min(ω_dash, grid end); predicate fixed before computing
  - id: ch4_fig4_6_sim_above
    target: hirai_fig4_6
    quantity: simulation gives a period-1 response at b = 1, ω = 10, A = 2.6
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.0, A: 2.6, omega: 10.0}
    value: true
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation, Fig 4.6: ω = 10: period-1 for A ≥ 2.4, not for A ≤ 2.3'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_6_sim_below
    target: hirai_fig4_6
    quantity: simulation gives a period-1 response at b = 1, ω = 10, A = 1.5
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.0, A: 1.5, omega: 10.0}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation, Fig 4.6: ω = 10: period-1 for A ≥ 2.4, not for A ≤ 2.3'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_6_sim_near_below
    target: hirai_fig4_6
    quantity: simulation gives a period-1 response at A = 0.95 A_c(DF) (below the author's curve), b = 1, h = 0, L = 0, ω = 10
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.0, omega: 10.0, A_over_Ac: 0.95}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: the DF curve says not period-1; the simulation agrees
  - id: ch4_fig4_6_sim_near_above
    target: hirai_fig4_6
    quantity: simulation gives a period-1 response at A = 1.05 A_c(DF) (above the author's curve), b = 1, h = 0, L = 0, ω = 10
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.0, omega: 10.0, A_over_Ac: 1.05}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: 'the DF curve says period-1; the simulation disagrees: the true boundary lies on the other side of the DF curve here (compare the semi-exact bound in the check note)'
  - id: ch4_fig4_7_wdash_b0p5
    target: hirai_fig4_7
    quantity: no-output limit ω_dash (a_L(ω) = b), relay hysteresis h = 2, L = 0, b = 0.5
    at: {what: omega_dash, b: 0.5, L: 0.0}
    value: 34.99
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.7 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_7_wdash_b1
    target: hirai_fig4_7
    quantity: no-output limit ω_dash (a_L(ω) = b), relay hysteresis h = 2, L = 0, b = 1
    at: {what: omega_dash, b: 1.0, L: 0.0}
    value: 24.26
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.7 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_7_wdash_b2
    target: hirai_fig4_7
    quantity: no-output limit ω_dash (a_L(ω) = b), relay hysteresis h = 2, L = 0, b = 2
    at: {what: omega_dash, b: 2.0, L: 0.0}
    value: 16.5
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.7 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_7_zero_b0
    target: hirai_fig4_7
    quantity: ω where A_c = 0 (DF self-oscillation), relay hysteresis h = 2, L = 0, b = 0
    at: {what: ac_zero, b: 0.0, h: 2.0, L: 0.0}
    value: 16.74
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.7 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_7_zero_b0p5
    target: hirai_fig4_7
    quantity: ω where A_c = 0 (DF self-oscillation), relay hysteresis h = 2, L = 0, b = 0.5
    at: {what: ac_zero, b: 0.5, h: 2.0, L: 0.0}
    value: 13.68
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.7 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_7_zero_b1
    target: hirai_fig4_7
    quantity: ω where A_c = 0 (DF self-oscillation), relay hysteresis h = 2, L = 0, b = 1
    at: {what: ac_zero, b: 1.0, h: 2.0, L: 0.0}
    value: 11.87
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.7 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_7_zero_b2
    target: hirai_fig4_7
    quantity: ω where A_c = 0 (DF self-oscillation), relay hysteresis h = 2, L = 0, b = 2
    at: {what: ac_zero, b: 2.0, h: 2.0, L: 0.0}
    value: 9.69
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.7 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_7_ac_b0_w5
    target: hirai_fig4_7
    quantity: A_c(ω = 5), relay hysteresis h = 2, L = 0, b = 0
    at: {what: A_c, b: 0.0, h: 2.0, L: 0.0, omega: 5.0}
    value: 9.186
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.7 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_7_ac_b0_w10
    target: hirai_fig4_7
    quantity: A_c(ω = 10), relay hysteresis h = 2, L = 0, b = 0
    at: {what: A_c, b: 0.0, h: 2.0, L: 0.0, omega: 10.0}
    value: 2.183
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.7 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_7_ac_b0p5_w5
    target: hirai_fig4_7
    quantity: A_c(ω = 5), relay hysteresis h = 2, L = 0, b = 0.5
    at: {what: A_c, b: 0.5, h: 2.0, L: 0.0, omega: 5.0}
    value: 8.757
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.7 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_7_ac_b0p5_w10
    target: hirai_fig4_7
    quantity: A_c(ω = 10), relay hysteresis h = 2, L = 0, b = 0.5
    at: {what: A_c, b: 0.5, h: 2.0, L: 0.0, omega: 10.0}
    value: 1.59
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.7 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_7_ac_b1_w5
    target: hirai_fig4_7
    quantity: A_c(ω = 5), relay hysteresis h = 2, L = 0, b = 1
    at: {what: A_c, b: 1.0, h: 2.0, L: 0.0, omega: 5.0}
    value: 8.229
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.7 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_7_ac_b1_w10
    target: hirai_fig4_7
    quantity: A_c(ω = 10), relay hysteresis h = 2, L = 0, b = 1
    at: {what: A_c, b: 1.0, h: 2.0, L: 0.0, omega: 10.0}
    value: 0.956
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.7 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_7_ac_b2_w5
    target: hirai_fig4_7
    quantity: A_c(ω = 5), relay hysteresis h = 2, L = 0, b = 2
    at: {what: A_c, b: 2.0, h: 2.0, L: 0.0, omega: 5.0}
    value: 7.044
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.7 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_7_ac_b2_w10
    target: hirai_fig4_7
    quantity: A_c(ω = 10), relay hysteresis h = 2, L = 0, b = 2
    at: {what: A_c, b: 2.0, h: 2.0, L: 0.0, omega: 10.0}
    value: 0.184
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.7 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_7_dash_shrinks
    target: hirai_fig4_7
    quantity: the no-output limit ω_dash moves left as b grows (the region shrinks)
    at: {what: limit_decreasing, family: b, b: [0.0, 0.5, 1.0, 2.0], h: 2.0, L: 0.0}
    value: true
    source:
      where: project's extension to Fig 4.7 of the Fig 4.6 statements L1811 「バックラッシュの幅が大きくなるに従って基本調波振動の発生領域は減少し」 and L1813 「この領域はバックラッシュの幅が大きい程減少してゆく」 (the text states no b- or L-trend for this figure)
    kind: derived
    note: 'derived: not printed for this figure'
  - id: ch4_fig4_7_area_shrinks
    target: hirai_fig4_7
    quantity: area below the A_c curve (subharmonic/almost-periodic region) on the ω grid decreases with b
    at: {what: area_decreasing, family: b, b: [0.0, 0.5, 1.0, 2.0], h: 2.0, L: 0.0, omega: {start: 1.0, stop: 40.0, num: 2000}}
    value: true
    source:
      where: project's extension to Fig 4.7 of the Fig 4.6 statements L1811 「バックラッシュの幅が大きくなるに従って基本調波振動の発生領域は減少し」 and L1813 「この領域はバックラッシュの幅が大きい程減少してゆく」 (the text states no b- or L-trend for this figure)
    kind: derived
    note: 'derived: not printed for this figure'
  - id: ch4_fig4_7_sim_above
    target: hirai_fig4_7
    quantity: simulation gives a period-1 response at b = 1, h = 2, ω = 5, A = 9.5
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.0, A: 9.5, omega: 5.0}
    value: true
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation, Fig 4.7: period-1 at A = 9, not at A = 8'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_7_sim_below
    target: hirai_fig4_7
    quantity: simulation gives a period-1 response at b = 1, h = 2, ω = 5, A = 7.5
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.0, A: 7.5, omega: 5.0}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation, Fig 4.7: period-1 at A = 9, not at A = 8'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_7_sim_near_below
    target: hirai_fig4_7
    quantity: simulation gives a period-1 response at A = 0.95 A_c(DF) (below the author's curve), b = 1, h = 2, L = 0, ω = 5
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.0, omega: 5.0, A_over_Ac: 0.95}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: the DF curve says not period-1; the simulation agrees
  - id: ch4_fig4_7_sim_near_above
    target: hirai_fig4_7
    quantity: simulation gives a period-1 response at A = 1.05 A_c(DF) (above the author's curve), b = 1, h = 2, L = 0, ω = 5
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.0, omega: 5.0, A_over_Ac: 1.05}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: 'the DF curve says period-1; the simulation disagrees: the true boundary lies on the other side of the DF curve here (compare the semi-exact bound in the check note)'
  - id: ch4_fig4_11_wdash_b1
    target: hirai_fig4_11
    quantity: no-output limit ω_dash (a_L(ω) = b), ideal relay, dead time L = 0.2 s, b = 1
    at: {what: omega_dash, b: 1.0, L: 0.2}
    value: 12.51
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.11 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_11_wdash_b0p5
    target: hirai_fig4_11
    quantity: no-output limit ω_dash (a_L(ω) = b), ideal relay, dead time L = 0.2 s, b = 0.5
    at: {what: omega_dash, b: 0.5, L: 0.2}
    value: 13.84
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.11 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_11_wdash_b2
    target: hirai_fig4_11
    quantity: no-output limit ω_dash (a_L(ω) = b), ideal relay, dead time L = 0.2 s, b = 2
    at: {what: omega_dash, b: 2.0, L: 0.2}
    value: 10.62
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.11 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_11_zero_b0
    target: hirai_fig4_11
    quantity: ω where A_c = 0 (DF self-oscillation), ideal relay, dead time L = 0.2 s, b = 0
    at: {what: ac_zero, b: 0.0, h: 0.0, L: 0.2}
    value: 8.6
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.11 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_11_zero_b0p5
    target: hirai_fig4_11
    quantity: ω where A_c = 0 (DF self-oscillation), ideal relay, dead time L = 0.2 s, b = 0.5
    at: {what: ac_zero, b: 0.5, h: 0.0, L: 0.2}
    value: 7.79
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.11 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_11_zero_b1
    target: hirai_fig4_11
    quantity: ω where A_c = 0 (DF self-oscillation), ideal relay, dead time L = 0.2 s, b = 1
    at: {what: ac_zero, b: 1.0, h: 0.0, L: 0.2}
    value: 7.24
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.11 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_11_zero_b2
    target: hirai_fig4_11
    quantity: ω where A_c = 0 (DF self-oscillation), ideal relay, dead time L = 0.2 s, b = 2
    at: {what: ac_zero, b: 2.0, h: 0.0, L: 0.2}
    value: 6.48
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.11 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_11_ac_b0_w5
    target: hirai_fig4_11
    quantity: A_c(ω = 5), ideal relay, dead time L = 0.2 s, b = 0
    at: {what: A_c, b: 0.0, h: 0.0, L: 0.2, omega: 5.0}
    value: 5.702
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.11 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_11_ac_b0_w8
    target: hirai_fig4_11
    quantity: A_c(ω = 8), ideal relay, dead time L = 0.2 s, b = 0
    at: {what: A_c, b: 0.0, h: 0.0, L: 0.2, omega: 8.0}
    value: 0.415
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.11 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_11_ac_b0p5_w5
    target: hirai_fig4_11
    quantity: A_c(ω = 5), ideal relay, dead time L = 0.2 s, b = 0.5
    at: {what: A_c, b: 0.5, h: 0.0, L: 0.2, omega: 5.0}
    value: 5.099
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.11 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_11_ac_b0p5_w8
    target: hirai_fig4_11
    quantity: A_c(ω = 8), ideal relay, dead time L = 0.2 s, b = 0.5
    at: {what: A_c, b: 0.5, h: 0.0, L: 0.2, omega: 8.0}
    value: 0.172
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.11 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_11_ac_b1_w5
    target: hirai_fig4_11
    quantity: A_c(ω = 5), ideal relay, dead time L = 0.2 s, b = 1
    at: {what: A_c, b: 1.0, h: 0.0, L: 0.2, omega: 5.0}
    value: 4.464
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.11 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_11_ac_b1_w8
    target: hirai_fig4_11
    quantity: A_c(ω = 8), ideal relay, dead time L = 0.2 s, b = 1
    at: {what: A_c, b: 1.0, h: 0.0, L: 0.2, omega: 8.0}
    value: 0.632
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.11 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_11_ac_b2_w5
    target: hirai_fig4_11
    quantity: A_c(ω = 5), ideal relay, dead time L = 0.2 s, b = 2
    at: {what: A_c, b: 2.0, h: 0.0, L: 0.2, omega: 5.0}
    value: 3.217
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.11 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_11_ac_b2_w8
    target: hirai_fig4_11
    quantity: A_c(ω = 8), ideal relay, dead time L = 0.2 s, b = 2
    at: {what: A_c, b: 2.0, h: 0.0, L: 0.2, omega: 8.0}
    value: 1.136
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.11 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_11_wdash_b0
    target: hirai_fig4_11
    quantity: dashed line of the b = 0 curve (ω = π/L, L = 0.2)
    at: {what: omega_dash, b: 0.0, L: 0.2}
    value: 15.708
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of π/L
    source:
      where: 'L1937 (b = 0: the dashed line at L = π/ω); arithmetic of the printed (4.14), a_L ∝ √(1 + cos ωL) = 0 at ωL = π'
      line: 1937
      quote: b=0 の場合の破線は L=π/ω で与えられる ω を示す
    kind: derived
    note: 'derived: the printed statement is the arithmetic of the printed formula (4.14) (a_L vanishes at ωL = π), not a result of the model'
  - id: ch4_fig4_11_dash_shrinks
    target: hirai_fig4_11
    quantity: the no-output limit ω_dash moves left as b grows (the region shrinks)
    at: {what: limit_decreasing, family: b, b: [0.0, 0.5, 1.0, 2.0], h: 0.0, L: 0.2}
    value: true
    source:
      where: project's extension to Fig 4.11 of the Fig 4.6 statements L1811 「バックラッシュの幅が大きくなるに従って基本調波振動の発生領域は減少し」 and L1813 「この領域はバックラッシュの幅が大きい程減少してゆく」 (the text states no b- or L-trend for this figure)
    kind: derived
    note: 'derived: not printed for this figure'
  - id: ch4_fig4_11_area_shrinks
    target: hirai_fig4_11
    quantity: area below the A_c curve (subharmonic/almost-periodic region) on the ω grid decreases with b
    at: {what: area_decreasing, family: b, b: [0.0, 0.5, 1.0, 2.0], h: 0.0, L: 0.2, omega: {start: 1.0, stop: 16.0, num: 2000}}
    value: true
    source:
      where: project's extension to Fig 4.11 of the Fig 4.6 statements L1811 「バックラッシュの幅が大きくなるに従って基本調波振動の発生領域は減少し」 and L1813 「この領域はバックラッシュの幅が大きい程減少してゆく」 (the text states no b- or L-trend for this figure)
    kind: derived
    note: 'derived: not printed for this figure'
  - id: ch4_fig4_11_sim_above
    target: hirai_fig4_11
    quantity: simulation gives a period-1 response at b = 1, L = 0.2, ω = 8, A = 1.5
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.2, A: 1.5, omega: 8.0}
    value: true
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation, Fig 4.11: period-1 at A = 0.8 and 1.5, not at A = 0.3'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_11_sim_below
    target: hirai_fig4_11
    quantity: simulation gives a period-1 response at b = 1, L = 0.2, ω = 8, A = 0.3
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.2, A: 0.3, omega: 8.0}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation, Fig 4.11: period-1 at A = 0.8 and 1.5, not at A = 0.3'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_11_sim_near_below
    target: hirai_fig4_11
    quantity: simulation gives a period-1 response at A = 0.95 A_c(DF) (below the author's curve), b = 1, h = 0, L = 0.2, ω = 8
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.2, omega: 8.0, A_over_Ac: 0.95}
    value: true
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: 'the DF curve says not period-1; the simulation disagrees: the true boundary lies on the other side of the DF curve here (compare the semi-exact bound in the check note)'
  - id: ch4_fig4_11_sim_near_above
    target: hirai_fig4_11
    quantity: simulation gives a period-1 response at A = 1.05 A_c(DF) (above the author's curve), b = 1, h = 0, L = 0.2, ω = 8
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.2, omega: 8.0, A_over_Ac: 1.05}
    value: true
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: the DF curve says period-1; the simulation agrees
  - id: ch4_fig4_12_wdash_b0p5
    target: hirai_fig4_12
    quantity: no-output limit ω_dash (a_L(ω) = b), ideal relay, dead time L = 0.1 s, b = 0.5
    at: {what: omega_dash, b: 0.5, L: 0.1}
    value: 22.45
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.12 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_12_wdash_b1
    target: hirai_fig4_12
    quantity: no-output limit ω_dash (a_L(ω) = b), ideal relay, dead time L = 0.1 s, b = 1
    at: {what: omega_dash, b: 1.0, L: 0.1}
    value: 18.41
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.12 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_12_wdash_b2
    target: hirai_fig4_12
    quantity: no-output limit ω_dash (a_L(ω) = b), ideal relay, dead time L = 0.1 s, b = 2
    at: {what: omega_dash, b: 2.0, L: 0.1}
    value: 14.07
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.12 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_12_zero_b0
    target: hirai_fig4_12
    quantity: ω where A_c = 0 (DF self-oscillation), ideal relay, dead time L = 0.1 s, b = 0
    at: {what: ac_zero, b: 0.0, h: 0.0, L: 0.1}
    value: 13.07
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.12 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_12_zero_b0p5
    target: hirai_fig4_12
    quantity: ω where A_c = 0 (DF self-oscillation), ideal relay, dead time L = 0.1 s, b = 0.5
    at: {what: ac_zero, b: 0.5, h: 0.0, L: 0.1}
    value: 11.08
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.12 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_12_zero_b1
    target: hirai_fig4_12
    quantity: ω where A_c = 0 (DF self-oscillation), ideal relay, dead time L = 0.1 s, b = 1
    at: {what: ac_zero, b: 1.0, h: 0.0, L: 0.1}
    value: 9.96
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.12 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_12_zero_b2
    target: hirai_fig4_12
    quantity: ω where A_c = 0 (DF self-oscillation), ideal relay, dead time L = 0.1 s, b = 2
    at: {what: ac_zero, b: 2.0, h: 0.0, L: 0.1}
    value: 8.52
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.12 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_12_ac_b0_w5
    target: hirai_fig4_12
    quantity: A_c(ω = 5), ideal relay, dead time L = 0.1 s, b = 0
    at: {what: A_c, b: 0.0, h: 0.0, L: 0.1, omega: 5.0}
    value: 8.342
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.12 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_12_ac_b0_w10
    target: hirai_fig4_12
    quantity: A_c(ω = 10), ideal relay, dead time L = 0.1 s, b = 0
    at: {what: A_c, b: 0.0, h: 0.0, L: 0.1, omega: 10.0}
    value: 1.112
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.12 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_12_ac_b0p5_w5
    target: hirai_fig4_12
    quantity: A_c(ω = 5), ideal relay, dead time L = 0.1 s, b = 0.5
    at: {what: A_c, b: 0.5, h: 0.0, L: 0.1, omega: 5.0}
    value: 7.809
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.12 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_12_ac_b0p5_w10
    target: hirai_fig4_12
    quantity: A_c(ω = 10), ideal relay, dead time L = 0.1 s, b = 0.5
    at: {what: A_c, b: 0.5, h: 0.0, L: 0.1, omega: 10.0}
    value: 0.497
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.12 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_12_ac_b1_w5
    target: hirai_fig4_12
    quantity: A_c(ω = 5), ideal relay, dead time L = 0.1 s, b = 1
    at: {what: A_c, b: 1.0, h: 0.0, L: 0.1, omega: 5.0}
    value: 7.208
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.12 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_12_ac_b1_w10
    target: hirai_fig4_12
    quantity: A_c(ω = 10), ideal relay, dead time L = 0.1 s, b = 1
    at: {what: A_c, b: 1.0, h: 0.0, L: 0.1, omega: 10.0}
    value: 0.022
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.12 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_12_ac_b2_w5
    target: hirai_fig4_12
    quantity: A_c(ω = 5), ideal relay, dead time L = 0.1 s, b = 2
    at: {what: A_c, b: 2.0, h: 0.0, L: 0.1, omega: 5.0}
    value: 5.946
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.12 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_12_ac_b2_w10
    target: hirai_fig4_12
    quantity: A_c(ω = 10), ideal relay, dead time L = 0.1 s, b = 2
    at: {what: A_c, b: 2.0, h: 0.0, L: 0.1, omega: 10.0}
    value: 0.659
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.12 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_12_wdash_b0
    target: hirai_fig4_12
    quantity: dashed line of the b = 0 curve (ω = π/L, L = 0.1)
    at: {what: omega_dash, b: 0.0, L: 0.1}
    value: 31.416
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of π/L
    source:
      where: 'L1937 (b = 0: the dashed line at L = π/ω); arithmetic of the printed (4.14), a_L ∝ √(1 + cos ωL) = 0 at ωL = π'
      line: 1937
      quote: b=0 の場合の破線は L=π/ω で与えられる ω を示す
    kind: derived
    note: 'derived: the printed statement is the arithmetic of the printed formula (4.14) (a_L vanishes at ωL = π), not a result of the model'
  - id: ch4_fig4_12_dash_shrinks
    target: hirai_fig4_12
    quantity: the no-output limit ω_dash moves left as b grows (the region shrinks)
    at: {what: limit_decreasing, family: b, b: [0.0, 0.5, 1.0, 2.0], h: 0.0, L: 0.1}
    value: true
    source:
      where: project's extension to Fig 4.12 of the Fig 4.6 statements L1811 「バックラッシュの幅が大きくなるに従って基本調波振動の発生領域は減少し」 and L1813 「この領域はバックラッシュの幅が大きい程減少してゆく」 (the text states no b- or L-trend for this figure)
    kind: derived
    note: 'derived: not printed for this figure'
  - id: ch4_fig4_12_area_shrinks
    target: hirai_fig4_12
    quantity: area below the A_c curve (subharmonic/almost-periodic region) on the ω grid decreases with b
    at: {what: area_decreasing, family: b, b: [0.0, 0.5, 1.0, 2.0], h: 0.0, L: 0.1, omega: {start: 1.0, stop: 32.0, num: 2000}}
    value: true
    source:
      where: project's extension to Fig 4.12 of the Fig 4.6 statements L1811 「バックラッシュの幅が大きくなるに従って基本調波振動の発生領域は減少し」 and L1813 「この領域はバックラッシュの幅が大きい程減少してゆく」 (the text states no b- or L-trend for this figure)
    kind: derived
    note: 'derived: not printed for this figure'
  - id: ch4_fig4_12_sim_above
    target: hirai_fig4_12
    quantity: simulation gives a period-1 response at b = 1, L = 0.1, ω = 12, A = 2.0
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.1, A: 2.0, omega: 12.0}
    value: true
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation: A_c = 0.635, semi-exact 0.691'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_12_sim_below
    target: hirai_fig4_12
    quantity: simulation gives a period-1 response at b = 1, L = 0.1, ω = 12, A = 0.3
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.1, A: 0.3, omega: 12.0}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation: A_c = 0.635, semi-exact 0.691'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_12_sim_near_below
    target: hirai_fig4_12
    quantity: simulation gives a period-1 response at A = 0.95 A_c(DF) (below the author's curve), b = 1, h = 0, L = 0.1, ω = 12
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.1, omega: 12.0, A_over_Ac: 0.95}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: the DF curve says not period-1; the simulation agrees
  - id: ch4_fig4_12_sim_near_above
    target: hirai_fig4_12
    quantity: simulation gives a period-1 response at A = 1.05 A_c(DF) (above the author's curve), b = 1, h = 0, L = 0.1, ω = 12
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.1, omega: 12.0, A_over_Ac: 1.05}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: 'the DF curve says period-1; the simulation disagrees: the true boundary lies on the other side of the DF curve here (compare the semi-exact bound in the check note)'
  - id: ch4_fig4_14_wdash_b0p5
    target: hirai_fig4_14
    quantity: no-output limit ω_dash (a_L(ω) = b), hysteresis h = 2 (assumed), dead time L = 0.1 s, b = 0.5
    at: {what: omega_dash, b: 0.5, L: 0.1}
    value: 22.45
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.14 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_14_wdash_b1
    target: hirai_fig4_14
    quantity: no-output limit ω_dash (a_L(ω) = b), hysteresis h = 2 (assumed), dead time L = 0.1 s, b = 1
    at: {what: omega_dash, b: 1.0, L: 0.1}
    value: 18.41
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.14 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_14_wdash_b2
    target: hirai_fig4_14
    quantity: no-output limit ω_dash (a_L(ω) = b), hysteresis h = 2 (assumed), dead time L = 0.1 s, b = 2
    at: {what: omega_dash, b: 2.0, L: 0.1}
    value: 14.07
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.14 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_14_zero_b0
    target: hirai_fig4_14
    quantity: ω where A_c = 0 (DF self-oscillation), hysteresis h = 2 (assumed), dead time L = 0.1 s, b = 0
    at: {what: ac_zero, b: 0.0, h: 2.0, L: 0.1}
    value: 10.2
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.14 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_14_zero_b0p5
    target: hirai_fig4_14
    quantity: ω where A_c = 0 (DF self-oscillation), hysteresis h = 2 (assumed), dead time L = 0.1 s, b = 0.5
    at: {what: ac_zero, b: 0.5, h: 2.0, L: 0.1}
    value: 9.21
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.14 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_14_zero_b1
    target: hirai_fig4_14
    quantity: ω where A_c = 0 (DF self-oscillation), hysteresis h = 2 (assumed), dead time L = 0.1 s, b = 1
    at: {what: ac_zero, b: 1.0, h: 2.0, L: 0.1}
    value: 8.49
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.14 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_14_zero_b2
    target: hirai_fig4_14
    quantity: ω where A_c = 0 (DF self-oscillation), hysteresis h = 2 (assumed), dead time L = 0.1 s, b = 2
    at: {what: ac_zero, b: 2.0, h: 2.0, L: 0.1}
    value: 7.44
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.14 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_14_ac_b0_w5
    target: hirai_fig4_14
    quantity: A_c(ω = 5), hysteresis h = 2 (assumed), dead time L = 0.1 s, b = 0
    at: {what: A_c, b: 0.0, h: 2.0, L: 0.1, omega: 5.0}
    value: 7.342
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.14 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_14_ac_b0_w8
    target: hirai_fig4_14
    quantity: A_c(ω = 8), hysteresis h = 2 (assumed), dead time L = 0.1 s, b = 0
    at: {what: A_c, b: 0.0, h: 2.0, L: 0.1, omega: 8.0}
    value: 1.724
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.14 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_14_ac_b0p5_w5
    target: hirai_fig4_14
    quantity: A_c(ω = 5), hysteresis h = 2 (assumed), dead time L = 0.1 s, b = 0.5
    at: {what: A_c, b: 0.5, h: 2.0, L: 0.1, omega: 5.0}
    value: 6.809
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.14 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_14_ac_b0p5_w8
    target: hirai_fig4_14
    quantity: A_c(ω = 8), hysteresis h = 2 (assumed), dead time L = 0.1 s, b = 0.5
    at: {what: A_c, b: 0.5, h: 2.0, L: 0.1, omega: 8.0}
    value: 1.097
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.14 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_14_ac_b1_w5
    target: hirai_fig4_14
    quantity: A_c(ω = 5), hysteresis h = 2 (assumed), dead time L = 0.1 s, b = 1
    at: {what: A_c, b: 1.0, h: 2.0, L: 0.1, omega: 5.0}
    value: 6.208
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.14 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_14_ac_b1_w8
    target: hirai_fig4_14
    quantity: A_c(ω = 8), hysteresis h = 2 (assumed), dead time L = 0.1 s, b = 1
    at: {what: A_c, b: 1.0, h: 2.0, L: 0.1, omega: 8.0}
    value: 0.481
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.14 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_14_ac_b2_w5
    target: hirai_fig4_14
    quantity: A_c(ω = 5), hysteresis h = 2 (assumed), dead time L = 0.1 s, b = 2
    at: {what: A_c, b: 2.0, h: 2.0, L: 0.1, omega: 5.0}
    value: 4.946
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.14 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_14_ac_b2_w8
    target: hirai_fig4_14
    quantity: A_c(ω = 8), hysteresis h = 2 (assumed), dead time L = 0.1 s, b = 2
    at: {what: A_c, b: 2.0, h: 2.0, L: 0.1, omega: 8.0}
    value: 0.581
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.14 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_14_wdash_b0
    target: hirai_fig4_14
    quantity: dashed line of the b = 0 curve (ω = π/L, L = 0.1)
    at: {what: omega_dash, b: 0.0, L: 0.1}
    value: 31.416
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of π/L
    source:
      where: 'L1937 (b = 0: the dashed line at L = π/ω); arithmetic of the printed (4.14), a_L ∝ √(1 + cos ωL) = 0 at ωL = π'
      line: 1937
      quote: b=0 の場合の破線は L=π/ω で与えられる ω を示す
    kind: derived
    note: 'derived: the printed statement is the arithmetic of the printed formula (4.14) (a_L vanishes at ωL = π), not a result of the model'
  - id: ch4_fig4_14_dash_shrinks
    target: hirai_fig4_14
    quantity: the no-output limit ω_dash moves left as b grows (the region shrinks)
    at: {what: limit_decreasing, family: b, b: [0.0, 0.5, 1.0, 2.0], h: 2.0, L: 0.1}
    value: true
    source:
      where: project's extension to Fig 4.14 of the Fig 4.6 statements L1811 「バックラッシュの幅が大きくなるに従って基本調波振動の発生領域は減少し」 and L1813 「この領域はバックラッシュの幅が大きい程減少してゆく」 (the text states no b- or L-trend for this figure)
    kind: derived
    note: 'derived: not printed for this figure'
  - id: ch4_fig4_14_area_shrinks
    target: hirai_fig4_14
    quantity: area below the A_c curve (subharmonic/almost-periodic region) on the ω grid decreases with b
    at: {what: area_decreasing, family: b, b: [0.0, 0.5, 1.0, 2.0], h: 2.0, L: 0.1, omega: {start: 1.0, stop: 32.0, num: 2000}}
    value: true
    source:
      where: project's extension to Fig 4.14 of the Fig 4.6 statements L1811 「バックラッシュの幅が大きくなるに従って基本調波振動の発生領域は減少し」 and L1813 「この領域はバックラッシュの幅が大きい程減少してゆく」 (the text states no b- or L-trend for this figure)
    kind: derived
    note: 'derived: not printed for this figure'
  - id: ch4_fig4_14_sim_above
    target: hirai_fig4_14
    quantity: simulation gives a period-1 response at b = 1, h = 2, L = 0.1, ω = 5, A = 8
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.1, A: 8.0, omega: 5.0}
    value: true
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation: A_c = 6.21, semi-exact 6.24'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_14_sim_below
    target: hirai_fig4_14
    quantity: simulation gives a period-1 response at b = 1, h = 2, L = 0.1, ω = 5, A = 4
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.1, A: 4.0, omega: 5.0}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation: A_c = 6.21, semi-exact 6.24'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_14_sim_near_below
    target: hirai_fig4_14
    quantity: simulation gives a period-1 response at A = 0.95 A_c(DF) (below the author's curve), b = 1, h = 2, L = 0.1, ω = 5
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.1, omega: 5.0, A_over_Ac: 0.95}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: the DF curve says not period-1; the simulation agrees
  - id: ch4_fig4_14_sim_near_above
    target: hirai_fig4_14
    quantity: simulation gives a period-1 response at A = 1.05 A_c(DF) (above the author's curve), b = 1, h = 2, L = 0.1, ω = 5
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.1, omega: 5.0, A_over_Ac: 1.05}
    value: true
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: the DF curve says period-1; the simulation agrees
  - id: ch4_fig4_15_wdash_b0p5
    target: hirai_fig4_15
    quantity: no-output limit ω_dash (a_L(ω) = b), hysteresis h = 2 (assumed), dead time L = 0.2 s, b = 0.5
    at: {what: omega_dash, b: 0.5, L: 0.2}
    value: 13.84
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.15 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_15_wdash_b1
    target: hirai_fig4_15
    quantity: no-output limit ω_dash (a_L(ω) = b), hysteresis h = 2 (assumed), dead time L = 0.2 s, b = 1
    at: {what: omega_dash, b: 1.0, L: 0.2}
    value: 12.51
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.15 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_15_wdash_b2
    target: hirai_fig4_15
    quantity: no-output limit ω_dash (a_L(ω) = b), hysteresis h = 2 (assumed), dead time L = 0.2 s, b = 2
    at: {what: omega_dash, b: 2.0, L: 0.2}
    value: 10.62
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.15 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_15_zero_b0
    target: hirai_fig4_15
    quantity: ω where A_c = 0 (DF self-oscillation), hysteresis h = 2 (assumed), dead time L = 0.2 s, b = 0
    at: {what: ac_zero, b: 0.0, h: 2.0, L: 0.2}
    value: 7.38
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.15 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_15_zero_b0p5
    target: hirai_fig4_15
    quantity: ω where A_c = 0 (DF self-oscillation), hysteresis h = 2 (assumed), dead time L = 0.2 s, b = 0.5
    at: {what: ac_zero, b: 0.5, h: 2.0, L: 0.2}
    value: 6.88
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.15 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_15_zero_b1
    target: hirai_fig4_15
    quantity: ω where A_c = 0 (DF self-oscillation), hysteresis h = 2 (assumed), dead time L = 0.2 s, b = 1
    at: {what: ac_zero, b: 1.0, h: 2.0, L: 0.2}
    value: 6.49
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.15 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_15_zero_b2
    target: hirai_fig4_15
    quantity: ω where A_c = 0 (DF self-oscillation), hysteresis h = 2 (assumed), dead time L = 0.2 s, b = 2
    at: {what: ac_zero, b: 2.0, h: 2.0, L: 0.2}
    value: 5.88
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.15 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_15_ac_b0_w5
    target: hirai_fig4_15
    quantity: A_c(ω = 5), hysteresis h = 2 (assumed), dead time L = 0.2 s, b = 0
    at: {what: A_c, b: 0.0, h: 2.0, L: 0.2, omega: 5.0}
    value: 4.702
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.15 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_15_ac_b0_w8
    target: hirai_fig4_15
    quantity: A_c(ω = 8), hysteresis h = 2 (assumed), dead time L = 0.2 s, b = 0
    at: {what: A_c, b: 0.0, h: 2.0, L: 0.2, omega: 8.0}
    value: 0.585
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.15 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_15_ac_b0p5_w5
    target: hirai_fig4_15
    quantity: A_c(ω = 5), hysteresis h = 2 (assumed), dead time L = 0.2 s, b = 0.5
    at: {what: A_c, b: 0.5, h: 2.0, L: 0.2, omega: 5.0}
    value: 4.099
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.15 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_15_ac_b0p5_w8
    target: hirai_fig4_15
    quantity: A_c(ω = 8), hysteresis h = 2 (assumed), dead time L = 0.2 s, b = 0.5
    at: {what: A_c, b: 0.5, h: 2.0, L: 0.2, omega: 8.0}
    value: 1.172
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.15 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_15_ac_b1_w5
    target: hirai_fig4_15
    quantity: A_c(ω = 5), hysteresis h = 2 (assumed), dead time L = 0.2 s, b = 1
    at: {what: A_c, b: 1.0, h: 2.0, L: 0.2, omega: 5.0}
    value: 3.464
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.15 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_15_ac_b1_w8
    target: hirai_fig4_15
    quantity: A_c(ω = 8), hysteresis h = 2 (assumed), dead time L = 0.2 s, b = 1
    at: {what: A_c, b: 1.0, h: 2.0, L: 0.2, omega: 8.0}
    value: 1.632
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.15 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_15_ac_b2_w5
    target: hirai_fig4_15
    quantity: A_c(ω = 5), hysteresis h = 2 (assumed), dead time L = 0.2 s, b = 2
    at: {what: A_c, b: 2.0, h: 2.0, L: 0.2, omega: 5.0}
    value: 2.217
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.15 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_15_ac_b2_w8
    target: hirai_fig4_15
    quantity: A_c(ω = 8), hysteresis h = 2 (assumed), dead time L = 0.2 s, b = 2
    at: {what: A_c, b: 2.0, h: 2.0, L: 0.2, omega: 8.0}
    value: 2.136
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.15 (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_15_wdash_b0
    target: hirai_fig4_15
    quantity: dashed line of the b = 0 curve (ω = π/L, L = 0.2)
    at: {what: omega_dash, b: 0.0, L: 0.2}
    value: 15.708
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of π/L
    source:
      where: 'L1937 (b = 0: the dashed line at L = π/ω); arithmetic of the printed (4.14), a_L ∝ √(1 + cos ωL) = 0 at ωL = π'
      line: 1937
      quote: b=0 の場合の破線は L=π/ω で与えられる ω を示す
    kind: derived
    note: 'derived: the printed statement is the arithmetic of the printed formula (4.14) (a_L vanishes at ωL = π), not a result of the model'
  - id: ch4_fig4_15_dash_shrinks
    target: hirai_fig4_15
    quantity: the no-output limit ω_dash moves left as b grows (the region shrinks)
    at: {what: limit_decreasing, family: b, b: [0.0, 0.5, 1.0, 2.0], h: 2.0, L: 0.2}
    value: true
    source:
      where: project's extension to Fig 4.15 of the Fig 4.6 statements L1811 「バックラッシュの幅が大きくなるに従って基本調波振動の発生領域は減少し」 and L1813 「この領域はバックラッシュの幅が大きい程減少してゆく」 (the text states no b- or L-trend for this figure)
    kind: derived
    note: 'derived: not printed for this figure'
  - id: ch4_fig4_15_area_shrinks
    target: hirai_fig4_15
    quantity: area below the A_c curve (subharmonic/almost-periodic region) on the ω grid decreases with b
    at: {what: area_decreasing, family: b, b: [0.0, 0.5, 1.0, 2.0], h: 2.0, L: 0.2, omega: {start: 1.0, stop: 16.0, num: 2000}}
    value: true
    source:
      where: project's extension to Fig 4.15 of the Fig 4.6 statements L1811 「バックラッシュの幅が大きくなるに従って基本調波振動の発生領域は減少し」 and L1813 「この領域はバックラッシュの幅が大きい程減少してゆく」 (the text states no b- or L-trend for this figure)
    kind: derived
    note: 'derived: not printed for this figure'
  - id: ch4_fig4_15_sim_above
    target: hirai_fig4_15
    quantity: simulation gives a period-1 response at b = 1, h = 2, L = 0.2, ω = 5, A = 5
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.2, A: 5.0, omega: 5.0}
    value: true
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation: A_c = 3.46, semi-exact 3.79'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_15_sim_below
    target: hirai_fig4_15
    quantity: simulation gives a period-1 response at b = 1, h = 2, L = 0.2, ω = 5, A = 2
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.2, A: 2.0, omega: 5.0}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation: A_c = 3.46, semi-exact 3.79'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_15_sim_near_below
    target: hirai_fig4_15
    quantity: simulation gives a period-1 response at A = 0.95 A_c(DF) (below the author's curve), b = 1, h = 2, L = 0.2, ω = 5
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.2, omega: 5.0, A_over_Ac: 0.95}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: the DF curve says not period-1; the simulation agrees
  - id: ch4_fig4_15_sim_near_above
    target: hirai_fig4_15
    quantity: simulation gives a period-1 response at A = 1.05 A_c(DF) (above the author's curve), b = 1, h = 2, L = 0.2, ω = 5
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.2, omega: 5.0, A_over_Ac: 1.05}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: 'the DF curve says period-1; the simulation disagrees: the true boundary lies on the other side of the DF curve here (compare the semi-exact bound in the check note)'
  - id: ch4_fig4_13_wdash_l0p1
    target: hirai_fig4_13
    quantity: no-output limit ω_dash (a_L(ω) = b), ideal relay, b = 1, family L, L = 0.1
    at: {what: omega_dash, b: 1.0, L: 0.1}
    value: 18.41
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.6/4.12/4.11: b = 1 rows (Fig 4.13 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_13_wdash_l0p2
    target: hirai_fig4_13
    quantity: no-output limit ω_dash (a_L(ω) = b), ideal relay, b = 1, family L, L = 0.2
    at: {what: omega_dash, b: 1.0, L: 0.2}
    value: 12.51
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.6/4.12/4.11: b = 1 rows (Fig 4.13 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_13_wdash_l0
    target: hirai_fig4_13
    quantity: no-output limit ω_dash (a_L(ω) = b), ideal relay, b = 1, family L, L = 0
    at: {what: omega_dash, b: 1.0, L: 0.0}
    value: 24.26
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.6/4.12/4.11: b = 1 rows (Fig 4.13 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_13_zero_l0
    target: hirai_fig4_13
    quantity: ω where A_c = 0 (DF self-oscillation), ideal relay, b = 1, family L, L = 0
    at: {what: ac_zero, b: 1.0, h: 0.0, L: 0.0}
    value: 16.25
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.6/4.12/4.11: b = 1 rows (Fig 4.13 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_13_zero_l0p1
    target: hirai_fig4_13
    quantity: ω where A_c = 0 (DF self-oscillation), ideal relay, b = 1, family L, L = 0.1
    at: {what: ac_zero, b: 1.0, h: 0.0, L: 0.1}
    value: 9.96
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.6/4.12/4.11: b = 1 rows (Fig 4.13 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_13_zero_l0p2
    target: hirai_fig4_13
    quantity: ω where A_c = 0 (DF self-oscillation), ideal relay, b = 1, family L, L = 0.2
    at: {what: ac_zero, b: 1.0, h: 0.0, L: 0.2}
    value: 7.24
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.6/4.12/4.11: b = 1 rows (Fig 4.13 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_13_ac_l0_w5
    target: hirai_fig4_13
    quantity: A_c(ω = 5), ideal relay, b = 1, family L, L = 0
    at: {what: A_c, b: 1.0, h: 0.0, L: 0.0, omega: 5.0}
    value: 9.229
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.6/4.12/4.11: b = 1 rows (Fig 4.13 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_13_ac_l0p1_w5
    target: hirai_fig4_13
    quantity: A_c(ω = 5), ideal relay, b = 1, family L, L = 0.1
    at: {what: A_c, b: 1.0, h: 0.0, L: 0.1, omega: 5.0}
    value: 7.208
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.6/4.12/4.11: b = 1 rows (Fig 4.13 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_13_ac_l0p2_w5
    target: hirai_fig4_13
    quantity: A_c(ω = 5), ideal relay, b = 1, family L, L = 0.2
    at: {what: A_c, b: 1.0, h: 0.0, L: 0.2, omega: 5.0}
    value: 4.464
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.6/4.12/4.11: b = 1 rows (Fig 4.13 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_13_dash_shrinks
    target: hirai_fig4_13
    quantity: 'the fundamental-harmonic region''s ω-extent (left of the dashed line) narrows as L grows: ω_dash decreases along L = 0, 0.05, 0.1, 0.2 (b = 1)'
    at: {what: limit_decreasing, family: L, L: [0.0, 0.05, 0.1, 0.2], b: 1.0, h: 0.0}
    value: true
    source:
      where: §3.2.1, L1949
      line: 1949
      quote: 第4.13図からわかるようにむだ時間がふえれば基本調波振動の発生領域が減少することがわかる
    kind: claim
    note: 'reading: the region (above the curve, left of the dashed line) is unbounded upward in A, so its size is read as its ω-extent, the dashed line moving left; at fixed ω < ω_dash the lower boundary A_c also falls as the parameter grows (independent precomputation: A_c(ω = 5) 9.229, 7.208, 4.464 for L = 0, 0.1, 0.2), i.e. the region grows downward there, so an area reading depends on the unprinted plot range (underdetermined)'
  - id: ch4_fig4_13_sim_above
    target: hirai_fig4_13
    quantity: simulation gives a period-1 response at b = 1, L = 0.05, ω = 5, A = 10
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.05, A: 10.0, omega: 5.0}
    value: true
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation: A_c = 8.34, semi-exact 8.48'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_13_sim_below
    target: hirai_fig4_13
    quantity: simulation gives a period-1 response at b = 1, L = 0.05, ω = 5, A = 5
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.05, A: 5.0, omega: 5.0}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation: A_c = 8.34, semi-exact 8.48'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_13_sim_near_below
    target: hirai_fig4_13
    quantity: simulation gives a period-1 response at A = 0.95 A_c(DF) (below the author's curve), b = 1, h = 0, L = 0.05, ω = 5
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.05, omega: 5.0, A_over_Ac: 0.95}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: the DF curve says not period-1; the simulation agrees
  - id: ch4_fig4_13_sim_near_above
    target: hirai_fig4_13
    quantity: simulation gives a period-1 response at A = 1.05 A_c(DF) (above the author's curve), b = 1, h = 0, L = 0.05, ω = 5
    at: {what: period_one, b: 1.0, h: 0.0, L: 0.05, omega: 5.0, A_over_Ac: 1.05}
    value: true
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: the DF curve says period-1; the simulation agrees
  - id: ch4_fig4_16_wdash_l0p1
    target: hirai_fig4_16
    quantity: no-output limit ω_dash (a_L(ω) = b), hysteresis h = 2, b = 1, family L, L = 0.1
    at: {what: omega_dash, b: 1.0, L: 0.1}
    value: 18.41
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.7/4.14/4.15: b = 1 rows (Fig 4.16 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_16_wdash_l0p2
    target: hirai_fig4_16
    quantity: no-output limit ω_dash (a_L(ω) = b), hysteresis h = 2, b = 1, family L, L = 0.2
    at: {what: omega_dash, b: 1.0, L: 0.2}
    value: 12.51
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.7/4.14/4.15: b = 1 rows (Fig 4.16 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_16_wdash_l0
    target: hirai_fig4_16
    quantity: no-output limit ω_dash (a_L(ω) = b), hysteresis h = 2, b = 1, family L, L = 0
    at: {what: omega_dash, b: 1.0, L: 0.0}
    value: 24.26
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.7/4.14/4.15: b = 1 rows (Fig 4.16 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0); dashed line, L1807–1809 「この限界を第4.6図の破線で示した」'
    kind: derived
  - id: ch4_fig4_16_zero_l0
    target: hirai_fig4_16
    quantity: ω where A_c = 0 (DF self-oscillation), hysteresis h = 2, b = 1, family L, L = 0
    at: {what: ac_zero, b: 1.0, h: 2.0, L: 0.0}
    value: 11.87
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.7/4.14/4.15: b = 1 rows (Fig 4.16 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_16_zero_l0p1
    target: hirai_fig4_16
    quantity: ω where A_c = 0 (DF self-oscillation), hysteresis h = 2, b = 1, family L, L = 0.1
    at: {what: ac_zero, b: 1.0, h: 2.0, L: 0.1}
    value: 8.49
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.7/4.14/4.15: b = 1 rows (Fig 4.16 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_16_zero_l0p2
    target: hirai_fig4_16
    quantity: ω where A_c = 0 (DF self-oscillation), hysteresis h = 2, b = 1, family L, L = 0.2
    at: {what: ac_zero, b: 1.0, h: 2.0, L: 0.2}
    value: 6.49
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.7/4.14/4.15: b = 1 rows (Fig 4.16 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_16_ac_l0_w5
    target: hirai_fig4_16
    quantity: A_c(ω = 5), hysteresis h = 2, b = 1, family L, L = 0
    at: {what: A_c, b: 1.0, h: 2.0, L: 0.0, omega: 5.0}
    value: 8.229
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.7/4.14/4.15: b = 1 rows (Fig 4.16 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_16_ac_l0p1_w5
    target: hirai_fig4_16
    quantity: A_c(ω = 5), hysteresis h = 2, b = 1, family L, L = 0.1
    at: {what: A_c, b: 1.0, h: 2.0, L: 0.1, omega: 5.0}
    value: 6.208
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.7/4.14/4.15: b = 1 rows (Fig 4.16 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_16_ac_l0p2_w5
    target: hirai_fig4_16
    quantity: A_c(ω = 5), hysteresis h = 2, b = 1, family L, L = 0.2
    at: {what: A_c, b: 1.0, h: 2.0, L: 0.2, omega: 5.0}
    value: 3.464
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Figs 4.7/4.14/4.15: b = 1 rows (Fig 4.16 reuses them) (interpretation: A_c = distance from J to the half-line Im = −h/2, Re < 0)'
    kind: derived
  - id: ch4_fig4_16_dash_shrinks
    target: hirai_fig4_16
    quantity: the no-output limit ω_dash moves left as L grows (the region shrinks)
    at: {what: limit_decreasing, family: L, L: [0.0, 0.05, 0.1, 0.2], b: 1.0, h: 2.0}
    value: true
    source:
      where: project's extension to Fig 4.16 of L1949 「むだ時間がふえれば基本調波振動の発生領域が減少する」 (L1981 「基本調波振動発生領域に対するむだ時間の影響をみれば第4.16図を得る」 only says that Fig 4.16 shows the effect of the dead time, without a trend)
    kind: derived
    note: 'derived: not printed for this figure'
  - id: ch4_fig4_16_sim_above
    target: hirai_fig4_16
    quantity: simulation gives a period-1 response at b = 1, h = 2, L = 0.05, ω = 5, A = 9
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.05, A: 9.0, omega: 5.0}
    value: true
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation: A_c = 7.34, semi-exact 7.48'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_16_sim_below
    target: hirai_fig4_16
    quantity: simulation gives a period-1 response at b = 1, h = 2, L = 0.05, ω = 5, A = 4
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.05, A: 4.0, omega: 5.0}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); the point was chosen before simulating from the simulated brackets of the independent precomputation or, where it has none, at >= 1.15x the larger of A_c (DF) and the semi-exact bound |z(T)-b-h/2| (above) or <= 0.65x the smaller (below)'
    source:
      where: 'the forced period-1 simulation test (40 input periods discarded, next 10 checked); independent precomputation: A_c = 7.34, semi-exact 7.48'
    kind: derived
    note: points far from the boundary (>= 1.15x / <= 0.65x, chosen before simulating); the band within ±10 % of the DF curve is tested by the sim_near_* entries
  - id: ch4_fig4_16_sim_near_below
    target: hirai_fig4_16
    quantity: simulation gives a period-1 response at A = 0.95 A_c(DF) (below the author's curve), b = 1, h = 2, L = 0.05, ω = 5
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.05, omega: 5.0, A_over_Ac: 0.95}
    value: false
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: the DF curve says not period-1; the simulation agrees
  - id: ch4_fig4_16_sim_near_above
    target: hirai_fig4_16
    quantity: simulation gives a period-1 response at A = 1.05 A_c(DF) (above the author's curve), b = 1, h = 2, L = 0.05, ω = 5
    at: {what: period_one, b: 1.0, h: 2.0, L: 0.05, omega: 5.0, A_over_Ac: 1.05}
    value: true
    tolerance_reason: 'period-1 test of the forced simulation (40 input periods discarded, next 10: exactly 20 switchings in two phase clusters of spread < 0.01 period); A fixed at ±5 % of the DF curve A_c before simulating; the value is what the simulation gave (method comparison)'
    source:
      where: 'method comparison (the exact method against the author''s approximate one): the author''s DF region boundary (curve, L1795-1809 「(4.8)式で与えられる領域」) against the simulated loop near the curve'
    kind: derived
    note: the DF curve says period-1; the simulation agrees
  - id: ch4_fig4_8_b1h0_df
    target: hirai_fig4_8
    quantity: ω0 (DF) at b = 1, h = 0 vs the printed value
    at: {what: omega0_df, b: 1.0, h: 0.0, L: 0.0}
    value: 15.8
    tolerance: {abs: 0.05}
    tolerance_reason: 'a value the author read from the DF construction (Fig 4.20), compared at half a unit of its last printed digit with the same method (DF)'
    source:
      where: §4.1, L2066 (the Fig 4.20 value, stated to equal the ω0 of Fig 4.8)
      line: 2066
      quote: ω = 15.8, a = 2.15 となり、夫々自励振動角周波数および振幅を与える。これは第4.8図で与えられる自励振動角周波数 ω_0
      paraphrase: ω = 15.8 and a = 2.15 are the self-oscillation frequency and amplitude; this agrees with the ω0 of Fig 4.8
    kind: text
    expect: discrepancy
    explanation: 'the describing function (the author''s method) gives ω0 = 16.246 at b = 1, h = 0, 0.446 (2.8 %) above the printed 15.8, beyond half a unit (0.05). Likely cause: a graphical reading of the Fig 4.20 intersection, where the amplitude locus runs almost parallel to the real axis. The exact periodic solution, 16.870 (derived method comparison ch4_fig4_8_b1h0_exact), is further away still'
  - id: ch4_fig4_8_b1h0_exact
    target: hirai_fig4_8
    quantity: exact periodic-solution ω0 at b = 1, h = 0 (method comparison with the DF value 16.246 and the printed 15.8)
    at: {what: omega0_exact, b: 1.0, h: 0.0, L: 0.0}
    value: 16.87
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation (16.87)
    source:
      where: 'exact periodic solution of the relay-backlash loop; independent precomputation, Fig 4.8; method comparison for L2066 「ω = 15.8, a = 2.15」'
    kind: derived
    note: 'method comparison (the exact method against the author''s approximate one): the exact value lies 3.8 % above the DF value and 6.8 % above the printed 15.8'
  - id: ch4_fig4_8_b2h0_df
    target: hirai_fig4_8
    quantity: ω0 (DF), b = 2, h = 0
    at: {what: omega0_df, b: 2.0, h: 0.0, L: 0.0}
    value: 12.17
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.8'
    kind: derived
  - id: ch4_fig4_8_b1h2_df
    target: hirai_fig4_8
    quantity: ω0 (DF), b = 1, h = 2
    at: {what: omega0_df, b: 1.0, h: 2.0, L: 0.0}
    value: 11.87
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.8'
    kind: derived
  - id: ch4_fig4_8_b2h0_exact
    target: hirai_fig4_8
    quantity: ω0 exact, b = 2, h = 0
    at: {what: omega0_exact, b: 2.0, h: 0.0, L: 0.0}
    value: 12.59
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'exact periodic solution: ω0 depends on b + h/2 only; b = 2, h = 0 and b = 1, h = 2 give the same ω = 12.589 (independent precomputation)'
    kind: derived
  - id: ch4_fig4_8_b1h2_exact
    target: hirai_fig4_8
    quantity: 'ω0 exact, b = 1, h = 2 (equal to b = 2, h = 0: h_eq = h + 2b)'
    at: {what: omega0_exact, b: 1.0, h: 2.0, L: 0.0}
    value: 12.59
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation: (exact ω0 depends on b + h/2 only); equals ch4_fig4_8_b2h0_exact'
    kind: derived
  - id: ch4_fig4_8_sim_vs_exact
    target: hirai_fig4_8
    quantity: '|ω_sim − ω_exact|/ω_exact at b = 1, h = 0 (r = 0, z0 = 3, θ0 = 2, 2 s discarded)'
    at: {what: sim_vs_exact, b: 1.0, h: 0.0, L: 0.0}
    value: 1.0e-06
    compare: le
    tolerance_reason: 'simulation (DOP853 rtol 1e-10, events on the dense output) vs exact root: observed ~1e-10; bound 1e-6'
    source:
      where: 'event-driven simulation of the relay-backlash loop; independent precomputation: b = 1: ω = 16.869 (exact formula 16.870)'
    kind: derived
  - id: ch4_fig4_8_decreasing_b
    target: hirai_fig4_8
    quantity: DF ω0 decreases with b (b > 0) on every h curve
    at: {what: decreasing_in_b, b: {start: 0.0, stop: 3.0, num: 61}, h: [0.0, 1.0, 2.0, 5.0], L: 0.0}
    value: true
    source:
      where: §2.3, L1857
      line: 1857
      quote: 一般に自励振動角周波数はバックラッシュの幅が大きくなるにつれて小さい値をとる
    kind: claim
  - id: ch4_fig4_8_decreasing_h
    target: hirai_fig4_8
    quantity: DF ω0 decreases with h at every b > 0 of the grid
    at: {what: decreasing_in_family, family: h, h: [0.0, 1.0, 2.0, 5.0], L: 0.0, b: {start: 0.0, stop: 3.0, num: 61}}
    value: true
    source:
      where: project's check on Fig 4.8 (L1855 draws the h family without stating a trend; the h-trend is printed only for the dead-time case, L1999–2006 「むだ時間がある一定値をとるとき、リレーのヒステリシスの幅」)
    kind: derived
    note: 'derived: not printed for Fig 4.8'
  - id: ch4_fig4_8_h0_needs_b
    target: hirai_fig4_8
    quantity: 'h = 0: no self-oscillation at b = 0, one at every b > 0 of the grid'
    at: {what: needs_backlash, b: {start: 0.0, stop: 3.0, num: 61}, h: 0.0, L: 0.0}
    value: true
    source:
      where: §2.3, L1857
      line: 1857
      quote: h=0 すなわちリレー特性が理想的な場合, もしバックラッシュがなければ自励振動を発生しないが, バックラッシュがわずかでもあると自励振動を発生することがわかる
    kind: claim
    note: DF root absent at b = 0 and present at every grid b > 0 (smallest 0.05); the DF ω0 grows without bound as b → 0
  - id: ch4_fig4_8_backlash_widens_hysteresis
    target: hirai_fig4_8
    quantity: '|ω0(b = 1, h = 0) − ω0(b = 0, h = 2)| / ω0, both from the simulated loop: backlash b acts as an added relay hysteresis 2b'
    at: {what: sim_hysteresis_equivalent, b: 1.0, h: 0.0, L: 0.0}
    value: 1.0e-06
    compare: le
    tolerance_reason: 'if the backlash acts exactly as a widened hysteresis (the exact periodic solution depends on b + h/2 only: h_eq = h + 2b), the two simulated frequencies agree to the simulation accuracy (events located to ~1e-10; bound 1e-6, as for the other simulation entries); the DF values (16.246 / 16.741) are in the check note'
    source:
      where: §2.3, L1857
      line: 1857
      quote: これからわかるようにバックラッシュの存在はリレーのヒステリシスの幅をひろげる働きをすることがわかる
    kind: claim
  - id: ch4_fig4_17_b1h0_df
    target: hirai_fig4_17
    quantity: ω0 (DF) at b = 1, h = 0, L = 0.1 vs the printed value
    at: {what: omega0_df, b: 1.0, h: 0.0, L: 0.1}
    value: 9.96
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.17; the printed 9.6 (L2113 「ω=9.6 の振幅軌跡」) belongs to Fig 4.21 and is carried there (ch4_fig4_21_omega_df)'
    kind: derived
    note: 'derived: no value is printed for Fig 4.17 (the text does not relate the value of L2113 「ω=9.6 の振幅軌跡」 to it)'
  - id: ch4_fig4_17_b1h0_exact
    target: hirai_fig4_17
    quantity: exact periodic-solution ω0 at b = 1, h = 0, L = 0.1 (method comparison)
    at: {what: omega0_exact, b: 1.0, h: 0.0, L: 0.1}
    value: 10.23
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'exact periodic solution of the relay-backlash loop; independent precomputation, Fig 4.17'
    kind: derived
  - id: ch4_fig4_17_b0h0_df
    target: hirai_fig4_17
    quantity: ω0 (DF), b = 0, h = 0, L = 0.1
    at: {what: omega0_df, b: 0.0, h: 0.0, L: 0.1}
    value: 13.07
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.17'
    kind: derived
  - id: ch4_fig4_17_b0h0_exact
    target: hirai_fig4_17
    quantity: ω0 exact, b = 0, h = 0, L = 0.1
    at: {what: omega0_exact, b: 0.0, h: 0.0, L: 0.1}
    value: 13.33
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.17'
    kind: derived
  - id: ch4_fig4_17_sim_vs_exact
    target: hirai_fig4_17
    quantity: '|ω_sim − ω_exact|/ω_exact at b = 1, h = 0, L = 0.1 (zero output during L)'
    at: {what: sim_vs_exact, b: 1.0, h: 0.0, L: 0.1}
    value: 1.0e-06
    compare: le
    tolerance_reason: 'simulation (DOP853 rtol 1e-10, events on the dense output) vs exact root: observed ~1e-10; bound 1e-6'
    source:
      where: 'event-driven simulation of the relay-backlash loop; independent precomputation: b = 1, L = 0.1: 10.232 (exact 10.233)'
    kind: derived
  - id: ch4_fig4_17_decreasing_b
    target: hirai_fig4_17
    quantity: DF ω0 decreases with b on every h curve (L = 0.1)
    at: {what: decreasing_in_b, b: {start: 0.0, stop: 3.0, num: 61}, h: [0.0, 1.0, 2.0, 5.0], L: 0.1}
    value: true
    source:
      where: §3.3, L2006
      line: 2006
      quote: いずれの場合にもバックラッシュの幅 b が大きくなるほど自励振動角周波数は減少することがわかる
    kind: claim
  - id: ch4_fig4_17_decreasing_h
    target: hirai_fig4_17
    quantity: DF ω0 decreases with h at fixed b, L
    at: {what: decreasing_in_family, family: h, h: [0.0, 1.0, 2.0, 5.0], L: 0.1, b: {start: 0.0, stop: 3.0, num: 61}}
    value: true
    source:
      where: §3.3, L1999–2006
      line: 1999
      quote: むだ時間がある一定値をとるとき、リレーのヒステリシスの幅 … んが大きくなるほど一定のバックラッシュの値に対しては自励振動角周波数 ω_0 は減少する
      reading: ん = h (correction ch4_c11_h_for_b)
    kind: claim
  - id: ch4_fig4_17_deadtime_alone
    target: hirai_fig4_17
    quantity: a self-oscillation exists at b = 0, h = 0 when L > 0
    at: {what: exists, b: 0.0, h: 0.0, L: 0.1}
    value: true
    source:
      where: §3.3, L1999
      line: 1999
      quote: これらの図からわかるようにリレーにむだ時間があればたとえリレーが理想的なものであっても系に自励振動が発生する
    kind: claim
  - id: ch4_fig4_18_b1l005_df
    target: hirai_fig4_18
    quantity: ω0 (DF), b = 1, h = 2, L = 0.05
    at: {what: omega0_df, b: 1.0, h: 2.0, L: 0.05}
    value: 9.99
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.18'
    kind: derived
  - id: ch4_fig4_18_b1l005_exact
    target: hirai_fig4_18
    quantity: ω0 exact, b = 1, h = 2, L = 0.05
    at: {what: omega0_exact, b: 1.0, h: 2.0, L: 0.05}
    value: 10.25
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.18'
    kind: derived
    note: 'the independent precomputation gives 10.25; an earlier 10.26 was a transcription typo, which had made this derived entry an expected discrepancy'
  - id: ch4_fig4_18_b1l02_df
    target: hirai_fig4_18
    quantity: ω0 (DF), b = 1, h = 2, L = 0.2
    at: {what: omega0_df, b: 1.0, h: 2.0, L: 0.2}
    value: 6.49
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.18'
    kind: derived
  - id: ch4_fig4_18_b1l02_exact
    target: hirai_fig4_18
    quantity: ω0 exact, b = 1, h = 2, L = 0.2
    at: {what: omega0_exact, b: 1.0, h: 2.0, L: 0.2}
    value: 6.77
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.18'
    kind: derived
  - id: ch4_fig4_18_sim_vs_exact
    target: hirai_fig4_18
    quantity: '|ω_sim − ω_exact|/ω_exact at b = 1, h = 2, L = 0.05'
    at: {what: sim_vs_exact, b: 1.0, h: 2.0, L: 0.05}
    value: 1.0e-06
    compare: le
    tolerance_reason: 'simulation (DOP853 rtol 1e-10, events on the dense output) vs exact root: observed ~1e-10; bound 1e-6'
    source:
      where: exact periodic solution of the relay-backlash loop against its event-driven simulation
    kind: derived
  - id: ch4_fig4_18_decreasing_b
    target: hirai_fig4_18
    quantity: DF ω0 decreases with b on every L curve (h = 2)
    at: {what: decreasing_in_b, b: {start: 0.0, stop: 3.0, num: 61}, h: 2.0, L: [0.0, 0.05, 0.1, 0.2]}
    value: true
    source:
      where: §3.3, L2006
      line: 2006
      quote: いずれの場合にもバックラッシュの幅 b が大きくなるほど自励振動角周波数は減少することがわかる
    kind: claim
  - id: ch4_fig4_18_decreasing_l
    target: hirai_fig4_18
    quantity: DF ω0 decreases with L at fixed h, b
    at: {what: decreasing_in_family, family: L, L: [0.0, 0.05, 0.1, 0.2], h: 2.0, b: {start: 0.0, stop: 3.0, num: 61}}
    value: true
    source:
      where: §3.3, L2006
      line: 2006
      quote: またリレーのヒステリシスの幅 b が一定値をとるとき、むだ時間 L が大きくなるほど一定のバックラッシュの値に対しては自励振動角周波数は減少する
      reading: ヒステリシスの幅 b = h (correction ch4_c11_h_for_b)
    kind: claim
  - id: ch4_fig4_20_omega_df
    target: hirai_fig4_20
    at: {what: omega0_df, b: 1.0, h: 0.0, L: 0.0}
    quantity: 'intersection P: ω'
    value: 15.8
    tolerance: {abs: 0.05}
    tolerance_reason: 'a value the author read from the DF construction, compared at half a unit of its last printed digit with the same method (DF)'
    source:
      where: §4.1, L2060–2066
      line: 2060
      quote: 交点 P での … ω = 15.8, a = 2.15 となり、夫々自励振動角周波数および振幅を与える
    kind: text
    expect: discrepancy
    explanation: 'the DF intersection of G(jω) and −1/KN0(a) (the author''s method, b = 1, KM = 50, T1 = 0.1) is at ω = 16.246, 0.446 (2.8 %) above the printed 15.8, beyond half a unit (0.05). Likely cause: graphical reading; the amplitude locus runs almost parallel to the real axis near P, so a small error in the drawn loci moves the read-off ω a lot. Method comparison: exact 16.870 (ch4_fig4_20_omega_exact)'
    note: DF intersection 16.246
  - id: ch4_fig4_20_a_df
    target: hirai_fig4_20
    at: {what: a_df, b: 1.0, h: 0.0, L: 0.0}
    quantity: 'intersection P: a'
    value: 2.15
    tolerance: {abs: 0.005}
    tolerance_reason: 'a value the author read from the DF construction, compared at half a unit of its last printed digit with the same method (DF)'
    source:
      where: §4.1, L2066
      line: 2066
      quote: ω = 15.8, a = 2.15 となり
    kind: text
    expect: discrepancy
    explanation: the DF intersection gives a = 2.054, 0.096 (4.5 %) below the printed 2.15, beyond half a unit (0.005). The printed a is (4.4) evaluated at the read-off ω = 15.8, as L2066 says (ch4_fig4_20_a_of_printed_omega = 2.155), so it inherits the graphical error of ω
    note: DF intersection 2.054
  - id: ch4_fig4_20_omega_exact
    target: hirai_fig4_20
    at: {what: omega0_exact, b: 1.0, h: 0.0, L: 0.0}
    quantity: exact periodic-solution ω0 at b = 1 (method comparison with the DF 16.246 and the printed 15.8)
    value: 16.87
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation (16.87)
    source:
      where: exact periodic solution of the relay-backlash loop; method comparison for L2066 「ω = 15.8, a = 2.15」
    kind: derived
  - id: ch4_fig4_20_a_of_printed_omega
    target: hirai_fig4_20
    at: {what: a_of_omega, omega: 15.8, L: 0.0}
    quantity: a from (4.4) at the printed ω = 15.8 (the author's arithmetic, L2066)
    value: 2.15
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the printed 2nd decimal
    source:
      where: '§4.1, L2066: the printed a is (4.4) at the printed ω0'
      line: 2066
      quote: およびそれから(4.4)式を使って計算した a の値に一致する
    kind: derived
    note: 'derived: the arithmetic of the printed formula (4.4) at a printed input, it checks the author''s arithmetic, not the model'
  - id: ch4_fig4_20_stable
    target: hirai_fig4_20
    at: {what: loeb_stable, b: 1.0, L: 0.0, probe: 0.3}
    quantity: 'Loeb test: −1/KN0 at a_P − 0.3 enclosed by G(jω), at a_P + 0.3 not (stable P)'
    value: true
    source:
      where: §4.1, L2068
      line: 2068
      quote: したがって P 点では安定な自励振動を発生する
    kind: claim
    note: probe ±0.3 in a fixed before computing; enclosed = below G at the same real part
  - id: ch4_fig4_20_one_intersection
    target: hirai_fig4_20
    at: {what: n_intersections, b: 1.0, h: 0.0, L: 0.0}
    quantity: number of DF intersections of G(jω) and −1/KN0(a) at b = 1 (roots of Im J = 0 with Re J < 0 in (0, ω_dash))
    value: 1
    compare: eq
    source:
      where: §4.1, L2060
      line: 2060
      quote: この場合、交点は唯1個あり
    kind: claim
  - id: ch4_fig4_20_intersection_gap
    target: hirai_fig4_20
    at: {what: intersection_gap, b: 1.0, h: 0.0, L: 0.0}
    quantity: '|G(jω_P) − (−1/KN0(a_P))| (the DF root is the loci intersection)'
    value: 1.0e-09
    compare: le
    tolerance_reason: 'identity: the DF intersection equals the Tsypkin-type condition (phase and magnitude balance), root found to xtol 1e-13'
    source:
      where: "the intersection of (4.22') is identical to the Tsypkin-type self-oscillation condition without dead time (L1844 「Im J(ω) = 0」)"
    kind: derived
  - id: ch4_fig4_20_stable_all_b
    target: hirai_fig4_20
    at: {what: family_loeb_stable, hysteresis: false}
    quantity: 'Loeb test at every DF intersection, every b of the assumed family (h = 0): −1/KN0 at a_P(1 − 0.02k), k = 1..5, enclosed by G(jω), at a_P(1 + 0.02k) not'
    value: true
    source:
      where: §4, L2070
      line: 2070
      quote: バックラッシュの幅 b をかえても同様な軌跡を得、結局第2節で論じたりレーのきりかえにむだ時間のない場合の自励振動は安定であることがわかる
      reading: りレー = リレー
    kind: claim
    note: 'family ASSUMED (assumption ch4_a18_stability_family; the document prints only b = 1), fixed in config before computing: b in [0.25, 0.5, 1, 2, 4]; relative probes ±2..10 % (the printed-b entry keeps ±0.3)'
  - id: ch4_fig4_20_sim_attracting_all_b
    target: hirai_fig4_20
    at: {what: family_sim_attracting, hysteresis: false}
    quantity: 'simulation (h = 0), every b of the family: from rest at z = θ = 0.1 and 3 × the exact cycle peak, the last 2 of 10 periods (frequency and |z| peaks) within 1e-4 of the exact cycle'
    value: true
    source:
      where: 'method comparison (the exact method against the author''s approximate one) for the DF stability statements L2070 「第2節で論じたりレーのきりかえにむだ時間のない場合の自励振動は安定」, L2117–2123 「リレーにヒステリシスがない場合を」: simulated approach to the exact cycle from below and above'
    kind: derived
    note: 'derived: the author''s verdict is by the DF (Loeb) argument, carried by the claim entries; the simulation is the exact method'
  - id: ch4_fig4_20_stable_hysteresis
    target: hirai_fig4_20
    at: {what: family_loeb_stable, hysteresis: true}
    quantity: Loeb test as above with relay hysteresis (DF lag asin(h/2aρ)), grid b x h, h in [0.5, 1, 2]
    value: true
    source:
      where: §4.2, L2117–2123
      line: 2117
      quote: 以上第4.1節および第4.2節ではリレーにヒステリシスがない場合を … 論じたが、ヒステリシスのある場合も同様な考察をすればこの自励振動も安定であることがわかる
    kind: claim
    note: 'family ASSUMED (assumption ch4_a18_stability_family; the document prints only b = 1), fixed in config before computing: b in [0.25, 0.5, 1, 2, 4], h in [0.5, 1, 2] (grid of 15 cases)'
  - id: ch4_fig4_20_sim_attracting_hysteresis
    target: hirai_fig4_20
    at: {what: family_sim_attracting, hysteresis: true}
    quantity: simulation as above on the grid b x h, h in [0.5, 1, 2]
    value: true
    source:
      where: 'method comparison (the exact method against the author''s approximate one) for the DF stability statements L2070 「第2節で論じたりレーのきりかえにむだ時間のない場合の自励振動は安定」, L2117–2123 「リレーにヒステリシスがない場合を」: simulated approach to the exact cycle from below and above'
    kind: derived
    note: 'derived: the author''s verdict is by the DF (Loeb) argument, carried by the claim entries; the simulation is the exact method'
  - id: ch4_fig4_20_family_gap
    target: hirai_fig4_20
    at: {what: family_gap}
    quantity: 'max over the family of |G(jω_P) − (−1/KN0(a_P, ω_P; h))|: the Tsypkin root Im J = −h/2 is the loci intersection'
    value: 1.0e-09
    compare: le
    tolerance_reason: 'identity (the DF intersection equals the Tsypkin-type condition with hysteresis), roots to xtol 1e-13'
    source:
      where: "the intersection of (4.22') / (4.26') is the Tsypkin-type condition; with h the relay DF lags by asin(h/2X)"
    kind: derived
  - id: ch4_fig4_21_omega_df
    target: hirai_fig4_21
    at: {what: omega0_df, b: 1.0, h: 0.0, L: 0.1}
    quantity: 'matching intersection: ω'
    value: 9.6
    tolerance: {abs: 0.05}
    tolerance_reason: 'a value the author read from the DF construction, compared at half a unit of its last printed digit with the same method (DF)'
    source:
      where: §4.2, L2113
      line: 2113
      quote: 同図より ω=9.6 の振幅軌跡と G(jω) の周波数軌跡の交点で系は自励振動をする
    kind: text
    expect: discrepancy
    explanation: 'the matching DF intersection (corrected (4.24)–(4.25), b = 1, L = 0.1, KM = 50, T1 = 0.1) is at ω = ω_p = 9.956, 0.356 (3.7 %) above the printed 9.6, beyond half a unit (0.05). Likely cause: graphical reading among the family of amplitude loci drawn for discrete ω_p (L2111 「ω をパラメータとする振幅軌跡群」). Method comparison: exact 10.233 (ch4_fig4_21_omega_exact)'
    note: DF 9.956
  - id: ch4_fig4_21_omega_exact
    target: hirai_fig4_21
    at: {what: omega0_exact, b: 1.0, h: 0.0, L: 0.1}
    quantity: exact periodic-solution ω0 at b = 1, L = 0.1 (method comparison with the DF 9.956 and the printed 9.6)
    value: 10.23
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation (10.23)
    source:
      where: exact periodic solution of the relay-backlash loop; method comparison for L2113 「ω=9.6 の振幅軌跡」
    kind: derived
  - id: ch4_fig4_21_a_df
    target: hirai_fig4_21
    at: {what: a_df, b: 1.0, h: 0.0, L: 0.1}
    quantity: 'matching intersection: a'
    value: 3.981
    tolerance:
      abs: 0.0005
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 4.21: ω = ω_p = 9.956, a = 3.981'
    kind: derived
  - id: ch4_fig4_21_stable
    target: hirai_fig4_21
    at: {what: loeb_stable, b: 1.0, L: 0.1, probe: 0.3}
    quantity: 'Loeb test on the ω_p = ω0 locus (a_P ∓ 0.3): stable'
    value: true
    source:
      where: §4.2, L2115
      line: 2115
      quote: すなわち、この場合安定な自励振動をすることがわかる
    kind: claim
  - id: ch4_fig4_21_intersection_gap
    target: hirai_fig4_21
    at: {what: intersection_gap, b: 1.0, h: 0.0, L: 0.1}
    quantity: '|G(jω0) − (−1/KN0L(a_P, ω0))|'
    value: 1.0e-09
    compare: le
    tolerance_reason: 'identity: the DF intersection equals the Tsypkin-type condition (root to xtol 1e-13)'
    source:
      where: "(4.26') is identical to the Tsypkin-type condition of the dead-time relay (L1990 「Im J_L(ω) = 0」)"
    kind: derived
  - id: ch4_fig4_21_stable_all_b
    target: hirai_fig4_21
    at: {what: family_loeb_stable, hysteresis: false}
    quantity: 'Loeb test at every DF intersection, every b of the assumed family (h = 0, L = 0.1): −1/KN0L at a_P(1 − 0.02k), k = 1..5, enclosed by G(jω), at a_P(1 + 0.02k) not'
    value: true
    source:
      where: §4, L2115
      line: 2115
      quote: バックラッシュの幅 b をかえても同様な軌跡を得、結局第3節で論じたりレーのきりかえにむだ時間のある場合の自励振動は安定であることがわかる
      reading: りレー = リレー
    kind: claim
    note: 'family ASSUMED (assumption ch4_a18_stability_family; the document prints only b = 1), fixed in config before computing: b in [0.25, 0.5, 1, 2, 4]; relative probes ±2..10 % (the printed-b entry keeps ±0.3)'
  - id: ch4_fig4_21_sim_attracting_all_b
    target: hirai_fig4_21
    at: {what: family_sim_attracting, hysteresis: false}
    quantity: 'simulation (h = 0, L = 0.1), every b of the family: from rest at z = θ = 0.1 and 3 × the exact cycle peak, the last 2 of 10 periods (frequency and |z| peaks) within 1e-4 of the exact cycle'
    value: true
    source:
      where: 'method comparison (the exact method against the author''s approximate one) for the DF stability statements L2115 「第3節で論じたりレーのきりかえにむだ時間のある場合の自励振動は安定」, L2117–2123 「リレーにヒステリシスがない場合を」: simulated approach to the exact cycle from below and above'
    kind: derived
    note: 'derived: the author''s verdict is by the DF (Loeb) argument, carried by the claim entries; the simulation is the exact method'
  - id: ch4_fig4_21_stable_hysteresis
    target: hirai_fig4_21
    at: {what: family_loeb_stable, hysteresis: true}
    quantity: Loeb test as above with relay hysteresis (DF lag asin(h/2aρ)), grid b x h, h in [0.5, 1, 2], L = 0.1
    value: true
    source:
      where: §4.2, L2117–2123
      line: 2117
      quote: 以上第4.1節および第4.2節ではリレーにヒステリシスがない場合を … 論じたが、ヒステリシスのある場合も同様な考察をすればこの自励振動も安定であることがわかる
    kind: claim
    note: 'family ASSUMED (assumption ch4_a18_stability_family; the document prints only b = 1), fixed in config before computing: b in [0.25, 0.5, 1, 2, 4], h in [0.5, 1, 2] (grid of 15 cases)'
  - id: ch4_fig4_21_sim_attracting_hysteresis
    target: hirai_fig4_21
    at: {what: family_sim_attracting, hysteresis: true}
    quantity: simulation as above on the grid b x h, h in [0.5, 1, 2], L = 0.1
    value: true
    source:
      where: 'method comparison (the exact method against the author''s approximate one) for the DF stability statements L2115 「第3節で論じたりレーのきりかえにむだ時間のある場合の自励振動は安定」, L2117–2123 「リレーにヒステリシスがない場合を」: simulated approach to the exact cycle from below and above'
    kind: derived
    note: 'derived: the author''s verdict is by the DF (Loeb) argument, carried by the claim entries; the simulation is the exact method'
  - id: ch4_fig4_21_family_gap
    target: hirai_fig4_21
    at: {what: family_gap}
    quantity: 'max over the family of |G(jω_P) − (−1/KN0L(a_P, ω_P; h))|: the Tsypkin root Im J = −h/2 is the loci intersection'
    value: 1.0e-09
    compare: le
    tolerance_reason: 'identity (the DF intersection equals the Tsypkin-type condition with hysteresis), roots to xtol 1e-13'
    source:
      where: "the intersection of (4.22') / (4.26') is the Tsypkin-type condition; with h the relay DF lags by asin(h/2X)"
    kind: derived
  - id: ch5_fig5_4_comes_to_rest
    target: hirai_fig5_4
    quantity: the motion ends at rest with |θ_L| ≤ F/K
    value: true
    source:
      where: §2.4, L2334
      line: 2334
      quote: すなわちこの場合の過渡応答は減衰振動的である。この例を第 5.4 図に示した
    kind: calibration
    note: 'calibration: the assumed parameter set (ch5_a9_inertial_parameters) was picked because it gives rest for θ_B = 0.5 and sustained oscillation for θ_B = 2.5; the entry fixes the parameters and is not agreement'
  - id: ch5_fig5_4_rest_theta_m
    target: hirai_fig5_4
    quantity: final rest θ_M (assumed parameters)
    value: -0.152
    tolerance:
      abs: 0.0005
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.4: event sequence item 10: final rest at θ_M = −0.152, θ_L = 0.098'
    kind: derived
  - id: ch5_fig5_4_rest_theta_l
    target: hirai_fig5_4
    quantity: final rest θ_L (assumed parameters)
    value: 0.098
    tolerance:
      abs: 0.0005
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.4: event sequence item 10'
    kind: derived
  - id: ch5_fig5_4_first_impact_speed
    target: hirai_fig5_4
    quantity: motor speed just before the first impact
    value: -1.883
    tolerance:
      abs: 0.0005
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.4: item 1: impact at θ_M = 1.75, θ̇ = −1.883 → −0.942'
    kind: derived
  - id: ch5_fig5_4_sim_rest
    target: hirai_fig5_4
    quantity: max |rest state (numerical hybrid integration) − rest state (closed forms)|
    value: 1.0e-06
    compare: le
    tolerance_reason: 'DOP853 rtol 1e-10 with events on the dense output vs closed forms + brentq: ~1e-10; bound 1e-6'
    source:
      where: 'event-driven integration of the same hybrid model (plastic impact) as the independent check'
    kind: derived
  - id: ch5_fig5_5_sustained
    target: hirai_fig5_5
    quantity: oscillation still running at τ = 300 (no final rest)
    value: true
    source:
      where: §2.4, L2348
      line: 2348
      quote: その周囲に安定なリミットサイクルを描く場合がある。この場合の 1 例を第 5.5 図に示した
    kind: calibration
    note: 'calibration: see ch5_fig5_4_comes_to_rest (assumption ch5_a9_inertial_parameters chose the set so that θ_B = 2.5 oscillates to τ = 300)'
  - id: ch5_fig5_5_attracting
    target: hirai_fig5_5
    quantity: spread of |θ_L| at the last stop before τ = 300 over θ_L0 ∈ {0.5, 1, 2, 4}
    value: 0.001
    compare: le
    tolerance_reason: 'predicate fixed before computing: converged to 3 decimals (the precision of the independent precomputation)'
    source:
      where: §2.4, L2348
      line: 2348
      quote: すなわちこの場合サーボ機構は安定な自励振動を発生することになる
      paraphrase: 'the limit cycle is stable: reached alike from θ_L0 = 0.5, 1, 2, 4 (a prediction: the parameter set was chosen on sustained oscillation only)'
    kind: claim
  - id: ch5_fig5_5_load_rest
    target: hirai_fig5_5
    quantity: '|θ_L| at the load''s rest points on the limit cycle'
    value: 1.12
    tolerance:
      abs: 0.0005
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.5: Load rest points ±1.120'
    kind: derived
  - id: ch5_fig5_5_half_period
    target: hirai_fig5_5
    quantity: half-period Δτ of the limit cycle
    value: 3.733
    tolerance:
      abs: 0.003
    tolerance_reason: 'chosen after seeing our 3.7312: the value of the independent precomputation comes from RK4 with dt = 5e-4 and event location to the step (four events per half-period, ±2e-3); our closed forms locate events to 1e-14'
    source:
      where: 'independent precomputation, Fig 5.5: Half-period Δτ = 3.733'
    kind: derived
  - id: ch5_fig5_5_sim_stop_times
    target: hirai_fig5_5
    quantity: max |stop time (numerical integration) − stop time (closed forms)| up to τ = 300
    value: 1.0e-06
    compare: le
    tolerance_reason: DOP853 rtol 1e-10 vs closed forms; observed ~1e-13; bound 1e-6
    source:
      where: 'independent check: event-driven integration of the same hybrid model (plastic impact)'
    kind: derived
  - id: ch5_fig5_7_p2_u
    target: hirai_fig5_7
    at: {what: intersection, point: 2, quantity: u}
    quantity: 'P2 at KK1T1 = 7, F/KA = 0.2: u'
    value: 0.55
    tolerance: {abs: 0.005}
    tolerance_reason: 'read by the author from the loci intersection (graphical), compared at half a unit of the last printed digit with the same method (the DF loci equation (5.31))'
    source:
      where: §3.2, L2435
      line: 2435
      quote: P_2 点では ωT_i=0.55、b/Z_p=0.908、Z_p/F=8.57 である
      reading: 'T_i = T1, Z_p/F = Z_p/A (correction ch5_c23_amplitude_reading)'
    kind: text
    expect: discrepancy
    explanation: 'the DF intersection is ωT1 = 0.5621, b/Z_p = 0.9036, Z_p/A = 8.236, A/b = 0.1344; the printed values deviate by 2 % (ωT1), 0.5 % (b/Z_p), 4 % (Z_p/A) and 4.6 % (A/b), each beyond half a unit of its last printed digit. Likely cause: graphical reading of the two loci, which cross at a shallow angle near b/Z_p → 1 where −1/G_DB runs off steeply'
  - id: ch5_fig5_7_p2_delta
    target: hirai_fig5_7
    at: {what: intersection, point: 2, quantity: delta}
    quantity: 'P2 at KK1T1 = 7, F/KA = 0.2: delta'
    value: 0.908
    tolerance: {abs: 0.0005}
    tolerance_reason: 'read by the author from the loci intersection (graphical), compared at half a unit of the last printed digit with the same method (the DF loci equation (5.31))'
    source:
      where: §3.2, L2435
      line: 2435
      quote: P_2 点では ωT_i=0.55、b/Z_p=0.908、Z_p/F=8.57 である
      reading: 'T_i = T1, Z_p/F = Z_p/A (correction ch5_c23_amplitude_reading)'
    kind: text
    expect: discrepancy
    explanation: 'the DF intersection is ωT1 = 0.5621, b/Z_p = 0.9036, Z_p/A = 8.236, A/b = 0.1344; the printed values deviate by 2 % (ωT1), 0.5 % (b/Z_p), 4 % (Z_p/A) and 4.6 % (A/b), each beyond half a unit of its last printed digit. Likely cause: graphical reading of the two loci, which cross at a shallow angle near b/Z_p → 1 where −1/G_DB runs off steeply'
  - id: ch5_fig5_7_p2_zp_over_a
    target: hirai_fig5_7
    at: {what: intersection, point: 2, quantity: zp_over_a}
    quantity: 'P2 at KK1T1 = 7, F/KA = 0.2: zp_over_a'
    value: 8.57
    tolerance: {abs: 0.005}
    tolerance_reason: 'read by the author from the loci intersection (graphical), compared at half a unit of the last printed digit with the same method (the DF loci equation (5.31))'
    source:
      where: §3.2, L2435
      line: 2435
      quote: P_2 点では ωT_i=0.55、b/Z_p=0.908、Z_p/F=8.57 である
      reading: 'T_i = T1, Z_p/F = Z_p/A (correction ch5_c23_amplitude_reading)'
    kind: text
    expect: discrepancy
    explanation: 'the DF intersection is ωT1 = 0.5621, b/Z_p = 0.9036, Z_p/A = 8.236, A/b = 0.1344; the printed values deviate by 2 % (ωT1), 0.5 % (b/Z_p), 4 % (Z_p/A) and 4.6 % (A/b), each beyond half a unit of its last printed digit. Likely cause: graphical reading of the two loci, which cross at a shallow angle near b/Z_p → 1 where −1/G_DB runs off steeply'
  - id: ch5_fig5_7_p2_a_over_b
    target: hirai_fig5_7
    at: {what: intersection, point: 2, quantity: a_over_b}
    quantity: 'P2 at KK1T1 = 7, F/KA = 0.2: a_over_b'
    value: 0.1285
    tolerance: {abs: 5.0e-05}
    tolerance_reason: 'read by the author from the loci intersection (graphical), compared at half a unit of the last printed digit with the same method (the DF loci equation (5.31))'
    source:
      where: §3.2, L2439
      line: 2439
      quote: P_1 点では 0.427、P_2 点では 0.1285 を得る
      reading: the printed quantity is A/b = (Z_p/b)/(Z_p/A) (correction ch5_c23_amplitude_reading)
    kind: text
    expect: discrepancy
    explanation: 'the DF intersection is ωT1 = 0.5621, b/Z_p = 0.9036, Z_p/A = 8.236, A/b = 0.1344; the printed values deviate by 2 % (ωT1), 0.5 % (b/Z_p), 4 % (Z_p/A) and 4.6 % (A/b), each beyond half a unit of its last printed digit. Likely cause: graphical reading of the two loci, which cross at a shallow angle near b/Z_p → 1 where −1/G_DB runs off steeply'
  - id: ch5_fig5_7_p1_u
    target: hirai_fig5_7
    at: {what: intersection, point: 1, quantity: u}
    quantity: 'P1 at KK1T1 = 7, F/KA = 0.2: u'
    value: 1.23
    tolerance: {abs: 0.005}
    tolerance_reason: 'read by the author from the loci intersection (graphical), compared at half a unit of the last printed digit with the same method (the DF loci equation (5.31))'
    source:
      where: §3.2, L2435
      line: 2435
      quote: P_1 点では ωT_i=1.23、b/Z_p=0.745、Z_p/F=3.14 であり
      reading: 'T_i = T1, Z_p/F = Z_p/A (correction ch5_c23_amplitude_reading)'
    kind: text
    expect: discrepancy
    explanation: 'at KK1T1 = 7, F/KA = 0.2 the loci are nearly tangent near P1 (the minimum gain on this F/KA curve is 6.712 at ωT1 = 0.78), so a small reading error moves P1 far: the DF intersection is ωT1 = 1.0447, b/Z_p = 0.7804, Z_p/A = 3.673, A/b = 0.3489. At the printed ωT1 = 1.23 the loci equation gives b/Z_p = 0.737, Z_p/A = 3.085, A/b = 0.440 (derived *_at_u entries), reached at KK1T1 = 7.47: the printed P1 corresponds to a gain about 7 % higher than the printed 7'
  - id: ch5_fig5_7_p1_zp_over_a
    target: hirai_fig5_7
    at: {what: intersection, point: 1, quantity: zp_over_a}
    quantity: 'P1 at KK1T1 = 7, F/KA = 0.2: zp_over_a'
    value: 3.14
    tolerance: {abs: 0.005}
    tolerance_reason: 'read by the author from the loci intersection (graphical), compared at half a unit of the last printed digit with the same method (the DF loci equation (5.31))'
    source:
      where: §3.2, L2435
      line: 2435
      quote: P_1 点では ωT_i=1.23、b/Z_p=0.745、Z_p/F=3.14 であり
      reading: 'T_i = T1, Z_p/F = Z_p/A (correction ch5_c23_amplitude_reading)'
    kind: text
    expect: discrepancy
    explanation: 'at KK1T1 = 7, F/KA = 0.2 the loci are nearly tangent near P1 (the minimum gain on this F/KA curve is 6.712 at ωT1 = 0.78), so a small reading error moves P1 far: the DF intersection is ωT1 = 1.0447, b/Z_p = 0.7804, Z_p/A = 3.673, A/b = 0.3489. At the printed ωT1 = 1.23 the loci equation gives b/Z_p = 0.737, Z_p/A = 3.085, A/b = 0.440 (derived *_at_u entries), reached at KK1T1 = 7.47: the printed P1 corresponds to a gain about 7 % higher than the printed 7'
  - id: ch5_fig5_7_p1_a_over_b
    target: hirai_fig5_7
    at: {what: intersection, point: 1, quantity: a_over_b}
    quantity: 'P1 at KK1T1 = 7, F/KA = 0.2: a_over_b'
    value: 0.427
    tolerance: {abs: 0.0005}
    tolerance_reason: 'read by the author from the loci intersection (graphical), compared at half a unit of the last printed digit with the same method (the DF loci equation (5.31))'
    source:
      where: §3.2, L2439
      line: 2439
      quote: P_1 点では 0.427、P_2 点では 0.1285 を得る
      reading: the printed quantity is A/b = (Z_p/b)/(Z_p/A) (correction ch5_c23_amplitude_reading)
    kind: text
    expect: discrepancy
    explanation: 'at KK1T1 = 7, F/KA = 0.2 the loci are nearly tangent near P1 (the minimum gain on this F/KA curve is 6.712 at ωT1 = 0.78), so a small reading error moves P1 far: the DF intersection is ωT1 = 1.0447, b/Z_p = 0.7804, Z_p/A = 3.673, A/b = 0.3489. At the printed ωT1 = 1.23 the loci equation gives b/Z_p = 0.737, Z_p/A = 3.085, A/b = 0.440 (derived *_at_u entries), reached at KK1T1 = 7.47: the printed P1 corresponds to a gain about 7 % higher than the printed 7'
  - id: ch5_fig5_7_p1_delta
    target: hirai_fig5_7
    at: {what: intersection, point: 1, quantity: delta}
    quantity: 'P1 at KK1T1 = 7, F/KA = 0.2: b/Z_p'
    value: 0.745
    tolerance: {abs: 0.0005}
    tolerance_reason: 'read by the author from the loci intersection (graphical), compared at half a unit of the last printed digit with the same method (the DF loci equation (5.31))'
    source:
      where: §3.2, L2435
      line: 2435
      quote: P_1 点では ωT_i=1.23、b/Z_p=0.745、Z_p/F=3.14 であり
      reading: 'T_i = T1, Z_p/F = Z_p/A (correction ch5_c23_amplitude_reading)'
    kind: text
    expect: discrepancy
    explanation: 'at KK1T1 = 7, F/KA = 0.2 the loci are nearly tangent near P1 (the minimum gain on this F/KA curve is 6.712 at ωT1 = 0.78), so a small reading error moves P1 far: the DF intersection is ωT1 = 1.0447, b/Z_p = 0.7804, Z_p/A = 3.673, A/b = 0.3489. At the printed ωT1 = 1.23 the loci equation gives b/Z_p = 0.737, Z_p/A = 3.085, A/b = 0.440 (derived *_at_u entries), reached at KK1T1 = 7.47: the printed P1 corresponds to a gain about 7 % higher than the printed 7'
  - id: ch5_fig5_7_p1_at_u_delta
    target: hirai_fig5_7
    at: {what: loci_at_u, quantity: delta, omega_T1: 1.23, F_over_KA: 0.2}
    quantity: 'solution of (5.31) at the printed ωT1 = 1.23 (F/KA = 0.2): delta'
    value: 0.737
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the last digit of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.7: the loci equation solved at the printed ωT1 = 1.23 (L2435 「ωT_i=1.23」), a diagnostic of the printed point'
    kind: derived
    note: 'derived: uses a printed output (ωT1) as input; the printed values are carried once, by the text entries ch5_fig5_7_p*_*'
  - id: ch5_fig5_7_p1_at_u_zp_over_a
    target: hirai_fig5_7
    at: {what: loci_at_u, quantity: zp_over_a, omega_T1: 1.23, F_over_KA: 0.2}
    quantity: 'solution of (5.31) at the printed ωT1 = 1.23 (F/KA = 0.2): zp_over_a'
    value: 3.085
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the last digit of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.7: the loci equation solved at the printed ωT1 = 1.23 (L2435 「ωT_i=1.23」), a diagnostic of the printed point'
    kind: derived
    note: 'derived: uses a printed output (ωT1) as input; the printed values are carried once, by the text entries ch5_fig5_7_p*_*'
  - id: ch5_fig5_7_p1_at_u_a_over_b
    target: hirai_fig5_7
    at: {what: loci_at_u, quantity: a_over_b, omega_T1: 1.23, F_over_KA: 0.2}
    quantity: 'solution of (5.31) at the printed ωT1 = 1.23 (F/KA = 0.2): a_over_b'
    value: 0.44
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the last digit of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.7: the loci equation solved at the printed ωT1 = 1.23 (L2435 「ωT_i=1.23」), a diagnostic of the printed point'
    kind: derived
    note: 'derived: uses a printed output (ωT1) as input; the printed values are carried once, by the text entries ch5_fig5_7_p*_*'
  - id: ch5_fig5_7_p1_at_u_k
    target: hirai_fig5_7
    at: {what: loci_at_u, quantity: k, omega_T1: 1.23, F_over_KA: 0.2}
    quantity: KK1T1 at which the printed ωT1 = 1.23 is a DF intersection (F/KA = 0.2)
    value: 7.47
    tolerance: {abs: 0.005}
    tolerance_reason: half a unit of the 2nd decimal of the independent precomputation (7.47)
    source:
      where: 'independent precomputation, Fig 5.7: with k = 7.47'
    kind: derived
  - id: ch5_fig5_7_p2_at_u_delta
    target: hirai_fig5_7
    at: {what: loci_at_u, quantity: delta, omega_T1: 0.55, F_over_KA: 0.2}
    quantity: 'solution of (5.31) at the printed ωT1 = 0.55: delta'
    value: 0.9066
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the last digit of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.7: the loci equation solved at the printed ωT1 = 0.55 (L2435 「ωT_i=0.55」), a diagnostic of the printed point'
    kind: derived
    note: 'derived: uses a printed output (ωT1) as input; the printed values are carried once, by the text entries ch5_fig5_7_p*_*'
  - id: ch5_fig5_7_p2_at_u_zp_over_a
    target: hirai_fig5_7
    at: {what: loci_at_u, quantity: zp_over_a, omega_T1: 0.55, F_over_KA: 0.2}
    quantity: 'solution of (5.31) at the printed ωT1 = 0.55: zp_over_a'
    value: 8.497
    tolerance: {abs: 0.0005}
    tolerance_reason: half a unit of the last digit of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.7: the loci equation solved at the printed ωT1 = 0.55 (L2435 「ωT_i=0.55」), a diagnostic of the printed point'
    kind: derived
    note: 'derived: uses a printed output (ωT1) as input; the printed values are carried once, by the text entries ch5_fig5_7_p*_*'
  - id: ch5_fig5_7_p2_at_u_a_over_b
    target: hirai_fig5_7
    at: {what: loci_at_u, quantity: a_over_b, omega_T1: 0.55, F_over_KA: 0.2}
    quantity: 'solution of (5.31) at the printed ωT1 = 0.55: a_over_b'
    value: 0.1298
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the last digit of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.7: the loci equation solved at the printed ωT1 = 0.55 (L2435 「ωT_i=0.55」), a diagnostic of the printed point'
    kind: derived
    note: 'derived: uses a printed output (ωT1) as input; the printed values are carried once, by the text entries ch5_fig5_7_p*_*'
  - id: ch5_fig5_7_n_intersections
    target: hirai_fig5_7
    at: {what: n_intersections}
    quantity: number of intersections of G_DF and −1/G_DB
    value: 2
    compare: eq
    source:
      where: L2435
      line: 2435
      quote: 両軌跡は交点 P1、P2 をもち
    kind: claim
  - id: ch5_fig5_7_printed_arithmetic_p1
    target: hirai_fig5_7
    at: {what: printed_arithmetic, b_over_Zp: 0.745, Zp_over_A: 3.14}
    quantity: 1/((b/Z_p)(Z_p/A)) from the printed P1 values
    value: 0.427
    tolerance:
      abs: 0.0005
    tolerance_reason: half a unit of the printed 3rd decimal
    source:
      where: 'L2437–2439 「P_1 点では 0.427」 (printed 0.427); confirms that the tabulated quantity is A/b = (Z_p/b)/(Z_p/A), correction ch5_c23_amplitude_reading'
    kind: derived
  - id: ch5_fig5_7_printed_arithmetic_p2
    target: hirai_fig5_7
    at: {what: printed_arithmetic, b_over_Zp: 0.908, Zp_over_A: 8.57}
    quantity: 1/((b/Z_p)(Z_p/A)) from the printed P2 values
    value: 0.1285
    tolerance:
      abs: 5.0e-05
    tolerance_reason: half a unit of the printed 4th decimal
    source:
      where: L2437–2439 「P_2 点では 0.1285」 (printed 0.1285); correction ch5_c23_amplitude_reading
    kind: derived
  - id: ch5_fig5_9_p1_stable
    target: hirai_fig5_9
    at: {what: p1_stable, margin: 0.001, width: 0.1}
    quantity: 'Loeb test: the −1/G_DB segment between P1 and P2 is enclosed by G_DF, larger amplitudes beyond P1 are not (P1 stable)'
    value: true
    source:
      where: §3.3, L2451–2465
      line: 2465
      quote: したがって P_1 点では安定な自励振動をする
      more:
      - line: 2451
        quote: 根軌跡 -1/G_DB の P_1, P_2 の区間は周波数軌跡 G_DF によって囲まれているので、この区間は不安定
    kind: claim
    note: probe ranges (δ_P1 − 0.1, δ_P1) and (δ_P2, δ_P2 + 0.03) fixed before computing
  - id: ch5_fig5_9_p2_unstable
    target: hirai_fig5_9
    at: {what: p2_unstable, margin: 0.001, width: 0.03}
    quantity: 'Loeb test: smaller amplitudes beyond P2 are not enclosed, the segment towards P1 is (P2 unstable)'
    value: true
    source:
      where: §3.3, L2465
      line: 2465
      quote: 同様に考察すれば P_2 点では不安定な自励振動をすることがわかる
    kind: claim
    note: beyond the stop limit (ωT1 < 0.449) G_DF does not exist; those points are left out
  - id: ch5_fig5_8_threshold_f0
    target: hirai_fig5_8
    at: {what: dot, F_over_KA: 0.0, quantity: k}
    quantity: 'F = 0: smallest self-oscillating gain KK1T1 (DF)'
    value: 3.5
    tolerance: {abs: 0.05}
    tolerance_reason: 'half a unit of the printed digit (3.5), compared with the DF minimum gain of the F = 0 line (the author''s method)'
    source:
      where: §3.4, L2516
      line: 2516
      quote: クーロン摩擦のない場合は KT_i の値を 3.5 以下にえらぶ必要がある
      reading: KT_i = KK1T1 (correction ch5_c25_gain_symbol)
    kind: text
    expect: discrepancy
    explanation: 'the describing-function minimum of KK1T1 on the F/KA = 0 curve is 3.417 (ωT1 = 0.757, A/b = 0.359), 0.083 below the printed 3.5; a fixed-step reading of the author''s Fig 5.8 or a rounding up to a safe design value would explain 3.5. The true (simulated) threshold is lower still: the F = 0 loop sustains oscillation at KK1T1 = 3.3 (entry ch5_fig5_8_sim_sustains_below_df; independent precomputation: k = 3.2 sustains, 3.0 decays slowly)'
  - id: ch5_fig5_8_dot_f0_u
    target: hirai_fig5_8
    at: {what: dot, F_over_KA: 0.0, quantity: u}
    quantity: F = 0 stability boundary ● at ωT1
    value: 0.757
    tolerance:
      abs: 0.0005
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.8'
    kind: derived
  - id: ch5_fig5_8_dot_k_f0
    target: hirai_fig5_8
    at: {what: dot, F_over_KA: 0.0, quantity: k}
    quantity: ● KK1T1 at F/KA = 0
    value: 3.417
    tolerance:
      abs: 0.0005
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.8'
    kind: derived
  - id: ch5_fig5_8_dot_k_f0p1
    target: hirai_fig5_8
    at: {what: dot, F_over_KA: 0.1, quantity: k}
    quantity: ● KK1T1 at F/KA = 0.1
    value: 4.753
    tolerance:
      abs: 0.0005
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.8'
    kind: derived
  - id: ch5_fig5_8_dot_k_f0p2
    target: hirai_fig5_8
    at: {what: dot, F_over_KA: 0.2, quantity: k}
    quantity: ● KK1T1 at F/KA = 0.2
    value: 6.712
    tolerance:
      abs: 0.0005
    tolerance_reason: half a unit of the 3rd decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.8'
    kind: derived
  - id: ch5_fig5_8_friction_raises_gain
    target: hirai_fig5_8
    at: {what: friction_raises_gain}
    quantity: the smallest self-oscillating KK1T1 grows with F/KA
    value: true
    source:
      where: §3.4, L2516
      line: 2516
      quote: クーロン摩擦が存在するとこの値をさらに大きくとってもこのサーボ機構に自励振動が発生しないことがわかる
    kind: claim
    note: F/KA = 0.3 has no ● above the stop limit (treated as +∞)
  - id: ch5_fig5_8_sim_sustains_below_df
    target: hirai_fig5_8
    at: {what: sim_sustains_below_df, k: 3.3, t_end: 300.0}
    quantity: F = 0 simulation at KK1T1 = 3.3 (< DF 3.417) still oscillates after t = 225 (x peak-to-peak > 0.1)
    value: true
    source:
      where: 'independent precomputation, Fig 5.8: cross-check: k = 3.2 sustains … DF 3.417, source 3.5: the DF is slightly optimistic'
    kind: derived
  - id: ch5_fig5_10_u0p5
    target: hirai_fig5_10
    quantity: stop limit F/KA at ωT1 = 0.5
    at: {what: stop_limit, u: 0.5}
    value: 0.2174
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.10 from (5.37), L2506'
    kind: derived
  - id: ch5_fig5_10_u1
    target: hirai_fig5_10
    quantity: stop limit F/KA at ωT1 = 1
    at: {what: stop_limit, u: 1.0}
    value: 0.3327
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.10 from (5.37), L2506'
    kind: derived
  - id: ch5_fig5_10_u2
    target: hirai_fig5_10
    quantity: stop limit F/KA at ωT1 = 2
    at: {what: stop_limit, u: 2.0}
    value: 0.4234
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.10 from (5.37), L2506'
    kind: derived
  - id: ch5_fig5_10_u5
    target: hirai_fig5_10
    quantity: stop limit F/KA at ωT1 = 5
    at: {what: stop_limit, u: 5.0}
    value: 0.4894
    tolerance: {abs: 5.0e-05}
    tolerance_reason: half a unit of the 4th decimal of the independent precomputation
    source:
      where: 'independent precomputation, Fig 5.10 from (5.37), L2506'
    kind: derived
  - id: ch5_fig5_10_sim_u1
    target: hirai_fig5_10
    quantity: 'at ωT1 = 1 the simulated motor (driven alone by KA sin ωt, Coulomb friction with stiction) sticks above the (5.37) curve and keeps moving below it: the sticking-onset bracket contains (5.37)'
    at: {what: sim_stop_onset, u: 1.0}
    value: true
    tolerance_reason: 'bisection of the motor-alone simulation (stiction, 30 periods, last 4 inspected), 8 halvings of [0.93, 1.05]×(5.37): bracket width 4.7e-4×(5.37)'
    source:
      where: §3.4, L2508
      line: 2508
      quote: 曲線の上側の領域がモータが停止する領域である
    kind: claim
    note: 'claim tested by the model (simulation, independent of the closed form) in the band next to the boundary: the bracket starts at [0.93, 1.05]×(5.37) and is halved 8 times'
  - id: ch5_fig5_10_sim_u2
    target: hirai_fig5_10
    quantity: 'at ωT1 = 2 the simulated motor (driven alone by KA sin ωt, Coulomb friction with stiction) sticks above the (5.37) curve and keeps moving below it: the sticking-onset bracket contains (5.37)'
    at: {what: sim_stop_onset, u: 2.0}
    value: true
    tolerance_reason: 'bisection of the motor-alone simulation (stiction, 30 periods, last 4 inspected), 8 halvings of [0.93, 1.05]×(5.37): bracket width 4.7e-4×(5.37)'
    source:
      where: §3.4, L2508
      line: 2508
      quote: 曲線の上側の領域がモータが停止する領域である
    kind: claim
    note: 'claim tested by the model (simulation, independent of the closed form) in the band next to the boundary: the bracket starts at [0.93, 1.05]×(5.37) and is halved 8 times'
  - id: ch5_fig5_10_monotone
    target: hirai_fig5_10
    quantity: (5.37) increases monotonically with ωT1
    value: true
    source:
      where: 'independent precomputation: limits ωT1/2 (ωT1 → 0) and 0.5370 (→ ∞), monotone; L2508 「曲線の上側の領域がモータが停止する領域である」: the stop region lies above the curve'
    kind: derived
