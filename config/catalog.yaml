# Catalog of every figure and table of the five documents (source of the ledger rows).
# Built from the OCR seeds (/work/shared/seeds) cross-checked against the specs (/work/shared/spec).
# "seed line ~N" refers to the line of the caption (or of the text that describes the figure) in the seed.
# Where the seed and a spec disagree on numbering, the seed numbering is used and the note says so.
documents:
  hydraulic:
    seed: 000_bd3a6df4a22966c3.txt
    title_ja: "油圧式ソフトサーボ機構非線形モデルの数値解析"
    title_en: "Non-Linear Simulation Study of a Hydraulic Soft Servomechanism with Velocity-Feedback Loop"
    spec: [000_hydraulic.md]
    library: [hydraulic]   # the library code its targets run (rule inputs)
    builders: [hydraulic]   # the modules of servorepro.targets that register its builders
  hirai:
    seed: 001_3fcc3fa02757ccf6.txt
    title_ja: "非線形要素を持つサーボ機構の振動現象に関する研究"
    title_en: "A Study of Oscillation Phenomena in Servomechanisms with Nonlinear Elements"
    spec: [001_ch1_2.md, 001_ch3.md, 001_ch4_5.md]
    library: [nonlinear]   # the library code its targets run (rule inputs)
    builders: [hirai_ch1_2, hirai_ch3, hirai_ch4_5]   # the modules of servorepro.targets that register its builders
  rootshift:
    seed: 002_5351b88547f337a4.txt
    title_ja: "安定制御のための一計算法"
    title_en: "A Computational Method for Stabilizing Control"
    spec: [002_rootshift.md]
    library: [rootshift.py]   # the library code its targets run (rule inputs)
    builders: [rootshift]   # the modules of servorepro.targets that register its builders
  sensitivity:
    seed: 003_a6117e3e3841e478.txt
    title_ja: "サーボ機構の Sensitivity 設計法 (第1報)"
    title_en: "Sensitivity Design Method for Servomechanisms (Report 1)"
    spec: [003_sensitivity.md]
    library: [sensitivity.py]   # the library code its targets run (rule inputs)
    builders: [sensitivity]   # the modules of servorepro.targets that register its builders
  railway:
    seed: 004_e4219aca1ce8778e.txt
    title_ja: "鉄道車両のアクティブ制振における制振性能の改善 (H∞制御則を適用した模型実験装置による検討)"
    title_en: "Improvement of Control Performance for Active Vibration Control of Railway Vehicle (Adoption of H∞ Control Law to a Scaled Model on a Test Apparatus)"
    spec: [004_railway_hinf.md]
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
    source: "seed line ~49 (note line ~47); spec 000_hydraulic.md (Figs 1–6 schematics)"
    note: "block diagram; the velocity-feedback loop drawn as a two-dot chain line is explained in ch. 2"
  - target: hydraulic_fig2
    doc: hydraulic
    original: "図2"
    kind: schematic
    caption_ja: "サーボ機構の典型的な応答パターン"
    caption_en: "Typical response patterns of servomechanisms"
    source: "seed line ~64 (sub-panels (a, ii), (b, ii), (a, iii), (b, iii) cited at line ~57); spec 000_hydraulic.md"
    note: "qualitative sketch of hard vs soft responses; no computation"
  - target: hydraulic_fig3
    doc: hydraulic
    original: "図3"
    kind: schematic
    caption_ja: "サーボ機構のステップ入力に対する応答パターン"
    caption_en: "Response patterns of servomechanisms to a step input"
    source: "seed line ~243 (panels (a) 対時間変位, (b) 位相面軌道 at lines ~237–241; text line ~224); spec 000_hydraulic.md"
    note: "model sketch (trajectories I–IV, displacement vs time and y–ẏ phase plane); no numbers"
  - target: hydraulic_fig4
    doc: hydraulic
    original: "図4"
    kind: schematic
    caption_ja: "油圧式ソフトサーボ機構の詳細構成"
    caption_en: "Detailed configuration of the hydraulic soft servomechanism"
    source: "seed line ~248 (text line ~252); spec 000_hydraulic.md"
    note: "detailed block diagram with position and velocity feedback loops"
  - target: hydraulic_fig5
    doc: hydraulic
    original: "図5"
    kind: schematic
    caption_ja: "スプール弁 シリンダ系の構造"
    caption_en: "Structure of the spool-valve / cylinder system"
    source: "seed line ~282; spec 000_hydraulic.md"
    note: "model sketch with sign conventions (origin at neutral position)"
  - target: hydraulic_fig6
    doc: hydraulic
    original: "図6"
    kind: schematic
    caption_ja: "油圧式ソフトサーボ機構のブロック線図"
    caption_en: "Block diagram of the hydraulic soft servomechanism ((a) dimensional, (b) non-dimensional form)"
    source: "seed line ~428 (panels (a) 有次元表現の場合, (b) 無次元表現の場合 at lines ~422–426; text line ~394); spec 000_hydraulic.md"
    note: "block diagrams; no computation"
  - target: hydraulic_fig7
    doc: hydraulic
    original: "図7"
    kind: computed
    build: {config: [treatment, fast, reference, grid, fig7], steps: {sweep: hydraulic_sweep}, mem_mb: 1000, runtime: 10}
    caption_ja: "サーボ弁とシリンダの挙動 (パラメータ R_f)"
    caption_en: "Behaviour of the servo valve and the cylinder (parameter R_f)"
    source: "seed lines ~505–515 (panels (a) C_L = 0.25, τ = 0.3; (b) C_L = 0.25, τ = 0.8; continued page); text line ~440; spec 000_hydraulic.md §Figures"
    note: "lost figure, recompute time histories Z, X, Y, V, acceleration, family R_f; OCR prints τ as r in the panel labels"
  - target: hydraulic_fig8
    doc: hydraulic
    original: "図8"
    kind: computed
    build: {config: [treatment, fast, reference, grid, fig8], steps: {sweep: hydraulic_sweep}, mem_mb: 1000, runtime: 5}
    caption_ja: "最大衝撃加速度の変化傾向 (パラメータ τ, C_L)"
    caption_en: "Trend of the maximum shock acceleration (parameters τ, C_L)"
    source: "seed lines ~522–555 (panels (a, i–iii) τ = 0.3, 0.4, 0.8 family C_L; (b, i–iii) C_L = 0.25, 0.5, 1.0 family τ); text lines ~440, ~455; spec 000_hydraulic.md §Figures"
    note: "G against R_f; caption OCR prints γ for τ (fixed); §5.1 ratios are in hydraulic_text_values"
  - target: hydraulic_fig9
    doc: hydraulic
    original: "図9"
    kind: computed
    build: {config: [treatment, fast, reference, grid, fig9, table2], steps: {sweep: hydraulic_sweep}, mem_mb: 1000, runtime: 15}
    caption_ja: "シリンダの挙動 (パラメータ R_f)"
    caption_en: "Behaviour of the cylinder (parameter R_f): Y–Ẏ phase plane of the braking region"
    source: "seed lines ~557–612 (panels (a) C_L = 0.25; (b) C_L = 0.5; (c) C_L = 1.0; τ = 0.3, 0.4, 0.8); text lines ~461–463; spec 000_hydraulic.md §Figures"
    note: "OCR keeps only some sub-panel labels ((a, i–ii), (b, i–iii), (c, iii)); spec asks for all C_L × τ panels; §5.2 overshoots are in hydraulic_text_values"
  - target: hydraulic_table1
    doc: hydraulic
    original: "表1"
    kind: table
    build: {config: [treatment, fast, reference, grid], steps: {sweep: hydraulic_sweep}, mem_mb: 1000, runtime: 5}
    caption_ja: "計算項目"
    caption_en: "Calculation items (parameter grid of the simulations)"
    source: "seed lines ~442–449; spec 000_hydraulic.md §Reference numbers, §Figures"
    note: "grid τ × C_L × R_f as printed (add τ = 0.6, 0.8 used by Table 2); spec: output G, ΔY, max|P| and validity flag per run"
  - target: hydraulic_table2
    doc: hydraulic
    original: "表2"
    kind: table
    build: {config: [treatment, fast, reference, grid, table2], steps: {sweep: hydraulic_sweep}, mem_mb: 1000, runtime: 10}
    caption_ja: "オーバシュート (ΔY) を生じない位置、速度フィードバック比 (R_f) の最低値 (例)"
    caption_en: "Minimum position/velocity feedback ratio R_f giving no overshoot ΔY (examples)"
    source: "seed lines ~471–478; spec 000_hydraulic.md §Reference numbers"
    note: "rows τ 0.3–0.8, columns C_L 0.25–1.0; read on the R_f grid 表1 prints (0.1 steps to 0.4) with ΔY <= 0.03: 8 of 16 cells; the best single threshold gives 12, none all 16, so mismatching cells are expected discrepancies"
  - target: hydraulic_text_values
    doc: hydraulic
    original: "§5.1, §5.2 (本文中の数値)"
    kind: text
    build: {config: [treatment, fast, reference, grid, text_values], steps: {sweep: hydraulic_sweep}, mem_mb: 1000, runtime: 5}
    caption_ja: "最大衝撃加速度の比とオーバシュート量 (本文)"
    caption_en: "Shock-acceleration ratios (≈0.6, ≈0.83, 1.25) and overshoots (ΔY = 0.13, 0.19) quoted in the text"
    source: "seed lines ~455–463; spec 000_hydraulic.md §Reference numbers"
    note: "fixed values of the other parameters not stated in the report (underdetermined); overshoots match at τ = 0.6, not at the Fig. 9 panel τ 0.8; also the §5.3 monotonicity statements, tested over the whole 表1 grid"
  # ------------------------------------------------------------------ hirai (001), chapter 1
  - target: hirai_fig_overview
    doc: hirai
    original: "内容梗概の図 (無番号)"
    kind: schematic
    caption_ja: ""
    caption_en: "Block diagram of a servomechanism with nonlinear elements A (amplifier saturation/relay), B (friction) and C (gear backlash)"
    source: "seed line ~120 (内容梗概, 「下図のようになる」); spec 001_ch1_2.md notes it as outside its scope"
    note: "unnumbered, uncaptioned figure of the abstract; target name chosen here (not fixed by an issue)"
  - target: hirai_fig1_1
    doc: hirai
    original: "第1.1図"
    kind: schematic
    caption_ja: "クーロン摩擦のあるサーボ機構の構成図"
    caption_en: "Block diagram of a servomechanism with Coulomb friction"
    source: "seed line ~176; spec 001_ch1_2.md §0, §2.4"
    note: "OCR prints 第 1・1 図"
  - target: hirai_fig1_2
    doc: hirai
    original: "第1.2図"
    kind: schematic
    caption_ja: "クーロン摩擦特性"
    caption_en: "Coulomb friction characteristic"
    source: "seed line ~205; spec 001_ch1_2.md §0, §2.4"
  - target: hirai_fig1_3
    doc: hirai
    original: "第1.3図"
    kind: schematic
    caption_ja: "構成図の変換"
    caption_en: "Transformation of the block diagram"
    source: "seed line ~209; spec 001_ch1_2.md §0, §2.4"
  - target: hirai_fig1_4
    doc: hirai
    original: "第1.4図"
    kind: schematic
    caption_ja: "変換された構成図"
    caption_en: "Transformed block diagram"
    source: "seed line ~215; spec 001_ch1_2.md §0, §2.4"
  - target: hirai_fig1_5
    doc: hirai
    original: "第1.5図"
    kind: schematic
    caption_ja: "出力速度とクーロン摩擦トルクの時間的変化"
    caption_en: "Time variation of the output velocity and the Coulomb friction torque"
    source: "seed line ~230; spec 001_ch1_2.md §0, §2.4"
    note: "schematic time chart; spec: optional illustration from the Fig 1.6 data"
  - target: hirai_fig1_6
    doc: hirai
    original: "第1.6図"
    kind: computed
    build: {config: [ch1_2.fig1_6], mem_mb: 1000, runtime: 5}
    caption_ja: "出力速度波形(計算値)"
    caption_en: "Output velocity waveform (calculated)"
    source: "seed line ~271 (parameters line ~265); spec 001_ch1_2.md §2.4"
    note: "ω = 2, ζ = 0.6, F/KA = 0.2 printed"
  - target: hirai_fig1_7
    doc: hirai
    original: "第1.7図"
    kind: computed
    build: {config: [ch1_2.fig1_7], mem_mb: 1000, runtime: 5}
    caption_ja: "出力に停滯を生ずる限界"
    caption_en: "Limit for the occurrence of output sticking"
    source: "seed line ~318; spec 001_ch1_2.md §2.4"
    note: "sticking-limit curves F/KA vs ω, family ζ (ζ values not printed: assumed); uses corrected (1.18), correction C7"
  - target: hirai_fig1_8
    doc: hirai
    original: "第1.8図"
    kind: computed
    build: {config: [ch1_2.fig1_8_9], mem_mb: 1000, runtime: 5}
    caption_ja: "クーロン摩擦を持つサーボ機構の振幅特性 (出力速度の最大振幅と入力信号の振幅の比)"
    caption_en: "Amplitude characteristic of the servomechanism with Coulomb friction (ratio of the maximum output-velocity amplitude to the input amplitude)"
    source: "seed lines ~340–341 (text line ~343); spec 001_ch1_2.md §2.4"
    note: "family F/KA with hatched sticking region; ζ and F/KA values not printed (assumed)"
  - target: hirai_fig1_9
    doc: hirai
    original: "第1.9図"
    kind: computed
    build: {config: [ch1_2.fig1_8_9], mem_mb: 1000, runtime: 5}
    caption_ja: "クーロン摩擦をもつサーボ機構の位相特性"
    caption_en: "Phase characteristic of the servomechanism with Coulomb friction"
    source: "seed line ~351 (eq. (1.20) line ~354); spec 001_ch1_2.md §2.4"
    note: "uses corrected (1.20), correction C8; ζ and F/KA values not printed (assumed)"
  - target: hirai_fig1_10
    doc: hirai
    original: "第1.10図"
    kind: experimental
    build: {config: [ch1_2.fig1_10_11], mem_mb: 1000, runtime: 5}
    caption_ja: "振幅特性 (実験値: ω0 = 18.8)"
    caption_en: "Amplitude characteristic (experimental, ω0 = 18.8)"
    source: "seed line ~367; spec 001_ch1_2.md §2.4, A12"
    note: "measured on a small AC two-phase servo, no data printed; spec proposes a theory overlay with ω = ω_a/18.8 labelled as such; OCR 图/实验值 fixed"
  - target: hirai_fig1_11
    doc: hirai
    original: "第1.11図"
    kind: experimental
    build: {config: [ch1_2.fig1_10_11], mem_mb: 1000, runtime: 5}
    caption_ja: "位相特性 (実験値: ω0 = 18.8)"
    caption_en: "Phase characteristic (experimental, ω0 = 18.8)"
    source: "seed line ~371; spec 001_ch1_2.md §2.4, A12"
    note: "measured, no data printed; spec proposes a theory overlay at ω0 = 18.8 labelled as such; OCR 图/实验值 fixed"
  - target: hirai_fig1_12
    doc: hirai
    original: "第1.12図"
    kind: schematic
    caption_ja: "クーロン摩擦のある高次サーボ機構"
    caption_en: "Higher-order servomechanism with Coulomb friction"
    source: "seed line ~386; spec 001_ch1_2.md §0, §3.3"
    note: "block diagram; OCR prints 第1・12図"
  - target: hirai_fig1_13
    doc: hirai
    original: "第1.13図"
    kind: schematic
    caption_ja: "変換された高次サーボ機構の構成図"
    caption_en: "Transformed block diagram of the higher-order servomechanism"
    source: "seed line ~405; spec 001_ch1_2.md §0, §3.3"
  - target: hirai_fig1_14
    doc: hirai
    original: "第1.14図"
    kind: computed
    build: {config: [ch1_2.fig1_14], mem_mb: 1000, runtime: 5}
    caption_ja: "出力に停滞現象を生ずる限界 (三次系の場合)"
    caption_en: "Limit for the occurrence of output sticking (third-order system)"
    source: "seed line ~468 (parameters line ~470); spec 001_ch1_2.md §3.4"
    note: "(ζ1, ζ2) = (0.4, 0.5) and (0.4, 1.5) printed; several corrections C10–C13"
  # ------------------------------------------------------------------ hirai chapter 2
  - target: hirai_fig2_1
    doc: hirai
    original: "第2.1図"
    kind: schematic
    caption_ja: "クーロン摩擦のあるリレーサーボ機構の構成図"
    caption_en: "Block diagram of a relay servomechanism with Coulomb friction"
    source: "seed line ~496; spec 001_ch1_2.md §0, §4.2"
  - target: hirai_fig2_2
    doc: hirai
    original: "第2.2図"
    kind: schematic
    caption_ja: "リレー特性"
    caption_en: "Relay characteristics ((a) with hysteresis h, (b) other characteristic)"
    source: "seed line ~505 (sub-figures (a), (b) cited lines ~501, ~516); spec 001_ch1_2.md §0, §4.2"
    note: "one entry for sub-figures (a), (b)"
  - target: hirai_fig2_3
    doc: hirai
    original: "第2.3図"
    kind: schematic
    caption_ja: "クーロン摩擦特性"
    caption_en: "Coulomb friction characteristic"
    source: "seed line ~526; spec 001_ch1_2.md §0, §4.2"
  - target: hirai_fig2_4
    doc: hirai
    original: "第2.4図"
    kind: schematic
    caption_ja: "自励振動を発生している場合の制御系諸量の時間的変化"
    caption_en: "Time variation of the control-system variables during self-oscillation"
    source: "seed line ~550 (OCR 第 2-4 図, 变化); spec 001_ch1_2.md §0, §4.2"
    note: "schematic time chart; spec: optional illustration from the Fig 2.6 data"
  - target: hirai_fig2_5
    doc: hirai
    original: "第2.5図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_5], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動の角周波数と位相差"
    caption_en: "Angular frequency and phase difference of the self-oscillation"
    source: "seed line ~616 (parameters line ~610); spec 001_ch1_2.md §4.2"
    note: "ω0 and φ2 vs F/M; KM = 50, h = 10, T1 = 0.1 printed"
  - target: hirai_fig2_6
    doc: hirai
    original: "第2.6図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_6], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動の出力波形 (KM=50, h=10, T1=0.1, F/M=0.2)"
    caption_en: "Output waveform of the self-oscillation (KM = 50, h = 10, T1 = 0.1, F/M = 0.2)"
    source: "seed lines ~620–621 (text line ~623); spec 001_ch1_2.md §4.2"
  - target: hirai_fig2_7
    doc: hirai
    original: "第2.7図"
    kind: schematic
    caption_ja: "強制振動時の制御系諸量の時間的変化"
    caption_en: "Time variation of the control-system variables under forced oscillation"
    source: "seed line ~646 (OCR 变化); spec 001_ch1_2.md §0, §4.3"
    note: "schematic time chart; optional regeneration"
  - target: hirai_fig2_8
    doc: hirai
    original: "第2.8図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_8], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域(1)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (1)"
    source: "seed line ~684 (h = 10 at line ~690); spec 001_ch1_2.md §4.3"
    note: "A_min vs ω, h = 10, family F/M; KM, T1 assumed 50, 0.1"
  - target: hirai_fig2_9
    doc: hirai
    original: "第2.9図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_9], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域(2)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (2)"
    source: "seed line ~695 (h = 0 at line ~697, OCR k=0); spec 001_ch1_2.md §4.3"
    note: "same as Fig 2.8 with ideal relay h = 0"
  - target: hirai_fig2_10
    doc: hirai
    original: "第2.10図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_10], mem_mb: 1000, runtime: 5}
    caption_ja: "強制入力に対する出力速度波形 (KM=50, T1=0.1, F/M=0.1, A=10, ω=20)"
    caption_en: "Output-velocity waveform for a forced input (KM = 50, T1 = 0.1, F/M = 0.1, A = 10, ω = 20)"
    source: "seed lines ~707–708 (text line ~715); spec 001_ch1_2.md §4.3"
  - target: hirai_fig2_11
    doc: hirai
    original: "第2.11図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_11], mem_mb: 1000, runtime: 5}
    caption_ja: "リレーヒステリシスのない場合の位相特性"
    caption_en: "Phase characteristic without relay hysteresis"
    source: "seed line ~727 (text lines ~719–731); spec 001_ch1_2.md §4.3"
    note: "φ vs ω, h = 0, family F/M; A not printed (assumed 10); sign convention per spec A6"
  - target: hirai_fig2_12
    doc: hirai
    original: "第2.12図"
    kind: schematic
    caption_ja: "(2.31)式に対応するサンプル値制御系"
    caption_en: "Sampled-data control system corresponding to Eq. (2.31)"
    source: "seed line ~798; spec 001_ch1_2.md §4.4"
  - target: hirai_fig2_13
    doc: hirai
    original: "第2.13図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_13], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動の図式解"
    caption_en: "Graphical solution of the self-oscillation"
    source: "seed line ~1005 (OCR 第2・13 図; parameters line ~999); spec 001_ch1_2.md §4.5"
    note: "J1 and J2 loci in the ω0–φ2 plane, n = 1, T1 = 0.1, KM = 50; h = 10 assumed"
  - target: hirai_fig2_14
    doc: hirai
    original: "第2.14図"
    kind: computed
    build: {config: [ch1_2.relay, ch1_2.fig2_14], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動角周波数と位相差 (点線：図式解；実線：正確な計算)"
    caption_en: "Self-oscillation angular frequency and phase difference (dotted: graphical solution; solid: exact calculation)"
    source: "seed lines ~1009–1010 (text line ~1011 with struck-through 図2.4.4 / 図2.5.4, correction C25); spec 001_ch1_2.md §4.5"
    note: "OCR prints 第2・14 図; the solid curves are the exact Fig 2.5 solution"
  # ------------------------------------------------------------------ hirai chapter 3
  - target: hirai_fig3_1
    doc: hirai
    original: "第3.1図"
    kind: schematic
    caption_ja: "電気部分にむだ時間のあるサーボ機構の構成図"
    caption_en: "Block diagram of a servomechanism with dead time in its electrical part"
    source: "seed line ~1039; spec 001_ch3.md §3"
  - target: hirai_fig3_2
    doc: hirai
    original: "第3.2図"
    kind: computed
    build: {config: [ch3.omega], mem_mb: 1000, runtime: 5}
    caption_ja: "ω と L の関係"
    caption_en: "Relation between ω and L"
    source: "seed line ~1088; spec 001_ch3.md §3"
    note: "DF self-oscillation frequency vs dead time, L = arccos(ω²)/ω"
  - target: hirai_fig3_3
    doc: hirai
    original: "第3.3図"
    kind: computed
    build: {config: [ch3.zeta, ch3.omega], mem_mb: 1000, runtime: 5}
    caption_ja: "ω と F/Ka の関係"
    caption_en: "Relation between ω and F/Ka"
    source: "seed line ~1094; spec 001_ch3.md §3"
    note: "uses corrected (3.9) with √(1−ω⁴); ζ family not printed (assumed)"
  - target: hirai_fig3_4
    doc: hirai
    original: "第3.4図"
    kind: computed
    build: {config: [ch3.zeta, ch3.omega], mem_mb: 1000, runtime: 5}
    caption_ja: "L と F/Ka の関係"
    caption_en: "Relation between L and F/Ka"
    source: "seed line ~1100 (claim line ~1104); spec 001_ch3.md §3, A3"
    note: "printed 「ζ = 0.4, F = 0: unstable for L > 0.75」 does not reproduce (exact 0.8808): expected discrepancy"
  - target: hirai_fig3_5
    doc: hirai
    original: "第3.5図"
    kind: computed
    build: {config: [ch3.zeta, ch3.omega, ch3.dde, ch3.fig3_5], mem_mb: 1000, runtime: 10}
    caption_ja: "安定限界曲線 (ε0: 一定)"
    caption_en: "Stability-limit curves (ε0 constant)"
    source: "seed line ~1139; spec 001_ch3.md §3"
    note: "computed DF curves (solid) plus analog-computer points (○), the latter replaced by digital DDE simulation; ε0, ζ values assumed"
  - target: hirai_fig3_6
    doc: hirai
    original: "第3.6図"
    kind: computed
    build: {config: [ch3.omega, ch3.dde, ch3.fig3_6], mem_mb: 1000, runtime: 10}
    caption_ja: "安定限界曲線 (ζ: 一定)"
    caption_en: "Stability-limit curves (ζ constant)"
    source: "seed line ~1143; spec 001_ch3.md §3"
    note: "computed (solid) plus analog-computer points (○) replaced by simulation; ζ = 0.4, ε0 family assumed"
  - target: hirai_fig3_7
    doc: hirai
    original: "第3.7図"
    kind: schematic
    caption_ja: "計算機ブロック線図 (x = τ/2, y = (100/8)ε)"
    caption_en: "Analog-computer block diagram (x = τ/2, y = (100/8)ε)"
    source: "seed line ~1147; spec 001_ch3.md §3"
  - target: hirai_fig3_8
    doc: hirai
    original: "第3.8図"
    kind: schematic
    caption_ja: "δ法によるむだ時間のある系の位相面軌跡の書き方"
    caption_en: "Construction of phase-plane trajectories of a system with dead time by the δ method"
    source: "seed line ~1182; spec 001_ch3.md §3"
    note: "construction sketch"
  - target: hirai_fig3_9
    doc: hirai
    original: "第3.9図"
    kind: schematic
    caption_ja: "Δθ なる角をもつ円弧群"
    caption_en: "Family of circular arcs subtending the angle Δθ"
    source: "seed line ~1186; spec 001_ch3.md §3"
    note: "drawing template"
  - target: hirai_fig3_10
    doc: hirai
    original: "第3.10図"
    kind: computed
    build: {config: [ch3.fig3_10], mem_mb: 1000, runtime: 10}
    caption_ja: "むだ時間のある系の位相面軌道"
    caption_en: "Phase-plane trajectories of the system with dead time"
    source: "seed line ~1192 (parameters line ~1188); spec 001_ch3.md §3, A5"
    note: "δ-method emulation plus exact DDE; read 「ζ = 0.4, 1.0」 as ζ = 0.4 with L = 0.4 and 1.0"
  - target: hirai_fig3_11
    doc: hirai
    original: "第3.11図"
    kind: computed
    build: {config: [ch3.fig3_11], mem_mb: 1000, runtime: 5}
    caption_ja: "クーロン摩擦とむだ時間のある系の位相面軌道"
    caption_en: "Phase-plane trajectory of the system with Coulomb friction and dead time"
    source: "seed lines ~1226–1227 (OCR オ3.11図; parameters lines ~1207–1214); spec 001_ch3.md §3"
    note: "ζ = 0.4, F/K = 0.5, L = 1.0, ε = 2, Δτ = 0.2"
  - target: hirai_fig3_12
    doc: hirai
    original: "第3.12図"
    kind: computed
    build: {config: [ch3.fig3_10], mem_mb: 1000, runtime: 10}
    caption_ja: "(3.12)式の過渡応答 (ζ=0.4)"
    caption_en: "Transient response of Eq. (3.12) (ζ = 0.4)"
    source: "seed line ~1231 (OCR オ3.12図; text lines ~1221–1238); spec 001_ch3.md §3"
    note: "computed (solid) plus analog-computer result (dashed), the latter replaced by DDE integration"
  - target: hirai_fig3_13
    doc: hirai
    original: "第3.13図"
    kind: computed
    build: {config: [ch3.fig3_11], mem_mb: 1000, runtime: 5}
    caption_ja: "(3.3)式の過渡応答 (ζ=0.4, F/K=0.5, L=1.0)"
    caption_en: "Transient response of Eq. (3.3) (ζ = 0.4, F/K = 0.5, L = 1.0)"
    source: "seed line ~1236; spec 001_ch3.md §3"
    note: "computed (solid) plus analog-computer result (dashed), the latter replaced by stick-slip DDE simulation"
  - target: hirai_fig3_14
    doc: hirai
    original: "第3.14図"
    kind: schematic
    caption_ja: "クーロン摩擦とむだ時間のあるリレー要素を持つサーボ機構の構成図"
    caption_en: "Block diagram of the servomechanism with Coulomb friction and a relay element with dead time"
    source: "seed line ~1246; spec 001_ch3.md §3"
  - target: hirai_fig3_15
    doc: hirai
    original: "第3.15図"
    kind: schematic
    caption_ja: "リレーの切りかえにむだ時間のある場合の制御系諸量の時間的変化（停滞のない場合）"
    caption_en: "Time variation of the control-system variables with dead time in relay switching (no stagnation)"
    source: "seed lines ~1271–1272 (OCR 变化); spec 001_ch3.md §3"
    note: "qualitative time chart; optional regeneration from the Fig 3.17(a) solution"
  - target: hirai_fig3_16
    doc: hirai
    original: "第3.16図"
    kind: computed
    build: {config: [ch3.relay, ch3.fig3_16], mem_mb: 1000, runtime: 5}
    caption_ja: "リレーの切りかえにむだ時間のある場合の基本調波振動の発生領域"
    caption_en: "Region where the fundamental-harmonic oscillation occurs with dead time in relay switching"
    source: "seed lines ~1336–1337; spec 001_ch3.md §3, B1, B2"
    note: "parameters not printed (assumed KM = 50, T1 = 0.1, L = 0.05); high-ω branch as published vs corrected (B1)"
  - target: hirai_fig3_17
    doc: hirai
    original: "第3.17図"
    kind: computed
    build: {config: [ch3.relay, ch3.fig3_17], mem_mb: 1000, runtime: 5}
    caption_ja: "強制入力に対する出力速度波形 (KM=50, T1=0.1, L=0.05, A=10, ω=20)"
    caption_en: "Output-velocity waveform for a forced input (KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20)"
    source: "seed lines ~1350–1351 (OCR T_i; sub-figures (a) F/M = 0.1, (b) F/M = 0.4 at line ~1346); spec 001_ch3.md §3"
    note: "one target for sub-figures (a), (b) (spec §7 suggests per-panel outputs 17a/17b)"
  - target: hirai_fig3_18
    doc: hirai
    original: "第3.18図"
    kind: schematic
    caption_ja: "リレーの切りかえにむだ時間のある場合の制御系諸量の時間的変化（停滞のある場合）"
    caption_en: "Time variation of the control-system variables with dead time in relay switching (with stagnation)"
    source: "seed lines ~1359–1361 (OCR 第3-18図, caption on a separate line); spec 001_ch3.md §3"
    note: "qualitative time chart; optional regeneration from the Fig 3.19 solution"
  - target: hirai_fig3_19
    doc: hirai
    original: "第3.19図"
    kind: computed
    build: {config: [ch3.relay, ch3.fig3_19], mem_mb: 1000, runtime: 5}
    caption_ja: "出力速度波形(停滞のあるとき) (KM=50, T1=0.1, L=0.05, A=10, ω=20)"
    caption_en: "Output-velocity waveform with stagnation (KM = 50, T1 = 0.1, L = 0.05, A = 10, ω = 20)"
    source: "seed lines ~1418–1420 (F/M = 0.6 at line ~1414); spec 001_ch3.md §3"
  - target: hirai_fig3_20
    doc: hirai
    original: "第3.20図"
    kind: computed
    build: {config: [ch3.relay, ch3.L_family, ch3.fig3_20], mem_mb: 1000, runtime: 5}
    caption_ja: "出力に停滞現象を生ずる限界 (T1 = 0.1)"
    caption_en: "Limit for the occurrence of output stagnation (T1 = 0.1)"
    source: "seed line ~1437 (text line ~1433); spec 001_ch3.md §3"
    note: "ω vs F/M, family L (L values not printed: assumed)"
  - target: hirai_fig3_21
    doc: hirai
    original: "第3.21図"
    kind: computed
    build: {config: [ch3.relay, ch3.fig3_21], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動の発生領域"
    caption_en: "Region where self-oscillation occurs"
    source: "seed line ~1481 (text line ~1484); spec 001_ch3.md §3"
    note: "F/M limit vs L; spec: the text's 「region first grows then shrinks」 conflicts with the monotone computed α*(L)"
  - target: hirai_fig3_22
    doc: hirai
    original: "第3.22図"
    kind: computed
    build: {config: [ch3.relay, ch3.L_family, ch3.fig3_22_23], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動角周波数"
    caption_en: "Self-oscillation angular frequency"
    source: "seed line ~1492; spec 001_ch3.md §3, B3"
    note: "ω vs F/M, family L (assumed); dashed limit curve reading per B3"
  - target: hirai_fig3_23
    doc: hirai
    original: "第3.23図"
    kind: computed
    build: {config: [ch3.relay, ch3.L_family, ch3.fig3_22_23], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動の出力速度と誤差信号の位相差"
    caption_en: "Phase difference between output velocity and error signal in self-oscillation"
    source: "seed line ~1497; spec 001_ch3.md §3"
    note: "φ2 vs F/M, family L (assumed); unit of φ2 not printed"
  - target: hirai_fig3_24
    doc: hirai
    original: "第3.24図"
    kind: computed
    build: {config: [ch3.relay, ch3.fig3_24], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動波形 (KM = 50, T1 = 0.1, L = 0.05, F/M = 0.1)"
    caption_en: "Self-oscillation waveform (KM = 50, T1 = 0.1, L = 0.05, F/M = 0.1)"
    source: "seed line ~1507 (OCR T_f); spec 001_ch3.md §3"
  - target: hirai_fig3_25
    doc: hirai
    original: "第3.25図"
    kind: schematic
    caption_ja: "(3.52)式に対応するサンプル値制御系"
    caption_en: "Sampled-data control system corresponding to Eq. (3.52)"
    source: "seed line ~1570; spec 001_ch3.md §3"
  # ------------------------------------------------------------------ hirai chapter 4
  - target: hirai_fig4_1
    doc: hirai
    original: "第4.1図"
    kind: schematic
    caption_ja: "リレー要素とバックラッシュ要素のあるサーボ機構の構成図"
    caption_en: "Block diagram of the servomechanism with a relay element and a backlash element"
    source: "seed line ~1697; spec 001_ch4_5.md §3"
  - target: hirai_fig4_2
    doc: hirai
    original: "第4.2図"
    kind: schematic
    caption_ja: "リレー特性"
    caption_en: "Relay characteristics ((a) ideal relay, (b) relay with hysteresis)"
    source: "seed line ~1701 (OCR オ4.2図; sub-figures (a), (b) cited lines ~1817, ~1870); spec 001_ch4_5.md §3"
    note: "one entry for sub-figures (a), (b)"
  - target: hirai_fig4_3
    doc: hirai
    original: "第4.3図"
    kind: schematic
    caption_ja: "バックラッシュ特性"
    caption_en: "Backlash characteristic"
    source: "seed line ~1703 (OCR オ4.3図); spec 001_ch4_5.md §3"
  - target: hirai_fig4_4
    doc: hirai
    original: "第4.4図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_4], mem_mb: 1000, runtime: 5}
    caption_ja: "Z(t) と Z1(t) の計算値 (KM=50, T1=0.1, ω=5)"
    caption_en: "Computed Z(t) and Z1(t) (KM = 50, T1 = 0.1, ω = 5)"
    source: "seed line ~1734 (text line ~1730); spec 001_ch4_5.md §3"
  - target: hirai_fig4_5
    doc: hirai
    original: "第4.5図"
    kind: schematic
    caption_ja: "強制振動の存在範囲を求める図式解"
    caption_en: "Graphical solution giving the existence range of the forced oscillation"
    source: "seed lines ~1788–1789 (text line ~1764); spec 001_ch4_5.md §3"
    note: "graphical-construction sketch (J(ω) locus and circles); spec: optional regeneration for b = 1"
  - target: hirai_fig4_6
    doc: hirai
    original: "第4.6図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_6], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域 - (1)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (1)"
    source: "seed line ~1799 (text lines ~1795–1813); spec 001_ch4_5.md §3"
    note: "ideal relay, no dead time, family b (assumed); KM = 50, T1 = 0.1 assumed"
  - target: hirai_fig4_7
    doc: hirai
    original: "第4.7図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_7], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域-(2)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (2)"
    source: "seed line ~1834 (h = 2 at line ~1830); spec 001_ch4_5.md §3"
    note: "relay hysteresis h = 2, no dead time, family b (assumed)"
  - target: hirai_fig4_8
    doc: hirai
    original: "第4.8図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_8], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動角周波数"
    caption_en: "Self-oscillation angular frequency"
    source: "seed line ~1862 (OCR オ4.8図; text line ~1855); spec 001_ch4_5.md §3"
    note: "ω0 vs b, family h (assumed); source point b = 1, h = 0: ω0 = 15.8 (line ~2066, via Fig 4.20)"
  - target: hirai_fig4_9
    doc: hirai
    original: "第4.9図 (欠番)"
    kind: schematic
    caption_ja: ""
    caption_en: "(missing: no caption and no reference in the source)"
    source: "not in seed (numbering jumps from 第4.8図 line ~1862 to 第4.10図 line ~1874); spec 001_ch4_5.md §0, A-1"
    note: "placeholder so the spec's row has a ledger row; content and real kind unknown, nothing to reproduce"
  - target: hirai_fig4_10
    doc: hirai
    original: "第4.10図"
    kind: schematic
    caption_ja: "リレーの切りかえにむだ時間のあるときのリレーの入出力波形"
    caption_en: "Relay input and output waveforms with dead time in relay switching"
    source: "seed lines ~1874–1875; spec 001_ch4_5.md §3"
    note: "time-chart sketch; optional regeneration"
  - target: hirai_fig4_11
    doc: hirai
    original: "第4.11図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_11], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域(1) (リレーの切りかえにむだ時間のある場合)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (1) (dead time in relay switching)"
    source: "seed lines ~1925–1926 (L = 0.2 s at line ~1928); spec 001_ch4_5.md §3"
    note: "L = 0.2 s, KM = 50, T1 = 0.1; family b (assumed)"
  - target: hirai_fig4_12
    doc: hirai
    original: "第4.12図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_12], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域(2) (リレーの切りかえにむだ時間のある場合)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (2) (dead time in relay switching)"
    source: "seed lines ~1932–1935 (L = 0.1 s at line ~1928); spec 001_ch4_5.md §3"
    note: "L = 0.1 s, KM = 50, T1 = 0.1; family b (assumed)"
  - target: hirai_fig4_13
    doc: hirai
    original: "第4.13図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_13], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動発生領域とむだ時間の関係"
    caption_en: "Relation between the fundamental-harmonic region and the dead time"
    source: "seed line ~1947; spec 001_ch4_5.md §3"
    note: "fixed b, family L (values not printed: assumed)"
  - target: hirai_fig4_14
    doc: hirai
    original: "第4.14図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_14], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域(1) (リレーにヒステリシスとむだ時間のある場合)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (1) (relay with hysteresis and dead time)"
    source: "seed lines ~1968–1970 (L = 0.1 at line ~1963); spec 001_ch4_5.md §3"
    note: "L = 0.1; h not printed (assumed 2)"
  - target: hirai_fig4_15
    doc: hirai
    original: "第4.15図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_15], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域 (2)"
    caption_en: "Region where the fundamental-harmonic oscillation occurs (2) (relay with hysteresis and dead time)"
    source: "seed line ~1974 (L = 0.2 at line ~1963); spec 001_ch4_5.md §3"
    note: "L = 0.2, h assumed 2; the seed caption lacks the subtitle of Fig 4.14 (added in the translation from context)"
  - target: hirai_fig4_16
    doc: hirai
    original: "第4.16図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_16], mem_mb: 1000, runtime: 5}
    caption_ja: "基本調波振動の発生領域とむだ時間の関係 (リレーにヒステリシスとむだ時間がある場合)"
    caption_en: "Relation between the fundamental-harmonic region and the dead time (relay with hysteresis and dead time)"
    source: "seed lines ~1978–1979 (text line ~1981); spec 001_ch4_5.md §3"
    note: "fixed b and h, family L (assumed)"
  - target: hirai_fig4_17
    doc: hirai
    original: "第4.17図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_17], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動角周波数 (むだ時間：一定)"
    caption_en: "Self-oscillation angular frequency (dead time constant)"
    source: "seed lines ~2003–2004; spec 001_ch4_5.md §3"
    note: "ω0 vs b, L fixed, family h (assumed); source point b = 1, h = 0, L = 0.1: ω = 9.6 (line ~2113)"
  - target: hirai_fig4_18
    doc: hirai
    original: "第4.18図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_18], mem_mb: 1000, runtime: 5}
    caption_ja: "自励振動角周波数(リレーのヒステリシスの幅：一定)"
    caption_en: "Self-oscillation angular frequency (relay hysteresis width constant)"
    source: "seed line ~2015 (caption displaced after the §4 heading in the OCR); spec 001_ch4_5.md §3"
    note: "ω0 vs b, h fixed, family L (assumed)"
  - target: hirai_fig4_19
    doc: hirai
    original: "第4.19図"
    kind: schematic
    caption_ja: "describing fn. でおきかえた構成図"
    caption_en: "Block diagram with the nonlinear elements replaced by describing functions"
    source: "seed line ~2025; spec 001_ch4_5.md §3"
  - target: hirai_fig4_20
    doc: hirai
    original: "第4.20図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_20], mem_mb: 1000, runtime: 5}
    caption_ja: "(4.22')式の複素平面表示"
    caption_en: "Complex-plane representation of Eq. (4.22')"
    source: "seed line ~2064 (text lines ~2060–2070); spec 001_ch4_5.md §3"
    note: "b = 1, KM = 50, T1 = 0.1; source intersection P: ω = 15.8, a = 2.15 (DF gives 16.25, 2.05). Right panel (beyond the figure): the stability claims of L2070/L2123 for other b and with hysteresis h, over an assumed family, by Loeb's rule and simulation"
  - target: hirai_fig4_21
    doc: hirai
    original: "第4.21図"
    kind: computed
    build: {config: [ch4_5.motor, ch4_5.fig4_21], mem_mb: 1000, runtime: 5}
    caption_ja: "(4.26')式の複素平面表示"
    caption_en: "Complex-plane representation of Eq. (4.26')"
    source: "seed line ~2121 (text line ~2113); spec 001_ch4_5.md §3"
    note: "b = 1, KM = 50, T1 = 0.1, L = 0.1; source ω = 9.6 (DF gives 9.96). Right panel (beyond the figure): the stability claims of L2115/L2123 for other b and with hysteresis h, over an assumed family, by Loeb's rule and simulation"
  # ------------------------------------------------------------------ hirai chapter 5
  - target: hirai_fig5_1
    doc: hirai
    original: "第5.1図"
    kind: schematic
    caption_ja: "サーボ機構の構成図"
    caption_en: "Configuration of the servomechanism"
    source: "seed line ~2161; spec 001_ch4_5.md §5"
  - target: hirai_fig5_2
    doc: hirai
    original: "第5.2図"
    kind: schematic
    caption_ja: "クーロン摩擦特性"
    caption_en: "Coulomb friction characteristic"
    source: "seed line ~2165; spec 001_ch4_5.md §5"
  - target: hirai_fig5_3
    doc: hirai
    original: "第5.3図"
    kind: schematic
    caption_ja: "モータと負荷の間に存在するバックラッシュ"
    caption_en: "Backlash between the motor and the load"
    source: "seed line ~2184; spec 001_ch4_5.md §5"
  - target: hirai_fig5_4
    doc: hirai
    original: "第5.4図"
    kind: computed
    build: {config: [ch4_5.inertial, ch4_5.fig5_4], mem_mb: 1000, runtime: 5}
    caption_ja: "位相面軌道 (1) (θB : 0.5)"
    caption_en: "Phase-plane trajectories (1) (θB = 0.5)"
    source: "seed line ~2340 (text lines ~2334–2338); spec 001_ch4_5.md §5, A-9"
    note: "only θB printed; all other parameters assumed (spec A-9)"
  - target: hirai_fig5_5
    doc: hirai
    original: "第5.5図"
    kind: computed
    build: {config: [ch4_5.inertial, ch4_5.fig5_5], mem_mb: 1000, runtime: 5}
    caption_ja: "位相面軌道 (2) (θB: 2.5)"
    caption_en: "Phase-plane trajectories (2) (θB = 2.5)"
    source: "seed line ~2344 (text lines ~2348–2351); spec 001_ch4_5.md §5, A-9"
    note: "same assumed constants as Fig 5.4; claim: stable limit cycle"
  - target: hirai_fig5_6
    doc: hirai
    original: "第5.6図"
    kind: schematic
    caption_ja: "クーロン摩擦とバックラッシュのあるサーボ機構の構成図"
    caption_en: "Block diagram of the servomechanism with Coulomb friction and backlash"
    source: "seed line ~2363; spec 001_ch4_5.md §7"
  - target: hirai_fig5_7
    doc: hirai
    original: "第5.7図"
    kind: computed
    build: {config: [ch4_5.fig5_7], mem_mb: 1000, runtime: 5}
    caption_ja: "(5.31)式の複素平面表示 (F/KA=0.2, KK1T1=7)"
    caption_en: "Complex-plane representation of Eq. (5.31) (F/KA = 0.2, KK1T1 = 7)"
    source: "seed lines ~2458–2459 (OCR KK, T_i; values lines ~2435–2439); spec 001_ch4_5.md §7"
    note: "intersections P1, P2 printed; spec: compare at fixed ωT1 (P1 nearly tangent)"
  - target: hirai_fig5_8
    doc: hirai
    original: "第5.8図"
    kind: computed
    build: {config: [ch4_5.fig5_8], mem_mb: 1000, runtime: 5}
    caption_ja: "クーロン摩擦とバックラッシュ要素をもつサーボ機構の自励振動の限界"
    caption_en: "Self-oscillation limits of the servomechanism with Coulomb friction and a backlash element"
    source: "seed line ~2463 (text lines ~2441–2473, ~2516); spec 001_ch4_5.md §7, A-16"
    note: "semantics of marks partly ambiguous (A-16); F/KA family assumed; source: F = 0 no self-oscillation iff KK1T1 ≤ 3.5"
  - target: hirai_fig5_9
    doc: hirai
    original: "第5.9図"
    kind: computed
    build: {config: [ch4_5.fig5_7], mem_mb: 1000, runtime: 5}
    caption_ja: "複素平面による安定判別"
    caption_en: "Stability determination on the complex plane"
    source: "seed line ~2471 (text lines ~2449–2467); spec 001_ch4_5.md §7"
    note: "redraw of the Fig 5.7 loci with stability annotations (P1', P1''); reuses Fig 5.7 data"
  - target: hirai_fig5_10
    doc: hirai
    original: "第5.10図"
    kind: computed
    build: {config: [ch4_5.fig5_10], mem_mb: 1000, runtime: 10}
    caption_ja: "モータの停止限界"
    caption_en: "Motor stop limit"
    source: "seed line ~2512; spec 001_ch4_5.md §7"
    note: "closed form (5.37), F/KA vs ωT1"
  # ------------------------------------------------------------------ hirai appendices
  - target: hirai_fig_appendix1
    doc: hirai
    original: "付1図"
    kind: schematic
    caption_ja: ""
    caption_en: "Appendix Fig. 1: linear element G(s) driven by the square wave y(τ)"
    source: "seed line ~2542 (label only); spec 001_ch1_2.md §0, §5.1"
    note: "no caption text in the seed; description from the appendix text"
  - target: hirai_fig_appendix2
    doc: hirai
    original: "付2図"
    kind: schematic
    caption_ja: ""
    caption_en: "Appendix Fig. 2: square wave of unit amplitude"
    source: "seed line ~2552 (label only; cited line ~2546); spec 001_ch1_2.md §0, §5.1"
    note: "no caption text in the seed"
  - target: hirai_fig_appendix3
    doc: hirai
    original: "付3図"
    kind: schematic
    caption_ja: ""
    caption_en: "Appendix Fig. 3: relay indicator function as a train of steps"
    source: "seed line ~2671 (label printed as 付第2図; the text at line ~2646 cites 付3図); spec 001_ch1_2.md §0, §5.2"
    note: "seed label 付第2図 is an OCR/typesetting slip (would duplicate 付2図); numbered 付3図 as cited in the text and in the spec"
  - target: hirai_fig_appendix4
    doc: hirai
    original: "付4図"
    kind: schematic
    caption_ja: ""
    caption_en: "Appendix Fig. 4: impulse represented by rectangles when x′ is discontinuous ((a), (b))"
    source: "seed lines ~2735, ~2739 (labels 付4図(a), 付4図(b); cited line ~2707); spec 001_ch1_2.md §0, §5.2"
    note: "one entry for sub-figures (a), (b); no caption text in the seed"
  - target: hirai_table_appendix
    doc: hirai
    original: "付第1表"
    kind: table
    build: {config: [ch1_2.appendix], mem_mb: 1000, runtime: 5}
    caption_ja: ""
    caption_en: "Appendix Table 1: steady-state responses z(τ), 0 ≤ τ ≤ T, of six transfer functions G(s) to a unit square wave"
    source: "seed lines ~2632–2642; spec 001_ch1_2.md §5.1"
    note: "analytic table, reproduce with a numeric verification column; the only table of the dissertation"
  # ------------------------------------------------------------------ hirai non-figure verdicts named in the specs
  - target: hirai_text_ch2_stability
    doc: hirai
    original: "第2章 §4 (2.55), (2.56)式 (図なし)"
    kind: text
    build: {config: [ch1_2.relay, ch1_2.stability], mem_mb: 1000, runtime: 5}
    caption_ja: "同期振動の安定問題"
    caption_en: "Stability of the synchronous oscillations (verdict 「stable」 from Eq. (2.56))"
    source: "seed lines ~735–927 (verdict line ~927); spec 001_ch1_2.md §0 (row 「Ch. 2 §4 stability result」), §4.4, A7"
    note: "claim only; spec: printed (2.53) gives the verdict by accident, report exact/Floquet result beside it; target name chosen here"
  - target: hirai_text_ch3_s0
    doc: hirai
    original: "第3章 §2.2 (3.10), (3.11)式 (図なし)"
    kind: text
    build: {config: [ch3.zeta, ch3.omega], mem_mb: 1000, runtime: 10}
    caption_ja: "自励振動の安定問題"
    caption_en: "Stability of the self-oscillation with dead time in the electrical part (verdict 「unstable」)"
    source: "seed lines ~1106–1133; spec 001_ch3.md §1 (S-0), §4"
    note: "spec verdict S-0, suggested output ch3_S0; target name chosen here"
  - target: hirai_text_ch3_s1
    doc: hirai
    original: "第3章 §3.3 (3.45)–(3.67)式 (図なし)"
    kind: text
    build: {config: [ch3.relay, ch3.fig3_17, ch3.fig3_24], mem_mb: 1000, runtime: 10}
    caption_ja: "周期振動の安定問題"
    caption_en: "Stability of the periodic oscillations with relay switching dead time (verdict 「stable」)"
    source: "seed lines ~1509–1665 (verdict line ~1663); spec 001_ch3.md §1 (S-1), §4"
    note: "spec verdict S-1 (table of verdicts for the Fig 3.17(a), 3.17(b), 3.24 cases), suggested output ch3_S1; target name chosen here"
  # ------------------------------------------------------------------ rootshift (002)
  - target: rootshift_fig1
    doc: rootshift
    original: "図1"
    kind: computed
    build: {config: [example1], mem_mb: 1000, runtime: 5}
    caption_ja: ""
    caption_en: "Example 1, cases (a)–(c): |α_i|, |δ_i|, |δK|, |K| and errors |g_i| against the iteration count j"
    source: "seed line ~408 (label only); text lines ~351–375 (図1(a), 1(b), 1(c)); spec 002_rootshift.md §Examples"
    note: "lost figure, only the label 図 1 survives; sub-figures (a) converges, (b), (c) do not; log scale vs j"
  - target: rootshift_fig2
    doc: rootshift
    original: "図2"
    kind: computed
    build: {config: [example1], mem_mb: 1000, runtime: 5}
    caption_ja: ""
    caption_en: "Example 1, cases (d)–(f) with the sign of δ3 chosen per step: iteration histories against j"
    source: "seed line ~413 (label only); text lines ~377–397 (図2(a), 2(b), 2(c)); spec 002_rootshift.md §Examples"
    note: "lost figure, only the label 図 2 survives; all three cases converge"
  - target: rootshift_fig3
    doc: rootshift
    original: "図3"
    kind: computed
    build: {config: [example2], mem_mb: 1000, runtime: 5}
    caption_ja: ""
    caption_en: "Example 2 (complex roots, two parameters): |g| (real and imaginary parts) against the iteration count j"
    source: "seed line ~468 (label only); text lines ~403–466; spec 002_rootshift.md §Examples"
    note: "lost figure; printed setup is odd (two non-conjugate complex roots), implement literally and state the interpretation"
  - target: rootshift_basin
    doc: rootshift
    original: "— (beyond the paper)"
    kind: extra
    build: {config: [example1, basin], mem_mb: 2000, runtime: 10}
    caption_ja: ""
    caption_en: "Convergence basin of the iterative method (case (a) schedule) against least squares on the full root-placement system, over initial guesses (α1_0, α2_0)"
    source: "spec 002_rootshift.md §Beyond the paper"
    note: "not a figure of the document; cases (b) and (c) show the method's basin is small"
  # ------------------------------------------------------------------ sensitivity (003)
  - target: sensitivity_fig1
    doc: sensitivity
    original: "図1"
    kind: schematic
    caption_ja: "直列補償のブロックダイアグラム"
    caption_en: "Block diagram of series compensation"
    source: "seed line ~28 (text line ~34); spec 003_sensitivity.md"
  - target: sensitivity_fig2
    doc: sensitivity
    original: "図2"
    kind: schematic
    caption_ja: "直列補償のブロックダイアグラム"
    caption_en: "Block diagram of series compensation (rearranged, open loop G(s)H(s))"
    source: "seed line ~199 (text line ~225); spec 003_sensitivity.md"
    note: "same printed caption as 図1; rewritten form of 図1"
  - target: sensitivity_fig3
    doc: sensitivity
    original: "図3"
    kind: schematic
    caption_ja: "(図2) のブロックダイアグラム"
    caption_en: "Block diagram of (Fig. 2) (analog-computer setup with potentiometers ①–⑤)"
    source: "seed line ~280 (text lines ~275, ~282); spec 003_sensitivity.md"
  - target: sensitivity_fig4
    doc: sensitivity
    original: "図4"
    kind: computed
    build: {config: [xi0, examples, fd_rel_step, frequency, fig4, transient], mem_mb: 1000, runtime: 5}
    caption_ja: "Sensitivity-P' Curve"
    caption_en: "Sensitivity versus P′ curve"
    source: "seed line ~291 (text lines ~284–288, claim line ~317); spec 003_sensitivity.md §Figures"
    note: "|ds_j/dP| vs P′ for KVN = 1.2 and nearby values (family assumed); caption printed in English"
  - target: sensitivity_transient
    doc: sensitivity
    original: "図 (無番号)"
    kind: computed
    build: {config: [xi0, examples, fd_rel_step, frequency, fig4, transient], mem_mb: 1000, runtime: 5}
    caption_ja: "アナコンによる過渡応答の比較"
    caption_en: "Comparison of transient responses on the analog computer"
    source: "seed line ~309 (text lines ~307, ~315); spec 003_sensitivity.md §Figures"
    note: "unnumbered in the seed; original is analog-computer output, spec: recompute step responses for both examples with nominal and perturbed P (perturbation assumed)"
  - target: sensitivity_table_examples
    doc: sensitivity
    original: "§4 例題 (本文中の数値)"
    kind: table
    build: {config: [xi0, examples, fd_rel_step, frequency, fig4, transient], mem_mb: 1000, runtime: 5}
    caption_ja: "例題"
    caption_en: "Worked examples: G = 100/(s(s+10)) and 100/(s(s+20)) design values and |ds_j/dP|"
    source: "seed lines ~293–305; spec 003_sensitivity.md §Reference numbers"
    note: "printed in the text, treated as one table target; K1′ = 0.016 vs consistent 0.16 inconsistency to report"
  # ------------------------------------------------------------------ railway (004)
  - target: railway_fig1
    doc: railway
    original: "Fig. 1"
    kind: schematic
    caption_ja: ""
    caption_en: "Block diagram of the experimental equipment"
    source: "seed line ~32 (text line ~27); spec 004_railway_hinf.md"
    note: "caption printed in English only"
  - target: railway_fig2
    doc: railway
    original: "Fig. 2"
    kind: schematic
    caption_ja: ""
    caption_en: "Analytical model of the half-vehicle model"
    source: "seed line ~69 (text line ~42); spec 004_railway_hinf.md §Plant"
    note: "caption printed in English only"
  - target: railway_fig3
    doc: railway
    original: "Fig. 3"
    kind: schematic
    caption_ja: ""
    caption_en: "Block diagram of the H∞ control system"
    source: "not captioned in seed; described in text line ~129 (図3に本検討で用いたH∞制御系のブロック線図を示す)"
    note: "caption lost in the OCR, wording taken from the text; not listed in the spec's figure table"
  - target: railway_fig4
    doc: railway
    original: "Fig. 4"
    kind: computed
    build: {config: [vehicle, weights, backoff, methods, fig4], mem_mb: 1000, runtime: 5}
    caption_ja: ""
    caption_en: "Shape of weighting function"
    source: "seed line ~174 (text line ~182); spec 004_railway_hinf.md §Figures and tables"
    note: "weights for γ = 50 with the body-lateral acceleration response; weight formulas lost, assumed parameters"
  - target: railway_fig5
    doc: railway
    original: "Fig. 5"
    kind: computed
    build: {config: [vehicle, weights, backoff, methods, gamma_sweep], steps: {sweep: railway_gamma_sweep}, mem_mb: 1000, runtime: 10}
    caption_ja: ""
    caption_en: "Effect of measured states on α_Km"
    source: "seed line ~194 (text lines ~188–200); spec 004_railway_hinf.md §Figures and tables"
    note: "computed α_Km vs γ for types 2 and 4, with experimental stability-limit marks; type-2 threshold ≈95 is a calibration point; type 4 as printed (no y3 noise) by the LMI, the regularised Riccati design drawn as a variant"
  - target: railway_fig6
    doc: railway
    original: "Fig. 6"
    kind: experimental
    build: {config: [vehicle, weights, backoff, methods, design_gamma, frequency_hz, fig6, sampling], steps: {designs: railway_designs}, mem_mb: 1000, runtime: 10}
    caption_ja: ""
    caption_en: "Effect of weighting function ((a) types 1 and 2, (b) types 3 and 4)"
    source: "seed line ~206 (text lines ~202, ~215); spec 004_railway_hinf.md §Figures and tables"
    note: "measured |x2/x_R| on the scale-model rig, no data; spec: draw the simulated counterpart, labelled as such"
  - target: railway_fig7
    doc: railway
    original: "Fig. 7"
    kind: experimental
    build: {config: [vehicle, weights, backoff, methods, design_gamma, frequency_hz, fig6, sampling], steps: {sweep: railway_gamma_sweep, designs: railway_designs}, mem_mb: 1000, runtime: 10}
    caption_ja: ""
    caption_en: "Effect of the sampling period on the control performance (type 4)"
    source: "not captioned in seed; described in text lines ~218, ~231–233; spec 004_railway_hinf.md §Figures and tables"
    note: "caption lost in the OCR, wording from the text; measured, spec: simulated counterpart with discretised controller (γ = 40 at 5 ms, 10 at 1 ms)"
  - target: railway_fig8
    doc: railway
    original: "Fig. 8"
    kind: experimental
    build: {config: [vehicle, weights, backoff, methods, frequency_hz, mass, sampling], steps: {designs: railway_designs}, mem_mb: 1000, runtime: 10}
    caption_ja: ""
    caption_en: "Effect of sprung mass variation"
    source: "seed line ~240 (text lines ~235–238); spec 004_railway_hinf.md §Figures and tables"
    note: "printed 「splung」 (sic); measured |x2/x_R|, |φ/x_R| under mass variation, spec: simulated counterpart"
  - target: railway_fig9
    doc: railway
    original: "Fig. 9"
    kind: computed
    build: {config: [vehicle, weights, backoff, methods, mass, fig9], steps: {designs: railway_designs}, mem_mb: 1000, runtime: 10}
    caption_ja: ""
    caption_en: "Relation between mass ratio and α_cm"
    source: "seed line ~249 (text lines ~244–252); spec 004_railway_hinf.md §Figures and tables"
    note: "computed closed-loop α_cm vs mass ratio; ○/● mark the experimental conditions of Fig 8; as-printed type 4 = LMI (unstable over part of the range), regularised Riccati variant beside it"
  - target: railway_fig10
    doc: railway
    original: "Fig. 10"
    kind: computed
    build: {config: [vehicle, weights, backoff, methods, mass, fig9, lqg], steps: {designs: railway_designs}, mem_mb: 1000, runtime: 10}
    caption_ja: ""
    caption_en: "Relation between mass ratio and α_max"
    source: "seed line ~266 (appendix text line ~282); spec 004_railway_hinf.md §Figures and tables"
    note: "appendix figure, LQG controller of ref (4) (not available): own documented LQG tuning"
  - target: railway_table1
    doc: railway
    original: "Table 1"
    kind: table
    build: {config: [vehicle, weights, backoff, methods, frequency_hz], mem_mb: 1000, runtime: 5}
    caption_ja: ""
    caption_en: "Types of controller"
    source: "seed lines ~161–170 (text line ~157); spec 004_railway_hinf.md §Figures and tables"
    note: "measured accelerations and weights of types 1–4 (OCR of the cells is garbled)"
  - target: railway_table2
    doc: railway
    original: "Table 2"
    kind: table
    build: {config: [vehicle, weights, backoff, methods, design_gamma], steps: {designs: railway_designs}, mem_mb: 1000, runtime: 10}
    caption_ja: ""
    caption_en: "Value of γ for designing controller"
    source: "seed lines ~222–224; spec 004_railway_hinf.md §Figures and tables"
    note: "type 1: 150, type 2: 95, type 3: 75, type 4: 40; spec adds the synthesis results at those γ (types 3/4 as printed by the LMI; unstable controllers flagged) and the ε → 0 study of the regularised Riccati variant"
  - target: railway_weight_study
    doc: railway
    original: "— (beyond the paper)"
    kind: extra
    build: {config: [vehicle, weights, backoff, methods, design_gamma, weight_study], mem_mb: 1000, runtime: 20}
    caption_ja: ""
    caption_en: "Weight sensitivity: type-2 instability threshold and type-4 stability limit against the roll-weight factor, the W_yB corner, the W_u shape, the fictitious noise and the back-off"
    source: "issue 7 item 5; spec 004_railway_hinf.md §Controller design"
    note: "not a figure of the document; shows which conclusions survive the unprinted weights"
