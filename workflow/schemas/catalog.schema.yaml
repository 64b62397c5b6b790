$schema: "https://json-schema.org/draft/2020-12/schema"
description: Every figure and table of the five documents (the rows of the ledger).
type: object
required: [documents, items]
properties:
  documents:
    type: object
    additionalProperties:
      type: object
      required: [seed, title_ja, title_en, library, builders]
      properties:
        seed: {type: string}
        title_ja: {type: string}
        title_en: {type: string}
        library:
          description: >-
            the modules or packages of src/servorepro the document's targets run; listed
            as rule inputs so that a code change reruns exactly the documents that use it
          type: array
          items: {type: string}
          minItems: 1
        builders:
          description: the modules of servorepro.targets that register the document's builders
          type: array
          items: {type: string, pattern: "^[a-z0-9_]+$"}
          minItems: 1
  steps:
    type: object
    additionalProperties:
      type: object
      required: [doc, config, output, mem_mb, runtime]
      additionalProperties: false
      properties:
        doc: {type: string, description: a key of documents}
        config: {type: array, items: {type: string, pattern: "^[A-Za-z0-9_.]+$"}, minItems: 1}
        output: {type: string, pattern: "^[A-Za-z0-9_][A-Za-z0-9_./-]*$"}
        scatter: {type: string}
        mem_mb: {type: integer, minimum: 100, maximum: 64000}
        runtime: {type: integer, minimum: 1, maximum: 1440}
  items:
    type: array
    items:
      type: object
      required: [target, doc, original, kind, caption_ja, caption_en]
      properties:
        target: {type: string, pattern: "^(hydraulic|hirai|rootshift|sensitivity|railway)_[a-z0-9_]+$"}
        doc: {type: string, description: a key of documents}
        original: {type: string}
        kind: {enum: [computed, table, schematic, experimental, text, extra]}
        caption_ja:
          description: the caption as the seed prints it (OCR errors included); empty when none
          type: string
        reading_ja:
          description: the corrected reading of a caption_ja the OCR garbled (what figures show)
          type: string
          minLength: 1
        caption_en: {type: string}
        source:
          description: >-
            'seed line N' (the line caption_ja begins on) or 'not in the seed', then every
            other cited line as 'line N 「verbatim quote」' (format in the catalog's header)
          type: string
        note: {type: string}
        build:
          description: >-
            how the item is built (one rule per item is generated from this): the config
            keys of the document's section its builder reads (dotted for nested keys), the
            shared steps whose outputs it takes (builder input name -> step), its memory
            (MB) and runtime (minutes)
          type: object
          required: [config, mem_mb, runtime]
          additionalProperties: false
          properties:
            config: {type: array, items: {type: string, pattern: "^[A-Za-z0-9_.]+$"}, minItems: 1}
            steps:
              type: object
              additionalProperties: {type: string}
            mem_mb: {type: integer, minimum: 100, maximum: 64000}
            runtime: {type: integer, minimum: 1, maximum: 1440}
