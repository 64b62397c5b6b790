# Digitized reference data of 003 柳原「サーボ機構の Sensitivity 設計法 (第1報)」.
# Spec: shared/spec/003_sensitivity.md. Every number printed in section 4 (例題) and the
# constants of eq. 3-4, the two printed claims of 5. 結言 as predicates, and derived
# cross-checks of the project (never counted as agreement with the paper).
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
    value: "0.6, 0.8, 1.0, 1.2, 1.4"
    reason: "the text says only 「KVN=1.2 内外の場合についても調べてみた」; values around 1.2 on both sides of 1"
  - id: a2_p_grid
    targets: [sensitivity_fig4]
    parameter: "P' grid of Fig. 4"
    value: "0.01..2.0, 200 points"
    reason: "the range of the lost figure is not printed; unrealisable points (P3' <= 0 or α' <= 0) are left out"
  - id: a3_fig4_predicate
    targets: [sensitivity_fig4]
    parameter: "Fig. 4 claim predicate"
    value: "spread (max−min)/mean over realisable 0 < P' < 1; flat <= 10 %, strong >= 20 %"
    reason: >-
      「変化が激しく」/「ほぼ一定」 are qualitative. P' < 1 (plant pole below ω0, lead
      compensation) is the regime of both examples; on the upper branch P' > 1 (lag
      compensation) the KVN < 1 curves are not flat (reported in the notes, not hidden).
      The 10 %/20 % thresholds and the P' < 1 range were fixed after the curves had been
      computed; the threshold-free entry fig4.kvn_gt1_spread_exceeds_kvn_lt1 does not
      depend on them and is the one to trust.
  - id: a4_perturbation
    targets: [sensitivity_transient]
    parameter: "perturbation of the open-loop pole P"
    value: "P × 0.9, 1.1 (claim at × 1.1), compensator fixed"
    reason: "「P の値を微小変化させたとき」: size and sign not printed"
  - id: a5_transient_metrics
    targets: [sensitivity_transient]
    parameter: "time grid and response metrics"
    value: "t' = ω0 t in 0..30 (3001 pts); rise 10–90 %; 2 % settling; |Δt_s|/t_s <= 10 %"
    reason: >-
      the analog-computer traces are lost and 「立ち上り」「応答時間」 are not defined; the
      settling-time bound equals the relative size of the perturbation of P.

entries:
  # ---------------------------------------------------------- section 4, example 1
  - id: ex1.p3_prime
    target: sensitivity_table_examples
    quantity: "P3' = P3/ω0 from eq. (3-1)"
    parameters: {P_prime: 0.4, xi0: 0.5, KVN: 1.2}
    value: 1.154
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (1.154)"
    source: "4. 例題: 「P'=0.4, P'_3=1.154, q'_3=0.554; α'=0.507, K_2=68.27」"
    kind: text
  - id: ex1.q3_prime
    target: sensitivity_table_examples
    quantity: "q3' = q3/ω0 from eq. (2-7)/(3-2)"
    parameters: {P_prime: 0.4, xi0: 0.5, KVN: 1.2}
    value: 0.554
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (0.554)"
    source: "4. 例題: 「q'_3=0.554」"
    kind: text
  - id: ex1.alpha_prime
    target: sensitivity_table_examples
    quantity: "α' = α/ω0 from eq. (3-3)"
    parameters: {P_prime: 0.4, xi0: 0.5, KVN: 1.2}
    value: 0.507
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (0.507)"
    source: "4. 例題: 「α'=0.507」"
    kind: text
  - id: ex1.k2
    target: sensitivity_table_examples
    quantity: "K2 = (K1'K2)/K1' from eq. (2-15) with the printed K1' = 0.016"
    parameters: {P_prime: 0.4, xi0: 0.5, KVN: 1.2, K1_prime: 0.016}
    value: 68.27
    tolerance: {abs: 0.005}
    tolerance_reason: "half a unit of the last printed digit (68.27)"
    source: "4. 例題: 「K'_1=0.016 とする。… K_2=68.27」"
    kind: text
  - id: ex1.abs_dsj_dp
    target: sensitivity_table_examples
    quantity: "|ds_j/dP| from eq. (3-4) at s_j' = −0.5 + j0.866"
    parameters: {P_prime: 0.4, xi0: 0.5, KVN: 1.2}
    value: 0.722
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (0.722)"
    source: "4. 例題: 「これらを (3-4) 式に代入する。|dsj/dp| = 0.722」"
    kind: text
  - id: ex1.k1_prime_consistency
    target: sensitivity_table_examples
    quantity: "K1' = K1/ω0² with ω0 = P/P' = 10/0.4 = 25 rad/s (K1 = 100)"
    parameters: {K1: 100, P: 10, P_prime: 0.4}
    value: 0.016
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (0.016)"
    source: "4. 例題: 「G(S)=100/(S(S+10)) とし, ξ0=0.5, KVN=1.2, K'_1=0.016 とする。P'=0.4」"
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
    parameters: {P_prime: 0.8, xi0: 0.5, KVN: 1.2}
    value: 5.0
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the last printed digit (5.0)"
    source: "4. 例題: 「G(S)=100/(S(S+20)) となる場合も同様に P'=0.8, P'_3=5.0, q'_3=4.8, α'=2.67, K_2=112」"
    kind: text
  - id: ex2.q3_prime
    target: sensitivity_table_examples
    quantity: "q3' = q3/ω0 from eq. (2-7)/(3-2)"
    parameters: {P_prime: 0.8, xi0: 0.5, KVN: 1.2}
    value: 4.8
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the last printed digit (4.8)"
    source: "4. 例題: 「q'_3=4.8」"
    kind: text
  - id: ex2.alpha_prime
    target: sensitivity_table_examples
    quantity: "α' = α/ω0 from eq. (3-3)"
    parameters: {P_prime: 0.8, xi0: 0.5, KVN: 1.2}
    value: 2.67
    tolerance: {abs: 0.005}
    tolerance_reason: "half a unit of the last printed digit (2.67)"
    source: "4. 例題: 「α'=2.67」"
    kind: text
  - id: ex2.k2
    target: sensitivity_table_examples
    quantity: "K2 = (K1'K2)/K1' from eq. (2-15) with the printed K1' = 0.016"
    parameters: {P_prime: 0.8, xi0: 0.5, KVN: 1.2, K1_prime: 0.016}
    value: 112
    tolerance: {abs: 0.5}
    tolerance_reason: "half a unit of the last printed digit (112)"
    source: "4. 例題: 「K_2=112, K'_1=0.016, KVN=1.2」"
    kind: text
    note: >-
      The exact value is K1'K2/K1' = 1.8/0.016 = 112.5, exactly on the half-unit bound
      (the paper truncated, or rounded half to even); it passes with the bound inclusive.
  - id: ex2.abs_dsj_dp
    target: sensitivity_table_examples
    quantity: "|ds_j/dP| from eq. (3-4) at s_j' = −0.5 + j0.866"
    parameters: {P_prime: 0.8, xi0: 0.5, KVN: 1.2}
    value: 0.603
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (0.603)"
    source: "4. 例題: 「|dsj/dp| = 0.603」"
    kind: text
  - id: ex2.k1_prime_consistency
    target: sensitivity_table_examples
    quantity: "K1' = K1/ω0² with ω0 = P/P' = 20/0.8 = 25 rad/s (K1 = 100)"
    parameters: {K1: 100, P: 20, P_prime: 0.8}
    value: 0.016
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (0.016)"
    source: "4. 例題: 「G(S)=100/(S(S+20)) となる場合も同様に P'=0.8, … K'_1=0.016」"
    kind: text
    expect: discrepancy
    explanation: >-
      Same inconsistency as example 1: P = 20, P' = 0.8 give ω0 = 25 rad/s and
      K1' = 100/625 = 0.16, not 0.016. The printed K2 = 112 follows from 0.016 (exact 112.5);
      with K1' = 0.16 it would be K2 = 11.25. |ds_j/dP| depends only on K1'K2 = 1.8.
  # ---------------------------------------------------------- section 3-1, eq. (3-4) constants
  - id: sj_prime.real
    target: sensitivity_table_examples
    quantity: "Re s_j' = −ξ0"
    parameters: {xi0: 0.5}
    value: -0.5
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the last printed digit (0.5)"
    source: "3-1: 「代表根 S_j' は S_j' = −ξ0 + j√(1−ξ0²) = −0.5 + j0.866」"
    kind: text
  - id: sj_prime.imag
    target: sensitivity_table_examples
    quantity: "Im s_j' = √(1 − ξ0²)"
    parameters: {xi0: 0.5}
    value: 0.866
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (0.866)"
    source: "3-1: 「= −0.5 + j0.866」"
    kind: text
  - id: eq3_4.three_sj2.real
    target: sensitivity_table_examples
    quantity: "Re 3 s_j'²"
    parameters: {xi0: 0.5}
    value: -1.5
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the last printed digit (1.5)"
    source: "3-1, denominator of (3-4): 「{−1.5−j2.6+(−1+j1.732)(P'+P'_3)+P'P'_3+K'_1·K_2}」"
    kind: text
  - id: eq3_4.three_sj2.imag
    target: sensitivity_table_examples
    quantity: "Im 3 s_j'²"
    parameters: {xi0: 0.5}
    value: -2.6
    tolerance: {abs: 0.05}
    tolerance_reason: "half a unit of the last printed digit (2.6)"
    source: "3-1, (3-4): 「−1.5−j2.6」"
    kind: text
  - id: eq3_4.two_sj.real
    target: sensitivity_table_examples
    quantity: "Re 2 s_j'"
    parameters: {xi0: 0.5}
    value: -1
    tolerance: {abs: 0.5}
    tolerance_reason: "half a unit of the last printed digit (1)"
    source: "3-1, (3-4): 「(−1+j1.732)(P'+P'_3)」"
    kind: text
  - id: eq3_4.two_sj.imag
    target: sensitivity_table_examples
    quantity: "Im 2 s_j'"
    parameters: {xi0: 0.5}
    value: 1.732
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the last printed digit (1.732)"
    source: "3-1, (3-4): 「(−1+j1.732)」"
    kind: text
  # ---------------------------------------------------------- derived cross-checks (project)
  - id: ex1.closed_loop_root_error
    target: sensitivity_table_examples
    quantity: "max distance of the roots of s(s+P')(s+P3') + K1'K2 (s+α') from {s_j', conj s_j', −q3'}"
    parameters: {P_prime: 0.4, xi0: 0.5, KVN: 1.2}
    value: 1.0e-9
    compare: le
    source: "spec 003_sensitivity.md §Model (「has roots s_j', conj(s_j'), −q3' (check this)」); eqs. (2-11), (2-4)"
    kind: derived
    note: "closes the chain: the design must place exactly these roots; companion-matrix roots are accurate to ~1e-15 here"
  - id: ex1.fd_rel_error
    target: sensitivity_table_examples
    quantity: "|FD − (2-24)| / |(2-24)|: central difference (dP'/P' = 1e-5) of the exact perturbed root vs the first-order ds_j/dP (complex)"
    parameters: {P_prime: 0.4, fd_rel_step: 1.0e-5}
    value: 1.0e-7
    compare: le
    source: "spec 003_sensitivity.md §Beyond the paper (finite-difference check)"
    kind: derived
    note: >-
      central-difference error ≈ h² |s'''|/6 + ε/h ≈ 1e-10 + 2e-11 (h = 1e-5, derivatives O(1)
      in normalised units); the bound keeps a factor ~1000 for the unknown third derivative
  - id: ex1.control_rel_error
    target: sensitivity_table_examples
    quantity: "|FD_control − (2-24)| / |(2-24)| with the poles of python-control's feedback(L) (dP'/P' = 1e-5)"
    parameters: {P_prime: 0.4, fd_rel_step: 1.0e-5}
    value: 1.0e-7
    compare: le
    source: "spec 003_sensitivity.md §Beyond the paper (python-control pole computation)"
    kind: derived
    note: "same error budget as ex1.fd_rel_error; independent root finder (state-space eigenvalues)"
  - id: ex2.closed_loop_root_error
    target: sensitivity_table_examples
    quantity: "max distance of the roots of s(s+P')(s+P3') + K1'K2 (s+α') from {s_j', conj s_j', −q3'}"
    parameters: {P_prime: 0.8, xi0: 0.5, KVN: 1.2}
    value: 1.0e-9
    compare: le
    source: "spec 003_sensitivity.md §Model; eqs. (2-11), (2-4)"
    kind: derived
  - id: ex2.fd_rel_error
    target: sensitivity_table_examples
    quantity: "|FD − (2-24)| / |(2-24)| (central difference, dP'/P' = 1e-5, complex)"
    parameters: {P_prime: 0.8, fd_rel_step: 1.0e-5}
    value: 1.0e-7
    compare: le
    source: "spec 003_sensitivity.md §Beyond the paper"
    kind: derived
    note: "error budget as in ex1.fd_rel_error"
  - id: ex2.control_rel_error
    target: sensitivity_table_examples
    quantity: "|FD_control − (2-24)| / |(2-24)| with python-control poles (dP'/P' = 1e-5)"
    parameters: {P_prime: 0.8, fd_rel_step: 1.0e-5}
    value: 1.0e-7
    compare: le
    source: "spec 003_sensitivity.md §Beyond the paper"
    kind: derived
  # ---------------------------------------------------------- Fig. 4 claims (5. 結言)
  - id: fig4.kvn_gt1_varies_strongly
    target: sensitivity_fig4
    quantity: >-
      every KVN > 1 curve of the family has relative spread (max−min)/mean of |ds_j/dP| >= 0.20
      over its realisable points with 0 < P' < 1
    parameters: {KVN: [1.2, 1.4], xi0: 0.5, claim_range: [0.0, 1.0], strong_min_spread: 0.20}
    value: true
    source: "5. 結言: 「K_VN > 1 (K_V > ω0) の場合は Sensitivity の変化が激しく」"
    kind: claim
  - id: fig4.kvn_lt1_nearly_constant
    target: sensitivity_fig4
    quantity: >-
      every KVN < 1 curve of the family has relative spread (max−min)/mean of |ds_j/dP| <= 0.10
      over its realisable points with 0 < P' < 1
    parameters: {KVN: [0.6, 0.8], xi0: 0.5, claim_range: [0.0, 1.0], flat_max_spread: 0.10}
    value: true
    source: "5. 結言: 「一方 K_VN < 1 (K_V < ω0) の場合は変化が少なくほぼ一定になっている」"
    kind: claim
  - id: fig4.kvn_gt1_spread_exceeds_kvn_lt1
    target: sensitivity_fig4
    quantity: >-
      threshold-free form: the smallest spread among KVN > 1 exceeds the largest spread
      among KVN < 1 (same P' range)
    parameters: {KVN: [0.6, 0.8, 1.2, 1.4], xi0: 0.5, claim_range: [0.0, 1.0]}
    value: true
    source: "5. 結言: 「Sensitivity-Curve (図4) と K_V N との関係は、K_V N > 1 … 変化が激しく、一方 K_V N < 1 … ほぼ一定」"
    kind: claim
  # ---------------------------------------------------------- transient-response claims (5. 結言)
  - id: transient.ex1.rise_worse
    target: sensitivity_transient
    quantity: "10–90 % rise time with P → 1.1 P (compensator fixed) is longer than the nominal"
    parameters: {example: ex1, P_prime: 0.4, claim_factor: 1.1}
    value: true
    source: "5. 結言: 「Open-loop-pole の変動の … 影響は、図にも表わされているように、立ち上りが悪くなるけれども」"
    kind: claim
  - id: transient.ex2.rise_worse
    target: sensitivity_transient
    quantity: "10–90 % rise time with P → 1.1 P (compensator fixed) is longer than the nominal"
    parameters: {example: ex2, P_prime: 0.8, claim_factor: 1.1}
    value: true
    source: "5. 結言: 「立ち上りが悪くなるけれども」"
    kind: claim
  - id: transient.ex1.settling_unchanged
    target: sensitivity_transient
    quantity: "|t_s(1.1 P) − t_s(P)| / t_s(P) <= 0.10 with the 2 % settling time t_s"
    parameters: {example: ex1, P_prime: 0.4, claim_factor: 1.1, settling_band: 0.02,
                 settling_max_rel_change: 0.10}
    value: true
    source: "5. 結言: 「応答時間は変化前とさほど変わらない」"
    kind: claim
  - id: transient.ex2.settling_unchanged
    target: sensitivity_transient
    quantity: "|t_s(1.1 P) − t_s(P)| / t_s(P) <= 0.10 with the 2 % settling time t_s"
    parameters: {example: ex2, P_prime: 0.8, claim_factor: 1.1, settling_band: 0.02,
                 settling_max_rel_change: 0.10}
    value: true
    source: "5. 結言: 「応答時間は変化前とさほど変わらない」"
    kind: claim
    expect: discrepancy
    explanation: >-
      Not reproduced with the 2 % settling time: t_s drops from 7.95 to 5.62 (t' = ω0 t,
      −29 %) because with P → 1.1 P the overshoot falls from 17.3 % to 14.1 % and the
      first undershoot rises from 0.972 (outside the ±2 % band) to 0.981 (inside), so t_s
      jumps from after the undershoot to the descent from the first peak (the 2 % settling
      time is discontinuous in P here). The change is an
      improvement, not a slower response. With a ±5 % band (reported in the csv, not used
      for the check) t_s changes by +0.2 % (5.12 → 5.12), in line with the claim; the
      paper does not define 「応答時間」. P → 0.9 P gives +2.7 % (7.95 → 8.17).
