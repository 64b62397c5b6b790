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
