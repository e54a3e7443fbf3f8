# Convergence in time: the goat study with half the time step.
base: ../../../scenarios/goat_grinding.yaml
name: goat_dt_halved
time: {dt_s: 5.0e-6}
