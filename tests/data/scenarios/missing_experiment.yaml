name: no_experiment
trials: 3
