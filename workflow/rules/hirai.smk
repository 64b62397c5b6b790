# Rules of document 'hirai': one rule per figure or table (spec: shared/spec/).
