$schema: "https://json-schema.org/draft/2020-12/schema"
description: >
  Digitized reference data of one document: every printed number, table cell and
  checkable claim, with its source, tolerance and expected outcome.
type: object
required: [doc, seed, entries]
additionalProperties: false
properties:
  doc:
    description: a document of the catalog (checked against it when the file is loaded)
    type: string
    pattern: "^[a-z0-9]+$"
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
        decides:
          description: the entries whose outcome this assumption decides (ids of this file)
          type: array
          items: {type: string}
        readings:
          description: other readings tried where the document leaves the parameter open
          type: string
  not_carried:
    description: >-
      printed numbers and checkable claims that are not entries, each with its line, a
      verbatim quote and the reason (coverage, PIPELINE.md)
    type: array
    items:
      type: object
      required: [line, quote, category, reason]
      additionalProperties: false
      properties:
        line: {type: integer, minimum: 1}
        quote: {type: string, minLength: 1, pattern: "^[^「」]*$"}
        target: {type: string}
        category:
          enum: [qualitative, lost-figure, experimental, not-checkable, duplicate, definition]
          description: >-
            qualitative (no predicate can be stated), lost-figure (the statement is about
            the lost figure's drawing), experimental (measured data), not-checkable (the
            model cannot compute it), duplicate (the same statement is carried elsewhere:
            say which entry), definition (a printed parameter or an input, not a result)
        reason: {type: string, minLength: 3}
  entries:
    type: array
    items:
      type: object
      required: [id, target, quantity, value, source, kind]
      additionalProperties: false
      properties:
        id: {type: string, pattern: "^[a-z0-9_.]+$"}
        target: {type: string, pattern: "^[a-z0-9]+_[a-z0-9_]+$"}
        quantity: {type: string}
        at:
          description: >-
            the machine-readable evaluation point; the builder evaluates the entry at
            exactly these values (e.g. {tau: 0.6, C_L: 0.25})
          type: object
          minProperties: 1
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
            abs: {type: number, exclusiveMinimum: 0, maximum: 1.0e+300}
            rel: {type: number, exclusiveMinimum: 0, maximum: 1.0e+300}
        tolerance_reason: {type: string}
        source:
          description: >-
            Where the value is printed: section/table/equation (where), the seed line the
            quote begins on (line) and a quote that stands verbatim in the seed (quote; the
            normalisation is documented in servorepro.seeds). Agreement and calibration
            entries need line and quote; derived entries name the project's computation in
            where. A further quote in where stands in 「」 right after the line citation it
            is checked at (L610 「…」, line 265 「…」; tests/test_reference_lines.py), so
            no paraphrase in where reads as a quote; quote holds the bare text, no 「」.
          type: object
          required: [where]
          additionalProperties: false
          properties:
            where:
              type: string
              minLength: 1
              pattern: "^[^「」]*(?:(?:L|lines? )\\d[\\d–/L -]*:?\\s*「[^「」]+」(?:\\s*「[^「」]+」)*[^「」]*)*$"
            line: {type: integer, minimum: 1}
            quote: {type: string, minLength: 1, pattern: "^[^「」]*$"}
            more:
              description: further quotes of the same entry, each verbatim at its line
              type: array
              minItems: 1
              items:
                type: object
                required: [line, quote]
                additionalProperties: false
                properties:
                  line: {type: integer, minimum: 1}
                  quote: {type: string, minLength: 1, pattern: "^[^「」]*$"}
            reading: {type: string, description: "the corrected reading of OCR errors in the quote"}
            paraphrase: {type: string, description: "a paraphrase or translation (never a quote)"}
          dependentRequired:
            quote: [line]
            line: [quote]
        kind:
          enum: [table, text, claim, derived, calibration]
        expect:
          enum: [pass, discrepancy]
          default: pass
        explanation: {type: string}
        note: {type: string}
      allOf:
        - if: {properties: {kind: {enum: [table, text, claim, calibration]}}}
          then: {properties: {source: {required: [where, line, quote]}}}
        - if: {properties: {expect: {const: discrepancy}}, required: [expect]}
          then: {required: [explanation]}
        - if: {required: [tolerance]}
          then: {required: [tolerance_reason]}
