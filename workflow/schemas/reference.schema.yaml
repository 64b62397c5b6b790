$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Digitized reference data of one document: every printed number, table cell and
  checkable claim, with its source, tolerance and expected outcome.
type: object
required: [doc, seed, entries]
additionalProperties: false
properties:
  doc:
    enum: [hydraulic, hirai, rootshift, sensitivity, railway]
  seed:
    type: string
    description: seed file name in shared/seeds
  corrections:
    description: OCR/typesetting corrections applied to the source, each with its reason.
    type: array
    items:
      type: object
      required: [id, targets, where, printed, corrected, reason]
      additionalProperties: false
      properties:
        id: {type: string}
        targets: {type: array, items: {type: string}, minItems: 1}
        where: {type: string}
        printed: {type: string}
        corrected: {type: string}
        reason: {type: string}
        effect: {type: string}
  assumptions:
    description: parameters or readings the document does not print, with the value used.
    type: array
    items:
      type: object
      required: [id, targets, parameter, value, reason]
      additionalProperties: false
      properties:
        id: {type: string}
        targets: {type: array, items: {type: string}, minItems: 1}
        parameter: {type: string}
        value: {}
        reason: {type: string}
  entries:
    type: array
    items:
      type: object
      required: [id, target, quantity, value, source, kind]
      additionalProperties: false
      properties:
        id: {type: string, pattern: "^[a-z0-9_.]+$"}
        target: {type: string, pattern: "^(hydraulic|hirai|rootshift|sensitivity|railway)_[a-z0-9_]+$"}
        quantity: {type: string}
        parameters: {type: object}
        value:
          type: [number, boolean, string]
        compare:
          enum: [close, le, ge, eq]
          description: close (|obtained-value| <= tolerance), le / ge (value is a bound), eq (exact)
        tolerance:
          type: object
          minProperties: 1
          maxProperties: 1
          additionalProperties: false
          properties:
            abs: {type: number, exclusiveMinimum: 0}
            rel: {type: number, exclusiveMinimum: 0}
        tolerance_reason: {type: string}
        source: {type: string, minLength: 3}
        kind:
          enum: [table, text, claim, derived, calibration]
        expect:
          enum: [pass, discrepancy]
          default: pass
        explanation: {type: string}
        note: {type: string}
      allOf:
        - if: {properties: {expect: {const: discrepancy}}, required: [expect]}
          then: {required: [explanation]}
        - if: {required: [tolerance]}
          then: {required: [tolerance_reason]}
