"""The report generator behind `mindgraph report` (entry point: ../mindgraph_report.py).

Modules, in the order the data flows:
  csvread    the contract's CSVs into numpy arrays, checked (file and line in errors)
  runs       one run folder: run.json, the CSVs, the optional recorded series
  measures   what a run shows: station shares, drive shares, trends (small, picklable)
  groups     runs of one experiment (seeds) pooled; identical results across experiments
  findings   the paper's findings (findings.yaml) checked against the measures
  recorded   the recorded series' columns grouped into panels (a vector's elements)
  fig_*      figures (matplotlib, Agg): training, heat maps, test, recorded series,
             summary grids
  graphs     each architecture's graph, drawn by `mindgraph graph`
  tables     summary.csv, summary_runs.csv, findings.csv
  page       index.html
  tasks      the work of the figure workers
  main       arguments, worker processes, the order of the work
"""
