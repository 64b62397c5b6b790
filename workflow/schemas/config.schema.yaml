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
  results_dir: {type: string}
  hydraulic:
    type: object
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

  railway:
    type: object
  rootshift:
    type: object
    required: [example1, example2, basin]
    additionalProperties: false
    properties:
      example1:
        type: object
        required: [D, K0, shifted_root, region, cases]
        additionalProperties: false
        properties:
          D: {type: array, items: {$ref: "#/$defs/number_list"}, minItems: 1}
          K0: {$ref: "#/$defs/number_list"}
          shifted_root: {type: integer, minimum: 1}
          region: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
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
        required: [KVN, P_prime_grid, claim_range, flat_max_spread, strong_min_spread]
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
          claim_range:
            type: array
            items: {type: number, minimum: 0}
            minItems: 2
            maxItems: 2
          flat_max_spread: {type: number, exclusiveMinimum: 0}
          strong_min_spread: {type: number, exclusiveMinimum: 0}
      transient:
        type: object
        required: [P_factors, claim_factor, t_end, num, rise_levels, settling_band,
                   settling_max_rel_change]
        additionalProperties: false
        properties:
          P_factors:
            type: array
            items: {type: number, exclusiveMinimum: 0}
            minItems: 1
          claim_factor: {type: number, exclusiveMinimum: 0}
          t_end: {type: number, exclusiveMinimum: 0}
          num: {type: integer, minimum: 10, maximum: 1000000}
          rise_levels:
            type: array
            items: {type: number, minimum: 0, maximum: 1}
            minItems: 2
            maxItems: 2
          settling_band: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          settling_max_rel_change: {type: number, exclusiveMinimum: 0}
