experiment: settle
trials: 4
quick_trials: 5
