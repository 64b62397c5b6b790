# Digitized reference data of 004 谷藤・永江「鉄道車両のアクティブ制振における制振性能の改善
# (H∞制御則を適用した模型実験装置による検討)」 JSME C 62-602 (1996).
# Spec: shared/spec/004_railway_hinf.md. All figures are lost in the OCR; the entries are the
# numbers printed in the text and tables, the claims of sections 4.1-4.2 as predicates, and
# derived cross-checks of the project (never counted as agreement with the paper).
doc: railway
seed: 004_e4219aca1ce8778e.txt

corrections:
  - id: c1_m1_symbol
    targets: [railway_table1, railway_fig4, railway_fig5, railway_fig6, railway_fig7,
              railway_fig8, railway_fig9, railway_fig10, railway_table2]
    where: "2.2, parameter list"
    printed: "c_53, μ_II = 3.00 × 10^1 kg"
    corrected: "m1 = 3.00 × 10^1 kg"
    reason: "the list continues with m2, I, kL1 …; the bogie mass m1 of eq (1) is the only mass missing"
  - id: c2_as_symbol
    targets: [railway_table1, railway_fig4, railway_fig5, railway_fig6, railway_fig7,
              railway_fig8, railway_fig9, railway_fig10, railway_table2]
    where: "2.2, a22, a24, a44, a46, a64, a66"
    printed: "r_P A_5^2"
    corrected: "r_P A_s^2"
    reason: "A_s is the piston area of eq (4); OCR reads the subscript s as 5"
  - id: c3_roll_equation
    targets: [railway_table1, railway_fig4, railway_fig5, railway_fig6, railway_fig7,
              railway_fig8, railway_fig9, railway_fig10, railway_table2]
    where: "2.2, eq (3) (truncated) and the A0 entries a25, a26, a41, a42, a62, a63 (lost; a43/a44 printed twice)"
    printed: "I φ'' + k_L2 h1 (x2 + h1 φ − x1)  [rest of eq (3) lost]; a43 = −kL2/m2, a44 = −rP A5²/m2 (twice)"
    corrected: "I φ'' + kL2 h1 (x2 + h1 φ − x1) + kV2 b² φ = h2 A_s p; a25 = kL2 h1/m1, a26 = c h2/m1, a41 = kL2/m2, a42 = c/m2, a62 = c h2/I, a63 = −kL2 h1/I (c = r_P A_s²)"
    reason: >-
      the only roll equation consistent with the printed a61, a64, a65, a66 and B02(6) = h2/I;
      the missing entries follow from differentiating eqs (1)-(4). The model is built from
      the equations of motion (M, C, K) and every printed entry is checked against it
      (entries plant.*).
  - id: c4_y2_measurement
    targets: [railway_table1, railway_fig5, railway_fig6, railway_table2]
    where: "3.1, definition of y2 and y3"
    printed: "y2 = [ẍ2 φ̇]^T, y3 = [ẍ1 ẍ2 φ̇]^T"
    corrected: "y2 = [ẍ2 φ̈]^T, y3 = [ẍ1 ẍ2 φ̈]^T"
    reason: >-
      section 2.1 and 3.2: only accelerations are measured (「それらの加速度のみを使用」),
      and eq (9) names δ_φ the roll angular-acceleration disturbance (車体ロール角加速度).

assumptions:
  - id: a1_weight_shapes
    targets: [railway_table1, railway_fig4, railway_fig5, railway_fig6, railway_fig7,
              railway_fig8, railway_fig9, railway_table2]
    parameter: "body weights W_yAL, W_yBL (eqs 10-15 lost)"
    value: "(1/γ)·wc/(s + wc), fA = 3 Hz (types 1/3), fB = 15 Hz (types 2/4); W_yR = 20·W_yL (printed)"
    reason: >-
      the text says W_yA shapes the first natural frequency (2.2 Hz) and W_yB the band from the
      first to the second (11.8 Hz), and that γ is a gain factor of the weights; the spec's
      first-order low-pass with corners just above each band is used.
  - id: a2_control_weight
    targets: [railway_table1, railway_fig4, railway_fig5, railway_fig6, railway_fig7,
              railway_fig8, railway_fig9, railway_table2]
    parameter: "control weight W_u"
    value: "cu·((s + 2π·8)/(s + 2π·0.5))^2, cu = 1.661e-4 (calibrated)"
    reason: >-
      「低周波数領域での振動増大を抑制できるように設定」: a weight larger at low frequency.
      The gain cu is not printed; the type-2 threshold scales exactly as 1/cu, so cu was
      calibrated once (Brent search, cu = 1.0e-3 gives threshold 15.778, cu = 1.0e-3 ×
      15.778/95 = 1.661e-4) so that type 2 loses controller stability at γ ≈ 95 (entry
      fig5.type2_threshold, kind calibration).
  - id: a3_y3_noise
    targets: [railway_table1, railway_fig5, railway_fig6, railway_fig7, railway_fig8,
              railway_fig9, railway_table2]
    parameter: "fictitious measurement disturbance of y3 (types 3/4)"
    value: "d = (1e-3, 1e-3, 1e-4) for (ẍ1, ẍ2, φ̈)"
    reason: >-
      the Riccati synthesis needs D21 of full row rank; the paper gives d only for y2
      (d_x2 = 1.0, d_φ = 0.1). This choice fixes the pinned closed-loop pole at
      −d_x2/√2 (the flat α_cm of Fig. 9) and type 4's stability advantage (weight study).
  - id: a4_backoff
    targets: [railway_fig5, railway_fig6, railway_fig7, railway_fig8, railway_fig9,
              railway_table2]
    parameter: "level of the central controller"
    value: "1.01 × the optimal level (checked Riccati bisection, rtol 1e-4)"
    reason: "the paper does not say how close to the optimum MATLAB's hinfsyn stopped; α_Km depends on it"
  - id: a5_weights_on_noise_free_outputs
    targets: [railway_fig5, railway_fig6, railway_fig7, railway_fig8, railway_fig9,
              railway_table2]
    parameter: "what W_y weighs"
    value: "the noise-free accelerations (the fictitious disturbances of eq 9 enter y only)"
    reason: "eq (9) modifies only the measurement equation (8); z_y is the performance output"
  - id: a6_roll_inertia
    targets: [railway_fig8, railway_fig9, railway_fig10]
    parameter: "body roll inertia when the body mass varies"
    value: "fixed at I = 1.04 kg m^2 (config mass.roll_inertia: fixed)"
    reason: >-
      not stated; the scale model's mass was changed with ballast, whose own inertia about
      the body's roll axis is small. It shifts the stability bounds of the 30.2 kg type-4
      design: 0.288-3.753 with I fixed, 0.36-3.42 with I scaled with m2 (reported in the
      notes of fig9.*_flat_spread).
  - id: a7_lqg_tuning
    targets: [railway_fig10]
    parameter: "LQG controller of ref (4) (not available)"
    value: "cost ∫(ẍ2² + (20 φ̈)² + 1e-6 u²)dt; Kalman filter with W = 1 on x_R', V = 1e-4 per measured acceleration (y3)"
    reason: "the appendix only shows the result; the tuning is our own, with the same 20x roll weighting as the H∞ weights"
  - id: a8_sampled_data
    targets: [railway_fig6, railway_fig7, railway_fig8]
    parameter: "how the discretised controller is evaluated"
    value: "stability: discrete loop with the ZOH-discretised vehicle (exact at the samples); responses: fundamental component of the sampled-data loop; reference variant Tustin + one-sample delay (config sampling.reference), used for Figs 6 (5 ms) and 8 (1 ms)"
    reason: "the DSP implementation (discretisation, computation delay) is not described; all four variants are reported in Fig. 7"

entries:
  # ------------------------------------------------------------ Table 1 and the plant (2.2)
  - id: table1.type3_measured
    target: railway_table1
    quantity: "accelerations measured by type 3 (and 4)"
    value: "x1_ddot x2_ddot phi_ddot"
    source: "Table 1, 'Measured acc.': 'Body lateral, Body roll, Bogie lateral' for types 3, 4"
    kind: table
  - id: table1.type2_shape
    target: railway_table1
    quantity: "body-weight shape of type 2"
    value: "B"
    source: "Table 1, 'Weight func.': 'Wyol Wyon' (W_yBL, W_yBR) for type 2 (OCR garbled)"
    kind: table
  - id: plant.a21
    target: railway_table1
    quantity: "A0(2,1) of the model built from M, C, K vs the printed a21 = −(kL1 + kL2)/m1"
    value: -8266.6667
    tolerance: {rel: 1.0e-7}
    tolerance_reason: "the printed formula evaluated at the printed parameters, to 8 digits"
    source: "2.2, 「a21 = −(kL1 + kL2)/m1」 with m1 = 30.0 kg, kL1 = 230 kN/m, kL2 = 18.0 kN/m"
    kind: text
  - id: plant.a22
    target: railway_table1
    quantity: "A0(2,2) vs the printed a22 = −r_P A_s²/m1"
    value: -66.145833
    tolerance: {rel: 1.0e-7}
    tolerance_reason: "the printed formula evaluated at the printed parameters, to 8 digits"
    source: "2.2, 「a22 = −r_P A5²/m1」 (A5 = A_s, correction c2)"
    kind: text
  - id: plant.a43
    target: railway_table1
    quantity: "A0(4,3) vs the printed a43 = −kL2/m2"
    value: -596.02649
    tolerance: {rel: 1.0e-7}
    tolerance_reason: "the printed formula evaluated at the printed parameters, to 8 digits"
    source: "2.2, 「a43 = −kL2/m2」"
    kind: text
  - id: plant.a46
    target: railway_table1
    quantity: "A0(4,6) vs the printed a46 = −r_P A_s² h2/m2"
    value: -13.141556
    tolerance: {rel: 1.0e-7}
    tolerance_reason: "the printed formula evaluated at the printed parameters, to 8 digits"
    source: "2.2, 「a46 = −r_P A5² h2/m2」"
    kind: text
  - id: plant.a65
    target: railway_table1
    quantity: "A0(6,5) vs the printed a65 = −(kL2 h1² + kV2 b²)/I"
    value: -902.01731
    tolerance: {rel: 1.0e-7}
    tolerance_reason: "the printed formula evaluated at the printed parameters, to 8 digits"
    source: "2.2, 「a65 = −(kL2 h1² + kV2 b²)/I」 with 2b = 0.400 m"
    kind: text
  - id: plant.a66
    target: railway_table1
    quantity: "A0(6,6) vs the printed a66 = −r_P A_s² h2²/I"
    value: -76.322115
    tolerance: {rel: 1.0e-7}
    tolerance_reason: "the printed formula evaluated at the printed parameters, to 8 digits"
    source: "2.2, 「a66 = −r_P A5² h2²/I」"
    kind: text
  - id: plant.b01_2
    target: railway_table1
    quantity: "B01(2) vs the printed kL1/m1"
    value: 7666.6667
    tolerance: {rel: 1.0e-7}
    tolerance_reason: "the printed formula evaluated at the printed parameters, to 8 digits"
    source: "2.2, 「B01 = [0 kL1/m1 0 0 0 0]^T」"
    kind: text
  - id: plant.b02_6
    target: railway_table1
    quantity: "B02(6) vs the printed h2/I"
    value: 0.19230769
    tolerance: {rel: 1.0e-7}
    tolerance_reason: "the printed formula evaluated at the printed parameters, to 8 digits"
    source: "2.2, 「B02 = [0 −1/m1 0 1/m2 0 h2/I]^T」"
    kind: text
  - id: plant.f1_hz
    target: railway_table1
    quantity: "first natural frequency (lower sway) of the uncontrolled vehicle [Hz]"
    value: 2.20
    tolerance: {abs: 0.005}
    tolerance_reason: "half a unit of the spec's last digit"
    source: "spec 004 §Plant: 「−0.180 ± 13.81j (f1 = 2.20 Hz, zeta 0.013, lower sway)」 (not printed in the paper)"
    kind: derived
  - id: plant.zeta1
    target: railway_table1
    quantity: "damping ratio of the lower-sway mode"
    value: 0.013
    tolerance: {abs: 0.0005}
    tolerance_reason: "half a unit of the spec's last digit"
    source: "spec 004 §Plant: 「zeta 0.013」"
    kind: derived
  - id: plant.f2_hz
    target: railway_table1
    quantity: "second natural frequency (bogie lateral) [Hz]"
    value: 11.81
    tolerance: {abs: 0.005}
    tolerance_reason: "half a unit of the spec's last digit"
    source: "spec 004 §Plant: 「−5.65 ± 73.98j (f2 = 11.81 Hz, bogie lateral)」"
    kind: derived
  - id: plant.second_order_rel_error
    target: railway_table1
    quantity: "max relative difference, velocity-acceleration form (5) vs the second-order model (poles, w→x2' vs x_R→x2, u→x2' vs (p_v→x2)/A_s on 1-40 Hz)"
    value: 1.0e-9
    compare: le
    tolerance_reason: "double-precision linear algebra on well-conditioned 6x6 systems (observed ~1e-14)"
    source: "spec 004 §Plant: 「Cross-check the state-space model against a second-order model」"
    kind: derived
  # ------------------------------------------------------------ Fig. 4
  - id: fig4.w_bl_dc
    target: railway_fig4
    quantity: "|W_yBL(0)| at γ = 50"
    value: 0.02
    tolerance: {rel: 1.0e-9}
    tolerance_reason: "exact: the 1/γ factor of the weights (spec)"
    source: "3.2: 「ẍ2 に対する重み W_yAL, W_yBL は、γ = 50 のときのもの」"
    kind: derived
  - id: fig4.acc_peak_hz
    target: railway_fig4
    quantity: "frequency of the low-frequency peak of the uncontrolled |ẍ2/x_R| [Hz]"
    value: 2.20
    tolerance: {abs: 0.03}
    tolerance_reason: "grid step of the 600-point log grid on 0.1-100 Hz at 2.2 Hz (~0.025 Hz)"
    source: "3.2: 「車体左右加速度の応答特性についても、あわせて図中に示す」; first natural frequency of the plant"
    kind: derived
  - id: fig4.w_u_dc_over_hf
    target: railway_fig4
    quantity: "|W_u| at 0.1 Hz over |W_u| at 100 Hz (W_u penalises low frequencies)"
    value: 1.0
    compare: ge
    tolerance_reason: "qualitative: the weight must be larger at low frequency"
    source: "3.2: 「制御入力 u に対する重み (W_u) については、低周波数領域での振動増大を抑制できるように設定する」 (checks the assumed shape a2 against the text; not agreement)"
    kind: derived
  # ------------------------------------------------------------ Fig. 5 (4.1.1)
  - id: fig5.type2_threshold
    target: railway_fig5
    quantity: "γ below which the type-2 central controller has unstable poles (α_Km > 0)"
    value: 95.0
    tolerance: {abs: 2.5}
    tolerance_reason: "「約95」: a value read to the nearest 5 in γ"
    source: "4.1.1: 「タイプ2の場合、γを約95より小さくすると、安定性は著しく劣化している」"
    kind: calibration
    note: "used to fix the W_u gain cu (assumption a2); not agreement"
  - id: fig5.type2_unstable_below_threshold
    target: railway_fig5
    quantity: "every type-2 grid design below the threshold has α_Km > 0 (sharp degradation, no recovery)"
    value: true
    source: "4.1.1: 「γを約95より小さくすると、安定性は著しく劣化している」"
    kind: claim
  - id: fig5.type4_min_stable_gamma
    target: railway_fig5
    quantity: "smallest grid γ above which every type-4 central controller is stable (α_Km < 0)"
    value: 1.0
    compare: le
    tolerance_reason: "the claim is 'down to γ = 1', the lower end of the computed range"
    source: "4.1.1: 「タイプ4では計算上, γを1まで小さくしても安定性は保たれる」"
    kind: claim
    expect: discrepancy
    explanation: >-
      With the assumed weights (a1-a3) and the calibrated cu the type-4 central controller
      becomes mildly unstable at small γ (α_Km ≈ +0.27 at γ = 3, +1.8 at γ = 1, against
      −7e-4 above; type 2 reaches +1e4): on the 24-point grid the smallest γ above which
      every design is stable is 3.98 (the crossing lies near 3.4); stable up to 200. The spec's
      feasibility study found the same (3.4-4.9 with this W_u) and full stability to γ = 1
      with the variant W_u ∝ ((s + 2π·2)/(s + 2π·0.1))². railway_weight_study confirms it:
      with that W_u shape (cu recalibrated) or with a back-off of 1.001 instead of 1.01,
      type 4 is stable on the whole grid down to γ = 0.1; the roll factor (10-40), the
      y3 noise (x0.1-x10) and fB (10-20 Hz) leave the limit at 2.9-4.6. The claim thus
      depends on two unprinted choices (W_u shape, distance to the optimum). Type 4 is far
      more stable than type 2 (threshold ≈ 95, advantage ≥ 15x in every variant), which is
      the paper's point.
  - id: fig5.type4_alpha_km_larger
    target: railway_fig5
    quantity: "α_Km of type 4 at γ = 40 (its 5 ms limit) exceeds α_Km of type 2 at γ = 95"
    value: true
    source: "4.1.1: 「両者を安定な制御が可能な α_Km の最大値で比較するとタイプ4のほうが大きく、安定性の余裕が小さい」"
    kind: claim
  # ------------------------------------------------------------ Fig. 6 (4.1.2), simulated counterpart
  - id: fig6.type2_minus_type1_mid_db
    target: railway_fig6
    quantity: "mean dB of |x2/x_R| on 3-10 Hz, type 2 (γ = 95) minus type 1 (γ = 150); 'hardly any improvement' = type 2 gains less than 1 dB"
    value: -1.0
    compare: ge
    tolerance_reason: "1 dB: the smallest difference readable on the paper's dB-scale plots; band and bound fixed before the responses were computed"
    source: "4.1.2: 「タイプ2ではほとんど制振効果の改善は見られない」"
    kind: claim
  - id: fig6.type4_minus_type3_mid_db
    target: railway_fig6
    quantity: "mean dB of |x2/x_R| on 3-10 Hz, type 4 (γ = 40) minus type 3 (γ = 75); 'improvement' = type 4 at least 1 dB lower"
    value: -1.0
    compare: le
    tolerance_reason: "1 dB, as fig6.type2_minus_type1_mid_db; fixed before the responses were computed"
    source: "4.1.2: 「タイプ4では中間周波数領域での制振効果の改善が見られる」"
    kind: claim
    expect: discrepancy
    explanation: >-
      With continuous controllers at the Table 2 γ and the assumed weights, type 4 is
      2.96 dB worse than type 3 on 3-10 Hz (band means −5.26 vs −8.23 dB); the W_yB weight
      with a 15 Hz corner spreads the effort over a wider band and lowers the 2.2 Hz
      reduction. The paper's improvement is measured on the rig (5 ms sampling, model error),
      where type 3's controller stability limited what could be applied; the simulated
      counterpart cannot reproduce an effect the paper attributes to robustness to model
      error (「モデル誤差の影響が低減される」).
  - id: fig6.sampled_type2_minus_type1_mid_db
    target: railway_fig6
    quantity: "as fig6.type2_minus_type1_mid_db with the Riccati controllers in the sampled-data loop at the experiment's 5 ms (Tustin + one-sample delay); nan when a loop is unstable (no steady-state response)"
    value: -1.0
    compare: ge
    tolerance_reason: "1 dB: the smallest difference readable on the paper's dB-scale plots; band and bound fixed before the responses were computed"
    source: "4.1.2: 「タイプ2ではほとんど制振効果の改善は見られない」, with 「各コントローラはサンプリング周期は5msとし」"
    kind: claim
    expect: discrepancy
    explanation: >-
      The type-2 loop at γ = 95 is unstable with its controller sampled at 5 ms (spectral
      radius 2.32 with Tustin + one-sample delay, unstable modes at 62.4 Hz; 2.3-4.8 over
      the four discretisations), so there is no steady-state response to compare and the
      obtained value is nan. In the model the sampled type-2 loop is stable only from
      γ ≈ 126-159 at 5 ms (fig7), above the Table 2 value 95 that ran on the rig. The
      other sampled loops are stable (type 1: −8.60 dB sampled, −8.55 dB continuous).
  - id: fig6.sampled_type4_minus_type3_mid_db
    target: railway_fig6
    quantity: "as fig6.type4_minus_type3_mid_db with the Riccati controllers in the sampled-data loop at 5 ms (Tustin + one-sample delay)"
    value: -1.0
    compare: le
    tolerance_reason: "1 dB, as fig6.type2_minus_type1_mid_db; fixed before the responses were computed"
    source: "4.1.2: 「タイプ4では中間周波数領域での制振効果の改善が見られる」, with 「サンプリング周期は5msとし」"
    kind: claim
    expect: discrepancy
    explanation: >-
      Sampled at 5 ms type 4 is still 1.35 dB worse than type 3 on 3-10 Hz (band means
      −6.85 vs −8.20 dB): sampling with the one-sample delay lowers type 4's band mean by
      1.6 dB against its continuous loop (−5.26 dB) and leaves type 3 almost unchanged
      (−8.20 against −8.23 dB), which narrows the continuous gap of 2.96 dB but does not
      reverse it. See fig6.type4_minus_type3_mid_db for the weights.
  - id: fig6.sampled_all_stable
    target: railway_fig6
    quantity: "the sampled-data loop (5 ms, Tustin + one-sample delay, ZOH vehicle) of every type at its Table 2 γ has spectral radius < 1"
    value: true
    source: "4.1.2: 「各コントローラはサンプリング周期は5msとし、それぞれ実験上、最良とみなせるものを用いた」 and Table 2 (all four controllers ran on the rig)"
    kind: claim
    expect: discrepancy
    explanation: >-
      Types 1, 3 and 4 are stable (spectral radius 0.99811, 1 − 3.54e-6 and 1 − 3.54e-6;
      the last two are the pinned pole e^{−T d_x2/√2}), type 2 at γ = 95 is not: spectral
      radius 2.32 (modes at 62.4 Hz). The model's type-2 sampled loop needs γ ≥ 126-159
      at both periods (fig7.type2_1ms_no_help), so the printed γ = 95 for type 2 at 5 ms
      does not reproduce with the assumed weights; its continuous loop is stable
      (table2.type2_loop_stable) and its controller stability is the calibration point.
  # ------------------------------------------------------------ Table 2
  - id: table2.type1_loop_stable
    target: railway_table2
    quantity: "closed loop of the type-1 design at γ = 150 is stable (α_cm < 0)"
    value: true
    source: "Table 2: 「Type 1: 150」, used in the experiments of Fig. 6 (so a working loop)"
    kind: claim
  - id: table2.type1_controller_stable
    target: railway_table2
    quantity: "type-1 controller at γ = 150 is stable (α_Km < 0)"
    value: true
    source: "Table 2 with 4.1.1 (controllers used on the rig were stable)"
    kind: claim
  - id: table2.type2_loop_stable
    target: railway_table2
    quantity: "closed loop of the type-2 design at γ = 95 is stable"
    value: true
    source: "Table 2: 「Type 2: 95」"
    kind: claim
    note: "type 2's controller stability at γ = 95 is the calibration point (fig5.type2_threshold), not checked here"
  - id: table2.type3_loop_stable
    target: railway_table2
    quantity: "closed loop of the type-3 design at γ = 75 is stable"
    value: true
    source: "Table 2: 「Type 3: 75」"
    kind: claim
  - id: table2.type3_controller_stable
    target: railway_table2
    quantity: "type-3 controller at γ = 75 is stable"
    value: true
    source: "Table 2 with 4.1.1"
    kind: claim
  - id: table2.type4_loop_stable
    target: railway_table2
    quantity: "closed loop of the type-4 design at γ = 40 is stable"
    value: true
    source: "Table 2: 「Type 4: 40」"
    kind: claim
  - id: table2.type4_controller_stable
    target: railway_table2
    quantity: "type-4 controller at γ = 40 is stable"
    value: true
    source: "Table 2 with 4.1.1"
    kind: claim
  # ------------------------------------------------------------ Fig. 7 (4.1.1, 4.1.2)
  - id: fig7.type4_5ms_min_gamma
    target: railway_fig7
    quantity: "smallest γ (sweep grid) above which the type-4 loop with the controller discretised at 5 ms (Tustin + one-sample delay) is stable"
    value: 40.0
    tolerance: {rel: 0.26}
    tolerance_reason: "one step of the 24-point log grid on [1, 200] (ratio 1.259)"
    source: "4.1.2: 「サンプリング周期5msでの実験は γ = 40 が限界であるが」"
    kind: text
    expect: discrepancy
    explanation: >-
      The sampled-data model loop (ZOH plant, exact at the sampling instants) stays stable
      down to γ ≈ 8 at 5 ms (5.0-8.0 over Tustin/ZOH with and without delay): the printed 40
      is an experimental limit of the rig, which adds model error, actuator dynamics and
      quantisation that the model does not have. The spec's study found 6-18.
  - id: fig7.type4_1ms_min_gamma
    target: railway_fig7
    quantity: "the same at 1 ms"
    value: 10.0
    tolerance: {rel: 0.26}
    tolerance_reason: "one step of the 24-point log grid on [1, 200] (ratio 1.259)"
    source: "4.1.2: 「1msにすると γ = 10 まで安定な制御を行うことができた」"
    kind: text
    expect: discrepancy
    explanation: >-
      At 1 ms the model loop is stable down to γ ≈ 2.5 (1.0-4.0 over the four
      discretisations; the lower end is bounded by the continuous type-4 controller, which
      itself turns unstable below γ ≈ 3.4). As for 5 ms, the printed value is an experimental
      limit; the spec's study found 1-6.
  - id: fig7.type4_1ms_helps
    target: railway_fig7
    quantity: "type 4: the smallest stable γ at 1 ms is below that at 5 ms"
    value: true
    source: "4.1.1: 「タイプ4についてサンプリング周期を1msまで短縮する制御では、γを下げても安定な制御が可能であった」"
    kind: claim
  - id: fig7.type2_1ms_no_help
    target: railway_fig7
    quantity: "type 2: the smallest stable γ at 1 ms is not below that at 5 ms"
    value: true
    source: "4.1.1: 「タイプ2では…1msでは5msの場合よりもγ値を小さくすることができなかった」"
    kind: claim
    note: "the model limits are ≈126-159 at both periods (spec: 130-200); the paper's reason (a zero near z = 1) is checked in fig7.type2_zero_closer_than_type4 and does not single out type 2 in the model"
  - id: fig7.1ms_better_response
    target: railway_fig7
    quantity: "mean dB of |x2/x_R| on 3-10 Hz: 1 ms at γ = 10 below 5 ms at γ = 40 (Tustin + delay)"
    value: true
    source: "4.1.2: 「サンプリング周期を5msから1msに短縮することにより、さらに大幅な制振性能の改善が可能となる」"
    kind: claim
  - id: fig7.type2_zero_distance_1ms
    target: railway_fig7
    quantity: "|1 − z| of the real zero nearest to z = 1 over the channels of the type-2 Riccati controller (γ = 95) discretised at 1 ms (Tustin + one-sample delay)"
    value: 8.974e-4
    tolerance: {rel: 1.0e-3}
    tolerance_reason: "closed form from the continuous zero quoted to 4 digits; the central controller moves slightly with the bisection's optimal level (rtol 1e-4)"
    source: "project cross-check: Tustin image |s|T/(1 + |s|T/2) of the continuous zero s = −0.8978 1/s of the ẍ2 channel (zeros of the continuous channel, control.zeros); the one-sample delay adds a pole only"
    kind: derived
  - id: fig7.type2_zero_distance_5ms
    target: railway_fig7
    quantity: "the same at 5 ms"
    value: 4.479e-3
    tolerance: {rel: 1.0e-3}
    tolerance_reason: "as fig7.type2_zero_distance_1ms"
    source: "project cross-check: |s|T/(1 + |s|T/2) with s = −0.8978 1/s, T = 5 ms"
    kind: derived
  - id: fig7.type4_zero_distance_1ms
    target: railway_fig7
    quantity: "|1 − z| of the real zero nearest to z = 1 over the channels of the type-4 Riccati controller (γ = 10, Fig. 7's 1 ms design) discretised at 1 ms (Tustin + one-sample delay)"
    value: 7.066e-7
    tolerance: {rel: 1.0e-3}
    tolerance_reason: "as fig7.type2_zero_distance_1ms"
    source: "project cross-check: |s|T/(1 + |s|T/2) of the continuous zero s = −7.066e-4 1/s of the φ̈ channel"
    kind: derived
  - id: fig7.type2_zero_closer_than_type4
    target: railway_fig7
    quantity: "at 1 ms the type-2 controller (γ = 95) has a real zero closer to z = 1 than the type-4 controller (γ = 10): nearest over the channels, Tustin + one-sample delay"
    value: true
    source: "4.1.1: 「タイプ2では,サンプリング周期を短縮すると実軸上の1に極めて近い位置に零点が現れるため安定性に問題が生じ」"
    kind: claim
    expect: discrepancy
    explanation: >-
      A slow continuous zero s0 of any controller maps to 1 − |s0|T/(1 + |s0|T/2) under
      Tustin (≈ e^{s0 T}), so zeros approach z = 1 in proportion to the sampling period for
      every type. Type 2's nearest real zero is at 1 − 8.97e-4 at 1 ms (1 − 4.48e-3 at 5 ms;
      ẍ2 channel, s0 = −0.898 1/s, next to a controller pole at 1 − 9.96e-4); type 4's is at
      1 − 7.07e-7 (φ̈ channel, s0 = −7.07e-4 1/s), three orders of magnitude closer, and it
      nearly cancels the controller pole at 1 − 6.93e-7 (gap 1.4e-8). In the model a zero
      near 1 does not single out type 2. The model's type-2 sampled loop at γ = 95 is
      unstable at both periods through modes far from z = 1 (62.4 Hz at 5 ms, 214 Hz at
      1 ms), which also reproduces 'no gain from 1 ms' (fig7.type2_1ms_no_help) for another
      reason. The rig's controller realisation and word length are not described and not
      modelled.
  # ------------------------------------------------------------ Fig. 8 (4.2), simulated counterpart
  - id: fig8.all_stable
    target: railway_fig8
    quantity: "every loop of Fig. 8 (designs 30.2 / 50.2 kg, plants 30.2, 40.2, 50.2 kg) is stable"
    value: true
    source: "4.2: 「車体質量が増加する場合および減少する場合の両方において」 (all six conditions were run)"
    kind: claim
  - id: fig8.increase_peak_change_db
    target: railway_fig8
    quantity: "largest rise of the peak |x2/x_R| over 1-40 Hz when the mass increases (design 30.2 kg, plants 40.2, 50.2 kg) against the nominal plant [dB]"
    value: 3.0
    compare: le
    tolerance_reason: "'no marked degradation' taken as a peak rise of at most 3 dB (factor √2); bound fixed before the responses were computed"
    source: "4.2: 「顕著な制振効果の劣化は認められない」 (Fig. 8(a))"
    kind: claim
  - id: fig8.decrease_peak_change_db
    target: railway_fig8
    quantity: "the same when the mass decreases (design 50.2 kg, plants 40.2, 30.2 kg) [dB]"
    value: 3.0
    compare: le
    tolerance_reason: "as fig8.increase_peak_change_db"
    source: "4.2: 「顕著な制振効果の劣化は認められない」 (Fig. 8(b))"
    kind: claim
    expect: discrepancy
    explanation: >-
      The 50.2 kg design on the 30.2 kg body raises the peak |x2/x_R| from 4.14 to 6.38
      (+3.77 dB, at the lower sway mode); 40.2 kg gives +1.0 dB. The loop stays stable
      (fig8.all_stable) and the mass increase direction passes (+1.1 dB), so the
      qualitative robustness holds but the decrease direction exceeds the 3 dB bound with
      the assumed weights.
  - id: fig8.heavy_design_less_effective
    target: railway_fig8
    quantity: "at the design mass, the 50.2 kg design reduces |x2/x_R| less than the 30.2 kg design (mean dB of controlled/uncontrolled on 1-40 Hz)"
    value: true
    source: "4.2: 「半車体質量が 50.2 kg のほうが 30.2 kg よりもノミナル条件での制振効果が小さい」"
    kind: claim
    expect: discrepancy
    explanation: >-
      In the model the heavier design reduces more (−1.45 dB mean against −0.60 dB). The
      paper attributes its result to using the same weights and γ for both masses, which
      is what is done here; the measured difference is not reproduced by the model.
  - id: fig8.sampled_all_stable
    target: railway_fig8
    quantity: "every loop of Fig. 8 with the Riccati controller sampled at the experiment's 1 ms (Tustin + one-sample delay, ZOH vehicle) has spectral radius < 1"
    value: true
    source: "4.2: 「サンプリング周期は1 ms(γ=10)としている」; 「車体質量が増加する場合および減少する場合の両方において」 (all six conditions were run)"
    kind: claim
    note: "the spectral radius is the pinned pole e^{−T d_x2/√2} = 1 − 7.07e-7 in all six loops"
  - id: fig8.sampled_increase_peak_change_db
    target: railway_fig8
    quantity: "as fig8.increase_peak_change_db with the Riccati controller in the sampled-data loop at 1 ms (Tustin + one-sample delay) [dB]"
    value: 3.0
    compare: le
    tolerance_reason: "'no marked degradation' taken as a peak rise of at most 3 dB (factor √2); bound fixed before the responses were computed"
    source: "4.2: 「顕著な制振効果の劣化は認められない」 (Fig. 8(a)), 「サンプリング周期は1 ms」"
    kind: claim
  - id: fig8.sampled_decrease_peak_change_db
    target: railway_fig8
    quantity: "as fig8.decrease_peak_change_db with the Riccati controller in the sampled-data loop at 1 ms (Tustin + one-sample delay) [dB]"
    value: 3.0
    compare: le
    tolerance_reason: "as fig8.increase_peak_change_db"
    source: "4.2: 「顕著な制振効果の劣化は認められない」 (Fig. 8(b)), 「サンプリング周期は1 ms」"
    kind: claim
    expect: discrepancy
    explanation: >-
      Sampled at 1 ms the 50.2 kg design on the 30.2 kg body raises the peak |x2/x_R| from
      4.07 to 6.27 (+3.75 dB, at the lower sway mode), 40.2 kg gives +1.04 dB; the
      continuous loop gives +3.77 dB (fig8.decrease_peak_change_db). Sampling at 1 ms
      lowers every peak by 1.5-2.0 % and does not change the outcome.
  # ------------------------------------------------------------ Fig. 9 (4.2)
  - id: fig9.m30_2_flat_spread
    target: railway_fig9
    quantity: "relative spread (max−min)/|mean| of α_cm over mass ratio 0.6-1.66, design 30.2 kg"
    value: 0.10
    compare: le
    tolerance_reason: "'ほぼ一定' taken as within ±5 % of the mean; bound fixed before computing"
    source: "4.2: 「車体の質量比が約60%以上で安定性はほぼ一定に維持されている」"
    kind: claim
    note: >-
      passes for a structural reason: α_cm is a closed-loop pole pinned at −d_x2/√2 by the
      s = 0 zeros of the acceleration measurement (fig9.*_plateau), independent of m2; it
      says nothing about the other poles.
  - id: fig9.m50_2_flat_spread
    target: railway_fig9
    quantity: "the same for the 50.2 kg design"
    value: 0.10
    compare: le
    tolerance_reason: "as fig9.m30_2_flat_spread"
    source: "4.2: 「約60%以上で安定性はほぼ一定」"
    kind: claim
  - id: fig9.m30_2_plateau
    target: railway_fig9
    quantity: "median α_cm on 0.6-1.66 (design 30.2 kg) against the pinned pole −d_x2/√2 = −1e-3/√2"
    value: -7.0710678e-4
    tolerance: {rel: 1.0e-4}
    tolerance_reason: "the closed form; the eigenvalue solver is accurate to ~1e-9 relative"
    source: "spec 004 §Figures: 「the flat level is a pole pinned at −d/√2 by the s = 0 zeros of acceleration measurement」"
    kind: derived
  - id: fig9.m50_2_plateau
    target: railway_fig9
    quantity: "the same for the 50.2 kg design"
    value: -7.0710678e-4
    tolerance: {rel: 1.0e-4}
    tolerance_reason: "the closed form"
    source: "spec 004 §Figures"
    kind: derived
  - id: fig9.m30_2_lower_limit_ratio
    target: railway_fig9
    quantity: "mass ratio below which the 30.2 kg design loses stability ('rapidly unstable below about 60 %')"
    value: 0.6
    tolerance: {abs: 0.1}
    tolerance_reason: "「約60%」 read to the nearest 10 %"
    source: "4.2: 「それ以下では急激に不安定方向に変化する」"
    kind: claim
    expect: discrepancy
    explanation: >-
      The model loop stays stable down to a mass ratio of 0.288 (m2 = 8.69 kg) and the
      flat α_cm is the pinned pole down to there. The loss at 8.69 kg does not depend on
      the controller's tuning: every LQG tuning tried, designed at 30.2 kg, loses
      stability at the same ratio 0.28778 (fig10.lower_limit_ratio), i.e. it is
      structural (the spec: the roll node passes the actuator height). The 50.2 kg design
      loses stability at 11.05 kg (ratio 0.220). The printed 60 % is not reproduced.
  - id: fig9.m30_2_lower_limit_kg
    target: railway_fig9
    quantity: "body mass at the lower stability limit of the 30.2 kg design [kg]"
    value: 8.69
    tolerance: {abs: 0.005}
    tolerance_reason: "half a unit of the spec's last digit"
    source: "spec 004 §Figures: 「loss of stability near m2 = 8.69 kg is structural」"
    kind: derived
  - id: fig9.m30_2_upper_limit_ratio
    target: railway_fig9
    quantity: "upper mass-ratio stability limit of the 30.2 kg design (I fixed)"
    value: 3.75
    tolerance: {abs: 0.005}
    tolerance_reason: "half a unit of the spec's last digit"
    source: "spec 004 §Figures / Beyond the paper: 「0.29-3.75 with I fixed」, 「stable up to ~3.75x design mass」"
    kind: derived
  - id: fig9.m50_2_lower_limit_ratio
    target: railway_fig9
    quantity: "lower mass-ratio stability limit of the 50.2 kg design"
    value: 0.6
    compare: ge
    tolerance_reason: "the claim read as a bound: unstable below about 60 %"
    source: "4.2: 「それ以下では急激に不安定方向に変化する」 (both designs, Fig. 9)"
    kind: claim
    expect: discrepancy
    explanation: "the 50.2 kg design is stable down to a ratio of 0.220 (11.05 kg); see fig9.m30_2_lower_limit_ratio"
  - id: fig9.m50_2_lower_limit_kg
    target: railway_fig9
    quantity: "body mass at the lower stability limit of the 50.2 kg design [kg] (reported)"
    value: 5.0
    compare: ge
    tolerance_reason: "reported value; the bound only excludes a degenerate search result"
    source: "project: structural lower limit, compare fig9.m30_2_lower_limit_kg"
    kind: derived
  - id: fig9.m50_2_upper_limit_ratio
    target: railway_fig9
    quantity: "upper mass-ratio stability limit of the 50.2 kg design (reported; beyond the paper)"
    value: 1.66
    compare: ge
    tolerance_reason: "must cover the experimental range (50.2/30.2 = 1.66) for the claim of robustness"
    source: "4.2 / 5.(3): 「現実的な質量比の変動範囲で安定性が維持されており」"
    kind: claim
  # ------------------------------------------------------------ Fig. 10 (appendix, LQG)
  - id: fig10.best_ratio
    target: railway_fig10
    quantity: "mass ratio (on 0.6-1.66) of the most negative α_max of the own LQG controller"
    value: 1.0
    tolerance: {abs: 0.2}
    tolerance_reason: "'near 100 %' read as 80-120 %"
    source: "4.2: 「LQG コントローラでは、質量比が100%付近のときが最も安定であり」"
    kind: claim
    expect: discrepancy
    explanation: >-
      Ref (4)'s LQG is not available. With pure acceleration measurements every LQG tuning
      tried (ρ = 1e-8…1e-4, W = 1…1e6, V = 1e-8…1e-2, y2 and y3: 18 tunings) has a
      closed-loop pole pinned at −√(V/W)/√2-like values near zero that dominates α_max
      on the whole lower side, so α_max is flat for ratios ≤ 1 and the minimum is at the
      lower end of the range (0.60 here); no tuning tried shows a minimum near 100 %.
  - id: fig10.decrease_worse_than_increase
    target: railway_fig10
    quantity: "α_max at ratio 0.6 exceeds α_max at 1.66 (stability drops more for decreasing mass)"
    value: true
    source: "4.2: 「変動が生ずると安定性の低下が、特に質量比が減少する方向で著しい」"
    kind: claim
    expect: discrepancy
    explanation: >-
      The own LQG (ρ = 1e-6, y3) is flat at the pinned pole for decreasing mass and loses
      stability for increasing mass (unstable above 1.19): the opposite direction.
      Cheaper control (ρ = 1e-8) narrows the upper limit to 1.06; ρ ≥ 1e-4 keeps it
      stable to 20x. The paper's direction is not reproduced by any tuning tried.
  - id: fig10.lqg_range_narrower_than_hinf
    target: railway_fig10
    quantity: "the LQG stability range in mass ratio lies inside that of the H∞ type-4 design"
    value: true
    source: "abstract and 4.2: 「文献(4)で示された車体質量変動に対する LQG 制御の弱点が、H∞制御により改善できる」"
    kind: claim
  - id: fig10.lower_limit_ratio
    target: railway_fig10
    quantity: "lower mass-ratio stability limit of the LQG loop (same as H∞: structural)"
    value: 0.2878
    tolerance: {abs: 0.0005}
    tolerance_reason: "the H∞ value of fig9 (0.28778) to 4 digits; the two limits agree if the loss is structural"
    source: "project cross-check of the spec's 8.69 kg structural limit (8.69/30.2 = 0.2878)"
    kind: derived
  - id: table2.lmi_riccati_rel_diff
    target: railway_table2
    quantity: "max over types 1-4 of |γ_opt(LMI)/γ_opt(Riccati) − 1| at the Table 2 γ (optimal closed-loop levels)"
    value: 1.0e-3
    compare: le
    tolerance_reason: "issue 7 'done when': the two syntheses agree on the railway plant to 1e-3 (bisection rtol 1e-4, LMI solver accuracy ~1e-6)"
    source: "issue 7, part B / spec §Synthesis: 「Scaled: agrees with the checked Riccati bisection to 8e-5 relative」"
    kind: derived
  # ------------------------------------------------------------ weight study (beyond the paper)
  - id: study.cu_scaling
    target: railway_weight_study
    quantity: "type-2 threshold with cu/2 divided by twice the threshold with cu (exact 1/cu scaling)"
    value: 1.0
    tolerance: {rel: 0.04}
    tolerance_reason: "two Brent searches with xtol 2e-2 in log γ (each ±2 %)"
    source: "spec 004 §Controller design: 「the type-2 instability threshold scales exactly as 1/cu」"
    kind: derived
  - id: study.min_advantage
    target: railway_weight_study
    quantity: "smallest ratio γ*(type 2)/γ*(type 4) over all weight variants (type 4's stability advantage)"
    value: 1.0
    compare: ge
    tolerance_reason: "a bound: type 4 must reach a smaller γ than type 2 in every variant; independent of cu"
    source: "5. 結言 (1): 「コントローラの安定性向上を図るために、車体のみでなく台車に関する状態量も観測することが望ましい」"
    kind: claim
  - id: study.wu_variant_type4_limit
    target: railway_weight_study
    quantity: "type-4 stability limit with W_u ∝ ((s + 2π·2)/(s + 2π·0.1))², cu recalibrated so type 2 stays at 95 (an upper bound when type 4 is stable on the whole grid)"
    value: 1.0
    compare: le
    tolerance_reason: "the claim 'stable down to γ = 1' as a bound"
    source: "spec 004 §Figures (fig5): 「reproduced with W_u variant (s + 2π2)/(s + 2π0.1)」; 4.1.1 「γを1まで小さくしても安定性は保たれる」"
    kind: derived
