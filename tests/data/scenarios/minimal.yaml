experiment: settle
