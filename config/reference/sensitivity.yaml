# Digitized reference data of 003 柳原「サーボ機構の Sensitivity 設計法 (第1報)」.
# Every number printed in section 4 (例題) and the constants of eq. 3-4, the two printed
# claims of 5. 結言 as predicates, and derived cross-checks of the project (never counted
# as agreement with the paper).
doc: sensitivity
seed: 003_a6117e3e3841e478.txt

corrections:
  - id: c1_kvn_definition
    targets: [sensitivity_table_examples, sensitivity_fig4, sensitivity_transient]
    where: "2.1, eq. (2-5)"
    printed: "K_VN = K_V/ω0 = 2K_V ξ0/ω0"
    corrected: "K_VN = 2 ξ0 K_V / ω0"
    reason: >-
      The two printed expressions agree only for ξ0 = 0.5. The normalisation of (2-8) into
      (2-9)/(2-10) ("1/KvN = ω0/(2ξ0 Kv)") and the substitution "Kv = ω0 KvN/2ξ0" into (2-13)
      that yields (2-14)/(2-15) both require K_VN = 2 ξ0 K_V/ω0.
    effect: "none at ξ0 = 0.5 (used throughout); matters only for the general-ξ0 library"
  - id: c2_eq2_10_prime
    targets: [sensitivity_table_examples, sensitivity_fig4, sensitivity_transient]
    where: "2.1, eq. (2-10) (first printing)"
    printed: "1/KvN = 1 + 1/(2ξ0 q3) − 1/(2ξ0 α')"
    corrected: "1/KvN = 1 + 1/(2ξ0 q3') − 1/(2ξ0 α')"
    reason: >-
      (2-10) is the normalised form of (2-9), whose term is ω0/(2ξ0 q3) = 1/(2ξ0 q3'); the
      prime is lost (section 3-1 reprints (2-10) with q'3). Enters α' through eq. (3-3).
  - id: c3_sensitivity_at_sj
    targets: [sensitivity_table_examples, sensitivity_fig4, sensitivity_transient]
    where: "eqs. (2-24), (2-25)"
    printed: "K1K2 (S+α) / ((S_j+P) {3S² + 2(P+P3)S + PP3 + K1K2}) (S, S' without subscript j)"
    corrected: "every S evaluated at the dominant root s_j (s_j' after normalisation)"
    reason: >-
      (2-23) evaluates S_K^P at the root s_j, and (3-4) substitutes s_j' = −0.5 + j0.866 in
      the numerator and in the brace as well; implicit differentiation of the closed-loop
      polynomial with respect to P gives the same expression at s = s_j.

assumptions:
  - id: a1_kvn_family
    targets: [sensitivity_fig4]
    parameter: "KVN family of Fig. 4"
    value: "0.6, 0.8, 0.9, 1.0, 1.1, 1.2, 1.4"
    reason: >-
      the text says only 「KVN=1.2 内外の場合についても調べてみた」 (values around 1.2 were
      examined too) and prints no other value. The claim of 5. 結言 divides at KVN = 1, so
      the family takes values on both sides of 1 around the printed 1.2, and includes 0.9
      and 1.1, the points within ±10 % of the printed boundary KVN = 1 that the test of an
      above/below-a-boundary claim requires; the claim entry uses every member below 1
      (0.6, 0.8, 0.9) and every member above 1 (1.1, 1.2, 1.4), none left out.
    decides: [fig4.kvn_gt1_varies_strongly, fig4.kvn_lt1_nearly_constant,
              fig4.kvn_gt1_spread_exceeds_kvn_lt1]
  - id: a2_p_grid
    targets: [sensitivity_fig4]
    parameter: "P' range of Fig. 4 and of its claim predicates"
    value: "0.01..2.0, 200 points; the claim is evaluated on every realisable point (P3' > 0 and α' > 0)"
    reason: >-
      The range of the lost figure is not printed, and the text restricts P' in no way
      (「P' が色々変わった場合」), so the claim is read on the whole realisable grid. The
      grid's end 2.0 = 2 (2ξ0) includes the second (lag) branch P' > 1 of the design.
    readings: >-
      (A) whole realisable grid 0 < P' <= 2 (used); (B) only 0 < P' < 1 (plant pole below
      ω0, the regime of both examples). The contrast entry is evaluated on both and holds
      on both. Spreads (max-min)/mean, KVN 0.6/0.8/0.9/1.0/1.1/1.2/1.4:
      (A) 0.062/0.478/0.565/0.620/0.659/0.687/0.712, (B) 0.062/0.083/0.107/0.136/0.183/
      0.228/0.289 (KVN 0.6 is realisable only below P' = 1). The reading decides
      fig4.kvn_gt1_varies_strongly (A pass, B fails at KVN 1.1) and, with the boundary
      point 0.9, fig4.kvn_lt1_nearly_constant fails on both: underdetermined for the first
      (both shown in the notes).
    decides: [fig4.kvn_gt1_varies_strongly, fig4.kvn_lt1_nearly_constant,
              fig4.kvn_gt1_spread_exceeds_kvn_lt1]
  - id: a3_fig4_thresholds
    targets: [sensitivity_fig4]
    parameter: "thresholds of 「変化が激しく」/「ほぼ一定」"
    value: "nearly constant: spread (max-min)/mean <= 0.10; varies strongly: spread >= 0.20"
    reason: >-
      The seed prints no threshold, and the project's tolerance rule for "nearly constant"
      asks for one stated with its reason: 0.10 = every value within ±5 % of the mean, the
      customary engineering reading of 'practically constant'; 0.20 = twice that, so that
      the two predicates do not touch (a curve between 10 % and 20 % is neither). They were
      first set after the curves had been computed, so the outcomes are reported for every
      threshold: on the whole realisable range (a2_p_grid, used) the spreads are 0.062,
      0.478, 0.565 below KVN = 1 and 0.659, 0.687, 0.712 above it, so "nearly constant"
      fails for every threshold below 0.565 and "varies strongly" passes for every
      threshold up to 0.659; the thresholds pick no outcome there. On 0 < P' < 1 only
      (0.062, 0.083, 0.107 and 0.183, 0.228, 0.289) both verdicts would hinge on the
      thresholds (0.107 and 0.183 lie next to them): this reading is not used, and the
      notes show it.
    decides: [fig4.kvn_gt1_varies_strongly, fig4.kvn_lt1_nearly_constant]
  - id: a4_perturbation
    targets: [sensitivity_transient]
    parameter: "perturbation of the open-loop pole P"
    value: "P × 1.1 and P × 0.9 (both evaluated), compensator fixed"
    reason: "「P の値を, 微小変化させたとき」: neither size nor sign is printed"
    readings: >-
      the sign decides 3 of the 4 printed statements: 10-90 % rise time ex1 1.533 -> 1.581
      (×1.1, +3.1 %) / 1.489 (×0.9, -2.9 %); ex2 1.534 -> 1.614 (+5.2 %) / 1.461 (-4.8 %);
      2 % settling time ex1 8.09 -> 7.66 (-5.2 %) / 8.37 (+3.5 %); ex2 7.95 -> 5.62 (-29 %) /
      8.17 (+2.7 %). Rise 'worse' holds only for P increased, the ex2 settling claim only
      for P decreased (or for ×1.05: 7.72, -3.0 %): underdetermined; both signs are entries.
    decides: [transient.ex1.rise_worse, transient.ex2.rise_worse, transient.ex1.rise_worse_p_down,
              transient.ex2.rise_worse_p_down, transient.ex1.settling_unchanged,
              transient.ex2.settling_unchanged, transient.ex1.settling_unchanged_p_down,
              transient.ex2.settling_unchanged_p_down]
  - id: a5_transient_metrics
    targets: [sensitivity_transient]
    parameter: "time grid and response metrics"
    value: "t' = ω0 t in 0..30 (3001 pts); rise 10–90 %; 2 % settling; |Δt_s|/t_s <= 10 %"
    reason: >-
      the analog-computer traces are lost and 「立ち上り」「応答時間」 are not defined; the
      settling-time bound equals the relative size of the perturbation of P (a response
      time that changes less than its cause 'hardly changes').
    readings: >-
      with a 5 % band instead of 2 % every settling entry passes (ex2 ×1.1: 5.116 -> 5.125,
      +0.2 %); the 2 % settling time of ex2 jumps at ×1.1 because the first undershoot
      enters the band. The band decides transient.ex2.settling_unchanged.
    decides: [transient.ex2.settling_unchanged]

entries:
  # ---------------------------------------------------------- section 4, example 1
  - id: ex1.p3_prime
    target: sensitivity_table_examples
    quantity: "P3' = P3/ω0 from eq. (3-1)"
    at: {example: ex1, output: P3_prime, P_prime: 0.4, xi0: 0.5, KVN: 1.2, K1_prime: 0.016}
    value: 1.154
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (1.154)"
    source:
      where: 4. 例題
      line: 295
      quote: P'=0.4, P'_3=1.154, q'_3=0.554; α'=0.507, K_2=68.27
    kind: text
  - id: ex1.q3_prime
    target: sensitivity_table_examples
    quantity: "q3' = q3/ω0 from eq. (2-7)/(3-2)"
    at: {example: ex1, output: q3_prime, P_prime: 0.4, xi0: 0.5, KVN: 1.2, K1_prime: 0.016}
    value: 0.554
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (0.554)"
    source:
      where: 4. 例題
      line: 295
      quote: q'_3=0.554
    kind: text
  - id: ex1.alpha_prime
    target: sensitivity_table_examples
    quantity: "α' = α/ω0 from eq. (3-3)"
    at: {example: ex1, output: alpha_prime, P_prime: 0.4, xi0: 0.5, KVN: 1.2, K1_prime: 0.016}
    value: 0.507
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (0.507)"
    source:
      where: 4. 例題
      line: 295
      quote: α'=0.507
    kind: text
  - id: ex1.k2
    target: sensitivity_table_examples
    quantity: "K2 = (K1'K2)/K1' from eq. (2-15) with the printed K1' = 0.016"
    at: {example: ex1, output: K2, P_prime: 0.4, xi0: 0.5, KVN: 1.2, K1_prime: 0.016}
    value: 68.27
    tolerance: {abs: 0.005}
    tolerance_reason: "half a unit of the last printed digit (68.27)"
    source:
      where: 4. 例題
      line: 295
      quote: K'_1=0.016 とする。… K_2=68.27
    kind: text
  - id: ex1.abs_dsj_dp
    target: sensitivity_table_examples
    quantity: "|ds_j/dP| from eq. (3-4) at s_j' = −0.5 + j0.866"
    at: {example: ex1, output: abs_dsj_dp, P_prime: 0.4, xi0: 0.5, KVN: 1.2, K1_prime: 0.016}
    value: 0.722
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (0.722)"
    source:
      where: 4. 例題
      line: 296
      quote: これらを (3-4) 式に代入する。|dsj/dp| = 0.722
    kind: text
  - id: ex1.k1_prime_consistency
    target: sensitivity_table_examples
    quantity: "K1' = K1/ω0² with ω0 = P/P' = 10/0.4 = 25 rad/s (K1 = 100)"
    at: {example: ex1, output: K1_prime_from_plant, K1: 100, P: 10, P_prime: 0.4}
    value: 0.016
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (0.016)"
    source:
      where: 4. 例題
      line: 295
      quote: G(S)=100/S(S+10) とし, ξ0=0.5, KVN=1.2, K'_1=0.016 とする。P'=0.4
    kind: text
    expect: discrepancy
    explanation: >-
      Internal inconsistency of the paper: P' = 0.4 with P = 10 fixes ω0 = 25 rad/s, so
      K1' = K1/ω0² = 100/625 = 0.16, ten times the printed 0.016. The printed K2 = 68.27
      follows from 0.016 (reproduced above); with the consistent K1' = 0.16 it would be
      K2 = 6.827. |ds_j/dP| and the closed-loop response depend only on K1'K2 = 1.0923 and
      are unaffected. The closing remark 「0.016K の K に K1/100 を代入」 (K1' = 1.6e-4 K1)
      carries the same factor (the consistent rule is K1' = K1/625 = 1.6e-3 K1).
  # ---------------------------------------------------------- section 4, example 2
  - id: ex2.p3_prime
    target: sensitivity_table_examples
    quantity: "P3' = P3/ω0 from eq. (3-1)"
    at: {example: ex2, output: P3_prime, P_prime: 0.8, xi0: 0.5, KVN: 1.2, K1_prime: 0.016}
    value: 5.0
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the last printed digit (5.0)"
    source:
      where: 4. 例題
      line: 300
      quote: G(S)=100/S(S+20) となる場合も同様に P'=0.8, P'_3=5.0
    kind: text
  - id: ex2.q3_prime
    target: sensitivity_table_examples
    quantity: "q3' = q3/ω0 from eq. (2-7)/(3-2)"
    at: {example: ex2, output: q3_prime, P_prime: 0.8, xi0: 0.5, KVN: 1.2, K1_prime: 0.016}
    value: 4.8
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the last printed digit (4.8)"
    source:
      where: 4. 例題
      line: 300
      quote: q'_3=4.8
    kind: text
  - id: ex2.alpha_prime
    target: sensitivity_table_examples
    quantity: "α' = α/ω0 from eq. (3-3)"
    at: {example: ex2, output: alpha_prime, P_prime: 0.8, xi0: 0.5, KVN: 1.2, K1_prime: 0.016}
    value: 2.67
    tolerance: {abs: 0.005}
    tolerance_reason: "half a unit of the last printed digit (2.67)"
    source:
      where: 4. 例題
      line: 300
      quote: α'=2.67
    kind: text
  - id: ex2.k2
    target: sensitivity_table_examples
    quantity: "K2 = (K1'K2)/K1' from eq. (2-15) with the printed K1' = 0.016"
    at: {example: ex2, output: K2, P_prime: 0.8, xi0: 0.5, KVN: 1.2, K1_prime: 0.016}
    value: 112
    tolerance: {abs: 0.5}
    tolerance_reason: "half a unit of the last printed digit (112)"
    source:
      where: 4. 例題
      line: 300
      quote: K_2=112, K'_1=0.016, KVN=1.2
    kind: text
    note: >-
      The exact value is K1'K2/K1' = 1.8/0.016 = 112.5, exactly on the half-unit bound
      (the paper truncated, or rounded half to even); it passes with the bound inclusive.
  - id: ex2.abs_dsj_dp
    target: sensitivity_table_examples
    quantity: "|ds_j/dP| from eq. (3-4) at s_j' = −0.5 + j0.866"
    at: {example: ex2, output: abs_dsj_dp, P_prime: 0.8, xi0: 0.5, KVN: 1.2, K1_prime: 0.016}
    value: 0.603
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (0.603)"
    source:
      where: 4. 例題
      line: 302
      quote: '|dsj/dp| = 0.603'
    kind: text
  - id: ex2.k1_prime_consistency
    target: sensitivity_table_examples
    quantity: "K1' = K1/ω0² with ω0 = P/P' = 20/0.8 = 25 rad/s (K1 = 100)"
    at: {example: ex2, output: K1_prime_from_plant, K1: 100, P: 20, P_prime: 0.8}
    value: 0.016
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (0.016)"
    source:
      where: 4. 例題
      line: 300
      quote: G(S)=100/S(S+20) となる場合も同様に P'=0.8, … K'_1=0.016
    kind: text
    expect: discrepancy
    explanation: >-
      Same inconsistency as example 1: P = 20, P' = 0.8 give ω0 = 25 rad/s and
      K1' = 100/625 = 0.16, not 0.016. The printed K2 = 112 follows from 0.016 (exact 112.5);
      with K1' = 0.16 it would be K2 = 11.25. |ds_j/dP| depends only on K1'K2 = 1.8.
  # ---------------------------------------------------------- section 3-1, eq. (3-4) constants
  # The six constants are the arithmetic of ξ0 = 0.5 (an input): derived, never agreement.
  - id: sj_prime.real
    target: sensitivity_table_examples
    quantity: "Re s_j' = −ξ0"
    at: {xi0: 0.5, output: sj_real}
    value: -0.5
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the last printed digit (0.5)"
    source:
      where: 3-1, line 265 「= -0.5 + j0.866」 (S_j' = -0.5 + j0.866); the arithmetic of ξ0 = 0.5
    kind: derived
  - id: sj_prime.imag
    target: sensitivity_table_examples
    quantity: "Im s_j' = √(1 − ξ0²)"
    at: {xi0: 0.5, output: sj_imag}
    value: 0.866
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (0.866)"
    source:
      where: 3-1, line 265 「= -0.5 + j0.866」; the arithmetic of ξ0 = 0.5
    kind: derived
  - id: eq3_4.three_sj2.real
    target: sensitivity_table_examples
    quantity: "Re 3 s_j'²"
    at: {xi0: 0.5, output: three_sj2_real}
    value: -1.5
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the last printed digit (1.5)"
    source:
      where: 3-1, denominator of (3-4), lines 271/273 (-1.5-j2.6); the arithmetic of ξ0 = 0.5
    kind: derived
  - id: eq3_4.three_sj2.imag
    target: sensitivity_table_examples
    quantity: "Im 3 s_j'²"
    at: {xi0: 0.5, output: three_sj2_imag}
    value: -2.6
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the last printed digit (2.6)"
    source:
      where: 3-1, (3-4), lines 271/273; the arithmetic of ξ0 = 0.5
    kind: derived
  - id: eq3_4.two_sj.real
    target: sensitivity_table_examples
    quantity: "Re 2 s_j'"
    at: {xi0: 0.5, output: two_sj_real}
    value: -1
    tolerance: {abs: 0.5}
    tolerance_reason: "half a unit of the last printed digit (1)"
    source:
      where: 3-1, (3-4), lines 271/273 ((-1+j1.732)(P'+P'3)); the arithmetic of ξ0 = 0.5
    kind: derived
  - id: eq3_4.two_sj.imag
    target: sensitivity_table_examples
    quantity: "Im 2 s_j'"
    at: {xi0: 0.5, output: two_sj_imag}
    value: 1.732
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (1.732)"
    source:
      where: 3-1, (3-4), lines 271/273; the arithmetic of ξ0 = 0.5
    kind: derived
  # ---------------------------------------------------------- derived cross-checks (project)
  - id: ex1.closed_loop_root_error
    target: sensitivity_table_examples
    quantity: "max distance of the roots of s(s+P')(s+P3') + K1'K2 (s+α') from {s_j', conj s_j', −q3'}"
    at: {example: ex1, output: closed_loop_root_error, P_prime: 0.4, xi0: 0.5, KVN: 1.2, K1_prime: 0.016}
    value: 1.0e-9
    compare: le
    source:
      where: project cross-check of the design chain (the closed loop must have roots s_j', conj(s_j'), −q3'); eqs. (2-11), (2-4)
    kind: derived
    note: "closes the chain: the design must place exactly these roots; companion-matrix roots are accurate to ~1e-15 here"
  - id: ex1.fd_rel_error
    target: sensitivity_table_examples
    quantity: "|FD − (2-24)| / |(2-24)|: central difference (dP'/P' = 1e-5) of the exact perturbed root vs the first-order ds_j/dP (complex)"
    at: {example: ex1, output: fd_rel_error, P_prime: 0.4, xi0: 0.5, KVN: 1.2, K1_prime: 0.016, fd_rel_step: 1.0e-5}
    value: 1.0e-7
    compare: le
    source:
      where: project cross-check (finite difference of the exact perturbed root)
    kind: derived
    note: >-
      central-difference error ≈ h² |s'''|/6 + ε/h ≈ 1e-10 + 2e-11 (h = 1e-5, derivatives O(1)
      in normalised units); the bound keeps a factor ~1000 for the unknown third derivative
  - id: ex1.control_rel_error
    target: sensitivity_table_examples
    quantity: "|FD_control − (2-24)| / |(2-24)| with the poles of python-control's feedback(L) (dP'/P' = 1e-5)"
    at: {example: ex1, output: control_rel_error, P_prime: 0.4, xi0: 0.5, KVN: 1.2, K1_prime: 0.016, fd_rel_step: 1.0e-5}
    value: 1.0e-7
    compare: le
    source:
      where: project cross-check (python-control pole computation)
    kind: derived
    note: "same error budget as ex1.fd_rel_error; independent root finder (state-space eigenvalues)"
  - id: ex2.closed_loop_root_error
    target: sensitivity_table_examples
    quantity: "max distance of the roots of s(s+P')(s+P3') + K1'K2 (s+α') from {s_j', conj s_j', −q3'}"
    at: {example: ex2, output: closed_loop_root_error, P_prime: 0.8, xi0: 0.5, KVN: 1.2, K1_prime: 0.016}
    value: 1.0e-9
    compare: le
    source:
      where: project cross-check of the design chain; eqs. (2-11), (2-4)
    kind: derived
  - id: ex2.fd_rel_error
    target: sensitivity_table_examples
    quantity: "|FD − (2-24)| / |(2-24)| (central difference, dP'/P' = 1e-5, complex)"
    at: {example: ex2, output: fd_rel_error, P_prime: 0.8, xi0: 0.5, KVN: 1.2, K1_prime: 0.016, fd_rel_step: 1.0e-5}
    value: 1.0e-7
    compare: le
    source:
      where: project cross-check (finite difference of the exact perturbed root)
    kind: derived
    note: "error budget as in ex1.fd_rel_error"
  - id: ex2.control_rel_error
    target: sensitivity_table_examples
    quantity: "|FD_control − (2-24)| / |(2-24)| with python-control poles (dP'/P' = 1e-5)"
    at: {example: ex2, output: control_rel_error, P_prime: 0.8, xi0: 0.5, KVN: 1.2, K1_prime: 0.016, fd_rel_step: 1.0e-5}
    value: 1.0e-7
    compare: le
    source:
      where: project cross-check (python-control pole computation)
    kind: derived
  # ---------------------------------------------------------- Fig. 4 claims (5. 結言)
  - id: fig4.kvn_gt1_varies_strongly
    target: sensitivity_fig4
    quantity: >-
      every KVN > 1 curve (1.1, 1.2, 1.4) has relative spread (max−min)/mean of |ds_j/dP|
      >= 0.20 over its realisable points with 0 < P' <= 2
    at: {KVN: [1.1, 1.2, 1.4], xi0: 0.5, P_range: [0.0, 2.0], min_spread: 0.20}
    value: true
    source:
      where: 5. 結言
      line: 317
      quote: K_VN > 1 (K_V > ω0) の場合は Sensitivity の変化が激しく
    kind: claim
    note: >-
      underdetermined between P' readings (assumption a2_p_grid): on 0 < P' < 1 only, the
      boundary curve KVN = 1.1 has spread 0.183 < 0.20 and the entry would fail
  - id: fig4.kvn_lt1_nearly_constant
    target: sensitivity_fig4
    quantity: >-
      every KVN < 1 curve (0.6, 0.8, 0.9) has relative spread (max−min)/mean of |ds_j/dP|
      <= 0.10 over its realisable points with 0 < P' <= 2
    at: {KVN: [0.6, 0.8, 0.9], xi0: 0.5, P_range: [0.0, 2.0], max_spread: 0.10}
    value: true
    source:
      where: 5. 結言
      line: 317
      quote: 一方 K_VN < 1 (K_V < ω0) の場合は変化が少なくほぼ一定になっている
    kind: claim
    expect: discrepancy
    explanation: >-
      Not reproduced as printed. On the whole realisable P' range the KVN = 0.8 and 0.9
      curves vary by 48 % and 57 % (their lag branch P' > 1.39 resp. 1.13 falls to
      |ds_j/dP| ≈ 0.34-0.36); only KVN = 0.6, realisable only below P' = 1, stays within
      6 %. Restricted to 0 < P' < 1 (the other reading, a2_p_grid) the boundary curve
      KVN = 0.9 still exceeds the 10 % bound (10.7 %, by a margin the threshold decides)
      while 0.6 and 0.8 pass (6.2 %, 8.3 %). The spread grows smoothly with KVN on either
      range (no change of behaviour at KVN = 1).
  - id: fig4.kvn_gt1_spread_exceeds_kvn_lt1
    target: sensitivity_fig4
    quantity: >-
      threshold-free form: on each P' reading (0 < P' <= 2 and 0 < P' < 1) the smallest
      spread among KVN > 1 (1.1, 1.2, 1.4) exceeds the largest among KVN < 1 (0.6, 0.8, 0.9)
    at: {KVN_high: [1.1, 1.2, 1.4], KVN_low: [0.6, 0.8, 0.9], xi0: 0.5,
         P_ranges: [[0.0, 2.0], [0.0, 1.0]]}
    value: true
    source:
      where: 5. 結言
      line: 317
      quote: Sensitivity-Curve (図4) と K_V N との関係は、K_V N > 1 … 変化が激しく、一方 K_V N < 1 … ほぼ一定
    kind: claim
    note: >-
      The seed prints no threshold for 「変化が激しく」 or 「ほぼ一定」, so the claim is tested
      as the contrast it states, without one: each curve above KVN = 1 varies more than each
      curve below it. The absolute halves are carried with the thresholds of assumption
      a3_fig4_thresholds (fig4.kvn_gt1_varies_strongly, fig4.kvn_lt1_nearly_constant). The
      margin at the boundary is small on the whole range (0.659 at KVN 1.1 against 0.565 at
      0.9) and the spread grows smoothly with KVN on either range (no change of behaviour at
      KVN = 1); on the whole range the KVN 0.8 and 0.9 curves vary by 48 % and 57 %.
  # ---------------------------------------------------------- transient-response claims (5. 結言)
  - id: transient.ex1.rise_worse
    target: sensitivity_transient
    quantity: "10–90 % rise time with P → 1.1 P (compensator fixed) is longer than the nominal"
    at: {example: ex1, metric: rise_worse, P_factor: 1.1}
    value: true
    source:
      where: 5. 結言
      line: 315
      quote: Open-loop-pole の変動の Sensitivity に与える影響は、図にも表わされているように、立ち上りが悪くなるけれども
    kind: claim
  - id: transient.ex1.rise_worse_p_down
    target: sensitivity_transient
    quantity: "10–90 % rise time with P → 0.9 P (compensator fixed) is longer than the nominal"
    at: {example: ex1, metric: rise_worse, P_factor: 0.9}
    value: true
    source:
      where: 5. 結言
      line: 315
      quote: 立ち上りが悪くなるけれども
    kind: claim
    expect: discrepancy
    explanation: >-
      Underdetermined (a4_perturbation): the sign of the perturbation is not printed. With
      P decreased the rise is faster (1.533 -> 1.489, -2.9 %) and the overshoot larger
      (20.1 -> 23.2 %); with P increased it is slower, as printed (transient.ex1.rise_worse).
  - id: transient.ex2.rise_worse
    target: sensitivity_transient
    quantity: "10–90 % rise time with P → 1.1 P (compensator fixed) is longer than the nominal"
    at: {example: ex2, metric: rise_worse, P_factor: 1.1}
    value: true
    source:
      where: 5. 結言
      line: 315
      quote: 立ち上りが悪くなるけれども
    kind: claim
  - id: transient.ex2.rise_worse_p_down
    target: sensitivity_transient
    quantity: "10–90 % rise time with P → 0.9 P (compensator fixed) is longer than the nominal"
    at: {example: ex2, metric: rise_worse, P_factor: 0.9}
    value: true
    source:
      where: 5. 結言
      line: 315
      quote: 立ち上りが悪くなるけれども
    kind: claim
    expect: discrepancy
    explanation: >-
      Underdetermined (a4_perturbation): with P decreased the rise is faster (1.534 ->
      1.461, -4.8 %); with P increased it is slower, as printed.
  - id: transient.ex1.settling_unchanged
    target: sensitivity_transient
    quantity: "|t_s(1.1 P) − t_s(P)| / t_s(P) <= 0.10 with the 2 % settling time t_s"
    at: {example: ex1, metric: settling_unchanged, P_factor: 1.1, settling_band: 0.02, max_rel_change: 0.10}
    value: true
    source:
      where: 5. 結言
      line: 315
      quote: 応答時間は変化前とさほど変わらない
    kind: claim
  - id: transient.ex1.settling_unchanged_p_down
    target: sensitivity_transient
    quantity: "|t_s(0.9 P) − t_s(P)| / t_s(P) <= 0.10 with the 2 % settling time t_s"
    at: {example: ex1, metric: settling_unchanged, P_factor: 0.9, settling_band: 0.02, max_rel_change: 0.10}
    value: true
    source:
      where: 5. 結言
      line: 315
      quote: 応答時間は変化前とさほど変わらない
    kind: claim
  - id: transient.ex2.settling_unchanged
    target: sensitivity_transient
    quantity: "|t_s(1.1 P) − t_s(P)| / t_s(P) <= 0.10 with the 2 % settling time t_s"
    at: {example: ex2, metric: settling_unchanged, P_factor: 1.1, settling_band: 0.02, max_rel_change: 0.10}
    value: true
    source:
      where: 5. 結言
      line: 315
      quote: 応答時間は変化前とさほど変わらない
    kind: claim
    expect: discrepancy
    explanation: >-
      Underdetermined, not a convincing failure: an artefact of the 2 % criterion at this
      one reading. t_s drops from 7.95 to 5.62 (t' = ω0 t, −29 %) because with P → 1.1 P the
      overshoot falls from 17.3 % to 14.1 % and the first undershoot rises from 0.972
      (outside the ±2 % band) to 0.981 (inside), so t_s jumps from after the undershoot to
      the descent from the first peak (the 2 % settling time is discontinuous in P here).
      The change is faster settling, not slower. With a ±5 % band (a5_transient_metrics)
      t_s changes by +0.2 %; with P → 0.9 P by +2.7 % (transient.ex2.settling_unchanged_p_down);
      with P → 1.05 P by −3.0 %.
  - id: transient.ex2.settling_unchanged_p_down
    target: sensitivity_transient
    quantity: "|t_s(0.9 P) − t_s(P)| / t_s(P) <= 0.10 with the 2 % settling time t_s"
    at: {example: ex2, metric: settling_unchanged, P_factor: 0.9, settling_band: 0.02, max_rel_change: 0.10}
    value: true
    source:
      where: 5. 結言
      line: 315
      quote: 応答時間は変化前とさほど変わらない
    kind: claim

not_carried:
  - {line: 19, quote: 'P の許容変動範囲を調べ', category: qualitative,
     reason: "announces a study of the admissible range of P; no range is printed"}
  - {line: 62, quote: 'K_VN = K_V/ω0 = 2K_V ξ0/ω0', category: definition,
     reason: "normalisation of Kv (correction c1_kvn_definition); no result"}
  - {line: 94, quote: '多くの場合, 閉ループ極, 零点の数の差は2か, あるいはそれ以上である', category: qualitative,
     reason: "general premise of (2-11); holds for the model (pole excess 2), not a result"}
  - {line: 211, quote: '与えられるのは, P, K_1, その他ダンピング定数 ξo, 速度定数 KV の4つである', category: definition,
     reason: "the design inputs"}
  - {line: 261, quote: 'ξo は 0.4~0.6 の間にあるため', category: definition,
     reason: "motivation of the input ξ0 = 0.5"}
  - {line: 282, quote: 'Potentiometer の①, ②, ③, ④, ⑤はそれぞれ', target: sensitivity_transient, category: definition,
     reason: "analog-computer potentiometer settings (symbolic: (P'+P3'), α'K1'K2, ...); the loop they set is the one simulated"}
  - {line: 284, quote: "P' が色々変わった場合について dsj/dp を調べてみると図4のような曲線になり", target: sensitivity_fig4, category: lost-figure,
     reason: "describes the lost 図4 (inputs ξ0 = 0.5, KVN = 1.2 and a family 'around 1.2', assumption a1_kvn_family); its curves are recomputed, its claims carried as fig4.* entries"}
  - {line: 286, quote: 'FACOM-270-20 を使用して計算した', category: not-checkable,
     reason: "names the computer used"}
  - {line: 304, quote: 'P の値を, 微小変化させたとき, 応答への影響は, 次の様になる', target: sensitivity_transient, category: lost-figure,
     reason: "introduces the lost analog-computer traces (size and sign of the change not printed: a4_perturbation)"}
  - {line: 311, quote: '0.016K の K に K1/100 を代入し', target: sensitivity_table_examples, category: duplicate,
     reason: "the rule K1' = 0.016 K1/100 repeats the K1' inconsistency carried by ex1.k1_prime_consistency / ex2.k1_prime_consistency"}
  - {line: 317, quote: 'Sensitivity による補償回路の設計は第2報でもって報告することにする', category: not-checkable,
     reason: "refers to a second report"}
