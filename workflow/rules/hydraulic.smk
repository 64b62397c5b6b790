# Rules of document 'hydraulic': one rule per figure or table (spec: shared/spec/).
