# Rules of document 'railway': one rule per figure or table (spec: shared/spec/).
