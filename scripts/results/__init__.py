"""The Results chapter's generator (scripts/results.py): reads the study's
sweep CSVs and writes docs/results.md and its figures. Modules: table (the
CSVs, number formats, axis words), stats (numpy statistics), plot
(matplotlib figures), sweep (one section a sweep), wp (work-precision and
the matched-error ratios), mc (Monte Carlo), answer (the research
questions), chapter (the whole document)."""
