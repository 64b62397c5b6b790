# Digitized reference data of 004 谷藤・永江「鉄道車両のアクティブ制振における制振性能の改善
# (H∞制御則を適用した模型実験装置による検討)」 JSME C 62-602 (1996).
# All figures are lost in the OCR; the entries are the
# numbers printed in the text and tables, the claims of sections 4.1-4.2 as predicates, and
# derived cross-checks of the project (never counted as agreement with the paper).
doc: railway
seed: 004_e4219aca1ce8778e.txt
corrections:
- id: c1_m1_symbol
  targets:
  - railway_table1
  - railway_fig4
  - railway_fig5
  - railway_fig6
  - railway_fig7
  - railway_fig8
  - railway_fig9
  - railway_fig10
  - railway_table2
  where: 2.2, parameter list
  printed: c_53, μ_II = 3.00 × 10^1 kg
  corrected: m1 = 3.00 × 10^1 kg
  reason: the list continues with m2, I, kL1 …; the bogie mass m1 of eq (1) is the only mass missing
- id: c2_as_symbol
  targets:
  - railway_table1
  - railway_fig4
  - railway_fig5
  - railway_fig6
  - railway_fig7
  - railway_fig8
  - railway_fig9
  - railway_fig10
  - railway_table2
  where: 2.2, a22, a24, a44, a46, a64, a66
  printed: r_P A_5^2
  corrected: r_P A_s^2
  reason: A_s is the piston area of eq (4); OCR reads the subscript s as 5
- id: c3_roll_equation
  targets:
  - railway_table1
  - railway_fig4
  - railway_fig5
  - railway_fig6
  - railway_fig7
  - railway_fig8
  - railway_fig9
  - railway_fig10
  - railway_table2
  where: 2.2, eq (3) (truncated) and the A0 entries a25, a26, a41, a42, a62, a63 (lost; a43/a44 printed twice)
  printed: I φ'' + k_L2 h1 (x2 + h1 φ − x1)  [rest of eq (3) lost]; a43 = −kL2/m2, a44 = −rP A5²/m2 (twice)
  corrected: I φ'' + kL2 h1 (x2 + h1 φ − x1) + kV2 b² φ = h2 A_s p; a25 = kL2 h1/m1, a26 = c h2/m1, a41 = kL2/m2,
    a42 = c/m2, a62 = c h2/I, a63 = −kL2 h1/I (c = r_P A_s²)
  reason: the only roll equation consistent with the printed a61, a64, a65, a66 and B02(6) = h2/I; the missing entries
    follow from differentiating eqs (1)-(4). The model is built from the equations of motion (M, C, K) and every
    printed entry is checked against it (entries plant.*).
- id: c4_y2_measurement
  targets:
  - railway_table1
  - railway_fig5
  - railway_fig6
  - railway_table2
  where: 3.1, definition of y2 and y3
  printed: y2 = [ẍ2 φ̇]^T, y3 = [ẍ1 ẍ2 φ̇]^T
  corrected: y2 = [ẍ2 φ̈]^T, y3 = [ẍ1 ẍ2 φ̈]^T
  reason: 'section 2.1 and 3.2: only accelerations are measured (「それらの加速度のみを使用」), and eq (9) names δ_φ the roll
    angular-acceleration disturbance (車体ロール角加速度).'
assumptions:
- id: a1_weight_shapes
  targets:
  - railway_table1
  - railway_fig4
  - railway_fig5
  - railway_fig6
  - railway_fig7
  - railway_fig8
  - railway_fig9
  - railway_table2
  parameter: body weights W_yAL, W_yBL (eqs 10-15 lost)
  value: (1/γ)·wc/(s + wc), fA = 3 Hz (types 1/3), fB = 15 Hz (types 2/4); W_yR = 20·W_yL (printed)
  reason: the text says W_yA shapes the first natural frequency (2.2 Hz in the model) and W_yB the band from the
    first to the second (11.8 Hz in the model), and that γ is a gain factor of the weights; the simplest shape that
    does so, a first-order low-pass with its corner just above each band, is used.
  decides:
  - fig5.type2_threshold
  - fig5.type2_unstable_below_threshold
  - fig5.type4_min_stable_gamma
  - fig5.type4_alpha_km_larger
  - fig5.variant_type4_min_stable_gamma
  - fig5.type4_unstable_grid_designs
  - fig6.type2_minus_type1_mid_db
  - fig6.type4_minus_type3_mid_db
  - fig6.bogie_observation_improves_damping
  - fig6.variant_bogie_observation_db
  - fig6.variant_type4_minus_type3_mid_db
  - fig6.sampled_type2_minus_type1_mid_db
  - fig6.sampled_type4_minus_type3_mid_db
  - fig6.sampled_all_stable
  - table2.type1_loop_stable
  - table2.type1_controller_stable
  - table2.type2_loop_stable
  - table2.type3_loop_stable
  - table2.type3_controller_stable
  - table2.type4_loop_stable
  - table2.type4_controller_stable
  - table2.type4_alpha_km
  - fig7.type4_5ms_min_gamma
  - fig7.type4_1ms_min_gamma
  - fig7.type4_1ms_helps
  - fig7.type2_1ms_no_help
  - fig7.1ms_better_response
  - fig7.type2_zero_distance_1ms
  - fig7.type2_zero_distance_5ms
  - fig7.type2_zero_closer_than_type4
  - fig8.all_stable
  - fig8.unstable_loops
  - fig8.variant_all_stable
  - fig8.increase_peak_change_db
  - fig8.decrease_peak_change_db
  - fig8.heavy_design_less_effective
  - fig8.sampled_all_stable
  - fig8.sampled_increase_peak_change_db
  - fig8.sampled_decrease_peak_change_db
  - fig9.m30_2_flat_spread
  - fig9.m50_2_flat_spread
  - fig9.m30_2_lower_limit_ratio
  - fig9.m30_2_lower_limit_kg
  - fig9.m30_2_upper_limit_ratio
  - fig9.m50_2_lower_limit_ratio
  - fig9.m50_2_lower_limit_kg
  - fig9.m50_2_upper_limit_ratio
  - fig9.unstable_grid_points
  - fig9.variant_m30_2_flat_spread
  - fig9.variant_m30_2_plateau
  - fig9.variant_m50_2_plateau
  - fig9.variant_m30_2_lower_limit_kg
  - fig9.variant_m30_2_upper_limit_ratio
  - fig10.lqg_range_narrower_than_hinf
  - table2.lmi_riccati_rel_diff
  - table2.eps_type4_level_ratio
  - table2.eps_type4_alpha_cm
  - table2.eps_type4_breakdown_level_ratio
  - table2.eps_smallest_solved
  - study.cu_scaling
  - study.min_advantage
  - study.wu_variant_type4_limit
  - fig4.w_bl_dc
- id: a2_control_weight
  targets:
  - railway_table1
  - railway_fig4
  - railway_fig5
  - railway_fig6
  - railway_fig7
  - railway_fig8
  - railway_fig9
  - railway_table2
  parameter: control weight W_u
  value: cu·((s + 2π·8)/(s + 2π·0.5))^2, cu = 1.661e-4 (calibrated)
  reason: '「低周波数領域での振動増大を抑制できるように設定」: a weight larger at low frequency. The gain cu is not printed; the type-2 threshold
    scales exactly as 1/cu, so cu was calibrated once (Brent search, cu = 1.0e-3 gives threshold 15.778, cu = 1.0e-3
    × 15.778/95 = 1.661e-4) so that type 2 loses controller stability at γ ≈ 95 (entry fig5.type2_threshold, kind
    calibration).'
  decides:
  - fig5.type2_threshold
  - fig5.type2_unstable_below_threshold
  - fig5.type4_min_stable_gamma
  - fig5.type4_alpha_km_larger
  - fig5.variant_type4_min_stable_gamma
  - fig5.type4_unstable_grid_designs
  - fig6.type2_minus_type1_mid_db
  - fig6.type4_minus_type3_mid_db
  - fig6.bogie_observation_improves_damping
  - fig6.variant_bogie_observation_db
  - fig6.variant_type4_minus_type3_mid_db
  - fig6.sampled_type2_minus_type1_mid_db
  - fig6.sampled_type4_minus_type3_mid_db
  - fig6.sampled_all_stable
  - table2.type1_loop_stable
  - table2.type1_controller_stable
  - table2.type2_loop_stable
  - table2.type3_loop_stable
  - table2.type3_controller_stable
  - table2.type4_loop_stable
  - table2.type4_controller_stable
  - table2.type4_alpha_km
  - fig7.type4_5ms_min_gamma
  - fig7.type4_1ms_min_gamma
  - fig7.type4_1ms_helps
  - fig7.type2_1ms_no_help
  - fig7.1ms_better_response
  - fig7.type2_zero_distance_1ms
  - fig7.type2_zero_distance_5ms
  - fig7.type2_zero_closer_than_type4
  - fig8.all_stable
  - fig8.unstable_loops
  - fig8.variant_all_stable
  - fig8.increase_peak_change_db
  - fig8.decrease_peak_change_db
  - fig8.heavy_design_less_effective
  - fig8.sampled_all_stable
  - fig8.sampled_increase_peak_change_db
  - fig8.sampled_decrease_peak_change_db
  - fig9.m30_2_flat_spread
  - fig9.m50_2_flat_spread
  - fig9.m30_2_lower_limit_ratio
  - fig9.m30_2_lower_limit_kg
  - fig9.m30_2_upper_limit_ratio
  - fig9.m50_2_lower_limit_ratio
  - fig9.m50_2_lower_limit_kg
  - fig9.m50_2_upper_limit_ratio
  - fig9.unstable_grid_points
  - fig9.variant_m30_2_flat_spread
  - fig9.variant_m30_2_plateau
  - fig9.variant_m50_2_plateau
  - fig9.variant_m30_2_lower_limit_kg
  - fig9.variant_m30_2_upper_limit_ratio
  - fig10.lqg_range_narrower_than_hinf
  - table2.lmi_riccati_rel_diff
  - table2.eps_type4_level_ratio
  - table2.eps_type4_alpha_cm
  - table2.eps_type4_breakdown_level_ratio
  - table2.eps_smallest_solved
  - study.cu_scaling
  - study.min_advantage
  - study.wu_variant_type4_limit
  - fig4.w_bl_dc
- id: a3_y3_noise
  targets:
  - railway_table1
  - railway_fig5
  - railway_fig6
  - railway_fig7
  - railway_fig8
  - railway_fig9
  - railway_table2
  parameter: fictitious measurement disturbance of y3 (types 3/4)
  value: 'none as printed (D21 = 0: types 3/4 designed by the LMI, assumption a9_types34_lmi); regularised Riccati variant d
    = eps (1, 1, 0.1), eps = 1e-3 (config weights.y3_variant)'
  reason: §3.1 adds the fictitious disturbance only for y = y2 (line 133 「車体の加速度のみを観測する $y = y_2$ の場合、 コントローラの安定性の改善を目的として仮想外乱を 考慮した」); the earlier primary design with noise
    on y3 pinned a closed-loop pole at -d_x2/sqrt(2) on which several claims passed by construction. The variant
    is kept only to show the eps -> 0 behaviour (Table 2, part eps study) and for the Riccati-based weight study.
  decides:
  - fig5.variant_type4_min_stable_gamma
  - fig6.variant_bogie_observation_db
  - fig6.variant_type4_minus_type3_mid_db
  - table2.eps_type4_level_ratio
  - table2.eps_type4_alpha_cm
  - table2.eps_type4_breakdown_level_ratio
  - table2.eps_smallest_solved
  - fig8.variant_all_stable
  - fig9.variant_m30_2_flat_spread
  - fig9.variant_m30_2_plateau
  - fig9.variant_m50_2_plateau
  - fig9.variant_m30_2_lower_limit_kg
  - fig9.variant_m30_2_upper_limit_ratio
  - study.min_advantage
  - study.wu_variant_type4_limit
  - study.cu_scaling
  readings: >-
    eps = 0.1 ... 1e-6 tried (Table 2 eps study): the level converges to the LMI optimum (ratio
    1.00004-1.00006 down to 1e-4), alpha_cm = -eps/sqrt(2) -> 0; at 1e-5 the bisection breaks down,
    at 1e-6 it fails
- id: a4_backoff
  targets:
  - railway_fig5
  - railway_fig6
  - railway_fig7
  - railway_fig8
  - railway_fig9
  - railway_table2
  parameter: level of the central controller
  value: 1.01 × the optimal level (checked Riccati bisection, rtol 1e-4)
  reason: the paper does not say how close to the optimum MATLAB's hinfsyn stopped; α_Km depends on it
  decides:
  - fig5.type2_threshold
  - fig5.type4_min_stable_gamma
  - fig5.type4_alpha_km_larger
  - fig5.type4_unstable_grid_designs
  - table2.type4_controller_stable
  - table2.type4_alpha_km
  - study.wu_variant_type4_limit
- id: a5_weights_on_noise_free_outputs
  targets:
  - railway_fig5
  - railway_fig6
  - railway_fig7
  - railway_fig8
  - railway_fig9
  - railway_table2
  parameter: what W_y weighs
  value: the noise-free accelerations (the fictitious disturbances of eq 9 enter y only)
  reason: eq (9) modifies only the measurement equation (8); z_y is the performance output
  decides:
  - fig5.type2_threshold
  - fig5.type2_unstable_below_threshold
  - fig6.type2_minus_type1_mid_db
  - table2.type1_loop_stable
  - table2.type2_loop_stable
- id: a6_roll_inertia
  targets:
  - railway_fig8
  - railway_fig9
  - railway_fig10
  parameter: body roll inertia when the body mass varies
  value: 'fixed at I = 1.04 kg m^2 (config mass.roll_inertia: fixed)'
  reason: >-
    not stated; the scale model's mass was changed with ballast, whose own inertia about the body's
    roll axis is small. It shifts the stability bounds of the 30.2 kg type-4 designs: as printed
    (LMI) 0.288-10 (the search end) with I fixed, 0.050-10 with I scaled with m2; regularised
    Riccati variant 0.288-3.753 and 0.365-3.423 (reported in the notes of the fig9 entries).
  decides:
  - fig8.all_stable
  - fig8.unstable_loops
  - fig8.variant_all_stable
  - fig8.increase_peak_change_db
  - fig8.decrease_peak_change_db
  - fig8.heavy_design_less_effective
  - fig8.sampled_all_stable
  - fig8.sampled_increase_peak_change_db
  - fig8.sampled_decrease_peak_change_db
  - fig9.m30_2_lower_limit_ratio
  - fig9.m30_2_lower_limit_kg
  - fig9.m30_2_upper_limit_ratio
  - fig9.m50_2_lower_limit_ratio
  - fig9.m50_2_lower_limit_kg
  - fig9.m50_2_upper_limit_ratio
  - fig9.unstable_grid_points
  - fig9.variant_m30_2_lower_limit_kg
  - fig9.variant_m30_2_upper_limit_ratio
  - fig10.best_ratio
  - fig10.decrease_worse_than_increase
  - fig10.lqg_range_narrower_than_hinf
  - fig10.lower_limit_ratio
- id: a7_lqg_tuning
  targets:
  - railway_fig10
  parameter: LQG controller of ref (4) (not available)
  value: cost ∫(ẍ2² + (20 φ̈)² + 1e-6 u²)dt; Kalman filter with W = 1 on x_R', V = 1e-4 per measured acceleration
    (y3)
  reason: the appendix only shows the result; the tuning is our own, with the same 20x roll weighting as the H∞
    weights
  decides:
  - fig10.best_ratio
  - fig10.decrease_worse_than_increase
  - fig10.lqg_range_narrower_than_hinf
  - fig10.lower_limit_ratio
- id: a8_sampled_data
  targets:
  - railway_fig6
  - railway_fig7
  - railway_fig8
  parameter: how the discretised controller is evaluated
  value: 'stability: discrete loop with the ZOH-discretised vehicle (exact at the samples); responses: fundamental
    component of the sampled-data loop; reference variant Tustin + one-sample delay (config sampling.reference),
    used for Figs 6 (5 ms) and 8 (1 ms)'
  reason: the DSP implementation (discretisation, computation delay) is not described; all four variants are reported
    in Fig. 7
  decides:
  - fig6.sampled_type2_minus_type1_mid_db
  - fig6.sampled_type4_minus_type3_mid_db
  - fig6.sampled_all_stable
  - fig7.type4_5ms_min_gamma
  - fig7.type4_1ms_min_gamma
  - fig7.type4_1ms_helps
  - fig7.type2_1ms_no_help
  - fig7.1ms_better_response
  - fig7.type2_zero_distance_1ms
  - fig7.type2_zero_distance_5ms
  - fig7.type2_zero_closer_than_type4
  - fig8.sampled_all_stable
  - fig8.sampled_increase_peak_change_db
  - fig8.sampled_decrease_peak_change_db
- id: a9_types34_lmi
  targets:
  - railway_fig5
  - railway_fig6
  - railway_fig7
  - railway_fig8
  - railway_fig9
  - railway_fig10
  - railway_table2
  parameter: synthesis of the as-printed types 3/4 (D21 = 0)
  value: >-
    LMI synthesis (servorepro.hinf.lmi_synthesis, Clarabel, scaled) at 1.01 x its optimum,
    well-posed controller stage (the default: the unique minimiser of a strictly convex objective at
    that level)
  reason: >-
    the singular problem has no Riccati (central) controller and MATLAB's hinfsyn of 1996 would not
    take it either; the paper does not say how its type-3/4 controllers were obtained. At a
    near-optimal level the LMI leaves the controller free; the default stage returns the unique
    minimiser, continuous in the data (1e-15 perturbations of the solver data move the achieved norm
    by < 1e-6). Another selection gives other poles: the conditioned controller stage
    (controller='conditioned', not unique, rounding-decided) gives unstable type-4 controllers at 16
    of the 24 Fig. 5 grid gammas and unstable mass-varied loops in Figs 8/9, so these entries are
    decided by this choice.
  decides:
  - fig5.type4_min_stable_gamma
  - fig5.type4_alpha_km_larger
  - fig5.type4_unstable_grid_designs
  - fig6.type4_minus_type3_mid_db
  - fig6.bogie_observation_improves_damping
  - fig6.sampled_type4_minus_type3_mid_db
  - fig6.sampled_all_stable
  - table2.type3_loop_stable
  - table2.type4_loop_stable
  - table2.type3_controller_stable
  - table2.type4_controller_stable
  - table2.type4_alpha_km
  - fig7.type4_5ms_min_gamma
  - fig7.type4_1ms_min_gamma
  - fig7.type4_1ms_helps
  - fig7.1ms_better_response
  - fig7.type2_zero_closer_than_type4
  - fig8.all_stable
  - fig8.unstable_loops
  - fig8.increase_peak_change_db
  - fig8.decrease_peak_change_db
  - fig8.heavy_design_less_effective
  - fig8.sampled_all_stable
  - fig8.sampled_increase_peak_change_db
  - fig8.sampled_decrease_peak_change_db
  - fig9.m30_2_flat_spread
  - fig9.m50_2_flat_spread
  - fig9.m30_2_lower_limit_ratio
  - fig9.m50_2_lower_limit_ratio
  - fig9.m50_2_lower_limit_kg
  - fig9.m30_2_upper_limit_ratio
  - fig9.m50_2_upper_limit_ratio
  - fig9.unstable_grid_points
  - fig10.lqg_range_narrower_than_hinf
not_carried:
- line: 15
  quote: In one such study, it was indicated that a LQG controller had low stability of the robustness to mass variation
  category: not-checkable
  reason: 'a result of ref (4), whose LQG controller is not available (our own LQG: fig10.*, derived)'
- line: 15
  quote: The control performance is improved further by shortening the sampling period
  category: duplicate
  reason: 'the same statement as 4.1.2 (line 231 「サンプリング周期を5msから1msに短縮 することにより、さらに大幅な制振性能の改善が可能 となる」): fig7.1ms_better_response'
- line: 15
  quote: it is also shown that the
  category: duplicate
  reason: 'abstract: the H-infinity controller is more robust against mass variation; carried as fig9.*_limit_ratio
    and fig8.all_stable (the comparison with ref (4)''s LQG is not checkable)'
- line: 27
  quote: 約1/6の縮小半車両モデルである
  category: definition
  reason: scale of the rig; the model uses the printed parameters
- line: 27
  quote: 1.0~30.0
  category: experimental
  reason: 'excitation range of the rig''s shaker (lines 27/40: 1.0-30.0 Hz)'
- line: 109
  quote: \mu_{II} = 3.00 \times 10^{1} \text{ kg}
  category: definition
  reason: printed parameters (lines 109-125), inputs of the model (corrections c1_m1_symbol, c2_as_symbol)
- line: 141
  quote: 計算上,極が安定領域に収まるよ う試行錯誤的に調整し
  category: not-checkable
  reason: the trial-and-error tuning of d_x2, d_phi is not described; the printed values (line 143 「$d_{x2}=1.0, d_{\phi}=0.1$」) are inputs
- line: 143
  quote: d_{x2}=1.0, d_{\phi}=0.1
  category: definition
  reason: printed fictitious-disturbance coefficients of y2, inputs
- line: 176
  quote: に対する重みの 20 倍として 与えている
  category: definition
  reason: printed roll weight factor, an input (config weights.roll_factor)
- line: 178
  quote: W_{yr}(s) = 10^{-8}
  category: definition
  reason: printed bogie weight (eq 16), an input
- line: 182
  quote: γ = 50のときのもの
  category: definition
  reason: evaluation point of Fig. 4 (fig4.w_bl_dc reads it back, derived)
- line: 196
  quote: γの範囲については1~200の間で計算を 行った
  category: definition
  reason: the computed range of Fig. 5, the sweep grid
- line: 196
  quote: 実験においてもタイプ4はタイプ2より小さいγ に対して安定な制御が行われた
  category: experimental
  reason: rig result (the experimental limit marks of Fig. 5)
- line: 196
  quote: 観測状態量の数を増やすことにより、モデル誤差 の影響が低減されるためと考えられる
  category: qualitative
  reason: an explanation (model error), no predicate on the model
- line: 200
  quote: より大きな重み関数を与えても安定な コントローラの設計が可能となる
  category: duplicate
  reason: 'the type-4 stability advantage: fig5.type4_min_stable_gamma, fig5.type2_threshold'
- line: 215
  quote: 観測状態量に台車左右加速度を加えたことによりコン トローラの安定性が向上し
  category: qualitative
  reason: an explanation of Fig. 6(b)
- line: 231
  quote: このコントローラは、図5における△、 ▲印に相当する
  category: lost-figure
  reason: refers to the marks of the lost Fig. 5
- line: 231
  quote: サンプリング周期5msでの実験は γ= 40 が限界であるが
  target: railway_fig7
  category: experimental
  reason: the rig's stability limit at 5 ms (was entry fig7.type4_5ms_min_gamma as text); the model's limit is reported
    as a derived entry
- line: 231
  quote: 1msにすると γ=10 まで安定な 制御を行うことができた
  target: railway_fig7
  category: experimental
  reason: the rig's limit at 1 ms (was entry fig7.type4_1ms_min_gamma as text); the model's limit is reported as
    a derived entry
- line: 235
  quote: 30.2 kgから 40.2 kg、50.2 kgへ増加させて制御したものである
  category: definition
  reason: the masses of Fig. 8, inputs (config mass.fig8_m2)
- line: 242
  quote: 50.2 kg の場合のコン トローラの設計においても 30.2 kg のものと同じ重み 関数および  $\gamma$  を使用したためと考えられる
  category: qualitative
  reason: an explanation; its premise (same weights and gamma) is what the model does (fig8.heavy_design_less_effective)
- line: 251
  quote: 文献(4)の LQC コン トローラ(付録参照)では、質量比が 100%付近のとき が最も安定であり
  target: railway_fig10
  category: not-checkable
  reason: the LQG of ref (4) is not available; our own LQG tuning is compared in derived entries (fig10.best_ratio),
    never agreement
- line: 251
  quote: 変動が生ずると安定性の低下が、 特に質量比が減少する方向で著しい
  target: railway_fig10
  category: not-checkable
  reason: as the previous item (fig10.decrease_worse_than_increase, derived)
- line: 251
  quote: LQG コントローラでは変化するが、  $H_{oc}$ コントローラでは一定であるという点である
  category: duplicate
  reason: the H-infinity half is fig9.*_flat_spread; the LQG half is not checkable (ref (4))
- line: 253
  quote: 定 員乗車時の車体質量を用いて設計を行ったとしても、 質量変動に対する良好なロバスト制振性能を得ること ができる
  category: duplicate
  reason: 'the 50.2 kg design: fig8.decrease_peak_change_db, fig9.m50_2_lower_limit_ratio'
- line: 259
  quote: 車体のみでなく台車に関する状態量も観測することが望ましい
  category: duplicate
  reason: 'conclusion (1): fig5.type4_min_stable_gamma and fig6.bogie_observation_improves_damping (was the claim
    study.min_advantage, now derived: its type 4 is the regularised variant)'
- line: 270
  quote: サンプリング周期を短縮したうえ,より大きな重み 関数を与えることができる場合があり
  category: duplicate
  reason: 'conclusion (2): fig7.type4_1ms_helps, fig7.1ms_better_response'
- line: 272
  quote: 制振効果の劣化が小さく
  category: duplicate
  reason: 'conclusion (3): fig8.increase_peak_change_db, fig8.decrease_peak_change_db'
- line: 276
  quote: 良好な制振 性能および車体質量の変動に対してロバスト性を有す るコントローラを定員乗車の条件で設計できることを 示した
  category: duplicate
  reason: 'summary: fig6.bogie_observation_improves_damping, fig9.m50_2_*'
- line: 282
  quote: 文献(4)で述べた LQG コントローラの質量比に対 する
  category: not-checkable
  reason: 'appendix Fig. 10 shows ref (4)''s LQG result, not available (our own LQG: fig10.*, derived)'
entries:
- id: table1.type3_measured
  target: railway_table1
  quantity: accelerations measured by type 3 (and 4)
  value: x1_ddot x2_ddot phi_ddot
  source:
    where: Table 1, 'Measured acc.' for types 3, 4 (the code's own table read back)
    line: 164
    quote: Body lateral Body roll Bogie lateral
  kind: derived
- id: table1.type2_shape
  target: railway_table1
  quantity: body-weight shape of type 2
  value: B
  source:
    where: Table 1, 'Weight func.' (OCR-garbled W_yBL, W_yBR for type 2; the code's own table read back)
    line: 165
    quote: Wyol Wyon
  kind: derived
- id: plant.a21
  target: railway_table1
  quantity: A0(2,1) of the model built from M, C, K vs the printed a21 = −(kL1 + kL2)/m1
  value: -8266.6667
  tolerance:
    rel: 1.0e-07
  tolerance_reason: the printed formula evaluated at the printed parameters, to 8 digits
  source:
    where: '2.2: the printed formula evaluated at the printed parameters (arithmetic, not agreement); A_5 = A_s (correction
      c2_as_symbol)'
    line: 95
    quote: a_{21} = -(k_{L1} + k_{L2})/m_{1}
  kind: derived
  note: checks that the model built from M, C, K reproduces the printed formula; true by construction of a correct
    implementation
- id: plant.a22
  target: railway_table1
  quantity: A0(2,2) vs the printed a22 = −r_P A_s²/m1
  value: -66.145833
  tolerance:
    rel: 1.0e-07
  tolerance_reason: the printed formula evaluated at the printed parameters, to 8 digits
  source:
    where: '2.2: the printed formula evaluated at the printed parameters (arithmetic, not agreement); A_5 = A_s (correction
      c2_as_symbol)'
    line: 95
    quote: a_{22} = -r_{P}A_{5}^{2}/m_{1}
  kind: derived
  note: checks that the model built from M, C, K reproduces the printed formula; true by construction of a correct
    implementation
- id: plant.a43
  target: railway_table1
  quantity: A0(4,3) vs the printed a43 = −kL2/m2
  value: -596.02649
  tolerance:
    rel: 1.0e-07
  tolerance_reason: the printed formula evaluated at the printed parameters, to 8 digits
  source:
    where: '2.2: the printed formula evaluated at the printed parameters (arithmetic, not agreement); A_5 = A_s (correction
      c2_as_symbol)'
    line: 99
    quote: a_{43} = -k_{L2}/m_{2}
  kind: derived
  note: checks that the model built from M, C, K reproduces the printed formula; true by construction of a correct
    implementation
- id: plant.a46
  target: railway_table1
  quantity: A0(4,6) vs the printed a46 = −r_P A_s² h2/m2
  value: -13.141556
  tolerance:
    rel: 1.0e-07
  tolerance_reason: the printed formula evaluated at the printed parameters, to 8 digits
  source:
    where: '2.2: the printed formula evaluated at the printed parameters (arithmetic, not agreement); A_5 = A_s (correction
      c2_as_symbol)'
    line: 103
    quote: a_{46} = -r_{P}A_{5}^{2}h_{2}/m_{2}
  kind: derived
  note: checks that the model built from M, C, K reproduces the printed formula; true by construction of a correct
    implementation
- id: plant.a65
  target: railway_table1
  quantity: A0(6,5) vs the printed a65 = −(kL2 h1² + kV2 b²)/I
  value: -902.01731
  tolerance:
    rel: 1.0e-07
  tolerance_reason: the printed formula evaluated at the printed parameters, to 8 digits
  source:
    where: '2.2: the printed formula evaluated at the printed parameters (arithmetic, not agreement); A_5 = A_s (correction
      c2_as_symbol)'
    line: 107
    quote: a_{65} = -(k_{L2}h_{1}^{2} + k_{V2}b^{2})/I
  kind: derived
  note: checks that the model built from M, C, K reproduces the printed formula; true by construction of a correct
    implementation
- id: plant.a66
  target: railway_table1
  quantity: A0(6,6) vs the printed a66 = −r_P A_s² h2²/I
  value: -76.322115
  tolerance:
    rel: 1.0e-07
  tolerance_reason: the printed formula evaluated at the printed parameters, to 8 digits
  source:
    where: '2.2: the printed formula evaluated at the printed parameters (arithmetic, not agreement); A_5 = A_s (correction
      c2_as_symbol)'
    line: 107
    quote: a_{66} = -r_{P}A_{5}^{2}h_{2}^{2}/I
  kind: derived
  note: checks that the model built from M, C, K reproduces the printed formula; true by construction of a correct
    implementation
- id: plant.b01_2
  target: railway_table1
  quantity: B01(2) vs the printed kL1/m1
  value: 7666.6667
  tolerance:
    rel: 1.0e-07
  tolerance_reason: the printed formula evaluated at the printed parameters, to 8 digits
  source:
    where: '2.2: the printed formula evaluated at the printed parameters (arithmetic, not agreement); A_5 = A_s (correction
      c2_as_symbol)'
    line: 91
    quote: B_{01} = \begin{bmatrix} 0 & k_{L1}/m_{1}
  kind: derived
  note: checks that the model built from M, C, K reproduces the printed formula; true by construction of a correct
    implementation
- id: plant.b02_6
  target: railway_table1
  quantity: B02(6) vs the printed h2/I
  value: 0.19230769
  tolerance:
    rel: 1.0e-07
  tolerance_reason: the printed formula evaluated at the printed parameters, to 8 digits
  source:
    where: '2.2: the printed formula evaluated at the printed parameters (arithmetic, not agreement); A_5 = A_s (correction
      c2_as_symbol)'
    line: 93
    quote: 0 & h_{2}/I \end{bmatrix}^{T}
  kind: derived
  note: checks that the model built from M, C, K reproduces the printed formula; true by construction of a correct
    implementation
- id: plant.f1_hz
  target: railway_table1
  quantity: first natural frequency (lower sway) of the uncontrolled vehicle [Hz]
  value: 2.2
  tolerance:
    abs: 0.005
  tolerance_reason: half a unit of the last digit of the recorded 2.20 Hz
  source:
    where: 'not printed in the paper: our eigen-analysis of the reconstructed model A0 (corrections c1_m1_symbol, c2_as_symbol, c3_roll_equation), recorded
      when the model was first checked: −0.180 ± 13.81j, f1 = 2.20 Hz, zeta 0.013, lower sway'
  kind: derived
- id: plant.zeta1
  target: railway_table1
  quantity: damping ratio of the lower-sway mode
  value: 0.013
  tolerance:
    abs: 0.0005
  tolerance_reason: half a unit of the last digit of the recorded 0.013
  source:
    where: 'not printed in the paper: the damping ratio of the lower-sway mode −0.180 ± 13.81j of our eigen-analysis
      (plant.f1_hz)'
  kind: derived
- id: plant.f2_hz
  target: railway_table1
  quantity: second natural frequency (bogie lateral) [Hz]
  value: 11.81
  tolerance:
    abs: 0.005
  tolerance_reason: half a unit of the last digit of the recorded 11.81 Hz
  source:
    where: 'not printed in the paper: our eigen-analysis of the reconstructed model A0 (plant.f1_hz): −5.65 ± 73.98j,
      f2 = 11.81 Hz, bogie lateral'
  kind: derived
- id: plant.second_order_rel_error
  target: railway_table1
  quantity: max relative difference, velocity-acceleration form (5) vs the second-order model (poles, w→x2' vs x_R→x2,
    u→x2' vs (p_v→x2)/A_s on 1-40 Hz)
  value: 1.0e-09
  compare: le
  tolerance_reason: double-precision linear algebra on well-conditioned 6x6 systems (observed ~1e-14)
  source:
    where: 'project cross-check: the state-space model (5) against a second-order model built from the equations
      of motion (M, C, K): the same poles and transfer functions'
  kind: derived
- id: fig4.w_bl_dc
  target: railway_fig4
  quantity: '|W_yBL(0)| at γ = 50'
  value: 0.02
  tolerance:
    rel: 1.0e-09
  tolerance_reason: 'exact: the 1/γ factor of the weights (assumption a1_weight_shapes)'
  source:
    where: '3.2'
    line: 182
    quote: ẍ2 に対する重み W_yAL, W_yBL は、γ = 50 のときのもの
  kind: derived
- id: fig4.acc_peak_hz
  target: railway_fig4
  quantity: frequency of the low-frequency peak of the uncontrolled |ẍ2/x_R| [Hz]
  value: 2.2
  tolerance:
    abs: 0.03
  tolerance_reason: grid step of the 600-point log grid on 0.1-100 Hz at 2.2 Hz (~0.025 Hz)
  source:
    where: '3.2: ; first natural frequency of the plant'
    line: 182
    quote: 車体左右加速度の応答特性についても、あわせて図中に示す
  kind: derived
- id: fig4.w_u_dc_over_hf
  target: railway_fig4
  quantity: '|W_u| at 0.1 Hz over |W_u| at 100 Hz (W_u penalises low frequencies)'
  value: 1.0
  compare: ge
  tolerance_reason: 'qualitative: the weight must be larger at low frequency'
  source:
    where: '3.2: “制御入力 u に対する重み (W_u) については、低周波数領域での振動増大を抑制できるように設定する” (checks the assumed shape a2 against the
      text; not agreement)'
  kind: derived
- id: fig5.type2_threshold
  target: railway_fig5
  quantity: γ below which the type-2 central controller has unstable poles (α_Km > 0)
  value: 95.0
  tolerance:
    abs: 2.5
  tolerance_reason: '「約95」: a value read to the nearest 5 in γ'
  source:
    where: 4.1.1
    line: 196
    quote: 車体の状態量のみ観測するタイプ2の場合,γを約95 より小さくすると,安定性は著しく劣化している
  kind: calibration
  note: used to fix the W_u gain cu (assumption a2_control_weight); not agreement
- id: fig5.type2_unstable_below_threshold
  target: railway_fig5
  quantity: every type-2 grid design below the threshold has α_Km > 0 (sharp degradation, no recovery)
  value: true
  source:
    where: 4.1.1
    line: 196
    quote: γを約95 より小さくすると,安定性は著しく劣化している
  kind: claim
- id: fig5.type4_min_stable_gamma
  target: railway_fig5
  quantity: smallest grid γ above which every type-4 central controller is stable (α_Km < 0)
  value: 1.0
  compare: le
  tolerance_reason: the claim is 'down to γ = 1', the lower end of the computed range
  source:
    where: 4.1.1
    line: 196
    quote: タイプ4では計 算上, γを1まで小さくしても安定性は保たれる
  kind: claim
  note: >-
    As printed, type 4 has no fictitious noise on y3 (D21 = 0, singular) and is designed by the LMI
    synthesis at 1.01 x its optimum (the Riccati central controller does not exist there). Its
    controller is stable at all 24 grid points (alpha_Km -1.36 1/s at gamma = 1, closest to zero
    -0.0058 at gamma = 100, -5.30 at gamma = 200), so it stays stable down to gamma = 1 as printed.
    The conditioned controller stage (controller='conditioned', not unique, rounding-decided) gives
    unstable controllers at 16 of the 24 grid points (alpha_Km up to +1.26e4 1/s) and a limit of
    126. The regularised Riccati variant (eps = 1e-3, assumption a3_y3_noise) is stable only down to 3.98
    (fig5.variant_type4_min_stable_gamma). The default controller stage is well-posed (unique
    minimiser; 1e-15 perturbations of the solver data move the achieved norm by < 1e-6), so the
    outcome does not depend on rounding.
- id: fig5.type4_alpha_km_larger
  target: railway_fig5
  quantity: α_Km of type 4 at γ = 40 (its 5 ms limit) exceeds α_Km of type 2 at γ = 95
  value: true
  source:
    where: 4.1.1
    line: 196
    quote: 両者を安定な 制御が可能な ακm の最大値で比較するとタイプ4の ほうが大きく, 安定性の余裕が小さい
  kind: claim
  note: >-
    as printed (LMI) the type-4 alpha_Km at gamma = 39.9 is -0.0203 1/s, a stable controller close
    to the imaginary axis, against -1.0 for type 2 at 95: the predicate holds with a stable type-4
    controller (its 5 ms sampled loop is unstable nevertheless, fig6.sampled_all_stable). The
    conditioned controller stage (controller='conditioned', not unique, rounding-decided) gives
    +1.14e4 1/s there: the predicate holds through an unstable controller. With the regularised
    Riccati variant it holds by construction (alpha_Km -7.0e-4, next to the pinned pole -7.1e-4).
- id: fig5.variant_type4_min_stable_gamma
  target: railway_fig5
  quantity: smallest grid gamma above which every type-4 controller of the regularised Riccati variant (eps = 1e-3
    on y3) is stable
  value: 3.98
  tolerance:
    rel: 0.26
  tolerance_reason: one step of the 24-point log grid (ratio 1.259)
  source:
    where: 'assumption variant a3 (a3_y3_noise); with the default W_u the variant was found mildly unstable below
      3.4-4.9 when the design was first studied'
  kind: derived
- id: fig5.type4_unstable_grid_designs
  target: railway_fig5
  quantity: >-
    number of the 24 grid gammas at which the as-printed (LMI) type-4 controller is unstable
    (alpha_Km >= 0); reported
  value: 0
  tolerance:
    abs: 0.5
  tolerance_reason: a count
  source:
    where: 'project: the as-printed design of types 3/4 (assumption a9_types34_lmi)'
  kind: derived
  note: >-
    0: the default (well-posed) controller stage gives a stable type-4 controller at every grid
    gamma (alpha_Km -5.30 ... -0.0058 1/s); the conditioned controller stage
    (controller='conditioned', not unique, rounding-decided) gives 16. The default controller stage
    is well-posed (unique minimiser; 1e-15 perturbations of the solver data move the achieved norm
    by < 1e-6), so the outcome does not depend on rounding.
- id: fig6.type2_minus_type1_mid_db
  target: railway_fig6
  quantity: mean dB of |x2/x_R| on 3-10 Hz, type 2 (γ = 95) minus type 1 (γ = 150); 'hardly any improvement' = type
    2 gains less than 1 dB
  value: -1.0
  compare: ge
  tolerance_reason: '1 dB: the smallest difference readable on the paper''s dB-scale plots; band and bound fixed
    before the responses were computed'
  source:
    where: 4.1.2
    line: 215
    quote: タイプ2ではほとんど制振効果の改善は見ら れない
  kind: claim
  note: 'as printed: type 2 is 2.57 dB worse than type 1 on 3-10 Hz (band means -5.98 vs -8.55 dB): no improvement,
    as printed'
- id: fig6.type4_minus_type3_mid_db
  target: railway_fig6
  quantity: mean dB of |x2/x_R| on 3-10 Hz, type 4 (γ = 40) minus type 3 (γ = 75); 'improvement' = type 4 at least
    1 dB lower
  value: -1.0
  compare: le
  tolerance_reason: 1 dB, as fig6.type2_minus_type1_mid_db; fixed before the responses were computed
  source:
    where: 4.1.2
    line: 215
    quote: タイプ4では中間周波数領域での制 振効果の改善が見られる
  kind: claim
  expect: discrepancy
  explanation: >-
    As printed (LMI designs of types 3/4, no y3 noise) type 4 is 0.20 dB worse than type 3 on 3-10
    Hz (band means -7.93 vs -8.13 dB): no improvement. The conditioned controller stage
    (controller='conditioned', not unique, rounding-decided) gives type 4 3.16 dB worse (-7.87 vs
    -11.03 dB), the regularised Riccati variant +2.96 dB (fig6.variant_type4_minus_type3_mid_db).
    The W_yB weight with its assumed 15 Hz corner spreads the effort over a wider band; the paper
    attributes its improvement to controller stability on the rig (model error), which the simulated
    counterpart does not have.
  note: >-
    The default controller stage is well-posed (unique minimiser; 1e-15 perturbations of the solver
    data move the achieved norm by < 1e-6), so the outcome does not depend on rounding.
- id: fig6.bogie_observation_improves_damping
  target: railway_fig6
  quantity: 'headline: adding the bogie acceleration improves damping: the larger of (type 3 - type 1) and (type
    4 - type 2) of the mean dB of |x2/x_R| on 3-10 Hz, continuous as-printed designs at the Table 2 gamma'
  value: 0.0
  compare: le
  tolerance_reason: >-
    'improves' read as a lower band mean for both weight shapes; 0 dB because any reduction is an
    improvement (the margin is reported in the check row)
  source:
    where: 4.1.2 end and abstract
    line: 233
    quote: 車体,台車両方の状態量を観測す ることにより,安定性,制振効果ともに向上し
    more:
    - line: 15
      quote: it is shown that the addition of a bogie-related state variable to body-related ones provides better
        control performance
  kind: claim
  expect: discrepancy
  explanation: >-
    As printed the bogie acceleration improves the band for the type-2/4 weights only: type 4 - type
    2 = -1.94 dB (band means -7.93 vs -5.98 dB), but type 3 - type 1 = +0.42 dB (-8.13 vs -8.55 dB),
    so the larger of the two is +0.42 dB > 0. The conditioned controller stage
    (controller='conditioned', not unique, rounding-decided) gives -2.47 / -1.88 dB (both improve);
    the regularised Riccati variant +0.33 / +0.72 dB (fig6.variant_bogie_observation_db). The
    'stability' half of the claim is fig5.type4_min_stable_gamma (reproduced).
  note: >-
    The default controller stage is well-posed (unique minimiser; 1e-15 perturbations of the solver
    data move the achieved norm by < 1e-6), so the outcome does not depend on rounding.
- id: fig6.variant_bogie_observation_db
  target: railway_fig6
  quantity: as fig6.bogie_observation_improves_damping with the regularised Riccati variant (eps = 1e-3 on y3) for
    types 3/4
  value: 0.0
  compare: le
  tolerance_reason: as fig6.bogie_observation_improves_damping
  source:
    where: the regularised variant of assumption a3_y3_noise
  kind: derived
  expect: discrepancy
  explanation: 'with y3 noise eps = 1e-3 the bogie acceleration makes the band worse: type 3 - type 1 = +0.33 dB,
    type 4 - type 2 = +0.72 dB, so the printed improvement holds for neither pair here; the outcome of the headline depends on the y3 noise'
- id: fig6.variant_type4_minus_type3_mid_db
  target: railway_fig6
  quantity: type 4 minus type 3, mean dB on 3-10 Hz, with the regularised Riccati variant (reported)
  value: 2.96
  tolerance:
    abs: 0.005
  tolerance_reason: the value of the previous primary design, to its last digit
  source:
    where: assumption variant a3
  kind: derived
- id: fig6.sampled_type2_minus_type1_mid_db
  target: railway_fig6
  quantity: as fig6.type2_minus_type1_mid_db with the Riccati controllers in the sampled-data loop at the experiment's
    5 ms (Tustin + one-sample delay); nan when a loop is unstable (no steady-state response)
  value: -1.0
  compare: ge
  tolerance_reason: '1 dB: the smallest difference readable on the paper''s dB-scale plots; band and bound fixed
    before the responses were computed'
  source:
    where: 4.1.2
    line: 215
    quote: タイプ2ではほとんど制振効果の改善は見ら れない
    more:
    - line: 215
      quote: サンプリング周期は5msとし
  kind: claim
  expect: discrepancy
  explanation: >-
    The type-2 loop at γ = 95 is unstable with its controller sampled at 5 ms (spectral radius 2.32
    with Tustin + one-sample delay, unstable modes at 62.4 Hz; 2.3-4.8 over the four
    discretisations), so there is no steady-state response to compare and the obtained value is nan.
    In the model the sampled type-2 loop is stable only from γ ≈ 126-159 at 5 ms (fig7), above the
    Table 2 value 95 that ran on the rig. The sampled loops of types 1 and 3 are stable (type 1:
    −8.60 dB sampled, −8.55 dB continuous); that of type 4 is not (fig6.sampled_all_stable).
- id: fig6.sampled_type4_minus_type3_mid_db
  target: railway_fig6
  quantity: as fig6.type4_minus_type3_mid_db with the as-printed controllers in the sampled-data loop at 5 ms (Tustin
    + one-sample delay); nan when a loop is unstable
  value: -1.0
  compare: le
  tolerance_reason: 1 dB, as fig6.type2_minus_type1_mid_db; fixed before the responses were computed
  source:
    where: 4.1.2
    line: 215
    quote: タイプ4では中間周波数領域での制 振効果の改善が見られる
    more:
    - line: 215
      quote: サンプリング周期は5msとし
  kind: claim
  expect: discrepancy
  explanation: >-
    The as-printed type-4 controller (LMI, gamma = 40) is stable (alpha_Km = -0.019 1/s), but its
    loop sampled at 5 ms is unstable (spectral radius 1.11 with Tustin + one-sample delay, modes at
    98.7 Hz), so there is no steady-state response (nan). The type-3 sampled loop is stable (1 - rho
    = 6.0e-4, band mean -7.89 dB). The conditioned controller stage (controller='conditioned', not
    unique, rounding-decided) gives an unstable type-4 controller (alpha_Km = +1.1e4 1/s, sampled
    spectral radius 2.13). With the regularised Riccati variant the old result was type 4 1.35 dB
    worse.
  note: >-
    The default controller stage is well-posed (unique minimiser; 1e-15 perturbations of the solver
    data move the achieved norm by < 1e-6), so the outcome does not depend on rounding.
- id: fig6.sampled_all_stable
  target: railway_fig6
  quantity: the sampled-data loop (5 ms, Tustin + one-sample delay, ZOH vehicle) of every as-printed type at its
    Table 2 gamma has spectral radius < 1
  value: true
  source:
    where: 4.1.2
    line: 215
    quote: サンプリング周期は5msとし、それぞれ実験上、 最良とみなせるものを用いた
  kind: claim
  expect: discrepancy
  explanation: >-
    Types 1 and 3 are stable (spectral radius 0.99811, 0.99940); type 2 at gamma = 95 (Riccati
    central) is not (2.32, modes at 62.4 Hz) and neither is type 4 at 40 (LMI, 1.11, modes at 98.7
    Hz; 1.0008 with Tustin and no delay), although its continuous controller is stable (alpha_Km
    -0.019 1/s): in the model the type-4 loop at 5 ms with Tustin + delay is stable only from gamma
    = 100 (fig7.type4_5ms_min_gamma). The conditioned controller stage (controller='conditioned',
    not unique, rounding-decided) gives type 4 2.13 (controller pole at +1.1e4 1/s). The printed
    gamma values ran on the rig; the model does not reproduce that for types 2 and 4.
  note: >-
    The default controller stage is well-posed (unique minimiser; 1e-15 perturbations of the solver
    data move the achieved norm by < 1e-6), so the outcome does not depend on rounding.
- id: table2.type1_loop_stable
  target: railway_table2
  quantity: closed loop of the as-printed type-1 design at gamma = 150 is stable (alpha_cm < 0)
  value: true
  source:
    where: Table 2 and 4.1.2 (the Table 2 controllers ran on the rig, so their loops work)
    line: 215
    quote: ここでの検討で用いた コントローラについて、設計の際に与えた重み関数の 係数 γを表2に示す
    more:
    - line: 225
      quote: "150\t95\t75\t40"
  kind: claim
- id: table2.type1_controller_stable
  target: railway_table2
  quantity: as-printed type-1 controller at its Table 2 gamma is stable (alpha_Km < 0); reported
  value: true
  source:
    where: 'not printed: the paper states controller stability only for types 2 and 4 (4.1.1); reported'
  kind: derived
- id: table2.type2_loop_stable
  target: railway_table2
  quantity: closed loop of the as-printed type-2 design at gamma = 95 is stable (alpha_cm < 0)
  value: true
  source:
    where: Table 2 and 4.1.2 (the Table 2 controllers ran on the rig, so their loops work)
    line: 215
    quote: ここでの検討で用いた コントローラについて、設計の際に与えた重み関数の 係数 γを表2に示す
    more:
    - line: 225
      quote: "150\t95\t75\t40"
  kind: claim
  note: type 2's controller stability at γ = 95 is the calibration point (fig5.type2_threshold), not checked here
- id: table2.type3_loop_stable
  target: railway_table2
  quantity: closed loop of the as-printed type-3 design at gamma = 75 is stable (alpha_cm < 0)
  value: true
  source:
    where: Table 2 and 4.1.2 (the Table 2 controllers ran on the rig, so their loops work)
    line: 215
    quote: ここでの検討で用いた コントローラについて、設計の際に与えた重み関数の 係数 γを表2に示す
    more:
    - line: 225
      quote: "150\t95\t75\t40"
  kind: claim
  note: >-
    as printed (LMI): alpha_cm = -0.119 1/s. The conditioned controller stage
    (controller='conditioned', not unique, rounding-decided) gives -7.1e-6 1/s, a pole next to the
    imaginary axis (the eps -> 0 limit of the regularised variant's pinned pole).
- id: table2.type3_controller_stable
  target: railway_table2
  quantity: as-printed type-3 controller at its Table 2 gamma is stable (alpha_Km < 0); reported
  value: true
  source:
    where: 'not printed: the paper states controller stability only for types 2 and 4 (4.1.1); reported'
  kind: derived
- id: table2.type4_loop_stable
  target: railway_table2
  quantity: closed loop of the as-printed type-4 design at gamma = 40 is stable (alpha_cm < 0)
  value: true
  source:
    where: Table 2 and 4.1.2 (the Table 2 controllers ran on the rig, so their loops work)
    line: 215
    quote: ここでの検討で用いた コントローラについて、設計の際に与えた重み関数の 係数 γを表2に示す
    more:
    - line: 225
      quote: "150\t95\t75\t40"
  kind: claim
  note: >-
    as printed (LMI): alpha_cm = -0.0196 1/s. The conditioned controller stage
    (controller='conditioned', not unique, rounding-decided) gives -5.4e-7 1/s, a pole next to the
    imaginary axis.
- id: table2.type4_controller_stable
  target: railway_table2
  quantity: as-printed type-4 controller (LMI, no y3 noise) at gamma = 40 is stable (alpha_Km < 0)
  value: true
  source:
    where: 4.1.1 (type 4 stable for every computed gamma >= 1)
    line: 196
    quote: タイプ4では計 算上, γを1まで小さくしても安定性は保たれる
  kind: claim
  note: >-
    The as-printed type-4 controller at gamma = 40 (LMI at 1.01 x optimum) has alpha_Km = -0.0193
    1/s: a stable controller (closed loop alpha_cm = -0.0196). The conditioned controller stage
    (controller='conditioned', not unique, rounding-decided) gives +1.10e4 1/s, an unstable
    controller. The regularised Riccati variant's central controller is stable (-7.0e-4). The
    default controller stage is well-posed (unique minimiser; 1e-15 perturbations of the solver data
    move the achieved norm by < 1e-6), so the outcome does not depend on rounding.
- id: table2.type4_alpha_km
  target: railway_table2
  quantity: >-
    alpha_Km of the as-printed type-4 controller at gamma = 40 [1/s] (reported; < 0: a stable
    controller)
  value: 0.0
  compare: le
  tolerance_reason: >-
    a flag: the obtained value (-0.019) is reported in the row; the bound only says stable (the
    sign)
  source:
    where: >-
      project: the stability of the as-printed (LMI) type-4 controller in Table 2 is reported, not
      hidden
  kind: derived
  note: >-
    -0.0193 1/s with the default (well-posed) controller stage; the conditioned controller stage
    (controller='conditioned', not unique, rounding-decided) gives +1.10e4 1/s (an unstable
    controller). The default controller stage is well-posed (unique minimiser; 1e-15 perturbations
    of the solver data move the achieved norm by < 1e-6), so the outcome does not depend on
    rounding.
- id: fig7.type4_5ms_min_gamma
  target: railway_fig7
  quantity: smallest γ (sweep grid) above which the type-4 loop with the controller discretised at 5 ms (Tustin
    + one-sample delay) is stable
  value: 200.0
  tolerance_reason: 'reported: the model limit (as-printed design) lies on the sweep grid; the printed value is
    an experimental rig limit (not_carried, experimental)'
  source:
    where: 4.1.2 (the printed 40 is an experimental limit, see not_carried)
  kind: derived
  compare: le
  note: >-
    as printed (LMI type 4): 5 ms 1-100 over the four discretisations (ZOH 1.0, ZOH + delay 20.0,
    Tustin 63.2, Tustin + delay 100), 1 ms 1.0 (the grid's lower end) with all four; the conditioned
    controller stage (controller='conditioned', not unique, rounding-decided) gives 126-159 (5 ms)
    and 126 (1 ms); the regularised Riccati variant gave 5.0-8.0 (5 ms) and 1.0-4.0 (1 ms)
- id: fig7.type4_1ms_min_gamma
  target: railway_fig7
  quantity: the same at 1 ms
  value: 200.0
  tolerance_reason: 'reported: the model limit (as-printed design) lies on the sweep grid; the printed value is
    an experimental rig limit (not_carried, experimental)'
  source:
    where: 4.1.2 (the printed 10 is an experimental limit, see not_carried)
  kind: derived
  compare: le
  note: >-
    as printed (LMI type 4): 5 ms 1-100 over the four discretisations (ZOH 1.0, ZOH + delay 20.0,
    Tustin 63.2, Tustin + delay 100), 1 ms 1.0 (the grid's lower end) with all four; the conditioned
    controller stage (controller='conditioned', not unique, rounding-decided) gives 126-159 (5 ms)
    and 126 (1 ms); the regularised Riccati variant gave 5.0-8.0 (5 ms) and 1.0-4.0 (1 ms)
- id: fig7.type4_1ms_helps
  target: railway_fig7
  quantity: 'type 4: the smallest stable γ at 1 ms is below that at 5 ms'
  value: true
  source:
    where: 4.1.1
    line: 198
    quote: タイプ4についてサンプリング 周期を1msまで短縮する制御では,γを下げても安 定な制御が可能であった
  kind: claim
  note: >-
    as printed: 1.0 (1 ms, the grid's lower end) < 100 (5 ms, Tustin + delay). The conditioned
    controller stage (controller='conditioned', not unique, rounding-decided) gives 126 < 159, one
    grid step.
- id: fig7.type2_1ms_no_help
  target: railway_fig7
  quantity: 'type 2: the smallest stable γ at 1 ms is not below that at 5 ms'
  value: true
  source:
    where: 4.1.1
    line: 198
    quote: タイプ2では,サンプ リング周期を短縮すると…1msでは5 msの場合よりもγ値を小さくすることができなかっ た
  kind: claim
  note: >-
    the model limits of type 2 are 126-159 at both periods over the four discretisations; the
    paper's reason (a zero near z = 1) is checked in fig7.type2_zero_closer_than_type4
- id: fig7.1ms_better_response
  target: railway_fig7
  quantity: 'mean dB of |x2/x_R| on 3-10 Hz: 1 ms at gamma = 10 below 5 ms at gamma = 40 (as-printed type 4, Tustin
    + delay), with both sampled loops stable (an unstable loop has no steady-state response to compare; false
    when the 5 ms loop is unstable)'
  value: true
  source:
    where: 4.1.2
    line: 231
    quote: 車体、台車両方の状態量 を観測し、サンプリング周期を5msから1msに短縮 することにより、さらに大幅な制振性能の改善が可能 となる
  kind: claim
  expect: discrepancy
  explanation: >-
    As printed (LMI type 4) 1 ms at gamma = 10 gives -10.97 dB (sampled loop stable, spectral
    radius 0.99986), but at 5 ms and gamma = 40 the sampled loop is unstable in the model (spectral
    radius 1.11) although it ran on the rig (line 231 「サンプリング周期5msでの実験は γ= 40 が限界」:
    the 5 ms experiment worked down to gamma = 40; the model's 5 ms limits are in
    fig7.type4_5ms_min_gamma, and fig6.sampled_all_stable is the same instability). So the printed comparison of two working
    loops cannot be made: the 1 ms response is not compared with a 5 ms response but with an
    unstable loop, against which any stable loop would be "better". Counted as a discrepancy, whose
    cause is the 5 ms instability of the model. The conditioned controller stage
    (controller='conditioned', not unique, rounding-decided) gives both sampled loops unstable
    (spectral radii 2.13 and 2.62).
- id: fig7.type2_zero_distance_1ms
  target: railway_fig7
  quantity: '|1 − z| of the real zero nearest to z = 1 over the channels of the type-2 Riccati controller (γ = 95)
    discretised at 1 ms (Tustin + one-sample delay)'
  value: 0.0008974
  tolerance:
    rel: 0.001
  tolerance_reason: closed form from the continuous zero quoted to 4 digits; the central controller moves slightly
    with the bisection's optimal level (rtol 1e-4)
  source:
    where: 'project cross-check: Tustin image |s|T/(1 + |s|T/2) of the continuous zero s = −0.8978 1/s of the ẍ2
      channel (zeros of the continuous channel, control.zeros); the one-sample delay adds a pole only'
  kind: derived
- id: fig7.type2_zero_distance_5ms
  target: railway_fig7
  quantity: the same at 5 ms
  value: 0.004479
  tolerance:
    rel: 0.001
  tolerance_reason: as fig7.type2_zero_distance_1ms
  source:
    where: 'project cross-check: |s|T/(1 + |s|T/2) with s = −0.8978 1/s, T = 5 ms'
  kind: derived
- id: fig7.type2_zero_closer_than_type4
  target: railway_fig7
  quantity: 'at 1 ms the type-2 controller (gamma = 95) has a real zero closer to z = 1 than the as-printed type-4
    controller (gamma = 10): nearest over the channels, Tustin + one-sample delay'
  value: true
  source:
    where: 4.1.1
    line: 198
    quote: タイプ2では,サンプ リング周期を短縮すると実軸上の1に極めて近い位置 に零点が現れるため安定性に問題が生じ
  kind: claim
  note: >-
    A slow continuous zero s0 maps to 1 - |s0|T/(1 + |s0|T/2) under Tustin, so zeros approach z = 1
    in proportion to the sampling period for every type; |s0| decides. At 1 ms type 2's nearest real
    zero is at 1 - 8.97e-4 (x2_ddot channel, s0 = -0.898 1/s), the as-printed type-4 (LMI, gamma =
    10) controller's at 1 - 1.98e-3 (x2_ddot, s0 = -1.99 1/s): type 2's is the closer one, as
    printed. The conditioned controller stage (controller='conditioned', not unique,
    rounding-decided) gives type 4 a zero at 1 - 6.5e-5 (phi_ddot, s0 = -0.065 1/s), closer than
    type 2's (the old regularised variant: 1 - 7.1e-7). The default controller stage is well-posed
    (unique minimiser; 1e-15 perturbations of the solver data move the achieved norm by < 1e-6), so
    the outcome does not depend on rounding.
- id: fig8.all_stable
  target: railway_fig8
  quantity: every continuous loop of Fig. 8 with the as-printed type-4 controller (designs 30.2 / 50.2 kg, plants
    30.2, 40.2, 50.2 kg) is stable
  value: true
  source:
    where: 4.2 (all six conditions were run)
    line: 235
    quote: 車体質量が増加する場合および減少する場 合の両方において
  kind: claim
  note: >-
    As printed (LMI type 4, gamma = 10) all six loops are stable: alpha_cm = -0.140 1/s (30.2 kg
    design, plants 30.2, 40.2 and 50.2 kg) and -0.176 1/s (50.2 kg design), the same for every plant
    mass (fig9.m30_2_flat_spread). The conditioned controller stage (controller='conditioned', not
    unique, rounding-decided) gives 4 of the 6 loops unstable: alpha_cm = +0.187 (30.2 -> 40.2 kg),
    +0.303 (30.2 -> 50.2), +0.228 (50.2 -> 30.2), +0.0265 (50.2 -> 40.2). The regularised Riccati
    variant keeps all six stable (fig8.variant_all_stable), by construction of its pinned pole
    -7.07e-4. The default controller stage is well-posed (unique minimiser; 1e-15 perturbations of
    the solver data move the achieved norm by < 1e-6), so the outcome does not depend on rounding.
- id: fig8.unstable_loops
  target: railway_fig8
  quantity: number of the six continuous Fig. 8 loops with the as-printed (LMI) type-4 controller that are unstable
    (reported)
  value: 0
  tolerance:
    abs: 0.5
  tolerance_reason: a count
  source:
    where: 'project: the unstable as-printed (LMI) loops of Figs 8/9 are counted, not hidden'
  kind: derived
  note: >-
    0: the default (well-posed) controller stage gives stable type-4 controllers, and all six loops
    are stable (fig8.all_stable); the conditioned controller stage (controller='conditioned', not
    unique, rounding-decided) gives 4. The default controller stage is well-posed (unique minimiser;
    1e-15 perturbations of the solver data move the achieved norm by < 1e-6), so the outcome does
    not depend on rounding.
- id: fig8.variant_all_stable
  target: railway_fig8
  quantity: every Fig. 8 loop with the regularised Riccati variant (eps = 1e-3 on y3) is stable
  value: true
  source:
    where: assumption variant a3
  kind: derived
  note: 'alpha_cm = -7.07e-4 in all six loops: the pole pinned by the y3 noise (by construction)'
- id: fig8.increase_peak_change_db
  target: railway_fig8
  quantity: largest rise of the peak |x2/x_R| over 1-40 Hz when the mass increases (design 30.2 kg, plants 40.2,
    50.2 kg) against the nominal plant [dB]
  value: 3.0
  compare: le
  tolerance_reason: '''no marked degradation'' taken as a peak rise of at most 3 dB (factor √2); bound fixed before
    the responses were computed'
  source:
    where: 4.2 (Fig. 8(a))
    line: 235
    quote: 顕著な制振効果の劣化は認められ
    more:
    - line: 242
      quote: ない.すなわち, ロバスト性が保たれており
  kind: claim
  note: >-
    as printed (LMI) the peak of |x2/x_R| falls when the mass increases: 5.263 (30.2 kg) -> 4.949
    (40.2) and 4.832 (50.2), so the largest rise is 0 dB (the nominal plant). The conditioned
    controller stage (controller='conditioned', not unique, rounding-decided) gives unstable
    mass-varied loops (nan). With the regularised Riccati variant the old values were +1.1 dB
    (increase) and +3.77 dB (decrease). The default controller stage is well-posed (unique
    minimiser; 1e-15 perturbations of the solver data move the achieved norm by < 1e-6), so the
    outcome does not depend on rounding.
- id: fig8.decrease_peak_change_db
  target: railway_fig8
  quantity: the same when the mass decreases (design 50.2 kg, plants 40.2, 30.2 kg) [dB]
  value: 3.0
  compare: le
  tolerance_reason: as fig8.increase_peak_change_db
  source:
    where: 4.2 (Fig. 8(b))
    line: 235
    quote: 顕著な制振効果の劣化は認められ
    more:
    - line: 242
      quote: ない.すなわち, ロバスト性が保たれており
  kind: claim
  note: >-
    as printed (LMI) the peak of |x2/x_R| rises when the mass decreases: 6.836 (50.2 kg) -> 7.302
    (40.2) and 8.221 (30.2), +1.60 dB, within the 3 dB bound (margin 1.40 dB). The conditioned
    controller stage (controller='conditioned', not unique, rounding-decided) gives unstable
    mass-varied loops (nan). With the regularised Riccati variant the old values were +1.1 dB
    (increase) and +3.77 dB (decrease). The default controller stage is well-posed (unique
    minimiser; 1e-15 perturbations of the solver data move the achieved norm by < 1e-6), so the
    outcome does not depend on rounding.
- id: fig8.heavy_design_less_effective
  target: railway_fig8
  quantity: at the design mass, the 50.2 kg design reduces |x2/x_R| less than the 30.2 kg design (mean dB of controlled/uncontrolled
    on 1-40 Hz)
  value: true
  source:
    where: '4.2'
    line: 242
    quote: 半車 体質量が 50.2 kg のほうが 30.2 kg よりもノミナル条 件での制振効果が小さい
  kind: claim
  note: >-
    as printed the heavier design reduces less at its design mass: -0.29 dB mean against -0.36 dB
    for the 30.2 kg design on 1-40 Hz, a margin of 0.07 dB (the claim is a sign; the margin is far
    below the 1 dB readable on the paper's dB plots). The conditioned controller stage
    (controller='conditioned', not unique, rounding-decided) gives the opposite (-1.56 against -0.68
    dB). The default controller stage is well-posed (unique minimiser; 1e-15 perturbations of the
    solver data move the achieved norm by < 1e-6), so the outcome does not depend on rounding.
- id: fig8.sampled_all_stable
  target: railway_fig8
  quantity: every loop of Fig. 8 with the as-printed controller sampled at 1 ms (Tustin + one-sample delay, ZOH
    vehicle) has spectral radius < 1
  value: true
  source:
    where: 4.2 (all six conditions were run)
    line: 235
    quote: サンプリング周期は1 ms(γ=10)としている
    more:
    - line: 235
      quote: 車体質量が増加する場合および減少する場 合の両方において
  kind: claim
  note: >-
    all six loops sampled at 1 ms (Tustin + one-sample delay) are stable: spectral radius 0.99986
    (30.2 kg design, 1 - rho = 1.4e-4) and 0.99982 (50.2 kg design, 1.8e-4) for every plant mass.
    The conditioned controller stage (controller='conditioned', not unique, rounding-decided) gives
    all six unstable (2.35-2.74, modes near 250 Hz: its controller has fast poles). With the
    regularised Riccati variant all six were stable, through the pinned pole e^{-T d/sqrt2}. The
    default controller stage is well-posed (unique minimiser; 1e-15 perturbations of the solver data
    move the achieved norm by < 1e-6), so the outcome does not depend on rounding.
- id: fig8.sampled_increase_peak_change_db
  target: railway_fig8
  quantity: as fig8.increase_peak_change_db with the as-printed controller in the sampled-data loop at 1 ms (Tustin
    + one-sample delay) [dB]
  value: 3.0
  compare: le
  tolerance_reason: '''no marked degradation'' taken as a peak rise of at most 3 dB (factor √2); bound fixed before
    the responses were computed'
  source:
    where: '4.2'
    line: 235
    quote: サンプリング周期は1 ms
    more:
    - line: 235
      quote: 顕著な制振効果の劣化は認められ
  kind: claim
  note: >-
    sampled at 1 ms the peak falls when the mass increases: 5.225 (30.2 kg) -> 4.909 (40.2) and
    4.797 (50.2), largest rise 0 dB (the nominal plant). The conditioned controller stage
    (controller='conditioned', not unique, rounding-decided) gives unstable sampled loops (nan). The
    regularised Riccati variant gave +1.04 dB (increase) and +3.75 dB (decrease). The default
    controller stage is well-posed (unique minimiser; 1e-15 perturbations of the solver data move
    the achieved norm by < 1e-6), so the outcome does not depend on rounding.
- id: fig8.sampled_decrease_peak_change_db
  target: railway_fig8
  quantity: as fig8.decrease_peak_change_db with the as-printed controller in the sampled-data loop at 1 ms (Tustin
    + one-sample delay) [dB]
  value: 3.0
  compare: le
  tolerance_reason: as fig8.increase_peak_change_db
  source:
    where: '4.2'
    line: 235
    quote: サンプリング周期は1 ms
    more:
    - line: 235
      quote: 顕著な制振効果の劣化は認められ
  kind: claim
  note: >-
    sampled at 1 ms the peak rises when the mass decreases: 6.811 (50.2 kg) -> 7.275 (40.2) and
    8.197 (30.2), +1.61 dB (margin 1.39 dB). The conditioned controller stage
    (controller='conditioned', not unique, rounding-decided) gives unstable sampled loops (nan). The
    regularised Riccati variant gave +1.04 dB (increase) and +3.75 dB (decrease). The default
    controller stage is well-posed (unique minimiser; 1e-15 perturbations of the solver data move
    the achieved norm by < 1e-6), so the outcome does not depend on rounding.
- id: fig9.m30_2_flat_spread
  target: railway_fig9
  quantity: relative spread (max−min)/|mean| of α_cm over mass ratio 0.6-1.66, design 30.2 kg
  value: 0.1
  compare: le
  tolerance_reason: '''ほぼ一定'' taken as within ±5 % of the mean; bound fixed before computing'
  source:
    where: '4.2'
    line: 251
    quote: 車体 の質量比が約 60%以上で安定性はほぼ一定に維持さ れているが
  kind: claim
  note: >-
    As printed (LMI, gamma = 10) alpha_cm is -0.140 1/s over mass ratio 0.6-1.66 (relative spread
    9.4e-7): the slowest closed-loop pole does not move with m2; it lies close to the controller's
    own slowest pole (alpha_Km -0.137 1/s at gamma = 10.0 on the Fig. 5 grid). The conditioned
    controller stage (controller='conditioned', not unique, rounding-decided) gives alpha_cm from
    -4.0e-4 to +0.29 (unstable over much of the range). The regularised variant is flat through its
    pinned pole -d_x2/sqrt(2) (fig9.variant_m30_2_flat_spread). The default controller stage is
    well-posed (unique minimiser; 1e-15 perturbations of the solver data move the achieved norm by <
    1e-6), so the outcome does not depend on rounding.
- id: fig9.m50_2_flat_spread
  target: railway_fig9
  quantity: the same for the 50.2 kg design
  value: 0.1
  compare: le
  tolerance_reason: as fig9.m30_2_flat_spread
  source:
    where: '4.2'
    line: 251
    quote: 車体 の質量比が約 60%以上で安定性はほぼ一定に維持さ れているが
  kind: claim
  note: >-
    As printed (LMI, gamma = 10) alpha_cm is -0.176 1/s over mass ratio 0.6-1.66 (relative spread
    2.0e-6): the slowest closed-loop pole does not move with m2. The conditioned controller stage
    (controller='conditioned', not unique, rounding-decided) gives alpha_cm from -3.9e-4 to +0.23
    (unstable below a ratio of 0.844). The default controller stage is well-posed (unique minimiser;
    1e-15 perturbations of the solver data move the achieved norm by < 1e-6), so the outcome does
    not depend on rounding.
- id: fig9.m30_2_lower_limit_ratio
  target: railway_fig9
  quantity: mass ratio below which the 30.2 kg design loses stability ('rapidly unstable below about 60 %')
  value: 0.6
  tolerance:
    abs: 0.1
  tolerance_reason: 「約60%」 read to the nearest 10 %
  source:
    where: '4.2'
    line: 251
    quote: それ以下では急激に不安定方向に変化す る
  kind: claim
  expect: discrepancy
  explanation: >-
    As printed the 30.2 kg design is stable on 0.288-10 (the search end): its lower limit 0.288 (m2
    = 8.69 kg) is the structural one (the same for the Riccati variant, every LQG tuning and the
    conditioned controller stage, fig10.lower_limit_ratio), far below the printed 60 %, and nothing
    changes near 60 % (alpha_cm flat on 0.6-1.66, fig9.m30_2_flat_spread). The conditioned stage
    also loses stability above 1.065.
- id: fig9.m30_2_lower_limit_kg
  target: railway_fig9
  quantity: body mass at the lower stability limit of the 30.2 kg design [kg]
  value: 8.69
  tolerance:
    abs: 0.005
  tolerance_reason: half a unit of the last digit of 8.69 kg
  source:
    where: 'project: the loss of stability near m2 = 8.69 kg is structural (the roll node passes the actuator
      height; the same limit for every controller, fig10.lower_limit_ratio)'
  kind: derived
  note: >-
    the same 8.6908 kg with the conditioned controller stage and with the regularised Riccati
    variant (fig9.variant_m30_2_lower_limit_kg): a structural limit. The two LMI backends agree on
    it (fig9.lmi_other_controller_lower_limit_kg_shift).
- id: fig9.m30_2_upper_limit_ratio
  target: railway_fig9
  quantity: 'upper mass-ratio stability limit of the as-printed 30.2 kg design (I fixed): must cover the experimental
    range 1.66'
  value: 1.66
  tolerance_reason: the experimental range 50.2/30.2 = 1.66 over which the paper ran and found stability
  source:
    where: 5.(3)
    line: 272
    quote: 現実的な質量比の変動範囲 で安定性が維持されており
  kind: claim
  compare: ge
  note: >-
    as printed (LMI) the 30.2 kg design stays stable up to the search end (ratio 10). The
    conditioned controller stage (controller='conditioned', not unique, rounding-decided) loses
    stability at a ratio of 1.065 (32.2 kg), so its loops at 40.2 and 50.2 kg are unstable. The
    regularised Riccati variant is stable to 3.75 (fig9.variant_m30_2_upper_limit_ratio). The
    default controller stage is well-posed (unique minimiser; 1e-15 perturbations of the solver data
    move the achieved norm by < 1e-6), so the outcome does not depend on rounding.
- id: fig9.m50_2_lower_limit_ratio
  target: railway_fig9
  quantity: lower mass-ratio stability limit of the 50.2 kg design
  value: 0.6
  tolerance_reason: 「約60%」 read to the nearest 10 %, as fig9.m30_2_lower_limit_ratio (was a one-sided bound, which
    would count a loop unstable above 60 % as a pass)
  source:
    where: 4.2 (both designs)
    line: 251
    quote: それ以下では急激に不安定方向に変化す る
  kind: claim
  expect: discrepancy
  explanation: >-
    as printed the 50.2 kg design is stable down to a mass ratio of 0.173 (8.69 kg, the structural
    limit of fig9.m30_2_lower_limit_kg), far below the printed about 60 %; the conditioned
    controller stage loses stability below 0.844 (42.4 kg), the regularised variant below 0.220
  tolerance:
    abs: 0.1
  note: >-
    The default controller stage is well-posed (unique minimiser; 1e-15 perturbations of the solver
    data move the achieved norm by < 1e-6), so the outcome does not depend on rounding.
- id: fig9.m50_2_lower_limit_kg
  target: railway_fig9
  quantity: body mass at the lower stability limit of the 50.2 kg design [kg] (reported)
  value: 5.0
  compare: ge
  tolerance_reason: reported value; the bound only excludes a degenerate search result
  source:
    where: 'project: structural lower limit, compare fig9.m30_2_lower_limit_kg'
  kind: derived
  note: >-
    as printed: 8.69 kg, the structural limit of the 30.2 kg design (fig9.m30_2_lower_limit_kg). The
    conditioned controller stage (controller='conditioned', not unique, rounding-decided) gives 42.4
    kg. The default controller stage is well-posed (unique minimiser; 1e-15 perturbations of the
    solver data move the achieved norm by < 1e-6), so the outcome does not depend on rounding.
- id: fig9.m50_2_upper_limit_ratio
  target: railway_fig9
  quantity: upper mass-ratio stability limit of the 50.2 kg design (reported; beyond the paper)
  value: 1.66
  compare: ge
  tolerance_reason: must cover the experimental range (50.2/30.2 = 1.66) for the claim of robustness
  source:
    where: 5.(3)
    line: 272
    quote: 現実的な質量比の変動範囲 で安定性が維持されており
  kind: claim
  note: as printed the 50.2 kg design stays stable upward to the search end (10x); its weak side is the decrease
    (fig9.m50_2_lower_limit_ratio)
- id: fig9.unstable_grid_points
  target: railway_fig9
  quantity: number of mass-ratio grid points on 0.6-1.66 (both designs) where the as-printed (LMI) loop is unstable
    (reported)
  value: 0
  tolerance:
    abs: 0.5
  tolerance_reason: a count on the configured grid
  source:
    where: 'project: the unstable as-printed (LMI) loops of Figs 8/9 are counted, not hidden'
  kind: derived
  note: >-
    0: with the default (well-posed) controller stage both designs are stable on the whole of
    0.6-1.66 (fig9.m30_2_flat_spread); the conditioned controller stage (controller='conditioned',
    not unique, rounding-decided) gives 20 (27 with the direct backend's conditioned controller).
    The default controller stage is well-posed (unique minimiser; 1e-15 perturbations of the solver
    data move the achieved norm by < 1e-6), so the outcome does not depend on rounding.
- id: fig9.variant_m30_2_flat_spread
  target: railway_fig9
  quantity: relative spread of alpha_cm on 0.6-1.66 for the regularised Riccati variant, 30.2 kg design
  value: 0.1
  compare: le
  tolerance_reason: the bound of fig9.m30_2_flat_spread
  source:
    where: assumption variant a3
  kind: derived
  note: '1e-9: alpha_cm is the pole pinned at -d_x2/sqrt(2), independent of m2 (by construction)'
- id: fig9.variant_m30_2_plateau
  target: railway_fig9
  quantity: median alpha_cm on 0.6-1.66 of the regularised Riccati variant (30.2 kg design) against the pinned pole
    -d_x2/sqrt(2) = -1e-3/sqrt(2)
  value: -0.00070710678
  tolerance:
    rel: 0.0001
  tolerance_reason: the closed form
  source:
    where: 'project closed form: the fictitious noise on y3 pins a closed-loop pole at -d_x2/sqrt(2) through the
      s = 0 zeros of acceleration measurement'
  kind: derived
- id: fig9.variant_m50_2_plateau
  target: railway_fig9
  quantity: median alpha_cm on 0.6-1.66 of the regularised Riccati variant (50.2 kg design) against the pinned pole
    -d_x2/sqrt(2) = -1e-3/sqrt(2)
  value: -0.00070710678
  tolerance:
    rel: 0.0001
  tolerance_reason: the closed form
  source:
    where: 'project closed form: the fictitious noise on y3 pins a closed-loop pole at -d_x2/sqrt(2) through the
      s = 0 zeros of acceleration measurement'
  kind: derived
- id: fig9.variant_m30_2_lower_limit_kg
  target: railway_fig9
  quantity: lower stability limit of the regularised Riccati variant, 30.2 kg design [kg]
  value: 8.69
  tolerance:
    abs: 0.005
  tolerance_reason: half a unit of the last digit of 8.69 kg
  source:
    where: 'project: the structural lower limit of fig9.m30_2_lower_limit_kg, for the regularised Riccati variant'
  kind: derived
- id: fig9.variant_m30_2_upper_limit_ratio
  target: railway_fig9
  quantity: upper mass-ratio stability limit of the regularised Riccati variant, 30.2 kg design (I fixed)
  value: 3.75
  tolerance:
    abs: 0.005
  tolerance_reason: half a unit of the last digit of the recorded 3.75
  source:
    where: 'project, beyond the paper: the stability range of the mass ratio, recorded as 0.29-3.75 with I fixed
      (0.36-3.42 with I scaled, assumption a6_roll_inertia) when the design was first studied'
  kind: derived
- id: fig9.lmi_other_controller_lower_limit_kg_shift
  target: railway_fig9
  quantity: >-
    change of the 30.2 kg design's lower stability limit [kg] (fig9.m30_2_lower_limit_kg) between
    the two backends of servorepro.hinf.lmi_synthesis (direct against cvxpy; same problem, level and
    controller stage)
  value: 0.0
  tolerance:
    abs: 0.005
  tolerance_reason: >-
    the tolerance of fig9.m30_2_lower_limit_kg; a larger change means that the entry's outcome
    depends on the backend, not on the design problem
  source:
    where: >-
      the project's cross-check of the two LMI backends on the as-printed type-4 designs of Figs 9/10
  kind: derived
  note: >-
    both backends pose the same well-posed controller stage and agree: optimal levels within 5e-9
    relative, lower limits 8.691 kg both, stable on 0.288-10 (30.2 kg) and 0.173-10 (50.2 kg) both.
    With the conditioned stage the two backends return different certified controllers: lower limits
    8.69 and 23.2 kg (the direct one unstable, alpha_Km about +8.5e3 1/s).
- id: fig9.lmi_other_controller_unstable_points_shift
  target: railway_fig9
  quantity: >-
    change of the number of unstable mass-ratio grid points on 0.6-1.66 (both designs,
    fig9.unstable_grid_points) between the direct and the cvxpy backend of the LMI synthesis
  value: 0
  tolerance:
    abs: 0.5
  tolerance_reason: the tolerance of fig9.unstable_grid_points (a count)
  source:
    where: >-
      the project's cross-check of the two LMI backends on the as-printed type-4 designs of Figs 9/10
  kind: derived
  note: >-
    0 against 0 (see fig9.lmi_other_controller_lower_limit_kg_shift); with the conditioned stage the
    backends give 20 and 27.
- id: fig10.best_ratio
  target: railway_fig10
  quantity: mass ratio (on 0.6-1.66) of the most negative α_max of the own LQG controller
  value: 1.0
  tolerance:
    abs: 0.2
  tolerance_reason: '''near 100 %'' read as 80-120 %'
  source:
    where: 4.2 (printed for the LQG of ref (4), not available; our own tuning, see not_carried)
  kind: derived
  expect: discrepancy
  explanation: 'Ref (4)''s LQG is not available. With pure acceleration measurements every LQG tuning tried (ρ =
    1e-8…1e-4, W = 1…1e6, V = 1e-8…1e-2, y2 and y3: 18 tunings) has a closed-loop pole pinned at −√(V/W)/√2-like
    values near zero that dominates α_max on the whole lower side, so α_max is flat for ratios ≤ 1 and the minimum
    is at the lower end of the range (0.60 here); no tuning tried shows a minimum near 100 %.'
- id: fig10.decrease_worse_than_increase
  target: railway_fig10
  quantity: α_max at ratio 0.6 exceeds α_max at 1.66 (stability drops more for decreasing mass)
  value: true
  source:
    where: 4.2 (printed for the LQG of ref (4); our own tuning)
  kind: derived
  expect: discrepancy
  explanation: 'The own LQG (ρ = 1e-6, y3) is flat at the pinned pole for decreasing mass and loses stability for
    increasing mass (unstable above 1.19): the opposite direction. Cheaper control (ρ = 1e-8) narrows the upper
    limit to 1.06; ρ ≥ 1e-4 keeps it stable to 20x. The paper''s direction is not reproduced by any tuning tried.'
- id: fig10.lqg_range_narrower_than_hinf
  target: railway_fig10
  quantity: the stability range in mass ratio of our own LQG lies inside that of the as-printed H-infinity type-4
    design
  value: true
  source:
    where: abstract and 4.2 (ref (4) LQG not available; our own tuning against the as-printed H-infinity type 4)
  kind: derived
  note: >-
    own LQG (rho = 1e-6, y3): stable on 0.288-1.188; as-printed H-infinity type 4 (LMI, 30.2 kg):
    0.288-10 (the search end), so the LQG range lies inside it (both share the structural lower
    limit 0.288). The conditioned controller stage (controller='conditioned', not unique,
    rounding-decided) gives 0.288-1.065, narrower than the LQG upward; the regularised Riccati
    variant 0.288-3.75. The default controller stage is well-posed (unique minimiser; 1e-15
    perturbations of the solver data move the achieved norm by < 1e-6), so the outcome does not
    depend on rounding.
- id: fig10.lower_limit_ratio
  target: railway_fig10
  quantity: 'lower mass-ratio stability limit of the LQG loop (same as H∞: structural)'
  value: 0.2878
  tolerance:
    abs: 0.0005
  tolerance_reason: the H∞ value of fig9 (0.28778) to 4 digits; the two limits agree if the loss is structural
  source:
    where: project cross-check of the structural limit of fig9.m30_2_lower_limit_kg (8.69/30.2 = 0.2878)
  kind: derived
- id: fig10.lmi_other_controller_same_stability
  target: railway_fig10
  quantity: >-
    the as-printed H-infinity type-4 design (30.2 kg) from the direct backend of
    servorepro.hinf.lmi_synthesis is stable at the same grid mass ratios as the one from the cvxpy
    backend (same problem, level and controller stage)
  value: true
  source:
    where: >-
      the project's cross-check of the two LMI backends on the as-printed type-4 designs of Figs 9/10
  kind: derived
  note: >-
    stability differs at 0 of the 77 grid ratios (alpha_cm at ratio 0.297: -0.01907 1/s for both;
    stable on 0.288-10 both). With the conditioned stage the two backends' controllers differ at 25
    of the 77 ratios (0.297-0.764; at 0.297 alpha_cm -4.0e-4 against +8.4e3 1/s).
- id: table2.lmi_riccati_rel_diff
  target: railway_table2
  quantity: 'max over types 1-2 of |gamma_opt(LMI)/gamma_opt(Riccati) - 1| at the Table 2 gamma (same problem: y2
    with the printed noise)'
  value: 0.001
  compare: le
  tolerance_reason: 'the agreement required of the two syntheses on the railway plant: 1e-3 (bisection rtol
    1e-4, LMI solver accuracy ~1e-6)'
  source:
    where: 'project cross-check of the LMI synthesis (after its scaling) against the checked Riccati bisection on
      the same problem; 8e-5 relative when first measured'
  kind: derived
  note: >-
    types 3/4: the LMI solves the as-printed singular problem, the Riccati the regularised variant;
    compared in table2.eps_type4_level_ratio. The levels agree; the controllers need not: the type-2
    LMI controller (a cross-check, not the printed design) has alpha_Km = +207 1/s where the Riccati
    central controller has -0.354 1/s.
- id: table2.eps_type4_level_ratio
  target: railway_table2
  at:
    eps: 0.0001
    type: 4
  quantity: optimal level of the regularised Riccati variant (d = eps (1, 1, 0.1) on y3) over the as-printed LMI
    optimum, type 4, gamma = 40
  value: 1.0
  tolerance:
    rel: 0.001
  tolerance_reason: the agreement of the two syntheses on one problem (table2.lmi_riccati_rel_diff); the eps ->
    0 limit of the level
  source:
    where: 'project: the eps -> 0 behaviour of the regularised Riccati variant (assumption a3_y3_noise) against the
      as-printed LMI design'
  kind: derived
  note: >-
    eps = 0.1 ... 1e-4: level/LMI = 1.00004-1.00006 for types 3 and 4 (table2.csv, part eps study):
    the level is continuous at eps = 0
- id: table2.eps_type4_alpha_cm
  target: railway_table2
  at:
    eps: 0.0001
    type: 4
  quantity: alpha_cm of the regularised Riccati variant at eps, type 4, gamma = 40 [1/s], against the pinned pole
    -eps d_x2/sqrt(2)
  value: -7.0710678e-05
  tolerance:
    rel: 0.001
  tolerance_reason: closed form -eps/sqrt(2) (d_x2 = eps); by construction of the fictitious noise
  source:
    where: 'project closed form: the fictitious noise pins a closed-loop pole at -d_x2/sqrt(2)
      (fig9.variant_m30_2_plateau)'
  kind: derived
  note: >-
    alpha_cm = -eps/sqrt(2) for eps = 0.1 ... 1e-4: it tends to 0 with eps. The as-printed (LMI)
    loop's slowest pole is at -0.0196 1/s (table2.type4_loop_stable), so the eps -> 0 limit of the
    variant's loop is not the default LMI design, although the level is continuous
    (table2.eps_type4_level_ratio); the conditioned controller stage's loop (-5.4e-7 1/s) lies next
    to that limit.
- id: table2.eps_type4_breakdown_level_ratio
  target: railway_table2
  at:
    eps: 1.0e-05
    type: 4
  quantity: the same level ratio at eps = 1e-5 (numerical breakdown of the Riccati bisection)
  value: 1.01
  compare: ge
  tolerance_reason: 'reported: a ratio above the back-off means the bisection no longer finds the optimum (obtained
    ~1680, with an unstable central controller)'
  source:
    where: 'project: Riccati synthesis near the singular limit'
  kind: derived
- id: table2.eps_smallest_solved
  target: railway_table2
  quantity: 'smallest eps of eps_study for which the Riccati synthesis of type 4 returns a controller (at 1e-6:
    sb10ad finds no stabilising controller up to 1e6)'
  value: 1.0e-05
  tolerance:
    rel: 1.0e-06
  tolerance_reason: a grid value of config eps_study
  source:
    where: project
  kind: derived
- id: study.cu_scaling
  target: railway_weight_study
  quantity: type-2 threshold with cu/2 divided by twice the threshold with cu (exact 1/cu scaling)
  value: 1.0
  tolerance:
    rel: 0.04
  tolerance_reason: two Brent searches with xtol 2e-2 in log γ (each ±2 %)
  source:
    where: 'project: the weights enter as W_y/γ and cu·W_u, so dividing the performance outputs by cu turns a
      design at (γ, cu) into the same controller at (γ·cu, 1): the type-2 instability threshold (no bogie weight in
      its z) scales exactly as 1/cu'
  kind: derived
- id: study.min_advantage
  target: railway_weight_study
  quantity: smallest ratio gamma*(type 2)/gamma*(type 4) over all weight variants (Riccati central controllers;
    type 4 = regularised variant)
  value: 1.0
  compare: ge
  tolerance_reason: 'a bound: type 4 must reach a smaller γ than type 2 in every variant; independent of cu'
  source:
    where: 5.(1), with the regularised Riccati variant for type 4 (the y3 noise decides the advantage, assumption
      a3)
  kind: derived
- id: study.wu_variant_type4_limit
  target: railway_weight_study
  quantity: type-4 stability limit with W_u ∝ ((s + 2π·2)/(s + 2π·0.1))², cu recalibrated so type 2 stays at 95
    (an upper bound when type 4 is stable on the whole grid)
  value: 1.0
  compare: le
  tolerance_reason: the claim 'stable down to γ = 1' as a bound
  source:
    where: 'project: the fig5 claim that type 4 stays stable down to γ = 1, with the W_u variant (s + 2 pi 2)/(s +
      2 pi 0.1); Riccati, type 4 = regularised variant'
  kind: derived
