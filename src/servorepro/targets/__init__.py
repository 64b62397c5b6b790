"""Per-figure builders, one module per document; each registers its targets with
:func:`servorepro.pipeline.target`. Builders are thin: they call the library modules and
turn results into a table, a figure and the values checked against the reference."""
