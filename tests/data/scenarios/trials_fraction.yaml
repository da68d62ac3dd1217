experiment: settle
seed: 3
trials: 2.5
