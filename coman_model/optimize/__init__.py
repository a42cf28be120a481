"""Optimisation of the reflex parameters (report chapter 5).

space       the searched parameters (names, bounds, defaults, unit-cube normalisation)
pso, cmaes  the optimizers (ask/tell, seeded; no simulation imports)
fitness     the fitness functions of report s.5.2 and ours, on a walk record
evaluate    the one function that builds, simulates and scores a walk
executors   local processes or a Dask cluster, one interface
run         the optimisation driver: iterations, logs, atomic checkpoints, resume
continuation  a gait carried along a homotopy of walkers (predictor, corrector, halving)
gaitfile    gait files: parameters with the walk they were tuned for (the shipped gait)
"""
