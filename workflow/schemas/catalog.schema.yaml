$schema: "https://json-schema.org/draft/2020-12/schema"
description: Every figure and table of the five documents (the rows of the ledger).
type: object
required: [documents, items]
properties:
  documents:
    type: object
    additionalProperties:
      type: object
      required: [seed, title_ja, title_en, spec]
      properties:
        seed: {type: string}
        title_ja: {type: string}
        title_en: {type: string}
        spec: {type: array, items: {type: string}}
  items:
    type: array
    items:
      type: object
      required: [target, doc, original, kind, caption_ja, caption_en]
      properties:
        target: {type: string, pattern: "^(hydraulic|hirai|rootshift|sensitivity|railway)_[a-z0-9_]+$"}
        doc: {enum: [hydraulic, hirai, rootshift, sensitivity, railway]}
        original: {type: string}
        kind: {enum: [computed, table, schematic, experimental, text, extra]}
        caption_ja: {type: string}
        caption_en: {type: string}
        source: {type: string}
        note: {type: string}
