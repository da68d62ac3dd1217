experiment: settle
trials: 3
trails: 4
