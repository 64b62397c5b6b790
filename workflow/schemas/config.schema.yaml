$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the reproduction pipeline (config/config.yaml).
type: object
required: [results_dir, hydraulic, hirai, rootshift, sensitivity, railway]
additionalProperties: false
$defs:
  number_list:
    type: array
    items: {type: number}
    minItems: 1
  increment:
    description: a prescribed increment; "±x" lets the method choose the sign (cases d-f)
    oneOf:
      - {type: number}
      - {type: string, pattern: "^(±|\\+-)[0-9.eE+-]+$"}
  root_case:
    type: object
    required: [alpha0, increments]
    additionalProperties: false
    properties:
      alpha0: {$ref: "#/$defs/number_list"}
      increments: {type: array, items: {$ref: "#/$defs/increment"}, minItems: 1}
  grid:
    type: object
    required: [start, stop, num]
    additionalProperties: false
    properties:
      start: {type: number}
      stop: {type: number}
      num: {type: integer, minimum: 2, maximum: 2000}
properties:
  limits:
    description: >-
      bounds of the work one config may ask for (checked before computing, see
      servorepro.config_checks); raise them for a deliberate large run
    type: object
    additionalProperties: false
    properties:
      max_points: {type: integer, minimum: 1, description: "cases of one computation (the product of its grids); default 500000"}
      max_items: {type: integer, minimum: 1, description: "values of one list; default 200"}
  job_server:
    description: >-
      a local run forks each job from one pre-imported server process
      (servorepro.jobserver) instead of starting a fresh interpreter per job; outputs are
      the same either way
    type: boolean
    default: true
  results_dir:
    description: >-
      where outputs go: a relative path inside the working directory (no leading /, no
      . or .. components, not one of the project's own folders)
    type: string
    pattern: "^[A-Za-z0-9_][A-Za-z0-9_.-]*(/[A-Za-z0-9_][A-Za-z0-9_.-]*)*/?$"
    not: {enum: [config, src, workflow, tests, scripts, benchmarks, logs]}
  hydraulic:
    type: object
    required: [treatment, grid, sweep_chunks, fast, reference, fig7, fig8, fig9, table2,
               text_values]
    additionalProperties: false
    properties:
      treatment: {enum: [as_written, relief_clip]}
      sweep_chunks: {type: integer, minimum: 1, maximum: 10000}
      grid:
        type: object
        required: [tau, C_L, R_f]
        additionalProperties: false
        properties:
          tau: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
          C_L: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
          R_f: {type: array, items: {type: number, minimum: 0}, minItems: 1}
      fast:
        type: object
        required: [h_rel, eta, lock_resolution, amp_stop, t_max]
        additionalProperties: false
        properties:
          h_rel: {type: number, exclusiveMinimum: 0, maximum: 0.05}
          eta: {type: number, exclusiveMinimum: 0, maximum: 0.2}
          lock_resolution: {type: number, exclusiveMinimum: 0, maximum: 1}
          amp_stop: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
          t_max: {type: number, exclusiveMinimum: 0}
      reference:
        type: object
        required: [method, rtol, atol, eps_lock, amp_stop, t_max]
        additionalProperties: false
        properties:
          method: {enum: [BDF, Radau, LSODA, RK45, DOP853, RK23]}
          rtol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
          atol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
          eps_lock: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
          amp_stop: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3}
          t_max: {type: number, exclusiveMinimum: 0}
      fig7:
        type: object
        required: [C_L, tau, R_f, t_end]
        additionalProperties: false
        properties:
          C_L: {type: number, exclusiveMinimum: 0}
          tau: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
          R_f: {type: array, items: {type: number, minimum: 0}, minItems: 1}
          t_end: {type: number, exclusiveMinimum: 0}
      fig8:
        type: object
        required: [tau_fixed, C_L_family, C_L_fixed, tau_family]
        additionalProperties: false
        properties:
          tau_fixed: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
          C_L_family: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2}
          C_L_fixed: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
          tau_family: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2}
      fig9:
        type: object
        required: [C_L, tau, R_f]
        additionalProperties: false
        properties:
          C_L: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
          tau: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
          R_f: {type: array, items: {type: number, minimum: 0}, minItems: 2}
      table2:
        description: "the Table 2 cells are the at: points of the table2.* reference entries, read on grid.R_f"
        type: object
        required: [delta_y_max]
        additionalProperties: false
        properties:
          delta_y_max: {type: number, minimum: 0}
      text_values:
        description: "empty; the evaluation points are the at: points of the reference entries"
        type: object
        additionalProperties: false
  hirai:
    type: object
    description: "001 Hirai dissertation; one sub-block per chapter group (ch3, ch4_5 to follow)"
    required: [ch1_2]
    additionalProperties: false
    $defs:
      zeta: {type: number, exclusiveMinimum: 0, maximum: 10}
      ratio: {type: number, minimum: 0, maximum: 0.99}
      f_list: {type: array, items: {type: number, minimum: 0, maximum: 2}, minItems: 1}
      alpha_list: {type: array, items: {$ref: "#/properties/hirai/$defs/ratio"}, minItems: 1}
      positive: {type: number, exclusiveMinimum: 0}
      nonneg: {type: number, minimum: 0}
    properties:
      ch1_2:
        type: object
        required: [fig1_6, fig1_7, fig1_8_9, fig1_10_11, fig1_14, relay, fig2_5, fig2_6,
                   fig2_8, fig2_9, fig2_10, fig2_11, stability, fig2_13, fig2_14, appendix]
        additionalProperties: false
        properties:
          fig1_6:
            type: object
            required: [omega, zeta, f, n_points]
            additionalProperties: false
            properties:
              omega: {$ref: "#/properties/hirai/$defs/positive"}
              zeta: {$ref: "#/properties/hirai/$defs/zeta"}
              f: {type: number, minimum: 0, maximum: 2}
              n_points: {type: integer, minimum: 50, maximum: 20000}
          fig1_7:
            type: object
            required: [zeta, omega]
            additionalProperties: false
            properties:
              zeta: {type: array, items: {$ref: "#/properties/hirai/$defs/zeta"}, minItems: 1}
              omega: {$ref: "#/$defs/grid"}
          fig1_8_9:
            type: object
            required: [zeta, f, omega]
            additionalProperties: false
            properties:
              zeta: {$ref: "#/properties/hirai/$defs/zeta"}
              f: {$ref: "#/properties/hirai/$defs/f_list"}
              omega: {$ref: "#/$defs/grid"}
          fig1_10_11:
            type: object
            required: [omega0, zeta, f, omega]
            additionalProperties: false
            properties:
              omega0: {$ref: "#/properties/hirai/$defs/positive"}
              zeta: {$ref: "#/properties/hirai/$defs/zeta"}
              f: {$ref: "#/properties/hirai/$defs/f_list"}
              omega: {$ref: "#/$defs/grid"}
          fig1_14:
            type: object
            required: [cases, omega]
            additionalProperties: false
            properties:
              cases:
                type: array
                minItems: 1
                items:
                  type: array
                  items: {$ref: "#/properties/hirai/$defs/zeta"}
                  minItems: 2
                  maxItems: 2
              omega: {$ref: "#/$defs/grid"}
          relay:
            type: object
            required: [KM, T1]
            additionalProperties: false
            properties:
              KM: {$ref: "#/properties/hirai/$defs/positive"}
              T1: {$ref: "#/properties/hirai/$defs/positive"}
          fig2_5:
            type: object
            required: [h, alpha]
            additionalProperties: false
            properties:
              h: {$ref: "#/properties/hirai/$defs/positive"}
              alpha: {$ref: "#/$defs/grid"}
          fig2_6:
            type: object
            required: [h, alpha]
            additionalProperties: false
            properties:
              h: {$ref: "#/properties/hirai/$defs/positive"}
              alpha: {$ref: "#/properties/hirai/$defs/ratio"}
          fig2_8: &region
            type: object
            required: [h, alpha, omega]
            additionalProperties: false
            properties:
              h: {$ref: "#/properties/hirai/$defs/nonneg"}
              alpha: {$ref: "#/properties/hirai/$defs/alpha_list"}
              omega: {$ref: "#/$defs/grid"}
          fig2_9: *region
          fig2_10:
            type: object
            required: [alpha, A, omega, h]
            additionalProperties: false
            properties:
              alpha: {$ref: "#/properties/hirai/$defs/ratio"}
              A: {$ref: "#/properties/hirai/$defs/positive"}
              omega: {$ref: "#/properties/hirai/$defs/positive"}
              h: {$ref: "#/properties/hirai/$defs/nonneg"}
          fig2_11:
            type: object
            required: [h, A, alpha, omega]
            additionalProperties: false
            properties:
              h: {$ref: "#/properties/hirai/$defs/nonneg"}
              A: {$ref: "#/properties/hirai/$defs/positive"}
              alpha: {$ref: "#/properties/hirai/$defs/alpha_list"}
              omega: {$ref: "#/$defs/grid"}
          stability:
            type: object
            required: [self_h, self_alpha, forced]
            additionalProperties: false
            properties:
              self_h: {$ref: "#/properties/hirai/$defs/positive"}
              self_alpha: {$ref: "#/properties/hirai/$defs/alpha_list"}
              forced:
                type: array
                minItems: 1
                description: "[A, omega, alpha, h] per forced case"
                items:
                  type: array
                  minItems: 4
                  maxItems: 4
                  prefixItems:
                    - {$ref: "#/properties/hirai/$defs/positive"}
                    - {$ref: "#/properties/hirai/$defs/positive"}
                    - {$ref: "#/properties/hirai/$defs/ratio"}
                    - {$ref: "#/properties/hirai/$defs/nonneg"}
          fig2_13:
            type: object
            required: [h, alpha, omega]
            additionalProperties: false
            properties:
              h: {$ref: "#/properties/hirai/$defs/positive"}
              alpha: {$ref: "#/properties/hirai/$defs/alpha_list"}
              omega: {$ref: "#/$defs/grid"}
          fig2_14:
            type: object
            required: [h, alpha]
            additionalProperties: false
            properties:
              h: {$ref: "#/properties/hirai/$defs/positive"}
              alpha: {$ref: "#/$defs/grid"}
          appendix:
            type: object
            required: [omega0, zeta, T, T1, n_points]
            additionalProperties: false
            properties:
              omega0: {$ref: "#/properties/hirai/$defs/positive"}
              zeta: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
              T: {$ref: "#/properties/hirai/$defs/positive"}
              T1: {$ref: "#/properties/hirai/$defs/positive"}
              n_points: {type: integer, minimum: 2, maximum: 5000}
      ch3:
        type: object
        description: "chapter 3: Part A normalised, Part B in s and rad/s"
        required: [zeta, omega, dde, fig3_5, fig3_6, fig3_10, fig3_11, relay, fig3_16,
                   fig3_17, fig3_19, L_family, fig3_20, fig3_21, fig3_22_23, fig3_24]
        additionalProperties: false
        properties:
          zeta: {type: array, items: {type: number, minimum: 0, maximum: 5}, minItems: 1}
          omega:
            description: normalised DF frequency grid, inside (0, 1)
            type: object
            required: [start, stop, num]
            additionalProperties: false
            properties:
              start: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
              stop: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
              num: {type: integer, minimum: 10, maximum: 20000}
          dde:
            type: object
            required: [dt, tau_end, n_grid, n_pass]
            additionalProperties: false
            properties:
              dt: {type: number, exclusiveMinimum: 0, maximum: 0.05}
              tau_end: {type: number, minimum: 10, maximum: 2000}
              n_grid: {type: integer, minimum: 4, maximum: 200}
              n_pass: {type: integer, minimum: 1, maximum: 5}
          fig3_5:
            type: object
            required: [eps0, sim]
            additionalProperties: false
            properties:
              eps0: {$ref: "#/properties/hirai/$defs/positive"}
              sim: {type: array, items: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 2}}
          fig3_6:
            type: object
            required: [zeta, eps0, sim]
            additionalProperties: false
            properties:
              zeta: {type: number, minimum: 0, maximum: 5}
              eps0: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
              sim: {type: array, items: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 2}}
          fig3_10:
            type: object
            required: [zeta, L, x0, dtau, tau_end, dt]
            additionalProperties: false
            properties:
              zeta: {type: number, minimum: 0, maximum: 5}
              L: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
              x0: {type: number}
              dtau: {type: number, exclusiveMinimum: 0, maximum: 1}
              tau_end: {type: number, exclusiveMinimum: 0, maximum: 200}
              dt: {type: number, exclusiveMinimum: 0, maximum: 0.01}
          fig3_11:
            type: object
            required: [zeta, fk, L, eps0, dtau, tau_end, dt]
            additionalProperties: false
            properties:
              zeta: {type: number, minimum: 0, maximum: 5}
              fk: {type: number, minimum: 0}
              L: {type: number, exclusiveMinimum: 0}
              eps0: {type: number}
              dtau: {type: number, exclusiveMinimum: 0, maximum: 1}
              tau_end: {type: number, exclusiveMinimum: 0, maximum: 200}
              dt: {type: number, exclusiveMinimum: 0, maximum: 0.01}
          relay:
            type: object
            required: [KM, T1, L]
            additionalProperties: false
            properties:
              KM: {$ref: "#/properties/hirai/$defs/positive"}
              T1: {$ref: "#/properties/hirai/$defs/positive"}
              L: {$ref: "#/properties/hirai/$defs/positive"}
          fig3_16:
            type: object
            required: [alpha, omega]
            additionalProperties: false
            properties:
              alpha: {$ref: "#/properties/hirai/$defs/alpha_list"}
              omega: {$ref: "#/$defs/grid"}
          fig3_17:
            type: object
            required: [A, omega, alpha]
            additionalProperties: false
            properties:
              A: {$ref: "#/properties/hirai/$defs/positive"}
              omega: {$ref: "#/properties/hirai/$defs/positive"}
              alpha: {$ref: "#/properties/hirai/$defs/alpha_list"}
          fig3_19:
            type: object
            required: [A, omega, alpha]
            additionalProperties: false
            properties:
              A: {$ref: "#/properties/hirai/$defs/positive"}
              omega: {$ref: "#/properties/hirai/$defs/positive"}
              alpha: {$ref: "#/properties/hirai/$defs/ratio"}
          L_family: {type: array, items: {$ref: "#/properties/hirai/$defs/positive"}, minItems: 1}
          fig3_20:
            type: object
            required: [alpha_num]
            additionalProperties: false
            properties:
              alpha_num: {type: integer, minimum: 10, maximum: 5000}
          fig3_21:
            type: object
            required: [L]
            additionalProperties: false
            properties:
              L: {$ref: "#/$defs/grid"}
          fig3_22_23:
            type: object
            required: [alpha_num]
            additionalProperties: false
            properties:
              alpha_num: {type: integer, minimum: 5, maximum: 1000}
          fig3_24:
            type: object
            required: [alpha]
            additionalProperties: false
            properties:
              alpha: {$ref: "#/properties/hirai/$defs/ratio"}
      ch4_5:
        type: object
        description: "chapters 4-5: ch. 4 in s and rad/s, ch. 5 section 3 normalised T1 = b = 1"
        required: [motor, fig4_4, fig4_6, fig4_7, fig4_11, fig4_12, fig4_13, fig4_14, fig4_15,
                   fig4_16, fig4_8, fig4_17, fig4_18, fig4_20, fig4_21, inertial, fig5_4,
                   fig5_5, fig5_7, fig5_8, fig5_10]
        additionalProperties: false
        $defs:
          nonneg: {type: number, minimum: 0}
          positive: {type: number, exclusiveMinimum: 0}
          nonneg_list: {type: array, items: {type: number, minimum: 0}, minItems: 1}
          pos_grid:
            type: object
            required: [start, stop, num]
            additionalProperties: false
            properties:
              start: {type: number, exclusiveMinimum: 0}
              stop: {type: number, exclusiveMinimum: 0}
              num: {type: integer, minimum: 2, maximum: 20000}
          range: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
          bhl:
            description: "[b, h, L]"
            type: array
            items: {type: number, minimum: 0}
            minItems: 3
            maxItems: 3
          region:
            description: "forced-oscillation region; exactly one of b, L is a list (the family)"
            type: object
            required: [h, L, b, omega, A_range]
            additionalProperties: false
            properties:
              h: {$ref: "#/properties/hirai/properties/ch4_5/$defs/nonneg"}
              b: {oneOf: [{$ref: "#/properties/hirai/properties/ch4_5/$defs/nonneg"}, {$ref: "#/properties/hirai/properties/ch4_5/$defs/nonneg_list"}]}
              L:
                oneOf:
                  - {type: number, minimum: 0, maximum: 1}
                  - {type: array, items: {type: number, minimum: 0, maximum: 1}, minItems: 1}
              omega: {$ref: "#/properties/hirai/properties/ch4_5/$defs/pos_grid"}
              A_range: {$ref: "#/properties/hirai/properties/ch4_5/$defs/range"}
          self_osc:
            description: "self-oscillation frequency vs b; exactly one of h, L is a list"
            type: object
            required: [h, L, b, omega_max, sim]
            additionalProperties: false
            properties:
              h: {oneOf: [{$ref: "#/properties/hirai/properties/ch4_5/$defs/nonneg"}, {$ref: "#/properties/hirai/properties/ch4_5/$defs/nonneg_list"}]}
              L:
                oneOf:
                  - {type: number, minimum: 0, maximum: 1}
                  - {type: array, items: {type: number, minimum: 0, maximum: 1}, minItems: 1}
              b:
                type: object
                required: [start, stop, num]
                additionalProperties: false
                properties:
                  start: {type: number, minimum: 0}
                  stop: {type: number, exclusiveMinimum: 0}
                  num: {type: integer, minimum: 2, maximum: 2000}
              omega_max: {$ref: "#/properties/hirai/properties/ch4_5/$defs/positive"}
              sim: {$ref: "#/properties/hirai/properties/ch4_5/$defs/bhl"}
          loci:
            type: object
            required: [b, omega, a, omega_marks, a_marks, re_range, im_range]
            additionalProperties: false
            properties:
              b: {$ref: "#/properties/hirai/properties/ch4_5/$defs/positive"}
              L: {type: number, minimum: 0, maximum: 1}
              omega_p: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
              omega: {$ref: "#/properties/hirai/properties/ch4_5/$defs/pos_grid"}
              a: {$ref: "#/properties/hirai/properties/ch4_5/$defs/pos_grid"}
              omega_marks: {type: array, items: {type: number, exclusiveMinimum: 0}}
              a_marks: {type: array, items: {type: number, exclusiveMinimum: 0}}
              re_range: {$ref: "#/properties/hirai/properties/ch4_5/$defs/range"}
              im_range: {$ref: "#/properties/hirai/properties/ch4_5/$defs/range"}
              family:
                description: "assumed b, h families of the stability claims (A-18): Loeb's rule and simulation"
                type: object
                required: [b, h, probe, n_probe, sim_start, sim_periods, sim_last, sim_rtol]
                additionalProperties: false
                properties:
                  b: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
                  h: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
                  probe: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
                  n_probe: {type: integer, minimum: 1, maximum: 100}
                  sim_start:
                    description: "[below, above]: start from rest at z = theta = s times the exact cycle peak"
                    type: array
                    items: {type: number, exclusiveMinimum: 0}
                    minItems: 2
                    maxItems: 2
                  sim_periods: {type: integer, minimum: 2, maximum: 100}
                  sim_last: {type: integer, minimum: 1, maximum: 50}
                  sim_rtol: {type: number, exclusiveMinimum: 0, maximum: 0.1}
          phase_plane:
            type: object
            required: [theta_B, theta_L0, tau_max]
            additionalProperties: false
            properties:
              theta_B: {$ref: "#/properties/hirai/properties/ch4_5/$defs/nonneg"}
              theta_L0: {type: number, not: {const: 0}}
              tau_max: {type: number, exclusiveMinimum: 0, maximum: 5000}
              tau_plot: {type: number, exclusiveMinimum: 0, maximum: 5000}
              tau_sim: {type: number, exclusiveMinimum: 0, maximum: 5000}
              theta_L0_all: {type: array, items: {type: number, not: {const: 0}}, minItems: 1}
        properties:
          motor:
            type: object
            required: [KM, T1]
            additionalProperties: false
            properties:
              KM: {$ref: "#/properties/hirai/properties/ch4_5/$defs/positive"}
              T1: {$ref: "#/properties/hirai/properties/ch4_5/$defs/positive"}
          fig4_4:
            type: object
            required: [omega, n_points]
            additionalProperties: false
            properties:
              omega: {$ref: "#/properties/hirai/properties/ch4_5/$defs/positive"}
              n_points: {type: integer, minimum: 10, maximum: 20000}
          fig4_6: {$ref: "#/properties/hirai/properties/ch4_5/$defs/region"}
          fig4_7: {$ref: "#/properties/hirai/properties/ch4_5/$defs/region"}
          fig4_11: {$ref: "#/properties/hirai/properties/ch4_5/$defs/region"}
          fig4_12: {$ref: "#/properties/hirai/properties/ch4_5/$defs/region"}
          fig4_13: {$ref: "#/properties/hirai/properties/ch4_5/$defs/region"}
          fig4_14: {$ref: "#/properties/hirai/properties/ch4_5/$defs/region"}
          fig4_15: {$ref: "#/properties/hirai/properties/ch4_5/$defs/region"}
          fig4_16: {$ref: "#/properties/hirai/properties/ch4_5/$defs/region"}
          fig4_8: {$ref: "#/properties/hirai/properties/ch4_5/$defs/self_osc"}
          fig4_17: {$ref: "#/properties/hirai/properties/ch4_5/$defs/self_osc"}
          fig4_18: {$ref: "#/properties/hirai/properties/ch4_5/$defs/self_osc"}
          fig4_20: {$ref: "#/properties/hirai/properties/ch4_5/$defs/loci"}
          fig4_21: {$ref: "#/properties/hirai/properties/ch4_5/$defs/loci"}
          inertial:
            type: object
            required: [zeta, m, n, F_over_K, FM_over_K]
            additionalProperties: false
            properties:
              zeta: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
              m: {$ref: "#/properties/hirai/properties/ch4_5/$defs/nonneg"}
              n: {$ref: "#/properties/hirai/properties/ch4_5/$defs/nonneg"}
              F_over_K: {$ref: "#/properties/hirai/properties/ch4_5/$defs/nonneg"}
              FM_over_K: {$ref: "#/properties/hirai/properties/ch4_5/$defs/nonneg"}
          fig5_4: {$ref: "#/properties/hirai/properties/ch4_5/$defs/phase_plane"}
          fig5_5: {$ref: "#/properties/hirai/properties/ch4_5/$defs/phase_plane"}
          fig5_7:
            type: object
            required: [k, F_over_KA, u, delta, u_marks, delta_marks, re_range, im_range]
            additionalProperties: false
            properties:
              k: {$ref: "#/properties/hirai/properties/ch4_5/$defs/positive"}
              F_over_KA: {type: number, minimum: 0, maximum: 0.53}
              u: {$ref: "#/properties/hirai/properties/ch4_5/$defs/pos_grid"}
              delta:
                type: object
                required: [start, stop, num]
                additionalProperties: false
                properties:
                  start: {type: number, minimum: 0, exclusiveMaximum: 1}
                  stop: {type: number, minimum: 0, exclusiveMaximum: 1}
                  num: {type: integer, minimum: 2, maximum: 20000}
              u_marks: {type: array, items: {type: number, exclusiveMinimum: 0}}
              delta_marks: {type: array, items: {type: number, minimum: 0, exclusiveMaximum: 1}}
              re_range: {$ref: "#/properties/hirai/properties/ch4_5/$defs/range"}
              im_range: {$ref: "#/properties/hirai/properties/ch4_5/$defs/range"}
          fig5_8:
            type: object
            required: [F_over_KA, u, k_max, a_max]
            additionalProperties: false
            properties:
              F_over_KA:
                description: "family; must contain 0 (the friction-free curve)"
                type: array
                items: {type: number, minimum: 0, maximum: 0.53}
                minItems: 1
                contains: {const: 0}
              u: {$ref: "#/properties/hirai/properties/ch4_5/$defs/pos_grid"}
              k_max: {$ref: "#/properties/hirai/properties/ch4_5/$defs/positive"}
              a_max: {$ref: "#/properties/hirai/properties/ch4_5/$defs/positive"}
          fig5_10:
            type: object
            required: [u]
            additionalProperties: false
            properties:
              u: {$ref: "#/properties/hirai/properties/ch4_5/$defs/pos_grid"}
  railway:
    type: object
    $defs:
      frequency_grid:
        description: geometric frequency grid [Hz] (servorepro.grids.geometric)
        type: object
        required: [start, stop, num]
        additionalProperties: false
        properties:
          start: {type: number, exclusiveMinimum: 0}
          stop: {type: number, exclusiveMinimum: 0}
          num: {type: integer, minimum: 10, maximum: 5000}
    required: [vehicle, weights, backoff, design_gamma, frequency_hz, fig4, fig6, fig9,
               gamma_sweep, methods, sampling, mass, weight_study, lqg]
    additionalProperties: false
    properties:
      vehicle:
        type: object
        required: [m1, m2, I, kL1, kL2, kV2, b, h1, h2, As, rP]
        additionalProperties: false
        properties:
          m1: {type: number, exclusiveMinimum: 0}
          m2: {type: number, exclusiveMinimum: 0}
          I: {type: number, exclusiveMinimum: 0}
          kL1: {type: number, exclusiveMinimum: 0}
          kL2: {type: number, exclusiveMinimum: 0}
          kV2: {type: number, exclusiveMinimum: 0}
          b: {type: number, exclusiveMinimum: 0}
          h1: {type: number}
          h2: {type: number}
          As: {type: number, exclusiveMinimum: 0}
          rP: {type: number, exclusiveMinimum: 0}
      weights:
        type: object
        required: [corner_hz, roll_factor, bogie, W_u, noise, y3_variant]
        additionalProperties: false
        properties:
          corner_hz:
            type: object
            required: [A, B]
            additionalProperties: false
            properties:
              A: {type: number, exclusiveMinimum: 0}
              B: {type: number, exclusiveMinimum: 0}
          roll_factor: {type: number, exclusiveMinimum: 0}
          bogie: {type: number, exclusiveMinimum: 0}
          W_u:
            type: object
            required: [gain, zero_hz, pole_hz, order]
            additionalProperties: false
            properties:
              gain: {type: number, exclusiveMinimum: 0}
              zero_hz: {type: number, exclusiveMinimum: 0}
              pole_hz: {type: number, exclusiveMinimum: 0}
              order: {enum: [0, 1, 2, 3]}
          noise:
            type: object
            required: [y2, y3]
            additionalProperties: false
            properties:
              y2: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 2}
              # [] = no fictitious disturbance (as printed for y3: D21 = 0, LMI only)
              y3: {type: array, items: {type: number, exclusiveMinimum: 0}, maxItems: 3}
          # Regularised Riccati variant of types 3/4 (assumption): d = eps * y3_shape.
          y3_variant:
            type: object
            required: [shape, eps, eps_study]
            additionalProperties: false
            properties:
              shape: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 3, maxItems: 3}
              eps: {type: number, exclusiveMinimum: 0}
              eps_study: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2}
      backoff: {type: number, minimum: 1.0, maximum: 2.0}
      design_gamma:
        type: object
        required: [type1, type2, type3, type4]
        additionalProperties: false
        properties:
          type1: {type: number, exclusiveMinimum: 0}
          type2: {type: number, exclusiveMinimum: 0}
          type3: {type: number, exclusiveMinimum: 0}
          type4: {type: number, exclusiveMinimum: 0}
      frequency_hz: {$ref: "#/properties/railway/$defs/frequency_grid"}
      fig4:
        type: object
        required: [gamma, frequency_hz]
        additionalProperties: false
        properties:
          gamma: {type: number, exclusiveMinimum: 0}
          frequency_hz: {$ref: "#/properties/railway/$defs/frequency_grid"}
      fig6:
        type: object
        required: [mid_band_hz, sampling_ms]
        additionalProperties: false
        properties:
          mid_band_hz: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2,
                        maxItems: 2}
          sampling_ms: {type: number, exclusiveMinimum: 0}
      fig9:
        type: object
        required: [flat_range]
        additionalProperties: false
        properties:
          flat_range: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2,
                       maxItems: 2}
      gamma_sweep:
        type: object
        required: [gamma, types]
        additionalProperties: false
        properties:
          gamma:
            type: object
            required: [start, stop, num]
            additionalProperties: false
            properties:
              start: {type: number, exclusiveMinimum: 0}
              stop: {type: number, exclusiveMinimum: 0}
              num: {type: integer, minimum: 2, maximum: 200}
          types: {type: array, items: {enum: [1, 2, 3, 4]}, minItems: 1, uniqueItems: true}
      methods:
        type: array
        items: {enum: [riccati, lmi]}
        minItems: 1
        uniqueItems: true
        contains: {const: riccati}
      sampling:
        type: object
        required: [periods_ms, methods, delays, reference, fig7]
        additionalProperties: false
        properties:
          periods_ms: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
          methods: {type: array, items: {enum: [tustin, zoh]}, minItems: 1, uniqueItems: true}
          delays: {type: array, items: {type: boolean}, minItems: 1, uniqueItems: true}
          reference:
            type: object
            required: [method, delay]
            additionalProperties: false
            properties:
              method: {enum: [tustin, zoh]}
              delay: {type: boolean}
          fig7:
            type: object
            required: [type, gamma_5ms, gamma_1ms]
            additionalProperties: false
            properties:
              type: {enum: [1, 2, 3, 4]}
              gamma_5ms: {type: number, exclusiveMinimum: 0}
              gamma_1ms: {type: number, exclusiveMinimum: 0}
      mass:
        type: object
        required: [roll_inertia, type, gamma, sampling_ms, design_m2, fig8_m2, ratio,
                   range_search]
        additionalProperties: false
        properties:
          roll_inertia: {enum: [fixed, scaled]}
          type: {enum: [1, 2, 3, 4]}
          gamma: {type: number, exclusiveMinimum: 0}
          sampling_ms: {type: number, exclusiveMinimum: 0}
          design_m2: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
          fig8_m2: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 1}
          ratio:
            type: object
            required: [start, stop, num]
            additionalProperties: false
            properties:
              start: {type: number, exclusiveMinimum: 0}
              stop: {type: number, exclusiveMinimum: 0}
              num: {type: integer, minimum: 2, maximum: 2000}
          range_search:
            type: object
            required: [lo, hi]
            additionalProperties: false
            properties:
              lo: {type: number, exclusiveMinimum: 0}
              hi: {type: number, exclusiveMinimum: 0}
      weight_study:
        type: object
        required: [roll_factor, corner_B_hz, W_u_shapes, noise_scale, backoff, grid, xtol]
        additionalProperties: false
        properties:
          roll_factor: {type: array, items: {type: number, exclusiveMinimum: 0}}
          corner_B_hz: {type: array, items: {type: number, exclusiveMinimum: 0}}
          W_u_shapes:
            type: array
            items: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2,
                    maxItems: 2}
          noise_scale: {type: array, items: {type: number, exclusiveMinimum: 0}}
          backoff: {type: array, items: {type: number, minimum: 1.0, maximum: 2.0}}
          grid:
            type: object
            required: [start, stop, num]
            additionalProperties: false
            properties:
              start: {type: number, exclusiveMinimum: 0}
              stop: {type: number, exclusiveMinimum: 0}
              num: {type: integer, minimum: 2, maximum: 100}
          xtol: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      lqg:
        type: object
        required: [measured, rho, roll_factor, w_intensity, v_intensity]
        additionalProperties: false
        properties:
          measured: {enum: [y2, y3]}
          rho: {type: number, exclusiveMinimum: 0}
          roll_factor: {type: number, exclusiveMinimum: 0}
          w_intensity: {type: number, exclusiveMinimum: 0}
          v_intensity: {type: array, items: {type: number, exclusiveMinimum: 0}, minItems: 2, maxItems: 3}
  rootshift:
    type: object
    required: [example1, example2, basin]
    additionalProperties: false
    properties:
      example1:
        type: object
        required: [D, K0, shifted_root, cases]
        additionalProperties: false
        properties:
          D: {type: array, items: {$ref: "#/$defs/number_list"}, minItems: 1}
          K0: {$ref: "#/$defs/number_list"}
          shifted_root: {type: integer, minimum: 1}
          cases:
            type: object
            required: [a, b, c, d, e, f]
            additionalProperties: {$ref: "#/$defs/root_case"}
      example2:
        type: object
        required: [D, K0, alpha0_real, alpha0_imag, steps]
        additionalProperties: false
        properties:
          D: {type: array, items: {$ref: "#/$defs/number_list"}, minItems: 1}
          K0: {$ref: "#/$defs/number_list"}
          alpha0_real: {$ref: "#/$defs/number_list"}
          alpha0_imag: {$ref: "#/$defs/number_list"}
          steps: {type: integer, minimum: 1, maximum: 100}
      basin:
        type: object
        required: [alpha1, alpha2, alpha3_0, residual_tol]
        additionalProperties: false
        properties:
          alpha1: {$ref: "#/$defs/grid"}
          alpha2: {$ref: "#/$defs/grid"}
          alpha3_0: {type: number}
          residual_tol: {type: number, exclusiveMinimum: 0}
  sensitivity:
    type: object
    required: [xi0, examples, fd_rel_step, frequency, fig4, transient]
    additionalProperties: false
    properties:
      xi0: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      examples:
        type: object
        minProperties: 1
        additionalProperties:
          type: object
          required: [K1, P, P_prime, K1_prime, KVN]
          additionalProperties: false
          properties:
            K1: {type: number, exclusiveMinimum: 0}
            P: {type: number, exclusiveMinimum: 0}
            P_prime: {type: number, exclusiveMinimum: 0}
            K1_prime: {type: number, exclusiveMinimum: 0}
            KVN: {type: number, exclusiveMinimum: 0}
      fd_rel_step: {type: number, exclusiveMinimum: 0, maximum: 0.01}
      frequency:
        type: object
        required: [log10_min, log10_max, num]
        additionalProperties: false
        properties:
          log10_min: {type: number}
          log10_max: {type: number}
          num: {type: integer, minimum: 10, maximum: 1000000}
      fig4:
        type: object
        required: [KVN, P_prime_grid]
        additionalProperties: false
        properties:
          KVN:
            type: array
            items: {type: number, exclusiveMinimum: 0}
            minItems: 1
          P_prime_grid:
            type: object
            required: [start, stop, num]
            additionalProperties: false
            properties:
              start: {type: number, exclusiveMinimum: 0}
              stop: {type: number, exclusiveMinimum: 0}
              num: {type: integer, minimum: 2, maximum: 100000}
      transient:
        type: object
        required: [P_factors, t_end, num, rise_levels, settling_band]
        additionalProperties: false
        properties:
          P_factors:
            type: array
            items: {type: number, exclusiveMinimum: 0}
            minItems: 1
          t_end: {type: number, exclusiveMinimum: 0}
          num: {type: integer, minimum: 10, maximum: 1000000}
          rise_levels:
            type: array
            items: {type: number, minimum: 0, maximum: 1}
            minItems: 2
            maxItems: 2
          settling_band: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
