# Catalog of every figure and table of the five documents (source of the ledger rows).
# Built from the OCR seeds (config/seeds/).
# Captions, sources and notes of the items (tests/test_catalog_sources.py checks them):
# - caption_ja: the caption as the seed prints it, OCR errors included (empty when the seed
#   prints no Japanese caption); reading_ja: its corrected reading where the OCR garbled it.
#   Figures show reading_ja where there is one, else caption_ja.
# - source: begins with "seed line N" (or "seed lines N–M"), N the line caption_ja begins on
#   (an item without caption_ja quotes what stands there: a label or an English caption), or
#   with "not in the seed" and why. Every other line it cites is written line N 「quote」 (or
#   lines N–M 「quote」), the quote beginning on line N. Verbatim means equal after the
#   normalisation of the reference quotes (servorepro.seeds: TeX, NFKC, whitespace, small kana).
# - note: what a reviewer needs to read the item, in its own words: no files outside the
#   repository and no codes defined only there; a seed line it cites is written as in source
#   (line N 「quote」), ids of corrections and assumptions are those of config/reference/.
# Where the seed's own numbering is inconsistent (a label that duplicates another), the item
# is numbered as the text cites it and the note says so.
documents:
  hydraulic:
    seed: 000_bd3a6df4a22966c3.txt
    title_ja: "油圧式ソフトサーボ機構非線形モデルの数値解析"
    title_en: "Non-Linear Simulation Study of a Hydraulic Soft Servomechanism with Velocity-Feedback Loop"
    library: [hydraulic]   # the library code its targets run (rule inputs)
    builders: [hydraulic]   # the modules of servorepro.targets that register its builders
  hirai:
    seed: 001_3fcc3fa02757ccf6.txt
    title_ja: "非線形要素を持つサーボ機構の振動現象に関する研究"
    title_en: "A Study of Oscillation Phenomena in Servomechanisms with Nonlinear Elements"
    library: [nonlinear]   # the library code its targets run (rule inputs)
    builders: [hirai_ch1_2, hirai_ch3, hirai_ch4_5]   # the modules of servorepro.targets that register its builders
  rootshift:
    seed: 002_5351b88547f337a4.txt
    title_ja: "安定制御のための一計算法"
    title_en: "A Computational Method for Stabilizing Control"
    library: [rootshift.py]   # the library code its targets run (rule inputs)
    builders: [rootshift]   # the modules of servorepro.targets that register its builders
  sensitivity:
    seed: 003_a6117e3e3841e478.txt
    title_ja: "サーボ機構の Sensitivity 設計法 (第1報)"
    title_en: "Sensitivity Design Method for Servomechanisms (Report 1)"
    library: [sensitivity.py]   # the library code its targets run (rule inputs)
    builders: [sensitivity]   # the modules of servorepro.targets that register its builders
  railway:
    seed: 004_e4219aca1ce8778e.txt
    title_ja: "鉄道車両のアクティブ制振における制振性能の改善 (H∞制御則を適用した模型実験装置による検討)"
    title_en: "Improvement of Control Performance for Active Vibration Control of Railway Vehicle (Adoption of H∞ Control Law to a Scaled Model on a Test Apparatus)"
    library: [railway, hinf]   # the library code its targets run (rule inputs)
    builders: [railway_common, railway_plant, railway_design, railway_response, railway_mass]   # the modules of servorepro.targets that register its builders
# Shared steps: expensive work several items consume (an item's `build: steps:` names them).
# `output` is relative to results_dir; `scatter` names the config key that splits the step
# over that many jobs (gathered in order; servorepro build runs it as one chunk).
steps:
  hydraulic_sweep:
    doc: hydraulic
    config: [treatment, fast, reference, grid]
    output: hydraulic/hydraulic_sweep.csv
    scatter: sweep_chunks
    mem_mb: 2000
    runtime: 30
  hydraulic_trajectories:
    doc: hydraulic
    config: [treatment, reference, fig7, fig9]
    output: hydraulic/steps/trajectories.csv
    mem_mb: 1000
    runtime: 15
  railway_gamma_sweep:
    doc: railway
    config: [vehicle, weights, backoff, methods, gamma_sweep, sampling]
    output: railway/steps/gamma_sweep.csv
    mem_mb: 2000
    runtime: 20
  railway_designs:
    doc: railway
    config: [vehicle, weights, backoff, methods, design_gamma, sampling.fig7, mass.type, mass.gamma, mass.design_m2, mass.roll_inertia]
    output: railway/steps/designs.json
    mem_mb: 1000
    runtime: 10
items:
  # ------------------------------------------------------------------ hydraulic (000)
  - target: hydraulic_fig1
    doc: hydraulic
    original: "図1"
    kind: schematic
    caption_ja: "油圧式サーボ機構の構成"
    caption_en: "Configuration of a hydraulic servomechanism"
    source: "seed line 49; the note under the figure, line 47 「(注) 二点鎖線で示した速度検出ループについては第2章で説明。」"
    note: "block diagram; the velocity-feedback loop drawn as a two-dot chain line is explained in ch. 2"
  - target: hydraulic_fig2
    doc: hydraulic
    original: "図2"
    kind: schematic
    caption_ja: "サーボ機構の典型的な応答パターン"
    caption_en: "Typical response patterns of servomechanisms"
    source: "seed line 64; sub-panels cited in the text, line 57 「(図2(a, ii), (b, ii))」 and line 57 「同図(a, iii), (b, iii)のように」"
    note: "qualitative sketch of hard vs soft responses; no computation"
  - target: hydraulic_fig3
    doc: hydraulic
    original: "図3"
    kind: schematic
    caption_ja: "サーボ機構のステップ入力に対する応答パターン"
    caption_en: "Response patterns of servomechanisms to a step input"
    source: "seed line 243; panels line 237 「(a) 対時間変位」, line 241 「(b) 位相面軌道」; described in the text, line 224 「ここで図3はかかるサーボ機構にステップ入力」"
    note: "model sketch (trajectories I–IV, displacement vs time and y–ẏ phase plane); no numbers"
  - target: hydraulic_fig4
    doc: hydraulic
    original: "図4"
    kind: schematic
    caption_ja: "油圧式ソフトサーボ機構の詳細構成"
    caption_en: "Detailed configuration of the hydraulic soft servomechanism"
    source: "seed line 248; described in the text, line 252 「図4は図1に示した実線、二点鎖線の位置、速度両フィードバックループを有する」"
    note: "detailed block diagram with position and velocity feedback loops"
  - target: hydraulic_fig5
    doc: hydraulic
    original: "図5"
    kind: schematic
    caption_ja: "スプール弁 シリンダ系の構造"
    caption_en: "Structure of the spool-valve / cylinder system"
    source: "seed line 282; cited in the text, line 273 「図4をモデル化すれば図5のように」"
    note: "model sketch with sign conventions (origin at neutral position)"
  - target: hydraulic_fig6
    doc: hydraulic
    original: "図6"
    kind: schematic
    caption_ja: "油圧式ソフトサーボ機構のブロック線図"
    caption_en: "Block diagram of the hydraulic soft servomechanism ((a) dimensional, (b) non-dimensional form)"
    source: "seed line 428; panels line 422 「(a) 有次元表現の場合」, line 426 「(b) 無次元表現の場合」; described in the text, line 394 「図6は先に求めた有次元の場合と上述の無次元の場合のブロック線図を対比して示したものである。」"
    note: "block diagrams; no computation"
  - target: hydraulic_fig7
    doc: hydraulic
    original: "図7"
    kind: computed
    build: {config: [treatment, fast, reference, grid, fig7], steps: {sweep: hydraulic_sweep, trajectories: hydraulic_trajectories}, mem_mb: 1000, runtime: 5}
    caption_ja: "サーボ弁とシリンダの挙動 (パラメータ R_f)"
    caption_en: "Behaviour of the servo valve and the cylinder (parameter R_f)"
    source: "seed line 508, continued line 515 「図7 サーボ弁とシリンダの挙動(パラメータ R_f ) (続き)」; panels line 505 「(a) C_L = 0.25 , r = 0.3 の場合」, line 513 「(b) C_L = 0.25 , r = 0.8 の場合」; described in the text, line 440 「図7はサーボ弁とシリンダの挙動を示す。」"
    note: "lost figure, recompute time histories Z, X, Y, V, acceleration, family R_f; OCR prints τ as r in the panel labels"
  - target: hydraulic_fig8
    doc: hydraulic
    original: "図8"
    kind: computed
    build: {config: [treatment, fast, reference, grid, fig8], steps: {sweep: hydraulic_sweep}, mem_mb: 1000, runtime: 5}
    caption_ja: "最大衝撃加速度の変化傾向 (パラメータ γ, C_L)"
    reading_ja: "最大衝撃加速度の変化傾向 (パラメータ τ, C_L)"
    caption_en: "Trend of the maximum shock acceleration (parameters τ, C_L)"
    source: "seed line 537, continued line 555 「図8 最大衝撃加速度の変化傾向(パラメータ γ, C_L )(続き)」; panels line 534 「(a) γ を定めて C_L を変えた場合」 (line 522 「(a, i) γ = 0.3」 to line 532 「(a, iii) γ = 0.8」), line 552 「(b) C_L を定めて γ を変えた場合」 (line 541 「(b, i) C_L = 0.25」 to line 550 「(b, iii) C_L = 1.0」); described in the text, line 440 「又図8は G に与える C_L, τ の影響を示す。」 and line 455 「図8は制動時に生ずる最大衝撃加速度 G の計算結果を示す。」"
    note: "G against R_f; caption OCR prints γ for τ (fixed); §5.1 ratios are in hydraulic_text_values"
  - target: hydraulic_fig9
    doc: hydraulic
    original: "図9"
    kind: computed
    build: {config: [treatment, fast, reference, grid, fig9, table2], steps: {sweep: hydraulic_sweep, trajectories: hydraulic_trajectories}, mem_mb: 1000, runtime: 5}
    caption_ja: "シリンダの挙動 (パラメータ R_f)"
    caption_en: "Behaviour of the cylinder (parameter R_f): Y–Ẏ phase plane of the braking region"
    source: "seed line 576, continued line 600 「図9 シリンダの挙動(パラメータ R_f ) (続き)」 and line 612 「図9 シリンダの挙動(パラメータ R_f ) (続き)」; panels line 573 「(a) C_L = 0.25 一定に定めて r を変えた場合」, line 598 「(b) C_L = 0.5 一定に定めて γ を変えた場合」, line 610 「(c) C_L = 1.0 一定に定めて γ を変えた場合」; described in the text, line 461 「図9は図3(b)に示したシリンダ変位」 and line 463 「図9を考察すると」"
    note: "the OCR keeps only some sub-panel labels ((a, i–ii), (b, i–iii), (c, iii)); all nine panels are drawn, C_L 0.25, 0.5, 1.0 (a–c) × τ 0.3, 0.4, 0.8 (i–iii); §5.2 overshoots are in hydraulic_text_values"
  - target: hydraulic_table1
    doc: hydraulic
    original: "表1"
    kind: table
    build: {config: [treatment, fast, reference, grid], steps: {sweep: hydraulic_sweep}, mem_mb: 1000, runtime: 5}
    caption_ja: "計算項目"
    caption_en: "Calculation items (parameter grid of the simulations)"
    source: "seed line 442; the rows lines 444–447 「項目 計算定数」; the note line 449 「(注) それぞれの C_L に対して τ を、そのそれぞれに対して R_f を定めて計算。」; cited in the text, line 438 「表1は計算項目表である。」"
    note: "grid τ × C_L × R_f as printed (plus τ = 0.6, 0.8, which Table 2 uses); the table gives G, ΔY, max|P| and the validity flag |P| ≤ 1 (no cavitation) of every run"
  - target: hydraulic_table2
    doc: hydraulic
    original: "表2"
    kind: table
    build: {config: [treatment, fast, reference, grid, table2], steps: {sweep: hydraulic_sweep}, mem_mb: 1000, runtime: 10}
    caption_ja: "オーバシュート (ΔY) を生じない位置、速度フィードバック比 (R_f) の最低値 (例)"
    caption_en: "Minimum position/velocity feedback ratio R_f giving no overshoot ΔY (examples)"
    source: "seed line 471; the rows lines 473–477 「慣性負荷係数 ( C_L ) サーボ弁 時定数 ( τ )」; cited in the text, line 465 「R_f の限界値を表2に示す。」"
    note: "rows τ 0.3–0.8, columns C_L 0.25–1.0; read on the R_f grid 表1 prints (0.1 steps to 0.4) with ΔY <= 0.03: 8 of 16 cells; the best single threshold gives 12, none all 16, so mismatching cells are expected discrepancies"
  - target: hydraulic_text_values
    doc: hydraulic
    original: "§5.1, §5.2 (本文中の数値)"
    kind: text
    build: {config: [treatment, fast, reference, grid, text_values], steps: {sweep: hydraulic_sweep}, mem_mb: 1000, runtime: 5}
    caption_ja: "5.1 最大衝撃加速度 … 5.2 オーバシュートの発生傾向とオーバシュート量"
    caption_en: "Shock-acceleration ratios (≈0.6, ≈0.83, 1.25) and overshoots (ΔY = 0.13, 0.19) quoted in the text"
    source: "seed line 453 and line 459 「5.2 オーバシュートの発生傾向とオーバシュート量」 (the headings of §5.1 and §5.2); the ratios line 455 「G_{R_f = 1.0} / G_{R_f = 0.0} は約0.6に低下する。」 and line 457 「は1.25とかなり大きくなることが判る。」; the overshoots line 463 「( R_f = 0.0 においては Δ Y = 0.13 )」"
    note: "fixed values of the other parameters not stated in the report (underdetermined); overshoots match at τ = 0.6, not at the Fig. 9 panel τ 0.8; also the §5.3 monotonicity statements, tested over the whole 表1 grid"
  # ------------------------------------------------------------------ hirai (001), chapter 1
  - target: hirai_fig_overview
    doc: hirai
    original: "内容梗概の図 (無番号)"
    kind: schematic
    caption_ja: ""
    caption_en: "Block diagram of a servomechanism with nonlinear elements A (amplifier saturation/relay), B (friction) and C (gear backlash)"
    source: "seed line 120 「これらの非線形要素を考慮してサーボ機構の構成図をかくと，下図のようになる。」 (the abstract, under the heading line 118 「内 容 梗 概」; no number, no caption)"
    note: "unnumbered, uncaptioned figure of the abstract; target name chosen here"
  - target: hirai_fig1_1
    doc: hirai
    original: "第1.1図"
    kind: schematic
    caption_ja: "クーロン摩擦のあるサーボ機構の構成図"
    caption_en: "Block diagram of a servomechanism with Coulomb friction"
    source: "seed line 176 (OCR 第 1・1 図); described in the text, line 178 「第 1・1 図はクーロン摩擦のある簡単なサーボ機構の構成図であつて」"
    note: "OCR prints 第 1・1 図"
  - target: hirai_fig1_2
    doc: hirai
    original: "第1.2図"
    kind: schematic
    caption_ja: "クーロン摩擦特性"
    caption_en: "Coulomb friction characteristic"
    source: "seed line 205"
  - target: hirai_fig1_3
    doc: hirai
    original: "第1.3図"
    kind: schematic
    caption_ja: "構成図の変換"
    caption_en: "Transformation of the block diagram"
    source: "seed line 209"
  - target: hirai_fig1_4
    doc: hirai
    original: "第1.4図"
    kind: schematic
    caption_ja: "変換された構成図"
    caption_en: "Transformed block diagram"
    source: "seed line 215; announced line 211 「さらにこの構成図を第1.4図のように変換する。」"
  - target: hirai_fig1_5
    doc: hirai
    original: "第1.5図"
    kind: schematic
    caption_ja: "出力速度とクーロン摩擦トルクの時間的変化"
    caption_en: "Time variation of the output velocity and the Coulomb friction torque"
    source: "seed line 230"
    note: "schematic time chart, not regenerated; Fig 1.6 computes the output-velocity waveform it sketches"
  - target: hirai_fig1_6
    doc: hirai
    original: "第1.6図"
    kind: computed
    build: {config: [ch1_2.fig1_6], mem_mb: 1000, runtime: 5}
    caption_ja: "出力速度波形(計算値)"
    caption_en: "Output velocity waveform (calculated)"
    source: "seed line 271; parameters line 265 「第1.6図は ω=2, ζ=0.6, F/KA=0.2 と」"
    note: "ω = 2, ζ = 0.6, F/KA = 0.2 printed"
  - target: hirai_fig1_7
    doc: hirai
    original: "第1.7図"
    kind: computed
    build: {config: [ch1_2.fig1_7], mem_mb: 1000, runtime: 5}
    caption_ja: "出力に停滯を生ずる限界"
    caption_en: "Limit for the occurrence of output sticking"
    source: "seed line 318"
    note: "sticking-limit curves F/KA vs ω, family ζ (ζ values not printed: assumed); (1.18) with the factor ζ on exp(−ζT) sin βT that the print drops (cos φ2 = β, sin φ2 = ζ; correction c7_eq1_18_zeta_factor), the printed form drawn dotted"
  - target: hirai_fig1_8
    doc: hirai
    original: "第1.8図"
    kind: computed
    build: {config: [ch1_2.fig1_8_9], mem_mb: 1000, runtime: 5}
    caption_ja: "クーロン摩擦を持つサーボ機構の振幅特性 (出力速度の最大振幅と入力信号の振幅の比)"
    caption_en: "Amplitude characteristic of the servomechanism with Coulomb friction (ratio of the maximum output-velocity amplitude to the input amplitude)"
    source: "seed lines 340–341; described in the text, line 343 「との関係の1例を図示すれば第1.8図の曲線の」"
    note: "family F/KA with hatched sticking region; ζ and F/KA values not printed (assumed)"
  - target: hirai_fig1_9
    doc: hirai
    original: "第1.9図"
    kind: computed
    build: {config: [ch1_2.fig1_8_9], mem_mb: 1000, runtime: 5}
    caption_ja: "クーロン摩擦をもつサーボ機構の位相特性"
    caption_en: "Phase characteristic of the servomechanism with Coulomb friction"
    source: "seed line 351; eq. (1.20) line 354 「ξ = tan^{-1} \\frac{2ζω}{1-ω^2}」; described in the text, line 356 「第1.9図のような位相特性を得る。」"
    note: "(1.20) with the factor √((1−ω²)²+4ζ²ω²)/ω = 1/B₁ where the print has its inverse B₁ ((1.20) is (1.10) with B₂/B₁ substituted; correction c8_eq1_20_gain_factor), the printed form drawn dotted; ζ and F/KA values not printed (assumed)"
  - target: hirai_fig1_10
    doc: hirai
    original: "第1.10図"
    kind: experimental
    build: {config: [ch1_2.fig1_10_11], mem_mb: 1000, runtime: 5}
    caption_ja: "振幅特性 (实验值: ω0 = 18.8)"
    reading_ja: "振幅特性 (実験値: ω0 = 18.8)"
    caption_en: "Amplitude characteristic (experimental, ω0 = 18.8)"
    source: "seed line 367 (OCR 第 1.10 图, 实验值)"
    note: "measured on a small AC two-phase servo, no data printed; drawn instead: the theory at ω = ω_a/18.8, labelled as a theory overlay (the rig's ζ and F/KA assumed); OCR 图/实验值 fixed"
  - target: hirai_fig1_11
    doc: hirai
    original: "第1.11図"
    kind: experimental
    build: {config: [ch1_2.fig1_10_11], mem_mb: 1000, runtime: 5}
    caption_ja: "位相特性 (实验值: ω0 = 18.8)"
    reading_ja: "位相特性 (実験値: ω0 = 18.8)"
    caption_en: "Phase characteristic (experimental, ω0 = 18.8)"
    source: "seed line 371 (OCR 第 1.11 图, 实验值)"
    note: "measured, no data printed; drawn instead: the theory at ω0 = 18.8, labelled as a theory overlay (the rig's ζ and F/KA assumed); OCR 图/实验值 fixed"
  - target: hirai_fig1_12
    doc: hirai
    original: "第1.12図"
    kind: schematic
    caption_ja: "クーロン摩擦のある高次サーボ機構"
    caption_en: "Higher-order servomechanism with Coulomb friction"
    source: "seed line 386 (OCR 第1・12図)"
    note: "block diagram; OCR prints 第1・12図"
  - target: hirai_fig1_13
    doc: hirai
    original: "第1.13図"
    kind: schematic
    caption_ja: "変換された高次サーボ機構の構成図"
    caption_en: "Transformed block diagram of the higher-order servomechanism"
    source: "seed line 405"
  - target: hirai_fig1_14
    doc: hirai
    original: "第1.14図"
    kind: computed
    build: {config: [ch1_2.fig1_14], mem_mb: 1000, runtime: 5}
    caption_ja: "出力に停滞現象を生ずる限界 (三次系の場合)"
    caption_en: "Limit for the occurrence of output sticking (third-order system)"
    source: "seed line 468; parameters line 470 「ζ_1 = 0.4 、 ζ_2 = 0.5 および ζ_1 = 0.4 、 ζ_2 = 1.5 としたもの」"
    note: "(ζ1, ζ2) = (0.4, 0.5) and (0.4, 1.5) printed; the third-order model with the friction term K1F(1 + T2 d/dt) sgn(dθ/dt) in (1.21), h′ = h/c in (1.25) and g for the OCR's γ in (1.27), (1.29) (corrections c10_eq1_21_friction_term, c11_h_prime, c12_c13_eq1_27_1_29)"
  # ------------------------------------------------------------------ hirai chapter 2
  - target: hirai_fig2_1
    doc: hirai
    original: "第2.1図"
    kind: schematic
    caption_ja: "クーロン摩擦のあるリレーサーボ機構の構成図"
    caption_en: "Block diagram of a relay servomechanism with Coulomb friction"
    source: "seed line 496"
  - target: hirai_fig2_2
    doc: hirai
    original: "第2.2図"
    kind: schematic
    caption_ja: "リレー特性"
    caption_en: "Relay characteristics ((a) with hysteresis h, (b) other characteristic)"
    source: "seed line 505; sub-figures cited line 501 「第2.2図(a)に示すようなリレー特性」 and line 516 「これに対しリレー特性が第2.2図(b)」"
    note: "one entry for sub-figures (a), (b)"
  - target: hirai_fig2_3
    doc: hirai
    original: "第2.3図"
    kind: schematic
    caption_ja: "クーロン摩擦特性"
    caption_en: "Coulomb friction characteristic"
    source: "seed line 526"
  - target: hirai_fig2_4
    doc: hirai
    original: "第2.4図"
    kind: schematic
    caption_ja: "自励振動を発生している場合の制御系諸量の時間的变化"
    reading_ja: "自励振動を発生している場合の制御系諸量の時間的変化"
    caption_en: "Time variation of the control-system variables during self-oscillation"
    source: "seed line 550 (OCR 第 2-4 図, 变化)"
    note: "schematic time chart, not regenerated; Fig 2.6 computes the self-oscillation waveform it sketches"
  - target: hirai_fig2_5
    doc: hirai
    original: "第2.5図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_5], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動の角周波数と位相差"
    caption_en: "Angular frequency and phase difference of the self-oscillation"
    source: "seed line 616; parameters line 610 「第2.5図は1例として KM=50 , h=10 , T_1=0.1 として」"
    note: "ω0 and φ2 vs F/M; KM = 50, h = 10, T1 = 0.1 printed"
  - target: hirai_fig2_6
    doc: hirai
    original: "第2.6図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_6], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動の出力波形 (KM=50, h=10, T1=0.1, F/M=0.2)"
    caption_en: "Output waveform of the self-oscillation (KM = 50, h = 10, T1 = 0.1, F/M = 0.2)"
    source: "seed lines 620–621; described in the text, line 623 「第 2.6 図は KM = 50 , h = 10 , T_f = 0.1 , F/M = 0.2 として」"
  - target: hirai_fig2_7
    doc: hirai
    original: "第2.7図"
    kind: schematic
    caption_ja: "強制振動時の制御系諸量の時間的变化"
    reading_ja: "強制振動時の制御系諸量の時間的変化"
    caption_en: "Time variation of the control-system variables under forced oscillation"
    source: "seed line 646 (OCR 变化)"
    note: "schematic time chart; optional regeneration"
  - target: hirai_fig2_8
    doc: hirai
    original: "第2.8図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_8], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域(1)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (1)"
    source: "seed line 684; h = 10 line 690 「(2.20)式の関係をも h=10 とし、 F/M をパラメータとして示した一例が第2.8図であつて」"
    note: "A_min vs ω, h = 10, family F/M; KM, T1 assumed 50, 0.1"
  - target: hirai_fig2_9
    doc: hirai
    original: "第2.9図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_9], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域(2)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (2)"
    source: "seed line 695; h = 0 line 697 「また k=0 なるヒステリシスのない理想的なリレー特性の場合」 (OCR k for h)"
    note: "same as Fig 2.8 with ideal relay h = 0"
  - target: hirai_fig2_10
    doc: hirai
    original: "第2.10図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_10], mem_mb: 1000, runtime: 5}
    caption_ja: "強制入力に対する出力速度波形 (KM=50, T1=0.1, F/M=0.1, A=10, ω=20)"
    caption_en: "Output-velocity waveform for a forced input (KM = 50, T1 = 0.1, F/M = 0.1, A = 10, ω = 20)"
    source: "seed lines 707–708; described in the text, line 715 「一例として KM=50 , T_1=0.1 , ω=20 , A=10 とし, F/M=0.1 として計算した結果を示せば第2.10図を得る。」"
  - target: hirai_fig2_11
    doc: hirai
    original: "第2.11図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_11], mem_mb: 1000, runtime: 5}
    caption_ja: "リレーヒステリシスのない場合の位相特性"
    caption_en: "Phase characteristic without relay hysteresis"
    source: "seed line 727; the text of §3.4 from line 719 「つぎに強制入力に対する出力速度の位相特性について考察する。」 to line 729 「入力信号の角周波数が丸印で示した点の角周波数よりも小さい場合には基本調波振動を発生しない。」"
    note: "φ vs ω, h = 0, family F/M; A not printed (assumed 10); φ plotted as the velocity's phase lead −(φ1 + φ2) of (2.22), the only sign for which line 729 「-90° よりも大きい一定値に收れんし」 (the high-ω limit above −90°, growing with F/M) and, on the same line, the linear servo's run from +90° to −90° both hold (taken literally, (2.22) tends to +90°(1 − F/M))"
  - target: hirai_fig2_12
    doc: hirai
    original: "第2.12図"
    kind: schematic
    caption_ja: "(2.31)式に対応するサンプル値制御系"
    caption_en: "Sampled-data control system corresponding to Eq. (2.31)"
    source: "seed line 798"
  - target: hirai_fig2_13
    doc: hirai
    original: "第2.13図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_13], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動の図式解"
    caption_en: "Graphical solution of the self-oscillation"
    source: "seed line 1005 (OCR 第2・13 図); parameters line 999 「T_I = 0.1 , KM = 50 としてこの系に発生する自励振動角周波数」 and line 1001 「ただし計算を簡単にするため n=1 とした。」"
    note: "J1 and J2 loci in the ω0–φ2 plane, n = 1, T1 = 0.1, KM = 50; h = 10 assumed"
  - target: hirai_fig2_14
    doc: hirai
    original: "第2.14図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_14], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動角周波数と位相差 (点線：図式解；実線：正確な計算)"
    caption_en: "Self-oscillation angular frequency and phase difference (dotted: graphical solution; solid: exact calculation)"
    source: "seed lines 1009–1010 (OCR 第2・14 図); described in the text, line 1012 「この図で点線が図式的に求めたものであり、実線は」 (the OCR strikes through the figure numbers it prints there, 図2.4.4 and 図2.5.4)"
    note: "OCR prints 第2・14 図; the solid curves are the exact Fig 2.5 solution"
  # ------------------------------------------------------------------ hirai chapter 3
  - target: hirai_fig3_1
    doc: hirai
    original: "第3.1図"
    kind: schematic
    caption_ja: "電気部分にむだ時間のあるサーボ機構の構成図"
    caption_en: "Block diagram of a servomechanism with dead time in its electrical part"
    source: "seed line 1039"
  - target: hirai_fig3_2
    doc: hirai
    original: "第3.2図"
    kind: computed
    build: {config: [ch3.omega], mem_mb: 1000, runtime: 5}
    caption_ja: "ω と L の関係"
    caption_en: "Relation between ω and L"
    source: "seed line 1088; described in the text, line 1090 「第 3.2 図はむだ時間 L と自励振動の角周波数 ω の関係をあらわすものであり」"
    note: "DF self-oscillation frequency vs dead time, L = arccos(ω²)/ω"
  - target: hirai_fig3_3
    doc: hirai
    original: "第3.3図"
    kind: computed
    build: {config: [ch3.zeta, ch3.omega], mem_mb: 1000, runtime: 5}
    caption_ja: "ω と F/Ka の関係"
    caption_en: "Relation between ω and F/Ka"
    source: "seed line 1094"
    note: "uses corrected (3.9) with √(1−ω⁴); ζ family not printed (assumed)"
  - target: hirai_fig3_4
    doc: hirai
    original: "第3.4図"
    kind: computed
    build: {config: [ch3.zeta, ch3.omega], mem_mb: 1000, runtime: 5}
    caption_ja: "L と F/Ka の関係"
    caption_en: "Relation between L and F/Ka"
    source: "seed line 1100; the claim line 1104 「第3.4図よりクーロン摩擦の大きさ F の大きいほど系の安定領域がふえることがわ」"
    note: "printed 「ζ = 0.4, F = 0: unstable for L > 0.75」 does not reproduce (exact 0.8808): expected discrepancy"
  - target: hirai_fig3_5
    doc: hirai
    original: "第3.5図"
    kind: computed
    build: {config: [ch3.zeta, ch3.omega, ch3.dde, ch3.fig3_5], mem_mb: 1000, runtime: 10}
    caption_ja: "安定限界曲線 (ε0: 一定)"
    caption_en: "Stability-limit curves (ε0 constant)"
    source: "seed line 1139"
    note: "computed DF curves (solid) plus analog-computer points (○), the latter replaced by digital DDE simulation; ε0, ζ values assumed"
  - target: hirai_fig3_6
    doc: hirai
    original: "第3.6図"
    kind: computed
    build: {config: [ch3.omega, ch3.dde, ch3.fig3_6], mem_mb: 1000, runtime: 10}
    caption_ja: "安定限界曲線 (ζ: 一定)"
    caption_en: "Stability-limit curves (ζ constant)"
    source: "seed line 1143"
    note: "computed (solid) plus analog-computer points (○) replaced by simulation; ζ = 0.4, ε0 family assumed"
  - target: hirai_fig3_7
    doc: hirai
    original: "第3.7図"
    kind: schematic
    caption_ja: "計算機ブロック線図 (x = τ/2, y = 100/8 ε)"
    caption_en: "Analog-computer block diagram (x = τ/2, y = (100/8)ε)"
    source: "seed line 1147; cited line 1149 「なお、図中○印は第3・7図に示す計算機ブロック線図によるアナログ計算機の演算結果である。」"
  - target: hirai_fig3_8
    doc: hirai
    original: "第3.8図"
    kind: schematic
    caption_ja: "δ法によるむだ時間のある系の位相面軌跡の書き方"
    caption_en: "Construction of phase-plane trajectories of a system with dead time by the δ method"
    source: "seed line 1182"
    note: "construction sketch"
  - target: hirai_fig3_9
    doc: hirai
    original: "第3.9図"
    kind: schematic
    caption_ja: "Δθ なる角をもつ円弧群"
    caption_en: "Family of circular arcs subtending the angle Δθ"
    source: "seed line 1186"
    note: "drawing template"
  - target: hirai_fig3_10
    doc: hirai
    original: "第3.10図"
    kind: computed
    build: {config: [ch3.fig3_10], mem_mb: 1000, runtime: 10}
    caption_ja: "むだ時間のある系の位相面軌道"
    caption_en: "Phase-plane trajectories of the system with dead time"
    source: "seed line 1192; the construction line 1188 「あらかじめ第3.9図に示すような」"
    note: "δ-method emulation plus exact DDE; read 「ζ = 0.4, 1.0」 as ζ = 0.4 with L = 0.4 and 1.0"
  - target: hirai_fig3_11
    doc: hirai
    original: "第3.11図"
    kind: computed
    build: {config: [ch3.fig3_11], mem_mb: 1000, runtime: 5}
    caption_ja: "クーロン摩擦とむだ時間のある系の位相面軌道"
    caption_en: "Phase-plane trajectory of the system with Coulomb friction and dead time"
    source: "seed lines 1226–1227 (OCR オ3.11図); parameters from line 1206 「1例として」 to line 1212 「となるから, Δτ=0.2 とし」"
    note: "ζ = 0.4, F/K = 0.5, L = 1.0, ε = 2, Δτ = 0.2"
  - target: hirai_fig3_12
    doc: hirai
    original: "第3.12図"
    kind: computed
    build: {config: [ch3.fig3_10], mem_mb: 1000, runtime: 10}
    caption_ja: "(3.12)式の過渡応答 (ζ=0.4)"
    caption_en: "Transient response of Eq. (3.12) (ζ = 0.4)"
    source: "seed line 1231 (OCR オ3.12図); described in the text, line 1221 「オ3.12図およびオ3.」"
    note: "computed (solid) plus analog-computer result (dashed), the latter replaced by DDE integration"
  - target: hirai_fig3_13
    doc: hirai
    original: "第3.13図"
    kind: computed
    build: {config: [ch3.fig3_11], mem_mb: 1000, runtime: 5}
    caption_ja: "(3.3)式の過渡応答 (ζ=0.4, F/K=0.5, L=1.0)"
    caption_en: "Transient response of Eq. (3.3) (ζ = 0.4, F/K = 0.5, L = 1.0)"
    source: "seed line 1236; described in the text, line 1238 「図で点線はアナログ計算機の演算結果であつて」"
    note: "computed (solid) plus analog-computer result (dashed), the latter replaced by stick-slip DDE simulation"
  - target: hirai_fig3_14
    doc: hirai
    original: "第3.14図"
    kind: schematic
    caption_ja: "クーロン摩擦とむだ時間のあるリレー要素を持つサーボ機構の構成図"
    caption_en: "Block diagram of the servomechanism with Coulomb friction and a relay element with dead time"
    source: "seed line 1246"
  - target: hirai_fig3_15
    doc: hirai
    original: "第3.15図"
    kind: schematic
    caption_ja: "リレーの切りかえにむだ時間のある場合の制御系諸量の時間的变化（停滞のない場合）"
    reading_ja: "リレーの切りかえにむだ時間のある場合の制御系諸量の時間的変化（停滞のない場合）"
    caption_en: "Time variation of the control-system variables with dead time in relay switching (no stagnation)"
    source: "seed lines 1271–1272 (OCR 变化)"
    note: "qualitative time chart; optional regeneration from the Fig 3.17(a) solution"
  - target: hirai_fig3_16
    doc: hirai
    original: "第3.16図"
    kind: computed
    build: {config: [ch3.relay, ch3.fig3_16], mem_mb: 1000, runtime: 5}
    caption_ja: "リレーの切りかえにむだ時間のある場合の基本調波振動の発生領域"
    caption_en: "Region where the fundamental-harmonic oscillation occurs with dead time in relay switching"
    source: "seed lines 1336–1337"
    note: "parameters not printed (assumed KM = 50, T1 = 0.1, L = 0.05); the high-ω (stagnation) branch drawn as published (solid: (3.37), (3.38) bound A by the dwell value θ0) and corrected (dashed: by the output θs at the switching instant t = T − L; correction ch3_c_stagnation_bound_theta_s)"
  - target: hirai_fig3_17
    doc: hirai
    original: "第3.17図"
    kind: computed
    build: {config: [ch3.relay, ch3.fig3_17], mem_mb: 1000, runtime: 5}
    caption_ja: "強制入力に対する出力速度波形 (KM=50, Ti=0.1, L=0.05, A=10, ω=20)"
    reading_ja: "強制入力に対する出力速度波形 (KM=50, T1=0.1, L=0.05, A=10, ω=20)"
    caption_en: "Output-velocity waveform for a forced input (KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20)"
    source: "seed lines 1350–1351 (OCR T_i for T_1); sub-figures line 1346 「F/M = 0.1 および 0.4 の場合について計算した結果を第3.17図 (a), (b) に示す。」"
    note: "one target for sub-figures (a) F/M = 0.1 and (b) F/M = 0.4, one panel each"
  - target: hirai_fig3_18
    doc: hirai
    original: "第3.18図"
    kind: schematic
    caption_ja: "リレーの切りかえにむだ時間のある場合の制御系諸量の時間的变化（停滯のある場合）"
    reading_ja: "リレーの切りかえにむだ時間のある場合の制御系諸量の時間的変化（停滞のある場合）"
    caption_en: "Time variation of the control-system variables with dead time in relay switching (with stagnation)"
    source: "seed line 1361, its label on line 1359 「第3-18図」 (OCR 第3-18図, 变化, 停滯)"
    note: "qualitative time chart; optional regeneration from the Fig 3.19 solution"
  - target: hirai_fig3_19
    doc: hirai
    original: "第3.19図"
    kind: computed
    build: {config: [ch3.relay, ch3.fig3_19], mem_mb: 1000, runtime: 5}
    caption_ja: "出力速度波形(停滞のあるとき) (KM=50, T1=0.1, L=0.05, A=10, ω=20)"
    caption_en: "Output-velocity waveform with stagnation (KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20)"
    source: "seed lines 1418–1420; F/M = 0.6 line 1414 「の場合の出力速度波形を F/M=0.6 の場合について計算した結果を第3.19図に示した。」"
  - target: hirai_fig3_20
    doc: hirai
    original: "第3.20図"
    kind: computed
    build: {config: [ch3.relay, ch3.L_family, ch3.fig3_20], mem_mb: 1000, runtime: 5}
    caption_ja: "出力に停滞現象を生ずる限界 (T1 = 0.1)"
    caption_en: "Limit for the occurrence of output stagnation (T1 = 0.1)"
    source: "seed line 1437; described in the text, line 1433 「この関係を満足する F/M と ω の関係を示せば第3.20図のようになり」"
    note: "ω vs F/M, family L (L values not printed: assumed)"
  - target: hirai_fig3_21
    doc: hirai
    original: "第3.21図"
    kind: computed
    build: {config: [ch3.relay, ch3.fig3_21], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動の発生領域"
    caption_en: "Region where self-oscillation occurs"
    source: "seed line 1481; the text line 1484 「自励振動の発生領域は増加してゆくが」"
    note: "F/M limit α*(L) vs L; the text conjectures that the region first grows with L and then shrinks (line 1484 「自励振動の発生領域は増加してゆくが」), but the equations give α*(L) decreasing monotonically for every L > 0"
  - target: hirai_fig3_22
    doc: hirai
    original: "第3.22図"
    kind: computed
    build: {config: [ch3.relay, ch3.L_family, ch3.fig3_22_23], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動角周波数"
    caption_en: "Self-oscillation angular frequency"
    source: "seed line 1492"
    note: "ω vs F/M, family L (assumed); the dashed limit curve read as the locus (α*(L), ω_s(L)) of the end points over L (the text does not say which curve it is)"
  - target: hirai_fig3_23
    doc: hirai
    original: "第3.23図"
    kind: computed
    build: {config: [ch3.relay, ch3.L_family, ch3.fig3_22_23], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動の出力速度と誤差信号の位相差"
    caption_en: "Phase difference between output velocity and error signal in self-oscillation"
    source: "seed line 1497"
    note: "φ2 vs F/M, family L (assumed); unit of φ2 not printed"
  - target: hirai_fig3_24
    doc: hirai
    original: "第3.24図"
    kind: computed
    build: {config: [ch3.relay, ch3.fig3_24], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動波形 (KM = 50, Tf = 0.1, L = 0.05, F/M = 0.1)"
    reading_ja: "自励振動波形 (KM = 50, T1 = 0.1, L = 0.05, F/M = 0.1)"
    caption_en: "Self-oscillation waveform (KM = 50, T1 = 0.1, L = 0.05, F/M = 0.1)"
    source: "seed line 1507 (OCR T_f for T_1)"
  - target: hirai_fig3_25
    doc: hirai
    original: "第3.25図"
    kind: schematic
    caption_ja: "(3.52)式に対応するサンプル値制御系"
    caption_en: "Sampled-data control system corresponding to Eq. (3.52)"
    source: "seed line 1570"
  # ------------------------------------------------------------------ hirai chapter 4
  - target: hirai_fig4_1
    doc: hirai
    original: "第4.1図"
    kind: schematic
    caption_ja: "リレー要素とバックラッシュ要素のあるサーボ機構の構成図"
    caption_en: "Block diagram of the servomechanism with a relay element and a backlash element"
    source: "seed line 1697"
  - target: hirai_fig4_2
    doc: hirai
    original: "第4.2図"
    kind: schematic
    caption_ja: "リレー特性"
    caption_en: "Relay characteristics ((a) ideal relay, (b) relay with hysteresis)"
    source: "seed line 1701 (OCR オ4.2図); sub-figures cited line 1817 「第4.2図(b)で示されるようなヒステリシスをもつ場合」 and line 1870 「第4.2図 a), b) に示すリレー特性であるが」"
    note: "one entry for sub-figures (a), (b)"
  - target: hirai_fig4_3
    doc: hirai
    original: "第4.3図"
    kind: schematic
    caption_ja: "バックラッシュ特性"
    caption_en: "Backlash characteristic"
    source: "seed line 1703 (OCR オ4.3図)"
  - target: hirai_fig4_4
    doc: hirai
    original: "第4.4図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_4], mem_mb: 1000, runtime: 5}
    caption_ja: "Z(t) と Z1(t) の計算値 (KM=50, T1=0.1, ω=5)"
    caption_en: "Computed Z(t) and Z1(t) (KM = 50, T1 = 0.1, ω = 5)"
    source: "seed line 1734; described in the text, line 1730 「の場合について(4.3)および(4.4)式から計算すると第4.4図に示すようになる。」"
  - target: hirai_fig4_5
    doc: hirai
    original: "第4.5図"
    kind: schematic
    caption_ja: "強制振動の存在範囲を求める図式解"
    caption_en: "Graphical solution giving the existence range of the forced oscillation"
    source: "seed lines 1788–1789; described in the text, line 1764 「(4.8) 式を図式的にとくために第 4.5 図のような作図を行なう。」"
    note: "graphical-construction sketch (J(ω) locus and circles), not regenerated"
  - target: hirai_fig4_6
    doc: hirai
    original: "第4.6図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_6], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域 - (1)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (1)"
    source: "seed line 1799; the text around it from line 1795 「であるから(4.4)式を考慮して J(ω) を複素平面上に描き」 to line 1801 「の領域が(4.8)式を満足する。」"
    note: "ideal relay, no dead time, family b (assumed); KM = 50, T1 = 0.1 assumed"
  - target: hirai_fig4_7
    doc: hirai
    original: "第4.7図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_7], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域-(2)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (2)"
    source: "seed line 1834; the text line 1830 「(4.11)式は前と全く同様にして図式的にとくことができる。」"
    note: "relay hysteresis h = 2, no dead time, family b (assumed)"
  - target: hirai_fig4_8
    doc: hirai
    original: "第4.8図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_8], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動角周波数"
    caption_en: "Self-oscillation angular frequency"
    source: "seed line 1862 (OCR オ4.8図); described in the text, line 1855 「リレーのヒステリシスの幅をパラメータにして示せばオ4.8図の曲線を得る。」"
    note: "ω0 vs b, family h (assumed); source point b = 1, h = 0: ω0 = 15.8, read on Fig 4.20 and said to agree with this figure (line 2066 「これは第4.8図で与えられる自励振動角周波数 ω_0」)"
  - target: hirai_fig4_9
    doc: hirai
    original: "第4.9図 (欠番)"
    kind: schematic
    caption_ja: ""
    caption_en: "(missing: no caption and no reference in the source)"
    source: "not in the seed: the numbering jumps from line 1862 「オ4.8図 自励振動角周波数」 to line 1874 「第4.10図 リレーの切りかえにむだ時間」"
    note: "placeholder for the number the seed skips, so that the gap has a ledger row; content and real kind unknown, nothing to reproduce"
  - target: hirai_fig4_10
    doc: hirai
    original: "第4.10図"
    kind: schematic
    caption_ja: "リレーの切りかえにむだ時間のあるときのリレーの入出力波形"
    caption_en: "Relay input and output waveforms with dead time in relay switching"
    source: "seed lines 1874–1875"
    note: "time-chart sketch; optional regeneration"
  - target: hirai_fig4_11
    doc: hirai
    original: "第4.11図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_11], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域(1) (リレーの切りかえにむだ時間のある場合)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (1) (dead time in relay switching)"
    source: "seed lines 1925–1926; L = 0.2 s line 1928 「むだ時間 L=0.2 秒の場合を才4.11図に」"
    note: "L = 0.2 s, KM = 50, T1 = 0.1; family b (assumed)"
  - target: hirai_fig4_12
    doc: hirai
    original: "第4.12図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_12], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域(2) (リレーの切りかえにむだ時間のある場合)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (2) (dead time in relay switching)"
    source: "seed line 1932; L = 0.1 s line 1928 「L=0.1 秒を才4.12図に示した。」"
    note: "L = 0.1 s, KM = 50, T1 = 0.1; family b (assumed)"
  - target: hirai_fig4_13
    doc: hirai
    original: "第4.13図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_13], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動発生領域とむだ時間の関係"
    caption_en: "Relation between the fundamental-harmonic region and the dead time"
    source: "seed line 1947; the text line 1949 「第4.13図からわかるようにむだ時間がふえれば基本調波振動の発生領域が減少」"
    note: "fixed b, family L (values not printed: assumed)"
  - target: hirai_fig4_14
    doc: hirai
    original: "第4.14図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_14], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域(1) (リレーにヒステリシスとむだ時間のある場合)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (1) (relay with hysteresis and dead time)"
    source: "seed line 1968, continued line 1970 「(リレーにヒステリシスとむだ時間のある場合)」; L = 0.1 line 1963 「L=0.1 , L=0.2 の場合について第4.14図および第4.15図に示すようにな」"
    note: "L = 0.1; h not printed (assumed 2)"
  - target: hirai_fig4_15
    doc: hirai
    original: "第4.15図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_15], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域 (2)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (2) (relay with hysteresis and dead time)"
    source: "seed line 1974; L = 0.2 line 1963 「L=0.1 , L=0.2 の場合について第4.14図および第4.15図に示すようにな」"
    note: "L = 0.2, h assumed 2; the seed caption lacks the subtitle of Fig 4.14 (added in the translation from context)"
  - target: hirai_fig4_16
    doc: hirai
    original: "第4.16図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_16], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域とむだ時間の関係 (リレーにヒステリシスとむだ時間がある場合)"
    caption_en: "Relation between the fundamental-harmonic region and the dead time (relay with hysteresis and dead time)"
    source: "seed lines 1978–1979; the text line 1981 「基本調波振動発生領域に対するむだ時間の影響をみれば第4.16図を得る。」"
    note: "fixed b and h, family L (assumed)"
  - target: hirai_fig4_17
    doc: hirai
    original: "第4.17図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_17], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動角周波数 (むだ時間：一定)"
    caption_en: "Self-oscillation angular frequency (dead time constant)"
    source: "seed lines 2003–2004"
    note: "ω0 vs b, L fixed, family h (assumed); source point b = 1, h = 0, L = 0.1: ω = 9.6, read on Fig 4.21 (line 2113 「同図より ω=9.6 の振幅軌跡と」)"
  - target: hirai_fig4_18
    doc: hirai
    original: "第4.18図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_18], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動角周波数(リレーのヒステリシスの幅：一定)"
    caption_en: "Self-oscillation angular frequency (relay hysteresis width constant)"
    source: "seed line 2015 (the OCR puts the caption after the heading and the first sentence of §4, line 2013 「本節では第2節および第3節で論じた振動の安定性を論ずる。」)"
    note: "ω0 vs b, h fixed, family L (assumed)"
  - target: hirai_fig4_19
    doc: hirai
    original: "第4.19図"
    kind: schematic
    caption_ja: "describing fn. でおきかえた構成図"
    caption_en: "Block diagram with the nonlinear elements replaced by describing functions"
    source: "seed line 2025"
  - target: hirai_fig4_20
    doc: hirai
    original: "第4.20図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_20], mem_mb: 1000, runtime: 5}
    caption_ja: "(4.22')式の複素平面表示"
    caption_en: "Complex-plane representation of Eq. (4.22')"
    source: "seed line 2064; the text from line 2060 「たとえば b=1, KM=50, T_f=0.1 として(4.22')式を複素平面上に描けば第4.20図を得る。」 to line 2066 「ω = 15.8, a = 2.15 となり」"
    note: "b = 1, KM = 50, T1 = 0.1; source intersection P: ω = 15.8, a = 2.15 (DF gives 16.25, 2.05). Right panel (beyond the figure): the stability claims for other b (line 2070 「バックラッシュの幅 b をかえても同様な軌跡を得」) and with hysteresis h (line 2123 「ヒステリシスのある場合も同様な考察をすればこの自励振動も安定である」), over an assumed family, by Loeb's rule and simulation"
  - target: hirai_fig4_21
    doc: hirai
    original: "第4.21図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_21], mem_mb: 1000, runtime: 5}
    caption_ja: "(4.26')式の複素平面表示"
    caption_en: "Complex-plane representation of Eq. (4.26')"
    source: "seed line 2121; the text line 2113 「1例として b=1 、 KM=50 、 T_1=0.1 、 L=0.1 とし」 and line 2113 「同図より ω=9.6 の振幅軌跡と」"
    note: "b = 1, KM = 50, T1 = 0.1, L = 0.1; source ω = 9.6 (DF gives 9.96). Right panel (beyond the figure): the stability claims for other b (line 2115 「バックラッシュの幅 b をかえても同様な軌跡を得」) and with hysteresis h (line 2123 「ヒステリシスのある場合も同様な考察をすればこの自励振動も安定である」), over an assumed family, by Loeb's rule and simulation"
  # ------------------------------------------------------------------ hirai chapter 5
  - target: hirai_fig5_1
    doc: hirai
    original: "第5.1図"
    kind: schematic
    caption_ja: "サーボ機構の構成図"
    caption_en: "Configuration of the servomechanism"
    source: "seed line 2161"
  - target: hirai_fig5_2
    doc: hirai
    original: "第5.2図"
    kind: schematic
    caption_ja: "クーロン摩擦特性"
    caption_en: "Coulomb friction characteristic"
    source: "seed line 2165"
  - target: hirai_fig5_3
    doc: hirai
    original: "第5.3図"
    kind: schematic
    caption_ja: "モータと負荷の間に存在するバックラッシュ"
    caption_en: "Backlash between the motor and the load"
    source: "seed line 2184"
  - target: hirai_fig5_4
    doc: hirai
    original: "第5.4図"
    kind: computed
    build: {config: [ch4_5.inertial, ch4_5.fig5_4], mem_mb: 1000, runtime: 5}
    caption_ja: "位相面軌道 (1) (θB : 0.5)"
    caption_en: "Phase-plane trajectories (1) (θB = 0.5)"
    source: "seed line 2340; the text from line 2334 「そこでクーロン摩擦とバックラッシュが共存する場合には」 to line 2336 「点 Q_L における負荷の回転角の絶対値が」"
    note: "only θB printed; ζ, m, n, F/K, F_M/K and the initial state assumed, a set chosen because it gives the described behaviour (θB = 0.5 comes to rest here, θB = 2.5 gives a limit cycle in Fig 5.5), so those two checks are calibrations"
  - target: hirai_fig5_5
    doc: hirai
    original: "第5.5図"
    kind: computed
    build: {config: [ch4_5.inertial, ch4_5.fig5_5], mem_mb: 1000, runtime: 5}
    caption_ja: "位相面軌道 (2) (θB: 2.5)"
    caption_en: "Phase-plane trajectories (2) (θB = 2.5)"
    source: "seed line 2344; the text line 2348 「その周囲に安定なリミットサイクルを描く場合がある。この場合の 1 例を第 5.5 図に示した。」"
    note: "same assumed constants as Fig 5.4; claim: stable limit cycle"
  - target: hirai_fig5_6
    doc: hirai
    original: "第5.6図"
    kind: schematic
    caption_ja: "クーロン摩擦とバックラッシュのあるサーボ機構の構成図"
    caption_en: "Block diagram of the servomechanism with Coulomb friction and backlash"
    source: "seed line 2363"
  - target: hirai_fig5_7
    doc: hirai
    original: "第5.7図"
    kind: computed
    build: {config: [ch4_5.fig5_7], mem_mb: 1000, runtime: 5}
    caption_ja: "(5.31) 式の複素平面表示 (F/KA=0.2, KK, Ti=7)"
    reading_ja: "(5.31)式の複素平面表示 (F/KA=0.2, KK1T1=7)"
    caption_en: "Complex-plane representation of Eq. (5.31) (F/KA = 0.2, KK1T1 = 7)"
    source: "seed lines 2458–2459 (OCR KK, T_i for KK1T1); the intersections line 2435 「このとき両軌跡は交点 P_1 、 P_2 をもち」 and line 2439 「より計算すると P_1 点では 0.427、 P_2 点では 0.1285 を得る。」"
    note: "intersections P1, P2 printed; at KK1T1 = 7 the two loci are nearly tangent near P1 (the least gain on the F/KA = 0.2 curve is 6.71), so a small reading error moves P1 far; both points are also evaluated at their printed ωT1 (1.23, 0.55), where P1 lies at KK1T1 = 7.47"
  - target: hirai_fig5_8
    doc: hirai
    original: "第5.8図"
    kind: computed
    build: {config: [ch4_5.fig5_8], mem_mb: 1000, runtime: 5}
    caption_ja: "クーロン摩擦とバックラッシュ要素をもつサーボ機構の自励振動の限界"
    caption_en: "Self-oscillation limits of the servomechanism with Coulomb friction and a backlash element"
    source: "seed line 2463; the text line 2441 「F/KF をパラメータにして示せば第5.8図の実線のよ」, line 2467 「以上の考察を第 5.8 図について検討すれば」 and line 2516 「第 5.8 図をみるとわかるように」"
    note: "the marks are read as: solid lines of constant F/KA (A/b against KK1T1, parametric in ωT1), black dots the stable/unstable transition on each (the tangency of the loci, least KK1T1), the other marks and the dashed line joining them the friction stop limit (5.37); F/KA family assumed; source: F = 0 no self-oscillation iff KK1T1 ≤ 3.5"
  - target: hirai_fig5_9
    doc: hirai
    original: "第5.9図"
    kind: computed
    build: {config: [ch4_5.fig5_7], mem_mb: 1000, runtime: 5}
    caption_ja: "複素平面による安定判別"
    caption_en: "Stability determination on the complex plane"
    source: "seed line 2471; the text line 2449 「いま考察の便のため第5.7図をかきなおして第5.9図とする。」"
    note: "redraw of the Fig 5.7 loci with stability annotations (P1', P1''); reuses Fig 5.7 data"
  - target: hirai_fig5_10
    doc: hirai
    original: "第5.10図"
    kind: computed
    build: {config: [ch4_5.fig5_10], mem_mb: 1000, runtime: 10}
    caption_ja: "モータの停止限界"
    caption_en: "Motor stop limit"
    source: "seed line 2512"
    note: "closed form (5.37), F/KA vs ωT1"
  # ------------------------------------------------------------------ hirai appendices
  - target: hirai_fig_appendix1
    doc: hirai
    original: "付1図"
    kind: schematic
    caption_ja: ""
    caption_en: "Appendix Fig. 1: linear element G(s) driven by the square wave y(τ)"
    source: "seed line 2542 「付 1 図」 (label only)"
    note: "no caption text in the seed; description from the appendix text"
  - target: hirai_fig_appendix2
    doc: hirai
    original: "付2図"
    kind: schematic
    caption_ja: ""
    caption_en: "Appendix Fig. 2: square wave of unit amplitude"
    source: "seed line 2552 「付 2 図」 (label only); cited line 2546 「いま y(τ) として付 2 図に示すような」"
    note: "no caption text in the seed"
  - target: hirai_fig_appendix3
    doc: hirai
    original: "付3図"
    kind: schematic
    caption_ja: ""
    caption_en: "Appendix Fig. 3: relay indicator function as a train of steps"
    source: "seed line 2671 「付第2図」 (the label as printed); cited in the text of appendix 2, line 2646 「とすれば付3図に示すように」"
    note: "seed label 付第2図 is an OCR/typesetting slip (it would duplicate 付2図); numbered 付3図 as the text of appendix 2 cites it"
  - target: hirai_fig_appendix4
    doc: hirai
    original: "付4図"
    kind: schematic
    caption_ja: ""
    caption_en: "Appendix Fig. 4: impulse represented by rectangles when x′ is discontinuous ((a), (b))"
    source: "seed line 2735 「付4図(a)」 and line 2739 「付4図(b)」 (labels only); cited line 2707 「付4図(b)に示すようにこのときのインパルスの強さを」"
    note: "one entry for sub-figures (a), (b); no caption text in the seed"
  - target: hirai_table_appendix
    doc: hirai
    original: "付第1表"
    kind: table
    build: {config: [ch1_2.appendix], mem_mb: 1000, runtime: 5}
    caption_ja: ""
    caption_en: "Appendix Table 1: steady-state responses z(τ), 0 ≤ τ ≤ T, of six transfer functions G(s) to a unit square wave"
    source: "seed line 2634 「付第1表」 (label only); the rows lines 2636–2642 「G(s)」; cited line 2632 「以上の結果をまとめると、付第1表のようになる。」"
    note: "analytic table, reproduce with a numeric verification column; the only table of the dissertation"
  # ------------------------------------------------------------------ hirai verdicts printed without a figure
  - target: hirai_text_ch2_stability
    doc: hirai
    original: "第2章 §4 (2.55), (2.56)式 (図なし)"
    kind: text
    build: {config: [ch1_2.relay, ch1_2.stability], mem_mb: 1000, runtime: 5}
    caption_ja: "4. 周期振動の安定問題"
    caption_en: "Stability of the synchronous oscillations (verdict 「stable」 from Eq. (2.56))"
    source: "seed lines 733–927 (chapter 2 §4, from its heading to the verdict); the verdict line 927 「a_0, a_1, a_2, a_3 を (2.51)」"
    note: "claim only; the printed (2.53) gives the verdict 「stable」 only through its factor-2 slip against (2.28) (correction c20_c21_stability_constants); the exact linearisation and the numerical Floquet multipliers are reported beside it; target name chosen here"
  - target: hirai_text_ch3_s0
    doc: hirai
    original: "第3章 §2.2 (3.10), (3.11)式 (図なし)"
    kind: text
    build: {config: [ch3.zeta, ch3.omega], mem_mb: 1000, runtime: 10}
    caption_ja: "自励振動の安定問題"
    caption_en: "Stability of the self-oscillation with dead time in the electrical part (verdict 「unstable」)"
    source: "seed lines 1108–1135 (§2.2 from its opening sentence; the heading line 1106 「2.2. 安定問題」); the verdict line 1130 「(3.11) 式の右辺は負となり、自励振動は不安定」"
    note: "claim only: the sign of the limit-cycle stability criterion (3.10), (3.11) along the describing-function curves of Fig 3.4 (negative everywhere: the self-oscillation is unstable); target name chosen here"
  - target: hirai_text_ch3_s1
    doc: hirai
    original: "第3章 §3.3 (3.45)–(3.67)式 (図なし)"
    kind: text
    build: {config: [ch3.relay, ch3.fig3_17, ch3.fig3_24], mem_mb: 1000, runtime: 10}
    caption_ja: "周期振動の安定問題"
    caption_en: "Stability of the periodic oscillations with relay switching dead time (verdict 「stable」)"
    source: "seed lines 1509–1663 (chapter 3 §3.3, from its heading to the verdict); the verdict line 1663 「そこで先に求めた自励振動または強制振動の1つを例にとつて」"
    note: "claim only: the largest |z| of the sampled-data characteristic equation for the periodic oscillations of Figs 3.17(a), 3.17(b) and 3.24 (the author's 3×3 as printed, a corrected 2×2 and the simulated orbit's Floquet multipliers); target name chosen here"
  # ------------------------------------------------------------------ rootshift (002)
  - target: rootshift_fig1
    doc: rootshift
    original: "図1"
    kind: computed
    build: {config: [example1], mem_mb: 1000, runtime: 5}
    caption_ja: ""
    caption_en: "Example 1, cases (a)–(c): |α_i|, |δ_i|, |δK|, |K| and errors |g_i| against the iteration count j"
    source: "seed line 408 「図 1」 (label only); the cases line 351 「計算した結果は図 1(a) に示すごとくである。」, line 365 「図 1(b)に見られるごとく」, line 375 「この結果は図 1(c)に示すとく」"
    note: "lost figure, only the label 図 1 survives; sub-figures (a) converges, (b), (c) do not; log scale vs j"
  - target: rootshift_fig2
    doc: rootshift
    original: "図2"
    kind: computed
    build: {config: [example1], mem_mb: 1000, runtime: 5}
    caption_ja: ""
    caption_en: "Example 1, cases (d)–(f) with the sign of δ3 chosen per step: iteration histories against j"
    source: "seed line 413 「図 2」 (label only); the cases from line 377 「(d) α_i の収束性を良くするために」, line 389 「図 2(a)に示す」, line 391 「図 2(b)に示す」, line 395 「その結果を図 2(c)に示す。」"
    note: "lost figure, only the label 図 2 survives; all three cases converge"
  - target: rootshift_fig3
    doc: rootshift
    original: "図3"
    kind: computed
    build: {config: [example2], mem_mb: 1000, runtime: 5}
    caption_ja: ""
    caption_en: "Example 2 (complex roots, two parameters): |g| (real and imaginary parts) against the iteration count j"
    source: "seed line 468 「図 3」 (label only); the example from line 403 「3.2 例 2」, the figure described line 459 「計算回数とともに jg の減少する状態を計算し図3に示した。」"
    note: "lost figure; printed setup is odd (two non-conjugate complex roots), implement literally and state the interpretation"
  - target: rootshift_basin
    doc: rootshift
    original: "— (beyond the paper)"
    kind: extra
    build: {config: [example1, basin], mem_mb: 2000, runtime: 10}
    caption_ja: ""
    caption_en: "Convergence basin of the iterative method (case (a) schedule) against least squares on the full root-placement system, over initial guesses (α1_0, α2_0)"
    source: "not in the seed: a study beyond the paper (how far from the roots the method's starting values may lie)"
    note: "not a figure of the document; cases (b) and (c) show the method's basin is small"
  # ------------------------------------------------------------------ sensitivity (003)
  - target: sensitivity_fig1
    doc: sensitivity
    original: "図1"
    kind: schematic
    caption_ja: "直列補償のブロックダイアグラム"
    caption_en: "Block diagram of series compensation"
    source: "seed line 28; described in the text, line 34 「図1は、サーボ制御系のブロックダイアグラムである。」"
  - target: sensitivity_fig2
    doc: sensitivity
    original: "図2"
    kind: schematic
    caption_ja: "直列補償のブロックダイアグラム"
    caption_en: "Block diagram of series compensation (rearranged, open loop G(s)H(s))"
    source: "seed line 199; described in the text, line 225 「さて図1のブロックダイアグラムは図2に書き換えられるから」"
    note: "same printed caption as 図1; rewritten form of 図1"
  - target: sensitivity_fig3
    doc: sensitivity
    original: "図3"
    kind: schematic
    caption_ja: "(図2) のブロックダイアグラム"
    caption_en: "Block diagram of (Fig. 2) (analog-computer setup with potentiometers ①–⑤)"
    source: "seed line 280; described in the text, line 275 「図2のブロックダイアグラムを考えてみると下図、図3のようになる。」 and line 282 「ここで Potentiometer の①, ②, ③, ④, ⑤はそれぞれ」"
  - target: sensitivity_fig4
    doc: sensitivity
    original: "図4"
    kind: computed
    build: {config: [xi0, examples, fd_rel_step, frequency, fig4, transient], mem_mb: 1000, runtime: 5}
    caption_ja: "Sensitivity-P' Curve"
    caption_en: "Sensitivity versus P′ curve"
    source: "seed line 291; described in the text, line 284 「P' が色々変わった場合について dsj/dp を調べてみると図4のような曲線になり」 and line 286 「FACOM-270-20 を使用して計算した。」; the claim line 317 「又 Sensitivity-Curve (図4) と K_V N との関係は」"
    note: "|ds_j/dP| vs P′ for KVN = 1.2 and nearby values (family assumed); caption printed in English"
  - target: sensitivity_transient
    doc: sensitivity
    original: "図 (無番号)"
    kind: computed
    build: {config: [xi0, examples, fd_rel_step, frequency, fig4, transient], mem_mb: 1000, runtime: 5}
    caption_ja: "アナコンによる過渡応答の比較"
    caption_en: "Comparison of transient responses on the analog computer"
    source: "seed line 309 (unnumbered); the text line 304 「P の値を, 微小変化させたとき, 応答への影響は, 次の様になる。」 and line 315 「立ち上りが悪くなるけれども、応答時間は変化前とさほど変わらない。」"
    note: "unnumbered in the seed; the original is analog-computer output; recomputed: unit-step responses of both examples with the nominal and perturbed P (perturbations assumed), the compensator designed for the nominal P"
  - target: sensitivity_table_examples
    doc: sensitivity
    original: "§4 例題 (本文中の数値)"
    kind: table
    build: {config: [xi0, examples, fd_rel_step, frequency, fig4, transient], mem_mb: 1000, runtime: 5}
    caption_ja: "例題"
    caption_en: "Worked examples: G = 100/(s(s+10)) and 100/(s(s+20)) design values and |ds_j/dP|"
    source: "seed line 293 (the heading of §4); the first example from line 295 「G(S) = \\frac{100}{S(S+10)} とし」 to line 298 「|dsj/dp| = 0.722」, the second from line 300 「又, G(S) = \\frac{100}{S(S+20)} となる場合も同様に」 to line 302 「|dsj/dp| = 0.603」"
    note: "printed in the text, treated as one table target; K1′ = 0.016 vs consistent 0.16 inconsistency to report"
  # ------------------------------------------------------------------ railway (004)
  - target: railway_fig1
    doc: railway
    original: "Fig. 1"
    kind: schematic
    caption_ja: ""
    caption_en: "Block diagram of the experimental equipment"
    source: "seed line 32 「Fig. 1 Block diagram of the experimental equipment」; described in the text, line 27 「本報で用いる模型実験装置の構成を図1に示す.」"
    note: "caption printed in English only"
  - target: railway_fig2
    doc: railway
    original: "Fig. 2"
    kind: schematic
    caption_ja: ""
    caption_en: "Analytical model of the half-vehicle model"
    source: "seed line 69 「Fig. 2 Analytical model of the half-vehicle model」; described in the text, line 42 「図2は,実験に 用いた半車両模型の解析モデルであり」"
    note: "caption printed in English only"
  - target: railway_fig3
    doc: railway
    original: "Fig. 3"
    kind: schematic
    caption_ja: ""
    caption_en: "Block diagram of the H∞ control system"
    source: "not in the seed: the OCR lost the caption; described in the text, line 129 「図3に本検討で用いた H_∞ 制御系のブロ ック線図を示す.」"
    note: "caption lost in the OCR, wording taken from the text; block diagram, nothing to compute"
  - target: railway_fig4
    doc: railway
    original: "Fig. 4"
    kind: computed
    build: {config: [vehicle, weights, backoff, methods, fig4], mem_mb: 1000, runtime: 5}
    caption_ja: ""
    caption_en: "Shape of weighting function"
    source: "seed line 174 「Fig. 4 Shape of weighting function」; described in the text, line 182 「これらの重み関数の周波数特性を図4に示す.」"
    note: "weights for γ = 50 with the body-lateral acceleration response; weight formulas lost, assumed parameters"
  - target: railway_fig5
    doc: railway
    original: "Fig. 5"
    kind: computed
    build: {config: [vehicle, weights, backoff, methods, gamma_sweep], steps: {sweep: railway_gamma_sweep}, mem_mb: 1000, runtime: 10}
    caption_ja: ""
    caption_en: "Effect of measured states on α_Km"
    source: "seed line 194 「Fig. 5 Effect of measured states on α_{Km}」; described in the text, line 188 「4・1・1 安定性 図5は、表1に示すコントロー ラのうち」, line 196 「○、 △および●、 ▲印はそれぞれ、サ ンプリング周期1ms, 5msによる実験での安定な制 御が可能な限界の値を示す。」 and line 200 「より大きな重み関数を与えても安定な コントローラの設計が可能となる。」"
    note: "computed α_Km vs γ for types 2 and 4, with experimental stability-limit marks; type-2 threshold ≈95 is a calibration point; type 4 as printed (no y3 noise) by the LMI, the regularised Riccati design drawn as a variant"
  - target: railway_fig6
    doc: railway
    original: "Fig. 6"
    kind: experimental
    build: {config: [vehicle, weights, backoff, methods, design_gamma, frequency_hz, fig6, sampling], steps: {designs: railway_designs}, mem_mb: 1000, runtime: 10}
    caption_ja: ""
    caption_en: "Effect of weighting function ((a) types 1 and 2, (b) types 3 and 4)"
    source: "seed line 206 「(b) Type 3 and 4 Fig. 6 Effect of weighting function」 (the label of panel (b) and the caption on one line; the label of panel (a) is lost); described in the text, line 202 「図6(a)は車体に関する状態量のみを 観測した場合、図6(b)は車体と台車の両方に関する 状態量を観測した場合である。」 and line 215 「はサンプリング周期は5msとし」"
    note: "measured |x2/x_R| on the scale-model rig, no data printed; drawn instead: the simulated counterpart (types 1–4 at their Table 2 γ against the uncontrolled vehicle), labelled as such"
  - target: railway_fig7
    doc: railway
    original: "Fig. 7"
    kind: experimental
    build: {config: [vehicle, weights, backoff, methods, design_gamma, frequency_hz, fig6, sampling], steps: {sweep: railway_gamma_sweep, designs: railway_designs}, mem_mb: 1000, runtime: 10}
    caption_ja: ""
    caption_en: "Effect of the sampling period on the control performance (type 4)"
    source: "not in the seed: the OCR lost the caption; described in the text, line 218 「次に,図7はタイプ4のコントローラを用いて,サ ンプリング周期が制振効果へ及ぼす影響について見た」 and line 231 「サンプリング周期を5msから1msに短縮 することにより」"
    note: "caption lost in the OCR, wording from the text; measured, no data printed; drawn instead: the simulated counterpart with the discretised type-4 controller (γ = 40 at 5 ms, 10 at 1 ms), labelled as such"
  - target: railway_fig8
    doc: railway
    original: "Fig. 8"
    kind: experimental
    build: {config: [vehicle, weights, backoff, methods, frequency_hz, mass, sampling], steps: {designs: railway_designs}, mem_mb: 1000, runtime: 10}
    caption_ja: ""
    caption_en: "Effect of sprung mass variation"
    source: "seed line 240 「Fig. 8 Effect of splung mass variation」 (sic); described in the text, line 235 「4・2 車体質量の変動に対するロバスト制振性能 図8は、」"
    note: "printed 「splung」 (sic); measured |x2/x_R|, |φ/x_R| under body-mass variation, no data printed; drawn instead: the simulated counterpart"
  - target: railway_fig9
    doc: railway
    original: "Fig. 9"
    kind: computed
    build: {config: [vehicle, weights, backoff, methods, mass, fig9], steps: {designs: railway_designs}, mem_mb: 1000, runtime: 10}
    caption_ja: ""
    caption_en: "Relation between mass ratio and α_cm"
    source: "seed line 249 「Fig. 9 Relation between mass ratio and α_{cm}」; described in the text, line 244 「図9は、図8の実験に用いたそれぞれのコントロー ラについて」 and line 251 「図中の〇印は図 8(a)の実験条件、 ●印は同図(b)のそれに相当する.」"
    note: "computed closed-loop α_cm vs mass ratio; ○/● mark the experimental conditions of Fig 8; as-printed type 4 = LMI (unstable over part of the range), regularised Riccati variant beside it"
  - target: railway_fig10
    doc: railway
    original: "Fig. 10"
    kind: computed
    build: {config: [vehicle, weights, backoff, methods, mass, fig9, lqg], steps: {designs: railway_designs}, mem_mb: 1000, runtime: 10}
    caption_ja: ""
    caption_en: "Relation between mass ratio and α_max"
    source: "seed line 266 「Fig. 10 Relation between mass ratio and α_{max}」; described in the appendix, line 282 「文献(4)で述べた LQG コントローラの質量比に対 する α_{max}」"
    note: "appendix figure, LQG controller of ref (4) (not available): own documented LQG tuning"
  - target: railway_table1
    doc: railway
    original: "Table 1"
    kind: table
    build: {config: [vehicle, weights, backoff, methods, frequency_hz], mem_mb: 1000, runtime: 5}
    caption_ja: ""
    caption_en: "Types of controller"
    source: "seed line 161 「Table 1 Types of controller」; the rows lines 164–167 「Neasured acc.」; cited in the text, line 157 「4種類のコントローラを表1に示す。」"
    note: "measured accelerations and weights of types 1–4 (OCR of the cells is garbled)"
  - target: railway_table2
    doc: railway
    original: "Table 2"
    kind: table
    build: {config: [vehicle, weights, backoff, methods, design_gamma], steps: {designs: railway_designs}, mem_mb: 1000, runtime: 10}
    caption_ja: ""
    caption_en: "Value of γ for designing controller"
    source: "seed line 222 「Table 2 Value of γ for designing controller」; the values line 225 「r 150 95 75 40」 (OCR r for γ)"
    note: "type 1: 150, type 2: 95, type 3: 75, type 4: 40; beside them the synthesis results at those γ (types 3/4 as printed by the LMI; unstable controllers flagged) and the ε → 0 study of the regularised Riccati variant"
  - target: railway_weight_study
    doc: railway
    original: "— (beyond the paper)"
    kind: extra
    build: {config: [vehicle, weights, backoff, methods, design_gamma, weight_study], mem_mb: 1000, runtime: 20}
    caption_ja: ""
    caption_en: "Weight sensitivity: type-2 instability threshold and type-4 stability limit against the roll-weight factor, the W_yB corner, the W_u shape, the fictitious noise and the back-off"
    source: "not in the seed: a study beyond the paper (which conclusions survive the weights the paper does not print)"
    note: "not a figure of the document; shows which conclusions survive the unprinted weights"
